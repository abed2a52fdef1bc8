"""tricon: contour triangulation of Ganapathy and Dennehy (Sec. 3.3, App. C.3).

Contours on adjacent slices (paired by rqs.algorithms.contour_match) are
joined by elementary tiles (definition 3.3): a triangle made of one contour
segment and two spans to a point on the other contour.  Walking both
contours from aligned starting points, with Phi_l and Phi_u the normalised
arc length travelled so far and phi_i, phi_j the normalised lengths of the
next lower and upper segments, the lower tile L_i L_{i+1} U_j is added when
(Eq. 3.2, with the stated aim of keeping the two travelled sums level)

    |Phi_l + phi_i - Phi_u| < |Phi_u + phi_j - Phi_l|,

otherwise the upper tile L_i U_j U_{j+1}.  (Eq. 3.2 as printed has phi_j
and phi_i where the travelled sums Phi_u and Phi_l are meant.)  For
positive lengths this choice is exactly "take the segment whose midpoint,
in normalised arc length, comes first": the lower tile is chosen iff
Phi_l + phi_i/2 < Phi_u + phi_j/2.  So the whole walk is a merge of the
two contours' midpoint sequences, done at once with a stable sort.  Each
segment lies in exactly one tile and each span is the left span of one
tile and the right span of the next, the two constraints of Sec. 3.3.1.

The first and last contours of an object are not capped (as the
dissertation's implementation; the open poles of Fig. 6.4).
"""

import numpy as np

from rqs.algorithms.contour_match import match_volume
from rqs.algorithms.contours import (
    best_start,
    check_npts,
    volume_contours_index,
    world_contours,
)
from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    check_band,
    owner,
    volume_arrays,
)


def _normalised_midpoints(curve):
    seg = np.linalg.norm(np.roll(curve, -1, axis=0) - curve, axis=1)
    phi = seg / seg.sum()
    return np.cumsum(phi) - 0.5 * phi


def tile_pair(lower, upper, upper_start=0):
    """Elementary tiles between closed contours lower (n, 3) and upper (m, 3).

    Vertex indices: lower point i is i, upper point j is n + j.  The walk
    starts at lower[0] and upper[upper_start].  Returns (n + m, 3) int64
    triangles, counter-clockwise seen from outside when both contours run
    counter-clockwise around the inside and upper lies above lower.
    """
    n, m = len(lower), len(upper)
    mid_l = _normalised_midpoints(lower)
    mid_u = _normalised_midpoints(np.roll(upper, -upper_start, axis=0))
    keys = np.concatenate([mid_l, mid_u])
    is_lower = np.r_[np.ones(n, dtype=bool), np.zeros(m, dtype=bool)]
    # Strict < chooses the lower tile, so ties go to the upper one first.
    steps = is_lower[np.lexsort((is_lower, keys))]
    i = np.cumsum(steps) - steps  # lower segments used before this step
    j = np.cumsum(~steps) - ~steps
    li, li1 = i % n, (i + 1) % n
    uj = n + (j + upper_start) % m
    uj1 = n + (j + 1 + upper_start) % m
    return np.where(
        steps[:, None],
        np.stack([li, li1, uj], axis=1),
        np.stack([li, uj1, uj], axis=1),
    ).astype(np.int64)


def nearest_vertex_at(curve, fraction):
    """Index of the vertex of closed curve nearest (in arc length) to the given fraction of its length."""
    seg = np.linalg.norm(np.roll(curve, -1, axis=0) - curve, axis=1)
    at = np.r_[0.0, np.cumsum(seg)[:-1]] / seg.sum()
    gap = np.abs(at - fraction)
    return int(np.argmin(np.minimum(gap, 1.0 - gap)))


def tricon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, npts=0, spacing=None, origin=None,
           progress=None):
    """Triangles tiling the slice contours of a volume (Ganapathy and Dennehy, Eq. 3.2).

    Contours on adjacent slices are paired by overlap of their enclosed
    regions (contour_match); each pair is joined by elementary tiles chosen
    so the normalised arc lengths travelled on both contours stay level.
    The upper contour of a pair starts at the vertex best aligned with the
    lower contour's start (rqs.algorithms.contours.best_start).  No end caps.

    Parameters
    ----------
    volume, low, high, spacing, origin, progress
        As for rawcon: a Volume or an array data[z, y, x] (with `spacing`
        (dx, dy, dz) and `origin` in world units), the band in its units,
        ``progress(done_slices, depth)`` while the contours are found.
    npts : int
        0 keeps the contours as found, K >= 3 resamples each to K points
        uniform in arc length.

    Returns
    -------
    MeshSurface
        Triangles in world units; contours with no partner are dropped.
    """
    from rqs.objects.surface import MeshSurface

    check_band(low, high)
    check_npts(npts)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    slices, slice_bands = volume_contours_index(data, low, high, progress, bands=True)
    matches = match_volume(slices, data.shape[1:])
    world, per_slice_bands = world_contours(slices, slice_bands, npts, spacing, origin)
    bands = [b for slice_bands in per_slice_bands for b in slice_bands]
    offsets, vertices, count = {}, [], 0
    for z, curves in enumerate(world):
        for i, c in enumerate(curves):
            offsets[(z, i)] = count
            vertices.append(c)
            count += len(c)
    faces = []
    for z, pairs in enumerate(matches):
        for a, b in pairs:
            lower, upper = world[z][a], world[z + 1][b]
            start = nearest_vertex_at(upper, best_start(lower, upper))
            tiles = tile_pair(lower, upper, start)
            n = len(lower)
            # Renumber: lower point i -> its global index, upper n + j likewise.
            faces.append(np.where(tiles < n, tiles + offsets[(z, a)],
                                  tiles - n + offsets[(z + 1, b)]))
    vertices = np.concatenate(vertices) if vertices else np.zeros((0, 3))
    band = np.concatenate(bands) if bands else np.zeros(0, dtype=np.int8)
    faces = np.concatenate(faces) if faces else np.zeros((0, 3), dtype=np.int64)
    # Contours with no partner on either side are in no tile: drop their points.
    used, faces = np.unique(faces, return_inverse=True)
    vertices, band, faces = vertices[used], band[used], faces.reshape(-1, 3)
    return MeshSurface(vertices, faces, vertex_band=band, low=low, high=high,
                       volume=owner(volume))
