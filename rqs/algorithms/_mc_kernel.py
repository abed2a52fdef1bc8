"""The numpy kernel of marching cubes (Sec. 3.1.2): slab by slab, no loop over cells.

Layout.  Every grid node (z, y, x) is the lowest corner of one *extended
cell*; cells on the far faces (x = nx-1, y = ny-1 or z = nz-1) reach past
the grid and see a copy of the last node layer there.  An extended cell
emits triangles only if it is a real cell, but it *owns* the three edges
leaving its corner along +x, +y and +z (slots 0, 1, 2).  So every grid edge
has exactly one owner, and an edge the isosurface crosses always has an
active owner (its two ends differ).  Each crossed edge becomes one vertex,
interpolated once and shared by the triangles of up to four cells.

Per slab of node layers the kernel

1. classifies the nodes (inside: low <= v <= high; NaN is outside) and packs
   each x row into 64-bit words, so the test "are a cell's eight corners
   all alike?" costs a few word operations per 64 cells,
2. lists the active cells (corners not all alike) from the nonzero words,
   and gathers their 8-bit codes (bit 4x + 2z + y for the corner at
   offset (x, y, z)) from the classified nodes,
3. numbers the crossed edges they own, interpolates those vertices by
   Eq. 3.1 and their normals from central-difference gradients, and
4. expands each real active cell's case into triangles whose corners are
   found through a dense slab-local map from cell to active rank.

The slabs overlap by one node layer: the x and y edges of a slab's top layer
are numbered in that slab and handed to the next, which numbers only the
z edges of that layer, so no edge is numbered twice.
"""

import numpy as np

from rqs.algorithms.mc_tables import EDGES, TRIANGLES, VERTICES
from rqs.errors import InputError
from rqs.progress import report

# Extended cells per slab: about 2**19 keeps every temporary within a few
# megabytes (near cache size) while numpy's per-call overhead stays small.
SLAB_CELLS = 1 << 19


def _bit_of_vertex(i):
    """Bit of cube vertex i (Fig. 3.2 numbering) in the kernel's code: 4x + 2z + y."""
    dx, dy, dz = VERTICES[i]
    return 4 * dx + 2 * dz + dy


def _tables():
    """Case tables re-indexed by the kernel's code; built once at import."""
    ntri = np.zeros(256, dtype=np.int64)
    tri = np.zeros((256, 5, 3), dtype=np.int64)
    for case, triangles in enumerate(TRIANGLES):
        code = sum(1 << _bit_of_vertex(i) for i in range(8) if (case >> i) & 1)
        ntri[code] = len(triangles)
        if triangles:
            tri[code, : len(triangles)] = triangles
    # Owned edges: slot a is crossed when the corner differs from its +a neighbour.
    codes = np.arange(256)
    cross = np.stack([(codes ^ (codes >> 4)) & 1,    # +x: bit 0 vs bit 4
                      (codes ^ (codes >> 1)) & 1,    # +y: bit 0 vs bit 1
                      (codes ^ (codes >> 2)) & 1],   # +z: bit 0 vs bit 2
                     axis=1).astype(bool)
    # Each edge: the corner it starts from (dx, dy, dz) and its axis (slot).
    start = np.zeros((12, 3), dtype=np.int64)
    axis = np.zeros(12, dtype=np.int64)
    for e, (a, b) in enumerate(EDGES):
        va, vb = np.array(VERTICES[a]), np.array(VERTICES[b])
        start[e] = np.minimum(va, vb)
        axis[e] = int(np.flatnonzero(va != vb)[0])
    return ntri, tri, cross, start, axis


NTRI, TRI, CROSS, EDGE_START, EDGE_AXIS = _tables()
# (dx, dy, dz) of each code bit, for gathering the corners of a cell.
BIT_OFFSETS = [(b >> 2 & 1, b & 1, b >> 1 & 1) for b in range(8)]


def band_thresholds(dtype, low, high):
    """Thresholds in the data's dtype that test low <= v <= high exactly.

    Returns (low_t, high_t) with None for a side that needs no test (both
    None: only NaN is outside), or None for a band no value can satisfy.
    Comparing in the data's own dtype avoids a float64 copy of each slab;
    rounding the thresholds inward keeps the test exact.
    """
    dtype = np.dtype(dtype)
    low, high = float(low), float(high)
    if not low <= high:
        return None
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        lo, hi = max(np.ceil(low), info.min), min(np.floor(high), info.max)
        if lo > hi:
            return None
        return (None if lo <= info.min else dtype.type(lo),
                None if hi >= info.max else dtype.type(hi))
    ftype = dtype.type
    lo_t = hi_t = None
    if low > -np.inf:
        lo_t = ftype(low)
        if float(lo_t) < low:
            lo_t = np.nextafter(lo_t, ftype(np.inf))
    if high < np.inf:
        hi_t = ftype(high)
        if float(hi_t) > high:
            hi_t = np.nextafter(hi_t, ftype(-np.inf))
    if lo_t is not None and hi_t is not None and lo_t > hi_t:
        return None
    return lo_t, hi_t


