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

The tests are in topic files, tests/cases/test_<topic>.py (TOPICS below),
their machinery (the registry, check(), Case, the readers, the variants) in
tests/cases/caseTestLib.py.
"""

import argparse
import glob
import importlib
import os
import re
import subprocess
import sys
import tempfile
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
# The topic files and caseTestLib imported leave no __pycache__ in the tree
sys.dont_write_bytecode = True

import caseTestLib                                  # noqa: E402
from caseTestLib import SANITIZE, TESTS, Failure, Skipped  # noqa: E402

# The topic files, in the order they run: the tests of each in the order
# it gives them; then every variant a test declares (caseTestLib.variants)
TOPICS = [
    'test_invariants',
    'test_solversAndZones',
    'test_errors',
    'test_meshes',
    'test_constraints',
    'test_rotationAware',
    'test_dropIn',
    'test_foundation',
]


def loadTests():
    """TESTS filled from TOPICS; a test_*.py not in TOPICS (or a topic with
    no file) and a test name given twice stop here"""
    found = sorted(os.path.basename(p)[:-len('.py')]
                   for p in glob.glob(os.path.join(HERE, 'test_*.py')))
    if found != sorted(TOPICS):
        sys.exit('runCaseTests.py: the topic files %s are not TOPICS %s'
                 % (found, sorted(TOPICS)))
    for topic in TOPICS:
        importlib.import_module(topic)
    caseTestLib.addVariants()
    names = [fn.__name__ for fn in TESTS]
    twice = sorted(set(n for n in names if names.count(n) > 1))
    if twice:
        sys.exit('runCaseTests.py: tests named twice: ' + ' '.join(twice))


loadTests()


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
