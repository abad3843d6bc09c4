#!/usr/bin/python3
"""
Check the displacementDelaunayGraph rows of a quality table (from
meshQualityTable) against the limits a tutorial's README states.

    checkQuality.py quality.md qualityLimits

qualityLimits: lines 'maxNonOrth N', 'maxSkewness N', 'minDeterminant N',
'minVolume N' (# comments). Exits non-zero, naming the figure, if a moved
mesh is worse.
"""
import sys

COLUMNS = {'maxNonOrth': 2, 'maxSkewness': 3, 'minVolume': 4,
           'minDeterminant': 5}


def main():
    table, limitsFile = sys.argv[1:3]
    limits = {}
    for line in open(limitsFile):
        line = line.split('#')[0].split()
        if line:
            limits[line[0]] = float(line[1])
    bad = []
    for row in open(table):
        cells = [c.strip() for c in row.strip().strip('|').split('|')]
        if len(cells) < 6 or cells[1] != 'displacementDelaunayGraph':
            continue
        if cells[2].startswith('not reached'):
            continue
        for name, limit in limits.items():
            value = float(cells[COLUMNS[name]])
            worse = value > limit if name.startswith('max') else value < limit
            if worse:
                bad.append('%s at "%s": %g, limit %g'
                           % (name, cells[0], value, limit))
    for b in bad:
        print('checkQuality: worse than the README states:', b)
    print('checkQuality: %d figure(s) checked against %s, %d worse'
          % (len(limits), limitsFile, len(bad)))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
