"""
Case tests of the Foundation's OpenFOAM only (openfoam.org 12 on; skipped
under ESI's, which has neither): the adapter's topoChange and distribute.
A refiner (fvMeshTopoChangers) refines a hexahedral box while its walls
rotate rigidly: on 12 and 13 a clear FatalError (their motion solvers'
base cannot map points0), from 14 on the rotation exact on the refined
points. A load balancer (fvMeshDistributors) moves cells between
processors in the middle of a run: the graphs are made again and the
points equal the serial run's.
"""

import math
import os
import re
import shutil

import numpy as np

import foamFamily
from caseTestLib import (FAMILY, Case, Skipped, check, checkMesh, newCase,
                         rotationMatrix, stepLines, test)


def foundationOnly(what):
    if FAMILY != 'foundation':
        raise Skipped('%s: %s is the Foundation\'s (ESI has none)'
                      % (FAMILY, what))


HEADER = """FoamFile
{
    version 2.0; format ascii; class %s; object %s;
}
"""

# A closed unit box of 8^3 hexahedra, its walls rotating rigidly about an
# axis through its centre; the flow at rest (incompressibleFluid)
BOX = {
    'system/blockMeshDict': HEADER % ('dictionary', 'blockMeshDict') + """
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (8 8 8) simpleGrading (1 1 1));
boundary (walls { type wall; faces ((0 3 2 1) (4 5 6 7) (0 4 7 3)
    (1 2 6 5) (0 1 5 4) (3 7 6 2)); });
""",
    'system/controlDict': HEADER % ('dictionary', 'controlDict') + """
application     pimpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         0.75;
deltaT          0.25;
writeControl    timeStep;
writeInterval   1;
writeFormat     ascii;
writePrecision  17;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
""",
    'system/fvSchemes': HEADER % ('dictionary', 'fvSchemes') + """
ddtSchemes          { default Euler; }
gradSchemes         { default Gauss linear; }
divSchemes
{
    default         none;
    div(phi,U)      Gauss linear;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes    { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes       { default corrected; }
""",
    'system/fvSolution': HEADER % ('dictionary', 'fvSolution') + """
solvers
{
    "(p|pcorr).*" { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; }
    "U.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8;
            relTol 0; }
}
PIMPLE
{
    correctPhi no; nOuterCorrectors 1; nCorrectors 2;
    nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0;
}
""",
    'constant/physicalProperties': HEADER % ('dictionary',
                                             'physicalProperties') + """
viscosityModel  constant;
nu              [0 2 -1 0 0 0 0] 0.01;
""",
    'constant/momentumTransport': HEADER % ('dictionary',
                                            'momentumTransport') + """
simulationType  laminar;
""",
    'constant/dynamicMeshDict': HEADER % ('dictionary', 'dynamicMeshDict') + """
mover
{
    type            motionSolver;
    libs            ("libdelaunayGraphMotion.so");
    motionSolver    displacementDelaunayGraph;
}
topoChanger
{
    type            refiner;
    libs            ("libfvMeshTopoChangers.so");
    refineInterval  1;
    field           p;
    lowerRefineLevel -1e30;
    upperRefineLevel 1e30;
    unrefineLevel   -1e30;
    nBufferLayers   1;
    maxRefinement   1;
    maxCells        100000;
    dumpLevel       false;
}
""",
    '0/U': HEADER % ('volVectorField', 'U') + """
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField { walls { type movingWallVelocity; value uniform (0 0 0); } }
""",
    '0/p': HEADER % ('volScalarField', 'p') + """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { walls { type zeroGradient; } }
""",
    '0/pointDisplacement': HEADER % ('pointVectorField',
                                     'pointDisplacement') + """
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    walls
    {
        type            angularOscillatingDisplacement;
        axis            (1 2 3);
        origin          (0.5 0.5 0.5);
        angle0          0;
        amplitude       0.3;
        omega           1;
        value           uniform (0 0 0);
    }
}
""",
}


@test
def refinedBox_refinerWithTheMotion(runDir):
    """The refiner refines every cell once (p is within its bounds
    everywhere) at the start of the second step, after the first motion.
    12 and 13 have no rest position for the points a refinement adds
    (points0MotionSolver::topoChange is not implemented: an abort, for
    their own solvers too): the run must stop there with our FatalError
    naming the cause and the way out, nothing written for that time. From
    14 on (not built here) topoChange maps points0 and the graphs are made
    again: each point, rotated back by the walls' angle, must be a point
    of the refined box at rest, on the lattice of 1/16, to 1e-12."""
    foundationOnly('the refiner (fvMeshTopoChangers)')
    path = os.path.join(runDir, 'refinedBox')
    shutil.rmtree(path, ignore_errors=True)
    for rel, text in BOX.items():
        os.makedirs(os.path.join(path, os.path.dirname(rel)), exist_ok=True)
        with open(os.path.join(path, rel), 'w') as f:
            f.write(text)
    case = Case(path)
    case.run('blockMesh')
    if not foamFamily.pointMeshMovers():
        log = case.run('pimpleFoam', fail=True)
        check(re.search(r'Selected [1-9]\d* cells for refinement', log),
              'no refinement in the log:\n' + log[-3000:])
        check("the mesh's topology changed" in log and 'mover none' in log,
              'no FatalError naming the topology change:\n' + log[-3000:])
        check('Not implemented' not in log, 'the base aborted first')
        check(case.times() == ['0', '0.25'],
              'written times %s: the refined step written' % case.times())
        checkMesh(case, '0.25')
        return 'refinement refused with a FatalError naming it; 0.25 valid'
    log = case.run('pimpleFoam')
    check(re.search(r'Selected [1-9]\d* cells for refinement', log),
          'no refinement in the log:\n' + log[-3000:])
    n0 = len(case.points())
    o = np.array([0.5, 0.5, 0.5])
    worst = 0
    nMax = n0
    for t in ['0.25', '0.5', '0.75']:
        check(os.path.exists(case.file(t, 'polyMesh', 'points')),
              'no points written at %s' % t)
        p = case.points(t)
        nMax = max(nMax, len(p))
        R = rotationMatrix([1, 2, 3], 0.3*math.sin(float(t)))
        q = (p - o) @ R + o          # rotated back: R^T (p - o) + o
        worst = max(worst, np.abs(q*16 - np.round(q*16)).max()/16)
        checkMesh(case, t)
    check(nMax > n0, 'the mesh was not refined (%d points)' % n0)
    check(worst < 1e-12, 'rotation after refinement off the refined '
          'lattice by %.3g' % worst)
    return 'refined from %d to %d points; the rotation exact to %.2g' \
        % (n0, nMax, worst)


