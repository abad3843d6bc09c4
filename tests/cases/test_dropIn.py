"""
Case tests: OpenFOAM's own tutorials with only the motion solver's name
changed (bin/dropInMotionSolver): waveMakerPiston's zeroGradient walls,
movingCone's velocityComponentLaplacian, a directional diffusivity read as
the graph's scaling, an overset mesh's prescribed boundary; and
bin/meshQualityTable, which
makes the tutorials' quality tables, refusing rounded points.
"""

import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

from caseTestLib import (FAMILY, Case, HERE, Skipped, check, checkMesh,
                         checkMeshAllTimes, decompose, movingCone,
                         movingConeTutorial, newCase, readPatchPointLabels,
                         test)


MESH_QUALITY_TABLE = os.path.join(HERE, '..', '..', 'bin', 'meshQualityTable')

WAVES = os.path.join('multiphase', 'interFoam', 'laminar', 'waves')


@test
def box2D_qualityTableRefusesRoundedPoints(runDir):
    """bin/meshQualityTable, which makes every quality table of the
    tutorials, refuses a case whose points were written rounded (ascii at
    writePrecision 6, the coordinates near 4.8e6 m as SnakeRiverCanyon's)
    and tabulates the same mesh written in binary or at 17 digits"""
    results = {}
    for fmt, precision in [('ascii', '6'), ('binary', '6'), ('ascii', '17')]:
        case = newCase('box2D', runDir, 'write-%s%s' % (fmt, precision))
        case.set('system/controlDict', 'writeFormat', fmt)
        case.set('system/controlDict', 'writePrecision', precision)
        case.run('transformPoints', '-translate', '(4.8e6 0 0)')
        out = subprocess.run(
            [sys.executable, MESH_QUALITY_TABLE, '-times', '0',
             '-case', 'moved=' + case.path],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, universal_newlines=True)
        results[fmt + precision] = (out.returncode, out.stdout)
    rc, text = results['ascii6']
    check(rc == 2 and 'writePrecision 6' in text
          and os.path.join('constant', 'polyMesh', 'points') in text,
          'rounded points not refused (exit %d):\n%s' % (rc, text))
    for key in ['binary6', 'ascii17']:
        rc, text = results[key]
        check(rc == 0 and re.search(r'^\| 0 \| moved \| \d', text, re.M),
              '%s: no table (exit %d):\n%s' % (key, rc, text))
    return 'ascii at 6 digits refused; binary and 17 digits tabulated'


def openfoamTutorial(runDir, relPath, label):
    """A copy of one of OpenFOAM's tutorials from its source tree (never
    committed), its 0.orig as 0"""
    src = os.path.join(os.environ['FOAM_TUTORIALS'], relPath)
    if FAMILY == 'foundation' and not os.path.isdir(src):
        raise Skipped('%s: the tutorial %s is ESI\'s' % (FAMILY, relPath))
    check(os.path.isdir(src), 'no OpenFOAM tutorial ' + src)
    dst = os.path.join(runDir, os.path.basename(relPath) + '-' + label)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(src, dst)
    case = Case(dst)
    if os.path.isdir(case.file('0.orig')) and not os.path.isdir(case.file('0')):
        shutil.copytree(case.file('0.orig'), case.file('0'))
    return case


DROP_IN = os.path.join(HERE, '..', '..', 'bin', 'dropInMotionSolver')


def replaceIn(path, old, new):
    """The file with old replaced by new, which must be there"""
    text = open(path).read()
    check(old in text, 'no %s in %s' % (old, path))
    with open(path, 'w') as f:
        f.write(text.replace(old, new))


def dropIn(case):
    """What a user changes to try ours (bin/dropInMotionSolver): the
    motion solver's name, and our library in motionSolverLibs; nothing
    else of the case. The [(shipped, ours)] it replaced."""
    out = subprocess.check_output([sys.executable, DROP_IN, '-case',
                                   case.path], universal_newlines=True)
    return [tuple(line.split()) for line in out.splitlines()]


