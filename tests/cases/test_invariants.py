"""
Case tests: the invariants, on box2D and sphere3D. A fixed graph returns
the points bit for bit after an out-and-back motion; a rigid rotation or a
general affine motion of the whole boundary is reproduced inside (graph
fixed and rebuilt every step); decomposed runs (2, 3, 4 processors, sub-steps
decided alike, processors without a control point) give the serial points;
a restart continues the trajectory. Most of them also run in the variants
(VARIANT_COEFFS: a scaled graph, the rotation-aware map).
"""

import math
import os
import re

import numpy as np

from caseTestLib import (Case, check, checkMesh, checkMeshAllTimes,
                         decompose, newCase, readPatchPointLabels,
                         rotationMatrix, stepLines, test, variants,
                         VARIANT)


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
    case.setConditions(patches,
                  ANGULAR.format(axis=axis, origin=origin, amp=0.6)[1:])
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


def parallelMatchesSerial(runDir, name, method, coeffs, nProcs=2,
                          corners=False, bodyCondition=None, mustLog=None,
                          halo=True, bodyPatches=('body', 'sphere')):
    """Decomposed runs give the serial points (reconstructPar); mustLog:
    a regular expression both logs must match. A distributed graph's
    processors take the values of their share's control points alone (the
    halo) on a step of a kept graph where no wall deforms but those
    blended already and the hull's control points are at rest: halo,
    whether the run has such a step;
    bodyCondition is set on the bodyPatches"""
    label = '%s%d%s%s' % (method, nProcs, '-corners' if corners else '',
                          '-body' if bodyCondition else '')
    serial = newCase(name, runDir, 'serial-' + label)
    par = newCase(name, runDir, 'parallel-' + label)
    for case in (serial, par):
        case.set('system/controlDict', 'endTime', '0.5')
        if bodyCondition:
            case.setConditions(list(bodyPatches), bodyCondition)
        if corners:
            # Only the body and the far field's corners: most processors
            # hold no control point
            case.set('constant/dynamicMeshDict',
                     'displacementDelaunayGraphCoeffs/cornerPointPatches',
                     '(farField)')
    slog = serial.run('moveDynamicMesh')
    nSub = max(int(v) for v in re.findall(r'(\d+) sub-step\(s\)', slog))
    if mustLog:
        check(re.search(mustLog, slog), 'serial log: no ' + mustLog)

    decompose(par, nProcs, coeffs, method)
    log = par.run('moveDynamicMesh', np_=nProcs)
    check(len(stepLines(log)) == 2, 'expected 2 step lines in parallel')
    distributed = VARIANT.get('suffix') == 'distributedGraph'
    shares = [int(v) for v in
              re.findall(r'distributed, largest share (\d+) vertices', log)]
    check(bool(shares) == distributed,
          'distributed graph %s, but the log says %s'
          % (distributed, shares or 'a replicated one'))
    if mustLog:
        check(re.search(mustLog, log), 'parallel log: no ' + mustLog)
    halos = [(int(a), int(b)) for a, b in
             re.findall(r'control halo .*? \((\d+) of (\d+) values\)', log)]
    check(bool(halos) == (distributed and halo),
          'halo steps %s with a %s graph (expected: %s)'
          % (halos, 'distributed' if distributed else 'replicated', halo))
    check(all(a <= b for a, b in halos),
          'a halo of more than the control points: %s' % halos)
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
    whole = max(int(v) for v in re.findall(r'graph (?:.*, )?(\d+) vertices',
                                           slog))
    return '%d processors (%s%s) match serial to %.2g (%d sub-steps)%s%s' \
        % (nProcs, method, ', corners only' if corners else '', worst, nSub,
           '; largest share %d of %d graph vertices' % (max(shares), whole)
           if shares else '',
           '; %d halo step(s), at most %d of %d values' %
           (len(halos), max(a for a, b in halos), halos[0][1])
           if halos else '')