def addInternalPatch(case):
    """An empty patch 'internal' of type internal after the others, and
    its entry in pointDisplacement"""
    path = case.file('constant', 'polyMesh', 'boundary')
    text = open(path).read()
    nFaces = int(re.search(r'nFaces:\s*(\d+)', open(case.file(
        'constant', 'polyMesh', 'owner')).read()).group(1))
    m = re.search(r'\n(\d+)\s*\n\(', text)
    n = int(m.group(1))
    text = text[:m.start(1)] + str(n + 1) + text[m.end(1):]
    end = text.rfind(')')
    text = text[:end] + '    internal\n    {\n        type internal;\n' \
        '        nFaces 0;\n        startFace %d;\n    }\n' % nFaces \
        + text[end:]
    open(path, 'w').write(text)
    pd = open(case.file('0', 'pointDisplacement')).read()
    end = pd.rfind('}')
    pd = pd[:end] + '    internal { type internal; }\n' + pd[end:]
    case.write('0/pointDisplacement', pd)


@test
def box2D_loadBalancedRunMatchesSerial(runDir):
    """Decomposed unevenly (a quarter of the cells on one processor), the
    distributor balances the mesh at the second step, before the motion:
    distribute maps points0 and the displacement, and the graphs are made
    again. The points must equal the serial run's (reconstructPar)."""
    foundationOnly('load balancing (fvMeshDistributors)')
    serial = newCase('box2D', runDir, 'serial-balanced')
    par = newCase('box2D', runDir, 'parallel-balanced')
    for case in (serial, par):
        case.set('system/controlDict', 'endTime', '0.75')
    slog = serial.run('moveDynamicMesh')

    foamFamily.convert(par.path)
    # The Foundation's distributor asks for a patch of type internal (its
    # blockMesh tutorials have one, empty)
    addInternalPatch(par)
    with open(par.file('constant', 'dynamicMeshDict'), 'a') as f:
        f.write("""
distributor
{
    type            distributor;
    libs            ("libfvMeshDistributors.so");
    redistributionInterval 2;
    maxImbalance    0.1;
}
""")
    # cellDecomposition: the cells of x below the first quarter of the
    # points' span on processor 1, the others on 0
    owner = open(par.file('constant', 'polyMesh', 'owner')).read()
    nCells = int(re.search(r'nCells:\s*(\d+)', owner).group(1))
    cells = np.zeros(nCells, dtype=int)
    cells[:nCells//4] = 1
    par.write('constant/cellDecomposition', HEADER % (
        'labelList', 'cellDecomposition') + '%d\n(\n%s\n)\n'
        % (nCells, '\n'.join(str(c) for c in cells)))
    par.write('system/decomposeParDict', HEADER % (
        'dictionary', 'decomposeParDict') + """
numberOfSubdomains 2;
decomposer      manual;
distributor     simple;
manualCoeffs    { dataFile "cellDecomposition"; }
simpleCoeffs    { n (2 1 1); }
""")
    par.run('decomposePar')
    log = par.run('moveDynamicMesh', np_=2)
    check('Redistributing mesh' in log,
          'the distributor did not redistribute:\n' + log[-3000:])
    check(len(stepLines(log)) == len(stepLines(slog)),
          'step lines: %d in parallel, %d in serial'
          % (len(stepLines(log)), len(stepLines(slog))))
    par.run('reconstructPar')
    # After a redistribution reconstructPar numbers the points otherwise:
    # compared as sets (both sorted by their coordinates to 1e-9)
    worst = 0
    for t in ['0.25', '0.5', '0.75']:
        ps, pp = serial.points(t), par.points(t)
        check(ps.shape == pp.shape, 'point counts differ at %s' % t)
        ps = ps[np.lexsort(np.round(ps, 9).T[::-1])]
        pp = pp[np.lexsort(np.round(pp, 9).T[::-1])]
        worst = max(worst, np.abs(ps - pp).max()/np.abs(ps).max())
    check(worst < 1e-12, 'balanced run differs from serial by %.3g' % worst)
    checkMesh(par, '0.75')
    return 'redistributed at the second step; serial points to %.2g' % worst
