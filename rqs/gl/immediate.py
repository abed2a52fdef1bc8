"""glBegin/glEnd primitive assembly: OpenGL's ten primitive types as lists.

`assemble(kind, n)` returns (prim, order, edge): the primitive class the
pipeline draws (points, lines or triangles), the vertex indices in drawing
order, and per drawn vertex the edge flag (for triangles: the edge from this
vertex to the next one of its triangle lies on the boundary of the original
polygon, which polygon mode `line` draws).

Triangles keep OpenGL's winding and put the vertex whose colour a flat-shaded
primitive takes (GL 1.x's provoking vertex) last, which is the core profile's
convention.  Incomplete trailing vertices are dropped, as GL does.
"""

import numpy as np

PRIMITIVES = ("points", "lines", "line_strip", "line_loop", "triangles", "triangle_strip",
              "triangle_fan", "quads", "quad_strip", "polygon")


def _tris(rows, edges):
    rows = np.asarray(rows, dtype=np.int64).reshape(-1, 3)
    edges = np.asarray(edges, dtype=np.float32).reshape(-1, 3)
    return "triangles", rows.reshape(-1), edges.reshape(-1)


def assemble(kind, n):
    if kind == "points":
        return "points", np.arange(n), None
    if kind == "lines":
        m = n - n % 2
        return "lines", np.arange(m), None
    if kind == "line_strip":
        if n < 2:
            return "lines", np.zeros(0, np.int64), None
        i = np.arange(n - 1)
        return "lines", np.stack([i, i + 1], 1).reshape(-1), None
    if kind == "line_loop":
        if n < 2:
            return "lines", np.zeros(0, np.int64), None
        i = np.arange(n)
        return "lines", np.stack([i, (i + 1) % n], 1).reshape(-1), None
    if kind == "triangles":
        m = n - n % 3
        return _tris(np.arange(m), np.ones(m))
    if kind == "triangle_strip":
        if n < 3:
            return _tris([], [])
        i = np.arange(n - 2)
        even = i % 2 == 0
        # odd triangles swap their first two vertices to keep the winding
        a = np.where(even, i, i + 1)
        b = np.where(even, i + 1, i)
        return _tris(np.stack([a, b, i + 2], 1), np.ones((n - 2, 3)))
    if kind == "triangle_fan":
        if n < 3:
            return _tris([], [])
        i = np.arange(1, n - 1)
        return _tris(np.stack([np.zeros_like(i), i, i + 1], 1), np.ones((n - 2, 3)))
    if kind == "quads":
        q = np.arange(n - n % 4).reshape(-1, 4)
        if len(q) == 0:
            return _tris([], [])
        a, b, c, d = q.T
        # both triangles end at d, the quad's provoking vertex; b-d is the hidden diagonal
        rows = np.stack([np.stack([a, b, d], 1), np.stack([b, c, d], 1)], 1).reshape(-1, 3)
        edges = np.tile([[1, 0, 1], [1, 1, 0]], (len(q), 1))
        return _tris(rows, edges)
    if kind == "quad_strip":
        m = (n - n % 2) // 2 - 1
        if m < 1:
            return _tris([], [])
        j = np.arange(m)
        a, b, c, d = 2 * j, 2 * j + 1, 2 * j + 3, 2 * j + 2   # the quad's boundary order
        # both triangles end at c (vertex 2j+3), the provoking vertex; a-c is hidden
        rows = np.stack([np.stack([a, b, c], 1), np.stack([d, a, c], 1)], 1).reshape(-1, 3)
        edges = np.tile([[1, 1, 0], [1, 0, 1]], (m, 1))
        return _tris(rows, edges)
    if kind == "polygon":
        if n < 3:
            return _tris([], [])
        i = np.arange(1, n - 1)
        # (v_i, v_i+1, v_0): a flat polygon takes the colour of its first vertex
        rows = np.stack([i, i + 1, np.zeros_like(i)], 1)
        edges = np.stack([np.ones(len(i)), (i + 1 == n - 1).astype(float), (i == 1).astype(float)], 1)
        return _tris(rows, edges)
    raise ValueError(kind)


class Batch:
    """Vertices collected between glBegin and glEnd."""

    def __init__(self, kind):
        self.kind = kind
        self.positions = []
        self.colors = []
        self.normals = []

    def add(self, position, color, normal):
        self.positions.append(position)
        self.colors.append(color)
        self.normals.append(normal)

    def arrays(self):
        """(prim, pos (k,4), color (k,4), normal (k,3), edge (k,) | None) in drawing order."""
        n = len(self.positions)
        prim, order, edge = assemble(self.kind, n)
        pos = np.asarray(self.positions, dtype=np.float64).reshape(-1, 4)[order]
        col = np.asarray(self.colors, dtype=np.float64).reshape(-1, 4)[order]
        nrm = np.asarray(self.normals, dtype=np.float64).reshape(-1, 3)[order]
        return prim, pos, col, nrm, edge
