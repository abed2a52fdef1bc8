"""Which contour on slice z continues which contour on slice z+1.

The dissertation's contour methods assumed one contour per slice and could
not cope with several (Sec. 6.3.2).  Here contours on adjacent slices are
paired by the overlap of the regions they enclose:

1. Each contour's enclosed region is the set of grid nodes inside the
   closed curve (scan-line fill, even-odd rule, nodes on the curve
   included).  A curve that encloses no node is given the node nearest its
   centroid, so every contour has a region.
2. Only contours of the same orientation are paired: counter-clockwise
   outer boundaries with outer boundaries, clockwise hole boundaries with
   hole boundaries (tiling a boundary to a hole would turn the surface
   inside out).
3. overlap(a, b) = number of nodes in both regions, the slices' grids
   being the same x, y grid.  Pairs with overlap > 0 are taken greedily in
   decreasing overlap, each contour at most once: a one-to-one matching.

Branching policy: where one contour above meets two below (or the
reverse), match_volume keeps the pair with the larger overlap (splcon lofts
chains of such pairs); the other contour is left without a partner across
that gap, so the surface stays open there, as it does at the first and last
contour of an object.  tricon uses partner_pairs instead, which keeps every
contour with the one it overlaps most, so a contour that branches is divided
among its branches (rqs.algorithms.tiling).
"""

import numpy as np

from rqs.algorithms.contours import following, signed_area


def enclosed_nodes(curve, shape):
    """Sorted flat indices (y*nx + x) of grid nodes inside the closed curve (K, 2) in index units."""
    ny, nx = shape
    x0, y0 = curve[:, 0], curve[:, 1]
    x1, y1 = following(x0), following(y0)
    # Rows r crossed by each edge under the half-open rule ymin <= r < ymax.
    lo = np.ceil(np.minimum(y0, y1)).astype(np.int64)
    hi = np.ceil(np.maximum(y0, y1)).astype(np.int64)
    counts = np.maximum(hi - lo, 0)
    edge = np.repeat(np.arange(len(x0)), counts)
    if edge.size == 0:
        return _nearest_node(curve, shape)
    first = np.repeat(np.cumsum(counts) - counts, counts)
    rows = lo[edge] + (np.arange(edge.size) - first)
    xa, ya, xb, yb = x0[edge], y0[edge], x1[edge], y1[edge]
    xs = xa + (rows - ya) * (xb - xa) / (yb - ya)
    order = np.lexsort((xs, rows))
    rows, xs = rows[order], xs[order]
    # Each row holds an even number of crossings; fill between pairs.
    r, left, right = rows[0::2], np.ceil(xs[0::2] - 1e-9), np.floor(xs[1::2] + 1e-9)
    left = np.clip(left, 0, nx - 1).astype(np.int64)
    right = np.clip(right, -1, nx - 1).astype(np.int64)
    length = np.maximum(right - left + 1, 0)
    ok = (r >= 0) & (r < ny) & (length > 0)
    r, left, length = r[ok], left[ok], length[ok]
    if length.sum() == 0:
        return _nearest_node(curve, shape)
    start = np.repeat(r * nx + left, length)
    offset = np.arange(length.sum()) - np.repeat(np.cumsum(length) - length, length)
    # Already sorted (spans row by row, left to right); only two spans meeting at a node
    # repeat it.  A linear pass instead of np.unique's hash: the same array, much faster.
    nodes = start + offset
    return nodes[np.concatenate(([True], nodes[1:] != nodes[:-1]))]


def _nearest_node(curve, shape):
    ny, nx = shape
    cx, cy = curve[:, :2].mean(axis=0)
    x = int(np.clip(np.rint(cx), 0, nx - 1))
    y = int(np.clip(np.rint(cy), 0, ny - 1))
    return np.array([y * nx + x], dtype=np.int64)


def slice_regions(curves, shape):
    """(regions, outer) of one slice's curves.

    regions: (nodes, curve, count, size): the flat node indices of every
    curve's enclosed region concatenated (a node may lie in several nested
    curves), the curve each belongs to, the number of curves and of grid
    nodes; outer: bool per curve, True for counter-clockwise (outer) boundaries.
    """
    found = [enclosed_nodes(c, shape) for c in curves]
    nodes = np.concatenate(found) if found else np.zeros(0, dtype=np.int64)
    curve = np.repeat(np.arange(len(curves)), [len(r) for r in found])
    outer = np.array([signed_area(c) > 0 for c in curves], dtype=bool)
    return (nodes, curve, len(curves), shape[0] * shape[1]), outer


