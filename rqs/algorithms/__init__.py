"""Reconstruction algorithms: plain functions over Volumes and arrays (no Tcl).

    march(volume, low, high)            marching cubes (Sec. 3.1) -> MeshSurface
    march_array(data, spacing, origin, low, high)   the same on a bare array
    track(volume, low, high, seed=...)  surface tracking (Sec. 3.2) -> MeshSurface of quads
    track_array(data, spacing, origin, low, high)
    rawcon(volume, low, high)           slice contours as line loops (App. C.3)
    tricon(volume, low, high)           contour tiling (Sec. 3.3) -> MeshSurface
    splcon(volume, low, high)           contour spline lofting (Sec. 3.4) -> SplineSurface
    slice_contours, volume_contours     the contours themselves (marching squares)

Thresholds are in the volume's units; a node is inside when low <= v <= high.
Importing this package imports no numpy: each name loads its module on first use.
The modules are named for the method (marching_cubes, tracking, raw_contours,
tiling, lofting), so no module shadows the function of the same name.
"""

_EXPORTS = {
    "march": "rqs.algorithms.marching_cubes",
    "march_array": "rqs.algorithms.marching_cubes",
    "track": "rqs.algorithms.tracking",
    "track_array": "rqs.algorithms.tracking",
    "rawcon": "rqs.algorithms.raw_contours",
    "tricon": "rqs.algorithms.tiling",
    "splcon": "rqs.algorithms.lofting",
    "slice_contours": "rqs.algorithms.contours",
    "volume_contours": "rqs.algorithms.contours",
}

__all__ = list(_EXPORTS)

from rqs.lazy import lazy_exports  # noqa: E402  (after the table it serves)

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
