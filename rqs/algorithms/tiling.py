"""tricon: contour triangulation of Ganapathy and Dennehy (Sec. 3.3, App. C.3).

Contours on adjacent slices (paired by rqs.algorithms.contour_match, a
contour that branches divided among its partners) are joined by elementary tiles (definition 3.3): a triangle made of one contour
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
dissertation's implementation; the open poles of Fig. 6.4), and nothing lies
on the box's sides, unless close=True (design note 15).

Branching (issue 12).  Pairing contours one to one and tiling a contour
whole against one of its branches made tiles run across the slab (on an MR
brain, band 190..255, tricon's area was 2.57 times the ideal: 184 of 524
pairs sat at a split or merge and held 90% of the tiled area).  Now a
contour is divided among its partners by nearest point, each portion tiled
with its own partner (brain: 1.69, march 0.93).  Eq. 3.2's walk by
normalised arc length still assumes adjacent contours of similar shape
(Sec. 3.3); on long wiggly contours it drifts (a shortest-span walk would
give the brain 1.36).
"""

import numpy as np

from rqs.algorithms.contour_match import partner_pairs, slice_regions
from rqs.algorithms.contours import (
    best_start,
    check_npts,
    following,
    resample_band,
    resample_closed,
    volume_contours_index,
)
from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    check_band,
    check_progress,
    owner,
    volume_arrays,
)


def _normalised_midpoints(curve):
    seg = np.linalg.norm(following(curve) - curve, axis=1)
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
    is_lower = np.arange(n + m) < n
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
    seg = np.linalg.norm(following(curve) - curve, axis=1)
    at = np.concatenate(([0.0], np.cumsum(seg)[:-1])) / seg.sum()
    gap = np.abs(at - fraction)
    return int(np.argmin(np.minimum(gap, 1.0 - gap)))


def wall_points(curve, values, low, high, resampled):
    """Points of a slice contour (index x, y) that the slice's padding put on the grid's edge.

    Such points close a contour that leaves the grid along the box's side
    (rqs.algorithms.contours); they are not on the isosurface.  A point found
    by marching squares is one when it sits on a border node whose value lies
    strictly inside the band (an isosurface crossing there would need the
    value to equal a band end); a resampled point when it lies on the border.
    """
    ny, nx = values.shape
    x, y = curve[:, 0], curve[:, 1]
    border = (x == 0) | (x == nx - 1) | (y == 0) | (y == ny - 1)
    if resampled:
        return border
    node = border & (x == np.round(x)) & (y == np.round(y))
    v = values[np.round(y[node]).astype(np.int64), np.round(x[node]).astype(np.int64)]
    wall = np.zeros(len(curve), dtype=bool)
    wall[node] = (v > low) & (v < high)
    return wall


def portions(points, partners):
    """Divide a closed contour among the contours it continues as across a gap.

    points: (K, 3) the contour; partners: list of (M_i, 3) contours on the
    other slice.  Each point goes to its nearest partner (in x, y); a run of
    points with the same partner, with the first point of the next run, is an
    arc, and a partner's portion is its arcs in order: a closed polygon whose
    closing edges are chords across the contour.  Returns (portions, hub):
    portions[i] the local indices of partner i's portion (None if it got no
    point), hub the cycles of run starts that the chords form where more than
    two meet, to be filled with triangles so the cut closes.
    """
    if len(partners) == 1:
        return [np.arange(len(points))], []
    from scipy.spatial import cKDTree

    owner_of = np.repeat(np.arange(len(partners)), [len(p) for p in partners])
    _, nearest = cKDTree(np.concatenate(partners)[:, :2]).query(points[:, :2])
    label = owner_of[nearest]
    starts = np.flatnonzero(label != np.roll(label, 1))
    if len(starts) == 0:
        return [np.arange(len(points)) if i == label[0] else None
                for i in range(len(partners))], []
    arcs = {}
    for s, e in zip(starts, np.roll(starts, -1)):  # an arc runs to the next run's start
        arcs.setdefault(int(label[s]), []).append((int(s), int(e)))
    result, chord = [None] * len(partners), {}
    for i, runs in arcs.items():
        result[i] = np.concatenate([np.arange(s, e + (len(points) if e <= s else 0) + 1)
                                    % len(points) for s, e in runs])
        for (_, e), (s, _) in zip(runs, runs[1:] + runs[:1]):
            chord[e] = s
    # Each run start ends one chord and begins another: the chords form cycles.
    hub, seen = [], set()
    for first in chord:
        if first in seen:
            continue
        cycle = [first]
        seen.add(first)
        while chord[cycle[-1]] not in seen:
            cycle.append(chord[cycle[-1]])
            seen.add(cycle[-1])
        if len(cycle) >= 3:
            hub.append(cycle)
    return result, hub


def fan(cycle, reverse):
    """Triangles (c0, c_k, c_k+1) filling a closed polygon of vertex indices; reverse flips them."""
    c = np.asarray(cycle, dtype=np.int64)
    k = np.arange(1, len(c) - 1)
    tris = np.stack([np.full(len(k), c[0]), c[k], c[k + 1]], axis=1)
    return tris[:, [0, 2, 1]] if reverse else tris


