"""Slice contours: the closed isocurves of a threshold band on each z slice.

Shared by rawcon, tricon, splcon (Sec. 3.3-3.4, App. C.3) and glContour
(C.5.4).  Entry points:

    slice_contours(volume, z_index, low=0, high=255, npts=0,
                   spacing=None, origin=None) -> list of (K, 3) float64
    volume_contours(volume, low, high, npts=0, ...) -> list per slice

`volume` is a Volume or an array data[z, y, x] (rqs.algorithms.threshold).

Marching squares on one slice
-----------------------------
A grid node is inside when low <= v <= high (design note 7); NaN is outside.
A contour point lies on every grid edge joining an inside node a and an
outside node b, by linear interpolation to the band end the outside value
passes: tau = low if v_b < low else high, and

    p = a + t (b - a),   t = (tau - v_a) / (v_b - v_a).            (linear)

Each cell of four nodes holds at most two segments.  The ambiguous saddle
cells (two diagonally opposite inside corners) are always resolved the same
way: the inside corners are separated.  So inside regions are
4-connected and outside regions 8-connected, the same rule on every cell,
which makes the contours on a slice simple closed curves that never cross.

Segments are oriented with the inside on their left (x right, y up), so a
contour goes counter-clockwise around the inside it encloses: the outer
boundary of an inside region is counter-clockwise (positive signed area),
the boundary of a hole in it is clockwise.

The slice is padded by a ring of outside nodes so curves that leave the
grid are closed; crossings on the padding edges are put on the border node
itself, so such a contour runs along the grid's edge.

The walk that links segments into curves is vectorised: the segments
define a permutation of crossing points ("next point"), its cycles are
labelled by pointer doubling and ranked by list ranking, then sorted.
"""

import numpy as np

from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    band_ends,
    check_progress,
    integer,
    volume_arrays,
)
from rqs.errors import ParameterError
from rqs.progress import report

MAX_NPTS = 100_000  # points per resampled contour; far beyond any grid's detail


def check_npts(npts):
    """Raise ParameterError unless npts is 0 (keep) or an integer in 3..MAX_NPTS."""
    if isinstance(npts, bool) or not isinstance(npts, (int, np.integer)):
        raise ParameterError(f'npts must be an integer, not "{npts}"', "npts")
    if npts < 0:
        raise ParameterError(f"npts must be 0 (keep the points found) or at least 3, got {npts}",
                             "npts")
    if npts in (1, 2):
        raise ParameterError(f"npts {npts} is too small: a closed contour needs at least 3 points "
                             "(0 keeps them as found)", "npts")
    if npts > MAX_NPTS:
        raise ParameterError(f"npts {npts} is too large: at most {MAX_NPTS} points per contour",
                             "npts")


# ----------------------------------------------------------------------------
# marching squares on one slice, in grid-index coordinates
# ----------------------------------------------------------------------------


def _edge_points(values, inside, low, high, axis):
    """Crossing t and validity on the edges from node (y, x) to its +axis neighbour.

    Returns (crossing mask, t measured from the lower-index node, band end is high).
    """
    if axis == 1:
        va, vb, ia, ib = values[:, :-1], values[:, 1:], inside[:, :-1], inside[:, 1:]
    else:
        va, vb, ia, ib = values[:-1, :], values[1:, :], inside[:-1, :], inside[1:, :]
    cross = ia != ib
    # v_in is the inside node's value, v_out the outside one's.
    v_in = np.where(ia, va, vb)
    v_out = np.where(ia, vb, va)
    level = np.where(v_out < low, low, high)
    with np.errstate(invalid="ignore", divide="ignore"):
        t_in = (level - v_in) / (v_out - v_in)  # distance from the inside node
        t_in = np.nan_to_num(np.clip(t_in, 0.0, 1.0), nan=0.0)
        t = np.where(ia, t_in, 1.0 - t_in)
        # Band end: the one crossed; on padding edges (v_out == v_in) the nearer.
        at_high = np.where(v_out == v_in, np.abs(v_in - high) < np.abs(v_in - low), v_out > high)
    return cross, t, at_high


def _cycles(nxt):
    """Order the points of a permutation's cycles: returns (order, cycle_starts).

    order lists point indices cycle by cycle, each cycle in `nxt` order
    starting from its smallest index.
    """
    n = len(nxt)
    steps = max(1, int(np.ceil(np.log2(max(n, 2)))) + 1)
    # Label each point with the smallest index on its cycle (pointer doubling).
    label = np.arange(n)
    jump = nxt.copy()
    for _ in range(steps):
        label = np.minimum(label, label[jump])
        jump = jump[jump]
    # Break each cycle before its smallest point and rank (Wyllie list ranking):
    # dist = number of steps to the point whose successor is the start.
    tail = nxt == label
    succ = np.where(tail, np.arange(n), nxt)
    dist = (~tail).astype(np.int64)
    for _ in range(steps):
        dist = dist + dist[succ]
        succ = succ[succ]
    order = np.lexsort((-dist, label))
    cycle_label = label[order]
    starts = np.flatnonzero(np.r_[True, cycle_label[1:] != cycle_label[:-1]])
    return order, starts


