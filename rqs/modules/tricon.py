"""tricon: contour triangulation of Ganapathy and Dennehy (Sec. 3.3, App. C.3).

    tricon volumeName ?-low value? ?-high value? ?-npts value? ?-status?

Contours on adjacent slices (paired by rqs.modules.contour_match) are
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

from rqs.objects.contours import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    best_start,
    check_npts,
    resample_band,
    resample_closed,
    to_world,
    volume_arrays,
    volume_contours_index,
)
from rqs.modules.contour_match import match_volume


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


def tricon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, npts=0, spacing=None, origin=None,
           status=None):
    """MeshSurface of triangles tiling the slice contours of volume (a Volume or data[z, y, x]).

    npts 0 keeps the contours as found, npts >= 3 resamples each to npts
    points uniform in arc length.  Contours are paired between adjacent
    slices by overlap of their enclosed regions (contour_match); the upper
    contour of a pair starts at the vertex best aligned with the lower
    contour's start (rqs.objects.contours.best_start).  No end caps.
    """
    from rqs.objects.surface import MeshSurface

    check_npts(npts)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    slices, slice_bands = volume_contours_index(data, low, high, status, bands=True)
    matches = match_volume(slices, data.shape[1:])
    world, bands = [], []
    for z, (curves, curve_bands) in enumerate(zip(slices, slice_bands)):
        if npts:
            curve_bands = [resample_band(c, b, npts) for c, b in zip(curves, curve_bands)]
            curves = [resample_closed(c, npts) for c in curves]
        world.append([to_world(c, z, spacing, origin) for c in curves])
        bands.extend(curve_bands)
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
            faces.append(np.where(tiles < n, tiles + offsets[(z, a)], tiles - n + offsets[(z + 1, b)]))
        if status is not None and pairs:
            status(f"gap {z + 1}/{len(matches)}: {len(pairs)} contour pair{'s' if len(pairs) != 1 else ''} tiled")
    vertices = np.concatenate(vertices) if vertices else np.zeros((0, 3))
    band = np.concatenate(bands) if bands else np.zeros(0, dtype=np.int8)
    faces = np.concatenate(faces) if faces else np.zeros((0, 3), dtype=np.int64)
    # Contours with no partner on either side are in no tile: drop their points.
    used, faces = np.unique(faces, return_inverse=True)
    vertices, band, faces = vertices[used], band[used], faces.reshape(-1, 3)
    owner = None if isinstance(volume, np.ndarray) else volume
    return MeshSurface(vertices, faces, vertex_band=band, low=low, high=high, volume=owner)


def tricon_command(interp, argv):
    from rqs.objects.contours import parse_band_command
    from rqs.modules.registry import registry

    volume, low, high, npts, status = parse_band_command(interp, argv, default_npts=0)
    surface = tricon(volume, low, high, npts, status=status)
    if status:
        status(f"{len(surface.faces)} triangles, {len(surface.vertices)} vertices")
    return registry(interp).add(surface, "surf")


def install(interp):
    interp.register("tricon", tricon_command)
