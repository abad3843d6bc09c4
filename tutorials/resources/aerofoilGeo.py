#!/usr/bin/python3
"""
Write a gmsh .geo of a multi-element aerofoil (NACA 00xx sections) in a
rectangular far field: quad layers on the walls (gmsh's BoundaryLayer
field), triangles outside, extruded one cell thick for gmshToFoam. Each
element is a patch of its own; the far field is 'farField', the extrusion's
faces 'front' and 'back'.

    aerofoilGeo.py CONFIG.py [-coarse] [-o aerofoil.geo]

CONFIG.py sets (python):
    elements = [dict(name='aerofoil', chord=1, angle=0, x=0, y=0,
                     thickness=0.12), ...]      # angle: degrees, TE down
    farField = (-4, 6, -4, 4)                   # xmin xmax ymin ymax
    layers = dict(first=1e-3, ratio=1.25, thickness=0.03)   # or None
    nSide = 70; hNear = 0.02; hFar = 0.6        # resolution
    coarse = dict(...)                          # overrides for -coarse
"""
import math
import sys


def naca00(t, x):
    """Half thickness of a NACA 00xx section, closed trailing edge."""
    return 5*t*(0.2969*math.sqrt(x) - 0.1260*x - 0.3516*x**2
                + 0.2843*x**3 - 0.1036*x**4)


def main():
    args = sys.argv[1:]
    out_name = 'aerofoil.geo'
    if '-o' in args:
        out_name = args[args.index('-o') + 1]
    cfg = {'nSide': 70, 'hNear': 0.02, 'hFar': 0.6, 'layers': None,
           'farField': (-4, 6, -4, 4), 'span': 0.05, 'coarse': {}}
    exec(open(args[0]).read(), {}, cfg)
    if '-coarse' in args:
        cfg.update(cfg['coarse'])

    out = ['// Multi-element aerofoil, written by aerofoilGeo.py from '
           + args[0], 'Mesh.MshFileVersion = 2.2;', '']
    ids = {'p': 0, 'c': 0}

    def point(x, y, h):
        ids['p'] += 1
        out.append('Point(%d) = {%.12g, %.12g, 0, %g};' % (ids['p'], x, y, h))
        return ids['p']

    def curve(kind, pts):
        ids['c'] += 1
        out.append('%s(%d) = {%s};' % (kind, ids['c'], ', '.join(map(str, pts))))
        return ids['c']

    n = cfg['nSide']
    loops = []
    wallCurves = []
    tePoints = []
    names = []
    for e in cfg['elements']:
        h = cfg['hNear']*e.get('sizeFactor', 1.0)
        a = math.radians(e.get('angle', 0))
        c = e['chord']
        sides = []
        for sgn in (1, -1):
            pts = []
            for i in range(n + 1):
                xs = 0.5*(1 - math.cos(math.pi*i/n))
                px, py = c*xs, sgn*c*naca00(e.get('thickness', 0.12), xs)
                pts.append((px*math.cos(a) + py*math.sin(a) + e['x'],
                            -px*math.sin(a) + py*math.cos(a) + e['y']))
            sides.append(pts)
        le = point(*sides[0][0], h)
        te = point(*sides[0][-1], h)
        up = curve('Spline', [le] + [point(*p, h) for p in sides[0][1:-1]]
                   + [te])
        lo = curve('Spline', [le] + [point(*p, h) for p in sides[1][1:-1]]
                   + [te])
        loops.append((up, lo))
        wallCurves += [up, lo]
        tePoints.append(te)
        names.append(e['name'])

    x0, x1, y0, y1 = cfg['farField']
    box = [point(x, y, cfg['hFar'])
           for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))]
    far = [curve('Line', [box[i], box[(i + 1) % 4]]) for i in range(4)]

    out.append('Curve Loop(1) = {%s};' % ', '.join(map(str, far)))
    for k, (up, lo) in enumerate(loops):
        out.append('Curve Loop(%d) = {%d, -%d};' % (k + 2, up, lo))
    out.append('Plane Surface(1) = {%s};'
               % ', '.join(str(k + 1) for k in range(len(loops) + 1)))

    L = cfg['layers']
    if L:
        out += [
            '', '// Quad layers on every element',
            'Field[1] = BoundaryLayer;',
            'Field[1].CurvesList = {%s};' % ', '.join(map(str, wallCurves)),
            'Field[1].FanPointsList = {%s};' % ', '.join(map(str, tePoints)),
            'Field[1].Size = %g;' % L['first'],
            'Field[1].Ratio = %g;' % L['ratio'],
            'Field[1].Thickness = %g;' % L['thickness'],
            'Field[1].Quads = 1;',
            'BoundaryLayer Field = 1;',
        ]

    # Lateral surfaces of the extrusion come in the order of the curves of
    # the surface's loops: far field, then each element's two splines
    out += [
        '', '// One cell thick',
        'out[] = Extrude {0, 0, %g} { Surface{1}; Layers{1}; Recombine; };'
        % cfg['span'],
        'Physical Surface("back") = {1};',
        'Physical Surface("front") = {out[0]};',
        'Physical Volume("fluid") = {out[1]};',
        'Physical Surface("farField") = {out[2], out[3], out[4], out[5]};',
    ]
    for k, name in enumerate(names):
        out.append('Physical Surface("%s") = {out[%d], out[%d]};'
                   % (name, 6 + 2*k, 7 + 2*k))

    open(out_name, 'w').write('\n'.join(out) + '\n')
    print('aerofoilGeo: wrote', out_name, 'with elements', ', '.join(names))


if __name__ == '__main__':
    main()
