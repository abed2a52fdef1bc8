"""Vertex normals from a volume's grey-level gradient (issue 12: every mesh can be lit).

The gradient at a node is the central difference (one-sided on the grid's
border), as march takes it (rqs.algorithms._mc_kernel); at any other point it
is the trilinear interpolation of the eight surrounding nodes' gradients.  A
vertex interpolated to the band's high end has the outside above it, so its
outward normal runs up the gradient; at the low end, down it.  Where the
gradient vanishes the mesh's own area-weighted face normal is used.
"""

import numpy as np


def index_coordinates(points, spacing, origin):
    """World points (K, 3) as fractional node indices x, y, z (0 on a one-node axis)."""
    return np.divide(points - origin, spacing, out=np.zeros_like(points), where=spacing > 0)


def node_gradients(data, nodes, spacing):
    """Central-difference gradients (K, 3) at integer nodes (K, 3) given as x, y, z indices."""
    nz, ny, nx = data.shape
    sizes = (nx, ny, nz)
    grad = np.zeros((len(nodes), 3))
    for axis in range(3):
        n, h = sizes[axis], spacing[axis]
        if n < 2 or h == 0:
            continue
        up, down = nodes.copy(), nodes.copy()
        up[:, axis] = np.minimum(nodes[:, axis] + 1, n - 1)
        down[:, axis] = np.maximum(nodes[:, axis] - 1, 0)
        diff = (data[up[:, 2], up[:, 1], up[:, 0]].astype(np.float64)
                - data[down[:, 2], down[:, 1], down[:, 0]])
        grad[:, axis] = diff / ((up[:, axis] - down[:, axis]) * h)
    return grad


def gradient_at(data, points, spacing):
    """Trilinearly interpolated node gradients at points (K, 3) in index coordinates x, y, z.

    The compiled kernel runs where it is built, else numpy (the same bits).
    """
    from rqs.algorithms.native.normals import gradient_at as compiled

    found = compiled(data, points, spacing)
    return _gradient_at_numpy(data, points, spacing) if found is None else found


def _gradient_at_numpy(data, points, spacing):
    """gradient_at in numpy: the reference the compiled kernel is held to."""
    nz, ny, nx = data.shape
    top = np.array([nx - 1, ny - 1, nz - 1])
    p = np.clip(points, 0, top)
    base = np.minimum(np.floor(p).astype(np.int64), np.maximum(top - 1, 0))
    frac = p - base
    out = np.zeros((len(p), 3))
    for corner in np.ndindex(2, 2, 2):
        c = np.array(corner)
        node = np.minimum(base + c, top)
        weight = np.prod(np.where(c == 1, frac, 1.0 - frac), axis=1)
        out += weight[:, None] * node_gradients(data, node, spacing)
    return out


def outward_normals(data, points, spacing, band, fallback):
    """Unit outward normals at points (index coordinates) of a surface of the band.

    band: (K,) int8, 1 where the vertex lies at the band's high end; fallback:
    (K, 3) normals for vertices where the gradient is zero or not finite, or a
    callable returning them (called only when some vertex needs them: the
    mesh's area-weighted normals cost more than the rest).
    """
    g = gradient_at(data, points, spacing)
    g[np.asarray(band) == 0] *= -1.0
    length = np.linalg.norm(g, axis=1)
    bad = ~(np.isfinite(length) & (length > 0))
    if not bad.any():
        return g / length[:, None]
    if callable(fallback):
        fallback = fallback()
    g[bad] = fallback[bad]
    length[bad] = np.linalg.norm(fallback[bad], axis=1)
    length[length == 0] = 1.0
    return g / length[:, None]
