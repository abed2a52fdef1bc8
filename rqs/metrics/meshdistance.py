"""Exact unsigned distance from points to a triangle mesh.

pdp against a volume reference measures the distance from each sample to the
reference volume's isosurface mesh (design note 12).  The distance to one
triangle is the distance to its closest point, found by the Voronoi-region
tests of the triangle's vertices, edges and face (Ericson, *Real-Time
Collision Detection*, Sec. 5.1.5), evaluated for many point–triangle pairs at
once.

Candidates come from a KD-tree over the triangles' centroids (scipy cKDTree).
A triangle whose centroid is at distance d from a point, with rᵢ its largest
centroid-to-vertex radius, is at least d − rᵢ away.  For each point the K
nearest centroids give an exact upper bound u on the distance; while the
farthest centroid fetched so far is nearer than u + r_max (r_max the largest
rᵢ) some unfetched triangle might be closer, so 4× more neighbours are fetched
and those with d − rᵢ < u are checked exactly.  The answer is exact.
"""

import numpy as np

from rqs.errors import InputError

K_NEAREST = 8  # first candidates per point: 8 beats 16 by ~25% here (exact either way)
CHUNK = 1 << 15
PAIRS_PER_BATCH = 1 << 21  # point–neighbour pairs fetched at once in the refinement


def _dot(u, v):
    return u[:, 0] * v[:, 0] + u[:, 1] * v[:, 1] + u[:, 2] * v[:, 2]


def closest_parameters(ap, ab, ac):
    """Barycentric (v, w) of the closest point a + v·ab + w·ac to p = a + ap.

    Ericson's Voronoi-region tests, in his order (vertex a, vertex b, edge ab,
    vertex c, edge ac, edge bc, face); the first region that holds wins.
    """
    d1 = _dot(ab, ap)
    d2 = _dot(ac, ap)
    ab_ac = _dot(ab, ac)
    d3 = d1 - _dot(ab, ab)  # ab · (p − b)
    d4 = d2 - ab_ac         # ac · (p − b)
    d5 = d1 - ab_ac         # ab · (p − c)
    d6 = d2 - _dot(ac, ac)  # ac · (p − c)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = 1.0 / (va + vb + vc)
        v = vb * denom  # the face region unless a test below claims the point
        w = vc * denom
        # Regions from the lowest priority up, so the earlier tests win.
        m = (va <= 0) & (d4 >= d3) & (d5 >= d6)                     # edge bc
        if m.any():
            t = (d4[m] - d3[m]) / ((d4[m] - d3[m]) + (d5[m] - d6[m]))
            v[m], w[m] = 1.0 - t, t
        m = (vb <= 0) & (d2 >= 0) & (d6 <= 0)                      # edge ac
        if m.any():
            v[m], w[m] = 0.0, d2[m] / (d2[m] - d6[m])
        m = (d6 >= 0) & (d5 <= d6)                                 # vertex c
        v[m], w[m] = 0.0, 1.0
        m = (vc <= 0) & (d1 >= 0) & (d3 <= 0)                      # edge ab
        if m.any():
            v[m], w[m] = d1[m] / (d1[m] - d3[m]), 0.0
        m = (d3 >= 0) & (d4 <= d3)                                 # vertex b
        v[m], w[m] = 1.0, 0.0
        m = (d1 <= 0) & (d2 <= 0)                                  # vertex a
        v[m], w[m] = 0.0, 0.0
    return v, w


def point_triangle_distance(p, a, b, c):
    """|p − closest point| for each row."""
    ab, ac = b - a, c - a
    ap = p - a
    v, w = closest_parameters(ap, ab, ac)
    return np.linalg.norm(ap - ab * v[:, None] - ac * w[:, None], axis=1)


class MeshDistance:
    """Distance queries against a fixed mesh (vertices (N, 3), triangles (T, 3))."""

    def __init__(self, vertices, triangles):
        from scipy.spatial import cKDTree

        vertices = np.asarray(vertices, dtype=np.float64)
        triangles = np.asarray(triangles, dtype=np.int64)
        a, b, c = (vertices[triangles[:, i]] for i in range(3))
        area2 = np.linalg.norm(np.cross(b - a, c - a), axis=1)
        keep = area2 > 0  # a degenerate triangle lies on its neighbours' edges
        if not keep.any():
            keep = np.ones(len(triangles), dtype=bool)
        self.a, self.b, self.c = a[keep], b[keep], c[keep]
        self.ab, self.ac = self.b - self.a, self.c - self.a
        if len(self.a) == 0:
            raise InputError("a mesh with no triangles has no distance")
        centroids = (self.a + self.b + self.c) / 3.0
        radii = np.sqrt(np.max([np.sum((v - centroids) ** 2, axis=1)
                                for v in (self.a, self.b, self.c)], axis=0))
        self.radii = radii
        self.r_max = float(radii.max())
        self.centroids = centroids
        self.tree = cKDTree(centroids)
        self.k = min(K_NEAREST, len(centroids))

    def _exact(self, p, index):
        """Distances from p (n, 3) to the triangles index (n,)."""
        a = self.a[index]
        ab, ac = self.ab[index], self.ac[index]
        ap = p - a
        v, w = closest_parameters(ap, ab, ac)
        return np.linalg.norm(ap - ab * v[:, None] - ac * w[:, None], axis=1)

    def distance(self, points):
        points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out = np.empty(len(points))
        for start in range(0, len(points), CHUNK):
            out[start:start + CHUNK] = self._distance_chunk(points[start:start + CHUNK])
        return out

    def _distance_chunk(self, p):
        n = len(p)
        k = self.k
        centroid_dist, index = self.tree.query(p, k=k, workers=-1)  # per point: same on any cores
        centroid_dist = centroid_dist.reshape(n, -1)
        index = index.reshape(n, -1)
        exact = self._exact(np.repeat(p, k, axis=0), index.ravel()).reshape(n, k)
        best = exact.min(axis=1)
        # Points whose bound is not yet proved: a triangle beyond the k-th centroid could
        # still be closer.  Ask for 4× more neighbours until none can be.
        unsure = np.nonzero(centroid_dist[:, -1] < best + self.r_max)[0]
        total = len(self.a)
        while len(unsure) and k < total:
            k_next = min(4 * k, total)
            still = []
            rows_per_batch = max(1, PAIRS_PER_BATCH // k_next)  # bounded memory
            for start in range(0, len(unsure), rows_per_batch):
                batch = unsure[start:start + rows_per_batch]
                dist, idx = self.tree.query(p[batch], k=k_next, workers=-1)
                dist, idx = dist[:, k:], idx[:, k:]  # the first k were done already
                # Only a triangle with |p − centroid| − radius < best can beat the bound.
                rows, cols = np.nonzero(dist - self.radii[idx] < best[batch][:, None])
                if len(rows):
                    d = self._exact(p[batch[rows]], idx[rows, cols])
                    refined = np.full(len(batch), np.inf)
                    np.minimum.at(refined, rows, d)
                    best[batch] = np.minimum(best[batch], refined)
                still.append(batch[dist[:, -1] < best[batch] + self.r_max])
            k = k_next
            unsure = np.concatenate(still)
        return best
