#!/usr/bin/python3
"""
The drop-in table: a row per case from its 'meshQualityTable -worst' table
(the shipped solver's row, then displacementLaplacian's and
displacementSBRStress's where the case has them, then ours) and its
moveMesh logs, and the goal of a drop-in (issue 22): ours valid at every
written time, its worst max non-orthogonality at most the best of the other
solvers' + 3 degrees, its worst skewness at most 1.2 times their best, its
lowest minimum determinant at least 0.8 times their best (the highest).
Each figure's best is taken over the other solvers whose meshes were valid
at every written time; with none such, ours valid meets the goal.

    dropInTable.py [-require CASE ...] CASE...

Each CASE is a folder with quality.md and the logs of moveMesh (or
moveDynamicMesh) in shipped/, ours/ and, where they were run, laplacian/
and sbrStress/. Writes the table to standard output; exits 1 if a case of
-require misses the goal.
"""
import argparse
import math
import os
import re
import sys

# The other solvers' columns: the label in quality.md, the case's folder
OTHERS = [('displacementLaplacian', 'laplacian'),
          ('displacementSBRStress', 'sbrStress')]

# Why a case has no copy with displacementLaplacian and
# displacementSBRStress, by its shipped solver
NO_VARIANT = {
    'velocityComponentLaplacian':
        'the case gives a velocity component (pointMotionUx), not the '
        'pointDisplacement that displacementLaplacian and '
        'displacementSBRStress read',
    'velocityLaplacian':
        'the case gives pointMotionU, not the pointDisplacement that '
        'displacementLaplacian and displacementSBRStress read',
    'solidBodyDisplacementLaplacian':
        'a zone of dynamicMultiMotionSolverFvMesh moved by a solid-body '
        'zone solver: displacementLaplacian and displacementSBRStress have '
        'no solid-body motion, so no such variant',
}


def rows(case):
    """The rows of CASE/quality.md: {'shipped': row, 'ours': row, and
    'displacementLaplacian', 'displacementSBRStress' where present}, each
    row (label, valid, nonOrth, skew, minDet)"""
    out = []
    for line in open(os.path.join(case, 'quality.md')):
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) == 5 and cells[0] not in ('solver', '---'):
            out.append((cells[0], cells[1], float(cells[2]),
                        float(cells[3]), float(cells[4])))
    if not 2 <= len(out) <= 2 + len(OTHERS):
        sys.exit('dropInTable: %s/quality.md has %d solvers, not 2 to %d'
                 % (case, len(out), 2 + len(OTHERS)))
    if not out[0][0].endswith(' (shipped)'):
        sys.exit('dropInTable: %s/quality.md: its first row is not the '
                 'shipped solver\'s' % case)
    byRole = {'shipped': out[0], 'ours': out[-1]}
    for row in out[1:-1]:
        if row[0] not in dict(OTHERS):
            sys.exit('dropInTable: %s/quality.md: unknown solver %s'
                     % (case, row[0]))
        byRole[row[0]] = row
    return byRole


def secondsPerStep(caseDir):
    """moveMesh's (or moveDynamicMesh's) ExecutionTime over its steps
    (start-up included)"""
    logs = [os.path.join(caseDir, 'log.' + app)
            for app in ('moveMesh', 'moveDynamicMesh')]
    logs = [log for log in logs if os.path.exists(log)]
    if not logs:
        return float('nan')
    log = logs[0]
    text = open(log).read()
    steps = len(re.findall(r'^Time = ', text, re.M))
    t = re.findall(r'ExecutionTime = ([\d.eE+-]+) s', text)
    return float(t[-1])/steps if t and steps else float('nan')


def best(refs):
    """The best figures of the rows REFS valid at every written time:
    (nonOrth, skew, minDet), None where there is none"""
    valid = [r for r in refs if r[1] == 'yes'
             and not any(math.isnan(x) for x in r[2:])]
    if not valid:
        return None
    return (min(r[2] for r in valid), min(r[3] for r in valid),
            max(r[4] for r in valid))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('-require', nargs='+', default=[],
                    help='cases that must meet the goal')
    ap.add_argument('cases', nargs='+')
    args = ap.parse_args()

    four = 'shipped / Laplacian / SBRStress / ours'
    print('| case | shipped solver | what changed | valid at every written '
          'time: %s | worst max non-orth (deg): %s | worst max skewness: %s '
          '| lowest min determinant: %s | s a step: %s | goal |'
          % ((four,)*5))
    print('|---|---|---|---|---|---|---|---|---|')
    missed = []
    notes = []
    for case in args.cases:
        r = rows(case)
        name = os.path.basename(os.path.normpath(case))
        shipped = r['shipped'][0].replace(' (shipped)', '')
        ours = r['ours']

        # Each column: shipped, the others ('shipped' where it is the
        # shipped solver, n/a where the case has no such variant: a note on
        # the shipped solver's name says why), ours
        note = ''
        if not any(label in r for label, _ in OTHERS) \
                and shipped not in dict(OTHERS):
            reason = NO_VARIANT.get(
                shipped, 'no copy with displacementLaplacian or '
                'displacementSBRStress was run')
            if reason not in notes:
                notes.append(reason)
            note = '<sup>%d</sup>' % (notes.index(reason) + 1)
        columns = [('shipped', r['shipped'],
                    os.path.join(case, 'shipped'))]
        for label, folder in OTHERS:
            if label == shipped:
                columns.append(('=', None, None))
            elif label in r:
                columns.append((label, r[label],
                                os.path.join(case, folder)))
            else:
                columns.append(('n/a', None, None))
        columns.append(('ours', ours, os.path.join(case, 'ours')))

        def cells(index, fmt):
            out = []
            for role, row, _ in columns:
                if row is not None:
                    out.append(fmt % row[index] if fmt else row[index])
                else:
                    out.append('shipped' if role == '=' else 'n/a')
            return ' / '.join(out)

        def seconds():
            out = []
            for role, row, folder in columns:
                if row is not None:
                    out.append('%.3g' % secondsPerStep(folder))
                else:
                    out.append('shipped' if role == '=' else 'n/a')
            return ' / '.join(out)

        (_, valid, orth, skew, det) = ours
        shortfalls = []
        if valid != 'yes':
            shortfalls.append('invalid')
        theirs = best([row for _, row, _ in columns[:-1] if row is not None])
        if theirs is not None:
            tOrth, tSkew, tDet = theirs
            if orth > tOrth + 3:
                shortfalls.append('non-orth')
            if skew > 1.2*tSkew:
                shortfalls.append('skewness')
            if det < 0.8*tDet:
                shortfalls.append('determinant')
        goal = 'met' if not shortfalls else \
            'missed (%s)' % ', '.join(shortfalls)
        if theirs is None and not shortfalls:
            goal = 'met (no other solver valid at every written time)'
        if shortfalls and name in args.require:
            missed.append('%s: %s' % (case, goal))
        print('| %s | %s | the solver\'s name: %s | %s | %s | %s | %s | %s '
              '| %s |'
              % (name, shipped + note, ours[0], cells(1, None), cells(2, '%.1f'),
                 cells(3, '%.3g'), cells(4, '%.3g'), seconds(), goal))
    if notes:
        print()
        for i, reason in enumerate(notes):
            print('<sup>%d</sup> n/a: %s.' % (i + 1, reason))
    if missed:
        sys.stderr.write('dropInTable: the goal missed:\n    '
                         + '\n    '.join(missed) + '\n')
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
