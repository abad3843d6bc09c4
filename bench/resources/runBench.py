#!/usr/bin/python3
"""
The benchmark of bench/README.md, run by bench/run: every figure measured in
this run, on this machine.

    runBench.py -out DIR [-small] [-np N] [-noScaling]

1. Table 1 case (after Liu, Qin & Xia 2006, Sec. 3.5): a wing-body Euler
   mesh of tetrahedra (bench/resources/wingBodyMesh), the wing bent 20 deg
   about its root in 20 steps of 1 deg, moved by displacementDelaunayGraph
   (graphUpdate fixed and everyStep), OpenFOAM's displacementLaplacian and
   displacementSBRStress (quadratic inverseDistance diffusivity on the
   wing) and a Batina spring analogy (bench/src/displacementSpringAnalogy,
   50 Jacobi iterations per step at most). Each runs benchMotionSolver
   (bench/apps): the motion solver's own time (newPoints) apart from
   OpenFOAM's fvMesh::movePoints; peak memory; the final mesh's checkMesh.
2. Parallel: the Table 1 case on 1 and N processors (the parallel-capable
   solvers), and the largest difference from the serial points.
3. Scaling: bench/scaling/benchScaling (the core alone): build, locate and
   map against the number of points, 2D and 3D, beside a STREAM triad.

Writes DIR/*.md, DIR/*.png and DIR/cases/. Exits non-zero if a run fails or
a mesh moved by displacementDelaunayGraph is invalid; never on a timing.
"""
import argparse
import importlib.machinery
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
project = os.path.abspath(os.path.join(here, '..', '..'))
qualityTable = importlib.machinery.SourceFileLoader(
    'meshQualityTable', os.path.join(project, 'bin', 'meshQualityTable')
).load_module()
sys.path.insert(0, os.path.join(project, 'bin'))
from foamFiles import readPoints                    # noqa: E402

STEPS = 20              # of 1 deg
ROOT_Z = 0.5            # the wing's root: the body's radius
SPAN = 3.0              # root to tip

SOLVERS = [
    # label, motionSolver, coefficients, libraries, parallel
    ('delaunayGraph fixed', 'displacementDelaunayGraph',
     'graphUpdate fixed;', ['delaunayGraphMotion'], True),
    ('delaunayGraph everyStep', 'displacementDelaunayGraph',
     'graphUpdate everyStep;', ['delaunayGraphMotion'], True),
    # The rotation-aware map (issue: its cost beside the barycentric one's)
    ('delaunayGraph fixed, rotation-aware', 'displacementDelaunayGraph',
     'graphUpdate fixed; mapping rotationAware;', ['delaunayGraphMotion'],
     False),
    ('delaunayGraph everyStep, rotation-aware', 'displacementDelaunayGraph',
     'graphUpdate everyStep; mapping rotationAware;',
     ['delaunayGraphMotion'], False),
    # The paper's method as it is: no check of the moved mesh (the graph
    # is still checked and sub-stepped)
    ('delaunayGraph fixed, no mesh check', 'displacementDelaunayGraph',
     'graphUpdate fixed; checkMeshMotion false;', ['delaunayGraphMotion'],
     False),
    ('delaunayGraph everyStep, no mesh check', 'displacementDelaunayGraph',
     'graphUpdate everyStep; checkMeshMotion false;',
     ['delaunayGraphMotion'], False),
    # A serial run's loops (the check, the blend's fits, the validity test)
    # take every core (OpenMP): here on one, as OpenFOAM's solvers run
    ('delaunayGraph fixed, one thread', 'displacementDelaunayGraph',
     'graphUpdate fixed;', ['delaunayGraphMotion'], False),
    ('displacementLaplacian', 'displacementLaplacian',
     'diffusivity quadratic inverseDistance (wing);', ['fvMotionSolvers'],
     True),
    ('displacementSBRStress', 'displacementSBRStress',
     'diffusivity quadratic inverseDistance (wing);', ['fvMotionSolvers'],
     True),
    ('spring analogy (Batina)', 'displacementSpringAnalogy',
     'maxIter 50; tolerance 1e-6;', ['springAnalogyMotion'], False),
]
REFERENCE = 'displacementLaplacian'
# The environment of a row's run beyond the bench's own
ENVIRONMENT = {'delaunayGraph fixed, one thread': {'OMP_NUM_THREADS': '1'}}

HEADER = '''FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    object      %s;
}
'''


def caseName(label):
    return re.sub(r'[^A-Za-z0-9]+', '_', label).strip('_')


def run(cmd, log, cwd=None, check=True, env=None):
    """Run cmd (a list) with output to log, env added to the environment;
    return the output"""
    with open(log, 'w') as out:
        rc = subprocess.call(cmd, cwd=cwd, stdout=out,
                             stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL,
                             env=dict(os.environ, **env) if env else None)
    text = open(log).read()
    if check and rc != 0:
        sys.stderr.write(text[-3000:])
        sys.exit('runBench: %s failed (rc %d), log %s'
                 % (' '.join(cmd), rc, log))
    return text if rc == 0 else None


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)


def bendingTable():
    """Tip deflection at time t for a bending of t deg: the quadratic
    deflection's slope at the tip, 2 w/span, is tan(t)"""
    rows = ' '.join('(%d %.12g)' % (t, 0.5*SPAN*math.tan(math.radians(t)))
                    for t in range(STEPS + 1))
    return 'table (%s)' % rows


def makeCase(mesh, case, solver, coeffs, libs, np):
    if os.path.exists(case):
        shutil.rmtree(case)
    os.makedirs(os.path.join(case, 'constant'))
    os.symlink(os.path.relpath(os.path.join(mesh, 'constant', 'polyMesh'),
                               os.path.join(case, 'constant')),
               os.path.join(case, 'constant', 'polyMesh'))
    write(os.path.join(case, 'system', 'controlDict'),
          HEADER % ('dictionary', 'controlDict') + '''
application     benchMotionSolver;
libs            (delaunayGraphMotion);
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %d;
deltaT          1;
writeControl    timeStep;
writeInterval   %d;
writeFormat     ascii;
writePrecision  17;
timeFormat      general;
runTimeModifiable false;
''' % (STEPS, STEPS))
    write(os.path.join(case, 'system', 'fvSchemes'),
          HEADER % ('dictionary', 'fvSchemes') + '''
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
''')
    # OpenFOAM's own tutorials' settings for the displacement equation
    write(os.path.join(case, 'system', 'fvSolution'),
          HEADER % ('dictionary', 'fvSolution') + '''
solvers
{
    "cellDisplacement.*"
    {
        solver          GAMG;
        tolerance       1e-6;
        relTol          0;
        smoother        GaussSeidel;
    }
}
''')
    write(os.path.join(case, 'system', 'decomposeParDict'),
          HEADER % ('dictionary', 'decomposeParDict') + '''
numberOfSubdomains %d;
method          hierarchical;
coeffs          { n (%d 1 1); }
''' % (np, np))
    write(os.path.join(case, 'constant', 'dynamicMeshDict'),
          HEADER % ('dictionary', 'dynamicMeshDict') + '''
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (%s);
motionSolver        %s;
%sCoeffs
{
    %s
}
''' % (' '.join(libs), solver, solver, coeffs))
    write(os.path.join(case, '0', 'pointDisplacement'),
          HEADER % ('pointVectorField', 'pointDisplacement') + '''
dimensions      [0 1 0 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    wing
    {
        // Deflection quadratic along the span, its slope at the tip
        // tan(t deg) at time t
        type            bendingTwistDisplacement;
        origin          (0 0 %g);
        spanDirection   (0 0 1);
        bendingDirection (0 1 0);
        span            %g;
        tipDisplacement %s;
        bendingExponent 2;
        value           uniform (0 0 0);
    }
    body
    {
        type            fixedValue;
        value           uniform (0 0 0);
    }
    farField
    {
        type            fixedValue;
        value           uniform (0 0 0);
    }
    symmetry
    {
        type            symmetryPlane;
    }
}
''' % (ROOT_Z, SPAN, bendingTable()))


