"""
Case tests: the rotation-aware map (issue 10). aerofoil2D (gmsh boundary
layers, fans at the sharp trailing edges) pitched: the barycentric map
fails on it, the default falls back to the rotation-aware map, the
rotation-aware map valid at 30, 60, 90 deg and under OpenFOAM's own
conditions; wing3D (flexibleWing's mesh with prism layers) pitched 30 deg;
the aerofoil's quality table.
"""

import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

from caseTestLib import (AEROFOIL_GEO, BASE, Case, HERE, check, checkMesh,
                         checkMeshAllTimes, decompose, newCase,
                         readPatchPointLabels,
                         rotationMatrix, stepLines, test, variants, VARIANT)


def pitchCase(runDir, label, degrees, steps, mapping='rotationAware',
              solver='displacementDelaunayGraph', check=True, extra=None):
    """The two-element aerofoil of the failing class (gmsh boundary layers,
    fans at the sharp trailing edges) pitched rigidly about the quarter
    chord by degrees in steps equal time steps, graph fixed (mapping None:
    no entry, the default). Returns the case and the moveDynamicMesh log
    (which may have failed)."""
    case = newCase('aerofoil2D', runDir, label)
    # Each patch: foamDictionary writes the $pitch macro expanded
    for patch in ['aerofoil', 'flap']:
        case.set('0/pointDisplacement', 'boundaryField/%s/angle' % patch,
                 'table ((0 0) (1 %g))' % degrees)
    case.set('system/controlDict', 'deltaT', '%.17g' % (1.0/steps))
    if solver == 'displacementDelaunayGraph':
        key = 'displacementDelaunayGraphCoeffs/mapping'
        if mapping:
            case.set('constant/dynamicMeshDict', key, mapping)
        else:
            case.remove('constant/dynamicMeshDict', key)
        if not check:
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs/checkMeshMotion',
                     'false')
        for entry, value in (extra or {}).items():
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs/' + entry, value)
    elif solver == 'sixDoFRigidBodyMotion':
        # A rigid near-wall zone: OpenFOAM's sixDoF solver moves the points
        # within innerDistance rigidly with the body and blends the motion
        # (SLERP) to rest at outerDistance. Its body prescribed: test mode
        # (no forces, no gravity), a constant angular velocity about the
        # quarter chord that reaches the pitch at t = 1 (axis -z: nose up,
        # as the affine condition)
        for patch in ['aerofoil', 'flap']:
            case.write('0/pointDisplacement',
                       re.sub(r'(\n    %s\n    \{)[^}]*\}' % patch,
                              r'\1 type calculated; value uniform (0 0 0); }',
                              open(case.file('0/pointDisplacement')).read()))
        case.write('constant/dynamicMeshDict', """FoamFile
{ version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (sixDoFRigidBodyMotion);
motionSolver        sixDoFRigidBodyMotion;
patches             (aerofoil flap);
innerDistance       %g;
outerDistance       %g;
test                true;
g                   (0 0 0);
mass                1;
centreOfMass        (0.25 0 0);
momentOfInertia     (1 1 1);
angularMomentum     (0 0 %.17g);
rho                 rhoInf;
rhoInf              1;
solver              { type symplectic; }
constraints
{
    quarterChord { sixDoFRigidBodyMotionConstraint point;
                   centreOfRotation (0.25 0 0); }
    pitchAxis    { sixDoFRigidBodyMotionConstraint axis; axis (0 0 1); }
}
""" % (extra['innerDistance'], extra['outerDistance'],
       -math.radians(degrees)))
    else:
        case.write('constant/dynamicMeshDict', """FoamFile
{ version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (fvMotionSolvers delaunayGraphMotion);
motionSolver        displacementLaplacian;
displacementLaplacianCoeffs
{
    diffusivity     quadratic inverseDistance (aerofoil flap);
}
""")
    rc = subprocess.call(['moveDynamicMesh'], cwd=case.path,
                         stdout=open(case.file('log.moveDynamicMesh'), 'w'),
                         stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    log = open(case.file('log.moveDynamicMesh')).read()
    return case, log, rc


def pitchStaysValid(runDir, degrees, steps):
    """Valid at every step (checkMesh), and the last time reached."""
    case, log, rc = pitchCase(runDir, 'pitch%d' % degrees, degrees, steps)
    check(rc == 0, 'moveDynamicMesh failed:\n' + log[-2000:])
    check('mapping rotationAware' in log, 'not the rotation-aware map')
    q = checkMeshAllTimes(case)
    check(len(q) == steps + 1, 'checked %d times, expected %d'
          % (len(q), steps + 1))
    bad = [t for t, f in q.items() if not f['valid']]
    check(not bad, 'invalid meshes at times %s' % bad)
    last = q[case.times()[-1]]
    return '%+d deg in %d steps: valid at every step, at the end max ' \
        'non-orth %.1f, max skewness %.2f' \
        % (degrees, steps, last['maxNonOrth'], last['maxSkewness'])


@test
def aerofoil2D_barycentricMapFailsOnIt(runDir):
    """The failing class: with the paper's map alone (no rotation-aware
    fallback), 60 degrees in 20 steps stops (cells would invert in any
    number of sub-steps); without the mesh check it writes inverted
    cells."""
    case, log, rc = pitchCase(runDir, 'barycentric', 60, 20,
                              mapping='barycentric')
    check(rc != 0 and 'inverts cells of the mesh' in log,
          'the barycentric map should fail on this mesh:\n' + log[-1500:])
    reached = case.times()[-1]
    check(float(reached) < 1, 'reached %s' % reached)
    case, log, rc = pitchCase(runDir, 'barycentricUnchecked', 60, 20,
                              mapping='barycentric', check=False)
    check(rc == 0, 'moveDynamicMesh failed:\n' + log[-1500:])
    q = checkMeshAllTimes(case)['1']
    check(not q['valid'], 'the unchecked barycentric map should tangle')
    return 'barycentric map stops after %.0f deg; unchecked, at 60 deg ' \
        '%d negative cells, %d wrong faces' \
        % (60*float(reached), q['nNegative'], q['nWrongFaces'])


@test
def aerofoil2D_defaultFallsBackToRotationAware(runDir):
    """The default (barycentric map, rotation-aware where the mesh check
    refuses it) on the failing class, 60 degrees in 20 steps: valid at
    every step; the steps the paper's map carries are its own to the bit
    (the paper's map alone, run beside, until it stops); the others say
    they took the rotation-aware map."""
    case, log, rc = pitchCase(runDir, 'defaultFallback', 60, 20,
                              mapping=None)
    check(rc == 0, 'moveDynamicMesh failed:\n' + log[-2000:])
    check('mapping adaptive (barycentric; rotationAware where the mesh '
          'check refuses it)' in log,
          'the fallback is not announced:\n' + log[:3000])
    q = checkMeshAllTimes(case)
    check(len(q) == 21, 'checked %d times, expected 21' % len(q))
    bad = [t for t, f in q.items() if not f['valid']]
    check(not bad, 'invalid meshes at times %s' % bad)
    lines = stepLines(log)
    fellBack = [i for i, l in enumerate(lines) if 'rotation-aware (the' in l]
    check(fellBack and fellBack[0] > 0,
          'steps that fell back: %s (expected some, not the first)'
          % fellBack)

    paper, plog, prc = pitchCase(runDir, 'defaultFallbackPaper', 60, 20,
                                 mapping='barycentric')
    check(prc != 0, 'the paper\'s map alone should stop here')
    shared = [t for t in paper.times() if t != '0']
    check(shared, 'the paper\'s map wrote no step')
    for t in shared:
        check(np.all(case.points(t) == paper.points(t)),
              'time %s differs from the paper\'s map' % t)
    last = q[case.times()[-1]]
    return 'valid at 20 steps; %d step(s) rotation-aware from step %d, the ' \
        '%d before them the paper\'s map to the bit; at 60 deg max ' \
        'non-orth %.1f' % (len(fellBack), fellBack[0] + 1, len(shared),
                           last['maxNonOrth'])


@test
def aerofoil2D_rotationAwarePitch30In10Steps(runDir):
    return pitchStaysValid(runDir, 30, 10) + '; ' \
        + pitchStaysValid(runDir, -30, 10)


@test
def aerofoil2D_rotationAwarePitch60In20Steps(runDir):
    return pitchStaysValid(runDir, 60, 20)


@test
def aerofoil2D_rotationAwarePitch90In30Steps(runDir):
    return pitchStaysValid(runDir, 90, 30)


def pitchConditions(degrees):
    """Conditions of OpenFOAM's own (name: the entries of the pitch
    macro of aerofoil2D's pointDisplacement) that pitch the elements
    rigidly about the quarter chord, nose up, by degrees at t = 1."""
    omega = math.radians(degrees)
    return {
        'angularOscillatingDisplacement': """
        type            angularOscillatingDisplacement;
        axis            (0 0 -1);
        origin          (0.25 0 0);
        angle0          0;
        amplitude       %.17g;
        omega           %.17g;
        value           uniform (0 0 0);""" % (omega, 0.5*math.pi),
        'solidBodyMotionDisplacement': """
        type            solidBodyMotionDisplacement;
        solidBodyMotionFunction rotatingMotion;
        origin          (0.25 0 0);
        axis            (0 0 -1);
        omega           %.17g;
        value           uniform (0 0 0);""" % omega,
        'timeVaryingMappedFixedValue': """
        type            timeVaryingMappedFixedValue;
        mapMethod       nearest;
        offset          (0 0 0);
        value           uniform (0 0 0);""",
    }


def writePitchBoundaryData(case, patches, degrees, steps):
    """timeVaryingMappedFixedValue's data: the patch points and their
    displacement, pitched by degrees t, at every step time t, in
    constant/boundaryData/<patch>/<time>/pointDisplacement."""
    def writeList(path, vectors):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w') as f:
            f.write('%d\n(\n' % len(vectors))
            f.writelines('(%.17g %.17g %.17g)\n' % tuple(x)
                         for x in vectors)
            f.write(')\n')

    omega = math.radians(degrees)
    p0 = case.points()
    for patch in patches:
        labels = readPatchPointLabels(case, patch)
        data = case.file('constant', 'boundaryData', patch)
        writeList(os.path.join(data, 'points'), p0[labels])
        rel = p0[labels] - np.array([0.25, 0, 0])
        for i in range(steps + 1):
            t = float(i)/steps
            R = rotationMatrix((0, 0, -1), omega*t)
            writeList(os.path.join(data, '%g' % t, 'pointDisplacement'),
                      rel @ R.T - rel)


@test
def aerofoil2D_rotationAwareWithOpenFOAMConditions(runDir):
    """The rotation-aware map sees the boundary's motion, not the condition
    that prescribes it: the aerofoil pitched 30 degrees in 10 steps by
    OpenFOAM's angularOscillatingDisplacement, solidBodyMotionDisplacement
    (rotatingMotion) and timeVaryingMappedFixedValue, in place of our
    affineMotionDisplacement. Each valid at every step (checkMesh), its
    body points where the rotation puts them, and its final mesh the
    affine condition's to round-off (a fixed graph maps from points0)."""
    degrees, steps = 30, 10
    ref, log, rc = pitchCase(runDir, 'conditions-affine', degrees, steps)
    check(rc == 0, 'moveDynamicMesh failed:\n' + log[-2000:])
    pRef = ref.points('1')
    p0 = ref.points()
    chord = np.ptp(p0[:, 0])
    body = np.concatenate([readPatchPointLabels(ref, 'aerofoil'),
                           readPatchPointLabels(ref, 'flap')])
    R = rotationMatrix((0, 0, -1), math.radians(degrees))
    origin = np.array([0.25, 0, 0])
    expected = (p0[body] - origin) @ R.T + origin
    err = np.abs(pRef[body] - expected).max()
    check(err < 1e-12*chord, 'affine condition off the rotation by %g' % err)

    out = []
    for name, entry in pitchConditions(degrees).items():
        case = newCase('aerofoil2D', runDir, 'conditions-' + name)
        writePitchBoundaryData(case, ['aerofoil', 'flap'], degrees, steps)
        text = open(case.file('0', 'pointDisplacement')).read()
        text = re.sub(r'pitch\s*\{[^}]*\}', 'pitch\n{' + entry + '\n}',
                      text, count=1)
        case.write('0/pointDisplacement', text)
        case.set('system/controlDict', 'deltaT', '%.17g' % (1.0/steps))
        case.set('constant/dynamicMeshDict', 'motionSolverLibs',
                 '(delaunayGraphMotion fvMotionSolvers)')
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/mapping', 'rotationAware')
        log = case.run('moveDynamicMesh')
        check('mapping rotationAware' in log, 'not the rotation-aware map')
        q = checkMeshAllTimes(case)
        check(len(q) == steps + 1, '%s: checked %d times, expected %d'
              % (name, len(q), steps + 1))
        bad = [t for t, f in q.items() if not f['valid']]
        check(not bad, '%s: invalid meshes at times %s' % (name, bad))
        p1 = case.points('1')
        errBody = np.abs(p1[body] - expected).max()
        check(errBody < 1e-9*chord, '%s: body points %g off the rotation'
              % (name, errBody))
        diff = np.abs(p1 - pRef).max()
        check(diff < 1e-9*chord, '%s: final mesh %g from the affine '
              'condition\'s' % (name, diff))
        out.append('%s %.1e' % (name, diff/chord))
    return 'valid at every step, final mesh equal to the affine ' \
        'condition\'s to (of the chord): ' + ', '.join(out)


def wingBase(runDir):
    """The flexibleWing tutorial's mesh, made once as its Allrun -test makes
    it: a NACA 0012 wing (sharp trailing edge) of span 8 chords, root on a
    symmetry plane, snappyHexMesh with 3 prism layers on the wing."""
    if 'wing3D' not in BASE:
        src = os.path.join(HERE, '..', '..', 'tutorials', 'flexibleWing')
        dst = os.path.join(runDir, 'base-wing3D')
        shutil.rmtree(dst, ignore_errors=True)
        shutil.copytree(src, dst)
        case = Case(dst)
        shutil.rmtree(case.file('0'), ignore_errors=True)
        shutil.copytree(case.file('0.orig'), case.file('0'))
        os.makedirs(case.file('constant', 'triSurface'), exist_ok=True)
        subprocess.check_call(
            [sys.executable, os.path.join(os.path.dirname(AEROFOIL_GEO),
                                          'wingStl.py'),
             '-span', '8', '-o', 'constant/triSurface/wing.stl'],
            cwd=dst, stdout=subprocess.DEVNULL)
        case.run('surfaceFeatureExtract')
        for name, old, new in [
                ('blockMeshDict', '(16 28 32)', '(8 14 16)'),
                ('snappyHexMeshDict', 'level       (3 3);',
                 'level       (2 2);')]:
            text = open(case.file('system', name)).read()
            check(old in text, 'flexibleWing %s: no %s' % (name, old))
            case.write('system/' + name, text.replace(old, new))
        case.run('blockMesh')
        case.run('snappyHexMesh', '-overwrite')
        for f in os.listdir(case.file('constant', 'polyMesh')):
            if 'Level' in f or f in ['refinementHistory', 'surfaceIndex']:
                os.remove(case.file('constant', 'polyMesh', f))
        BASE['wing3D'] = dst
    return BASE['wing3D']


def pitchedWing(runDir, name, writeEvery, entries):
    """A copy of the wing (wingBase) as runDir/name, the wing pitched
    rigidly 30 degrees about its quarter-chord line in 15 steps (an
    affineMotionDisplacement), written every writeEvery steps, the
    controlDict's entries set, no graph written; a variant's coefficients
    set and its suffix on the name"""
    if VARIANT:
        name += '-' + VARIANT['suffix']
    dst = os.path.join(runDir, name)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(wingBase(runDir), dst)
    case = Case(dst)
    text = open(case.file('0', 'pointDisplacement')).read()
    text = re.sub(r'wing\s*\{.*?\n    \}', """wing
    {
        type            affineMotionDisplacement;
        origin          (0.25 0 0);
        axis            (0 0 -1);
        angle           table ((0 0) (1 30));
        value           uniform (0 0 0);
    }""", text, count=1, flags=re.S)
    check('affineMotionDisplacement' in text, 'wing entry not replaced')
    case.write('0/pointDisplacement', text)
    for entry, value in [('deltaT', '%.17g' % (1.0/15)), ('endTime', '1'),
                         ('writeInterval', str(writeEvery)),
                         ('writeControl', 'timeStep')] + entries:
        case.set('system/controlDict', entry, value)
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/writeGraph', 'false')
    for entry, value in VARIANT.get('coeffs', []):
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/' + entry, value)
    return case


@test
def wing3D_rotationAwarePitch30In15Steps(runDir):
    """A 3D wing with a sharp trailing edge and prism layers (the
    flexibleWing tutorial's snappyHexMesh mesh, coarse), pitched rigidly
    30 degrees about its quarter-chord line in 15 steps, the root sliding
    on its symmetry plane, graph fixed: valid at every step (checkMesh),
    the wing where the rotation puts it. The paper's map on the same
    motion is reported beside it."""
    out = []
    for mapping in ['rotationAware', 'barycentric']:
        case = pitchedWing(runDir, 'wing3D-pitch30-' + mapping, 1,
                           [('writeFormat', 'ascii'),
                            ('writePrecision', '17')])
        dst = case.path
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/mapping', mapping)
        rc = subprocess.call(['moveDynamicMesh'], cwd=dst,
                             stdout=open(case.file('log.moveDynamicMesh'),
                                         'w'),
                             stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL)
        log = open(case.file('log.moveDynamicMesh')).read()
        q = checkMeshAllTimes(case, allGeometry=True)
        reached = case.times()[-1]
        last = q[reached]
        if mapping == 'barycentric':
            out.append('barycentric: %s, at %.0f deg max non-orth %.1f, '
                       'min determinant %.3g'
                       % ('valid at every step' if rc == 0 else
                          'stops after %s' % reached,
                          30*float(reached), last['maxNonOrth'],
                          last['minDeterminant']))
            continue
        check(rc == 0, 'moveDynamicMesh failed:\n' + log[-2000:])
        check('mapping rotationAware' in log, 'not the rotation-aware map')
        check(len(q) == 16, 'checked %d times, expected 16' % len(q))
        bad = [t for t, f in q.items() if not f['valid']]
        check(not bad, 'invalid meshes at times %s' % bad)
        p0, p1 = case.points(), case.points(reached)
        wing = readPatchPointLabels(case, 'wing')
        R = rotationMatrix((0, 0, -1), math.radians(30))
        o = np.array([0.25, 0, 0])
        err = np.abs(p1[wing] - ((p0[wing] - o) @ R.T + o)).max()
        check(err < 1e-12*8, 'wing points %g off the rotation' % err)
        out.append('rotation-aware: valid at every step, at 30 deg max '
                   'non-orth %.1f (%.1f at 0), min determinant %.3g (%.3g)'
                   % (last['maxNonOrth'], q['0']['maxNonOrth'],
                      last['minDeterminant'], q['0']['minDeterminant']))
    return '; '.join(out)


@test
@variants('distributedGraph')
def wing3D_repairedGraphParallelMatchesSerial(runDir):
    """The wing pitched 30 degrees in 15 steps with the default map: the
    graph on points0 inverts at some elements, and is repaired there (the
    points they hold located anew in a local graph) instead of rebuilt
    whole; on 2 processors the repairs are the serial run's and so are the
    points, to 1e-15 of the chord, every written mesh valid"""
    cases = {}
    for label in ('serial', 'parallel'):
        case = pitchedWing(runDir, 'wing3D-repair-' + label, 5,
                           [('writeFormat', 'binary')])
        if label == 'parallel':
            decompose(case, 2, 'n (2 1 1);')
            log = case.run('moveDynamicMesh', np_=2)
            case.run('reconstructPar')
        else:
            log = case.run('moveDynamicMesh')
        repairs = re.findall(r'repaired at time (\S+) \((\d+) points', log)
        check(repairs, '%s: no repair:\n%s' % (label, log[-2000:]))
        cases[label] = (case, repairs, log)
    log = cases['parallel'][2]
    distributed = VARIANT.get('suffix') == 'distributedGraph'
    shares = re.findall(r'distributed, largest share (\d+) vertices', log)
    check(bool(shares) == distributed,
          'distributed graph %s, but the log says %s'
          % (distributed, shares or 'a replicated one'))
    # The rigid pitch blends nothing: a distributed graph's steps of a kept
    # graph take the halo's values alone
    halos = re.findall(r'control halo .*? \((\d+) of (\d+) values\)', log)
    check(bool(halos) == distributed, 'halo steps %s' % halos)
    serial, parallel = cases['serial'][0], cases['parallel'][0]
    # A distributed graph's processors locate their points in their shares
    # and may choose another of the elements around a vertex for a point
    # on it (a wall point, on its control point): its weights the same, the
    # count of points located anew may differ (1 against 2 here)
    same = (lambda r: [t for t, n in r]) if distributed else (lambda r: r)
    check(same(cases['serial'][1]) == same(cases['parallel'][1]),
          'repairs differ: serial %s, parallel %s'
          % (cases['serial'][1], cases['parallel'][1]))
    times = [t for t in serial.times() if float(t) > 0]
    check(parallel.times() == serial.times(), 'times %s, %s'
          % (serial.times(), parallel.times()))
    for t in times:
        checkMesh(serial, t)
    apart = max(np.abs(parallel.points(t) - serial.points(t)).max()
                for t in times)
    check(apart < 1e-15, 'parallel differs from serial by %.3g' % apart)
    made = sorted(set(cases['serial'][1]), key=lambda r: float(r[0]))
    return ('%d repair(s) (%s), each kept while valid; valid at %d written '
            'times; 2 processors to %.2g%s'
            % (len(made), ', '.join('at t = %s, %s points' % r for r in made),
               len(times), apart,
               '; largest share %s vertices, %d halo step(s) of at most %d '
               'of %s values' % (max(shares, key=int), len(halos),
                                 max(int(a) for a, b in halos), halos[0][1])
               if halos else ''))


@test
def aerofoil2D_qualityTable(runDir):
    """checkMesh figures at 0, 30, 60, 90, 120 degrees (3 degrees a step):
    the default (the barycentric map, rotation-aware where the check
    refuses it), both maps (the barycentric one without the mesh check, the
    paper's method, since with it it stops), displacementLaplacian and a
    rigid near-wall zone (OpenFOAM's sixDoF solver's blend); a markdown
    table in runDir/aerofoil2D-quality.md."""
    angles = [0, 30, 60, 90, 120]
    runs = [
        ('default (adaptive: barycentric, rotation-aware where refused)',
         dict(mapping=None)),
        ('rotation-aware map', dict(mapping='rotationAware')),
        ('barycentric map (paper, checkMeshMotion false)',
         dict(mapping='barycentric', check=False)),
        ('displacementLaplacian', dict(solver='displacementLaplacian')),
        # A rigid near-wall zone, as OpenFOAM's sixDoF solver blends it
        ('rigid near-wall zone (sixDoFRigidBodyMotion, inner 0.3, '
         'outer 2.5 chords)',
         dict(solver='sixDoFRigidBodyMotion',
              extra=dict(innerDistance=0.3, outerDistance=2.5))),
    ]
    rows = []
    results = {}
    for name, kw in runs:
        case, log, rc = pitchCase(runDir, 'table-' + re.sub(r'\W', '', name),
                                  120, 40, **kw)
        if rc != 0 and re.search(r'Unknown (motionSolver|solver) type',
                                 log):
            # A build of OpenFOAM without that solver's library (v1912 and
            # v2412 word it differently)
            rows.append('| %s | | (not in this OpenFOAM build) | | | |'
                        % name)
            continue
        q = checkMeshAllTimes(case, allGeometry=True) if case.times() else {}
        byAngle = {}
        for t, f in q.items():
            byAngle[round(120*float(t))] = f
        results[name] = byAngle
        for a in angles:
            f = byAngle.get(a)
            if f is None:
                rows.append('| %s | %d | (run stopped) | | | |' % (name, a))
                continue
            rows.append('| %s | %d | %.1f | %.2f | %.3g | %s |' % (
                name, a, f['maxNonOrth'], f['maxSkewness'],
                f['minDeterminant'] if f['minDeterminant'] is not None
                else float('nan'),
                'valid' if f['valid'] else
                '%d negative cells, %d wrong faces'
                % (f['nNegative'], f['nWrongFaces'])))
    table = '| solver | pitch (deg) | max non-orth | max skewness | ' \
        'min determinant | cells |\n|---|---|---|---|---|---|\n' \
        + '\n'.join(rows) + '\n'
    with open(os.path.join(runDir, 'aerofoil2D-quality.md'), 'w') as f:
        f.write(table)
    print(table)
    default = 'default (adaptive: barycentric, rotation-aware where refused)'
    for name in ['rotation-aware map', default]:
        for a in [30, 60, 90]:
            check(a in results[name] and results[name][a]['valid'],
                  '%s invalid at %d deg' % (name, a))
    return 'table in ' + os.path.join(runDir, 'aerofoil2D-quality.md')