def slice_contours_index(values, low=DEFAULT_LOW, high=DEFAULT_HIGH, bands=False):
    """Contours of one 2-d slice values[y, x] in grid-index coordinates (x, y).

    Returns a list of (K, 2) float64 arrays, each a closed curve (the last
    point joins the first, not repeated), oriented with the inside on the
    left; with bands=True (curves, band_lists) as _slice_contours_numpy.
    The compiled kernel runs where it is built, else numpy (same output).
    """
    values = np.asarray(values)
    curves, curve_bands = _slice(values[None], 0, low, high)
    return (curves, curve_bands) if bands else curves


def _slice(data, z, low, high):
    """(curves, bands) of slice z of data[z, y, x], compiled where it can run."""
    from rqs.algorithms.native import contours as kernel

    found = kernel.slice_contours(data, z, low, high)
    if found is None:
        found = _slice_contours_numpy(data[z], low, high, bands=True)
    return found


def _slice_contours_numpy(values, low=DEFAULT_LOW, high=DEFAULT_HIGH, bands=False):
    """Contours of one 2-d slice values[y, x] in grid-index coordinates (x, y): numpy.

    The reference the compiled kernel (native/contours.c) is held to.

    Returns a list of (K, 2) float64 arrays, each a closed curve (the last
    point joins the first, not repeated), oriented with the inside on the
    left.  Consecutive duplicate points (at the grid's corners) are removed
    and curves with fewer than 3 distinct points dropped.

    With bands=True returns (curves, band_lists): for each point, int8 0 if
    it was interpolated to the low end of the band, 1 if to the high end
    (a point put on a border node takes the end nearer the node's value).
    """
    values = np.asarray(values, dtype=np.float64)
    ny, nx = values.shape
    inside = (values >= low) & (values <= high)
    if not inside.any():
        return ([], []) if bands else []
    # Pad with outside nodes; padding nodes take their neighbour's value
    # so interpolation stays finite (their crossings are clamped below).
    vp = np.pad(values, 1, mode="edge")
    ip = np.pad(inside, 1, constant_values=False)
    hy, hx = ip.shape  # padded size
    h_cross, h_t, h_high = _edge_points(vp, ip, low, high, axis=1)  # (hy, hx-1)
    v_cross, v_t, v_high = _edge_points(vp, ip, low, high, axis=0)  # (hy-1, hx)
    n_h = h_cross.size

    # Cell (y, x) has corners c0=(y,x) c1=(y,x+1) c2=(y+1,x+1) c3=(y+1,x)
    # (counter-clockwise) and edges e_k from c_k to c_{k+1}.
    c = [ip[:-1, :-1], ip[:-1, 1:], ip[1:, 1:], ip[1:, :-1]]
    cy, cx = np.mgrid[0 : hy - 1, 0 : hx - 1]
    edge_id = [
        cy * (hx - 1) + cx,  # e0: horizontal edge at row y
        n_h + cy * hx + cx + 1,  # e1: vertical edge at column x+1
        (cy + 1) * (hx - 1) + cx,  # e2: horizontal edge at row y+1
        n_h + cy * hx + cx,  # e3: vertical edge at column x
    ]
    case = c[0] * 1 + c[1] * 2 + c[2] * 4 + c[3] * 8
    starts, ends = [], []
    # Saddles (cases 5 and 10): each inside corner k gets its own segment
    # e_k -> e_{k-1}, which keeps the inside corners apart.
    for k in range(4):
        saddle_corner = ((case == 5) | (case == 10)) & c[k]
        starts.append(edge_id[k][saddle_corner])
        ends.append(edge_id[(k - 1) % 4][saddle_corner])
    # Other cells with a crossing: one segment, from the edge where the
    # counter-clockwise walk round the cell leaves the inside (c_k in,
    # c_{k+1} out) to the edge where it enters it; the inside is on its left.
    plain = (case != 0) & (case != 15) & (case != 5) & (case != 10)
    start_edge = np.zeros(case.shape, dtype=np.int64)
    end_edge = np.zeros(case.shape, dtype=np.int64)
    for k in range(4):
        leaves = c[k] & ~c[(k + 1) % 4]
        enters = ~c[k] & c[(k + 1) % 4]
        start_edge = np.where(leaves, edge_id[k], start_edge)
        end_edge = np.where(enters, edge_id[k], end_edge)
    starts.append(start_edge[plain])
    ends.append(end_edge[plain])
    starts = np.concatenate(starts)
    ends = np.concatenate(ends)

    # Points of the crossing edges, compacted to 0..n-1.
    crossing = np.concatenate([h_cross.ravel(), v_cross.ravel()])
    ids = np.flatnonzero(crossing)
    compact = np.full(crossing.size, -1, dtype=np.int64)
    compact[ids] = np.arange(ids.size)
    nxt = np.empty(ids.size, dtype=np.int64)
    nxt[compact[starts]] = compact[ends]

    is_h = ids < n_h
    hid, vid = ids[is_h], ids[~is_h] - n_h
    px = np.empty(ids.size)
    py = np.empty(ids.size)
    px[is_h] = hid % (hx - 1) + h_t.ravel()[hid]
    py[is_h] = hid // (hx - 1)
    px[~is_h] = vid % hx
    py[~is_h] = vid // hx + v_t.ravel()[vid]
    # Back to unpadded indices; crossings on padding edges go onto the border.
    px = np.clip(px - 1.0, 0.0, nx - 1.0)
    py = np.clip(py - 1.0, 0.0, ny - 1.0)

    band = np.concatenate([h_high.ravel(), v_high.ravel()])[ids].astype(np.int8)

    order, cstarts = _cycles(nxt)
    pts = np.stack([px[order], py[order]], axis=1)
    band = band[order]
    contours, contour_bands = [], []
    bounds = np.r_[cstarts, len(order)]
    for a, b in zip(bounds[:-1], bounds[1:]):
        curve = pts[a:b]
        keep = np.any(curve != np.roll(curve, 1, axis=0), axis=1)
        if keep.sum() >= 3:
            contours.append(curve[keep])
            contour_bands.append(band[a:b][keep])
    return (contours, contour_bands) if bands else contours