@test
def waveMakerPiston_zeroGradientWallsSlide(runDir):
    """OpenFOAM's interFoam waveMakerPiston with only the solver's name
    changed: its walls bottom1 and top are zeroGradient (how the
    Laplacian's users let a wall's points follow the motion); ours slides
    their points along them. 1 s of the piston (200 steps, moveMesh): the
    walls' points keep their height to round-off, top's slide with the
    piston, every written mesh valid, and the log names what the
    Laplacian's coefficients left behind"""
    case = openfoamTutorial(runDir, os.path.join(WAVES, 'waveMakerPiston'),
                            'dropIn')
    check(dropIn(case) == [('displacementLaplacian',
                            'displacementDelaunayGraph')], 'not replaced')
    # moveMesh does not link the wave models as interFoam does
    subprocess.check_call(
        ['foamDictionary', '-entry', 'libs', '-add', '("libwaveModels.so")',
         'system/controlDict'], cwd=case.path, stdout=subprocess.DEVNULL)
    for entry, value in [('endTime', '1'), ('writeControl', 'timeStep'),
                         ('writeInterval', '50'), ('writeFormat', 'ascii'),
                         ('writePrecision', '17'),
                         ('functions', '{}')]:
        case.set('system/controlDict', entry, value)
    case.run('blockMesh')
    log = case.run('moveMesh')
    check('slide along themselves' in log and '2(bottom1 top)' in log,
          'no note of the sliding zeroGradient walls:\n' + log[-3000:])
    check('1(displacementLaplacianCoeffs)' in log and 'no effect' in log,
          'no note of the coefficients left unread:\n' + log[-3000:])
    x0 = case.points()
    # The vertical: the direction along which the flat bottom has no extent
    bottom = readPatchPointLabels(case, 'bottom1')
    top = readPatchPointLabels(case, 'top')
    up = int(np.argmin(np.ptp(x0[bottom], axis=0)))
    times = [t for t in case.times() if float(t) > 0]
    check(len(times) >= 4, 'written times %s' % times)
    worst = slid = piston = 0
    for t in times:
        checkMesh(case, t)
        x = case.points(t)
        for patch in (bottom, top):
            worst = max(worst, np.max(np.abs(x[patch, up] - x0[patch, up])))
        slid = max(slid, np.max(np.abs(x[top] - x0[top])))
        piston = max(piston, np.max(np.abs(x - x0)))
    scale = np.max(np.abs(x0))
    check(worst <= 1e-12 * scale,
          'wall points left their walls by %.3g' % worst)
    check(slid > 0.5 * piston and piston > 1e-3,
          'top slid %.3g m, the piston moved %.3g m' % (slid, piston))
    return 'walls kept their height to %.1g m; top slid %.3g m with the ' \
        'piston (%.3g m); %d meshes valid' % (worst, slid, piston, len(times))