def classify(values, thresholds, out, scratch):
    """out := (low <= values <= high) as booleans; NaN is outside."""
    lo_t, hi_t = thresholds
    if lo_t is None and hi_t is None:
        np.equal(values, values, out=out)
    elif hi_t is None:
        np.greater_equal(values, lo_t, out=out)
    elif lo_t is None:
        np.less_equal(values, hi_t, out=out)
    else:
        np.greater_equal(values, lo_t, out=out)
        np.less_equal(values, hi_t, out=scratch)
        np.logical_and(out, scratch, out=out)


def _shift_down(words):
    """Bit x of the result is bit x+1 of `words` (rows of 64-bit words, little-endian bits)."""
    out = words >> np.uint64(1)
    out[..., :-1] |= words[..., 1:] << np.uint64(63)
    return out


def node_gradient(flat, index, x, y, z, dims, spacing):
    """Grey-level gradient at nodes by central differences (one-sided on the border).

    flat is the volume as a 1-D array, index the nodes' flat indices and
    x, y, z their coordinates; returns (K, 3) in x, y, z order.
    """
    nz, ny, nx = dims
    grad = np.empty((len(index), 3))
    for col, (c, n, stride, h) in enumerate(
            ((x, nx, 1, spacing[0]), (y, ny, nx, spacing[1]), (z, nz, ny * nx, spacing[2]))):
        if n < 2 or h == 0:
            grad[:, col] = 0.0
            continue
        up = (c < n - 1).astype(np.int64)
        down = (c > 0).astype(np.int64)
        diff = flat[index + up * stride].astype(np.float64)
        diff -= flat[index - down * stride]
        grad[:, col] = diff / ((up + down) * h)
    return grad


def edge_gradient(flat, start, slot, coords, fa, fb, t, dims, spacing):
    """(1 − t)·∇F(Va) + t·∇F(Vb) on edges Va -> Vb along axis `slot` (unnormalised).

    ∇F at a node is the central difference (one-sided on the grid's border).
    Edges whose 3×3×4 neighbourhood lies inside the grid take a fast path
    that reuses F(Va) and F(Vb) and needs ten further samples.
    """
    nz, ny, nx = dims
    x, y, z = coords
    sizes = (nx, ny, nz)
    strides = (1, nx, ny * nx)
    interior = np.ones(len(start), dtype=bool)
    for axis, c in enumerate((x, y, z)):
        interior &= (c > 0) & (c < sizes[axis] - 1 - (axis == slot))
    g = np.empty((len(start), 3))
    if interior.all():
        inner = slice(None)
    else:
        inner = np.flatnonzero(interior)
        border = np.flatnonzero(~interior)
        bc = [c[border] for c in coords]
        ga = node_gradient(flat, start[border], *bc, dims, spacing)
        bc[slot] = bc[slot] + 1
        gb = node_gradient(flat, start[border] + strides[slot], *bc, dims, spacing)
        tb = t[border, None]
        g[border] = ga + tb * (gb - ga)
    a = start[inner]
    # float32 data: differences and weights in float32 (ample for a direction).
    work = np.float32 if flat.dtype == np.float32 else np.float64
    ti = t[inner].astype(work)
    si = 1 - ti
    s = strides[slot]
    b = a + s
    for axis in range(3):
        d = strides[axis]
        if axis == slot:
            # ∇F(Va) = (F(Vb) − F(Va − s))/2h, ∇F(Vb) = (F(Vb + s) − F(Va))/2h
            minus, plus = flat[a - s].astype(work), flat[b + s].astype(work)
            diff = si * (fb[inner].astype(work) - minus) + ti * (plus - fa[inner].astype(work))
        else:
            diff = si * (flat[a + d].astype(work) - flat[a - d]) \
                + ti * (flat[b + d].astype(work) - flat[b - d])
        g[inner, axis] = diff / work(2.0 * spacing[axis]) if spacing[axis] else 0.0
    return g


