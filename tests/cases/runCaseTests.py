#!/usr/bin/python3
"""
Case tests of displacementDelaunayGraph: OpenFOAM's own applications
(moveDynamicMesh, pimpleFoam, checkMesh, decomposePar, reconstructPar) on a
small 2D case (box2D: square body in a square far field, blockMesh, one cell
thick) and a small 3D case (sphere3D: sphere in a cube, gmsh tetrahedra),
with the solver selected in constant/dynamicMeshDict.

Every test asserts numbers: checkMesh figures, exact return of the points,
the affine invariant, serial == parallel, the error messages.

    tests/cases/runCaseTests.py [-k regex] [--run DIR] [--sanitize LIBDIR]

Needs the environment of etc/bashrc and the built library. Prints a line per
test and closes with 'N passed, N failed'; exits non-zero on a failure.
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import traceback

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

sys.path.insert(0, os.path.join(HERE, '..', '..', 'bin'))
import foamFiles                                    # noqa: E402

TESTS = []

AEROFOIL_GEO = os.path.join(HERE, '..', '..', 'tutorials', 'resources',
                            'aerofoilGeo.py')

# Set by --sanitize LIBDIR: OpenFOAM's serial applications run with the
# library built with AddressSanitizer and UndefinedBehaviorSanitizer
SANITIZE = {}


def test(fn):
    TESTS.append(fn)
    return fn


class Failure(Exception):
    pass


class Skipped(Exception):
    """What a test needs is missing from this OpenFOAM build: not run, and
    not counted as passed"""
    pass


def check(cond, msg):
    if not cond:
        raise Failure(msg)


# ----------------------------------------------------------------- running

class Case:
    """A case directory and the applications run in it."""

    def __init__(self, path):
        self.path = path

    def run(self, app, *args, np_=1, fail=False, log=None):
        cmd = [app] + list(args)
        if np_ > 1:
            cmd = ['mpirun', '--allow-run-as-root', '--oversubscribe',
                   '-np', str(np_)] + cmd + ['-parallel']
        name = log or 'log.' + app + ('.par' if np_ > 1 else '')
        env = dict(os.environ)
        if SANITIZE and np_ == 1:
            # Alltest -sanitize: the sanitized library, preloaded runtimes
            env['LD_PRELOAD'] = SANITIZE['preload']
            env['LD_LIBRARY_PATH'] = SANITIZE['libdir'] + ':' \
                + env.get('LD_LIBRARY_PATH', '')
            env['ASAN_OPTIONS'] = 'detect_leaks=0:abort_on_error=1'
            env['UBSAN_OPTIONS'] = 'halt_on_error=1:print_stacktrace=1'
        with open(os.path.join(self.path, name), 'w') as out:
            rc = subprocess.call(cmd, cwd=self.path, stdout=out,
                                 stderr=subprocess.STDOUT,
                                 stdin=subprocess.DEVNULL, env=env)
        text = open(os.path.join(self.path, name)).read()
        if fail:
            check(rc != 0, '%s should have failed' % ' '.join(cmd))
        else:
            check(rc == 0, '%s failed (exit %d), see %s:\n%s'
                  % (' '.join(cmd), rc, os.path.join(self.path, name),
                     text[-3000:]))
        return text

    def file(self, *parts):
        return os.path.join(self.path, *parts)

    def set(self, dictFile, entry, value):
        subprocess.check_call(
            ['foamDictionary', '-entry', entry, '-set', value, dictFile],
            cwd=self.path, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)

    def write(self, relPath, text):
        with open(self.file(relPath), 'w') as f:
            f.write(text)

    def points(self, time_='constant'):
        return readPoints(self.file(time_, 'polyMesh', 'points'))

    def times(self):
        out = []
        for d in os.listdir(self.path):
            try:
                out.append((float(d), d))
            except ValueError:
                pass
        return [d for _, d in sorted(out)]


def readPoints(path):
    """Points of a pointField file (17 digits or binary: exact)."""
    try:
        return foamFiles.readPoints(path)
    except foamFiles.FoamFileError as e:
        raise Failure(str(e))


def readPatchFaces(case, patch):
    """Faces of a patch as point label lists (boundary and faces files)."""
    boundary = open(case.file('constant', 'polyMesh', 'boundary')).read()
    m = re.search(patch + r'\s*\{[^}]*?nFaces\s+(\d+);[^}]*?startFace\s+(\d+);',
                  boundary)
    check(m is not None, 'patch %s not found' % patch)
    nFaces, start = int(m.group(1)), int(m.group(2))
    faces = foamFiles.readFaces(case.file('constant', 'polyMesh', 'faces'))
    return faces[start:start + nFaces]


def readPatchPointLabels(case, patch):
    """Mesh point labels of a patch."""
    labels = set()
    for f in readPatchFaces(case, patch):
        labels.update(f)
    return np.array(sorted(labels))


def checkMesh(case, time_):
    """checkMesh figures of one time; asserts a valid mesh."""
    text = case.run('checkMesh', '-time', time_, log='log.checkMesh.' + time_)

    def fig(pattern, default=None):
        m = re.search(pattern.replace('NUM', r'([-+]?\d[\d.]*(?:[eE][-+]?\d+)?)'),
                      text)
        return float(m.group(1).rstrip('.')) if m else default

    q = {
        'maxNonOrth': fig(r'Mesh non-orthogonality Max: NUM'),
        'maxSkewness': fig(r'Max skewness = NUM'),
        'minVolume': fig(r'Min volume = NUM'),
        'maxAspectRatio': fig(r'Max aspect ratio = NUM'),
        'minDeterminant': fig(r'Minimum determinant = NUM',
                              fig(r'Cell determinant \(wellposedness\) : '
                                  r'minimum: NUM')),
    }
    check('negative cell volume' not in text
          and 'negative face area' not in text,
          'negative volumes at time %s:\n%s' % (time_, text[-2000:]))
    check('incorrectly oriented' not in text,
          'wrongly oriented faces at time %s:\n%s' % (time_, text[-2000:]))
    check(q['minVolume'] is not None and q['minVolume'] > 0,
          'min volume %s at time %s' % (q['minVolume'], time_))
    return q


# ------------------------------------------------------------------ meshes

BASE = {}


def baseCase(name, runDir):
    """The mesh of a test case, made once (blockMesh or gmsh + gmshToFoam)."""
    if name not in BASE:
        dst = os.path.join(runDir, 'base-' + name)
        shutil.rmtree(dst, ignore_errors=True)
        shutil.copytree(os.path.join(HERE, name), dst)
        case = Case(dst)
        if os.path.exists(case.file('system', 'blockMeshDict')):
            case.run('blockMesh')
        elif os.path.exists(case.file('aerofoil.cfg')):
            # Multi-element aerofoil with gmsh's boundary-layer field
            subprocess.check_call(
                [sys.executable, AEROFOIL_GEO, 'aerofoil.cfg',
                 '-o', 'aerofoil.geo'], cwd=dst, stdout=subprocess.DEVNULL)
            subprocess.check_call(['gmsh', '-3', 'aerofoil.geo', '-o',
                                   'aerofoil.msh'],
                                  cwd=dst, stdout=subprocess.DEVNULL)
            case.run('gmshToFoam', 'aerofoil.msh')
            case.run('changeDictionary')
        else:
            geo = name + '.geo'
            subprocess.check_call(['gmsh', '-3', geo, '-o', name + '.msh'],
                                  cwd=dst, stdout=subprocess.DEVNULL)
            case.run('gmshToFoam', name + '.msh')
        BASE[name] = dst
    return BASE[name]


# Coefficients set in every new case, and the suffix of its name (the
# variants of the invariants: the rotation-aware map, a scaled graph)
VARIANT = {}


def newCase(name, runDir, label):
    base = baseCase(name, runDir)
    if VARIANT:
        label += '-' + VARIANT['suffix']
    dst = os.path.join(runDir, name + '-' + label)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(base, dst)
    case = Case(dst)
    for entry, value in VARIANT.get('coeffs', []):
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/' + entry, value)
    return case


def withCoeffs(suffix, coeffs, fn):
    """Test fn again with the coefficients [(entry, value)] in every case"""
    def variant(runDir):
        VARIANT.update(suffix=suffix, coeffs=coeffs)
        try:
            return fn(runDir)
        finally:
            VARIANT.clear()
    variant.__name__ = fn.__name__ + '_' + suffix
    return variant


# The variants of the invariants' tests: the coefficients each sets in
# every case of the test. A scaled graph (graphScale, its factors unequal
# so that the invariants see it, the 2D box's normal z allowed) and the
# rotation-aware map, which fits its gradients in the scaled coordinates
GRAPH_SCALE = '(1 0.3 0.5)'
VARIANT_COEFFS = {
    'graphScale': [('graphScale', GRAPH_SCALE)],
    'graphScaleRotationAware': [('graphScale', GRAPH_SCALE),
                                ('mapping', 'rotationAware')],
    'rotationAware': [('mapping', 'rotationAware')],
}


def variants(*names):
    """The test runs again with each of the named coefficient sets
    (VARIANT_COEFFS), after every plain test"""
    def mark(fn):
        for name in names:
            check(name in VARIANT_COEFFS, 'no variant ' + name)
        fn.variants = names
        return fn
    return mark


def overlayCase(name, runDir, label, overlay):
    """A new case of mesh name with the files of tests/cases/overlay on it
    (the fields and dictionaries of a flow solver)."""
    case = newCase(name, runDir, label)
    for sub in ['0', 'constant', 'system']:
        for f in os.listdir(os.path.join(HERE, overlay, sub)):
            shutil.copy(os.path.join(HERE, overlay, sub, f),
                        case.file(sub, f))
    return case


def stepLines(text):
    return re.findall(r'^displacementDelaunayGraph: graph .*$', text, re.M)


ANGULAR = """
    {{
        type            angularOscillatingDisplacement;
        axis            {axis};
        origin          {origin};
        angle0          0;
        amplitude       {amp};
        omega           6.283185307179586;
        value           uniform (0 0 0);
    }}
