"""Exact point-to-mesh distance (pdp against a volume reference)."""

import numpy as np
from scipy.optimize import minimize

from rqs.metrics.meshdistance import MeshDistance, point_triangle_distance


def brute_triangle_distance(p, a, b, c):
    """Independent: minimise |p − (a + s(b − a) + t(c − a))| over the triangle s, t ≥ 0, s + t ≤ 1."""
    def f(x):
        q = a + x[0] * (b - a) + x[1] * (c - a)
        return np.sum((p - q) ** 2)

    cons = [{"type": "ineq", "fun": lambda x: x[0]}, {"type": "ineq", "fun": lambda x: x[1]},
            {"type": "ineq", "fun": lambda x: 1 - x[0] - x[1]}]
    best = min((minimize(f, x0, constraints=cons, method="SLSQP", options={"ftol": 1e-15})
                for x0 in ([1 / 3, 1 / 3], [0.05, 0.05], [0.9, 0.05], [0.05, 0.9])),
               key=lambda r: r.fun)
    return np.sqrt(best.fun)


def test_point_triangle_distance_every_region():
    rng = np.random.default_rng(0)
    for _ in range(60):
        a, b, c = rng.normal(size=(3, 3))
        p = rng.normal(size=3) * 2
        d = point_triangle_distance(p[None], a[None], b[None], c[None])[0]
        assert abs(d - brute_triangle_distance(p, a, b, c)) < 1e-6


def test_mesh_distance_equals_all_pairs_minimum():
    rng = np.random.default_rng(1)
    verts = rng.uniform(-1, 1, (300, 3))
    tris = rng.integers(0, 300, (400, 3))
    tris = tris[(tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])]
    md = MeshDistance(verts, tris)
    points = np.concatenate([rng.uniform(-1.2, 1.2, (150, 3)), rng.uniform(-5, 5, (50, 3))])
    a, b, c = (verts[tris[:, i]] for i in range(3))
    expected = np.array([point_triangle_distance(np.tile(p, (len(tris), 1)), a, b, c).min()
                         for p in points])
    np.testing.assert_allclose(md.distance(points), expected, rtol=0, atol=1e-14)