@test
def movingCone_velocityComponentLaplacianDropIn(runDir):
    """OpenFOAM's movingCone as shipped (velocityComponentLaplacian on
    pointMotionUx) with only the solver's name changed, to
    velocityDelaunayGraph: the boundary velocity integrated each step gives
    the mesh of the same motion given as a displacement (uniformFixedValue
    of t on the cone, slip top; the tutorial's diffusivity directional
    (1 200 0) read as graphScale 1/sqrt(k), the displacement case given
    those factors) to round-off at every written time, moved
    along x only (to the constraints' round-off), valid; given as
    pointDisplacementx (displacementComponentLaplacian's field, renamed to
    displacementComponentDelaunayGraph) the same mesh to the bit. The name
    displacementDelaunayGraph on it stops with an error that names
    velocityDelaunayGraph."""
    if FAMILY == 'foundation':
        raise Skipped('%s: velocityDelaunayGraph is ESI\'s only (the '
                      'Foundation\'s displacement bases take no '
                      'displacement made from velocities: docs/versions.md)'
                      % FAMILY)
    case = movingConeTutorial(runDir, 'velocity', '0.001')
    replaced = dropIn(case)
    check(replaced == [('velocityComponentLaplacian', 'velocityDelaunayGraph')],
          'replaced %s' % replaced)
    log = case.run('moveDynamicMesh')
    check('integrated from pointMotionUx' in log
          and '1(component)' in log,
          'no notes of the velocity and the unread entries:\n' + log[-3000:])
    check(re.search(r"coordinates scaled by \(1 0\.07071\d* 0\.07071\d*\) "
                    r'\(1/sqrt of the diffusivity', log),
          "the tutorial's directional (1 200 0) not read as graphScale:\n"
          + log[-3000:])
    # The diffusivity's factors, as the solver computes them
    f = repr(math.sqrt(1/200))
    ref = movingCone(runDir, 'velocityReference', 'type slip;', '0.001',
                     'graphScale (1 %s %s);' % (f, f))
    ref.run('moveDynamicMesh')
    p0 = case.points()
    times = [t for t in case.times() if float(t) > 0]
    check(len(times) >= 4 and times == [t for t in ref.times()
                                         if float(t) > 0],
          'written times %s and %s' % (times, ref.times()))
    worst = across = 0
    for t in times:
        checkMesh(case, t)
        p = case.points(t)
        worst = max(worst, np.abs(p - ref.points(t)).max())
        across = max(across, np.abs(p[:, 1:] - p0[:, 1:]).max())
    moved = np.abs(case.points(times[-1]) - p0)[:, 0].max()
    check(abs(moved - float(times[-1])) < 1e-12,
          'the cone moved %.17g at t = %s' % (moved, times[-1]))
    check(worst < 1e-15, 'velocity and displacement apart by %.3g' % worst)
    check(across < 1e-10, 'points moved across x by %.3g' % across)

    # The same motion as one component of the displacement
    # (displacementComponentLaplacian's pointDisplacementx): the points of
    # the displacement case, to the bit
    comp = movingConeTutorial(runDir, 'displacementComponent', '0.001')
    ux = open(comp.file('0', 'pointMotionUx')).read()
    os.remove(comp.file('0', 'pointMotionUx'))
    comp.write('0/pointDisplacementx', ux.replace(
        'pointMotionUx', 'pointDisplacementx').replace(
        'uniformValue    constant 1;',
        'uniformValue    table ((0 0) (1 1));'))
    replaceIn(comp.file('constant', 'dynamicMeshDict'),
              'velocityComponentLaplacian', 'displacementComponentLaplacian')
    check(dropIn(comp) == [('displacementComponentLaplacian',
                            'displacementComponentDelaunayGraph')],
          'displacementComponentLaplacian not replaced')
    log = comp.run('moveDynamicMesh')
    check('the displacement of pointDisplacementx' in log, log[-2000:])
    for t in times:
        check(np.all(comp.points(t) == ref.points(t)),
              'the component displacement differs at %s' % t)

    wrong = movingConeTutorial(runDir, 'velocityWrongName', '0.00001')
    dropIn(wrong)
    replaceIn(wrong.file('constant', 'dynamicMeshDict'),
              'velocityDelaunayGraph', 'displacementDelaunayGraph')
    log = wrong.run('moveDynamicMesh', fail=True)
    check('pointMotionUx' in log and 'Use motionSolver velocityDelaunayGraph'
          in log, 'no error naming velocityDelaunayGraph:\n' + log[-2000:])
    return 'equal to the displacement case to %.1g at %d times, across x ' \
        '%.1g; as pointDisplacementx to the bit; displacementDelaunayGraph ' \
        'on it names velocityDelaunayGraph' % (worst, len(times), across)