"""


def rotationMatrix(axis, angle):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle)*K + (1 - math.cos(angle))*K @ K


# ------------------------------------------------------------------- tests

def outAndBack(runDir, name, body):
    """Body out and back (table to exactly zero at t = 1), graph fixed."""
    case = newCase(name, runDir, 'outAndBack')
    log = case.run('moveDynamicMesh')
    lines = stepLines(log)
    check(len(lines) == 4, 'expected 4 step log lines, got %d' % len(lines))
    check('1 sub-step(s) (1 build(s),' in lines[0], lines[0])
    check(all('(0 build(s),' in l for l in lines[1:]),
          'fixed graph rebuilt: ' + '\n'.join(lines))

    p0 = case.points()
    for t in ['0.25', '0.5', '0.75']:
        checkMesh(case, t)
    pHalf = case.points('0.5')
    check(np.abs(pHalf - p0).max() > 0.1, 'the mesh did not move')

    # Body points moved exactly as prescribed
    bodyPts = readPatchPointLabels(case, body)
    expected = np.array([0.3, 0.2, 0.1 if name == 'sphere3D' else 0.0])
    err = np.abs(pHalf[bodyPts] - p0[bodyPts] - expected).max()
    check(err < 1e-14, 'body points off their prescribed motion by %g' % err)

    p1 = case.points('1')
    nDiff = int(np.sum(np.any(p1 != p0, axis=1)))
    check(nDiff == 0, '%d points differ from the original after the full '
          'oscillation (graphUpdate fixed must return bit for bit)' % nDiff)
    return 'checkMesh OK at 3 times; returned bit for bit'


@test
@variants('graphScale', 'rotationAware')
def box2D_fixedGraphReturnsBitForBit(runDir):
    return outAndBack(runDir, 'box2D', 'body')


@test
@variants('graphScale', 'rotationAware')
def sphere3D_fixedGraphReturnsBitForBit(runDir):
    return outAndBack(runDir, 'sphere3D', 'sphere')


def affineRotation(runDir, name, patches, axis, origin, graphUpdate='fixed'):
    """Every boundary rotates rigidly: the inside must rotate exactly."""
    case = newCase(name, runDir, 'affine-' + graphUpdate)
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/graphUpdate', graphUpdate)
    pd = open(case.file('0', 'pointDisplacement')).read()
    for patch in patches:
        pd = re.sub(r'(\n    %s\n)    \{.*?\n    \}\n' % patch,
                    r'\1' + ANGULAR.format(axis=axis, origin=origin,
                                           amp=0.6).replace('\\', r'\\')[1:],
                    pd, flags=re.S)
    case.write('0/pointDisplacement', pd)
    case.set('system/controlDict', 'endTime', '0.5')
    log = case.run('moveDynamicMesh')
    check(len(stepLines(log)) == 2, 'expected 2 step log lines')

    p0 = case.points()
    o = np.array([float(v) for v in origin.strip('()').split()])
    ax = [float(v) for v in axis.strip('()').split()]
    L = np.abs(p0).max()
    err = 0
    for t in [0.25, 0.5]:
        p = case.points('%g' % t)
        R = rotationMatrix(ax, 0.6*math.sin(2*math.pi*t))
        expected = (p0 - o) @ R.T + o
        err = max(err, np.abs(p - expected).max()/L)
        checkMesh(case, '%g' % t)
    check(err < 1e-12, 'affine invariant: max error %.3g of the domain size'
          % err)
    return 'rotation (%s) reproduced to %.2g of the domain size' \
        % (graphUpdate, err)


@test
@variants('graphScale', 'graphScaleRotationAware', 'rotationAware')
def box2D_affineMotionIsExactInside(runDir):
    return affineRotation(runDir, 'box2D', ['body', 'farField'],
                          '(0 0 1)', '(0.1 -0.2 0)')


@test
@variants('rotationAware')
def sphere3D_affineMotionIsExactInside(runDir):
    return affineRotation(runDir, 'sphere3D', ['sphere', 'farField'],
                          '(1 2 3)', '(0.1 -0.2 0.3)')


def decompose(case, nProcs, coeffs=None, method='simple'):
    """decomposePar with a decomposeParDict of nProcs subdomains (simple
    (nProcs 1 1) unless coeffs and method say otherwise)"""
    case.write('system/decomposeParDict', """FoamFile
{
    version 2.0; format ascii; class dictionary; object decomposeParDict;
}
numberOfSubdomains %d;
method %s;
coeffs { %s }
""" % (nProcs, method, coeffs or 'n (%d 1 1);' % nProcs))
    case.run('decomposePar')


def parallelMatchesSerial(runDir, name, method, coeffs, nProcs=2,
                          corners=False, bodyCondition=None):
    """Decomposed runs give the serial points (reconstructPar)."""
    label = '%s%d%s%s' % (method, nProcs, '-corners' if corners else '',
                          '-body' if bodyCondition else '')
    serial = newCase(name, runDir, 'serial-' + label)
    par = newCase(name, runDir, 'parallel-' + label)
    for case in (serial, par):
        case.set('system/controlDict', 'endTime', '0.5')
        if bodyCondition:
            pd = open(case.file('0', 'pointDisplacement')).read()
            pd = re.sub(r'(\n    (body|sphere)\n)    \{.*?\n    \}\n',
                        r'\1' + bodyCondition, pd, flags=re.S)
            case.write('0/pointDisplacement', pd)
        if corners:
            # Only the body and the far field's corners: most processors
            # hold no control point
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs/cornerPointPatches',
                     '(farField)')
    slog = serial.run('moveDynamicMesh')
    nSub = max(int(v) for v in re.findall(r'(\d+) sub-step\(s\)', slog))

    decompose(par, nProcs, coeffs, method)
    log = par.run('moveDynamicMesh', np_=nProcs)
    check(len(stepLines(log)) == 2, 'expected 2 step lines in parallel')
    check(re.findall(r'(\d+) sub-step', log) == re.findall(r'(\d+) sub-step',
                                                            slog),
          'parallel sub-stepped unlike serial')
    par.run('reconstructPar')

    worst = 0
    for t in ['0.25', '0.5']:
        ps, pp = serial.points(t), par.points(t)
        check(ps.shape == pp.shape, 'point counts differ')
        worst = max(worst, np.abs(ps - pp).max()/np.abs(ps).max())
    check(worst < 1e-12, 'parallel differs from serial by %.3g' % worst)
    checkMesh(par, '0.5')
    return '%d processors (%s%s) match serial to %.2g (%d sub-steps)' \
        % (nProcs, method, ', corners only' if corners else '', worst, nSub)


@test
@variants('graphScale', 'rotationAware')
def box2D_parallelMatchesSerial(runDir):
    return parallelMatchesSerial(runDir, 'box2D', 'simple', 'n (2 1 1);')


@test
@variants('rotationAware')
def sphere3D_parallelMatchesSerial(runDir):
    return parallelMatchesSerial(runDir, 'sphere3D', 'hierarchical',
                                 'n (1 2 1); order xyz;')


AFFINE = """
    {
        type            affineMotionDisplacement;
        origin          (0.1 -0.2 0.3);
        axis            (1 2 3);
        angle           table ((0 0) (1 40));
        scale           table ((0 (1 1 1)) (1 (1.3 0.8 1.1)));
        translation     table ((0 (0 0 0)) (1 (0.2 -0.1 0.3)));
        value           uniform (0 0 0);
    }
