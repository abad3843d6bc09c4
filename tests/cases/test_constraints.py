"""
Case tests: the constraints after the map. OpenFOAM's movingCone (slip,
fixedNormalSlip, the top's mirror images, graphScale within 3 deg of the
tutorial, serial == parallel); channel2D's symmetryPlane and cyclic sides,
a constraint that would fold cells refused, the mirrored symmetryPlane.
"""

import re

import numpy as np

from caseTestLib import (check, checkMesh, decompose, movingCone,
                         movingConeTutorial, newCase, readPatchFaces,
                         readPatchPointLabels, stepLines, test)


def wedgeNormals(case):
    """The wedge patches' points and unit normals at points0: the sum of
    their faces' area vectors, as the solver keeps them."""
    p0 = case.points()
    out = []
    for patch in ['front', 'back']:
        faces = readPatchFaces(case, patch)
        n = np.zeros(3)
        for f in faces:
            c = p0[f].mean(axis=0)
            for a, b in zip(f, f[1:] + f[:1]):
                n += 0.5*np.cross(p0[a] - c, p0[b] - c)
        out.append((readPatchPointLabels(case, patch), n/np.linalg.norm(n)))
    return out


def stepsAllValid(log):
    """moveDynamicMesh checks the mesh at every step: all must pass."""
    nSteps = len(re.findall(r'^Time = ', log, re.M))
    # moveDynamicMesh's 'Mesh OK.', the Foundation's checkMesh function
    # object's indented
    nOK = len(re.findall(r'\n *Mesh OK\.', log))
    bad = re.findall(r'\*\*\*.*', log)
    check(nOK == nSteps and not bad,
          '%d of %d steps Mesh OK; errors: %s' % (nOK, nSteps,
                                                 sorted(set(bad))[:5]))
    return nSteps


@test
def movingCone_slipTopStaysValid(runDir):
    """Slip top patches: OpenFOAM's slip projects the total displacement
    with the current normals, which amplified round-off threefold a step
    until cells inverted at t = 0.0003, unseen by a check made before the
    constraints. Every step must now be valid, the top points on their
    plane, the wedge points on theirs."""
    case = movingCone(runDir, 'slip', 'type slip;')
    log = case.run('moveDynamicMesh')
    nSteps = stepsAllValid(log)
    check(len(stepLines(log)) == nSteps, 'a step without our log line')

    topDrift, wedgeDrift = movingConeOnPlanes(case)
    check(len(case.times()) == 16, 'written times %s' % case.times())
    return '%d steps Mesh OK; top and wedge points on their planes to ' \
        '%.1g, %.1g of the domain' % (nSteps, topDrift, wedgeDrift)


@test
def movingCone_everyStepRigidConeIsNotBlended(runDir):
    """The cone moves rigidly: with graphUpdate everyStep each step's
    motion, from the graph built on the last step's points, is a
    translation fitted to 7e-7 of itself (constraints, round-off). The
    near-wall blend (on by default) must take the cone for the rigid wall
    it is: no blend made, none refused (over the tutorial's 600 steps it
    was made on 295 and refused by the check on 285); every step valid,
    the cone moved by its translation."""
    case = movingCone(runDir, 'everyStepMirrored', 'type slip;', '0.002',
                      'graphUpdate everyStep; mirrorSlipPatches true;')
    log = case.run('moveDynamicMesh')
    nSteps = stepsAllValid(log)
    blends = len(re.findall(r'near-wall blend of', log))
    refused = len(re.findall(r'near-wall blend refused', log))
    check(blends == 0 and refused == 0,
          '%d blends made, %d refused in %d steps' % (blends, refused, nSteps))
    p0 = case.points()
    p = case.points(case.times()[-1])
    cone = readPatchPointLabels(case, 'movingWall')
    check(np.abs(p[cone, 0] - p0[cone, 0] - 0.002).max() < 1e-15,
          'the cone did not move 2 mm')
    return '%d steps Mesh OK, no near-wall blend made or refused' % nSteps


def movingConeOnPlanes(case):
    """At the last time: the cone moved 3 mm, the top and wedge points on
    their planes (their drifts, of the domain's size)"""
    p0 = case.points()
    L = np.abs(p0.max(axis=0) - p0.min(axis=0)).max()
    p = case.points(case.times()[-1])
    top = np.concatenate([readPatchPointLabels(case, t)
                          for t in ['farField', 'farFieldMoving']])
    topDrift = np.abs(p[top, 1] - p0[top, 1]).max()/L
    check(topDrift < 1e-12, 'top points left their plane by %.3g' % topDrift)
    wedgeDrift = max(np.abs((p[pts] - p0[pts]) @ n).max()
                     for pts, n in wedgeNormals(case))/L
    check(wedgeDrift < 1e-12,
          'wedge points left their planes by %.3g' % wedgeDrift)
    cone = readPatchPointLabels(case, 'movingWall')
    moved = p[cone, 0] - p0[cone, 0]
    check(np.abs(moved - 0.003).max() < 1e-15, 'the cone did not move 3 mm')
    return topDrift, wedgeDrift


