"""The vectorised spline evaluation (issue 15) against a per-patch reference.

SplineSurface.evaluate (random patch, u, v) and evaluate_grid (every patch on a
tensor grid) contract the 4×4 control points of many patches at once.  The
reference here is Eq. 3.9 written out patch by patch,
I(u, v) = [u³ u² u 1]·Ψ · G · Φᵀ·[v³ v² v 1]ᵀ for each coordinate, with the
derivative rows [3u² 2u 1 0] for ∂I/∂u and ∂I/∂v; the metrics' quadrature,
extent and sampler must give the same numbers to rounding as the plain
`evaluate` path they used before.
"""

import numpy as np
import pytest

from rqs.metrics.coverage import surface_extent
from rqs.metrics.preservation import surface_area
from rqs.metrics.sampling import ParametricSampler, make_rng, patch_grid
from rqs.objects.surface import SplineSurface

TOL = 1e-12


def random_spline(count, seed):
    rng = np.random.default_rng(seed)
    # Patches of a lofted surface share control points; random ones are the harder case.
    return SplineSurface(rng.normal(scale=2.0, size=(count, 4, 4, 3)))


def reference_evaluate(spline, patch, u, v):
    """Eq. 3.9 one sample at a time: point, ∂I/∂u, ∂I/∂v."""
    out = np.empty((3, len(patch), 3))
    for i, (p, s, t) in enumerate(zip(patch, u, v)):
        rows_u = np.array([[s**3, s**2, s, 1.0], [3 * s**2, 2 * s, 1.0, 0.0]]) @ spline.basis_u
        rows_v = np.array([[t**3, t**2, t, 1.0], [3 * t**2, 2 * t, 1.0, 0.0]]) @ spline.basis_v
        for c in range(3):
            g = spline.patches[p, :, :, c]  # m along u, n along v
            out[0, i, c] = rows_u[0] @ g @ rows_v[0]
            out[1, i, c] = rows_u[1] @ g @ rows_v[0]
            out[2, i, c] = rows_u[0] @ g @ rows_v[1]
    return out


class EvaluateOnly:
    """The same surface seen through `evaluate` alone (the duck-typed parametric protocol)."""

    def __init__(self, spline):
        self.npatches = spline.npatches
        self.evaluate = spline.evaluate


def test_evaluate_matches_the_per_patch_formula():
    spline = random_spline(500, 1)
    rng = np.random.default_rng(2)
    n = 2000
    patch = rng.integers(0, spline.npatches, n)
    u, v = rng.random(n), rng.random(n)
    u[:4], v[:4] = [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]  # the corners too
    got = spline.evaluate(patch, u, v)
    want = reference_evaluate(spline, patch, u, v)
    for g, w in zip(got, want):
        assert g.shape == (n, 3)
        np.testing.assert_allclose(g, w, rtol=0, atol=TOL)


def test_evaluate_grid_matches_the_per_patch_formula():
    spline = random_spline(40, 3)
    u, v = np.linspace(0.0, 1.0, 7), np.random.default_rng(4).random(5)
    first, last = 13, 29
    got = spline.evaluate_grid(first, last, u, v)
    uu, vv = (a.ravel() for a in np.meshgrid(u, v, indexing="ij"))
    for k, patch in enumerate(range(first, last)):
        want = reference_evaluate(spline, np.full(uu.size, patch), uu, vv)
        for g, w in zip(got, want):
            assert g.shape == (last - first, u.size * v.size, 3)
            np.testing.assert_allclose(g[k], w, rtol=0, atol=TOL)


def test_patch_grid_falls_back_to_evaluate():
    spline = random_spline(30, 5)
    t = np.linspace(0.0, 1.0, 4)
    fast = patch_grid(spline, 3, 20, t, t[::-1])
    slow = patch_grid(EvaluateOnly(spline), 3, 20, t, t[::-1])
    for f, s in zip(fast, slow):
        np.testing.assert_allclose(f, s, rtol=0, atol=TOL)


def test_area_and_extent_equal_the_evaluate_path():
    spline = random_spline(700, 6)  # several quadrature batches, the last one partial
    plain = EvaluateOnly(spline)
    assert surface_area(spline) == pytest.approx(surface_area(plain), rel=TOL, abs=0)
    for f, s in zip(surface_extent(spline), surface_extent(plain)):
        np.testing.assert_allclose(f, s, rtol=0, atol=TOL)


def test_sampler_points_and_weights_match_the_reference():
    spline = random_spline(200, 7)
    points, weights = ParametricSampler(spline).sample(make_rng(11), 1000)
    # The sampler's own draws, replayed: patch, then u, then v.
    rng = make_rng(11)
    patch = rng.integers(0, spline.npatches, 1000)
    u, v = rng.random(1000), rng.random(1000)
    want, du, dv = reference_evaluate(spline, patch, u, v)
    np.testing.assert_allclose(points, want, rtol=0, atol=TOL)
    np.testing.assert_allclose(weights, np.linalg.norm(np.cross(du, dv), axis=1),
                               rtol=0, atol=TOL)
