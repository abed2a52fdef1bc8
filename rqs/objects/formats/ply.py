"""PLY export for viewers: MeshLab's per-vertex `quality` and colours (plyfile).
rqs's one PLY writer: meshwrite (rqs.objects.meshio) writes through it too.

    write_ply(path, vertices, faces, normals=None, point_data=None,
              quality=None, colors=None, binary=True, lines=None, comments=())

vertex: x y z (double); nx ny nz when there are normals; `quality` (float) — the
per-vertex scalar MeshLab shows and colours by (Render > Color > Per Vertex,
Filters > Quality), given as an array or as the name of one of `point_data`'s;
red green blue (alpha) (uchar) when `colors` (n, 3|4 uint8, e.g. an error image
through the current colormap) are given; then every other point-data array as a
property of its own type (2-D arrays as NAME_0, NAME_1, ...; blanks in names
become '_', as PLY names are single ASCII words). face: vertex_indices.
`lines` (polylines, e.g. rawcon's loops) go into a `loop` element of
vertex_indices, which rqs reads back; `comments` follow "written by rqs".
Binary files are little-endian.
"""

import numpy as np

from rqs.errors import InputError
from rqs.objects.formats.atomic import atomic_write
from rqs.objects.formats.meshdata import mesh_data

_PLY_TYPES = {'float64': 'f8', 'float32': 'f4', 'uint8': 'u1', 'int8': 'i1', 'int16': 'i2',
              'uint16': 'u2', 'int32': 'i4', 'uint32': 'u4', 'bool': 'u1',
              'int64': 'f8', 'uint64': 'f8'}   # PLY has no 64-bit integers; doubles hold 2**53


def write_ply(path, vertices, faces=None, normals=None, point_data=None, quality=None,
              colors=None, binary=True, lines=None, comments=()):
    """Write a mesh with its per-vertex data as a PLY file MeshLab and VTK read."""
    from plyfile import PlyData, PlyElement

    mesh = mesh_data(vertices, faces, normals, point_data, lines)
    n = len(mesh.vertices)
    columns = [(axis, mesh.vertices[:, i], 'f8') for i, axis in enumerate('xyz')]
    if mesh.normals is not None:
        columns += [(axis, mesh.normals[:, i], 'f8') for i, axis in enumerate(('nx', 'ny', 'nz'))]
    others = dict(mesh.point_data)
    if quality is not None:
        if isinstance(quality, str):
            if quality not in others:
                raise InputError(f'quality "{quality}" is not one of the point data '
                                 f'({", ".join(mesh.point_data) or "none"})')
            quality = others.pop(quality)
        values = np.asarray(quality, dtype=np.float64)
        if values.shape != (n,):
            raise InputError(f'quality must have one value per vertex ({n}), not {values.shape}')
        columns.append(('quality', values, 'f4'))
    if colors is not None:
        colors = np.asarray(colors)
        if colors.shape not in ((n, 3), (n, 4)) or colors.dtype != np.uint8:
            raise InputError(f'colors must be ({n}, 3) or ({n}, 4) uint8, not '
                             f'{colors.shape} {colors.dtype}')
        names = ('red', 'green', 'blue', 'alpha')[:colors.shape[1]]
        columns += [(c, colors[:, i], 'u1') for i, c in enumerate(names)]
    for name, values in others.items():
        name = _ply_name(name)
        kind = _PLY_TYPES[values.dtype.name]
        if values.ndim == 1:
            columns.append((name, values, kind))
        else:
            columns += [(f'{name}_{i}', values[:, i], kind) for i in range(values.shape[1])]
    taken = [c[0] for c in columns]
    clash = sorted({name for name in taken if taken.count(name) > 1})
    if clash:
        raise InputError(f'point-data names clash with PLY properties: {", ".join(clash)}')
    vertex = np.empty(n, dtype=[(name, kind) for name, _, kind in columns])
    for name, values, _ in columns:
        vertex[name] = values
    sizes = np.diff(mesh.offsets, prepend=0)
    length_type = 'u1' if sizes.max(initial=0) < 256 else 'u4'
    face = PlyElement.describe(_faces(mesh, sizes), 'face',
                               len_types={'vertex_indices': length_type},
                               val_types={'vertex_indices': 'i4'})
    elements = [PlyElement.describe(vertex, 'vertex'), face]
    if len(mesh.line_offsets):
        loops = np.empty(len(mesh.line_offsets), dtype=[('vertex_indices', object)])
        loops['vertex_indices'] = [line.astype(np.int32) for line in mesh.lines]
        elements.append(PlyElement.describe(loops, 'loop', len_types={'vertex_indices': 'u4'},
                                            val_types={'vertex_indices': 'i4'}))
    ply = PlyData(elements, text=not binary, byte_order='<',
                  comments=['written by rqs', *comments])
    with atomic_write(path) as f:
        ply.write(f)


def _ply_name(name):
    """PLY names are ASCII words: blanks become '_'."""
    if not name.isascii():
        raise InputError(f'point data "{name}": PLY property names must be ASCII')
    return '_'.join(name.split()) if name.strip() else '_'


def _faces(mesh, sizes):
    if len(sizes) and (sizes == sizes[0]).all():     # one polygon size: a fixed-size field is fast
        return np.rec.fromarrays([mesh.connectivity.reshape(len(sizes), -1).astype(np.int32)],
                                 dtype=[('vertex_indices', 'i4', (int(sizes[0]),))])
    face = np.empty(len(sizes), dtype=[('vertex_indices', object)])
    for i, polygon in enumerate(mesh.polygons):
        face['vertex_indices'][i] = polygon.astype(np.int32)
    return face
