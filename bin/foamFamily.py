#!/usr/bin/python3
"""
One case, both families of OpenFOAM: ESI's (v1912 ... v2506, the form our
cases and tutorials are written in) and the Foundation's (openfoam.org 12,
13, 14). For the tests and tutorials, so that they run unchanged on both.

    foamFamily.py family                  esi or foundation (the sourced one)
    foamFamily.py command APP [ARGS...]   the command that runs ESI's APP
    foamFamily.py convert [DIR [APP]]     the case DIR (default .) in the
                                          sourced family's form, in place,
                                          to run ESI's APP

The Foundation's applications for ESI's: pimpleFoam is foamRun -solver
incompressibleFluid, rhoPimpleFoam foamRun -solver fluid, moveDynamicMesh
and moveMesh foamRun -solver movingMesh (which checks no mesh a step: the
tests run checkMesh), surfaceFeatureExtract surfaceFeatures; ESI's
transformPoints -translate/-rotate/-scale options are the Foundation's one
string of transformations.

What a user changes by hand, done for them (nothing else; idempotent, and
nothing at all under ESI):
- constant/dynamicMeshDict: the motion solver's entries into a 'mover'
  dictionary of type motionSolver (12, 13; from 14 on of the motion
  solver's name, its <type>Coeffs entries in the mover dictionary itself),
  motionSolverLibs as its 'libs'
  (lib<name>.so), dynamicFvMesh dropped (staticFvMesh: no mover; ESI's
  meshes without a counterpart, a motion solver per cellZone: Unsupported);
- constant/transportProperties to physicalProperties (viscosityModel
  constant; nu with its dimensions), turbulenceProperties to
  momentumTransport, thermophysicalProperties to physicalProperties;
- libs (name ...) in dynamicMeshDict and controlDict as file names
  ("libname.so"); for moveDynamicMesh a checkMesh function object in
  controlDict (moveDynamicMesh checks every moved mesh, movingMesh none);
  snappyHexMeshDict's (and its variants') meshQualityDict by the
  Foundation's etc name; #sinclude as #includeIfPresent in controlDict;
- system/fvSolution: an empty PIMPLE dictionary where it has none
  (movingMesh reads one), system/surfaceFeatureExtractDict as
  surfaceFeaturesDict.
"""
import os
import re
import sys

APPS = {
    'pimpleFoam': ['foamRun', '-solver', 'incompressibleFluid'],
    'rhoPimpleFoam': ['foamRun', '-solver', 'fluid'],
    'moveDynamicMesh': ['foamRun', '-solver', 'movingMesh'],
    'moveMesh': ['foamRun', '-solver', 'movingMesh'],
    'surfaceFeatureExtract': ['surfaceFeatures'],
}

# ESI's applications that the Foundation's releases do not have
ESI_ONLY = {'makeFaMesh'}


def family():
    """The sourced OpenFOAM's family: ESI's versions start with v."""
    version = os.environ.get('WM_PROJECT_VERSION', 'v')
    return 'esi' if version.startswith('v') else 'foundation'


def pointMeshMovers():
    """The Foundation's 14 on (and dev): pointMeshMover selection, the
    mover's type the motion solver's name"""
    version = os.environ.get('WM_PROJECT_VERSION', 'v')
    return family() == 'foundation' and \
        (version == 'dev' or (version.isdigit() and int(version) >= 14))


def command(app, args=()):
    """The command that runs ESI's application app in the sourced family"""
    if family() == 'foundation':
        args = list(args)
        if app == 'transformPoints':
            # ESI's -translate V, -rotate (n1 n2), -scale V: one string of
            # transformations, in ESI's order (scale, rotate, translate)
            steps, rest = {}, []
            while args:
                a = args.pop(0)
                if a in ('-translate', '-rotate', '-scale') and args:
                    steps[a[1:]] = args.pop(0)
                else:
                    rest.append(a)
            order = [k for k in ('scale', 'rotate', 'translate') if k in steps]
            return [app, ', '.join('%s=%s' % (k, steps[k]) for k in order)] \
                + rest
        return APPS.get(app, [app]) + args
    return [app] + list(args)


class Unsupported(Exception):
    """What the case asks for has no counterpart in the Foundation's"""
    pass


# ESI's dynamic meshes with no counterpart in the Foundation's releases
ESI_ONLY_MESHES = {
    'dynamicMultiMotionSolverFvMesh': 'a motion solver per cellZone',
    'dynamicRefineFvMesh': 'refinement: the Foundation has a refiner',
}


