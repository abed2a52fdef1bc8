"""Monte Carlo statistics, sampling and exact-answer pdp/ivp (Appendix B, Eq. 4.1, 4.6, 4.7)."""

import math

import numpy as np
import pytest
from scipy import integrate, stats

from rqs.errors import InputError
from rqs.metrics import ivp, montecarlo, pdp, sampling
from rqs.objects.functions import Sphere
from rqs.objects.surface import MeshSurface, SplineSurface

BOX = ((-3.0, -3.0, -3.0), (3.0, 3.0, 3.0))


def square_mesh(w, z0, n=4):
    """The square [−w, w]² at height z0, as an n×n grid of triangle pairs."""
    t = np.linspace(-w, w, n + 1)
    x, y = np.meshgrid(t, t, indexing="xy")
    verts = np.stack([x.ravel(), y.ravel(), np.full(x.size, z0)], axis=1)
    faces = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            faces += [[a, a + 1, a + n + 2], [a, a + n + 2, a + n + 1]]
    return MeshSurface(verts, np.array(faces), low=-100.0, high=0.25)


def test_moments_match_numpy_and_merge_exactly():
    rng = np.random.default_rng(3)
    h = rng.normal(5.0, 2.0, 10_001)
    acc = montecarlo.WeightedMoments()
    for part in np.array_split(h, 7):
        acc.add(part)
    assert acc.n == h.size
    assert acc.estimate() == pytest.approx(h.mean(), rel=1e-13)
    assert acc.std() == pytest.approx(h.std(ddof=1), rel=1e-12)
    t = stats.t.ppf(0.975, h.size - 1)
    assert acc.half_width() == pytest.approx(t * h.std(ddof=1) / math.sqrt(h.size), rel=1e-12)
    a, b = montecarlo.WeightedMoments(), montecarlo.WeightedMoments()
    a.add(h[:3000])
    b.add(h[3000:])
    a.merge(b)
    assert a.estimate() == pytest.approx(acc.estimate(), rel=1e-14)
    assert a.std() == pytest.approx(acc.std(), rel=1e-12)


def test_weighted_ratio_estimator_matches_delta_method():
    rng = np.random.default_rng(4)
    w = rng.uniform(0.5, 2.0, 50_000)
    h = rng.normal(1.0, 0.3, 50_000)
    acc = montecarlo.WeightedMoments()
    acc.add(h, w)
    m = np.sum(w * h) / np.sum(w)
    s = np.std(w * (h - m), ddof=1) / np.mean(w)
    assert acc.estimate() == pytest.approx(m, rel=1e-13)
    assert acc.std() == pytest.approx(s, rel=1e-9)


def test_mesh_samples_are_uniform_by_area():
    # Two triangles, areas 1 and 3: three quarters of the samples fall in the second.
    verts = np.array([[0, 0, 0], [1, 0, 0], [0, 2, 0], [5, 0, 0], [8, 0, 0], [5, 2, 0]], float)
    mesh = MeshSurface(verts, [[0, 1, 2], [3, 4, 5]])
    points, weights = sampling.MeshSampler(mesh).sample(sampling.make_rng(1), 200_000)
    assert weights is None
    frac = np.mean(points[:, 0] >= 5)
    assert frac == pytest.approx(0.75, abs=0.005)
    # Inside the first triangle x/1 + y/2 ≤ 1, and x is distributed with mean 1/3.
    first = points[points[:, 0] < 5]
    assert np.all(first[:, 0] + first[:, 1] / 2 <= 1 + 1e-12)
    assert first[:, 0].mean() == pytest.approx(1 / 3, abs=0.005)


def test_ivp_planar_mesh_exact():
    # F = x² + y² + z0² − 1 on the square z = z0: H = ((F − τ)/τ)² is a polynomial whose mean
    # over the square is E[(x² + y² + c)²]/τ² = (2w⁴/5 + 2w⁴/9 + 4cw²/3 + c²)/τ².
    w, z0, tau = 1.2, 0.5, 0.25
    mesh = square_mesh(w, z0)
    s = Sphere(radius=1.0, world=BOX)
    c = z0 * z0 - 1 - tau
    exact = (2 * w ** 4 / 5 + 2 * w ** 4 / 9 + 4 * c * w * w / 3 + c * c) / tau ** 2
    result = ivp(s, mesh, nsamples=400_000, seed=11)
    value, error, seed = result.value, result.error, result.seed
    assert seed == 11 and result.tau_high == tau
    assert abs(value - exact) < 4 * error
    assert error < 0.01 * exact


def test_pdp_planar_mesh_against_independent_quadrature():
    w, z0 = 1.0, 1.5
    mesh = square_mesh(w, z0)
    s = Sphere(radius=0.5, world=BOX)
    mesh.low, mesh.high = -10.0, 0.0
    exact, _ = integrate.dblquad(lambda y, x: math.sqrt(x * x + y * y + z0 * z0) - 0.5,
                                 -w, w, -w, w, epsabs=1e-12)
    exact /= (2 * w) ** 2
    result = pdp(s, mesh, nsamples=300_000, seed=5)
    value, error = result.value, result.error
    assert abs(value - exact) < 4 * error
    assert error < 1e-3