# ----------------------------------------------------------------------------
# geometry of closed curves
# ----------------------------------------------------------------------------


def following(points):
    """Each point's successor along a closed curve: np.roll(points, -1, axis=0), cheaper."""
    return np.concatenate((points[1:], points[:1]))


def signed_area(points):
    """Shoelace area of a closed curve in x, y: positive when counter-clockwise."""
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.dot(x, following(y)) - np.dot(following(x), y))


def perimeter(points):
    """Length of the closed polyline (including the closing segment)."""
    return float(np.linalg.norm(following(points) - points, axis=1).sum())


def _arc_positions(points, k, start):
    """Segment index i and fraction t of k points uniform in arc length from start*L."""
    seg = np.linalg.norm(following(points) - points, axis=1)
    cum = np.concatenate(([0.0], np.cumsum(seg)))
    total = cum[-1]
    if total == 0.0:
        return np.zeros(k, dtype=np.int64), np.zeros(k)
    s = ((start + np.arange(k) / k) % 1.0) * total
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(seg[i] > 0, (s - cum[i]) / seg[i], 0.0)
    return i, np.clip(t, 0.0, 1.0)


def resample_closed(points, k, start=0.0):
    """k points uniformly spaced in arc length along the closed polyline.

    The first point is at arc length start*L from points[0] (start in [0, 1),
    L the perimeter), the rest follow in the curve's direction at spacing L/k.
    Points are found by linear interpolation on the polyline.
    """
    points = np.asarray(points, dtype=np.float64)
    i, t = _arc_positions(points, k, start)
    j = (i + 1) % len(points)
    return points[i] + t[:, None] * (points[j] - points[i])


def resample_band(points, band, k, start=0.0):
    """The band ends of resample_closed's points: each takes its nearer original point's."""
    points = np.asarray(points, dtype=np.float64)
    i, t = _arc_positions(points, k, start)
    return np.asarray(band)[np.where(t < 0.5, i, (i + 1) % len(points))]


def best_start(reference, points, samples=128):
    """Arc-length fraction of `points` to start at so it lines up with `reference`.

    Both curves are sampled at `samples` points uniformly in arc length (the
    reference from its first point); the cyclic shift s minimising
    sum_i |R_i - Q_{i+s}|^2 in x, y is chosen, and s/samples returned.  Used
    to align the starting points of contours on adjacent slices so lofted
    and tiled surfaces do not twist.
    """
    r = resample_closed(reference[:, :2], samples)
    q = resample_closed(points[:, :2], samples)
    # As complex numbers z = x + iy, sum_i R_i . Q_{i+s} = Re sum_i conj(r_i) q_{i+s},
    # a circular cross-correlation, computed for every s at once by FFT.
    zr = r[:, 0] + 1j * r[:, 1]
    zq = q[:, 0] + 1j * q[:, 1]
    corr = np.fft.ifft(np.conj(np.fft.fft(zr)) * np.fft.fft(zq)).real
    cost = (np.abs(zr) ** 2).sum() + (np.abs(zq) ** 2).sum() - 2.0 * corr
    return int(np.argmin(cost)) / samples