def slab_depth(shape, nbytes, slab_cells=SLAB_CELLS):
    """Extended layers per slab of a volume (the compiled kernel cuts the same slabs)."""
    nz, ny, nx = shape
    layer = ny * nx
    # Slab buffers take about 15 bytes per cell: keep them within 1/4 of the volume.
    slab_cells = min(slab_cells, max(layer, nbytes // 60))
    return max(1, min(nz, slab_cells // layer))


def marching_cubes(data, low, high, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0),
                   normals=True, progress=None, slab_cells=SLAB_CELLS):
    """Marching cubes on data[z, y, x] for the band low <= v <= high.

    Returns (vertices (N, 3), faces (M, 3) int64, normals (N, 3) or None,
    vertex_band (N,) int8).  `progress(done_layers, total_layers)` (rqs.progress)
    is called after each slab when given.
    """
    data = np.ascontiguousarray(data)
    if data.ndim != 3:
        raise InputError(f"expected a 3-D array [z, y, x], got shape {data.shape}")
    if data.dtype == bool:
        data = data.view(np.uint8)
    spacing = np.asarray(spacing, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    low, high = float(low), float(high)
    nz, ny, nx = data.shape
    thresholds = band_thresholds(data.dtype, low, high)
    if thresholds is None or min(data.shape) < 2:
        return _empty(normals)
    dims = (nz, ny, nx)
    flat = data.reshape(-1)
    layer = ny * nx
    depth = slab_depth(data.shape, data.nbytes, slab_cells)
    nwords = nx // 64 + 1                          # room for the replicated bit at x = nx
    valid = np.zeros(nwords * 64, dtype=bool)
    valid[:nx] = True
    valid = np.packbits(valid, bitorder="little").view(np.uint64)

    # Slab buffers, reused from slab to slab.
    inside = np.empty((depth + 2, ny, nx), dtype=bool)
    scratch = np.empty((depth + 2, ny, nx), dtype=bool)
    packed = np.zeros((depth + 2, ny + 1, nwords * 8), dtype=np.uint8)
    idmap = np.empty(3 * (depth + 1) * layer, dtype=np.int32 if nz * layer < 2**29 else np.int64)
    nbytes = (nx + 7) // 8
    edge_offset = EDGE_START @ np.array([1, nx, layer])
    # tri_key[j][code]: where the three corners of the code's j-th triangle sit in idmap,
    # relative to 3 * (the cell's index).
    tri_key = [np.ascontiguousarray(3 * edge_offset[TRI[:, j]] + EDGE_AXIS[TRI[:, j]])
               for j in range(5)]
    corner_bits = np.arange(8, dtype=np.uint8)     # shift of each corner's bit

    out_v, out_f, out_n, out_b = [], [], [], []
    nvert = 0
    carried = None          # ids of the x/y edges owned by the previous slab's top layer
    z0 = 0
    while z0 < nz:
        z1 = min(z0 + depth, nz)          # cells z0..z1-1 emit; layer z1 is the overlap
        top = min(z1, nz - 1)             # last extended layer numbered in this slab
        nl = top - z0 + 1                 # extended layers held
        nodes = min(nz, top + 2) - z0     # node layers read
        ins = inside[: nl + 1]
        classify(data[z0:z0 + nodes], thresholds, ins[:nodes], scratch[:nodes])
        if nodes < nl + 1:                # past the last node layer: replicate it
            ins[nodes:] = ins[nodes - 1]

        # 1. Pack rows into words; replicate the last row (y = ny) and bit (x = nx).
        pk = packed[: nl + 1]
        pk[:, :ny, :nbytes] = np.packbits(ins, axis=-1, bitorder="little")
        pk[:, :ny, nbytes:] = 0
        pk[:, ny] = pk[:, ny - 1]
        words = pk.view(np.uint64)
        q, r = divmod(nx - 1, 64)
        last_bit = (words[..., q] >> np.uint64(r)) & np.uint64(1)
        words[..., nx // 64] |= last_bit << np.uint64(nx % 64)
        a0, a1, a2, a3 = words[:-1, :-1], words[:-1, 1:], words[1:, :-1], words[1:, 1:]
        every = a0 & a1
        every &= a2
        every &= a3
        some = a0 | a1
        some |= a2
        some |= a3
        every &= _shift_down(every)
        some |= _shift_down(some)
        some &= ~every
        some &= valid
        # 2. Active cells (slab-local index zl*ny*nx + y*nx + x, ascending) and their codes.
        hits = some.reshape(-1).view(np.uint8)
        nonzero = np.flatnonzero(hits)
        bits = np.flatnonzero(np.unpackbits(hits[nonzero], bitorder="little"))
        row, x = np.divmod(nonzero[bits >> 3], nwords * 8)
        x = x * 8 + (bits & 7)
        zl, y = np.divmod(row, ny)
        active = row * nx + x
        cells = ins.reshape(-1).view(np.uint8)
        plus_x = active + (x < nx - 1)            # the +x corner (itself on the last column)
        step_y = (y < ny - 1) * nx
        acode = np.zeros(len(active), dtype=np.uint8)
        for b, (dx, dy, dz) in enumerate(BIT_OFFSETS):
            index = plus_x if dx else active
            if dy:
                index = index + step_y
            if dz:
                index = index + layer
            acode |= cells[index] << corner_bits[b]

        # 3. Number the crossed edges these cells own (slot-major within the slab):
        #    idmap[3 * cell + slot] is the vertex id of that owned edge.
        nfirst = int(np.searchsorted(active, layer))
        ntop = len(active) - int(np.searchsorted(active, (nl - 1) * layer)) if z1 < nz else 0
        xy = np.array([0, 1])
        if carried is not None:           # the same cells, in the same order, as last slab's top
            idmap[3 * active[:nfirst, None] + xy] = carried
        own = CROSS[acode]
        coords = (x, y, zl + z0)
        for slot, stride in enumerate((1, nx, layer)):
            mask = own[:, slot]
            if (carried is not None and slot < 2) or (slot == 2 and ntop):
                mask = mask.copy()
                if carried is not None and slot < 2:
                    mask[:nfirst] = False
                if slot == 2 and ntop:
                    mask[len(active) - ntop:] = False
            rows = np.flatnonzero(mask)
            if not len(rows):
                continue
            idmap[3 * active[rows] + slot] = np.arange(nvert, nvert + len(rows))
            nvert += len(rows)
            v, b, n = _edge_vertices(flat, active[rows] + z0 * layer, slot, stride,
                                     [c[rows] for c in coords], acode[rows], dims,
                                     low, high, spacing, origin, normals)
            out_v.append(v)
            out_b.append(b)
            if normals:
                out_n.append(n)
        if z1 < nz:
            carried = idmap[3 * active[len(active) - ntop:, None] + xy]

        # 4. Triangles of the real cells among the active ones of layers z0..z1-1.
        emitting = slice(0, len(active) - ntop)
        real = (x[emitting] < nx - 1) & (y[emitting] < ny - 1) & (zl[emitting] + z0 < nz - 1)
        emit3 = 3 * active[emitting][real]
        ecode = acode[emitting][real]
        counts = NTRI[ecode]
        for j in range(5):
            pick = counts > j
            if not pick.any():
                break
            out_f.append(idmap[emit3[pick][:, None] + tri_key[j][ecode[pick]]])
        report(progress, z1, nz)
        z0 = z1

    if not out_f:
        return _empty(normals)
    vertices = np.empty((nvert, 3))
    band = np.empty(nvert, dtype=np.int8)
    nrm = np.empty((nvert, 3)) if normals else None
    # Vertex blocks were appended in id order; write them into place.
    at = 0
    for i, (v, b) in enumerate(zip(out_v, out_b)):
        vertices[at:at + len(v)] = v
        band[at:at + len(v)] = b
        if normals:
            nrm[at:at + len(v)] = out_n[i]
        at += len(v)
    return vertices, np.concatenate(out_f, dtype=np.int64), nrm, band


def _empty(normals):
    return (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64),
            np.zeros((0, 3)) if normals else None, np.zeros(0, dtype=np.int8))


def _edge_vertices(flat, start, slot, stride, coords, code, dims, low, high,
                   spacing, origin, normals):
    """Eq. 3.1 on crossed edges start -> start + stride along axis `slot`.

    t = (τ − F(Va)) / (F(Vb) − F(Va)), τ the band end the edge crosses: high
    where the outside end lies above the band, low where it lies below.  An
    edge to a NaN node puts its vertex at the midpoint, with the band end
    nearer the inside value.  Returns (vertices, band ends, unit normals).
    """
    fa = flat[start].astype(np.float64)
    fb = flat[start + stride].astype(np.float64)
    a_inside = (code & 1).astype(bool)      # bit 0 is the edge's start corner
    if high == np.inf:
        upper = np.zeros(len(start), dtype=bool)
    elif low == -np.inf:
        upper = np.ones(len(start), dtype=bool)
    else:
        upper = np.where(a_inside, fb, fa) > high
    tau = np.where(upper, high, low) if low > -np.inf and high < np.inf else (
        high if low == -np.inf else low)
    with np.errstate(invalid="ignore"):
        t = (tau - fa) / (fb - fa)
    nan = np.isnan(t)                       # only where an end is NaN (or both τ and F infinite)
    if nan.any():
        inner = np.where(a_inside, fa, fb)
        upper = np.where(nan, (high - inner) < (inner - low), upper)
        t[nan] = 0.5
    x, y, z = coords
    grid = np.empty((len(start), 3))
    grid[:, 0] = x
    grid[:, 1] = y
    grid[:, 2] = z
    grid[:, slot] += t
    vertices = grid * spacing
    vertices += origin
    nrm = None
    if normals:
        g = edge_gradient(flat, start, slot, coords, fa, fb, t, dims, spacing)
        # Outward is up the gradient where the outside lies above the band.
        length = np.sqrt(np.einsum("ij,ij->i", g, g))
        length[length == 0] = 1.0
        length[~upper] *= -1.0
        g /= length[:, None]
        nrm = g
    return vertices, upper.astype(np.int8), nrm