@test
def movingCone_graphScaleWithinThreeDegreesOfTheTutorial(runDir):
    """The goal of issue 10 on OpenFOAM's movingCone: max non-orthogonality
    within 3 deg of the tutorial's own velocityComponentLaplacian
    (directional (1 200 0)), run here on the same mesh. Ours with
    graphScale (1 0.1 0.1) and mirrorSlipPatches: the graph, built with y
    and z shrunk tenfold, joins the cone to the top's images above it, so
    the columns over the cone move with it. Every step valid (checkMesh
    in moveDynamicMesh), the top and wedge points on their planes."""
    tut = movingConeTutorial(runDir, 'tutorial', '0.003')
    stepsAllValid(tut.run('moveDynamicMesh'))
    theirs = checkMesh(tut, '0.003')['maxNonOrth']

    case = movingCone(runDir, 'graphScale', 'type slip;', '0.003',
                      'graphScale (1 0.1 0.1); mirrorSlipPatches true;')
    log = case.run('moveDynamicMesh')
    check(re.search(r'coordinates scaled by \(1 0\.1', log),
          'the log does not name the scaling')
    nSteps = stepsAllValid(log)
    movingConeOnPlanes(case)
    ours = max(checkMesh(case, t)['maxNonOrth']
               for t in ['0.001', '0.002', '0.003'])
    check(ours <= theirs + 3, 'max non-orthogonality %.1f deg, the '
          "tutorial's %.1f" % (ours, theirs))
    return '%d steps valid; max non-orthogonality %.1f deg, the ' \
        "tutorial's velocityComponentLaplacian %.1f at the end" \
        % (nSteps, ours, theirs)


@test
def movingCone_graphScaleParallelMatchesSerial(runDir):
    """graphScale with the top's images, 2 processors cut across and along
    the cone: the scaled images and graph are the serial ones."""
    return movingConeParallel(
        runDir, 'graphScale',
        'graphScale (1 0.1 0.1); mirrorSlipPatches true;')[1]


def movingConeParallel(runDir, label, coeffs='', halo=None):
    """fixedNormalSlip top, serial against 2 processors cut across and
    along the cone, our coefficients coeffs: the points and the wedge
    planes over the first 200 steps (1 mm); halo (if given): whether the
    decomposed runs take halo steps"""
    top = 'type fixedNormalSlip; n (0 1 0); value uniform (0 0 0);'

    def make(name):
        return movingCone(runDir, label + '-' + name, top, '0.001', coeffs)

    serial = make('serial')
    slog = serial.run('moveDynamicMesh')
    stepsAllValid(slog)
    p0 = serial.points()
    L = np.abs(p0.max(axis=0) - p0.min(axis=0)).max()
    normals = wedgeNormals(serial)
    times = serial.times()[1:]
    check(len(times) == 5, 'written times %s' % times)

    worst = drift = 0
    for n in ['(2 1 1)', '(1 2 1)']:
        par = make(n[1:-1].replace(' ', ''))
        decompose(par, 2, 'n %s;' % n)
        log = par.run('moveDynamicMesh', np_=2)
        stepsAllValid(log)
        if halo is not None:
            nHalo = len(re.findall(r'control halo', log))
            check(bool(nHalo) == halo, '%s: %d halo steps' % (n, nHalo))
        par.run('reconstructPar')
        for t in times:
            ps, pp = serial.points(t), par.points(t)
            worst = max(worst, np.abs(ps - pp).max()/L)
            for pts, nw in normals:
                drift = max(drift, np.abs((pp[pts] - p0[pts]) @ nw).max()/L)
    check(worst < 1e-12, 'parallel differs from serial by %.3g' % worst)
    check(drift < 1e-12, 'wedge points left their planes by %.3g' % drift)
    return slog, '2 decompositions equal serial to %.2g, on the wedge ' \
        'planes to %.1g of the domain, %d times' % (worst, drift, len(times))


@test
def movingCone_fixedNormalSlipParallelMatchesSerial(runDir):
    """fixedNormalSlip top patches, 2 processors cut across and along the
    cone: the wedge condition's projection used each processor's own first
    point, so that points left the wedge planes by 3.4e-8 and the run
    stopped at t = 0.0005. Now the serial points, on the planes, over the
    first 200 steps (1 mm)."""
    return movingConeParallel(runDir, 'fixedNormalSlip')[1]


