"""rawcon: the contours of every data slice as unconnected line loops (App. C.3).

Each slice's closed isocurves of the band low <= v <= high (marching
squares, rqs.algorithms.contours) become line loops of a mesh surface; no
faces join them ("this command does not create a surface").  Each point
carries the volume's outward grey-level gradient as its normal.
"""

import numpy as np

from rqs.algorithms.contours import volume_contours
from rqs.algorithms.normals import index_coordinates, outward_normals
from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    check_band,
    check_progress,
    owner,
    volume_arrays,
)


def rawcon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, npts=0, spacing=None, origin=None,
           progress=None):
    """The slice contours of a volume as the line loops of a mesh (no faces).

    Parameters
    ----------
    volume : Volume or (nz, ny, nx) ndarray
        A Volume, or an array data[z, y, x] with optional `spacing`
        (dx, dy, dz) and `origin` (x0, y0, z0) in world units.
    low, high : float
        The band low <= v <= high, in the volume's units.
    npts : int
        0 keeps each contour's points as found; K >= 3 resamples each loop
        to K points uniform in arc length.
    progress : callable, optional
        ``progress(done_slices, depth)`` (rqs.progress).

    Returns
    -------
    MeshSurface
        `loops` listed slice by slice (increasing z), each counter-clockwise
        around the inside; `vertex_band` the band end (0 low, 1 high) each
        point was interpolated to.  Empty when no slice has a contour.
    """
    low, high = check_band(low, high)
    check_progress(progress)
    per_slice, per_slice_bands = volume_contours(volume, low, high, npts, spacing, origin,
                                                 progress, bands=True)
    from rqs.objects.surface import MeshSurface

    curves = [c for slice_curves in per_slice for c in slice_curves]
    if curves:
        vertices = np.concatenate(curves)
        band = np.concatenate([b for slice_bands in per_slice_bands for b in slice_bands])
        starts = np.cumsum([0] + [len(c) for c in curves[:-1]])
        loops = [np.arange(s, s + len(c)) for s, c in zip(starts, curves)]
    else:
        vertices, band, loops = np.zeros((0, 3)), np.zeros(0, dtype=np.int8), []
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    normals = outward_normals(data, index_coordinates(vertices, spacing, origin), spacing, band,
                              np.zeros_like(vertices))
    return MeshSurface(vertices, loops=loops, normals=normals, vertex_band=band, low=low,
                       high=high, volume=owner(volume))