def tricon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, npts=0, spacing=None, origin=None,
           close=False, progress=None):
    """Triangles tiling the slice contours of a volume (Ganapathy and Dennehy, Eq. 3.2).

    Each contour is paired with the contour it overlaps most on the next
    slice, and with every contour there that overlaps it most
    (contour_match.partner_pairs).  A contour with several partners (a
    branching: one contour becomes two) is divided among them by nearest
    point (portions) and each portion is tiled with its partner; the chords of
    the cut close it.  Each pair is joined by elementary tiles chosen so the
    normalised arc lengths travelled on both stay level, the upper contour
    starting at the vertex best aligned with the lower one's start
    (rqs.algorithms.contours.best_start).

    By default no surface lies on the box's sides (design note 15): tiles
    touching a point the slice's padding put on the grid's edge are dropped,
    and a contour with no partner above or below is left open there (no end
    caps, Fig. 6.4).  close=True keeps those tiles and caps every open end with
    a fan from the contour's centroid: a closed mesh.

    Parameters
    ----------
    volume : Volume or (nz, ny, nx) ndarray
        A Volume, or an array data[z, y, x] with optional `spacing`
        (dx, dy, dz) and `origin` (x0, y0, z0) in world units.
    low, high : float
        The band low <= v <= high, in the volume's units.
    npts : int
        0 keeps the contours as found, K >= 3 resamples each to K points
        uniform in arc length.
    close : bool
        Close the surface with the box's sides and end caps.
    progress : callable, optional
        ``progress(done_slices, depth)`` while the contours are found (rqs.progress).

    Returns
    -------
    MeshSurface
        Triangles in world units with outward vertex normals from the
        volume's grey-level gradient (rqs.algorithms.normals); contours in no
        tile are dropped.
    """
    from rqs.algorithms.normals import outward_normals
    from rqs.objects.surface import MeshSurface, area_weighted_normals

    low, high = check_band(low, high)
    check_progress(progress)
    check_npts(npts)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    slices, slice_bands = volume_contours_index(data, low, high, progress, bands=True)
    regions = [slice_regions(curves, data.shape[1:]) for curves in slices]
    index, bands, walls, ids, count = [], [], [], {}, 0
    for z, (curves, curve_bands) in enumerate(zip(slices, slice_bands)):
        if npts:
            curve_bands = [resample_band(c, b, npts) for c, b in zip(curves, curve_bands)]
            curves = [resample_closed(c, npts) for c in curves]
        for i, (curve, band) in enumerate(zip(curves, curve_bands)):
            ids[(z, i)] = np.arange(count, count + len(curve))
            count += len(curve)
            index.append(np.column_stack([curve, np.full(len(curve), float(z))]))
            bands.append(band)
            walls.append(wall_points(curve, data[z], low, high, bool(npts)))
    index = np.concatenate(index) if index else np.zeros((0, 3))
    band = np.concatenate(bands) if bands else np.zeros(0, dtype=np.int8)
    wall = np.concatenate(walls) if walls else np.zeros(0, dtype=bool)
    vertices = origin + index * spacing
    faces, tiled_up, tiled_down = [], set(), set()
    for z in range(len(slices) - 1):
        pairs = partner_pairs(regions[z], regions[z + 1])
        above, below = {}, {}
        for a, b in pairs:
            above.setdefault(a, []).append(b)
            below.setdefault(b, []).append(a)
            tiled_up.add((z, a))
            tiled_down.add((z + 1, b))
        part = {}
        for (zc, c), others, up in ([((z, a), bs, True) for a, bs in above.items()]
                                    + [((z + 1, b), as_, False) for b, as_ in below.items()]):
            g = ids[(zc, c)]
            zo = zc + 1 if up else zc - 1
            pieces, hub = portions(vertices[g], [vertices[ids[(zo, o)]] for o in others])
            for o, piece in zip(others, pieces):
                part[(zc, c, o)] = None if piece is None else g[piece]
            # A lower contour's tiles use its chords forward: the hub takes them backward.
            faces.extend(fan(g[cycle], reverse=up) for cycle in hub)
        for a, b in pairs:
            lower, upper = part[(z, a, b)], part[(z + 1, b, a)]
            if lower is None or upper is None:
                continue
            start = nearest_vertex_at(vertices[upper], best_start(vertices[lower], vertices[upper]))
            tiles = tile_pair(vertices[lower], vertices[upper], start)
            n = len(lower)
            # Renumber: lower point i -> its global index, upper n + j likewise.
            faces.append(np.where(tiles < n, lower[np.minimum(tiles, n - 1)],
                                  upper[np.maximum(tiles - n, 0)]))
    faces = np.concatenate(faces) if faces else np.zeros((0, 3), dtype=np.int64)
    if close:
        caps, centres = [], []
        for key, g in ids.items():
            if (key in tiled_up) == (key in tiled_down):  # tiled on both sides, or alone
                continue
            centres.append(index[g].mean(axis=0))
            ring = np.stack([np.full(len(g), count + len(caps)), g, np.roll(g, -1)], axis=1)
            caps.append(ring if key in tiled_down else ring[:, [0, 2, 1]])
            band = np.r_[band, band[g[0]]]
        if caps:
            index = np.vstack([index] + [c[None] for c in centres])
            vertices = origin + index * spacing
            faces = np.concatenate([faces] + caps)
    elif len(faces):
        faces = faces[~wall[faces].any(axis=1)]
    # Contours in no tile (no partner, or only grid-edge points): drop their points.
    # (np.unique's sorted ids and inverse, by counting: the vertex ids are 0..count+caps.)
    used = np.flatnonzero(np.bincount(faces.reshape(-1), minlength=len(index)))
    renumber = np.zeros(len(index), dtype=np.int64)
    renumber[used] = np.arange(len(used))
    faces = renumber[faces].reshape(-1, 3)
    vertices, index, band = vertices[used], index[used], band[used].astype(np.int8)
    normals = outward_normals(data, index, spacing, band,
                              lambda: area_weighted_normals(vertices, faces))
    return MeshSurface(vertices, faces, normals=normals, vertex_band=band, low=low, high=high,
                       volume=owner(volume))