# ----------------------------------------------------------------------------
# slices and volumes, in world coordinates
# ----------------------------------------------------------------------------


def to_world(points_index, z_index, spacing, origin):
    """(K, 2) grid-index x, y on slice z_index -> (K, 3) world points.

    Spacings are non-negative (a volume's world has min <= max), so the
    orientation of a contour is the same in index and world coordinates.
    """
    out = np.empty((len(points_index), 3))
    out[:, 0] = origin[0] + points_index[:, 0] * spacing[0]
    out[:, 1] = origin[1] + points_index[:, 1] * spacing[1]
    out[:, 2] = origin[2] + z_index * spacing[2]
    return out


def slice_contours(volume, z_index, low=DEFAULT_LOW, high=DEFAULT_HIGH, npts=0,
                   spacing=None, origin=None):
    """Closed contours of the band low <= v <= high on slice z_index, in world coordinates.

    Parameters
    ----------
    volume : Volume or ndarray
        A Volume (its data, spacing and origin are used) or an array
        data[z, y, x] (or [y, x] for one slice).
    z_index : int
        The slice, 0 <= z_index < depth.
    low, high : float
        The band, in the volume's units.
    npts : int
        <= 0 keeps the points as found (glContour's default -1 means the
        same); >= 3 resamples each contour to npts points uniformly spaced
        in arc length; 1 or 2 raise ParameterError.
    spacing, origin : (3,) float, optional
        (dx, dy, dz) and (x0, y0, z0) for a bare array.

    Returns
    -------
    list of (K, 3) float64 arrays
        Each closed (the last point joins the first) and counter-clockwise
        around the inside, in world units.
    """
    z_index = integer("slice", z_index)
    low, high = band_ends(low, high)
    npts = integer("npts", npts)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    if not 0 <= z_index < data.shape[0]:
        raise ParameterError(f"slice {z_index} is out of range 0..{data.shape[0] - 1}", "slice")
    if npts < 0:
        npts = 0
    check_npts(int(npts))
    result = []
    for curve in slice_contours_index(data[z_index], low, high):
        if npts:
            curve = resample_closed(curve, npts)
        result.append(to_world(curve, z_index, spacing, origin))
    return result


def volume_contours_index(data, low=DEFAULT_LOW, high=DEFAULT_HIGH, progress=None, bands=False):
    """Index-coordinate contours of every z slice: list (one per slice) of lists of (K, 2).

    `progress(done_slices, depth)` after each slice.  With bands=True returns
    (contours, bands), bands in the same nesting.
    """
    out, out_bands = [], []
    depth = data.shape[0]
    for z in range(depth):
        curves, curve_bands = _slice(data, z, low, high)
        out.append(curves)
        out_bands.append(curve_bands)
        report(progress, z + 1, depth)
    return (out, out_bands) if bands else out


def volume_contours(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, npts=0,
                    spacing=None, origin=None, progress=None, bands=False):
    """World-coordinate contours of every z slice: list (one per slice) of lists of (K, 3).

    npts as in slice_contours; `progress(done_slices, depth)` after each
    slice.  With bands=True returns (contours, bands), each contour's (K,)
    int8 band ends (0 low, 1 high) in the same nesting.
    """
    low, high = band_ends(low, high)
    check_progress(progress)
    data, spacing, origin = volume_arrays(volume, spacing, origin)
    check_npts(npts)
    slices, slice_bands = volume_contours_index(data, low, high, progress, bands=True)
    out, out_bands = world_contours(slices, slice_bands, npts, spacing, origin)
    return (out, out_bands) if bands else out


def world_contours(slices, slice_bands, npts, spacing, origin):
    """Index contours (and their band ends) per slice -> world contours, resampled to npts if > 0."""
    out, out_bands = [], []
    for z, (curves, curve_bands) in enumerate(zip(slices, slice_bands)):
        if npts:
            curve_bands = [resample_band(c, b, npts) for c, b in zip(curves, curve_bands)]
            curves = [resample_closed(c, npts) for c in curves]
        out.append([to_world(c, z, spacing, origin) for c in curves])
        out_bands.append(curve_bands)
    return out, out_bands