HEADER = re.compile(r'FoamFile\s*\{[^}]*\}', re.S)


def _split(text):
    """The text before and including the FoamFile header, and after it."""
    m = HEADER.search(text)
    if not m:
        return '', text
    return text[:m.end()], text[m.end():]


def _topLevel(body, key):
    """The match of a top-level 'key value;' entry (not in a dictionary)"""
    depth = 0
    i = 0
    pattern = re.compile(r'(?m)^([ \t]*)%s\s+([^;{]*);[^\n]*\n?' % re.escape(key))
    while True:
        m = pattern.search(body, i)
        if not m:
            return None
        depth = body[:m.start()].count('{') - body[:m.start()].count('}')
        if depth == 0:
            return m
        i = m.end()


def _libName(name):
    name = name.strip('"')
    if not name.startswith('lib'):
        name = 'lib' + name
    if not name.endswith('.so'):
        name += '.so'
    return '"%s"' % name


def _rename(header, old, new):
    return re.sub(r'(object\s+)%s\s*;' % old, r'\g<1>%s;' % new, header)


def convertDynamicMeshDict(text):
    """ESI's dynamicMeshDict as the Foundation's (unchanged if it has a
    mover already or no dynamicFvMesh)"""
    header, body = _split(text)
    if re.search(r'(?m)^mover\b', body) or not _topLevel(body, 'dynamicFvMesh'):
        return text
    m = _topLevel(body, 'dynamicFvMesh')
    meshType = m.group(2).strip()
    body = body[:m.start()] + body[m.end():]
    if meshType in ESI_ONLY_MESHES:
        raise Unsupported('the Foundation has no %s (%s)'
                          % (meshType, ESI_ONLY_MESHES[meshType]))
    if meshType == 'staticFvMesh':
        return header + '\n'
    libs = ['"libfvMotionSolvers.so"']
    m = _topLevel(body, 'motionSolverLibs')
    if m:
        names = re.findall(r'"[^"]*"|[\w.]+', m.group(2).strip()[1:-1]
                           if '(' in m.group(2) else m.group(2))
        libs = [_libName(n) for n in names]
        body = body[:m.start()] + body[m.end():]
    if not _topLevel(body, 'motionSolver'):
        m = _topLevel(body, 'solver')
        if m:
            body = body[:m.start()] + 'motionSolver %s;\n' % m.group(2).strip() \
                + body[m.end():]
    moverType = 'motionSolver'
    if pointMeshMovers():
        # 14 on: the mover's type is the motion solver, its coefficients
        # in the mover dictionary itself
        m = _topLevel(body, 'motionSolver')
        if m:
            moverType = m.group(2).strip()
            body = body[:m.start()] + body[m.end():]
            c = re.search(r'(?m)^%sCoeffs\s*\{' % re.escape(moverType), body)
            if c:
                depth, i = 1, c.end()
                while depth:
                    depth += {'{': 1, '}': -1}.get(body[i], 0)
                    i += 1
                body = body[:c.start()] + body[c.end():i - 1] + body[i:]
    inner = '\n'.join('    ' + line if line.strip() else ''
                      for line in body.strip('\n').split('\n'))
    return (header + '\n\nmover\n{\n    type            %s;\n'
            '    libs            (%s);\n\n%s\n}\n'
            % (moverType, ' '.join(libs), inner))


def _quoteLibs(text):
    """libs (name ...) as the Foundation reads them: file names"""
    return re.sub(r'(\blibs\s*\()([^)]*)\)',
                  lambda m: m.group(1) + ' '.join(
                      _libName(n) for n in re.findall(r'"[^"]*"|[^\s"]+',
                                                      m.group(2))) + ')',
                  text)


CHECK_MESH = """
    // moveDynamicMesh's check of each moved mesh (foamFamily.py)
    checkMeshEachStep
    {
        type            checkMesh;
        libs            ("libutilityFunctionObjects.so");
    }
"""


def _rewrite(path, change):
    if os.path.exists(path):
        text = open(path).read()
        new = change(text)
        if new != text:
            open(path, 'w').write(new)


def _renamed(folder, old, new, change=None):
    """folder/new written from folder/old (its header's object renamed, its
    body changed by change), where new is missing and old is there"""
    src, dst = os.path.join(folder, old), os.path.join(folder, new)
    if os.path.exists(dst) or not os.path.exists(src):
        return
    header, body = _split(open(src).read())
    open(dst, 'w').write(_rename(header, old, new)
                         + (change(body) if change else body))


