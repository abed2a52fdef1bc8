"""Plain mesh arrays, checked once for every mesh writer and converter.

A mesh here is what the surface classes can give without this package knowing
them: vertices (n, 3), polygons (an (m, k) index array, or a sequence of index
sequences of any lengths), optional per-vertex normals (n, 3), optional polylines
(sequences of vertex indices; rawcon's loops repeat their first index to close),
and a dict of per-vertex arrays (n,) or (n, c) — an error image, band ends, ...
"""

from typing import NamedTuple

import numpy as np

from rqs.errors import InputError


class MeshData(NamedTuple):
    vertices: np.ndarray          # (n, 3) float64
    connectivity: np.ndarray      # the polygons' vertex indices, one after another (int64)
    offsets: np.ndarray           # where each polygon ends in connectivity (VTK's convention)
    normals: object               # (n, 3) float64 or None
    point_data: dict              # name -> (n,) or (n, c) array
    line_connectivity: np.ndarray
    line_offsets: np.ndarray

    @property
    def polygons(self):
        """The polygons as a list of index arrays."""
        return np.split(self.connectivity, self.offsets[:-1]) if len(self.offsets) else []

    @property
    def lines(self):
        return (np.split(self.line_connectivity, self.line_offsets[:-1])
                if len(self.line_offsets) else [])

    def triangles(self):
        """(t, 3) triangles: each polygon fanned from its first vertex."""
        starts = np.concatenate([[0], self.offsets[:-1]])
        sizes = self.offsets - starts
        rows = [np.stack([self.connectivity[starts[sizes >= k]],
                          self.connectivity[starts[sizes >= k] + k - 2],
                          self.connectivity[starts[sizes >= k] + k - 1]], axis=1)
                for k in range(3, int(sizes.max(initial=2)) + 1)]
        return np.concatenate(rows) if rows else np.zeros((0, 3), np.int64)


def mesh_data(vertices, faces=None, normals=None, point_data=None, lines=None):
    """Check and normalise the arrays of a mesh; raise InputError on a bad one."""
    vertices = np.asarray(vertices, dtype=np.float64)
    if vertices.ndim != 2 or vertices.shape[1] != 3:
        raise InputError(f'vertices must be an (n, 3) array, not shape {vertices.shape}')
    n = len(vertices)
    connectivity, offsets = _cells('faces', faces, n, minimum=3)
    line_connectivity, line_offsets = _cells('lines', lines, n, minimum=2)
    if normals is not None:
        normals = np.asarray(normals, dtype=np.float64)
        if normals.shape != (n, 3):
            raise InputError(f'normals must be ({n}, 3) like the vertices, not {normals.shape}')
    arrays = {}
    for name, values in (point_data or {}).items():
        values = np.asarray(values)
        if not name or not isinstance(name, str):
            raise InputError(f'a point-data array needs a name, not {name!r}')
        if values.ndim not in (1, 2) or len(values) != n:
            raise InputError(f'point data "{name}" must have one value (or row) per vertex '
                             f'({n}), not shape {values.shape}')
        if values.dtype.kind not in 'biuf':
            raise InputError(f'point data "{name}" must be numbers, not {values.dtype}')
        arrays[name] = values
    return MeshData(vertices, connectivity, offsets, normals, arrays, line_connectivity,
                    line_offsets)


def _cells(what, cells, n, minimum):
    if cells is None or len(cells) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if isinstance(cells, np.ndarray) and cells.ndim == 2:
        connectivity = cells.astype(np.int64).ravel()
        sizes = np.full(len(cells), cells.shape[1])
    else:
        parts = [np.asarray(c, dtype=np.int64).ravel() for c in cells]
        sizes = np.array([len(p) for p in parts])
        connectivity = np.concatenate(parts)
    if sizes.min() < minimum:
        raise InputError(f'each of the {what} needs at least {minimum} vertices; '
                         f'one has {int(sizes.min())}')
    bad = connectivity[(connectivity < 0) | (connectivity >= n)]
    if len(bad):
        raise InputError(f'the {what} refer to vertex {int(bad[0])}, '
                         f'but there are {n} vertices (0..{n - 1})')
    return connectivity, np.cumsum(sizes).astype(np.int64)


def flat_cells(connectivity, offsets):
    """VTK's flat cell array [size, i0, i1, ..., size, j0, ...] (legacy files, PyVista)."""
    sizes = np.diff(offsets, prepend=0)
    cells = np.empty(len(sizes) + len(connectivity), dtype=np.int64)
    starts = np.arange(len(sizes)) + offsets - sizes       # each size's slot
    cells[starts] = sizes
    mask = np.ones(len(cells), bool)
    mask[starts] = False
    cells[mask] = connectivity
    return cells
