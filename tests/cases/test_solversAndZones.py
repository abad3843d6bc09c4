"""
Case tests: in OpenFOAM's flow solvers (pimpleFoam, rhoPimpleFoam on the
moving box2D) and in dynamicMultiMotionSolverFvMesh's zones (a cellZone of
the whole mesh, a zone around the body, solidBodyDisplacementDelaunayGraph
against OpenFOAM's solidBody solver).
"""

import os
import re
import shutil

import numpy as np

from caseTestLib import (FAMILY, VARIANT, check, checkMesh, decompose,
                         newCase, overlayCase, readPatchPointLabels,
                         stepLines, test, variants)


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
@variants('distributedGraph')
def box2D_pimpleFoamParallelMatchesSerial(runDir):
    """pimpleFoam on 2 processors moves the mesh as the serial run does
    (the body's motion prescribed: the flow does not move it), to 1e-12;
    with distributedGraph the steps after the first take the halo's values
    alone, inside the flow solver's mesh update"""
    serial = overlayCase('box2D', runDir, 'pimpleSerial', 'pimple2D')
    serial.run('pimpleFoam')
    par = overlayCase('box2D', runDir, 'pimpleParallel', 'pimple2D')
    decompose(par, 2, 'n (2 1 1);')
    log = par.run('pimpleFoam', np_=2)
    check(log.rstrip().endswith('End') or 'Finalising parallel run' in log,
          'pimpleFoam did not end')
    par.run('reconstructPar')
    p0, ps, pp = serial.points(), serial.points('0.05'), par.points('0.05')
    moved = np.abs(ps - p0).max()
    check(moved > 1e-3, 'the mesh did not move')
    apart = np.abs(pp - ps).max()/moved
    check(apart < 1e-12, 'parallel differs from serial by %.3g' % apart)
    distributed = VARIANT.get('suffix') == 'distributedGraph'
    halos = re.findall(r'control halo', log)
    check(bool(halos) == distributed,
          '%d halo steps of 5 with a %s graph' % (len(halos), 'distributed'
                                                 if distributed else
                                                 'replicated'))
    checkMesh(par, '0.05')
    return '2 processors move the mesh as serial to %.2g of its motion%s' \
        % (apart, ', %d of 5 steps from the halo' % len(halos)
           if distributed else '')


@test
def box2D_rhoPimpleFoam(runDir):
    case = overlayCase('box2D', runDir, 'rhoPimpleFoam', 'rhoPimple2D')
    if FAMILY == 'foundation':
        # The Foundation's fluid solver's scheme of the pressure work
        case.set('system/fvSchemes', 'divSchemes/div(phi,(p|rho))',
                 'Gauss linear')
    log = case.run('rhoPimpleFoam')
    check(log.rstrip().endswith('End'), 'rhoPimpleFoam did not end')
    lines = stepLines(log)
    check(len(lines) == 5, 'expected 5 motion steps, got %d' % len(lines))
    p0, p = case.points(), case.points('0.005')
    check(np.abs(p - p0).max() > 1e-4, 'mesh did not move')
    checkMesh(case, '0.005')
    return '5 compressible PIMPLE steps on the moving mesh'


# A body free to heave and pitch on springs, released with a velocity and
# a pitch rate; its centre of rotation (the heave line's) is not its
# centre of mass, so that the moment of inertia is corrected by parallel
# axes (which the Foundation's motion writes corrected: read back as
# given, a restart would correct it twice)
SIX_DOF_BODY = """
        type            sixDoFRigidBodyDisplacement;
        mass            2;
        centreOfMass    (0.05 0 0.05);
        momentOfInertia (0.01 0.2 0.2);
        velocity        (0 0.5 0);
        angularMomentum (0 0 -0.2);
        rho             rhoInf;
        rhoInf          1;
        report          on;
        solver          { type symplectic; }
        constraints
        {
            heave
            {
                sixDoFRigidBodyMotionConstraint line;
                centreOfRotation    (-0.1 0 0.05);
                direction           (0 1 0);
            }
            pitch
            {
                sixDoFRigidBodyMotionConstraint axis;
                axis                (0 0 1);
            }
        }
        restraints
        {
            heaveSpring
            {
                sixDoFRigidBodyMotionRestraint linearSpring;
                anchor              (-0.1 0 0.05);
                refAttachmentPt     (-0.1 0 0.05);
                stiffness           20;
                damping             0;
                restLength          0;
            }
        }
        value           uniform (0 0 0);
"""


@test
def box2D_sixDoFBodyRestartsAsOneRun(runDir):
    """A body moved by the flow (sixDoFRigidBodyDisplacement: ESI's, ours
    on the Foundation) in pimpleFoam: a run stopped and restarted from its
    written time continues the body's motion and the mesh as the run
    without the stop does (the body's state and entries written whole).
    Under ESI the body turns about its centre of mass: v1912's condition
    writes its moment of inertia corrected by parallel axes and corrects
    it again on a restart (docs/limits.md)."""
    body = SIX_DOF_BODY
    if FAMILY != 'foundation':
        body = body.replace('(-0.1 0 0.05)', '(0.05 0 0.05)')

    def bodyCase(label):
        case = overlayCase('box2D', runDir, label, 'pimple2D')
        case.setConditions(['body'], '    {' + body + '    }\n')
        case.set('constant/dynamicMeshDict', 'motionSolverLibs',
                 '(delaunayGraphMotion sixDoFRigidBodyMotion)')
        case.set('system/controlDict', 'endTime', '0.06')
        case.set('system/controlDict', 'writeInterval', '3')
        return case

    whole = bodyCase('sixDoFWhole')
    whole.run('pimpleFoam')
    stopped = bodyCase('sixDoFRestarted')
    stopped.set('system/controlDict', 'endTime', '0.03')
    stopped.run('pimpleFoam', log='log.pimpleFoam.first')
    stopped.set('system/controlDict', 'startFrom', 'latestTime')
    stopped.set('system/controlDict', 'endTime', '0.06')
    stopped.run('pimpleFoam', log='log.pimpleFoam.restart')

    p0 = whole.points()
    bodyPoints = readPatchPointLabels(whole, 'body')
    moved = np.abs(whole.points('0.06')[bodyPoints]
                   - p0[bodyPoints]).max()
    check(moved > 1e-3, 'the body moved %.3g only' % moved)
    diffs = []
    for t in ['0.03', '0.06']:
        d = np.abs(stopped.points(t) - whole.points(t)).max()
        diffs.append(d)
    check(max(diffs) <= 1e-12*moved,
          'restarted run differs by %.3g at 0.03 and %.3g at 0.06 (body '
          'moved %.3g)' % (diffs[0], diffs[1], moved))
    checkMesh(stopped, '0.06')
    return 'body moved %.3g; restarted run equal to %.2g, %.2g' \
        % (moved, diffs[0], diffs[1])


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