def median(x):
    return sorted(x)[len(x)//2] if x else float('nan')


def parseBench(text):
    """The figures benchMotionSolver and our solver's log lines print"""
    out = {}
    for key, value in re.findall(r'^benchMotionSolver: (\w+) (\S+)', text,
                                 re.M):
        if key != 'step':
            out[key] = float(value)
    pairs = [(float(a), float(b)) for a, b in re.findall(
        r'^benchMotionSolver: step \d+ solver (\S+) s, movePoints (\S+) s',
        text, re.M)]
    out['median'] = median([a for a, _ in pairs])
    # The motion solver's work against movePoints on the same step
    out['ratioMedian'] = median([a/b for a, b in pairs if b > 0])
    split = {'build': 0.0, 'locate': 0.0, 'map': 0.0, 'near-wall blend': 0.0,
             'mesh check': 0.0, 'control gather': 0.0, 'control halo': 0.0}
    for line in re.findall(r'^displacementDelaunayGraph: graph .*$', text,
                           re.M):
        for key in split:
            m = re.search(r'\b%s (\S+) s' % key, line)
            if m:
                split[key] += float(m.group(1))
    out['split'] = split
    out['subSteps'] = sum(int(n) for n in
                          re.findall(r', (\d+) sub-step\(s\)', text))
    springs = re.findall(r'(\d+) iterations?', text)
    out['iterations'] = [int(n) for n in springs]
    return out


def stopReason(text):
    """Why an OpenFOAM run stopped, from its log"""
    if 'sigFpe' in text:
        return 'floating-point exception (tangled mesh)'
    m = re.search(r'FOAM FATAL (?:IO )?ERROR:?\s*\n(.*)', text)
    return m.group(1).strip() if m else 'crashed'


def failure(text):
    """Why and when a benchMotionSolver run stopped"""
    steps = re.findall(r'^benchMotionSolver: step (\d+)', text, re.M)
    at = int(steps[-1]) + 1 if steps else 1
    return 'failed at step %d: %s' % (at, stopReason(text))


def benchCase(case, steps, env=None):
    """benchMotionSolver on case (env added to the environment): its
    figures, and the quality of the last step's mesh or why it failed"""
    log = os.path.join(case, 'log.benchMotionSolver')
    text = run(['benchMotionSolver', '-case', case], log, check=False,
               env=env)
    if text is None:
        # A solver that fails (a tangled mesh: floating-point exception or
        # a FatalError) is a result, not the benchmark's failure
        r = parseBench(open(log).read())
        r['failed'] = failure(open(log).read())
    else:
        r = parseBench(text)
        r['quality'] = qualityTable.figures(case, str(steps))
    return r


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return '-'
    if x == 0:
        return '0'
    if abs(x) >= 100:
        return '%.0f' % x
    return '%.*g' % (digits, x)


def machine():
    cpu = 'unknown CPU'
    try:
        for line in open('/proc/cpuinfo'):
            if line.startswith('model name'):
                cpu = line.split(':', 1)[1].strip()
                break
    except OSError:
        pass
    mem = 0
    for line in open('/proc/meminfo'):
        if line.startswith('MemTotal'):
            mem = int(line.split()[1])/1024.0**2
    osName = 'Linux'
    if os.path.exists('/etc/os-release'):
        m = re.search(r'PRETTY_NAME="([^"]*)"', open('/etc/os-release').read())
        osName = m.group(1) if m else osName
    cgal = '?'
    v = '/usr/include/CGAL/version.h'
    if os.path.exists(v):
        m = re.search(r'#define CGAL_VERSION (\S+)', open(v).read())
        cgal = m.group(1) if m else cgal
    gcc = subprocess.run(['g++', '-dumpfullversion'], capture_output=True,
                         text=True).stdout.strip()
    return ('%s, %d cores, %.1f GB; %s (kernel %s); OpenFOAM %s (%s), '
            'CGAL %s, g++ %s'
            % (cpu, os.cpu_count(), mem, osName, platform.release(),
               os.environ.get('WM_PROJECT_VERSION', '?'),
               os.environ.get('WM_OPTIONS', '?'), cgal, gcc))


def meshSize(mesh):
    text = open(os.path.join(mesh, 'log.checkMesh')).read()
    cells = int(re.search(r'^\s*cells:\s+(\d+)', text, re.M).group(1))
    points = int(re.search(r'^\s*points:\s+(\d+)', text, re.M).group(1))
    tets = re.search(r'^\s*tetrahedra:\s+(\d+)', text, re.M)
    return cells, points, int(tets.group(1)) if tets else 0


def table1(out, mesh, np, small):
    cells, points, tets = meshSize(mesh)
    results = {}
    for label, solver, coeffs, libs, parallel in SOLVERS:
        case = os.path.join(out, 'cases', caseName(label))
        makeCase(mesh, case, solver, coeffs, libs, np)
        print('runBench: %s (serial)' % label, flush=True)
        r = benchCase(case, STEPS, ENVIRONMENT.get(label))
        if 'failed' in r:
            print('runBench: %s failed: %s' % (label, r['failed']))
        r['case'] = case
        results[label] = r
    original = qualityTable.figures(mesh, '0')

    ref = results[REFERENCE]
    refStep = (ref['solverTotal']/ref['steps']
               if 'failed' not in ref else float('nan'))
    refMedian = ref.get('median', float('nan'))
    rows = [
        '| motion solver | solver, 20 steps (s) | mean step (s) | x faster '
        '(mean) | median step (s) | x faster (median) | first step (s) | '
        'movePoints per step (s) | solver / movePoints, same step '
        '(median, %) | whole step (s) | peak memory (MB) | '
        'above the mesh (MB) | max non-orth (deg) | max skewness | '
        'min volume | negative volumes |',
        '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|',
        '| (original mesh) | | | | | | | | | | | | %.1f | %s | %s | %d |'
        % (original['nonOrth'], fmt(original['skew']),
           fmt(original['minVol']), original['negative'])]
    for label, r in results.items():
        if 'failed' in r:
            rows.append('| %s | %s | | | | | | | | | | | | | | |'
                        % (label, r['failed']))
            continue
        n = r['steps']
        step = r['solverTotal']/n
        q = r['quality']
        rows.append(
            '| %s | %s | %s | %s | %s | %s | %s | %s | %.0f | %s | %.0f | '
            '%.0f | %.1f | %s | %s | %d |'
            % (label, fmt(r['solverTotal']), fmt(step), fmt(refStep/step),
               fmt(r['median']), fmt(refMedian/r['median']),
               fmt(r['solverFirst']),
               fmt(r['movePointsTotal']/n), 100*r['ratioMedian'],
               fmt((r['solverTotal'] + r['movePointsTotal'])/n),
               r['peakRSS'], r['peakRSS'] - r['meshRSS'], q['nonOrth'],
               fmt(q['skew']), fmt(q['minVol']), q['negative']))

    split = ['| delaunayGraph | build (s) | locate (s) | map (s) | near-wall '
             'blend (s) | mesh check (s) | rest (s) | solver total (s) | '
             'sub-steps |',
             '|---|---|---|---|---|---|---|---|---|']
    for label, r in results.items():
        if not label.startswith('delaunayGraph') or 'failed' in r:
            continue
        s = r['split']
        rest = r['solverTotal'] - sum(s.values())
        split.append('| %s | %s | %s | %s | %s | %s | %s | %s | %d |'
                     % (label[len('delaunayGraph '):], fmt(s['build']),
                        fmt(s['locate']), fmt(s['map']),
                        fmt(s['near-wall blend']), fmt(s['mesh check']),
                        fmt(rest),
                        fmt(r['solverTotal']), r['subSteps']))

    # The first step's page faults at the probe's cost (each run's own)
    first = ['| motion solver | first step (s) | page faults in it | their '
             'cost (s) | first step less them (s) | a page fault (us) |',
             '|---|---|---|---|---|---|']
    for label, r in results.items():
        if 'failed' in r or 'solverFirstFaults' not in r:
            continue
        cost = r['solverFirstFaults']*r['firstTouch']*1e-6
        first.append('| %s | %s | %d | %s | %s | %s |'
                     % (label, fmt(r['solverFirst']),
                        r['solverFirstFaults'], fmt(cost),
                        fmt(r['solverFirst'] - cost),
                        fmt(r['firstTouch'], 2)))

    spring = results[SOLVERS[-1][0]].get('iterations', [])
    text = ('## Table 1 case: wing-body, %d tetrahedra (%d cells), %d points'
            '\n\nThe wing bent 20 deg about its root in %d steps of 1 deg '
            '(deflection quadratic along the span, its slope at the tip '
            'tan(t); the tip rises span/2 tan(t)). '
            '"solver" is the motion solver\'s own work '
            '(motionSolver::newPoints); "whole step" adds OpenFOAM\'s '
            'fvMesh::movePoints (geometry, fluxes), as a flow solver\'s '
            'mesh.update() pays it, without moveDynamicMesh\'s full '
            'checkMesh. Memory: the process\'s high-water mark, and that '
            'less the resident size once the mesh is read. "x faster": '
            'against %s, on the mean step (the first step\'s graph and '
            'any rebuild included) and on the median step (a step as most '
            'are).\n\n'
            % (tets, cells, points, STEPS, REFERENCE)
            + '\n'.join(rows) + '\n\n'
            + 'Spring analogy: Jacobi iterations per step %s (limit 50).\n\n'
            % (', '.join(str(i) for i in spring) if spring else '-')
            + '### Where displacementDelaunayGraph\'s time goes (20 steps)\n\n'
            + '\n'.join(split) + '\n\n'
            + '### The first step and the kernel\'s page faults\n\n'
            'The minor page faults of each run\'s first step (its set-up\'s '
            'fresh memory: a graph, a blend, a check, a matrix), at the cost '
            'of one on this machine: benchMotionSolver\'s probe, the first '
            'write of 64 MB less a second, per 4 KB page (it depends on the '
            'machine and its virtualisation).\n\n'
            + '\n'.join(first) + '\n')
    bad = [label for label, r in results.items()
           if label.startswith('delaunayGraph')
           and ('failed' in r or r['quality']['negative']
                or r['quality']['wrong'])]
    return text, results, bad


def runDecomposed(serialCase, case, np_, edit=None):
    """A copy of a serial bench case, edited (edit(case)) if given,
    decomposed, run on np_ processors and reconstructed: (parsed results,
    the log's text, the largest difference from the serial points), or
    (None, why it failed, None)"""
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(serialCase, case, symlinks=True,
                    ignore=shutil.ignore_patterns('log.*', str(STEPS)))
    if edit:
        edit(case)
    run(['decomposePar', '-force', '-case', case],
        os.path.join(case, 'log.decomposePar'))
    log = os.path.join(case, 'log.benchMotionSolver')
    text = run(['mpirun', '--allow-run-as-root', '--oversubscribe',
                '-np', str(np_), 'benchMotionSolver', '-parallel',
                '-case', case], log, check=False)
    if text is None:
        return None, failure(open(log).read()), None
    run(['reconstructPar', '-time', str(STEPS), '-case', case],
        os.path.join(case, 'log.reconstructPar'))
    return parseBench(text), text, pointsDifference(serialCase, case)


def judgeDecomposed(what, r, why, diff, bad):
    """A run of ours decomposed (runDecomposed's result): its failure or
    its difference from the serial points listed in bad; whether it ran"""
    if r is None:
        bad.append('%s %s' % (what, why))
        return False
    if not diff < 1e-9:
        bad.append('%s differs from serial by %g' % (what, diff))
    return True


def parallelRuns(out, results, np):
    rows = ['| motion solver | processors | solver per step (s) | speed-up | '
            'median step (s) | movePoints per step (s) | solver / '
            'movePoints, same step (median, %) | peak memory, all '
            'processors (MB) | largest difference from serial points |',
            '|---|---|---|---|---|---|---|---|---|']
    bad = []
    for label, solver, coeffs, libs, parallel in SOLVERS:
        serial = results[label]
        if not parallel or 'failed' in serial:
            continue
        print('runBench: %s (%d processors)' % (label, np), flush=True)
        r, why, diff = runDecomposed(serial['case'],
                                     serial['case'] + '_np%d' % np, np)
        # OpenFOAM's solvers differ from their serial runs by design
        ran = judgeDecomposed('%s on %d processors' % (label, np), r, why,
                              diff, bad if label.startswith('delaunayGraph')
                              else [])
        if not ran:
            rows.append('| %s | %d | %s | | | | | | |' % (label, np, why))
            continue
        s1 = serial['solverTotal']/serial['steps']
        sN = r['solverTotal']/r['steps']
        rows.append('| %s | 1 | %s | 1 | %s | %s | %.0f | %.0f | |'
                    % (label, fmt(s1), fmt(serial['median']),
                       fmt(serial['movePointsTotal']/serial['steps']),
                       100*serial['ratioMedian'], serial['peakRSS']))
        rows.append('| %s | %d | %s | %s | %s | %s | %.0f | %.0f | %s |'
                    % (label, np, fmt(sN), fmt(s1/sN), fmt(r['median']),
                       fmt(r['movePointsTotal']/r['steps']),
                       100*r['ratioMedian'], r['peakRSS'], fmt(diff)))
    text = ('## Parallel: the Table 1 case on 1 and %d processors\n\n'
            'Decomposed with hierarchical (%d 1 1); the spring analogy '
            'reference is serial only.\n\n' % (np, np)
            + '\n'.join(rows) + '\n')
    more, badShares = distributedRuns(results)
    return text + more, bad + badShares


def decomposition(np_, n, distributed):
    """The edit of a graphUpdate fixed case for runDecomposed: np_
    processors, hierarchical n, the graph distributed or replicated"""
    def edit(case):
        dmd = os.path.join(case, 'constant', 'dynamicMeshDict')
        write(dmd, open(dmd).read().replace(
            'graphUpdate fixed;', 'graphUpdate fixed; distributedGraph %s;'
            % ('true' if distributed else 'false')))
        dpd = os.path.join(case, 'system', 'decomposeParDict')
        write(dpd, re.sub(r'n \([^)]*\)', 'n %s' % n, re.sub(
            r'numberOfSubdomains\s+\d+', 'numberOfSubdomains %d' % np_,
            open(dpd).read())))
    return edit


def distributedRuns(results):
    """The Table 1 case, graphUpdate fixed, on 2, 4 and 8 processors
    (oversubscribed beyond the cores: memory and graph sizes, not
    speed-ups), the graph replicated and distributed (distributedGraph)"""
    serial = results.get('delaunayGraph fixed', {})
    if 'case' not in serial:
        return '', []
    rows = ['| processors | graph | largest graph (vertices) | of nc/P | '
            'builds | build, all steps (s) | control exchange per step (s) | '
            'solver per step (s) | largest processor\'s peak memory (MB) | '
            'largest difference from serial points |',
            '|---|---|---|---|---|---|---|---|---|---|']
    bad = []
    nControl = None
    for np_, n in ((2, '(2 1 1)'), (4, '(2 2 1)'), (8, '(2 2 2)')):
        for distributed in (False, True):
            label = 'distributed' if distributed else 'replicated'
            print('runBench: Table 1 fixed, %s graph, %d processors'
                  % (label, np_), flush=True)
            r, out, diff = runDecomposed(
                serial['case'], serial['case'] + '_np%d_%s' % (np_, label),
                np_, decomposition(np_, n, distributed))
            if not judgeDecomposed('Table 1 fixed, %s, %d processors'
                                   % (label, np_), r, out, diff, bad):
                rows.append('| %d | %s | %s | | | | | | | |'
                            % (np_, label, out))
                continue
            m = re.search(r'\(of (\d+) control points\)', out)
            if distributed and m:
                nControl = int(m.group(1))
            sizes = [int(v) for v in re.findall(
                r'largest share (\d+) vertices' if distributed else
                r'graph (?:.*?, )?(\d+) vertices', out)]
            largest = max(sizes) if sizes else 0
            nc = nControl or largest
            builds = sum(int(v) for v in re.findall(r'\((\d+) build\(s\)',
                                                    out))
            rows.append('| %d | %s | %d | %.2f | %d | %s | %s | %s | %.0f '
                        '| %s |'
                        % (np_, label, largest,
                           largest/(nc/np_) if nc else 0, builds,
                           fmt(r['split']['build']),
                           fmt((r['split']['control gather']
                                + r['split']['control halo'])/r['steps']),
                           fmt(r['solverTotal']/r['steps']),
                           r.get('peakRSSLargest', 0), fmt(diff)))
    text = ('\n### The graph replicated and distributed, 2 to 8 '
            'processors\n\n'
            'The Table 1 case with `graphUpdate fixed`, decomposed '
            'hierarchically; 4 and 8 processors oversubscribe the %s cores '
            '(the memory and the graph sizes count, not the times). '
            'Replicated: every processor builds the whole graph; '
            'distributed (`distributedGraph true`): each its share, the '
            'elements of the whole graph that hold its points (issue #24, '
            'item 2). Build: the largest processor\'s, summed over the '
            'steps; control exchange: every processor gets all control '
            'points\' positions each step, or with the graph distributed '
            'on a step of a kept graph only those its share and the blend '
            'read (the halo; the slowest processor\'s).\n\n' % os.cpu_count() + '\n'.join(rows) + '\n')
    return text, bad


PITCH = """
    {
        // The model pitched rigidly about the wing root's quarter chord,
        // 0.25 deg a step
        type            affineMotionDisplacement;
        origin          (0.75 0 0);
        axis            (0 0 1);
        angle           table ((0 0) (%d %g));
        value           uniform (0 0 0);
    }""" % (STEPS, 0.25*STEPS)


def haloRuns(out, mesh, small):
    """The Table 1 mesh with the wing and the body pitched rigidly together
    (no wall deforms: no blend), graphUpdate fixed, serial and on 2, 4 and
    8 processors with the graph distributed (on 2 also replicated): the
    values of control points a processor takes each step, all (gathered)
    or its share's (the halo) (issue #24, item 2)"""
    case = os.path.join(out, 'cases', 'halo_serial')
    label, solver, coeffs, libs, parallel = SOLVERS[0]
    makeCase(mesh, case, solver, coeffs, libs, 2)
    pd = os.path.join(case, '0', 'pointDisplacement')
    text = open(pd).read()
    for patch in ('wing', 'body'):
        text = re.sub(r'\n    %s\n    \{.*?\n    \}' % patch,
                      '\n    %s' % patch + PITCH, text, count=1, flags=re.S)
    write(pd, text)
    print('runBench: the model pitched (serial)', flush=True)
    serial = benchCase(case, STEPS)
    rows = ['| processors | graph | steps from the halo | values a '
            'processor takes a step (the most) | of all | control '
            'exchange per step (s) | solver per step (s) | largest '
            'difference from serial points |',
            '|---|---|---|---|---|---|---|---|']
    bad = []
    if 'failed' in serial:
        bad.append('the model pitched, serial: ' + serial['failed'])
        rows.append('| 1 | | | | | | %s | |' % serial['failed'])
    else:
        rows.append('| 1 | whole | | | | | %s | |'
                    % fmt(serial['solverTotal']/serial['steps']))
    runs = [(2, '(2 1 1)', False)] + [
        (np_, n, True) for np_, n in ((2, '(2 1 1)'), (4, '(2 2 1)'),
                                      (8, '(2 2 2)'))]
    for np_, n, distributed in runs if 'failed' not in serial else []:
        graph = 'distributed' if distributed else 'replicated'
        print('runBench: the model pitched, %s graph, %d processors'
              % (graph, np_), flush=True)
        r, log, diff = runDecomposed(case, case.replace(
            '_serial', '_np%d_%s' % (np_, graph)), np_,
            decomposition(np_, n, distributed))
        if not judgeDecomposed('the model pitched, %s, %d processors'
                               % (graph, np_), r, log, diff, bad):
            rows.append('| %d | %s | | | | | %s | |' % (np_, graph, log))
            continue
        halos = re.findall(r'control halo (\S+) s \((\d+) of (\d+) '
                           r'values\)', log)
        gathers = re.findall(r'control gather (\S+) s', log)
        if distributed and not halos:
            bad.append('the model pitched, %d processors: no step from the '
                       'halo' % np_)
        nAll = int(halos[0][2]) if halos else 0
        taken = max((int(h[1]) for h in halos), default=0)
        exchange = (sum(float(h[0]) for h in halos)
                    + sum(float(g) for g in gathers))/r['steps']
        rows.append('| %d | %s | %d of %d | %s | %s | %s | %s | %s |'
                    % (np_, graph, len(halos), r['steps'],
                       taken if halos else 'all', nAll or '',
                       fmt(exchange), fmt(r['solverTotal']/r['steps']),
                       fmt(diff)))
    text = ('## The halo: a rigid motion, the graph distributed\n\n'
            'The Table 1 mesh, the wing and the body pitched together '
            'rigidly by %g degrees in %d steps (the far field fixed), '
            '`graphUpdate fixed`, decomposed hierarchically; 4 and 8 '
            'processors oversubscribe the %s cores. With the graph '
            'distributed, a step of a kept graph where no wall starts to '
            'deform and the hull\'s control points are at rest takes only '
            'the values of the control points the processor\'s share of '
            'the graph and the blend read and its own (the halo), sent by '
            'the processors that hold them; any other step, and every step '
            'of a replicated graph, gathers all (issue #24, item 2). '
            'Values: control points, not '
            'their mirror images. Control exchange: the slowest '
            'processor\'s, halo or gather.'
            '\n\n' % (0.25*STEPS, STEPS, os.cpu_count())
            + '\n'.join(rows) + '\n')
    return text, bad


def pointsDifference(serialCase, parallelCase):
    """Largest coordinate difference of the final points"""
    import numpy
    pts = [readPoints(os.path.join(case, str(STEPS), 'polyMesh', 'points'))
           for case in (serialCase, parallelCase)]
    return float(numpy.max(numpy.abs(pts[0] - pts[1])))


def scalingRun(args, log):
    """benchScaling's triad and its csv rows by dimension"""
    text = run(args, log)
    triad = None
    data = {2: [], 3: []}
    for line in text.splitlines():
        f = line.split(',')
        if f[0] != 'csv':
            continue
        if f[1] == 'triad':
            triad = float(f[2])
        else:
            data[int(f[1])].append([float(x) for x in f[2:]])
    return triad, data


def scaling(out, small, bandwidthOut):
    exe = os.path.join(project, 'build', 'bench', 'benchScaling')
    nMax = '3e4' if small else '2.1e6'
    args = [exe] + (['-max', nMax, '-streamMB', '64'] if small else
                    ['-max', nMax])
    print('runBench: scaling', flush=True)
    triad, data = scalingRun(args, os.path.join(out, 'log.benchScaling'))
    # The largest size again with the points numbered spatially: the map's
    # gathers and the locate's writes follow the numbering
    triadS, spatial = scalingRun(
        args + ['-min', nMax, '-numbering', 'spatial'],
        os.path.join(out, 'log.benchScaling.spatial'))
    rows = ['| dim | points | numbering | control points | graph elements | '
            'build (s) | locate (s) | locate (s per million points) | '
            'graph check (s) | map (s) | bandwidth bound (s) | map / bound |',
            '|---|---|---|---|---|---|---|---|---|---|---|---|']
    for dim in (2, 3):
        for numbering, d, bw in (('layers', data[dim], triad),
                                 ('spatial', spatial[dim], triadS)):
            for n, nc, ne, b, loc, chk, mp, bound in d:
                rows.append('| %dD | %d | %s | %d | %d | %s | %s | %.2f | %s '
                            '| %s | %s | %.2f |'
                            % (dim, n, numbering, nc, ne, fmt(b), fmt(loc),
                               loc/n*1e6, fmt(chk), fmt(mp), fmt(bound),
                               mp/bound))
    md = ('## Scaling: the core alone, a body in a far field (O-grid)\n\n'
          'STREAM triad on one core, this run: **%.1f GB/s** (%.1f in the '
          'spatially numbered run). The map reads '
          'dim+1 indices (4 bytes) and weights (8 bytes) per point and reads '
          'and writes its dim displacements: the bound is those bytes over '
          'the triad rate. Build, locate and graph check once per graph; '
          'the map once per step. Numbering "layers": layer by layer, each '
          'layer along the Fibonacci lattice, consecutive points far apart '
          '(as in a gmsh mesh); "spatial": the same points along a Morton '
          'curve (the largest size only).\n\n' % (triad/1e9, triadS/1e9)
          + '\n'.join(rows) + '\n')

    # The graph's upkeep at many control points (issue #24): every
    # processor gathers all control points and builds the whole graph, so
    # each one pays this, whatever the number of processors
    nControl = '2e5' if small else '2e6'
    text = run([exe, '-controlPoints', nControl],
               os.path.join(out, 'log.benchScaling.controlPoints'))
    for line in text.splitlines():
        f = line.split(',')
        if f[:2] == ['csv', 'controlPoints']:
            nc, ne = int(f[2]), int(f[3])
            build, locate, withT, kept, peak = (float(x) for x in f[4:9])
            md += ('\n### The graph at %d control points (3D)\n\n'
                   'Half on a sphere, half on a far field 40 times wider, '
                   'one layer of points between located. Each processor '
                   'gathers every control point and builds the whole graph '
                   '(issue #24, item 2 not built): on 1, 2, 4 or 8 '
                   'processors the largest processor holds all %d vertices '
                   'and pays these figures, the machine P times them.\n\n'
                   '| control points | graph elements | build (s) | build '
                   '(us a control point) | locate (us a point) | with the '
                   'triangulation (MB) | kept: flat arrays (MB) | build\'s '
                   'peak (MB) | kept (B a control point) |\n'
                   '|---|---|---|---|---|---|---|---|---|\n'
                   '| %d | %d | %s | %.2f | %.2f | %.0f | %.0f | %.0f | %.0f '
                   '|\n' % (nc, nc, nc, ne, fmt(build), build/nc*1e6,
                             locate*1e6, withT, kept, peak,
                             kept*1024*1024/nc))

    # The same control points distributed (distributedGraph): each
    # processor's share, in a process of its own (issue #24, item 2)
    text = run([exe, '-shares', nControl],
               os.path.join(out, 'log.benchScaling.shares'))
    rows = []
    for line in text.splitlines():
        f = line.split(',')
        if f[:2] == ['csv', 'shares']:
            nc, np_, nPts, nVert = (int(x) for x in f[2:6])
            build, hull, peak, kept = (float(x) for x in f[6:10])
            nHalo, nHull = int(f[12]), int(f[13])
            rows.append('| %d | %d | %d | %.2f | %s | %s | %.0f | %.0f | %d '
                        '| %.2f | %d |'
                        % (np_, nPts, nVert, nVert/(nc/np_), fmt(build),
                           fmt(hull), peak, kept, nHalo, nHalo/nc, nHull))
    md += ('\n### The same control points, the graph distributed\n\n'
           'Mesh points in 8 graded layers between the sphere and the far '
           'field, the space cut into halves, quadrants and octants about '
           'the centre; each processor builds its share (`distributedGraph`:'
           ' the elements of the whole graph that hold its points, exact) '
           'in a process of its own, one at a time. The largest share of '
           'each: its vertices, against its share of the control points '
           '(nc/P), its build, the hull of points0 found once for the '
           'control set (its block and the union), the memory at the '
           'build\'s peak and kept; the halo a step of the largest share '
           'takes with `distributedGraph` where the far field is at rest '
           '(the values of its elements\' control points and of its own, '
           'those in its part of the space), of all nc; a far field that '
           'moves puts the hull\'s points (here all the far field\'s) in '
           'the virtual corners\' fit, and its steps gather all. Every '
           'point on one of the two spheres '
           'is cospherical with many (the worst case of the exact test).'
           '\n\n| processors | mesh points | share vertices | of nc/P | '
           'build (s) | hull, once (s) | peak (MB) | kept (MB) | halo '
           'values | of nc | on the hull |\n'
           '|---|---|---|---|---|---|---|---|---|---|---|\n'
           + '\n'.join(rows) + '\n')

    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(12, 5))
        for ax, dim in zip(axes, (2, 3)):
            d = data[dim]
            n = [r[0] for r in d]
            for col, name, style in ((3, 'build graph', 'o-'),
                                     (4, 'locate all points', 's-'),
                                     (6, 'map one step', '^-'),
                                     (7, 'map: bandwidth bound', 'k--')):
                ax.loglog(n, [r[col] for r in d], style, label=name)
            ax.loglog(n, [1e-6*x for x in n], ':', color='grey',
                      label='1 s per million points')
            for r in d:
                ax.annotate('%d' % r[1], (r[0], r[3]), fontsize=7,
                            textcoords='offset points', xytext=(3, -10))
            ax.set_xlabel('mesh points (labels: control points)')
            ax.set_ylabel('seconds')
            ax.set_title('%dD' % dim)
            ax.grid(True, which='both', alpha=0.3)
            ax.legend(fontsize=8)
        fig.suptitle('Delaunay graph core: scaling (triad %.1f GB/s)'
                     % (triad/1e9))
        fig.tight_layout()
        fig.savefig(os.path.join(out, 'scaling.png'), dpi=110)
    except ImportError:
        md += '\n(matplotlib missing: no plot)\n'
    return md