"""


@test
@variants('graphScale', 'graphScaleRotationAware', 'rotationAware')
def sphere3D_generalAffineMotionIsExactInside(runDir):
    """Stretch, rotation and translation of the whole boundary
    (affineMotionDisplacement): the inside follows exactly."""
    case = newCase('sphere3D', runDir, 'generalAffine')
    pd = open(case.file('0', 'pointDisplacement')).read()
    for patch in ['sphere', 'farField']:
        pd = re.sub(r'(\n    %s\n)    \{.*?\n    \}\n' % patch,
                    r'\1' + AFFINE[1:], pd, flags=re.S)
    case.write('0/pointDisplacement', pd)
    case.set('system/controlDict', 'endTime', '0.5')
    case.run('moveDynamicMesh')

    p0 = case.points()
    o = np.array([0.1, -0.2, 0.3])
    L = np.abs(p0).max()
    err = 0
    for t in [0.25, 0.5]:
        R = rotationMatrix([1, 2, 3], math.radians(40*t))
        S = np.diag(1 + t*(np.array([1.3, 0.8, 1.1]) - 1))
        T = t*np.array([0.2, -0.1, 0.3])
        expected = (p0 - o) @ (R @ S).T + o + T
        err = max(err, np.abs(case.points('%g' % t) - expected).max()/L)
        checkMesh(case, '%g' % t)
    check(err < 1e-12, 'affine invariant: max error %.3g' % err)
    return 'stretch + rotation + translation reproduced to %.2g' % err


@test
@variants('rotationAware')
def sphere3D_subSteppedParallelMatchesSerial(runDir):
    """A large turn of the body in one step: sub-steps and rebuilt graphs,
    decided alike on every processor."""
    return parallelMatchesSerial(runDir, 'sphere3D', 'simple', 'n (2 2 1);',
                                 nProcs=4, bodyCondition="""    {
        type            affineMotionDisplacement;
        origin          (0 0 0);
        axis            (0 0 1);
        angle           table ((0 0) (0.25 45));
        value           uniform (0 0 0);
    }
""")


def graphBuilds(log):
    return sum(int(n) for n in re.findall(r'\((\d+) build\(s\)', log))


@test
def sphere3D_graphInversionMeshDecides(runDir):
    """graphInversion meshDecides: the body turned 40 deg and back in 24
    steps, graph fixed. Where the graph on points0 inverts, its map is
    kept if the moved mesh passes the check: fewer graphs than subStep,
    every mesh valid, back at zero bit for bit, 2 processors as serial."""
    turn = """    {
        type            affineMotionDisplacement;
        origin          (0 0 0);
        axis            (0.3 0.4 1);
        angle           table ((0 0) (0.5 40) (1 0));
        value           uniform (0 0 0);
    }
"""
    cases = {}
    for policy in ['subStep', 'meshDecides', 'meshDecidesPar']:
        case = newCase('sphere3D', runDir, 'graphInversion-' + policy)
        case.set('system/controlDict', 'deltaT', '%.17g' % (1/24))
        case.set('system/controlDict', 'writeInterval', '4')
        pd = open(case.file('0', 'pointDisplacement')).read()
        pd = re.sub(r'(\n    (body|sphere)\n)    \{.*?\n    \}\n',
                    r'\1' + turn, pd, flags=re.S)
        case.write('0/pointDisplacement', pd)
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/graphInversion',
                 policy.replace('Par', ''))
        cases[policy] = case

    logs = {p: cases[p].run('moveDynamicMesh')
            for p in ['subStep', 'meshDecides']}
    par = cases['meshDecidesPar']
    decompose(par, 2)
    logs['meshDecidesPar'] = par.run('moveDynamicMesh', np_=2)
    par.run('reconstructPar')

    nKept = len(re.findall(r'element\(s\) inverted, the mesh valid',
                           logs['meshDecides']))
    check(nKept > 0, 'the graph never inverted: the test shows nothing')
    check('element(s) inverted' not in logs['subStep'],
          'subStep kept an inverted graph')
    builds = {p: graphBuilds(logs[p]) for p in logs}
    check(builds['meshDecides'] < builds['subStep'],
          'meshDecides built %(meshDecides)d graphs, subStep %(subStep)d'
          % builds)
    check(stepLines(logs['meshDecidesPar']) and
          [l.split(';')[0] for l in stepLines(logs['meshDecidesPar'])]
          == [l.split(';')[0] for l in stepLines(logs['meshDecides'])],
          'parallel decided unlike serial')

    quality = {}
    for p in ['subStep', 'meshDecides']:
        figs = checkMeshAllTimes(cases[p])
        check(len(figs) >= 6 and all(f['valid'] for f in figs.values()),
              '%s: an invalid mesh among %s' % (p, sorted(figs)))
        quality[p] = max(f['maxNonOrth'] for f in figs.values())

    p0 = cases['meshDecides'].points()
    p1 = cases['meshDecides'].points('1')
    nDiff = int(np.sum(np.any(p1 != p0, axis=1)))
    check(nDiff == 0, '%d points not back at zero bit for bit' % nDiff)
    worst = 0
    for t in cases['meshDecides'].times()[1:]:
        ps, pp = cases['meshDecides'].points(t), par.points(t)
        worst = max(worst, np.abs(ps - pp).max())
    check(worst == 0, 'parallel differs from serial by %.3g' % worst)
    return ('%d steps kept an inverted graph; graphs built %d (subStep %d); '
            'max non-orth %.1f (subStep %.1f); back bit for bit; 2 '
            'processors equal serial'
            % (nKept, builds['meshDecides'], builds['subStep'],
               quality['meshDecides'], quality['subStep']))


@test
def sphere3D_threeProcessorsMatchSerial(runDir):
    return parallelMatchesSerial(runDir, 'sphere3D', 'simple',
                                 'n (3 1 1);', nProcs=3)


@test
@variants('graphScale', 'rotationAware')
def sphere3D_fourProcessorsMatchSerial(runDir):
    return parallelMatchesSerial(runDir, 'sphere3D', 'hierarchical',
                                 'n (2 2 1); order xyz;', nProcs=4)


@test
def box2D_fourProcessorsWithoutControlPointsMatchSerial(runDir):
    return parallelMatchesSerial(runDir, 'box2D', 'simple', 'n (4 1 1);',
                                 nProcs=4, corners=True)


def restartContinues(runDir, name, nProcs):
    """Stopping at 0.5 and restarting gives the uninterrupted run's points."""
    whole = newCase(name, runDir, 'whole-%d' % nProcs)
    whole.run('moveDynamicMesh')
    parts = newCase(name, runDir, 'restart-%d' % nProcs)
    parts.set('system/controlDict', 'endTime', '0.5')
    if nProcs > 1:
        decompose(parts, nProcs)
    parts.run('moveDynamicMesh', np_=nProcs, log='log.first')
    parts.set('system/controlDict', 'startFrom', 'latestTime')
    parts.set('system/controlDict', 'endTime', '1')
    log = parts.run('moveDynamicMesh', np_=nProcs, log='log.second')
    # v1912: 'Create mesh for time', v2412: 'Create dynamic mesh for time'
    check(re.search(r'Create (dynamic )?mesh for time = 0\.5\b', log),
          'did not restart from 0.5')
    if nProcs > 1:
        parts.run('reconstructPar')
    worst = 0
    for t in ['0.75', '1']:
        worst = max(worst, np.abs(whole.points(t) - parts.points(t)).max())
    check(worst < 1e-12*np.abs(whole.points()).max(),
          'restart differs by %.3g' % worst)
    return 'restart at 0.5 continues the trajectory (%d processor(s)): ' \
        'max difference %.2g' % (nProcs, worst)