@test
def movingCone_mirroredTopEveryStepParallelMatchesSerial(runDir):
    """The same with the top's mirror images and the graph rebuilt every
    step (graphUpdate everyStep, mirrorSlipPatches): images of a 3D wedge's
    control points across the top plane, the same to the bit on every
    decomposition, so the 200 graphs are the serial ones."""
    slog, says = movingConeParallel(
        runDir, 'mirroredEveryStep',
        'graphUpdate everyStep; mirrorSlipPatches true;')
    check(re.search(r'298 of them images across the plane\(s\) of '
                    r'2?\(farFieldMoving farField\)', slog) is not None,
          'not the 298 images of the top (302 control points, 4 on '
          'it):\n' + slog[:3000])
    return says


@test
def movingCone_distributedEveryStepParallelMatchesSerial(runDir):
    """The same, each processor building only its share of the 200 graphs
    (distributedGraph) with the top's images: the serial points."""
    return movingConeParallel(
        runDir, 'distributedEveryStep',
        'graphUpdate everyStep; mirrorSlipPatches true; '
        'distributedGraph true;')[1]


@test
def movingCone_distributedFixedParallelMatchesSerial(runDir):
    """The same with the graph on points0 kept (graphUpdate fixed), the
    top's images and each processor's share of it (distributedGraph): the
    serial points. The cone is on the hull of the control points, whose
    every point the virtual corners' fit reads, so no step takes the halo
    alone: each gathers all."""
    return movingConeParallel(
        runDir, 'distributedFixed',
        'graphUpdate fixed; mirrorSlipPatches true; distributedGraph true;',
        halo=False)[1]


def periodicPairs(case):
    """Point pairs of the cyclic patches left (x = -2) and right (x = 4),
    matched by their points0 coordinates."""
    p0 = case.points()
    left = readPatchPointLabels(case, 'left')
    right = readPatchPointLabels(case, 'right')
    key = lambda i: (round(p0[i, 1], 12), round(p0[i, 2], 12))
    byKey = {key(i): i for i in right}
    pairs = [(i, byKey[key(i)]) for i in left]
    check(len(pairs) == len(left) == len(right), 'cyclic points do not pair')
    return np.array(pairs)


@test
def channel2D_symmetryPlaneAndCyclicStayValid(runDir):
    """A body in a channel periodic in x (cyclic), a symmetryPlane above:
    both constraints change the mapped displacement, and the moved mesh is
    checked after them. Valid at every step, the symmetryPlane points on
    it, the cyclic sides periodic, back bit for bit at the end. Without the
    plane's images: with them (the default) the sides lie on the graph's
    hull between fixed points and do not move, and the cyclic constraint
    has nothing to change"""
    case = newCase('channel2D', runDir, 'outAndBack')
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/mirrorSlipPatches', 'false')
    log = case.run('moveDynamicMesh')
    check(len(stepLines(log)) == 4, 'expected 4 step lines')
    p0 = case.points()
    pairs = periodicPairs(case)
    top = readPatchPointLabels(case, 'top')
    worstPeriodic = worstTop = 0
    for t in ['0.25', '0.5', '0.75']:
        checkMesh(case, t)
        p = case.points(t)
        gap = p[pairs[:, 1]] - p[pairs[:, 0]] - np.array([6.0, 0, 0])
        worstPeriodic = max(worstPeriodic, np.abs(gap).max())
        worstTop = max(worstTop, np.abs(p[top, 1] - 2).max())
    check(worstPeriodic < 1e-12, 'cyclic sides apart by %.3g' % worstPeriodic)
    check(worstTop < 1e-14, 'symmetryPlane points off it by %.3g' % worstTop)
    pHalf = case.points('0.5')
    check(np.abs(pHalf[pairs[:, 0]] - p0[pairs[:, 0]]).max() > 0.01,
          'the cyclic points did not move')
    check(np.all(case.points('1') == p0), 'did not return bit for bit')
    return 'valid at 3 times, periodic to %.1g, symmetryPlane to %.1g, ' \
        'returned bit for bit' % (worstPeriodic, worstTop)


@test
def channel2D_constraintThatFoldsIsRefused(runDir):
    """The body heaved towards the symmetryPlane, which holds the top
    points: the constrained displacement would invert the cells below it
    (a check made before the constraints passed it, and the tangled mesh
    was written). A FatalError at that time instead, nothing written.
    Without the plane's images, which let the plane slide (the default:
    channel2D_mirroredSymmetryPlaneLetsTheBodyApproach)."""
    case = channelFolding(runDir, 'folding', mirror=False)
    log = case.run('moveDynamicMesh', fail=True)
    check('FOAM FATAL ERROR' in log and 'at time 0.5' in log
          and 'inverts cells' in log, 'no clear error:\n' + log[-2000:])
    check('constraint' in log.split('FOAM FATAL ERROR')[-1],
          'the error does not name the constraints:\n' + log[-2000:])
    written = case.times()
    check('0.25' in written and '0.5' not in written,
          'times written: %s (0.5 must not be written)' % written)
    checkMesh(case, '0.25')
    return 'FatalError at t = 0.5 naming the constraints, nothing written'


