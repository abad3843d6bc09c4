"""
Readers of OpenFOAM's polyMesh files for the project's tools, tests and
benchmark: one place for the format.

    import foamFiles
    points = foamFiles.readPoints('constant/polyMesh/points')   # n x 3
    faces = foamFiles.readFaces('constant/polyMesh/faces')       # lists

Points: ascii or binary (double precision, as the Debian build writes);
faces: ascii (faceList). Exact: ascii points are parsed as written (17
digits with writePrecision 17), binary ones bit for bit.
"""
import re

import numpy as np


class FoamFileError(Exception):
    pass


def _body(path):
    """The header's format and the bytes after the header's closing brace."""
    data = open(path, 'rb').read()
    end = data.find(b'}')
    if end < 0:
        raise FoamFileError('no FoamFile header in %s' % path)
    header = data[:end + 1].decode('latin-1')
    return ('binary' if re.search(r'format\s+binary', header) else 'ascii',
            data[end + 1:])


def _count(body, path):
    m = re.search(rb'\n\s*(\d+)\s*\n?\s*\(', body)
    if m is None:
        raise FoamFileError('no list in %s' % path)
    return int(m.group(1)), m.end()


def readPoints(path):
    """A pointField (points file or pointVectorField-free list), n x 3."""
    fmt, body = _body(path)
    n, start = _count(body, path)
    if fmt == 'binary':
        return np.frombuffer(body[start:start + 24*n], dtype='<f8') \
            .reshape(n, 3).copy()
    nums = re.findall(rb'\(([^()]*)\)', body[start:])[:n]
    return np.array([[float(v) for v in t.split()] for t in nums]) \
        .reshape(n, 3)


def readFaces(path):
    """An ascii faceList, as point label lists."""
    fmt, body = _body(path)
    if fmt == 'binary':
        raise FoamFileError('%s is binary: write the mesh ascii' % path)
    n, start = _count(body, path)
    return [[int(v) for v in f.split()]
            for f in re.findall(rb'\d+\(([^()]*)\)', body[start:])[:n]]
