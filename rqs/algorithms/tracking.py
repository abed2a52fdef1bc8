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
    band_ends,
    check_band,
    check_progress,
    grid_arrays,
    integer,
    owner,
    volume_arrays,
)
from rqs.errors import InputError, ParameterError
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

    low, high = band_ends(low, high)
    check_progress(progress)
    seed = check_seed(seed)
    data, spacing, origin = grid_arrays(data, spacing, origin)
    data = np.ascontiguousarray(data)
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
    wall = kernel.wall_faces(keys, padded.shape)
    if seed is not None:
        keep = kernel.surface_component(keys, neighbours, kernel.seed_face(keys, padded, seed))
    elif every:
        keep = np.ones(len(keys), dtype=bool)
    else:
        keep = kernel.largest_piece(keys, neighbours, wall & ~close, spacing)
    del neighbours
    if not close:
        keep &= ~wall
    keys = keys[keep]
    report(progress, 2, STAGES)
    if not len(keys):  # every face lay on the box
        report(progress, STAGES, STAGES)
        return _empty(low, high, volume)
    vertices, faces, nrm, band = kernel.surface(data, keys, padded.shape, spacing, origin,
                                                low, high)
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
        A band end that is not a number, NaN, or low > high; a seed that is not
        three integers; progress not callable.
    InputError
        A seed outside the grid or not inside the band; seed with every.
    """
    low, high = check_band(low, high)
    check_progress(progress)
    seed = check_seed(seed)
    if seed is not None and every:
        raise InputError("a seed and every piece cannot be asked for together")
    data, spacing, origin = volume_arrays(volume)
    return track_array(data, spacing, origin, low, high, seed=seed, every=every, close=close,
                       progress=progress, volume=owner(volume))


def check_seed(seed):
    """None, or the seed voxel as three ints (x, y, z); ParameterError for anything else."""
    if seed is None:
        return None
    if isinstance(seed, (str, bytes)) or not hasattr(seed, "__len__") or len(seed) != 3:
        raise ParameterError(f"seed must be a voxel (x, y, z) of three integers, not {seed!r}",
                             "seed")
    return tuple(integer("seed", getattr(c, "item", lambda: c)()) for c in seed)


def _empty(low, high, volume):
    from rqs.objects.surface import MeshSurface

    return MeshSurface(np.zeros((0, 3)), np.zeros((0, 4), dtype=np.int64), normals=np.zeros((0, 3)),
                       vertex_band=np.zeros(0, dtype=np.int8), low=low, high=high, volume=volume)
