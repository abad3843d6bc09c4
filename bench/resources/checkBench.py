#!/usr/bin/python3
"""
The mesh check's cost per step against the map's (bench/README.md, "The
mesh check"), run by bench/checkSpeed:

    checkBench.py -out DIR [-small] [-repeat N]

Cases, each moved by displacementDelaunayGraph (graphUpdate fixed, the
default checked mode) in 20 steps and run by bench/apps/benchMeshCheck,
which times on every step's new points OpenFOAM's polyMesh::checkMeshMotion
and meshMotionCheck::invalid with and without its margin test (the median
of N calls of the former, of N checks each called once a step of the
latter; they must decide alike):

  wingBody  the Table 1 mesh (bench/resources/wingBodyMesh, 350k
            tetrahedra) and motion (the wing bent 20 deg)
  cubeHex   hexahedra: a cube body in a box, 26 graded blocks (blockMesh),
            the body turned 20 deg about z
  cubePoly  polyhedra: polyDualMesh of a coarser cubeHex, the same motion
  cubeHex, cubePoly 2 deg: the same meshes turned 2 deg (0.1 deg a
            step, as a flow solver's time steps move a body)

The map's time per step comes from the motion solver's log line. Prints a
markdown table and writes it to DIR/check.md. Timings are wall clock:
run on an idle machine. Exits non-zero if a run fails or the two checks
disagree; never on a timing.
"""
import argparse
import importlib.machinery
import os
import re
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
bench = importlib.machinery.SourceFileLoader(
    'runBench', os.path.join(here, 'runBench.py')).load_module()

STEPS = 20
COORDS = [-2.0, -0.5, 0.5, 2.0]
GRADING = [0.25, 1, 4]


def cubeBlockMesh(n):
    """blockMeshDict of a cube body (-0.5..0.5) in a box (-2..2): the 26
    blocks around the body, n cells each way, graded towards the body."""
    def v(i, j, k):
        return i + 4*j + 16*k
    verts = '\n'.join('    (%g %g %g)' % (COORDS[i], COORDS[j], COORDS[k])
                      for k in range(4) for j in range(4) for i in range(4))
    blocks, body, far = [], [], []
    for k in range(3):
        for j in range(3):
            for i in range(3):
                if (i, j, k) == (1, 1, 1):
                    continue
                blocks.append(
                    '    hex (%d %d %d %d %d %d %d %d) (%d %d %d) '
                    'simpleGrading (%g %g %g)'
                    % (v(i, j, k), v(i+1, j, k), v(i+1, j+1, k),
                       v(i, j+1, k), v(i, j, k+1), v(i+1, j, k+1),
                       v(i+1, j+1, k+1), v(i, j+1, k+1), n, n, n,
                       GRADING[i], GRADING[j], GRADING[k]))
    for a in range(3):
        for side in (0, 3):
            for p in range(3):
                for q in range(3):
                    def idx(s, u, w):
                        c = [0, 0, 0]
                        c[a], c[(a+1) % 3], c[(a+2) % 3] = s, u, w
                        return v(*c)
                    far.append('            (%d %d %d %d)' % (
                        idx(side, p, q), idx(side, p+1, q),
                        idx(side, p+1, q+1), idx(side, p, q+1)))
        for side in (1, 2):
            def idx(s, u, w):
                c = [0, 0, 0]
                c[a], c[(a+1) % 3], c[(a+2) % 3] = s, u, w
                return v(*c)
            body.append('            (%d %d %d %d)' % (
                idx(side, 1, 1), idx(side, 2, 1), idx(side, 2, 2),
                idx(side, 1, 2)))
    return (bench.HEADER % ('dictionary', 'blockMeshDict') + '''
scale 1;
vertices
(
%s
);
blocks
(
%s
);
edges ();
boundary
(
    body
    {
        type wall;
        faces
        (
%s
        );
    }
    farField
    {
        type patch;
        faces
        (
%s
        );
    }
);
''' % (verts, '\n'.join(blocks), '\n'.join(body), '\n'.join(far)))


def cubeCase(case, n, dual, turn=20):
    os.makedirs(os.path.join(case, 'system'), exist_ok=True)
    bench.write(os.path.join(case, 'system', 'blockMeshDict'),
                cubeBlockMesh(n))
    # The dictionaries of the Table 1 case; the mesh replaced by a real one
    tmp = case + '.setup'
    bench.makeCase(case, tmp, 'displacementDelaunayGraph',
                   'graphUpdate fixed;', ['delaunayGraphMotion'], 1)
    for f in ['controlDict', 'fvSchemes', 'fvSolution']:
        os.replace(os.path.join(tmp, 'system', f),
                   os.path.join(case, 'system', f))
    os.makedirs(os.path.join(case, 'constant'), exist_ok=True)
    os.replace(os.path.join(tmp, 'constant', 'dynamicMeshDict'),
               os.path.join(case, 'constant', 'dynamicMeshDict'))
    bench.run(['rm', '-rf', tmp], os.path.join(case, 'log.rm'))
    bench.run(['blockMesh'], os.path.join(case, 'log.blockMesh'), cwd=case)
    if dual:
        # -concaveMultiCells: the body's corners give concave dual cells
        # with inverted pyramids otherwise
        bench.run(['polyDualMesh', '60', '-overwrite', '-concaveMultiCells'],
                  os.path.join(case, 'log.polyDualMesh'), cwd=case)
    bench.write(os.path.join(case, '0', 'pointDisplacement'),
                bench.HEADER % ('pointVectorField', 'pointDisplacement') + '''
dimensions      [0 1 0 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    body
    {
        type            affineMotionDisplacement;
        origin          (0 0 0);
        axis            (0 0 1);
        angle           table ((0 0) (%d %g));
        value           uniform (0 0 0);
    }
    farField
    {
        type            fixedValue;
        value           uniform (0 0 0);
    }
}
''' % (STEPS, turn))