def channelFolding(runDir, label, mirror):
    """channel2D with the body heaved towards the symmetryPlane (the motion
    the constraint folds), mirrorSlipPatches as given"""
    case = newCase('channel2D', runDir, label)
    pd = open(case.file('0', 'pointDisplacement')).read()
    case.write('0/pointDisplacement',
               pd.replace('(0.5  (0.4 0.2 0))', '(0.5  (0.3 0.3 0))'))
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/mirrorSlipPatches',
             'true' if mirror else 'false')
    return case


@test
def channel2D_mirroredSymmetryPlaneLetsTheBodyApproach(runDir):
    """The motion refused above (channel2D_constraintThatFoldsIsRefused),
    with mirrorSlipPatches: the control points' images across the
    symmetryPlane move with the mirrored displacement, so the plane's
    points slide with the body beside them. Valid at every step, the plane
    points on it and carried along, back bit for bit; 2 processors equal
    serial; a uniform slide along the plane exact inside; a case with no
    plane to mirror warns."""
    case = channelFolding(runDir, 'mirrored', True)
    log = case.run('moveDynamicMesh')
    # v1912 writes a short list with its size, 1(top); v2412 as (top)
    check(re.search(r'47 of them images across the plane\(s\) of '
                    r'1?\(top\)', log) is not None,
          'no images of the 47 control points:\n' + log[-1500:])
    check(len(stepLines(log)) == 4, 'expected 4 step lines')
    p0 = case.points()
    top = readPatchPointLabels(case, 'top')
    above = top[np.abs(p0[top, 0] - 0.3) < 0.5]
    worstTop = 0
    for t in ['0.25', '0.5', '0.75']:
        checkMesh(case, t)
        worstTop = max(worstTop, np.abs(case.points(t)[top, 1] - 2).max())
    check(worstTop < 1e-14, 'symmetryPlane points off it by %.3g' % worstTop)
    slide = (case.points('0.5')[above, 0] - p0[above, 0]).min()
    check(slide > 0.15, 'the plane above the body slid only %.3g with it '
          '(the body 0.3)' % slide)
    check(np.all(case.points('1') == p0), 'did not return bit for bit')

    # Decomposed across the body: the serial points
    par = channelFolding(runDir, 'mirrored-parallel', True)
    par.set('system/controlDict', 'endTime', '0.5')
    decompose(par, 2)
    par.run('moveDynamicMesh', np_=2)
    par.run('reconstructPar')
    worstPar = max(np.abs(par.points(t) - case.points(t)).max()
                   for t in ['0.25', '0.5'])/np.abs(p0).max()
    check(worstPar < 1e-12, 'parallel differs from serial by %.3g' % worstPar)

    # A uniform slide along the plane (every control point and image
    # moves by it): every point moves by it
    slid = channelFolding(runDir, 'mirrored-slide', True)
    pd = open(slid.file('0', 'pointDisplacement')).read()
    slid.write('0/pointDisplacement',
               pd.replace('(0.5  (0.3 0.3 0))', '(0.5  (0.25 0 0))'))
    slid.setConditions(['bottom'],
                       '    {\n        type uniformFixedValue;\n'
                       '        uniformValue table ((0 (0 0 0)) '
                       '(0.5 (0.25 0 0)) (1 (0 0 0)));\n    }\n')
    slid.set('system/controlDict', 'endTime', '0.5')
    slid.run('moveDynamicMesh')
    err = np.abs(slid.points('0.5') - p0 - [0.25, 0, 0]).max()/6
    check(err < 1e-12, 'the slide is off inside by %.3g of the domain' % err)

    # Nothing to mirror: a warning naming the entry
    none = newCase('box2D', runDir, 'mirrorNothing')
    none.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/mirrorSlipPatches', 'true')
    none.set('system/controlDict', 'endTime', '0.25')
    wlog = none.run('moveDynamicMesh')
    check('mirrorSlipPatches true' in wlog and 'no patch is mirrored'
          in wlog, 'no warning:\n' + wlog[-1500:])
    return 'valid at 3 times (refused without images), the plane above ' \
        'the body slid %.2f of 0.3, on the plane to %.1g, returned bit ' \
        'for bit; 2 processors to %.1g; a slide exact to %.1g' \
        % (slide, worstTop, worstPar, err)
