"""Surface tracking (Shu and Krueger; Sec. 3.2).

Voxels whose value lies in the band low <= v <= high are 1-voxels, the rest
(and everything outside the grid) 0-voxels (Sec. 3.2.1; NaN is a 0-voxel).
A boundary face lies between a 1-voxel and a 0-voxel.  Boundary faces
connected through shared edges form closed surfaces ("pieces"); tracking
from a seed face collects one of them: a two-sheet hyperboloid gives one
sheet (Sec. 6.2.4), a hollow sphere one of its two sheets.

Which piece (issue 12): by default the largest by area (on an MR brain the
first voxel in scan order is a 26-face blob out of 331 pieces); ties go to
the piece whose first face comes first in scan order (x fastest, then y,
then z), so the two equal sheets of a two-sheet hyperboloid give the one at
lower z.  seed (x, y, z) takes the piece holding a boundary face of that
voxel (node indices; details in rqs.algorithms._track_kernel.seed_face);
every=True keeps every piece.

Box walls (design note 15): a face whose 0-voxel lies outside the grid lies
on the voxel box (half a voxel outside the outermost nodes); such faces are
dropped unless close=True, which keeps the closed surfaces.

The result is a mesh of quadrilaterals on the node-centred voxel faces
(Sec. 2.2.1): corners at node ± ½ spacing, shared between faces, each quad
counter-clockwise seen from outside, with vertex normals from the grey-level
gradient (the trilinear gradient at each voxel corner), turned to point
outward.  Thresholds are in the volume's own units, as for march.
"""

import numpy as np

from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    check_band,
    owner,
    volume_arrays,
)
from rqs.errors import InputError
from rqs.progress import report

STAGES = 3  # progress(done, STAGES): boundary faces found, faces connected, quads built


