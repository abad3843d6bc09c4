"""
The machinery of the case tests (tests/cases/runCaseTests.py runs them):
the registry TESTS that @test fills, the variants (@variants,
VARIANT_COEFFS), check() and its exceptions, the Case class and the
applications run in it, the readers of points, faces and checkMesh's
figures, and the cases made from the meshes of tests/cases and from
OpenFOAM's movingCone tutorial. The tests are in the topic files
tests/cases/test_*.py.
"""

import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

sys.path.insert(0, os.path.join(HERE, '..', '..', 'bin'))
import foamFamily                                   # noqa: E402
import foamFiles                                    # noqa: E402

# The sourced OpenFOAM's family: esi (the form of our cases) or foundation
# (openfoam.org: each case converted before each run, its applications
# foamRun's solver modules; bin/foamFamily.py)
FAMILY = foamFamily.family()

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
        if FAMILY == 'foundation' and app in foamFamily.ESI_ONLY:
            raise Skipped('%s: ESI only, the Foundation has no %s'
                          % (FAMILY, app))
        try:
            foamFamily.convert(self.path, app)
        except foamFamily.Unsupported as e:
            raise Skipped('%s: %s' % (FAMILY, e))
        cmd = foamFamily.command(app, args)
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
            ['foamDictionary', '-entry',
             foamFamily.entryPath(dictFile, entry, self.path),
             '-set', value, dictFile],
            cwd=self.path, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)

    def remove(self, dictFile, entry):
        subprocess.check_call(
            ['foamDictionary', '-entry',
             foamFamily.entryPath(dictFile, entry, self.path),
             '-remove', dictFile],
            cwd=self.path, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)

    def write(self, relPath, text):
        with open(self.file(relPath), 'w') as f:
            f.write(text)

    def setConditions(self, patches, condition):
        """The pointDisplacement conditions of the patches replaced by
        the text condition (a dictionary, its braces indented by 4)"""
        pd = open(self.file('0', 'pointDisplacement')).read()
        for patch in patches:
            pd = re.sub(r'(\n    %s\n)    \{.*?\n    \}\n' % patch,
                        lambda m: m.group(1) + condition, pd, flags=re.S)
        self.write('0/pointDisplacement', pd)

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
    # Each processor its share of the graph (serial runs ignore it)
    'distributedGraph': [('distributedGraph', 'true')],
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


def rotationMatrix(axis, angle):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle)*K + (1 - math.cos(angle))*K @ K


def decompose(case, nProcs, coeffs=None, method='simple'):
    """decomposePar with a decomposeParDict of nProcs subdomains (simple
    (nProcs 1 1) unless coeffs and method say otherwise); the coefficients
    as coeffs (ESI) and <method>Coeffs (the Foundation's only form)"""
    case.write('system/decomposeParDict', """FoamFile
{
    version 2.0; format ascii; class dictionary; object decomposeParDict;
}
numberOfSubdomains %d;
method %s;
coeffs { %s }
%sCoeffs { %s }
""" % (nProcs, method, coeffs or 'n (%d 1 1);' % nProcs, method,
       coeffs or 'n (%d 1 1);' % nProcs))
    case.run('decomposePar')


# ------------------------------------------- OpenFOAM's movingCone tutorial

MOVING_CONE = os.path.join('incompressible', 'pimpleFoam', 'laminar',
                           'movingCone')


def movingConeTutorial(runDir, label, endTime):
    """OpenFOAM's movingCone tutorial (wedge) as it is, copied from the
    OpenFOAM source tree at run time, its mesh made, written every 40 steps
    to endTime (the tutorial's 600 steps: 0.003 s)"""
    # The Foundation's movingCone is another case (the far field's top
    # moves with the cone, an axis patch, mesh-to-mesh mapping): there
    # ESI v1912's, as etc/installDependencies unpacks it, converted
    tutorials = os.environ['FOAM_TUTORIALS'] if FAMILY == 'esi' else \
        os.path.join(os.environ['DGM_THIRDPARTY'], 'OpenFOAM-v1912',
                     'tutorials')
    src = os.path.join(tutorials, MOVING_CONE)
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


# ------------------------------------------------ checkMesh at every time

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
        # The Foundation's checkMesh writes the time with its unit (1s)
        t = re.sub(r'(?<=\d)s$', '', block.split()[0])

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


# ------------------------------------------------------------ the variants

def addVariants():
    """Every variant a test declares, after the plain tests (those
    registered so far: runCaseTests.py calls it once every topic file is
    imported)"""
    for _fn in list(TESTS):
        for _name in getattr(_fn, 'variants', ()):
            TESTS.append(withCoeffs(_name, VARIANT_COEFFS[_name], _fn))