@test
@variants('rotationAware')
def box2D_restartContinuesTheTrajectory(runDir):
    return restartContinues(runDir, 'box2D', 1)


@test
def sphere3D_decomposedRestartContinuesTheTrajectory(runDir):
    return restartContinues(runDir, 'sphere3D', 2)


@test
@variants('graphScale', 'rotationAware')
def box2D_everyStepAffineMotionIsExactInside(runDir):
    return affineRotation(runDir, 'box2D', ['body', 'farField'],
                          '(0 0 1)', '(0.1 -0.2 0)', 'everyStep')


@test
@variants('rotationAware')
def sphere3D_everyStepAffineMotionIsExactInside(runDir):
    return affineRotation(runDir, 'sphere3D', ['sphere', 'farField'],
                          '(1 2 3)', '(0.1 -0.2 0.3)', 'everyStep')


@test
def box2D_everyStepGraph(runDir):
    case = newCase('box2D', runDir, 'everyStep')
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/graphUpdate', 'everyStep')
    log = case.run('moveDynamicMesh')
    lines = stepLines(log)
    check(len(lines) == 4 and all('(1 build(s),' in l for l in lines),
          'everyStep must rebuild each step:\n' + '\n'.join(lines))
    for t in case.times()[1:]:
        checkMesh(case, t)
    # Path-dependent by design: the mesh need not return, but the body does
    p0, p1 = case.points(), case.points('1')
    bodyPts = readPatchPointLabels(case, 'body')
    check(np.all(p1[bodyPts] == p0[bodyPts]), 'body did not return')
    return 'rebuilt every step, checkMesh OK, interior drift %.2g' \
        % np.abs(p1 - p0).max()


@test
def box2D_pimpleFoam(runDir):
    case = overlayCase('box2D', runDir, 'pimpleFoam', 'pimple2D')
    log = case.run('pimpleFoam')
    check(log.rstrip().endswith('End'), 'pimpleFoam did not end')
    lines = stepLines(log)
    check(len(lines) == 5, 'expected 5 motion steps, got %d' % len(lines))
    cont = [float(v) for v in
            re.findall(r'continuity errors : sum local = ([-+\d.eE]+),', log)]
    check(len(cont) >= 5 and max(cont) < 1e-3,
          'continuity errors %s' % cont[-3:])
    check(os.path.exists(case.file('0.05', 'meshPhi')),
          'no moving-mesh flux (meshPhi) written')
    p0, p = case.points(), case.points('0.05')
    check(np.abs(p - p0).max() > 1e-3, 'mesh did not move')
    checkMesh(case, '0.05')
    return '5 PIMPLE steps, max continuity error %.2g' % max(cont)


@test
def box2D_rhoPimpleFoam(runDir):
    case = overlayCase('box2D', runDir, 'rhoPimpleFoam', 'rhoPimple2D')
    log = case.run('rhoPimpleFoam')
    check(log.rstrip().endswith('End'), 'rhoPimpleFoam did not end')
    lines = stepLines(log)
    check(len(lines) == 5, 'expected 5 motion steps, got %d' % len(lines))
    p0, p = case.points(), case.points('0.005')
    check(np.abs(p - p0).max() > 1e-4, 'mesh did not move')
    checkMesh(case, '0.005')
    return '5 compressible PIMPLE steps on the moving mesh'


@test
def sphere3D_multiMotionSolverCellZone(runDir):
    """Inside dynamicMultiMotionSolverFvMesh for one cellZone: the same
    points as under dynamicMotionSolverFvMesh."""
    plain = newCase('sphere3D', runDir, 'plainMotion')
    plain.set('system/controlDict', 'endTime', '0.5')
    plain.run('moveDynamicMesh')
    multi = newCase('sphere3D', runDir, 'multiMotion')
    multi.set('system/controlDict', 'endTime', '0.5')
    multi.write('constant/dynamicMeshDict', """FoamFile
{
    version 2.0; format ascii; class dictionary; object dynamicMeshDict;
}
dynamicFvMesh dynamicMultiMotionSolverFvMesh;
dynamicMultiMotionSolverFvMeshCoeffs
{
    fluid
    {
        cellZone            fluid;
        motionSolverLibs    (delaunayGraphMotion);
        motionSolver        displacementDelaunayGraph;
    }
}
""")
    log = multi.run('moveDynamicMesh')
    check('Applying motionSolver displacementDelaunayGraph' in log,
          'not selected for the zone')
    for t in ['0.25', '0.5']:
        check(np.all(plain.points(t) == multi.points(t)),
              'points differ at %s' % t)
    return 'cellZone fluid: the same points, bit for bit'


@test
def box2D_cellZoneOfMultiMotionSolver(runDir):
    """The solver of one zone of dynamicMultiMotionSolverFvMesh, a zone
    around the body smaller than the mesh: the zone's points move, those of
    the other cells (the zone's boundary among them) stay to the bit, the
    body moves as prescribed, the zone's cells are valid and it returns bit
    for bit; 2 processors give the serial points. An unknown zone is a
    FatalIOError naming the zones."""
    case = newCase('box2D', runDir, 'cellZone')
    zoneAroundTheBody(case)

    def multi(zone):
        case.write('constant/dynamicMeshDict', """FoamFile
{
    version 2.0; format ascii; class dictionary; object dynamicMeshDict;
}
dynamicFvMesh dynamicMultiMotionSolverFvMesh;
dynamicMultiMotionSolverFvMeshCoeffs
{
    body
    {
        cellZone            %s;
        motionSolverLibs    (delaunayGraphMotion);
        motionSolver        displacementDelaunayGraph;
    }
}
""" % zone)
    multi('zone')
    log = case.run('moveDynamicMesh')
    m = re.search(r'cellZone zone, (\d+) points, (\d+) of them held', log)
    check(m is not None, 'no zone line in the log:\n' + log[-2000:])
    p0 = case.points()
    nPoints = len(p0)
    check(0 < int(m.group(1)) < nPoints, 'the zone has %s of %d points'
          % (m.group(1), nPoints))
    body = readPatchPointLabels(case, 'body')
    moved = 0
    for t in ['0.25', '0.5', '0.75']:
        checkMesh(case, t)
        d = case.points(t) - p0
        moving = np.any(d != 0, axis=1)
        moved = max(moved, int(moving.sum()))
    dBody = case.points('0.5')[body] - p0[body]
    check(np.abs(dBody - np.array([0.3, 0.2, 0])).max() < 1e-15,
          'the body moved by %s' % dBody[0])
    # At most the zone's points less those held where it ends
    check(moved <= int(m.group(1)) - int(m.group(2)),
          '%d points moved, the zone has %s, %s held'
          % (moved, m.group(1), m.group(2)))
    far = readPatchPointLabels(case, 'farField')
    check(np.all(case.points('0.5')[far] == p0[far]),
          'the far field moved')
    check(np.all(case.points('1') == p0), 'did not return bit for bit')

    # Decomposed (the zone's boundary across the processors): the serial
    # points
    par = newCase('box2D', runDir, 'cellZoneParallel')
    zoneAroundTheBody(par)
    par.write('constant/dynamicMeshDict',
              open(case.file('constant', 'dynamicMeshDict')).read())
    decompose(par, 2, 'n (2 1 1);')
    par.run('moveDynamicMesh', np_=2)
    par.run('reconstructPar')
    apart = max(np.abs(par.points(t) - case.points(t)).max()
                for t in ['0.25', '0.5', '0.75', '1'])
    check(apart < 1e-15, 'parallel differs from serial by %.3g' % apart)

    multi('noSuchZone')
    for t in case.times():
        if float(t) > 0:
            shutil.rmtree(case.file(t))
    log = case.run('moveDynamicMesh', fail=True)
    check("Cannot find cellZone named noSuchZone" in log
          or "Unknown cellZone 'noSuchZone'" in log, log[-1500:])
    return '%d of %d points moved (the zone %s, %s held), the rest to ' \
        'the bit; body exact, returned bit for bit; 2 processors to %.1g' \
        % (moved, nPoints, m.group(1), m.group(2), apart)


