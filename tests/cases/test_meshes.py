"""
Case tests: the control set and the meshes. cornerPointPatches; a
topology change (updateMesh) rebuilds the graph; the motion check
(meshMotionCheck) decides as checkMeshMotion on tetrahedra, hexahedra,
polyhedra and 2 processors; a wedge (axisymmetric piston); a 2D case whose
plane is tilted.
"""

import os
import re
import subprocess

import numpy as np

from caseTestLib import (FAMILY, HERE, Skipped, check, checkMesh, decompose,
                         newCase, readPatchPointLabels, stepLines, test)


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
    if FAMILY == 'foundation':
        raise Skipped('%s: tests/apps/Test-delaunayGraphUpdateMesh is built on ESI-only parts '
                      '(docs/versions.md)' % FAMILY)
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
    if FAMILY == 'foundation':
        raise Skipped('%s: tests/apps/Test-meshMotionCheck is built on ESI-only parts '
                      '(docs/versions.md)' % FAMILY)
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
    v = re.search(r'Cells with processor faces (\d+), faces vouched for by '
                  r'both sides (\d+) .*apart invalid in (\d+) of 2.*'
                  r'invalid in (\d+) checks, their points alone \((\d+)\) '
                  r'moved invalid in (\d+) of 6', log)
    return ('%s perturbations decided alike (%s valid, %s invalid); '
            '%s cells, %s tetrahedra with the four-point test, %s cells a '
            'perturbation on the exact path; margin test on %s cells: %s '
            'passed a perturbation, every one valid, rigid motions %s of '
            '%s, the twist\'s reference moved %s times, a bound 100x too '
            'loose caught in %s of 12; %s cells with processor faces, '
            '%s of their faces vouched for by both sides over the checks, '
            'processors moved apart invalid in %s of 2 '
            'directions, those cells invalid in %s checks, their %s points '
            'alone moved invalid in %s of 6'
            % (m.group(1), m.group(3), m.group(4), c.group(1), c.group(2),
               m.group(5), g.group(1), g.group(2), g.group(3), g.group(4),
               g.group(5), g.group(6), v.group(1), v.group(2), v.group(3),
               v.group(4), v.group(5), v.group(6)))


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

    # The same factors from a Laplacian solver's directional diffusivity
    # left in the case (the user did not write graphScale): not used, with
    # a note, and the run is the unscaled one to the bit
    case.remove('constant/dynamicMeshDict',
                'displacementDelaunayGraphCoeffs/graphScale')
    case.set('constant/dynamicMeshDict', 'diffusivity', 'directional (1 100 1)')
    log = case.run('moveDynamicMesh')
    check('which is not used: the scaling does not keep the plane' in log,
          'no note of the unused scaling:\n' + log[-2000:])
    check('coordinates scaled by' not in log, 'the graph was scaled')
    check(np.all(case.points('0.5') == pHalf),
          'not the unscaled run\'s points')
    return 'normal %s: in-plane to %.1g, returned bit for bit; ' \
        'graphScale (1 0.1 1) refused, from a diffusivity unused with a ' \
        'note' % (np.round(n, 3), normalDrift)
