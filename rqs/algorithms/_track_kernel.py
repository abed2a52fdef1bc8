"""The numpy kernel of surface tracking (Sec. 3.2): boundary faces and their connection.

Voxels are the node-centred boxes of Sec. 2.2.1: voxel (x, y, z) is the box of
one spacing around node (x, y, z).  Its six faces are named by their outward
normal, X, X̄, Y, Ȳ, Z, Z̄ (Fig. 3.4); here direction d = 0..5 stands for
+x, −x, +y, −y, +z, −z.  A boundary face is a face of a 1-voxel whose
neighbour across it is a 0-voxel or lies outside the grid (Fig. 3.3).

Tracking.  Crossing one edge of a boundary face f (face of 1-voxel v with
outward normal n), in the in-plane direction t pointing away from f, the
surface continues on exactly one face (Shu and Krueger's tracking functions
T_a step from face to face this way):

    u = v + t (beside v), w = u + n (diagonally across the edge)
    u a 0-voxel                 -> face t of v      (the surface turns round v)
    u and w 1-voxels            -> face −t of w     (it turns into the corner)
    u a 1-voxel, w a 0-voxel    -> face n of u      (it goes straight on)

Testing u first joins 1-voxels only through faces, the same choice marching
cubes makes on an ambiguous face (rqs.algorithms.mc_tables).  The relation is
symmetric, so the boundary faces split into closed surfaces; the kernel finds
all neighbours at once with sorted-key look-ups and takes the connected
component of the seed face (scipy.sparse.csgraph), which is the set of faces
T_Y and T_Z would reach from it.
"""

import numpy as np

from rqs.algorithms._mc_kernel import band_thresholds, classify
from rqs.errors import InputError

# Unit step of each direction d, in (x, y, z).
STEP = np.array([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)])
OPPOSITE = np.array([1, 0, 3, 2, 5, 4])
# For a face of direction d: the four in-plane directions t (one per edge).
IN_PLANE = np.array([[2, 3, 4, 5], [2, 3, 4, 5], [0, 1, 4, 5],
                     [0, 1, 4, 5], [0, 1, 2, 3], [0, 1, 2, 3]])
# Corners of the face of direction d, as offsets of the voxel's lower corner
# (0 or 1 along each axis), counter-clockwise seen from outside.
FACE_CORNERS = np.array([
    [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)],   # +x: y then z
    [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)],   # −x
    [(0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)],   # +y: z then x
    [(0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)],   # −y
    [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],   # +z: x then y
    [(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)],   # −z
])

SLAB_VOXELS = 1 << 21


