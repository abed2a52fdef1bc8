"""splcon: contour spline lofting of Sunguroff and Greenberg (Sec. 3.4, App. C.3).

1. Contours of every slice (rqs.algorithms.contours), paired between adjacent
   slices by overlap of their enclosed regions (contour_match) into chains
   of corresponding contours.
2. Each contour is resampled to K = npts points (default 25) uniformly
   spaced in arc length (Sec. 3.4.3).  Its starting point is chosen so the
   K points line up with those of the contour below it in the chain
   (best cyclic shift, rqs.algorithms.contours.best_start), so the lofted
   surface does not twist.  With npts 0 a chain keeps the largest point
   count found on it, because lofting pairs control points one to one.
3. A closed periodic uniform B-spline is fitted through each contour's K
   points exactly, by the circulant solve of Eq. 3.5 (bspline_fit).
4. The control polygons of a chain are lofted with Catmull-Rom splines
   (definition 3.5, end conditions P^-1 = P^0, P^n+1 = P^n), giving K
   bicubic patches per gap between slices (Eq. 3.9-3.11, loft).

A chain of a single contour gives no patch; the first and last contour of
a chain are not capped.
"""

import numpy as np

from rqs.algorithms.bspline_fit import fit_closed_bspline
from rqs.algorithms.contour_match import chains, match_volume
from rqs.algorithms.contours import (
    best_start,
    check_npts,
    resample_closed,
    to_world,
    volume_contours_index,
)
from rqs.algorithms.loft import loft_patches
from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    check_band,
    check_progress,
    owner,
    volume_arrays,
)

DEFAULT_NPTS = 25


def chain_points(curves, npts):
    """One chain's world-coordinate contours resampled to K points each, (n+1, K, 3).

    K = npts, or the chain's largest point count when npts is 0; each contour
    starts where it best lines up with the resampled contour below it.
    """
    k = npts or max(len(c) for c in curves)
    resampled = [resample_closed(curves[0], k)]
    for curve in curves[1:]:
        resampled.append(resample_closed(curve, k, best_start(resampled[-1], curve)))
    return np.stack(resampled)


def cap_patches(control):
    """Patches closing a contour's control polygon (K, 3) with a flat fan to its centroid c.

    Patch i has the contour's B-spline segment i at v = 0 and c at v = 1: its
    four rows along v are V + (c − V)·t for t = −1, 0, 1, 2, which the
    Catmull-Rom basis blends linearly, so I(u, v) = (1 − v)·B(u) + v·c, a
    ruled surface in the contour's plane meeting the lofted tube exactly.
    """
    k = len(control)
    centre = control.mean(axis=0)
    ring = control[(np.arange(k)[:, None] + np.arange(-1, 3)[None, :]) % k]  # (K, 4, 3) along u
    t = np.arange(-1, 3, dtype=np.float64)[None, None, :, None]
    return ring[:, :, None, :] + (centre - ring)[:, :, None, :] * t


def on_box_side(points, first, last):
    """Bool per world point: its x or y is that of the grid's first or last node.

    The slice's padding closes a contour that leaves the grid along those
    lines (rqs.algorithms.contours), and resampling keeps such runs on them.
    """
    x, y = points[..., 0], points[..., 1]
    return (x == first[0]) | (x == last[0]) | (y == first[1]) | (y == last[1])


def splcon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, npts=DEFAULT_NPTS, spacing=None,
           origin=None, close=False, progress=None):
    """Bicubic spline surface lofted through the slice contours (Sunguroff and Greenberg).

    Each chain of corresponding contours is resampled to K points, fitted by
    closed periodic B-splines (Eq. 3.5) and lofted with Catmull-Rom splines
    (Eq. 3.9-3.11): K patches per gap between slices.  By default no
    surface lies on the box's sides (design note 15): a patch with a corner
    point on the grid's edge line, where the contour ran along it, is
    dropped, and the chains' ends stay open.  close=True keeps those patches
    and caps both ends of every chain with flat patches (cap_patches), so
    the surface is watertight: tessellated patch by patch, its patches'
    boundary curves meet one another and it bounds a solid.

    Parameters
    ----------
    volume, low, high, spacing, origin, progress
        As for rawcon: a Volume or an array data[z, y, x] (with `spacing`
        (dx, dy, dz) and `origin` in world units), the band in its units,
        ``progress(done_slices, depth)`` while the contours are found.
    npts : int
        K, the points per contour (default 25); 0 keeps each chain's largest
        point count.
    close : bool
        Close the surface with the box's sides and end caps.

    Returns
    -------
    SplineSurface
        Patches chain by chain, gap by gap, in world units; no patches when
        no two corresponding contours lie on adjacent slices.
    """
    from rqs.objects.surface import SplineSurface

    low, high = check_band(low, high)
    check_progress(progress)
    check_npts(npts)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    slices = volume_contours_index(data, low, high, progress)
    matches = match_volume(slices, data.shape[1:])
    last = origin + (np.array(data.shape[::-1]) - 1) * spacing
    patches = []
    for run in chains(slices, matches):
        if len(run) < 2:
            continue
        points = chain_points([to_world(slices[z][i], z, spacing, origin) for z, i in run], npts)
        control = np.stack([fit_closed_bspline(p) for p in points])
        lofted = loft_patches(control)
        if close:
            # The bottom cap with v reversed, so it faces down and meets the tube at v = 1.
            lofted = np.concatenate([cap_patches(control[0])[:, :, ::-1], lofted,
                                     cap_patches(control[-1])])
        else:
            # Patch (j, i) spans points i, i+1 of contours j, j+1 (gap j outer).
            side = on_box_side(points, origin, last)
            i = np.arange(points.shape[1])
            ends = side[:, i] | side[:, (i + 1) % len(i)]
            lofted = lofted[~(ends[:-1] | ends[1:]).reshape(-1)]
        patches.append(lofted)
    patches = np.concatenate(patches) if patches else np.zeros((0, 4, 4, 3))
    return SplineSurface(patches, low=low, high=high, volume=owner(volume))