def timingPlot(out, results):
    """Bars per solver: mean and median step of the solver, movePoints"""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    labels = [l for l in results if 'failed' not in results[l]]
    mean = [results[l]['solverTotal']/results[l]['steps'] for l in labels]
    medians = [results[l]['median'] for l in labels]
    move = [results[l]['movePointsTotal']/results[l]['steps'] for l in labels]
    fig, ax = plt.subplots(figsize=(10, 0.6*len(labels) + 1.5))
    y = range(len(labels))
    h = 0.27
    ax.barh([k - h for k in y], mean, h, label='motion solver, mean step')
    ax.barh(list(y), medians, h, label='motion solver, median step')
    ax.barh([k + h for k in y], move, h, label='fvMesh::movePoints')
    for k in y:
        ax.annotate('%.3g s' % mean[k], (mean[k], k - h), fontsize=7,
                    va='center', xytext=(3, 0), textcoords='offset points')
        ax.annotate('%.3g s' % medians[k], (medians[k], k), fontsize=7,
                    va='center', xytext=(3, 0), textcoords='offset points')
    ax.set_yticks(list(y))
    ax.set_yticklabels(labels)
    ax.invert_yaxis()
    ax.set_xlabel('seconds per step')
    ax.legend(fontsize=8, loc='lower right')
    failed = [l for l in results if 'failed' in results[l]]
    ax.set_title('Table 1 case: time per step'
                 + ('' if not failed else ' (%s)' % '; '.join(
                     '%s %s' % (l, results[l]['failed'].split(':')[0])
                     for l in failed)), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'table1.png'), dpi=110)


