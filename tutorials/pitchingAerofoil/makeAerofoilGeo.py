#!/usr/bin/python3
"""
Write aerofoil.geo: a two-element aerofoil (NACA 0012 main element and a
NACA 0012 flap of 30 % chord, 20 degrees down) in a rectangular far field,
hybrid mesh: quad layers on the walls, triangles outside; extruded one cell
thick (2D) for gmshToFoam.

    makeAerofoilGeo.py [-coarse]
"""
import math
import sys

coarse = '-coarse' in sys.argv
nSide = 40 if coarse else 70        # points per aerofoil side
hFar = 1.0 if coarse else 0.6       # far-field cell size
hNear = 0.04 if coarse else 0.02    # cell size at the aerofoil


def naca00(t, x):
    """Half thickness of a NACA 00t aerofoil, closed trailing edge."""
    return 5*t*(0.2969*math.sqrt(x) - 0.1260*x - 0.3516*x**2
                + 0.2843*x**3 - 0.1036*x**4)


def section(chord, angleDeg, dx, dy):
    """Upper and lower surfaces, LE to TE, transformed."""
    a = math.radians(angleDeg)
    up, lo = [], []
    for i in range(nSide + 1):
        x = 0.5*(1 - math.cos(math.pi*i/nSide))
        y = naca00(0.12, x)
        for pts, s in ((up, 1), (lo, -1)):
            px, py = chord*x, s*chord*y
            # rotate nose-up by -angle (positive angle: trailing edge down)
            rx = px*math.cos(a) + py*math.sin(a)
            ry = -px*math.sin(a) + py*math.cos(a)
            pts.append((rx + dx, ry + dy))
    return up, lo


out = ['// Two-element aerofoil, written by makeAerofoilGeo.py',
       'Mesh.MshFileVersion = 2.2;',
       'Mesh.RecombineAll = 0;', '']
pid = [0]
lid = [0]


def point(x, y, h):
    pid[0] += 1
    out.append('Point(%d) = {%.12g, %.12g, 0, %g};' % (pid[0], x, y, h))
    return pid[0]


def element(up, lo, h):
    """Closed loop of two splines; returns (loop curves, LE, TE)."""
    le = point(*up[0], h)
    te = point(*up[-1], h)
    upIds = [le] + [point(*p, h) for p in up[1:-1]] + [te]
    loIds = [le] + [point(*p, h) for p in lo[1:-1]] + [te]
    lid[0] += 1
    cu = lid[0]
    out.append('Spline(%d) = {%s};' % (cu, ', '.join(map(str, upIds))))
    lid[0] += 1
    cl = lid[0]
    out.append('Spline(%d) = {%s};' % (cl, ', '.join(map(str, loIds))))
    return [cu, cl], le, te


mainUp, mainLo = section(1.0, 0, 0, 0)
flapUp, flapLo = section(0.3, 20, 0.98, -0.06)
mainCurves, mainLE, mainTE = element(mainUp, mainLo, hNear)
flapCurves, flapLE, flapTE = element(flapUp, flapLo, 0.7*hNear)

# Far field
box = [point(x, y, hFar) for x, y in
       ((-4, -4), (6, -4), (6, 4), (-4, 4))]
farCurves = []
for i in range(4):
    lid[0] += 1
    out.append('Line(%d) = {%d, %d};' % (lid[0], box[i], box[(i + 1) % 4]))
    farCurves.append(lid[0])

out += [
    'Curve Loop(1) = {%s};' % ', '.join(map(str, farCurves)),
    'Curve Loop(2) = {%d, -%d};' % (mainCurves[0], mainCurves[1]),
    'Curve Loop(3) = {%d, -%d};' % (flapCurves[0], flapCurves[1]),
    'Plane Surface(1) = {1, 2, 3};',
    '',
    '// Quad layers on both elements',
    'Field[1] = BoundaryLayer;',
    'Field[1].CurvesList = {%s};' % ', '.join(
        map(str, mainCurves + flapCurves)),
    'Field[1].FanPointsList = {%d, %d};' % (mainTE, flapTE),
    'Field[1].Size = %g;' % (0.002 if coarse else 0.001),
    'Field[1].Ratio = 1.25;',
    'Field[1].Thickness = %g;' % (0.02 if coarse else 0.03),
    'Field[1].Quads = 1;',
    'BoundaryLayer Field = 1;',
    '',
    '// One cell thick',
    'out[] = Extrude {0, 0, 0.05} { Surface{1}; Layers{1}; Recombine; };',
    'Physical Surface("back") = {1};',
    'Physical Surface("front") = {out[0]};',
    'Physical Volume("fluid") = {out[1]};',
    # Lateral surfaces of the extrusion: out[2..] in curve-loop order
    'Physical Surface("farField") = {out[2], out[3], out[4], out[5]};',
    'Physical Surface("aerofoil") = {out[6], out[7]};',
    'Physical Surface("flap") = {out[8], out[9]};',
]

open('aerofoil.geo', 'w').write('\n'.join(out) + '\n')
