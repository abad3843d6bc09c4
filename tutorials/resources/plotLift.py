#!/usr/bin/python3
"""
Lift coefficient against incidence of a pitching aerofoil, from the
forceCoeffs function object's coefficient.dat.

    plotLift.py coefficient.dat -amplitude DEG -omega W [-o lift.png]

Incidence alpha = amplitude sin(omega t). The first period (start-up) is
drawn faint, the later ones bold; a second panel shows Cl against time.
"""
import argparse
import math

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt     # noqa: E402
import numpy as np                  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('file')
    ap.add_argument('-amplitude', type=float, required=True)
    ap.add_argument('-omega', type=float, required=True)
    ap.add_argument('-o', default='lift.png')
    args = ap.parse_args()

    names = None
    rows = []
    for line in open(args.file):
        if line.startswith('#'):
            words = line[1:].split()
            if words and words[0] == 'Time':
                names = words
            continue
        if line.strip():
            rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    t = data[:, 0]
    cl = data[:, names.index('Cl')]
    alpha = args.amplitude*np.sin(args.omega*t)
    period = 2*math.pi/args.omega
    first = t <= period

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=130)
    a1.plot(alpha[first], cl[first], color='0.7', lw=0.8, label='period 1')
    a1.plot(alpha[~first], cl[~first], color='tab:blue', lw=1.2,
            label='later periods')
    a1.set_xlabel('incidence (deg)')
    a1.set_ylabel('Cl')
    a1.grid(alpha=0.3)
    a1.legend()
    a1.set_title('Lift against incidence')
    a2.plot(t/period, cl, color='tab:blue', lw=1)
    a2.set_xlabel('t / period')
    a2.set_ylabel('Cl')
    a2.grid(alpha=0.3)
    a2.set_title('Lift against time')
    # The impulsive start's spike aside
    settled = cl[t > 0.1*period] if (t > 0.1*period).any() else cl
    pad = 0.1*(settled.max() - settled.min() + 1e-9)
    for a in (a1, a2):
        a.set_ylim(settled.min() - pad, settled.max() + pad)
    fig.tight_layout()
    fig.savefig(args.o)
    print('plotLift: wrote', args.o, '; Cl from %.3f to %.3f'
          % (cl[~first].min() if (~first).any() else cl.min(),
             cl[~first].max() if (~first).any() else cl.max()))


if __name__ == '__main__':
    main()
