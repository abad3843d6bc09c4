#!/usr/bin/python3
"""
Write an ASCII STL of a straight NACA 00xx wing with a closed (flat) tip:
chord along x from the leading edge at x = 0, span along z from z0 to z1.

    wingStl.py -span Z1 [-root Z0] [-thickness 0.12] [-n 60] [-o wing.stl]
"""
import argparse
import math


def naca00(t, x):
    return 5*t*(0.2969*math.sqrt(x) - 0.1260*x - 0.3516*x**2
                + 0.2843*x**3 - 0.1036*x**4)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('-span', type=float, required=True)
    ap.add_argument('-root', type=float, default=-0.2)
    ap.add_argument('-thickness', type=float, default=0.12)
    ap.add_argument('-n', type=int, default=60)
    ap.add_argument('-nSpan', type=int, default=40)
    ap.add_argument('-o', default='wing.stl')
    a = ap.parse_args()

    # Section outline, counter-clockwise from the trailing edge
    xs = [0.5*(1 - math.cos(math.pi*i/a.n)) for i in range(a.n + 1)]
    upper = [(x, naca00(a.thickness, x)) for x in reversed(xs)]
    lower = [(x, -naca00(a.thickness, x)) for x in xs[1:-1]]
    loop = upper + lower            # TE ... LE ... (TE closes the loop)
    zs = [a.root + (a.span - a.root)*k/a.nSpan for k in range(a.nSpan + 1)]

    tris = []
    m = len(loop)
    for k in range(a.nSpan):
        for i in range(m):
            p0 = (*loop[i], zs[k])
            p1 = (*loop[(i + 1) % m], zs[k])
            p2 = (*loop[(i + 1) % m], zs[k + 1])
            p3 = (*loop[i], zs[k + 1])
            tris += [(p0, p1, p2), (p0, p2, p3)]
    # Caps: fans from the section's centre
    c = (0.5, 0.0)
    for z, flip in ((zs[0], True), (zs[-1], False)):
        for i in range(m):
            p = (*loop[i], z)
            q = (*loop[(i + 1) % m], z)
            o = (*c, z)
            tris.append((o, q, p) if flip else (o, p, q))

    def normal(t):
        u = [t[1][j] - t[0][j] for j in range(3)]
        v = [t[2][j] - t[0][j] for j in range(3)]
        nrm = [u[1]*v[2] - u[2]*v[1], u[2]*v[0] - u[0]*v[2],
               u[0]*v[1] - u[1]*v[0]]
        s = math.sqrt(sum(x*x for x in nrm)) or 1
        return [x/s for x in nrm]

    with open(a.o, 'w') as f:
        f.write('solid wing\n')
        for t in tris:
            f.write(' facet normal %g %g %g\n  outer loop\n' % tuple(normal(t)))
            for p in t:
                f.write('   vertex %.9g %.9g %.9g\n' % p)
            f.write('  endloop\n endfacet\n')
        f.write('endsolid wing\n')
    print('wingStl: wrote', a.o, '(%d triangles)' % len(tris))


if __name__ == '__main__':
    main()
