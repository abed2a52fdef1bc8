"""The track kernel's functions through the compiled kernel (numpy's where it is absent).

Each function has the signature and output of its namesake in
rqs.algorithms._track_kernel; seed_face is numpy's own (one look-up).
"""

import numpy as np

from rqs.algorithms import _track_kernel as numpy_kernel
from rqs.algorithms._mc_kernel import band_thresholds
from rqs.algorithms._track_kernel import seed_face  # noqa: F401  (part of this interface)
from rqs.algorithms.native import _native, dtype_code, thresholds_of


def inside_padded(data, low, high):
    """1-voxels as uint8, padded by one 0-voxel layer on every side; None for an empty band."""
    code = dtype_code(data.dtype) if _native is not None else None
    if code is None:
        return numpy_kernel.inside_padded(data, low, high)
    if data.dtype == bool:
        data = data.view(np.uint8)
    band = band_thresholds(data.dtype, low, high)
    if band is None:
        return None
    data = np.ascontiguousarray(data)
    nz, ny, nx = data.shape
    padded = np.empty((nz + 2, ny + 2, nx + 2), dtype=np.uint8)
    _native.classify_padded(data.reshape(-1), code, nz, ny, nx, *thresholds_of(data.dtype, band),
                            padded.reshape(-1))
    return padded


def _wide(padded):
    """int64 keys where int32 could overflow, as the numpy kernel decides."""
    return not 6 * padded.size < 2**31


def boundary_faces(padded):
    """Sorted face keys 6·(padded voxel index) + d of every boundary face."""
    if _native is None:
        return numpy_kernel.boundary_faces(padded)
    wide = _wide(padded)
    block = _native.boundary_faces(np.ascontiguousarray(padded).reshape(-1), *padded.shape, wide)
    return np.frombuffer(block, dtype=np.int64 if wide else np.int32)


def face_neighbours(keys, padded):
    """(F, 4) index of the face across each edge of every face."""
    if _native is None:
        return numpy_kernel.face_neighbours(keys, padded)
    wide = keys.dtype == np.int64
    out = np.empty((len(keys), 4), dtype=np.int64 if wide else np.int32)
    _native.face_neighbours(np.ascontiguousarray(keys), wide,
                            np.ascontiguousarray(padded).reshape(-1), *padded.shape, out)
    return out


def surface_component(keys, neighbours, seed):
    """Boolean mask of the faces connected to face `seed` through shared edges."""
    if _native is None:
        return numpy_kernel.surface_component(keys, neighbours, seed)
    mask = np.zeros(len(keys), dtype=bool)
    _native.surface_component(np.ascontiguousarray(neighbours), neighbours.dtype == np.int64,
                              int(seed), mask.view(np.uint8))
    return mask


def face_quads(keys, padded_shape):
    """(faces (F, 4) into the unique corners, corners (N, 3) as lattice indices x, y, z)."""
    if _native is None:
        return numpy_kernel.face_quads(keys, padded_shape)
    faces = np.empty((len(keys), 4), dtype=np.int64)
    block = _native.face_quads(np.ascontiguousarray(keys), keys.dtype == np.int64, *padded_shape,
                               faces)
    return faces, numpy_kernel.lattice_coordinates(np.frombuffer(block, dtype=np.int64),
                                                   padded_shape)


def wall_faces(keys, padded_shape):
    """Mask of the faces whose 0-voxel lies outside the grid (on the voxel box)."""
    if _native is None:
        return numpy_kernel.wall_faces(keys, padded_shape)
    wall = np.empty(len(keys), dtype=bool)
    _native.wall_faces(np.ascontiguousarray(keys), keys.dtype == np.int64, *padded_shape,
                       wall.view(np.uint8))
    return wall


def largest_piece(keys, neighbours, uncounted, spacing):
    """Mask of the piece with the largest area, not counting `uncounted` faces."""
    if _native is None:
        return numpy_kernel.largest_piece(keys, neighbours, uncounted, spacing)
    mask = np.empty(len(keys), dtype=bool)
    _native.largest_piece(np.ascontiguousarray(neighbours), neighbours.dtype == np.int64,
                          np.ascontiguousarray(keys),
                          np.ascontiguousarray(uncounted, dtype=bool).view(np.uint8),
                          numpy_kernel.face_areas(spacing), mask.view(np.uint8))
    return mask


def surface(data, keys, padded_shape, spacing, origin, low, high):
    """(vertices, faces, normals, band) of the quads on faces `keys` (world units).

    The compiled path builds the corners and everything at them in two calls,
    without the numpy kernel's (N, 3) lattice and gradient temporaries.
    """
    code = dtype_code(data.dtype) if _native is not None else None
    if code is None:
        faces, lattice = face_quads(keys, padded_shape)
        vertices, normals, band = numpy_kernel.vertex_arrays(data, keys, faces, lattice,
                                                             padded_shape, spacing, origin,
                                                             low, high)
        return vertices, faces, normals, band
    if data.dtype == bool:
        data = data.view(np.uint8)
    keys = np.ascontiguousarray(keys)
    wide = keys.dtype == np.int64
    faces = np.empty((len(keys), 4), dtype=np.int64)
    unique = _native.face_quads(keys, wide, *padded_shape, faces)
    nvert = len(memoryview(unique)) // 8
    vertices = np.empty((nvert, 3))
    normals = np.empty((nvert, 3))
    band = np.empty(nvert, dtype=np.int8)
    constant = numpy_kernel.band_constant(low, high)
    data = np.ascontiguousarray(data)
    _native.track_vertices(data.reshape(-1), code, *data.shape, keys, wide, faces, unique,
                           *padded_shape, tuple(map(float, spacing)), tuple(map(float, origin)),
                           float(low), float(high), -1 if constant is None else constant,
                           vertices, normals, band)
    return vertices, faces, normals, band