@test
def box2D_directionalDiffusivityScalesTheGraph(runDir):
    """A 'diffusivity directional (kx ky kz)' left by a Laplacian solver
    (at the top level, beside our coefficients' dictionary) is the graph's
    scaling 1/sqrt(k) relative, a zero k taking the largest k's factor:
    (4 1 0) gives (0.5 1 0.5). Another diffusivity scales nothing and is
    noted as having no effect; a graphScale given wins."""
    scaled = re.compile(r'coordinates scaled by \(([^)]*)\)( \(1/sqrt of '
                        r"the diffusivity's directional factors\))?")
    says = {}
    for label, diffusivity, coeffs in [
            ('directional', 'directional (4 1 0)', None),
            ('uniform', 'uniform', None),
            ('given', 'directional (4 1 0)', '(1 0.5 1)')]:
        case = newCase('box2D', runDir, 'diffusivity-' + label)
        case.set('system/controlDict', 'endTime', '0.25')
        case.set('constant/dynamicMeshDict', 'diffusivity', diffusivity)
        if coeffs:
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs/graphScale', coeffs)
        log = case.run('moveDynamicMesh')
        check('Mesh OK' in log, '%s: the moved mesh not OK' % label)
        m = scaled.search(log)
        says[label] = (m.group(1).split() if m else None,
                       bool(m and m.group(2)),
                       '1(diffusivity)' in log)
    factors, fromDiffusivity, unread = says['directional']
    check(factors is not None and np.allclose(
        [float(f) for f in factors], [0.5, 1, 0.5], rtol=0, atol=1e-15)
          and fromDiffusivity and not unread,
          'directional (4 1 0): %s' % (says['directional'],))
    check(says['uniform'] == (None, False, True),
          'uniform: %s' % (says['uniform'],))
    factors, fromDiffusivity, unread = says['given']
    check(factors == ['1', '0.5', '1'] and not fromDiffusivity and unread,
          'graphScale given: %s' % (says['given'],))
    return 'directional (4 1 0) scales by (0.5 1 0.5); uniform scales ' \
        'nothing and is noted; a graphScale given wins'


def worstOverTime(case):
    """The worst checkMesh figures over a case's written times after 0
    (-allGeometry), each time's mesh valid"""
    figures = checkMeshAllTimes(case, allGeometry=True)
    times = [t for t in figures if float(t) > 0]
    check(len(times) >= 2, '%s: written times %s' % (case.path, times))
    for t in times:
        check(figures[t]['valid'], '%s: invalid at %s' % (case.path, t))
    return dict(
        nonOrth=max(figures[t]['maxNonOrth'] for t in times),
        skewness=max(figures[t]['maxSkewness'] for t in times),
        determinant=min(figures[t]['minDeterminant'] for t in times))


@test
def SnakeRiverCanyon_dropInMeetsTheGoal(runDir):
    """OpenFOAM's SnakeRiverCanyon (25 steps, the floor projected onto a
    terrain, the sides fixedNormalSlip), only the solver's name changed:
    the drop-in goal against its displacementSBRStress (worst max
    non-orthogonality over the written times within 3 degrees, skewness
    within 1.2 times, min determinant at least 0.8 times) is met by the
    defaults (the near-wall blend, nearWall 2); the graph's map alone
    (nearWall 0) is reported beside it"""
    cases = {}
    for label, coeffs in [('sbrStress', None), ('default', ''),
                          ('noBlend', 'nearWall 0;')]:
        case = openfoamTutorial(
            runDir, os.path.join('mesh', 'moveDynamicMesh',
                                 'SnakeRiverCanyon'), label)
        for entry, value in [('writeInterval', '5'), ('writeFormat', 'ascii'),
                             ('writePrecision', '17'), ('functions', '{}')]:
            case.set('system/controlDict', entry, value)
        if coeffs is not None:
            check(dropIn(case) == [('displacementSBRStress',
                                    'displacementDelaunayGraph')],
                  'not replaced')
        if coeffs:
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs', '{ %s }' % coeffs)
        case.run('blockMesh')
        case.run('moveMesh')
        cases[label] = worstOverTime(case)
    sbr, ours, plain = cases['sbrStress'], cases['default'], \
        cases['noBlend']
    check(ours['nonOrth'] <= sbr['nonOrth'] + 3
          and ours['skewness'] <= 1.2 * sbr['skewness']
          and ours['determinant'] >= 0.8 * sbr['determinant'],
          'goal missed: ours %s, displacementSBRStress %s' % (ours, sbr))
    return ('worst non-orth %.1f deg, skewness %.3g, min determinant %.3g '
            '(displacementSBRStress %.1f, %.3g, %.3g; nearWall 0 %.1f, '
            '%.3g, %.3g)' % (ours['nonOrth'], ours['skewness'],
                             ours['determinant'], sbr['nonOrth'],
                             sbr['skewness'], sbr['determinant'],
                             plain['nonOrth'], plain['skewness'],
                             plain['determinant']))