def _withCheckMesh(text):
    """controlDict with the checkMesh function object in its functions"""
    if 'checkMeshEachStep' in text:
        return text
    m = re.search(r'(?m)^functions\s*\{', text)
    if m:
        return text[:m.end()] + CHECK_MESH + text[m.end():]
    return text + '\nfunctions\n{' + CHECK_MESH + '}\n'


def convert(path='.', app=None):
    """The case at path in the sourced family's form, in place; for
    app moveDynamicMesh also a checkMesh function object (the Foundation's
    movingMesh checks no mesh)"""
    if family() != 'foundation':
        return
    const = os.path.join(path, 'constant')
    dmd = os.path.join(const, 'dynamicMeshDict')
    _rewrite(dmd, lambda t: _quoteLibs(convertDynamicMeshDict(t)))
    controlDict = os.path.join(path, 'system', 'controlDict')
    # ESI's #sinclude is the Foundation's #includeIfPresent
    _rewrite(controlDict, lambda t: _quoteLibs(
        t.replace('#sinclude', '#includeIfPresent')))
    if app == 'moveDynamicMesh':
        _rewrite(controlDict, _withCheckMesh)
    # ESI's etc files by the Foundation's names
    system = os.path.join(path, 'system')
    for name in (os.listdir(system) if os.path.isdir(system) else []):
        if name.startswith('snappyHexMeshDict'):
            _rewrite(os.path.join(system, name),
                     lambda t: t.replace(
                         '#includeEtc "caseDicts/meshQualityDict"',
                         '#includeEtc "caseDicts/mesh/generation/'
                         'meshQualityDict.cfg"'))
    def nu(body):
        # viscosityModel for transportModel, nu with its dimensions: the
        # Foundation's reader asks for them
        m = _topLevel(body, 'transportModel')
        if m:
            body = body[:m.start()] + 'viscosityModel  constant;\n' \
                + body[m.end():]
        return re.sub(r'(?m)^nu\s+([-+.\deE]+)\s*;',
                      r'nu              [0 2 -1 0 0 0 0] \1;', body)

    if os.path.exists(os.path.join(const, 'thermophysicalProperties')):
        _renamed(const, 'thermophysicalProperties', 'physicalProperties')
    else:
        _renamed(const, 'transportProperties', 'physicalProperties', nu)
    # movingMesh and the fluid modules read PIMPLE (moveDynamicMesh none)
    _rewrite(os.path.join(system, 'fvSolution'),
             lambda t: t if re.search(r'(?m)^PIMPLE\b', _split(t)[1])
             else t + '\nPIMPLE\n{\n}\n')

    # surfaceFeatureExtract's dictionary as surfaceFeatures' (its surfaces
    # and the first includedAngle)
    def features(body):
        surfaces = re.findall(r'(?m)^(\S+)\s*\{', body)
        angle = re.search(r'includedAngle\s+([-+.\deE]+)\s*;', body)
        return '\nsurfaces (%s);\nincludedAngle %s;\n' \
            % (' '.join('"%s"' % x for x in surfaces),
               angle.group(1) if angle else '150')

    _renamed(system, 'surfaceFeatureExtractDict', 'surfaceFeaturesDict',
             features)
    _renamed(const, 'turbulenceProperties', 'momentumTransport')


def entryPath(dictFile, entry, path='.'):
    """An entry's path in ESI's form as it is in the converted case: a
    dynamicMeshDict's entries are in its mover dictionary"""
    if family() == 'foundation' \
       and os.path.basename(dictFile) == 'dynamicMeshDict':
        full = os.path.join(path, dictFile)
        if os.path.exists(full) and re.search(r'(?m)^mover\b',
                                              open(full).read()):
            if entry == 'motionSolverLibs':
                return 'mover/libs'
            if pointMeshMovers():
                if entry == 'motionSolver':
                    return 'mover/type'
                entry = re.sub(r'^\w+Coeffs/', '', entry)
            return 'mover/' + entry
    return entry


def main(argv):
    if not argv or argv[0] in ('-h', '-help', '--help'):
        sys.exit(__doc__.strip())
    if argv[0] == 'family':
        print(family())
    elif argv[0] == 'command':
        print(' '.join(command(argv[1], argv[2:])))
    elif argv[0] == 'convert':
        convert(argv[1] if len(argv) > 1 else '.',
                argv[2] if len(argv) > 2 else None)
    else:
        sys.exit('foamFamily.py: unknown verb %s (see -help)' % argv[0])


if __name__ == '__main__':
    main(sys.argv[1:])