def inside_padded(data, low, high):
    """1-voxels as uint8, padded by one 0-voxel layer on every side; None for an empty band."""
    if data.dtype == bool:
        data = data.view(np.uint8)
    thresholds = band_thresholds(data.dtype, low, high)
    if thresholds is None:
        return None
    nz, ny, nx = data.shape
    padded = np.zeros((nz + 2, ny + 2, nx + 2), dtype=bool)
    step = max(1, SLAB_VOXELS // (ny * nx))
    scratch = np.empty((step, ny, nx), dtype=bool)
    for z0 in range(0, nz, step):
        z1 = min(nz, z0 + step)
        classify(data[z0:z1], thresholds, padded[z0 + 1:z1 + 1, 1:-1, 1:-1], scratch[: z1 - z0])
    return padded.view(np.uint8)


def _set_bits(words, row_length):
    """Flat indices (row · row_length + bit) of the set bits of rows of 64-bit words."""
    as_bytes = words.reshape(-1).view(np.uint8)
    nonzero = np.flatnonzero(as_bytes)
    bits = np.flatnonzero(np.unpackbits(as_bytes[nonzero], bitorder="little"))
    row, byte = np.divmod(nonzero[bits >> 3], words.shape[-1] * 8)
    return row * row_length + byte * 8 + (bits & 7)


def boundary_faces(padded):
    """Sorted face keys 6·(padded voxel index) + d of every boundary face.

    Neighbouring voxels are compared 64 at a time on rows packed into bits;
    the padding is all 0-voxels, so no pair reaches past a row's end.
    """
    pz, py, px = padded.shape
    nwords = px // 64 + 1
    packed = np.zeros((pz, py, nwords * 8), dtype=np.uint8)
    packed[:, :, : (px + 7) // 8] = np.packbits(padded, axis=-1, bitorder="little")
    words = packed.view(np.uint64)
    flat = padded.reshape(-1)
    keys = []
    for axis, stride in enumerate((1, px, py * px)):
        # Bit p of `differ` is set where voxel p and voxel p + stride differ.
        if axis == 0:
            nxt = words >> np.uint64(1)
            nxt[..., :-1] |= words[..., 1:] << np.uint64(63)
            p = _set_bits(words ^ nxt, px)
        elif axis == 1:
            p = _set_bits(words[:, 1:] ^ words[:, :-1], px)
            p += (p // ((py - 1) * px)) * px      # rows of py - 1 back to rows of py
        else:
            p = _set_bits(words[1:] ^ words[:-1], px)
        # The face is +axis of p if p is the 1-voxel, else −axis of p + stride.
        plus = flat[p].astype(bool)
        keys.append(np.where(plus, 6 * p + 2 * axis, 6 * (p + stride) + 2 * axis + 1))
    del packed, words
    keys = np.concatenate(keys)
    if 6 * padded.size < 2**31:                 # int32 keys: half the memory, faster look-ups
        keys = keys.astype(np.int32)
    keys.sort()
    return keys


def face_neighbours(keys, padded):
    """(F, 4) index of the face across each edge of every face (rules in the module notes)."""
    shape = padded.shape
    offset = (STEP @ np.array([1, shape[2], shape[1] * shape[2]])).astype(keys.dtype)
    flat = padded.reshape(-1)
    voxel, d = np.divmod(keys, keys.dtype.type(6))
    in_plane = IN_PLANE.astype(keys.dtype)
    opposite = OPPOSITE.astype(keys.dtype)
    out = np.empty((len(keys), 4), dtype=np.int64 if keys.dtype == np.int64 else np.int32)
    for k in range(4):
        t = in_plane[d, k]
        u = voxel + offset[t]
        w = u + offset[d]
        u_in = flat[u].astype(bool)
        w_in = flat[w].astype(bool)
        target = np.where(~u_in, 6 * voxel + t,
                          np.where(w_in, 6 * w + opposite[t], 6 * u + d))
        out[:, k] = np.searchsorted(keys, target)
    return out


def surface_component(keys, neighbours, seed):
    """Boolean mask of the faces connected to face `seed` through shared edges.

    The neighbour relation is symmetric, so a directed breadth-first search
    from the seed (scipy.sparse.csgraph) reaches exactly its component,
    without transposing the graph.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import breadth_first_order

    n = len(keys)
    index = np.int32 if n < 2**31 else np.int64
    graph = csr_matrix((np.ones(4 * n, dtype=np.int8), neighbours.reshape(-1).astype(index),
                        np.arange(0, 4 * n + 1, 4, dtype=index)), shape=(n, n))
    reached = breadth_first_order(graph, seed, directed=True, return_predecessors=False)
    mask = np.zeros(n, dtype=bool)
    mask[reached] = True
    return mask


def seed_face(keys, padded, seed_voxel=None):
    """Index in `keys` of the seed face.

    Default: the Z̄ (−z) face of the first 1-voxel in scan order (x fastest,
    then y, then z); that voxel's lower neighbour is never a 1-voxel, so the
    face always exists, and it is of the X/Z class Sec. 3.2.2 starts from.
    With seed_voxel (x, y, z) (node indices) the seed is that voxel's first
    boundary face in the order Z̄, Z, X̄, X, Ȳ, Y; a 1-voxel with no
    boundary face is followed down (−z) to the last 1-voxel, whose Z̄ face
    is taken.  Raises InputError for a seed outside the grid or the band.
    """
    shape = padded.shape
    if seed_voxel is None:
        return int(np.flatnonzero(keys % 6 == 5)[0])
    x, y, z = (int(c) for c in seed_voxel)
    nx, ny, nz = shape[2] - 2, shape[1] - 2, shape[0] - 2
    if not (0 <= x < nx and 0 <= y < ny and 0 <= z < nz):
        raise InputError(f"seed voxel {{{x} {y} {z}}} is outside the grid "
                         f"(0..{nx - 1}, 0..{ny - 1}, 0..{nz - 1})")
    p = ((z + 1) * shape[1] + (y + 1)) * shape[2] + (x + 1)
    flat = padded.reshape(-1)
    if not flat[p]:
        raise InputError(f"seed voxel {{{x} {y} {z}}} is not inside the band")
    for d in (5, 4, 1, 0, 3, 2):
        i = np.searchsorted(keys, 6 * p + d)
        if i < len(keys) and keys[i] == 6 * p + d:
            return int(i)
    layer = shape[1] * shape[2]
    while flat[p - layer]:
        p -= layer
    return int(np.searchsorted(keys, 6 * p + 5))


def face_quads(keys, padded_shape):
    """Quads of the faces: corner-lattice vertex indices (shared) and corner coordinates.

    Corner (i, j, k) of the lattice is the voxel corner at node (i, j, k) − ½.
    Returns (faces (F, 4) into the unique corners, corners (N, 3) as lattice
    indices in x, y, z).
    """
    _, py, px = padded_shape
    cx, cy = px - 1, py - 1                                  # lattice sizes nx + 1, ny + 1
    voxel, d = np.divmod(keys, 6)
    zi, rem = np.divmod(voxel, py * px)
    yi, xi = np.divmod(rem, px)
    # Lattice index of the voxel's lower corner (padded index − 1 on each axis) ...
    lower = ((zi - 1) * cy + (yi - 1)) * cx + (xi - 1)
    # ... plus each face corner's offset from it.
    offset = FACE_CORNERS @ np.array([1, cx, cx * cy])       # (6, 4)
    lattice = lower[:, None] + offset[d]
    # Shared corners: sort the corner keys (nearly sorted already: faces come in
    # voxel order) and number the distinct ones.
    lattice = lattice.reshape(-1)
    order = np.argsort(lattice, kind="stable")
    ordered = lattice[order]
    first = np.empty(len(ordered), dtype=bool)
    first[:1] = True
    np.not_equal(ordered[1:], ordered[:-1], out=first[1:])
    unique = ordered[first]
    faces = np.empty(len(lattice), dtype=np.int64)
    faces[order] = np.cumsum(first) - 1
    return faces.reshape(-1, 4), lattice_coordinates(unique, padded_shape)


def lattice_coordinates(lattice, padded_shape):
    """(N, 3) x, y, z of corner-lattice indices (the corners face_quads returns)."""
    _, py, px = padded_shape
    cx, cy = px - 1, py - 1
    z, rem = np.divmod(lattice, cy * cx)
    y, x = np.divmod(rem, cx)
    return np.stack([x, y, z], axis=1)


def wall_faces(keys, padded_shape):
    """Faces whose 0-voxel lies outside the grid: they lie on the voxel box's sides."""
    pz, py, px = padded_shape
    voxel, d = np.divmod(keys, 6)
    zi, rem = np.divmod(voxel, py * px)
    yi, xi = np.divmod(rem, px)
    outer = np.stack([xi, yi, zi], axis=1) + STEP[d]
    return np.any((outer == 0) | (outer == np.array([px, py, pz]) - 1), axis=1)


def face_areas(spacing):
    """Area of a face of each direction d (the six products the kernels add up)."""
    dx, dy, dz = (float(h) for h in spacing)
    return (dy * dz, dy * dz, dx * dz, dx * dz, dx * dy, dx * dy)


def largest_piece(keys, neighbours, uncounted, spacing):
    """Mask of the piece with the largest area, not counting `uncounted` faces.

    The neighbour relation is symmetric and connected_components numbers the
    pieces from face 0 up, so the first maximum is the piece whose first face
    comes first in scan order.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    n = len(keys)
    graph = csr_matrix((np.ones(4 * n, dtype=np.int8), neighbours.reshape(-1),
                        np.arange(0, 4 * n + 1, 4)), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    face_area = np.array(face_areas(spacing))[keys % 6]
    area = np.bincount(labels, weights=np.where(uncounted, 0.0, face_area))
    return labels == int(np.argmax(area))


def band_constant(low, high):
    """The band end of every vertex of a one-sided band (0 low, 1 high), else None.

    Every 0-voxel lies beyond the finite end (NaN and the grid's edge take the
    nearer end, which is that one too).
    """
    if low == -np.inf or high == np.inf:
        return 1 if low == -np.inf and high < np.inf else 0
    return None


def vertex_band(data, keys, faces, padded_shape, nvertices, low, high):
    """Band end each vertex lies at: that of the 0-voxel across one of its faces.

    1 where that voxel's value is above the band, 0 below; across the grid's
    edge or to a NaN voxel, the end nearer the 1-voxel's value.  A vertex of
    several faces takes the last one's.
    """
    constant = band_constant(low, high)
    if constant is not None:
        return np.full(nvertices, constant, dtype=np.int8)
    _, py, px = padded_shape
    voxel, d = np.divmod(keys, 6)
    zi, rem = np.divmod(voxel, py * px)
    yi, xi = np.divmod(rem, px)
    inner = np.stack([xi - 1, yi - 1, zi - 1], axis=1)
    outer = inner + STEP[d]
    nz, ny, nx = data.shape
    in_grid = np.all((outer >= 0) & (outer < np.array([nx, ny, nz])), axis=1)
    clamp = np.clip(outer, 0, np.array([nx, ny, nz]) - 1)
    value = data[clamp[:, 2], clamp[:, 1], clamp[:, 0]].astype(np.float64)
    mine = data[inner[:, 2], inner[:, 1], inner[:, 0]].astype(np.float64)
    known = in_grid & ~np.isnan(value)
    face_band = np.where(known, value > high, (high - mine) < (mine - low)).astype(np.int8)
    band = np.zeros(nvertices, dtype=np.int8)
    band[faces.reshape(-1)] = np.repeat(face_band, 4)
    return band


def _length(v):
    """Row lengths of v (K, 3), summed in the order the compiled kernel sums them."""
    return np.sqrt((v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1]) + v[:, 2] * v[:, 2])


def vertex_normals(data, keys, faces, lattice, spacing):
    """Unit grey-level gradients at the vertices, each turned to agree with its faces' normals.

    A vertex's faces' outward normals are summed; where the gradient is zero
    (flat grey levels, or not finite) that sum is the normal.
    """
    grad = corner_gradient(data, lattice, spacing)
    corner_dirs = np.repeat(STEP[keys % 6].astype(np.float64), 4, axis=0)
    flat_faces = faces.reshape(-1)
    outward = np.stack([np.bincount(flat_faces, weights=corner_dirs[:, a], minlength=len(grad))
                        for a in range(3)], axis=1)
    dot = (grad[:, 0] * outward[:, 0] + grad[:, 1] * outward[:, 1]) + grad[:, 2] * outward[:, 2]
    grad[dot < 0] *= -1.0
    flat = _length(grad) == 0
    grad[flat] = outward[flat]
    length = _length(grad)
    length[length == 0] = 1.0
    return grad / length[:, None]


def vertex_arrays(data, keys, faces, lattice, padded_shape, spacing, origin, low, high):
    """(vertices (N, 3) in world units, normals (N, 3), band (N,) int8) of track's quads.

    lattice: the corners face_quads returns; spacing (dx, dy, dz) and origin
    as for track_array.
    """
    spacing = np.asarray(spacing, dtype=np.float64)
    vertices = np.asarray(origin, dtype=np.float64) + (lattice - 0.5) * spacing
    band = vertex_band(data, keys, faces, padded_shape, len(vertices), low, high)
    return vertices, vertex_normals(data, keys, faces, lattice, spacing), band


def corner_gradient(data, lattice, spacing):
    """Grey-level gradient at voxel corners: the gradient of the trilinear cell they centre.

    Corner (i, j, k) is the centre of the cell with nodes i-1..i, j-1..j,
    k-1..k (clamped into the grid at the border); the gradient there is the
    mean of the four differences along each axis over the spacing.
    """
    nz, ny, nx = data.shape
    sizes = np.array([nx, ny, nz])
    lo = np.clip(lattice - 1, 0, np.maximum(sizes - 2, 0))
    hi = np.minimum(lo + 1, sizes - 1)       # == lo on a one-node axis: no difference
    x = (lo[:, 0], hi[:, 0])
    y = (lo[:, 1], hi[:, 1])
    z = (lo[:, 2], hi[:, 2])
    f = {(a, b, c): data[z[c], y[b], x[a]].astype(np.float64)
         for a in (0, 1) for b in (0, 1) for c in (0, 1)}
    pairs = [(a, b) for a in (0, 1) for b in (0, 1)]
    with np.errstate(invalid="ignore", divide="ignore"):
        gx = sum(f[1, a, b] - f[0, a, b] for a, b in pairs) / (4 * spacing[0])
        gy = sum(f[a, 1, b] - f[a, 0, b] for a, b in pairs) / (4 * spacing[1])
        gz = sum(f[a, b, 1] - f[a, b, 0] for a, b in pairs) / (4 * spacing[2])
    g = np.stack([gx, gy, gz], axis=1)
    g[~np.isfinite(g)] = 0.0
    return g