def overlaps(lower, upper):
    """(a, b, count) arrays: the nodes common to lower curve a's and upper curve b's regions.

    Only pairs with count > 0, in increasing (a, b).  The upper slice's
    (node, curve) pairs are split into layers in which each node occurs once
    (a layer per level of nesting), each layer a label image looked up at the
    lower slice's nodes; the counts are those of the product of the two
    slices' node-by-curve incidence matrices.
    """
    nodes_l, curve_l, count_l, size = lower
    nodes_u, curve_u, count_u, _ = upper
    if not (count_l and count_u and len(nodes_l) and len(nodes_u)):
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    label = np.full(size, -1, dtype=np.int64)
    label[nodes_u] = curve_u
    if (label[nodes_u] == curve_u).all():      # no node in two upper curves: one layer
        b = label[nodes_l]
        hit = b >= 0
        pair_keys = [curve_l[hit] * count_u + b[hit]]
    else:
        pair_keys = _layered_keys(nodes_l, curve_l, nodes_u, curve_u, count_u, label)
    pair_keys = np.concatenate(pair_keys)
    if count_l * count_u <= 4 * len(pair_keys) + 65536:
        counts = np.bincount(pair_keys, minlength=count_l * count_u)
        key = np.flatnonzero(counts)
        counts = counts[key]
    else:       # many curves: count the keys met, not every pair
        key, counts = np.unique(pair_keys, return_counts=True)
    return key // count_u, key % count_u, counts


def _layered_keys(nodes_l, curve_l, nodes_u, curve_u, count_u, label):
    """Pair keys a * count_u + b of common nodes where upper regions nest (see overlaps)."""
    order = np.argsort(nodes_u, kind="stable")
    sorted_nodes = nodes_u[order]
    first = np.r_[True, sorted_nodes[1:] != sorted_nodes[:-1]]
    group_start = np.maximum.accumulate(np.where(first, np.arange(len(order)), 0))
    layer = np.arange(len(order)) - group_start            # rank among equal nodes
    keys = []
    for k in range(int(layer.max()) + 1):
        in_layer = layer == k
        label.fill(-1)
        label[sorted_nodes[in_layer]] = curve_u[order[in_layer]]
        b = label[nodes_l]
        hit = b >= 0
        keys.append(curve_l[hit] * count_u + b[hit])
    return keys


def match_regions(lower, upper):
    """One-to-one pairs (a, b) from two slices' slice_regions, sorted by a.

    overlaps counts the common nodes of every pair at once; same-orientation
    pairs with overlap > 0 are taken greedily, largest first.
    """
    (reg_l, outer_l), (reg_u, outer_u) = lower, upper
    rows, cols, counts = overlaps(reg_l, reg_u)
    same = outer_l[rows] == outer_u[cols]
    candidates = sorted((-int(n), int(a), int(b))
                        for n, a, b in zip(counts[same], rows[same], cols[same]))
    used_l, used_u, pairs = set(), set(), []
    for _, a, b in candidates:
        if a not in used_l and b not in used_u:
            used_l.add(a)
            used_u.add(b)
            pairs.append((a, b))
    return sorted(pairs)


def match_slices(lower, upper, shape):
    """One-to-one pairs (a, b): contour lower[a] continues as upper[b].

    lower, upper: lists of (K, 2) index-coordinate contours of two adjacent
    slices with grid shape (ny, nx).
    """
    return match_regions(slice_regions(lower, shape), slice_regions(upper, shape))


def match_volume(slices, shape):
    """Pairs for every gap: result[z] lists (a, b) joining slices[z][a] to slices[z+1][b]."""
    regions = [slice_regions(curves, shape) for curves in slices]
    return [match_regions(regions[z], regions[z + 1]) for z in range(len(slices) - 1)]


def chains(slices, matches):
    """Maximal runs of matched contours: lists of (z, index) in increasing z.

    Every contour belongs to exactly one chain (a lone contour is a chain
    of length one).
    """
    successor = {}
    has_pred = set()
    for z, pairs in enumerate(matches):
        for a, b in pairs:
            successor[(z, a)] = (z + 1, b)
            has_pred.add((z + 1, b))
    result = []
    for z, curves in enumerate(slices):
        for i in range(len(curves)):
            if (z, i) in has_pred:
                continue
            run = [(z, i)]
            while run[-1] in successor:
                run.append(successor[run[-1]])
            result.append(run)
    return result


def partner_pairs(lower, upper):
    """Pairs (a, b) for tricon: each contour with the one it overlaps most on the other slice.

    lower, upper: slice_regions of two adjacent slices.  Every contour that
    overlaps a same-orientation contour across the gap is in at least one
    pair; where a contour branches (several contours on the other slice
    overlap it most) it is in several, and tricon divides it among them.
    Ties go to the smaller index.  Sorted.
    """
    (reg_l, outer_l), (reg_u, outer_u) = lower, upper
    rows, cols, counts = overlaps(reg_l, reg_u)
    keep = outer_l[rows] == outer_u[cols]
    rows, cols, counts = rows[keep], cols[keep], counts[keep]
    if not len(rows):
        return []
    pairs = set()
    for ends, other in ((rows, cols), (cols, rows)):
        order = np.lexsort((other, -counts, ends))  # per contour: largest overlap first
        first = np.r_[True, ends[order][1:] != ends[order][:-1]]
        best = order[first]
        pairs.update(zip(rows[best].tolist(), cols[best].tolist()))
    return sorted(pairs)