def runCheck(label, case, repeat):
    text = bench.run(['benchMeshCheck', '-repeat', str(repeat)],
                     os.path.join(case, 'log.benchMeshCheck'), cwd=case,
                     check=False)
    if text is None:
        text = open(os.path.join(case, 'log.benchMeshCheck')).read()
        sys.stderr.write(text[-3000:])
        sys.exit('checkBench: benchMeshCheck failed on ' + label)
    cells = re.search(r'benchMeshCheck: cells (\d+), tetrahedra decided from '
                      r'their points (\d+), with the margin test (\d+), '
                      r'topology (\S+) s', text)
    steps = re.findall(r'benchMeshCheck: step \d+ checkMeshMotion (\S+) s '
                       r'\((\w+)\), meshMotionCheck (\S+) s \((\w+)\), '
                       r'exact (\d+), margin test passed (\d+), exact path '
                       r'only (\S+) s', text)
    moves = re.search(r'reference moves (\d+)', text)
    maps = [float(m) for m in re.findall(r'map (\S+) s', text)]
    # The solver's own check (its subset of the cells, or checkMeshMotion)
    solverChecks = [float(m) for m in
                    re.findall(r'mesh check (\S+) s', text)]
    med = statistics.median
    return {
        'label': label,
        'cells': int(cells.group(1)),
        'fast': int(cells.group(2)),
        'margin': int(cells.group(3)),
        'topology': float(cells.group(4)),
        'openfoam': med(float(s[0]) for s in steps),
        'ours': med(float(s[2]) for s in steps),
        'exact': med(int(s[4]) for s in steps),
        'passed': med(int(s[5]) for s in steps),
        'exactOnly': med(float(s[6]) for s in steps),
        'moves': int(moves.group(1)),
        'valid': sum(s[1] == 'valid' for s in steps),
        'steps': len(steps),
        'map': med(maps) if maps else float('nan'),
        'solverCheck': med(solverChecks) if solverChecks else float('nan'),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('-out', required=True)
    ap.add_argument('-small', action='store_true')
    ap.add_argument('-repeat', type=int, default=5)
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)

    rows = []
    mesh = os.path.join(out, 'mesh')
    if not os.path.exists(os.path.join(mesh, 'constant', 'polyMesh',
                                       'owner')):
        bench.run([os.path.join(here, 'wingBodyMesh'), '-case', mesh]
                  + (['-scale', '3'] if args.small else []),
                  os.path.join(out, 'log.wingBodyMesh'))
    case = os.path.join(out, 'wingBody')
    bench.makeCase(mesh, case, 'displacementDelaunayGraph',
                   'graphUpdate fixed;', ['delaunayGraphMotion'], 1)
    rows.append(runCheck('wingBody (tetrahedra)', case, args.repeat))

    for label, name, n, dual, turn in [
            ('cubeHex (hexahedra)', 'cubeHex', 6 if args.small else 22,
             False, 20),
            ('cubePoly (polyhedra)', 'cubePoly', 4 if args.small else 12,
             True, 20),
            ('cubeHex, 2 deg', 'cubeHexSlow', 6 if args.small else 22,
             False, 2),
            ('cubePoly, 2 deg', 'cubePolySlow', 4 if args.small else 12,
             True, 2)]:
        case = os.path.join(out, name)
        cubeCase(case, n, dual, turn)
        rows.append(runCheck(label, case, args.repeat))

    f = bench.fmt
    text = ('### The mesh check per step\n\nMachine: %s. Medians over %d '
            'steps (each timing the median of %d runs); wall seconds.\n\n'
            % (bench.machine(), STEPS, args.repeat))
    text += ('| case | cells | four-point tets | margin test: cells, '
             'passed a step, reference moves | exact path (cells) | '
             'map | solver\'s check | checkMeshMotion | meshMotionCheck | '
             'without the margin test | meshMotionCheck / map | '
             'topology (once) |\n'
             '|---|---|---|---|---|---|---|---|---|---|---|---|\n')
    for r in rows:
        text += ('| %s | %d | %d | %d, %d, %d | %d | %s | %s | %s | %s | %s '
                 '| %.1f | %s |\n'
                 % (r['label'], r['cells'], r['fast'], r['margin'],
                    r['passed'], r['moves'], r['exact'],
                    f(r['map']), f(r['solverCheck']), f(r['openfoam']),
                    f(r['ours']), f(r['exactOnly']), r['ours']/r['map'],
                    f(r['topology'])))
    bench.write(os.path.join(out, 'check.md'), text)
    print(text)


if __name__ == '__main__':
    main()