def zoneAroundTheBody(case):
    """box2D with cellZone 'zone', the cells within 1.2 of the centre"""
    case.write('system/topoSetDict', """FoamFile
{
    version 2.0; format ascii; class dictionary; object topoSetDict;
}
actions
(
    { name zone; type cellSet; action new; source boxToCell;
      sourceInfo { box (-1.2 -1.2 -1) (1.2 1.2 1); } }
    { name zone; type cellZoneSet; action new; source setToCellZone;
      sourceInfo { set zone; } }
);
""")
    case.run('topoSet')


MULTI_ZONE = """FoamFile
{
    version 2.0; format ascii; class dictionary; object dynamicMeshDict;
}
dynamicFvMesh dynamicMultiMotionSolverFvMesh;
dynamicMultiMotionSolverFvMeshCoeffs
{
    body
    {
        cellZone            %(zone)s;
        motionSolverLibs    (delaunayGraphMotion);
        solver              %(solver)s;
        %(coeffs)s
    }
}
"""

# A slow turn: the zone's boundary turns with it (where it meets the other
# cells, without an AMI) and shears the cells outside, valid at 3 deg
ZONE_TURN = """solidBodyMotionFunction rotatingMotion;
        rotatingMotionCoeffs
        {
            origin (0 0 0); axis (0 0 1); omega 0.05;
        }"""


@test
def box2D_solidBodyZoneAsOpenFOAMsSolidBody(runDir):
    """solidBodyDisplacementDelaunayGraph on a zone of
    dynamicMultiMotionSolverFvMesh, the zone turning (rotatingMotion) as
    with OpenFOAM's solidBodyDisplacementLaplacian: with the body at rest
    every point is where OpenFOAM's solidBody solver puts it, to the bit;
    with the body moving, the zone's held points (where it meets the other
    cells) still are, the cells outside stay, the zone's cells are valid.
    The solid-body motion read from solidBodyDisplacementLaplacianCoeffs
    (only the solver's name changed) gives the same points."""
    def run(label, solver, coeffs, bodyAtRest):
        case = newCase('box2D', runDir, label)
        zoneAroundTheBody(case)
        case.write('constant/dynamicMeshDict', MULTI_ZONE % dict(
            zone='zone', solver=solver, coeffs=coeffs))
        if bodyAtRest:
            pd = open(case.file('0', 'pointDisplacement')).read()
            case.write('0/pointDisplacement', re.sub(
                r'(\n    body\n    \{).*?\n    \}',
                r'\1 type fixedValue; value uniform (0 0 0); }', pd,
                flags=re.S))
        case.run('moveDynamicMesh')
        for t in ['0.25', '0.5', '0.75', '1']:
            checkMesh(case, t)
        return case

    ours = 'solidBodyDisplacementDelaunayGraph'
    coeffs = '%sCoeffs { %s }' % (ours, ZONE_TURN)
    rigid = run('solidBodyRigid', 'solidBody',
                'solidBodyCoeffs { %s }' % ZONE_TURN, True)
    atRest = run('solidBodyAtRest', ours, coeffs, True)
    moving = run('solidBodyMoving', ours, coeffs, False)
    laplacians = run('solidBodyLaplaciansCoeffs', ours,
                     'solidBodyDisplacementLaplacianCoeffs { %s '
                     'diffusivity uniform; }' % ZONE_TURN, False)
    p0 = rigid.points()
    body = readPatchPointLabels(rigid, 'body')
    worst = 0
    for t in ['0.25', '0.5', '0.75', '1']:
        r = rigid.points(t)
        check(np.all(atRest.points(t) == r),
              'body at rest: not the solid body at %s' % t)
        m = moving.points(t)
        check(np.all(laplacians.points(t) == m),
              'the motion from solidBodyDisplacementLaplacianCoeffs differs '
              'at %s' % t)
        # Where the solid body leaves points (outside the zone, and the
        # zone's held points) ours does too
        same = np.all(m == r, axis=1)
        turned = np.any(r != p0, axis=1)
        check(np.sum(same & turned) > 0, 'no held point at %s' % t)
        worst = max(worst, np.abs(m[body] - r[body]).max())
    check(worst > 0.1, 'the body did not move in the turning zone')
    return 'at rest the solid body to the bit; moving, the zone held ' \
        'where it ends, the body %.2f off the rigid turn' % worst


@test
def box2D_invalidMotionStopsBeforeWriting(runDir):
    case = newCase('box2D', runDir, 'invalid')
    pd = open(case.file('0', 'pointDisplacement')).read()
    pd = pd.replace('(0.5  (0.3 0.2 0))',
                    '(0.25 (0.3 0 0)) (0.5  (6 0 0))')
    case.write('0/pointDisplacement', pd)
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/maxSubSteps', '2')
    log = case.run('moveDynamicMesh', fail=True)
    check('invert even after 2 halvings' in log,
          'no clear error:\n' + log[-2000:])
    written = case.times()
    check('0.25' in written and '0.5' not in written,
          'times written: %s (0.5 must not be written)' % written)
    # The last written time stays intact
    checkMesh(case, '0.25')
    return 'FatalError at t = 0.5, nothing written for it'


BAD_DICTIONARIES = [
    # (entry, value, what the error must say)
    ('graphUpdat', 'fixed', ["Unknown entry 'graphUpdat'", 'Valid entries']),
    ('graphUpdate', 'sometimes', ['sometimes', 'everyStep']),
    ('patches', '(body farFeld)', ["Unknown patch 'farFeld' in 'patches'",
                                   'farField']),
    ('patches', '(".*nothing.*")', ['selects no patch']),
    ('patches', '(body frontAndBack)', ["constraint type 'empty'",
                                        'frontAndBack']),
    ('cornerPointPatches', '(farFeld)', ["Unknown patch 'farFeld' in "
                                         "'cornerPointPatches'"]),
    ('maxSubSteps', 'many', ['maxSubSteps']),
    ('maxSubSteps', '-1', ['maxSubSteps', 'out of range']),
    ('writeGraph', 'sometimes', ['writeGraph']),
    ('mapping', 'rotating', ['rotating', 'rotationAware', 'barycentric']),
    ('graphInversion', 'sometimes', ['sometimes', 'subStep', 'meshDecides']),
    ('mirrorSlipPatches', 'sometimes', ['mirrorSlipPatches']),
    ('rotationAwareFallback', 'sometimes', ['rotationAwareFallback']),
    ('graphScale', '(1 0 1)', ['graphScale (1 0 1)', 'must be positive']),
    ('graphScale', '(1 1e-7 1)', ['graphScale', 'within a factor 1e6']),
    ('graphScale', '(1 -1 1)', ['graphScale', 'must be positive']),
    ('graphScale', 'big', ['graphScale']),
]


@test
def box2D_dictionaryErrorsNameTheEntry(runDir):
    """Each bad entry is a FatalIOError naming it and what is allowed."""
    for k, (entry, value, says) in enumerate(BAD_DICTIONARIES):
        case = newCase('box2D', runDir, 'badDict%d' % k)
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/' + entry, value)
        log = case.run('moveDynamicMesh', fail=True)
        check('FOAM FATAL' in log, '%s %s: no FatalError' % (entry, value))
        check('Segmentation' not in log and 'sigsegv' not in log.lower(),
              '%s %s: crashed' % (entry, value))
        for text in says:
            check(text in log, '%s %s: the error does not say "%s":\n%s'
                  % (entry, value, text, log[-1500:]))

    # A control patch whose condition does not prescribe the displacement
    case = newCase('box2D', runDir, 'badCondition')
    pd = open(case.file('0', 'pointDisplacement')).read()
    pd = re.sub(r'(\n    farField\n)    \{.*?\n    \}\n',
                r'\1    {\n        type slip;\n    }\n', pd, flags=re.S)
    case.write('0/pointDisplacement', pd)
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/patches', '(body farField)')
    log = case.run('moveDynamicMesh', fail=True)
    check("Control patch 'farField' has pointDisplacement condition 'slip'"
          in log, log[-1500:])

    # The mesh may decide only where the mesh is checked
    case = newCase('box2D', runDir, 'badGraphInversion')
    for entry, value in [('graphInversion', 'meshDecides'),
                         ('checkMeshMotion', 'false')]:
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/' + entry, value)
    log = case.run('moveDynamicMesh', fail=True)
    check('FOAM FATAL IO ERROR' in log and 'graphInversion meshDecides'
          in log and 'checkMeshMotion true' in log, log[-1500:])
    return '%d bad entries, a bad combination and a non-prescribing ' \
        'condition named' % len(BAD_DICTIONARIES)


