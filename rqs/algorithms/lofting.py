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
    owner,
    volume_arrays,
)

DEFAULT_NPTS = 25


def chain_control_polygons(curves, npts):
    """Control polygons (n+1, K, 3) for one chain of world-coordinate contours.

    Each contour is resampled to K points (K = npts, or the chain's largest
    point count when npts is 0), starting where it best lines up with the
    resampled contour below it, then fitted by Eq. 3.5.
    """
    k = npts or max(len(c) for c in curves)
    resampled = [resample_closed(curves[0], k)]
    for curve in curves[1:]:
        resampled.append(resample_closed(curve, k, best_start(resampled[-1], curve)))
    return np.stack([fit_closed_bspline(points) for points in resampled])


def splcon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, npts=DEFAULT_NPTS, spacing=None,
           origin=None, progress=None):
    """Bicubic spline surface lofted through the slice contours (Sunguroff and Greenberg).

    Each chain of corresponding contours is resampled to K points, fitted by
    closed periodic B-splines (Eq. 3.5) and lofted with Catmull-Rom splines
    (Eq. 3.9-3.11): K patches per gap between slices.

    Parameters
    ----------
    volume, low, high, spacing, origin, progress
        As for rawcon: a Volume or an array data[z, y, x] (with `spacing`
        (dx, dy, dz) and `origin` in world units), the band in its units,
        ``progress(done_slices, depth)`` while the contours are found.
    npts : int
        K, the points per contour (default 25); 0 keeps each chain's largest
        point count.

    Returns
    -------
    SplineSurface
        Patches chain by chain, gap by gap, in world units; no patches when
        no two corresponding contours lie on adjacent slices.
    """
    from rqs.objects.surface import SplineSurface

    check_band(low, high)
    check_npts(npts)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    slices = volume_contours_index(data, low, high, progress)
    matches = match_volume(slices, data.shape[1:])
    patches = []
    for run in chains(slices, matches):
        if len(run) < 2:
            continue
        curves = [to_world(slices[z][i], z, spacing, origin) for z, i in run]
        patches.append(loft_patches(chain_control_polygons(curves, npts)))
    patches = np.concatenate(patches) if patches else np.zeros((0, 4, 4, 3))
    return SplineSurface(patches, low=low, high=high, volume=owner(volume))