def pictures(out, mesh, results):
    """Sections of the wing near its tip, before and after, where
    displacementLaplacian tangles: images/*.png"""
    z = ROOT_Z + 0.97*SPAN
    x0 = 0.5 + (z - ROOT_Z)*math.tan(math.radians(25))
    lift = 0.5*SPAN*math.tan(math.radians(STEPS))*0.97**2
    plot = os.path.join(project, 'bin', 'plotMeshSlice')
    os.makedirs(os.path.join(out, 'images'), exist_ok=True)
    shots = [('original', mesh, 'constant', 0.0)]
    shots += [(label, r['case'], str(STEPS), lift)
              for label, r in results.items()
              if 'failed' not in r and 'no mesh check' not in label]
    names = []
    for label, case, when, dy in shots:
        name = 'section_%s.png' % caseName(label)
        run([plot, '-case', case, '-time', when, '-normal', 'z',
             '-at', '%g' % z, '-window', '%g' % (x0 - 0.12),
             '%g' % (x0 + 0.55), '%g' % (dy - 0.17), '%g' % (dy + 0.17),
             '-title', 'section z = %.2f near the tip, %s%s'
             % (z, label, '' if when == 'constant' else ', %s deg' % STEPS),
             '-o', os.path.join(out, 'images', name)],
            os.path.join(out, 'log.plotMeshSlice'))
        names.append((label, name))
    return ('### Sections near the wing tip (z = %.2f), where '
            'displacementLaplacian tangles\n\n' % z
            + '\n'.join('![%s](images/%s)' % (l, n) for l, n in names)
            + '\n')