@test
def box2D_graphEntriesChangedDuringTheRunRebuildTheGraph(runDir):
    """graphScale changed in dynamicMeshDict while the run goes on
    (runTimeModifiable; OpenFOAM's timeActivatedFileUpdate replaces it
    after the first step): the control set and the graph are made again, so that with
    graphUpdate fixed the later meshes are, to the bit, those of a run with
    the new entry from the start, and not those of the old entry."""
    def make(label, scale=None):
        case = newCase('box2D', runDir, label)
        if scale:
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs/graphScale', scale)
        return case

    scale = '(1 0.2 1)'
    old, new = make('entryOld'), make('entryNew', scale)
    changed = make('entryChanged')
    changed.set('system/controlDict', 'runTimeModifiable', 'true')
    changed.set('system/controlDict', 'OptimisationSwitches',
                '{ fileModificationSkew 0; }')
    # OpenFOAM's timeActivatedFileUpdate puts the new dictionary in place
    # after the step to 0.25 (systemCall refuses to run as root)
    dmd = changed.file('constant', 'dynamicMeshDict')
    shutil.copy(dmd, dmd + '.old')
    shutil.copy(new.file('constant', 'dynamicMeshDict'), dmd + '.new')
    changed.set('system/controlDict', 'functions',
                '{ edit { type timeActivatedFileUpdate; '
                'libs (utilityFunctionObjects); writeControl timeStep; '
                'writeInterval 1; fileToUpdate "<constant>/dynamicMeshDict"; '
                'timeVsFile ((-1 "<constant>/dynamicMeshDict.old") '
                '(0.2 "<constant>/dynamicMeshDict.new")); } }')
    for case in [old, new]:
        case.run('moveDynamicMesh')
    log = changed.run('moveDynamicMesh')
    if 'Unknown function type timeActivatedFileUpdate' in log:
        raise Skipped("this OpenFOAM build has no timeActivatedFileUpdate "
                      "(libutilityFunctionObjects did not load)")
    sets = re.findall(r'^displacementDelaunayGraph: 2D graph of .*', log,
                      re.M)
    check(len(sets) == 2 and 'scaled' not in sets[0]
          and re.search(r'coordinates scaled by \(1 0\.2', sets[1]),
          'not one control set before the change and one with the new '
          'entry after it:\n' + '\n'.join(sets))

    first = changed.times()[1]
    check(np.all(changed.points(first) == old.points(first)),
          'the step before the change is not the old entry\'s')
    later = changed.times()[2:]
    for t in later:
        check(np.all(changed.points(t) == new.points(t)),
              'time %s differs from the run with the new entry' % t)
    check(np.any(new.points('0.5') != old.points('0.5')),
          'the scaling changed nothing: the test could not fail')
    return 'seen after the first step; times %s equal the new entry\'s ' \
        'to the bit' % ' '.join(later)


@test
def box2D_cornerPointPatches(runDir):
    case = newCase('box2D', runDir, 'corners')
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/cornerPointPatches',
             '(farField)')
    log = case.run('moveDynamicMesh')
    m = re.search(r'2D graph of (\d+) control points', log)
    check(m is not None, 'no graph line')
    # body: 4 x 6 points per side in the front layer, 4 corners
    nBody = len(readPatchPointLabels(case, 'body'))//2
    check(int(m.group(1)) == nBody + 4,
          'graph has %s control points, expected %d + 4 corners'
          % (m.group(1), nBody))
    for t in ['0.5', '1']:
        checkMesh(case, t)
    p0, p1 = case.points(), case.points('1')
    check(np.all(p1 == p0), 'did not return bit for bit')
    return '%d control points (body + 4 corners), returned bit for bit' \
        % int(m.group(1))