def test_confidence_interval_covers_truth_95_percent():
    w, z0, tau = 1.0, 0.4, 0.25
    mesh = square_mesh(w, z0, n=2)
    s = Sphere(radius=1.0, world=BOX)
    c = z0 * z0 - 1 - tau
    exact = (2 * w ** 4 / 5 + 2 * w ** 4 / 9 + 4 * c * w * w / 3 + c * c) / tau ** 2
    hits = 0
    for seed in range(200):
        result = ivp(s, mesh, nsamples=2000, seed=seed)
        value, error = result.value, result.error
        hits += abs(value - exact) <= error
    # 95% nominal; a binomial(200, 0.95) lies in [180, 198] with probability > 0.999.
    assert 180 <= hits <= 198


def test_error_shrinks_by_sqrt2_when_n_doubles():
    mesh = square_mesh(1.0, 0.4)
    s = Sphere(radius=1.0, world=BOX)
    e1 = ivp(s, mesh, nsamples=100_000, seed=1).error
    e2 = ivp(s, mesh, nsamples=200_000, seed=2).error
    assert e1 / e2 == pytest.approx(math.sqrt(2), rel=0.03)


def test_same_seed_same_result_and_fresh_seed_reported():
    mesh = square_mesh(1.0, 0.4)
    s = Sphere(radius=1.0, world=BOX)
    first = pdp(s, mesh, nsamples=10_000, seed=77)
    assert pdp(s, mesh, nsamples=10_000, seed=77) == first
    assert pdp(s, mesh, nsamples=10_000, seed=78).value != first.value
    fresh = pdp(s, mesh, nsamples=10_000)
    assert pdp(s, mesh, nsamples=10_000, seed=fresh.seed) == fresh


def test_chunking_keeps_memory_bounded_and_results_consistent():
    mesh = square_mesh(1.0, 0.4)
    chunks = list(sampling.sample_chunks(mesh, 300_001, seed=3, chunk=50_000))
    assert sum(len(p) for p, _ in chunks) == 300_001
    assert max(len(p) for p, _ in chunks) == 50_000


class WarpedSquare:
    """I(u, v) = (2u² − 1, 2v − 1, z0): the square [−1, 1]² with a non-uniform parametrisation.

    |∂I/∂u × ∂I/∂v| = 8u, so uniform (u, v) samples are not uniform on the surface: the
    area-weighted mean of x is 0 while the unweighted mean of 2u² − 1 is −1/3.
    """

    npatches = 1

    def __init__(self, z0):
        self.z0 = z0

    def evaluate(self, patch, u, v):
        n = len(u)
        points = np.stack([2 * u * u - 1, 2 * v - 1, np.full(n, self.z0)], axis=1)
        du = np.stack([4 * u, np.zeros(n), np.zeros(n)], axis=1)
        dv = np.stack([np.zeros(n), np.full(n, 2.0), np.zeros(n)], axis=1)
        return points, du, dv


def test_parametric_path_weights_by_area_element():
    # ivp with the same closed form as the planar mesh, on the warped parametrisation (Eq. 4.1).
    z0, tau = 0.5, 0.25
    surf = WarpedSquare(z0)
    surf.low, surf.high, surf.volume = -100.0, tau, None
    s = Sphere(radius=1.0, world=BOX)
    c = z0 * z0 - 1 - tau
    exact = (2 / 5 + 2 / 9 + 4 * c / 3 + c * c) / tau ** 2
    result = ivp(s, surf, nsamples=400_000, seed=9)
    value, error = result.value, result.error
    assert abs(value - exact) < 4 * error
    # Unweighted, the estimate would be far off: check the weights matter.
    points, weights = sampling.ParametricSampler(surf).sample(sampling.make_rng(1), 100_000)
    assert np.average(points[:, 0], weights=weights) == pytest.approx(0.0, abs=0.01)
    assert points[:, 0].mean() == pytest.approx(-1 / 3, abs=0.01)


def test_spline_surface_plugs_in():
    # A bilinear-looking flat spline patch: control points on a plane z = 0.3.
    g = np.linspace(-1, 1, 4)
    ctrl = np.stack(list(np.meshgrid(g, g, indexing="ij")) + [np.full((4, 4), 0.3)], axis=-1)
    spline = SplineSurface(ctrl[None], low=-100.0, high=0.0)
    s = Sphere(radius=0.2, world=BOX)
    result = pdp(s, spline, nsamples=50_000, seed=2)
    value, error = result.value, result.error
    points, weights = sampling.ParametricSampler(spline).sample(sampling.make_rng(2), 50_000)
    expected = np.average(np.linalg.norm(points, axis=1) - 0.2, weights=weights)
    assert value == pytest.approx(expected, rel=1e-9)
    assert error > 0


def test_degenerate_parametric_surface_is_an_error():
    flat = np.zeros((1, 4, 4, 3))  # every control point at the origin: zero area
    spline = SplineSurface(flat, low=-1.0, high=0.0)
    with pytest.raises(InputError, match="zero area"):
        pdp(Sphere(radius=0.5, world=BOX), spline, nsamples=1000, seed=1)