SNAKE_SOLVERS = [
    # label, motionSolver, coefficients (None: the tutorial's dictionary)
    ('delaunayGraph fixed', 'displacementDelaunayGraph', 'graphUpdate fixed;'),
    ("displacementSBRStress (the tutorial's)", None, None),
    ('displacementLaplacian', 'displacementLaplacian',
     'diffusivity quadratic inverseDistance (minZ);'),
]

SNAKE_DICT = '''
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (fvMotionSolvers delaunayGraphMotion);
motionSolver        %s;
%sCoeffs { %s }
'''


def snakeRiverCanyon(out, small):
    """OpenFOAM's SnakeRiverCanyon (copied from $FOAM_TUTORIALS at run
    time): the canyon floor projected onto the terrain by
    surfaceDisplacement, each motion solver timed by benchMotionSolver."""
    src = os.path.join(os.environ.get('FOAM_TUTORIALS', ''), 'mesh',
                       'moveDynamicMesh', 'SnakeRiverCanyon')
    title = "## OpenFOAM's SnakeRiverCanyon\n\n"
    if not os.path.isdir(src):
        return title + "Not run: no %s (OpenFOAM's tutorials).\n" % src, []
    steps = 5 if small else 25
    base = os.path.join(out, 'cases', 'snake', 'mesh')
    if os.path.exists(base):
        shutil.rmtree(base)
    shutil.copytree(src, base)
    for entry, value in [('endTime', str(steps)),
                         ('writeInterval', str(steps)),
                         ('writeFormat', 'ascii'), ('writePrecision', '17'),
                         ('functions', '{}'),
                         ('libs', '(delaunayGraphMotion)')]:
        run(['foamDictionary', '-entry', entry, '-set', value,
             'system/controlDict'], os.path.join(base, 'log.foamDictionary'),
            cwd=base)
    run(['blockMesh'], os.path.join(base, 'log.blockMesh'), cwd=base)
    run(['checkMesh'], os.path.join(base, 'log.checkMesh'), cwd=base)
    cells, points, _ = meshSize(base)

    results = {}
    for label, solver, coeffs in SNAKE_SOLVERS:
        case = os.path.join(out, 'cases', 'snake', caseName(label))
        if os.path.exists(case):
            shutil.rmtree(case)
        shutil.copytree(base, case, symlinks=True)
        if solver:
            write(os.path.join(case, 'constant', 'dynamicMeshDict'),
                  HEADER % ('dictionary', 'dynamicMeshDict')
                  + SNAKE_DICT % (solver, solver, coeffs))
        print('runBench: SnakeRiverCanyon, %s' % label, flush=True)
        results[label] = benchCase(case, steps)
    original = qualityTable.figures(base, '0')

    ref = results["displacementSBRStress (the tutorial's)"]
    refStep = (ref['solverTotal']/ref['steps']
               if 'failed' not in ref else float('nan'))
    rows = ['| motion solver | solver, %d steps (s) | mean step (s) | x '
            'faster than SBRStress (mean) | median step (s) | first step '
            '(s) | peak memory (MB) | max non-orth (deg) | max skewness | '
            'negative volumes | build / locate / map / check (s) |' % steps,
            '|---|---|---|---|---|---|---|---|---|---|---|',
            '| (original mesh) | | | | | | | %.1f | %s | %d | |'
            % (original['nonOrth'], fmt(original['skew']),
               original['negative'])]
    bad = []
    for label, r in results.items():
        ours = label.startswith('delaunayGraph')
        if 'failed' in r:
            rows.append('| %s | %s | | | | | | | | | |'
                        % (label, r['failed']))
            if ours:
                bad.append('SnakeRiverCanyon %s: %s' % (label, r['failed']))
            continue
        n = r['steps']
        q = r['quality']
        sp = r['split']
        rows.append('| %s | %s | %s | %s | %s | %s | %.0f | %.1f | %s | %d '
                    '| %s |'
                    % (label, fmt(r['solverTotal']), fmt(r['solverTotal']/n),
                       fmt(refStep/(r['solverTotal']/n)), fmt(r['median']),
                       fmt(r['solverFirst']), r['peakRSS'], q['nonOrth'],
                       fmt(q['skew']), q['negative'],
                       ' / '.join(fmt(sp[k]) for k in
                                  ['build', 'locate', 'map', 'mesh check'])
                       if ours else ''))
        if ours and (q['negative'] or q['wrong']):
            bad.append('SnakeRiverCanyon %s: invalid mesh' % label)
    text = (title + "The tutorial's mesh (%d hexahedra, %d points) and "
            'boundary motion: the floor (minZ) projected onto the terrain '
            'surface by surfaceDisplacement, the sides fixedNormalSlip; %d '
            "steps, each solver timed by benchMotionSolver (the motion "
            "solver's own work). Ours with the default settings.\n\n"
            % (cells, points, steps) + '\n'.join(rows) + '\n')
    return text, bad