def topologyChange(runDir, name):
    """updateMesh with a renumbering map (tests/apps): the graph and the
    control set are rebuilt on the new numbering, no stale index."""
    app = os.path.join(HERE, '..', 'apps', 'Test-delaunayGraphUpdateMesh')
    subprocess.check_call(['wmake', '-s', app], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
    case = newCase(name, runDir, 'updateMesh')
    log = case.run('Test-delaunayGraphUpdateMesh')
    nBuilt = len(re.findall(r'\dD graph of \d+ control points', log))
    check(nBuilt == 2, 'the control set was made %d times, not twice' % nBuilt)
    check('\nOK\n' in log, log[-1500:])
    m = re.search(r'Largest difference.*?: (\S+)', log)
    r = re.search(r'Renumbered (\d+) of (\d+)', log)
    return 'renumbered %s of %s points, rebuilt, points agree to %s' \
        % (r.group(1), r.group(2), m.group(1))


@test
def box2D_topologyChangeRebuildsTheGraph(runDir):
    return topologyChange(runDir, 'box2D')


@test
def sphere3D_topologyChangeRebuildsTheGraph(runDir):
    return topologyChange(runDir, 'sphere3D')


def meshCheckAgrees(runDir, name, dual=False, nProcs=1):
    """meshMotionCheck on the whole mesh and on the cells that hold moved
    points decides as polyMesh::checkMeshMotion on the whole mesh
    (tests/apps), over random perturbations from harmless to tangling,
    rigid motions with noise and a twist in steps; its margin test passes
    only cells the exact path passes, nearly all of a rigid motion, and
    a bound a hundred times too loose is caught;
    dual: on the polyhedral dual of the mesh (polyDualMesh); nProcs > 1:
    decomposed (coupled faces; each processor perturbs its own copy of a
    shared point, which both checks see alike)."""
    app = os.path.join(HERE, '..', 'apps', 'Test-meshMotionCheck')
    subprocess.check_call(['wmake', '-s', app], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
    case = newCase(name, runDir, 'meshMotionCheck' + ('Dual' if dual else '')
                   + ('Par' if nProcs > 1 else ''))
    if dual:
        case.run('polyDualMesh', '60', '-overwrite')
        text = case.run('checkMesh', log='log.checkMesh.dual')
        check(re.search(r'polyhedra:\s+[1-9]', text) is not None,
              'polyDualMesh gave no polyhedra')
    if nProcs > 1:
        decompose(case, nProcs)
    log = case.run('Test-meshMotionCheck', np_=nProcs)
    check('\nOK\n' in log, log[-1500:])
    m = re.search(r'Agree (\d+), disagree (\d+); (\d+) valid, (\d+) invalid'
                  r'; cells on the exact path (\d+)', log)
    c = re.search(r'Cells (\d+), tetrahedra decided from their points (\d+)',
                  log)
    g = re.search(r'Margin test: (\d+) cells, (\d+) passed a perturbation, '
                  r'.*rigid motions passed (\d+) of (\d+); twist: the '
                  r'reference moved (\d+) times; .* in (\d+) of 12', log)
    return ('%s perturbations decided alike (%s valid, %s invalid); '
            '%s cells, %s tetrahedra with the four-point test, %s cells a '
            'perturbation on the exact path; margin test on %s cells: %s '
            'passed a perturbation, every one valid, rigid motions %s of '
            '%s, the twist\'s reference moved %s times, a bound 100x too '
            'loose caught in %s of 12'
            % (m.group(1), m.group(3), m.group(4), c.group(1), c.group(2),
               m.group(5), g.group(1), g.group(2), g.group(3), g.group(4),
               g.group(5), g.group(6)))


@test
def box2D_meshCheckAgreesWithCheckMeshMotion(runDir):
    return meshCheckAgrees(runDir, 'box2D')


@test
def sphere3D_meshCheckAgreesWithCheckMeshMotion(runDir):
    return meshCheckAgrees(runDir, 'sphere3D')


@test
def block3D_meshCheckAgreesWithCheckMeshMotion(runDir):
    """Hexahedra, skewed and graded, with warped faces."""
    return meshCheckAgrees(runDir, 'block3D')


@test
def block3DDual_meshCheckAgreesWithCheckMeshMotion(runDir):
    """Polyhedra: the dual of the hexahedral mesh."""
    return meshCheckAgrees(runDir, 'block3D', dual=True)


@test
def sphere3D_meshCheckAgreesWithCheckMeshMotionParallel(runDir):
    """On 2 processors: coupled faces, centres exchanged."""
    return meshCheckAgrees(runDir, 'sphere3D', nProcs=2)


@test
def block3DDual_meshCheckAgreesWithCheckMeshMotionParallel(runDir):
    """Polyhedra on 2 processors."""
    return meshCheckAgrees(runDir, 'block3D', dual=True, nProcs=2)


@test
def wedge_axisymmetricPiston(runDir):
    """A wedge (axisymmetric) case: the piston's motion decays linearly to
    the fixed end, an affine field the graph must reproduce exactly, with
    the points kept on the wedge planes."""
    case = newCase('wedge', runDir, 'piston')
    log = case.run('moveDynamicMesh')
    check(len(stepLines(log)) == 2, 'expected 2 step lines')
    p0, p = case.points(), case.points('0.5')
    expected = p0.copy()
    expected[:, 0] += 0.6*(1 - p0[:, 0]/4)
    err = np.abs(p - expected).max()
    check(err < 1e-12*4, 'piston field off by %g' % err)
    checkMesh(case, '0.5')
    return 'linear piston field reproduced to %.2g' % err


@test
def box2D_tiltedPlane(runDir):
    """A 2D case whose empty direction is not an axis."""
    n = np.array([1.0, 2.0, 3.0])
    n /= np.linalg.norm(n)
    z = np.array([0.0, 0.0, 1.0])
    # OpenFOAM's rotationTensor(z, n), as transformPoints -rotate uses it
    c = z @ n
    w = np.cross(z, n)
    R = c*np.eye(3) + (1 - c)*np.outer(w, w)/(w @ w) \
        + (np.outer(n, z) - np.outer(z, n))

    case = newCase('box2D', runDir, 'tilted')
    case.run('transformPoints', '-rotate', '((0 0 1) (1 2 3))')
    p0 = case.points()
    d = R @ np.array([0.3, 0.2, 0.0])
    pd = open(case.file('0', 'pointDisplacement')).read()
    pd = pd.replace('(0.3 0.2 0)', '(%.17g %.17g %.17g)' % tuple(d))
    case.write('0/pointDisplacement', pd)
    log = case.run('moveDynamicMesh')
    check(len(stepLines(log)) == 4, 'expected 4 step lines')
    checkMesh(case, '0.5')

    pHalf = case.points('0.5')
    body = readPatchPointLabels(case, 'body')
    err = np.abs(pHalf[body] - p0[body] - d).max()
    check(err < 1e-14, 'body off its prescribed motion by %g' % err)
    normalDrift = np.abs((pHalf - p0) @ n).max()
    check(normalDrift < 1e-14, 'points left their planes by %g' % normalDrift)
    moved = np.abs(pHalf - p0).max()
    check(moved > 0.1, 'mesh did not move')
    p1 = case.points('1')
    check(np.all(p1 == p0), 'did not return bit for bit')

    # A scaling that would take the graph out of the tilted plane
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/graphScale', '(1 0.1 1)')
    log = case.run('moveDynamicMesh', fail=True)
    check('FOAM FATAL IO ERROR' in log and 'does not keep the plane' in log,
          'graphScale (1 0.1 1) in a tilted plane: ' + log[-1500:])
    return 'normal %s: in-plane to %.1g, returned bit for bit; ' \
        'graphScale (1 0.1 1) refused' % (np.round(n, 3), normalDrift)


# ------------------------------------------------ constraints after the map

MOVING_CONE = os.path.join('incompressible', 'pimpleFoam', 'laminar',
                           'movingCone')


def movingConeTutorial(runDir, label, endTime):
    """OpenFOAM's movingCone tutorial (wedge) as it is, copied from the
    OpenFOAM source tree at run time, its mesh made, written every 40 steps
    to endTime (the tutorial's 600 steps: 0.003 s)"""
    src = os.path.join(os.environ['FOAM_TUTORIALS'], MOVING_CONE)
    check(os.path.isdir(src), 'no OpenFOAM tutorial ' + src)
    dst = os.path.join(runDir, 'movingCone-' + label)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(src, dst)
    case = Case(dst)
    for entry, value in [('endTime', endTime), ('writeInterval', '40'),
                         ('writeFormat', 'ascii'),
                         ('writePrecision', '17'), ('functions', '{}')]:
        case.set('system/controlDict', entry, value)
    case.run('blockMesh')
    return case


def movingCone(runDir, label, topCondition, endTime='0.003', coeffs=''):
    """OpenFOAM's movingCone tutorial with our solver (coefficients coeffs):
    the cone pushed towards the fixed end (3 mm in the tutorial's 600
    steps, 0.003 s), the top patches with topCondition."""
    case = movingConeTutorial(runDir, label, endTime)
    os.remove(case.file('0', 'pointMotionUx'))
    case.write('0/pointDisplacement', """FoamFile
{
    version 2.0; format ascii; class pointVectorField;
    object pointDisplacement;
}
dimensions      [0 1 0 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    movingWall
    {
        type uniformFixedValue;
        uniformValue table ((0 (0 0 0)) (1 (1 0 0)));
    }
    farFieldMoving  { %(top)s }
    fixedWall       { type fixedValue; value uniform (0 0 0); }
    left            { type fixedValue; value uniform (0 0 0); }
    farField        { %(top)s }
    back            { type wedge; }
    front           { type wedge; }
}
""" % {'top': topCondition})
    case.write('constant/dynamicMeshDict', """FoamFile
{
    version 2.0; format ascii; class dictionary; object dynamicMeshDict;
}
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (delaunayGraphMotion);
motionSolver        displacementDelaunayGraph;
displacementDelaunayGraphCoeffs { %s }
""" % coeffs)
    return case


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
    nOK = log.count('\nMesh OK.')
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


def movingConeParallel(runDir, label, coeffs=''):
    """fixedNormalSlip top, serial against 2 processors cut across and
    along the cone, our coefficients coeffs: the points and the wedge
    planes over the first 200 steps (1 mm)"""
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
    pd = pd.replace('(0.5  (0.3 0.3 0))', '(0.5  (0.25 0 0))')
    pd = re.sub(r'(\n    bottom\n)    \{.*?\n    \}\n',
                r'\1    {\n        type uniformFixedValue;\n'
                r'        uniformValue table ((0 (0 0 0)) (0.5 (0.25 0 0)) '
                r'(1 (0 0 0)));\n    }\n', pd, flags=re.S)
    slid.write('0/pointDisplacement', pd)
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


@test
def box2D_userMistakesAreNamed(runDir):
    """A misspelt coefficients dictionary, a body left 'calculated' (as in
    OpenFOAM's sixDoF tutorials): errors naming them, not silent defaults;
    a free patch left 'calculated': a warning naming it."""
    case = newCase('box2D', runDir, 'misspeltCoeffs')
    text = open(case.file('constant', 'dynamicMeshDict')).read()
    case.write('constant/dynamicMeshDict',
               text.replace('displacementDelaunayGraphCoeffs',
                            'displacementDelaunayGraphCoeff'))
    log = case.run('moveDynamicMesh', fail=True)
    check("'displacementDelaunayGraphCoeff'" in log
          and "'displacementDelaunayGraphCoeffs'" in log
          and 'FOAM FATAL IO ERROR' in log, log[-1500:])

    def withCondition(label, patch, condition):
        case = newCase('box2D', runDir, label)
        pd = open(case.file('0', 'pointDisplacement')).read()
        pd = re.sub(r'(\n    %s\n)    \{.*?\n    \}\n' % patch,
                    r'\1    {\n        %s\n    }\n' % condition, pd,
                    flags=re.S)
        case.write('0/pointDisplacement', pd)
        return case

    case = withCondition('calculatedBody', 'body',
                         'type calculated; value uniform (0 0 0);')
    log = case.run('moveDynamicMesh', fail=True)
    check("Wall patch 'body' has pointDisplacement condition 'calculated'"
          in log and 'sixDoFRigidBodyDisplacement' in log, log[-1500:])

    case = withCondition('calculatedFarField', 'farField',
                         'type calculated; value uniform (0 0 0);')
    log = case.run('moveDynamicMesh')
    check("Patch 'farField' has pointDisplacement condition 'calculated'"
          in log, log[-1500:])
    return 'misspelt Coeffs and a calculated body stop, a calculated ' \
        'far field is named'


# ------------------------------------------- rotation-aware map (issue 10)

NUM = r'([-+]?\d[\d.]*(?:[eE][-+]?\d+)?)'


def checkMeshAllTimes(case, allGeometry=False):
    """checkMesh figures of every time, in one run: {time: figures}, with
    'valid' False where a cell volume or face area is negative or a face
    wrongly oriented."""
    text = case.run('checkMesh', '-time', '0:1e9',
                    *(['-allGeometry'] if allGeometry else []),
                    log='log.checkMesh.all')
    out = {}
    for block in re.split(r'\nTime = ', text)[1:]:
        t = block.split()[0]

        def fig(pattern):
            m = re.search(pattern.replace(r'(\S+)', NUM), block)
            return float(m.group(1)) if m else None

        out[t] = dict(
            maxNonOrth=fig(r'non-orthogonality Max: (\S+)'),
            maxSkewness=fig(r'Max skewness = (\S+)'),
            minDeterminant=fig(r'Minimum determinant = (\S+)')
            or fig(r'Cell determinant \(wellposedness\) : minimum: (\S+)'),
            nNegative=int(fig(r'Number of negative volume cells: (\d+)')
                          or 0),
            nWrongFaces=int(fig(r'Error in face pyramids: (\d+)') or 0),
            valid='Number of negative volume cells' not in block
            and 'negative face area' not in block
            and 'incorrectly oriented' not in block,
        )
    return out


def pitchCase(runDir, label, degrees, steps, mapping='rotationAware',
              solver='displacementDelaunayGraph', check=True, extra=None):
    """The two-element aerofoil of the failing class (gmsh boundary layers,
    fans at the sharp trailing edges) pitched rigidly about the quarter
    chord by degrees in steps equal time steps, graph fixed. Returns the
    case and the moveDynamicMesh log (which may have failed)."""
    case = newCase('aerofoil2D', runDir, label)
    # Each patch: foamDictionary writes the $pitch macro expanded
    for patch in ['aerofoil', 'flap']:
        case.set('0/pointDisplacement', 'boundaryField/%s/angle' % patch,
                 'table ((0 0) (1 %g))' % degrees)
    case.set('system/controlDict', 'deltaT', '%.17g' % (1.0/steps))
    if solver == 'displacementDelaunayGraph':
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/mapping', mapping)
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
    paper = {'rotationAwareFallback': 'false'}
    case, log, rc = pitchCase(runDir, 'barycentric', 60, 20,
                              mapping='barycentric', extra=paper)
    check(rc != 0 and 'inverts cells of the mesh' in log,
          'the barycentric map should fail on this mesh:\n' + log[-1500:])
    reached = case.times()[-1]
    check(float(reached) < 1, 'reached %s' % reached)
    case, log, rc = pitchCase(runDir, 'barycentricUnchecked', 60, 20,
                              mapping='barycentric', check=False, extra=paper)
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
                              mapping='barycentric')
    check(rc == 0, 'moveDynamicMesh failed:\n' + log[-2000:])
    check('(rotationAware where the mesh check refuses it)' in log,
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
                                 mapping='barycentric',
                                 extra={'rotationAwareFallback': 'false'})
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


@test
def wing3D_rotationAwarePitch30In15Steps(runDir):
    """A 3D wing with a sharp trailing edge and prism layers (the
    flexibleWing tutorial's snappyHexMesh mesh, coarse), pitched rigidly
    30 degrees about its quarter-chord line in 15 steps, the root sliding
    on its symmetry plane, graph fixed: valid at every step (checkMesh),
    the wing where the rotation puts it. The paper's map on the same
    motion is reported beside it."""
    base = wingBase(runDir)
    out = []
    for mapping in ['rotationAware', 'barycentric']:
        dst = os.path.join(runDir, 'wing3D-pitch30-' + mapping)
        shutil.rmtree(dst, ignore_errors=True)
        shutil.copytree(base, dst)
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
        for entry, value in [('deltaT', '%.17g' % (1.0/15)),
                             ('endTime', '1'), ('writeInterval', '1'),
                             ('writeControl', 'timeStep'),
                             ('writeFormat', 'ascii'),
                             ('writePrecision', '17')]:
            case.set('system/controlDict', entry, value)
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/mapping', mapping)
        case.set('constant/dynamicMeshDict',
                 'displacementDelaunayGraphCoeffs/writeGraph', 'false')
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
def aerofoil2D_qualityTable(runDir):
    """checkMesh figures at 0, 30, 60, 90, 120 degrees (3 degrees a step):
    the default (the barycentric map, rotation-aware where the check
    refuses it), both maps (the barycentric one without the mesh check, the
    paper's method, since with it it stops), displacementLaplacian and a
    rigid near-wall zone (OpenFOAM's sixDoF solver's blend); a markdown
    table in runDir/aerofoil2D-quality.md."""
    angles = [0, 30, 60, 90, 120]
    runs = [
        ('default (barycentric, rotation-aware where refused)',
         dict(mapping='barycentric')),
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
    for name in ['rotation-aware map',
                 'default (barycentric, rotation-aware where refused)']:
        for a in [30, 60, 90]:
            check(a in results[name] and results[name][a]['valid'],
                  '%s invalid at %d deg' % (name, a))
    return 'table in ' + os.path.join(runDir, 'aerofoil2D-quality.md')


# Every variant a test declares, after the plain tests
for _fn in list(TESTS):
    for _name in getattr(_fn, 'variants', ()):
        TESTS.append(withCoeffs(_name, VARIANT_COEFFS[_name], _fn))


# -------------------------------------------------------------------- main

# ----------------------------------------- drop-in: OpenFOAM's own cases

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


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('-k', default='', help='run tests matching this')
    parser.add_argument('--run', default=None, help='run directory')
    parser.add_argument('--sanitize', default=None,
                        help='folder of the sanitized library')
    args = parser.parse_args()
    if args.sanitize:
        gcc = lambda lib: subprocess.check_output(
            ['gcc', '-print-file-name=' + lib]).decode().strip()
        SANITIZE.update(libdir=args.sanitize,
                        preload=gcc('libasan.so') + ' ' + gcc('libubsan.so'))

    runDir = args.run or tempfile.mkdtemp(prefix='dgmCaseTests-')
    os.makedirs(runDir, exist_ok=True)
    print('case tests in', runDir)

    passed = failed = skipped = 0
    for fn in TESTS:
        if not re.search(args.k, fn.__name__):
            continue
        t0 = time.time()
        try:
            what = fn(runDir)
            passed += 1
            print('PASS %-45s %5.1f s  %s' % (fn.__name__, time.time() - t0,
                                             what or ''))
        except Skipped as e:
            skipped += 1
            print('SKIP %-45s %5.1f s  %s' % (fn.__name__, time.time() - t0,
                                             e))
        except Exception as e:
            failed += 1
            print('FAIL %-45s %5.1f s' % (fn.__name__, time.time() - t0))
            msg = str(e) if isinstance(e, (Failure, subprocess.CalledProcessError)) \
                else traceback.format_exc()
            print('    ' + msg.replace('\n', '\n    '))
        sys.stdout.flush()

    print('case tests: %d passed, %d failed%s'
          % (passed, failed, ', %d skipped' % skipped if skipped else ''))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