def track_array(data, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), low=DEFAULT_LOW,
                high=DEFAULT_HIGH, *, seed=None, every=False, close=False, progress=None,
                volume=None):
    """Surface tracking on a plain array data[z, y, x]; returns a MeshSurface of quads.

    spacing is (dx, dy, dz) and origin the world position of node [0, 0, 0],
    as for march_array.  seed is a voxel (x, y, z) in node indices or None;
    a seed outside the grid or the band raises InputError.  An inverted
    band is empty (track refuses it).  ``progress(done, 3)`` marks the three stages (rqs.progress).
    """
    from rqs.algorithms.native import track as kernel        # C where built, else numpy
    from rqs.objects.surface import MeshSurface

    data = np.ascontiguousarray(data)
    if data.ndim != 3:
        raise InputError(f"expected a 3-D array [z, y, x], got shape {data.shape}")
    spacing = np.asarray(spacing, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    padded = kernel.inside_padded(data, low, high)
    keys = kernel.boundary_faces(padded) if padded is not None else np.zeros(0, np.int64)
    report(progress, 1, STAGES)
    if not len(keys):
        if seed is not None:
            kernel.seed_face(keys, padded if padded is not None
                             else np.zeros(np.array(data.shape) + 2, np.uint8), seed)
        report(progress, STAGES, STAGES)
        return _empty(low, high, volume)
    neighbours = kernel.face_neighbours(keys, padded)
    wall = _wall_faces(keys, padded.shape)
    if seed is not None:
        keep = kernel.surface_component(keys, neighbours, kernel.seed_face(keys, padded, seed))
    elif every:
        keep = np.ones(len(keys), dtype=bool)
    else:
        keep = _largest_piece(keys, neighbours, wall & ~close, spacing)
    del neighbours
    if not close:
        keep &= ~wall
    keys = keys[keep]
    report(progress, 2, STAGES)
    if not len(keys):  # every face lay on the box
        report(progress, STAGES, STAGES)
        return _empty(low, high, volume)
    faces, lattice = kernel.face_quads(keys, padded.shape)
    vertices = origin + (lattice - 0.5) * spacing
    band = _vertex_band(data, keys, faces, padded.shape, len(vertices), low, high)
    nrm = _vertex_normals(data, keys, faces, lattice, spacing)
    report(progress, STAGES, STAGES)
    return MeshSurface(vertices, faces, normals=nrm, vertex_band=band,
                       low=low, high=high, volume=volume)


def track(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, seed=None, every=False, close=False,
          progress=None):
    """A boundary surface of the band's voxels, by surface tracking (Sec. 3.2).

    Voxels (node-centred boxes) with low <= v <= high are 1-voxels; the
    boundary faces between 1- and 0-voxels that connect through shared edges
    form closed pieces, as quadrilaterals: the largest piece, the seed's, or
    every piece; without close, less their faces on the voxel box.

    Parameters
    ----------
    volume : Volume or (nz, ny, nx) ndarray
        The grid: a Volume, or an array data[z, y, x] on unit spacing at the origin.
    low, high : float
        The band, in the volume's units.
    seed : (x, y, z) ints, optional
        A 1-voxel (node indices) whose boundary face starts the tracking;
        default the largest piece (ties: the first in scan order, x fastest).
    every : bool
        Keep every piece (not with seed).
    close : bool
        Keep the faces on the voxel box, so each piece is closed.
    progress : callable, optional
        ``progress(done, 3)`` after each stage (rqs.progress).

    Returns
    -------
    MeshSurface
        Quads in world units (corners at node ± ½ spacing), counter-clockwise
        seen from outside, with outward unit vertex normals from the trilinear
        grey-level gradient; empty when no voxel is in the band.

    Raises
    ------
    ParameterError
        A NaN band end or low > high.
    InputError
        A seed outside the grid or not inside the band; seed with every.
    """
    check_band(low, high)
    if seed is not None and every:
        raise InputError("a seed and every piece cannot be asked for together")
    data, spacing, origin = volume_arrays(volume)
    return track_array(data, spacing, origin, low, high, seed=seed, every=every, close=close,
                       progress=progress, volume=owner(volume))


def _empty(low, high, volume):
    from rqs.objects.surface import MeshSurface

    return MeshSurface(np.zeros((0, 3)), np.zeros((0, 4), dtype=np.int64), normals=np.zeros((0, 3)),
                       vertex_band=np.zeros(0, dtype=np.int8), low=low, high=high, volume=volume)


def _wall_faces(keys, padded_shape):
    """Faces whose 0-voxel lies outside the grid: they lie on the voxel box's sides."""
    from rqs.algorithms._track_kernel import STEP

    pz, py, px = padded_shape
    voxel, d = np.divmod(keys, 6)
    zi, rem = np.divmod(voxel, py * px)
    yi, xi = np.divmod(rem, px)
    outer = np.stack([xi, yi, zi], axis=1) + STEP[d]
    return np.any((outer == 0) | (outer == np.array([px, py, pz]) - 1), axis=1)


def _largest_piece(keys, neighbours, uncounted, spacing):
    """Mask of the piece with the largest area, not counting `uncounted` faces.

    The neighbour relation is symmetric and connected_components numbers the
    pieces from face 0 up, so the first maximum is the piece whose first face
    comes first in scan order.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    n = len(keys)
    graph = csr_matrix((np.ones(4 * n, dtype=np.int8), neighbours.reshape(-1),
                        np.arange(0, 4 * n + 1, 4)), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    dx, dy, dz = spacing
    face_area = np.array([dy * dz, dy * dz, dx * dz, dx * dz, dx * dy, dx * dy])[keys % 6]
    area = np.bincount(labels, weights=np.where(uncounted, 0.0, face_area))
    return labels == int(np.argmax(area))


def _vertex_band(data, keys, faces, padded_shape, nvertices, low, high):
    """Band end each vertex lies at: that of the 0-voxel across one of its faces.

    1 where that voxel's value is above the band, 0 below; across the grid's
    edge or to a NaN voxel, the end nearer the 1-voxel's value.
    """
    from rqs.algorithms._track_kernel import STEP

    if low == -np.inf or high == np.inf:
        # One-sided band: every 0-voxel lies beyond the finite end (NaN and the
        # grid's edge take the nearer end, which is that one too).
        return np.full(nvertices, 1 if low == -np.inf and high < np.inf else 0, dtype=np.int8)
    _, py, px = padded_shape
    voxel, d = np.divmod(keys, 6)
    zi, rem = np.divmod(voxel, py * px)
    yi, xi = np.divmod(rem, px)
    inner = np.stack([xi - 1, yi - 1, zi - 1], axis=1)
    outer = inner + STEP[d]
    nz, ny, nx = data.shape
    in_grid = np.all((outer >= 0) & (outer < np.array([nx, ny, nz])), axis=1)
    clamp = np.clip(outer, 0, np.array([nx, ny, nz]) - 1)
    value = data[clamp[:, 2], clamp[:, 1], clamp[:, 0]].astype(np.float64)
    mine = data[inner[:, 2], inner[:, 1], inner[:, 0]].astype(np.float64)
    known = in_grid & ~np.isnan(value)
    face_band = np.where(known, value > high, (high - mine) < (mine - low)).astype(np.int8)
    band = np.zeros(nvertices, dtype=np.int8)
    band[faces.reshape(-1)] = np.repeat(face_band, 4)
    return band


def _vertex_normals(data, keys, faces, lattice, spacing):
    """Unit grey-level gradients at the vertices, each turned to agree with its faces' normals."""
    from rqs.algorithms._track_kernel import STEP, corner_gradient

    grad = corner_gradient(data, lattice, spacing)
    outward = np.zeros_like(grad)
    np.add.at(outward, faces.reshape(-1), np.repeat(STEP[keys % 6].astype(np.float64), 4, axis=0))
    flip = np.einsum("ij,ij->i", grad, outward) < 0
    grad[flip] *= -1.0
    flat = np.linalg.norm(grad, axis=1) == 0
    grad[flat] = outward[flat]
    length = np.linalg.norm(grad, axis=1)
    length[length == 0] = 1.0
    return grad / length[:, None]