@test
def contactAngleCavity_interfaceTrackingDropIn(runDir):
    """OpenFOAM's pimpleFoam contactAngleCavity (interfaceTrackingFvMesh:
    a free surface tracked by the mesh, velocityLaplacian) with only the
    solver's name changed, beside the shipped solver, 50 steps. The mesh
    takes the motion solver as a velocityMotionSolver and sets the free
    surface's pointMotionU in each of its outer correctors: ours runs,
    moves the mesh in each (as many motions as the mesh's free-surface
    updates, more than the steps), every written mesh valid, and the free
    surface where the shipped solver's is, within 2 % of its motion (the
    interior meshes differ, and the flow with them)"""
    path = os.path.join('incompressible', 'pimpleFoam', 'laminar',
                        'contactAngleCavity')
    cases = {}
    for label in ['shipped', 'ours']:
        case = openfoamTutorial(runDir, path, label)
        for entry, value in [('endTime', '0.005'), ('writeInterval', '25'),
                             ('writeFormat', 'binary')]:
            case.set('system/controlDict', entry, value)
        if label == 'ours':
            check(dropIn(case) == [('velocityLaplacian',
                                    'velocityDelaunayGraph')],
                  'not replaced')
        case.run('blockMesh')
        case.run('makeFaMesh')
        cases[label] = (case, case.run('pimpleFoam'))
    case, log = cases['ours']
    motions = len(re.findall(r'displacementDelaunayGraph: graph ', log))
    updates = len(re.findall(r'Free surface continuity error', log))
    steps = len(re.findall(r'^Time = ', log, re.M))
    check(motions == updates and motions > steps,
          '%d motions, %d free-surface updates, %d steps'
          % (motions, updates, steps))
    times = [t for t in case.times() if t != '0']
    check(times == ['0.0025', '0.005'], 'written times %s' % times)
    shipped = cases['shipped'][0]
    p0 = shipped.points()
    # The free surface: the top point of each column of the block
    columns = {}
    for i, (x, y, z) in enumerate(p0):
        key = (round(x, 9), round(z, 9))
        if key not in columns or y > p0[columns[key], 1]:
            columns[key] = i
    top = np.array(sorted(columns.values()))
    worst = 0
    for t in times:
        checkMesh(case, t)
        theirs, ours = shipped.points(t), case.points(t)
        motion = np.abs(theirs[top] - p0[top]).max()
        check(motion > 0, 'the free surface did not move by %s' % t)
        worst = max(worst, np.abs(ours[top] - theirs[top]).max()/motion)
    check(worst < 0.02, 'free surface %.3g of its motion from the shipped '
          "solver's" % worst)
    return ('%d steps, %d motions (one a corrector), valid; free surface '
            "within %.2g of its motion of velocityLaplacian's"
            % (steps, motions, worst))


OVERSET = os.path.join('basic', 'overLaplacianDyMFoam', 'heatTransfer')


