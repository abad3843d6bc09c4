#!/usr/bin/python3
"""
The drop-in table: a row per case from its 'meshQualityTable -worst' table
(the shipped solver's row, then ours) and its moveMesh logs, and the goal
of a drop-in (issue 22): ours valid at every written time, its worst max
non-orthogonality at most the shipped solver's + 3 degrees, its worst
skewness at most 1.2 times the shipped solver's, its lowest minimum
determinant at least 0.8 times.

    dropInTable.py [-require CASE ...] CASE...

Each CASE is a folder with quality.md and the logs of moveMesh (or
moveDynamicMesh) in shipped/ and ours/. Writes the table to standard output; exits 1 if a case
of -require misses the goal.
"""
import argparse
import os
import re
import sys


def rows(case):
    """The shipped solver's and ours: (label, valid, nonOrth, skew, minDet)"""
    out = []
    for line in open(os.path.join(case, 'quality.md')):
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) == 5 and cells[0] not in ('solver', '---'):
            out.append((cells[0], cells[1], float(cells[2]),
                        float(cells[3]), float(cells[4])))
    if len(out) != 2:
        sys.exit('dropInTable: %s/quality.md has no two solvers' % case)
    return out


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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('-require', nargs='+', default=[],
                    help='cases that must meet the goal')
    ap.add_argument('cases', nargs='+')
    args = ap.parse_args()

    print('| case | shipped solver | what changed | ours valid at every '
          'written time | worst max non-orth (deg): shipped / ours | worst '
          'max skewness: shipped / ours | lowest min determinant: shipped / '
          'ours | s a step: shipped / ours | goal |')
    print('|---|---|---|---|---|---|---|---|---|')
    missed = []
    for case in args.cases:
        (theirs, tValid, tOrth, tSkew, tDet), \
            (ours, valid, orth, skew, det) = rows(case)
        shortfalls = []
        if valid != 'yes':
            shortfalls.append('invalid')
        if orth > tOrth + 3:
            shortfalls.append('non-orth')
        if skew > 1.2*tSkew:
            shortfalls.append('skewness')
        if det < 0.8*tDet:
            shortfalls.append('determinant')
        goal = 'met' if not shortfalls else \
            'missed (%s)' % ', '.join(shortfalls)
        if shortfalls and os.path.basename(case) in args.require:
            missed.append('%s: %s' % (case, goal))
        print('| %s | %s | the solver\'s name: %s | %s | %.1f / %.1f | '
              '%.3g / %.3g | %.3g / %.3g | %.3g / %.3g | %s |'
              % (os.path.basename(case), theirs.replace(' (shipped)', ''),
                 ours, valid, tOrth, orth, tSkew, skew, tDet, det,
                 secondsPerStep(os.path.join(case, 'shipped')),
                 secondsPerStep(os.path.join(case, 'ours')),
                 goal))
    if missed:
        sys.stderr.write('dropInTable: the goal missed:\n    '
                         + '\n    '.join(missed) + '\n')
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