WING_SOLVERS = [
    # label, dynamicMeshDict (None: the tutorial's), wing condition (True:
    # sixDoFRigidBodyDisplacement, the body integrated by the wing's
    # pointDisplacement condition)
    ("sixDoFRigidBodyMotion (the tutorial's)", None, False),
    ('delaunayGraph (default)',
     'dynamicFvMesh dynamicMotionSolverFvMesh;\n'
     'motionSolverLibs (delaunayGraphMotion sixDoFRigidBodyMotion);\n'
     'motionSolver displacementDelaunayGraph;\n', True),
    ('delaunayGraph, no mesh check',
     'dynamicFvMesh dynamicMotionSolverFvMesh;\n'
     'motionSolverLibs (delaunayGraphMotion sixDoFRigidBodyMotion);\n'
     'motionSolver displacementDelaunayGraph;\n'
     'displacementDelaunayGraphCoeffs { checkMeshMotion false; }\n', True),
    ('displacementLaplacian',
     'dynamicFvMesh dynamicMotionSolverFvMesh;\n'
     'motionSolverLibs (fvMotionSolvers sixDoFRigidBodyMotion);\n'
     'motionSolver displacementLaplacian;\n'
     'displacementLaplacianCoeffs '
     '{ diffusivity quadratic inverseDistance (wing); }\n', True),
    # The flow alone on the mesh at rest: what the others add is the motion
    ('static mesh (the flow alone)', 'dynamicFvMesh staticFvMesh;\n', False),
]

