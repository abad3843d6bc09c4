#!/usr/bin/python3
"""
The motion of a body moved by the flow, from the logs of two runs of the
same case with different mesh motion solvers (stamped by stampLines, the
body's state reported by OpenFOAM's sixDoFRigidBodyMotion with 'report on'):
pitch and heave against time of both on one plot, their largest difference
against the tolerances, and the wall-clock time of each step's mesh update.

    plotRigidBody.py -case LABEL=LOG -case LABEL=LOG
                     -angleTol DEG -heaveTol M [-incidence DEG]
                     [-minPitch DEG] [-minHeave M]
                     [-o motion.png] [-summary motion.md] [-times DIR]

Pitch is positive nose up (a clockwise turn about z, the stream along +x),
heave is the centre of rotation's y. The first case is the one checked:
exits non-zero if its pitch or heave differ from the second's by more
than the tolerances at any common time, or if either body moved less than
-minPitch (largest pitch excursion) or -minHeave (largest heave): two
bodies that stay still agree too. -times DIR: print the written time of
DIR nearest to the first case's largest pitch excursion.
"""
import argparse
import math
import os
import re
import statistics
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

VEC = r'\(([^)]*)\)'


def readLog(path):
    """Per step: time, pitch (deg), heave (m), mesh update and step times
    (s), and the displacementDelaunayGraph line's own times (s) if any."""
    steps = []
    cur = None
    for line in open(path, errors='replace'):
        stamp, _, text = line.partition(' ')
        try:
            stamp = float(stamp)
        except ValueError:
            continue
        text = text.strip()
        if text.startswith('Time = '):
            # the Foundation's logs write the time's unit: 'Time = 1.5s'
            cur = {'t': float(text.split()[2].rstrip('s')), 'start': stamp,
                   'update': None, 'own': None}
            steps.append(cur)
        elif cur is None:
            continue
        elif text.startswith('Centre of rotation:'):
            cur['cor'] = [float(v) for v in re.search(VEC, text).group(1).split()]
        elif text.startswith('Orientation:'):
            q = [float(v) for v in re.search(VEC, text).group(1).split()]
            cur['pitch'] = -math.degrees(math.atan2(q[3], q[0]))
        elif text.startswith('displacementDelaunayGraph:'):
            own = text.split(';', 1)[-1]
            cur['own'] = sum(float(v) for v in re.findall(
                r'([-+]?\d[\d.]*(?:[eE][-+]?\d+)?) s\b', own))
        elif cur['update'] is None and re.search(r'Solving for (pcorr|Ux)', text):
            cur['update'] = stamp - cur['start']
    for a, b in zip(steps, steps[1:]):
        a['step'] = b['start'] - a['start']
    steps = [s for s in steps if 'pitch' in s and 'cor' in s]
    if not steps:
        sys.exit('plotRigidBody: no body state in %s (report on?)' % path)
    return steps


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else float('nan')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('-case', action='append', required=True)
    ap.add_argument('-angleTol', type=float, required=True)
    ap.add_argument('-heaveTol', type=float, required=True)
    ap.add_argument('-incidence', type=float, default=0)
    ap.add_argument('-minPitch', type=float, default=0)
    ap.add_argument('-minHeave', type=float, default=0)
    ap.add_argument('-o', default='motion.png')
    ap.add_argument('-summary', default=None)
    ap.add_argument('-times', default=None)
    args = ap.parse_args()
    if len(args.case) != 2:
        sys.exit('plotRigidBody: give two -case LABEL=LOG')
    labels, runs = [], []
    for c in args.case:
        label, _, log = c.partition('=')
        labels.append(label)
        runs.append(readLog(log))

    # Differences at the common times (both runs take the same steps)
    other = {round(s['t'], 9): s for s in runs[1]}
    pairs = [(s, other[round(s['t'], 9)]) for s in runs[0]
             if round(s['t'], 9) in other]
    dPitch = max(abs(a['pitch'] - b['pitch']) for a, b in pairs)
    dHeave = max(abs(a['cor'][1] - b['cor'][1]) for a, b in pairs)
    amp = [max(abs(s['pitch']) for s in r) for r in runs]
    ampH = [max(abs(s['cor'][1]) for s in r) for r in runs]
    largest = max(runs[0], key=lambda s: abs(s['pitch']))

    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for label, r, style in zip(labels, runs, ('-', '--')):
        t = [s['t'] for s in r]
        ax[0].plot(t, [args.incidence + s['pitch'] for s in r], style,
                   label=label)
        ax[1].plot(t, [1e3*s['cor'][1] for s in r], style, label=label)
    t = [a['t'] for a, b in pairs]
    ax[2].plot(t, [a['pitch'] - b['pitch'] for a, b in pairs],
               label='pitch (deg)')
    ax[2].plot(t, [1e3*(a['cor'][1] - b['cor'][1]) for a, b in pairs],
               label='heave (mm)')
    ax[0].set_ylabel('incidence (deg)')
    ax[1].set_ylabel('heave (mm)')
    ax[2].set_ylabel('difference')
    ax[2].set_title('%s minus %s' % tuple(labels), fontsize=10)
    ax[2].set_xlabel('time')
    for a in ax:
        a.grid(True)
        a.legend()
    ax[0].set_title('max difference: pitch %.3g deg (tolerance %g), '
                    'heave %.3g mm (tolerance %g)'
                    % (dPitch, args.angleTol, 1e3*dHeave, 1e3*args.heaveTol),
                    fontsize=10)
    fig.tight_layout()
    fig.savefig(args.o, dpi=100)

    ok = dPitch <= args.angleTol and dHeave <= args.heaveTol
    moved = min(amp) >= args.minPitch and min(ampH) >= args.minHeave
    rows = [
        ('steps', ['%d' % len(r) for r in runs]),
        ('largest pitch excursion (deg)', ['%.4g' % a for a in amp]),
        ('largest heave (mm)', ['%.4g' % (1e3*a) for a in ampH]),
        ('final time', ['%g' % r[-1]['t'] for r in runs]),
        ('final pitch (deg)', ['%.5g' % r[-1]['pitch'] for r in runs]),
        ('final heave (mm)', ['%.5g' % (1e3*r[-1]['cor'][1]) for r in runs]),
        ('mesh update per step, median (ms)',
         ['%.3g' % (1e3*median(s['update'] for s in r)) for r in runs]),
        ('whole step, median (ms)',
         ['%.3g' % (1e3*median(s.get('step') for s in r)) for r in runs]),
        ("the motion solver's own log times per step, median (ms)",
         ['%.3g' % (1e3*median(s['own'] for s in r))
          if any(s['own'] is not None for s in r) else '-' for r in runs]),
    ]
    text = ['| | %s | %s |' % tuple(labels), '|---|---|---|']
    text += ['| %s | %s | %s |' % (name, v[0], v[1]) for name, v in rows]
    text += ['', 'Largest difference over %d common steps: pitch %.3g deg '
             '(tolerance %g deg), heave %.3g mm (tolerance %g mm): %s.'
             % (len(pairs), dPitch, args.angleTol, 1e3*dHeave,
                1e3*args.heaveTol, 'within' if ok else 'NOT within')]
    if args.summary:
        open(args.summary, 'w').write('\n'.join(text) + '\n')
    print('\n'.join(text))
    print('largest pitch excursion of %s at t = %g' % (labels[0], largest['t']))
    if args.times:
        written = []
        for d in os.listdir(args.times):
            try:
                written.append((float(d), d))
            except ValueError:
                pass
        near = min(written, key=lambda w: abs(w[0] - largest['t']))
        print('nearest written time:', near[1])
        at = [s for s in runs[0] if abs(s['t'] - near[0]) < 1e-9]
        if at:
            print('pitch there: %.4g deg (largest %.4g deg)'
                  % (at[0]['pitch'], largest['pitch']))
    if not ok:
        sys.exit('plotRigidBody: the motions differ by more than the '
                 'tolerances')
    if not moved:
        sys.exit('plotRigidBody: a body moved less than -minPitch %g deg '
                 'or -minHeave %g m' % (args.minPitch, args.minHeave))


if __name__ == '__main__':
    main()
