"""
Case tests: bad input and the dictionary. A motion that cannot be made valid
stops before writing; each bad entry, a bad combination and a
non-prescribing condition is a FatalIOError naming it; user mistakes (a
misspelt coefficients dictionary, a body left 'calculated') are named;
graph entries changed during the run rebuild the graph.
"""

import os
import re
import shutil

import numpy as np

from caseTestLib import FAMILY, Skipped, check, checkMesh, newCase, test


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
    ('mapping', 'rotating', ['rotating', 'rotationAware', 'barycentric',
                             'adaptive']),
    ('graphInversion', 'subStep', ["Unknown entry 'graphInversion'",
                                   'graphInversion is gone']),
    ('mirrorSlipPatches', 'sometimes', ['mirrorSlipPatches']),
    ('rotationAwareFallback', 'false', ["Unknown entry "
                                        "'rotationAwareFallback'",
                                        "'mapping barycentric' for false"]),
    ('rotationAwarFallback', 'true', [
        "Unknown entry 'rotationAwarFallback'",
        '| mapping | adaptive, barycentric or rotationAware |']),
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
    case.setConditions(['farField'], '    {\n        type slip;\n    }\n')
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/patches', '(body farField)')
    log = case.run('moveDynamicMesh', fail=True)
    check("Control patch 'farField' has pointDisplacement condition 'slip'"
          in log, log[-1500:])

    return '%d bad entries and a non-prescribing condition named' \
        % len(BAD_DICTIONARIES)


PROJECT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..')


def markdownRows(text, header):
    """The rows (lists of cells, backticks dropped) of the markdown table
    whose header row starts with header"""
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines)
                 if l.strip().startswith(header))
    rows = []
    for line in lines[start + 2:]:
        line = line.strip()
        if not line.startswith('|'):
            break
        rows.append([c.strip().replace('`', '')
                     for c in line.strip('|').split('|')])
    return rows


@test
def box2D_optionsTableIsTheDocumentedOne(runDir):
    """The one list of options (delaunayGraphOptions) as an unknown entry's
    FatalIOError prints it is the table of README.md (the same rows), and
    names the entries, in order, with their defaults, of docs/reference.md
    and of the solver header's Usage table; at most 7 are essential."""
    case = newCase('box2D', runDir, 'optionsTable')
    case.set('constant/dynamicMeshDict',
             'displacementDelaunayGraphCoeffs/mapingg', 'adaptive')
    log = case.run('moveDynamicMesh', fail=True)
    schema = markdownRows(log, '| entry | values | default | what |')
    names = [r[0] for r in schema]
    check(len(names) >= 5 and len(set(names)) == len(names),
          'no table of options in the error:\n' + log[-3000:])
    essential = [r[0] for r in schema if not r[3].startswith('(advanced)')]
    check(len(essential) <= 7, 'essential entries: %s' % essential)

    readme = open(os.path.join(PROJECT, 'README.md')).read()
    got = markdownRows(readme, '| entry | values | default | what |')
    check(got == schema, 'README.md\'s table is not the schema:\n%s\n'
          'the schema (the error of an unknown entry):\n%s'
          % ('\n'.join(map(str, got)), '\n'.join(map(str, schema))))

    ref = open(os.path.join(PROJECT, 'docs', 'reference.md')).read()
    got = [(r[0], r[2]) for r in markdownRows(ref, '| entry | meaning |')]
    check(got == [(r[0], r[2]) for r in schema],
          'docs/reference.md: entries and defaults %s, the schema %s'
          % (got, [(r[0], r[2]) for r in schema]))

    header = open(os.path.join(
        PROJECT, 'src', 'displacementDelaunayGraph',
        'displacementDelaunayGraphMotionSolver.H')).read()
    table = header[header.index('\\table'):header.index('\\endtable')]
    got = [[c.strip() for c in l.split('|')]
           for l in table.splitlines()[2:] if '|' in l]
    got = [(c[0], c[-1]) for c in got]
    check(got == [(r[0], r[2]) for r in schema],
          'the solver header\'s table: %s, the schema %s'
          % (got, [(r[0], r[2]) for r in schema]))
    return '%d entries (%d essential): README, docs/reference.md and the ' \
        'header agree with the schema' % (len(names), len(essential))


@test
def box2D_graphEntriesChangedDuringTheRunRebuildTheGraph(runDir):
    """graphScale changed in dynamicMeshDict while the run goes on
    (runTimeModifiable; OpenFOAM's timeActivatedFileUpdate replaces it
    after the first step): the control set and the graph are made again, so that with
    graphUpdate fixed the later meshes are, to the bit, those of a run with
    the new entry from the start, and not those of the old entry."""
    if FAMILY == 'foundation':
        raise Skipped('%s: the Foundation\'s motion solvers are not read '
                      'again during a run (no IOdictionary, no read())'
                      % FAMILY)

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
        case.setConditions([patch],
                           '    {\n        %s\n    }\n' % condition)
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