WING_CONDITION = """
    wing
    {
        type            sixDoFRigidBodyDisplacement;
        // The tutorial's body: its sixDoFRigidBodyMotion dictionary
        #include        "$FOAM_CASE/constant/wingBody"
        value           uniform (0 0 0);
    }
"""


def bodyState(log):
    """The last pitch (deg, about z) and heave (the centre of rotation's y)
    of the body's reports"""
    centres = re.findall(r'Centre of rotation: \((\S+) (\S+) \S+\)', log)
    orients = re.findall(r'Orientation: \((\S+) (\S+)', log)
    if not centres or not orients:
        return None
    xx, xy = float(orients[-1][0]), float(orients[-1][1])
    return math.degrees(math.atan2(-xy, xx)), float(centres[-1][1])


def wingRun(top, flow, label, dynamicMesh, condition, endTime):
    """pimpleFoam on a copy of the flow case with one motion solver: its
    CPU times, the body's last state, the final mesh's quality, or why it
    failed"""
    case = os.path.join(top, caseName(label))
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(flow, case)
    dmd = os.path.join(case, 'constant', 'dynamicMeshDict')
    if dynamicMesh:
        write(dmd, HEADER % ('dictionary', 'dynamicMeshDict') + dynamicMesh)
    if 'staticFvMesh' not in (dynamicMesh or ''):
        # dynamicMotionSolverFvMesh with stopwatches (bench/src); the text
        # edited, since foamDictionary would write the tutorial's
        # orientation to 6 digits, no longer a rotation
        text = open(dmd).read()
        write(dmd, re.sub(r'^(dynamicFvMesh\s+)dynamicMotionSolverFvMesh;',
                          r'\1timedMotionSolverFvMesh;', text, flags=re.M))
        run(['foamDictionary', '-entry', 'libs', '-set',
             '(timedMotionSolverFvMesh)', 'system/controlDict'],
            os.path.join(case, 'log.foamDict'), cwd=case)
    if condition:
        pd = os.path.join(case, '0', 'pointDisplacement')
        text = open(pd).read()
        wing = re.search(r'\n\s*wing\s*\{[^}]*\}\n', text)
        write(pd, text[:wing.start()] + WING_CONDITION + text[wing.end():])
    print('runBench: wingMotion, %s' % label, flush=True)
    t0 = time.time()
    log = run(['pimpleFoam'], os.path.join(case, 'log.pimpleFoam'),
              cwd=case, check=False)
    wall = time.time() - t0
    if log is None:
        text = open(os.path.join(case, 'log.pimpleFoam')).read()
        return {'failed': 'failed at t = %s: %s' % (
            (re.findall(r'^Time = (\S+)', text, re.M) or ['0'])[-1],
            stopReason(text))}
    motion = [float(t) for t in re.findall(
        r'^timedMotionSolverFvMesh: motion solver (\S+) s', log, re.M)]
    move = [float(t) for t in re.findall(
        r'^timedMotionSolverFvMesh: .*movePoints (\S+) s', log, re.M)]
    return {'steps': len(re.findall(r'^Time = ', log, re.M)),
            'motion': motion, 'movePoints': move, 'wall': wall,
            'split': parseBench(log)['split'], 'state': bodyState(log),
            'quality': qualityTable.figures(case, endTime)}