@test
def overLaplacianHeatTransfer_oversetBoundaryIsAControlPatch(runDir):
    """OpenFOAM's overset heatTransfer (dynamicOversetFvMesh,
    displacementLaplacian; the overset mesh's boundaries free and hole
    moved 0.2 along x by a uniformFixedValue, free's patchType overset)
    with only the solver's name changed, moved to t = 1: ours takes the
    overset patch's prescribed motion (it stopped at t = 0.5 with the
    graph built without it) and gives each of the two disconnected mesh
    regions a graph of its own (graphPerRegion): every written mesh
    valid, the overset mesh moved as the shipped solver moves it (a
    translation: exactly, where the Laplacian's is to its solver's
    tolerance), the background it overlaps not moved at all (to the bit;
    with one graph for both it deformed to 38.7 degrees of
    non-orthogonality), the worst non-orthogonality within 1e-3 degrees of
    the shipped solver's; on 2 processors (both regions cut) as in serial
    to 1e-15, and so with distributedGraph, whose steps take the halo
    (each region's, in turn)"""
    cases = {}
    for label in ('shipped', 'ours', 'parallel', 'distributed'):
        case = openfoamTutorial(runDir, OVERSET, label)
        shutil.rmtree(case.file('0'), ignore_errors=True)
        for entry, value in [('writeInterval', '2'), ('writeFormat', 'ascii'),
                             ('writePrecision', '17')]:
            case.set('system/controlDict', entry, value)
        case.run('blockMesh')
        case.run('topoSet')
        case.run('subsetMesh', 'box', '-patch', 'hole', '-overwrite')
        case.run('topoSet')
        shutil.copytree(case.file('0.orig'), case.file('0'))
        case.run('setFields')
        if label != 'shipped':
            check(dropIn(case) == [('displacementLaplacian',
                                    'displacementDelaunayGraph')],
                  'not replaced')
        if label == 'distributed':
            dmd = case.file('constant', 'dynamicMeshDict')
            with open(dmd, 'a') as f:
                f.write('\ndisplacementDelaunayGraphCoeffs '
                        '{ distributedGraph true; }\n')
        if label in ('parallel', 'distributed'):
            decompose(case, 2, 'n (2 1 1);')
            cases[label] = (case, case.run('moveDynamicMesh', np_=2))
            case.run('reconstructPar')
        else:
            cases[label] = (case, case.run('moveDynamicMesh'))
    case, log = cases['ours']
    check('overset patch(es) 1(free) prescribe the displacement' in log,
          'free is no control patch:\n' + log[-3000:])
    shipped = cases['shipped'][0]
    p0 = shipped.points()
    times = [t for t in case.times() if float(t) > 0]
    check(len(times) == 5, 'written times %s' % times)
    check('2 disconnected mesh regions (graphPerRegion)' in log,
          'no graph per region:\n' + log[-3000:])
    worst = 0
    nonOrth = {'ours': 0, 'shipped': 0}
    for t in times:
        nonOrth['ours'] = max(nonOrth['ours'], checkMesh(case, t)['maxNonOrth'])
        nonOrth['shipped'] = max(nonOrth['shipped'],
                                 checkMesh(shipped, t)['maxNonOrth'])
        theirs, ours = shipped.points(t), case.points(t)
        moved = np.linalg.norm(theirs - p0, axis=1) > 1e-9
        if float(t) > 0.1:
            check(moved.sum() > 100, 'the overset mesh did not move by %s' % t)
        motion = np.abs(theirs[moved] - p0[moved]).max()
        worst = max(worst, np.abs(ours[moved] - theirs[moved]).max()/motion)
        check(np.array_equal(ours[~moved], p0[~moved]),
              'the background moved by %.3g at %s'
              % (np.abs(ours[~moved] - p0[~moved]).max(), t))
    check(worst < 1e-5, "the overset mesh %.3g of its motion from the "
          "shipped solver's" % worst)
    check(nonOrth['ours'] <= nonOrth['shipped'] + 1e-3,
          'worst non-orthogonality %(ours)g against the shipped %(shipped)g'
          % nonOrth)
    apart = 0
    for label in ('parallel', 'distributed'):
        par, log = cases[label]
        check(par.times() == case.times(), '%s times %s'
              % (label, par.times()))
        apart = max([apart] + [np.abs(par.points(t) - case.points(t)).max()
                               for t in times])
        check(apart < 1e-15, '%s differs from serial by %.3g'
              % (label, apart))
        halos = re.findall(r'region \d: graph distributed.*control halo', log)
        check(bool(halos) == (label == 'distributed'),
              '%s: %d halo steps' % (label, len(halos)))
    return ('valid at %d written times; the overset mesh within %.2g of its '
            "motion of displacementLaplacian's, the background unmoved to "
            'the bit; worst non-orthogonality %.3g deg (shipped %.3g); '
            '2 processors to %.2g, the graph replicated or distributed '
            '(%d halo steps)'
            % (len(times), worst, nonOrth['ours'], nonOrth['shipped'], apart,
               len(halos)))