@test
@variants('graphScale', 'rotationAware', 'distributedGraph')
def box2D_parallelMatchesSerial(runDir):
    return parallelMatchesSerial(runDir, 'box2D', 'simple', 'n (2 1 1);')


@test
@variants('rotationAware', 'distributedGraph')
def sphere3D_parallelMatchesSerial(runDir):
    return parallelMatchesSerial(runDir, 'sphere3D', 'hierarchical',
                                 'n (1 2 1); order xyz;')


BENT = """
    {
        type            bendingTwistDisplacement;
        origin          (-0.5 0 0);
        spanDirection   (1 0 0);
        bendingDirection (0 1 0);
        span            1;
        tipDisplacement table ((0 0) (0.5 0.12) (1 0));
        twist           table ((0 0) (0.5 15) (1 0));
        value           uniform (0 0 0);
    }
"""


@test
@variants('distributedGraph')
def sphere3D_bentSphereParallelMatchesSerial(runDir):
    """A sphere bent and twisted (not affine), the default nearWall 2: the
    near-wall blend acts (the points differ from nearWall 0's), and
    decomposed runs blend as the serial one (distributed, the second step
    from the halo: the share's control points and the blend's walls')"""
    result = parallelMatchesSerial(runDir, 'sphere3D', 'hierarchical',
                                   'n (1 2 1); order xyz;',
                                   bodyCondition=BENT,
                                   mustLog=r'near-wall blend of [1-9]\d* '
                                           r'\(point, wall\) pairs')
    # The blend acted: without it the points differ
    blended = Case(os.path.join(
        runDir, 'sphere3D-serial-hierarchical2-body'
        + ('-' + VARIANT['suffix'] if VARIANT else '')))
    plain = newCase('sphere3D', runDir, 'bent-noBlend')
    plain.set('system/controlDict', 'endTime', '0.5')
    plain.setConditions(['sphere'], BENT)
    plain.set('constant/dynamicMeshDict',
              'displacementDelaunayGraphCoeffs/nearWall', '0')
    plain.run('moveDynamicMesh')
    change = np.abs(blended.points('0.5') - plain.points('0.5')).max()
    check(change > 1e-4, 'the blend moved no point (%.3g)' % change)
    return result + '; the blend moves points by up to %.3g' % change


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
    case.setConditions(['sphere', 'farField'], AFFINE[1:])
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
@variants('rotationAware', 'distributedGraph')
def sphere3D_subSteppedParallelMatchesSerial(runDir):
    """A large turn of the body in one step: sub-steps and rebuilt graphs,
    decided alike on every processor (no kept graph serves a step: no
    halo)."""
    return parallelMatchesSerial(runDir, 'sphere3D', 'simple', 'n (2 2 1);',
                                 nProcs=4, halo=False, bodyCondition="""    {
        type            affineMotionDisplacement;
        origin          (0 0 0);
        axis            (0 0 1);
        angle           table ((0 0) (0.25 45));
        value           uniform (0 0 0);
    }
""")


@test
@variants('distributedGraph')
def sphere3D_wholeBoundaryMovedParallelMatchesSerial(runDir):
    """The body and the far field moved by one affine motion: the hull of
    the control points moves, so the virtual corners' fit needs every
    point on it and no step takes the halo alone; decomposed runs gather
    all and equal serial."""
    return parallelMatchesSerial(runDir, 'sphere3D', 'hierarchical',
                                 'n (2 2 1); order xyz;', nProcs=4,
                                 halo=False, bodyCondition=AFFINE[1:],
                                 bodyPatches=('sphere', 'farField'))


@test
def sphere3D_threeProcessorsMatchSerial(runDir):
    return parallelMatchesSerial(runDir, 'sphere3D', 'simple',
                                 'n (3 1 1);', nProcs=3)


@test
@variants('graphScale', 'rotationAware', 'distributedGraph')
def sphere3D_fourProcessorsMatchSerial(runDir):
    return parallelMatchesSerial(runDir, 'sphere3D', 'hierarchical',
                                 'n (2 2 1); order xyz;', nProcs=4)


@test
@variants('distributedGraph')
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