def wingMotion(out, small):
    """OpenFOAM's wingMotion (copied from $FOAM_TUTORIALS at run time): its
    mesh (snappyHexMesh, extrudeMesh) and steady start (simpleFoam) as the
    tutorial's Allrun makes them, then pimpleFoam on one processor with
    each motion solver, the body moved by the flow: the whole run's time
    (the motion is coupled to the flow, so it is not timed apart), beside
    the flow alone on the mesh at rest."""
    src = os.path.join(os.environ.get('FOAM_TUTORIALS', ''), 'incompressible',
                       'pimpleFoam', 'RAS', 'wingMotion')
    title = "## OpenFOAM's wingMotion\n\n"
    if not os.path.isdir(src):
        return title + "Not run: no %s (OpenFOAM's tutorials).\n" % src, []
    endTime = '0.0005' if small else '0.005'
    top = os.path.join(out, 'cases', 'wingMotion')
    if os.path.exists(top):
        shutil.rmtree(top)
    base = os.path.join(top, 'tutorial')
    shutil.copytree(src, base)
    print('runBench: wingMotion, the mesh and the steady start', flush=True)
    snappy = os.path.join(base, 'wingMotion_snappyHexMesh')
    steady = os.path.join(base, 'wingMotion2D_simpleFoam')
    if small:
        run(['foamDictionary', '-entry', 'endTime', '-set', '50',
             'system/controlDict'], os.path.join(steady, 'log.foamDict'),
            cwd=steady)
    for cwd, cmd in [(snappy, ['blockMesh']),
                     (snappy, ['snappyHexMesh', '-overwrite']),
                     (steady, ['extrudeMesh']),
                     (steady, ['createPatch', '-overwrite']),
                     (steady, ['cp', '-r', '0.orig', '0']),
                     (steady, ['checkMesh']),
                     (steady, ['simpleFoam'])]:
        run(cmd, os.path.join(cwd, 'log.' + cmd[0]), cwd=cwd)
    cells, points, _ = meshSize(steady)
    mesh = open(os.path.join(steady, 'log.checkMesh')).read()
    kinds = ', '.join('%s %s' % (m.group(2), m.group(1)) for m in
                      re.finditer(r'^\s*(hexahedra|prisms|polyhedra):\s+(\d+)',
                                  mesh, re.M))

    flow = os.path.join(base, 'wingMotion2D_pimpleFoam')
    shutil.rmtree(os.path.join(flow, 'constant', 'polyMesh'),
                  ignore_errors=True)
    shutil.copytree(os.path.join(steady, 'constant', 'polyMesh'),
                    os.path.join(flow, 'constant', 'polyMesh'))
    shutil.copytree(os.path.join(flow, '0.orig'), os.path.join(flow, '0'))
    run(['mapFields', '../wingMotion2D_simpleFoam', '-sourceTime',
         'latestTime', '-consistent'], os.path.join(flow, 'log.mapFields'),
        cwd=flow)
    shutil.move(os.path.join(flow, '0', 'pointDisplacement.unmapped'),
                os.path.join(flow, '0', 'pointDisplacement'))
    for entry, value in [('endTime', endTime), ('writeInterval', endTime),
                         ('writePrecision', '17'), ('functions', '{}')]:
        run(['foamDictionary', '-entry', entry, '-set', value,
             'system/controlDict'], os.path.join(flow, 'log.foamDict'),
            cwd=flow)
    # The tutorial's body for the wing's condition: its dynamicMeshDict
    shutil.copy(os.path.join(flow, 'constant', 'dynamicMeshDict'),
                os.path.join(flow, 'constant', 'wingBody'))

    def perStep(r):
        # The motion solver's mean step after the first (which holds the
        # start-up: graph, distances); the whole step for the mesh at rest
        m = r['motion'][1:]
        return sum(m)/len(m) if m else r['wall']/r['steps']

    # The machine's timings vary by a fifth between runs of one case:
    # every solver twice, in turn, the faster run kept (one with -small)
    results = {}
    bad = []
    for rep in range(1 if small else 2):
        for label, dynamicMesh, condition in WING_SOLVERS:
            if 'failed' in results.get(label, {}):
                continue
            r = wingRun(top, flow, label, dynamicMesh, condition, endTime)
            if label not in results or 'failed' in r \
               or perStep(r) < perStep(results[label]):
                results[label] = r
    for label, r in results.items():
        if label.startswith('delaunayGraph'):
            if 'failed' in r:
                bad.append('wingMotion %s: %s' % (label, r['failed']))
            elif r['quality']['negative'] or r['quality']['wrong']:
                bad.append('wingMotion %s: invalid mesh' % label)

    sixDoF = results[WING_SOLVERS[0][0]]
    rows = ['| motion solver | steps | motion solver: first step (s) | '
            "mean step after it (s) | median (s) | over the sixDoF solver's "
            '(mean) | movePoints a step (s) | whole run a step, wall (s) '
            '| pitch, heave at the end (deg, m) | max non-orth (deg) | '
            'negative volumes | our build / locate / map / check (s) |',
            '|---|---|---|---|---|---|---|---|---|---|---|---|']
    for label, r in results.items():
        if 'failed' in r:
            rows.append('| %s | %s |%s' % (label, r['failed'], ' |'*10))
            continue
        q = r['quality']
        st = r['state']
        sp = r['split']
        m = r['motion']
        ratio = ''
        if m and sixDoF.get('motion'):
            ratio = fmt(perStep(r)/perStep(sixDoF))
        rows.append('| %s | %d | %s | %s | %s | %s | %s | %s | %s | %.1f '
                    '| %d | %s |'
                    % (label, r['steps'], fmt(m[0]) if m else '',
                       fmt(perStep(r)) if m else '',
                       fmt(median(m[1:])) if m else '', ratio,
                       fmt(sum(r['movePoints'])/len(r['movePoints']))
                       if m else '',
                       fmt(r['wall']/r['steps']),
                       '%.3f, %.5f' % st if st else '',
                       q['nonOrth'], q['negative'],
                       ' / '.join(fmt(sp[k]) for k in
                                  ['build', 'locate', 'map', 'mesh check'])
                       if label.startswith('delaunayGraph') else ''))
    text = (title + "The tutorial's mesh (snappyHexMesh, extrudeMesh: %d "
            'cells, %s; %d points) and steady start (simpleFoam%s), then '
            'pimpleFoam to t = %s on one processor, the body moved by the '
            "flow (the tutorial's mass, springs and constraints): with its "
            "sixDoFRigidBodyMotion solver, and with the others through the "
            "wing's sixDoFRigidBodyDisplacement condition (the same body "
            'dictionary). The mesh update of each step is timed inside '
            'the flow run (bench/src/timedMotionSolverFvMesh, '
            "dynamicMotionSolverFvMesh with stopwatches): the motion "
            "solver's own work (newPoints: the body's integration, the "
            "solve, the new points) apart from OpenFOAM's movePoints; and "
            "the whole run's wall clock over its steps, beside the flow "
            'alone on the mesh at rest. Each solver run %s, the run with '
            "the faster motion solver kept. Ours with the default "
            'settings.\n\n'
            % (cells, kinds, points, ', 50 iterations' if small else '',
               endTime, 'once' if small else 'twice, in turn')
            + '\n'.join(rows) + '\n')
    return text, bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('-out', required=True)
    ap.add_argument('-small', action='store_true',
                    help='a coarse mesh and small sizes: checks it runs')
    ap.add_argument('-np', type=int, default=2)
    ap.add_argument('-noScaling', action='store_true')
    args = ap.parse_args()

    out = os.path.abspath(args.out)
    os.makedirs(os.path.join(out, 'cases'), exist_ok=True)

    mesh = os.path.join(out, 'cases', 'mesh')
    print('runBench: meshing the wing-body', flush=True)
    run([os.path.join(here, 'wingBodyMesh'), '-case', mesh]
        + (['-scale', '3'] if args.small else []),
        os.path.join(out, 'log.wingBodyMesh'))

    text = '# delaunayGraphMotion benchmark\n\nMachine: %s.\n\n' % machine()
    t1, results, bad = table1(out, mesh, args.np, args.small)
    timingPlot(out, results)
    t1 += '\n![time per step](table1.png)\n\n' + pictures(out, mesh, results)
    write(os.path.join(out, 'table1.md'), t1)
    text += t1 + '\n'

    par, badPar = parallelRuns(out, results, args.np)
    write(os.path.join(out, 'parallel.md'), par)
    text += par + '\n'
    bad += badPar

    halo, badHalo = haloRuns(out, mesh, args.small)
    write(os.path.join(out, 'halo.md'), halo)
    text += halo + '\n'
    bad += badHalo

    snake, badSnake = snakeRiverCanyon(out, args.small)
    write(os.path.join(out, 'snakeRiverCanyon.md'), snake)
    text += snake + '\n'
    bad += badSnake

    wing, badWing = wingMotion(out, args.small)
    write(os.path.join(out, 'wingMotion.md'), wing)
    text += wing + '\n'
    bad += badWing

    if not args.noScaling:
        sc = scaling(out, args.small, None)
        write(os.path.join(out, 'scaling.md'), sc)
        text += sc

    write(os.path.join(out, 'results.md'), text)
    print()
    print(text)
    if bad:
        sys.exit('runBench: invalid results: %s' % '; '.join(bad))
    print('runBench: tables and plots in %s' % out)


if __name__ == '__main__':
    main()
