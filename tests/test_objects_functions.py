"""Analytic functions against independent truth: App. A closed forms, dense sampling,
finite differences and brute-force closest points."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from rqs.errors import InputError
from rqs.objects.functions import Cylinder, Hyperboloid, MarschnerLobb, Sphere, Torus

RNG = np.random.default_rng(12345)


def box_samples(world, n=41):
    """A dense grid over the box including its faces and corners."""
    axes = [np.linspace(world[0][a], world[1][a], n) for a in range(3)]
    Z, Y, X = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    return np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)


FUNCS = [
    Sphere(radius=0.8, point=(0.3, -0.2, 0.1), world=((-1, -1, -1), (1, 1.5, 1))),
    Sphere(radius=0.5, point=(3.0, 0.0, 0.0)),  # centre outside the box
    Cylinder(radius=0.6, point=(0.2, 0.1, 7.0)),
    Cylinder(radius=0.6, point=(2.0, 2.5, 0.0)),
    Hyperboloid(radius=0.7, height=1.3, point=(0.1, 0.0, -0.2)),
    Hyperboloid(radius=1.0, height=0.5, point=(0.0, 0.0, 2.0)),
    Torus(radius=0.6, tube=0.25, point=(0.1, 0.0, 0.0)),
    Torus(radius=3.0, tube=0.5),
    MarschnerLobb(),
    MarschnerLobb(point=(0.2, -0.1, 0.3), world=((-0.5, -0.7, -0.2), (0.9, 0.4, 0.8))),
]


def independent_value(f, p):
    """The App. A.1 density formulas written out directly per point."""
    out = []
    for x, y, z in p:
        a, b, c = f.params["point"]
        if f.name == "sphere":
            v = (x - a) ** 2 + (y - b) ** 2 + (z - c) ** 2 - f.params["radius"] ** 2
        elif f.name == "cylinder":
            v = (x - a) ** 2 + (y - b) ** 2 - f.params["radius"] ** 2
        elif f.name == "hyperboloid":
            v = (x - a) ** 2 + (y - b) ** 2 - (f.params["radius"] * (z - c) / f.params["height"]) ** 2
        elif f.name == "torus":
            v = (math.hypot(x - a, y - b) - f.params["radius"]) ** 2 + (z - c) ** 2 - f.params["tube"] ** 2
        else:
            al, fm = f.params["alpha"], f.params["fm"]
            r = math.hypot(x - a, y - b)
            rho = math.cos(2 * math.pi * fm * math.cos(math.pi * r / 2))
            v = (1 - math.sin(math.pi * (z - c) / 2) + al * (1 + rho)) / (2 * (1 + al))
        out.append(v)
    return np.array(out)


@pytest.mark.parametrize("f", FUNCS, ids=lambda f: f.name)
def test_value_matches_formula(f):
    p = RNG.uniform(-2, 2, (300, 3))
    np.testing.assert_allclose(f.value(p), independent_value(f, p), rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("f", FUNCS, ids=lambda f: f.name)
def test_gradient_matches_finite_differences(f):
    p = RNG.uniform(-1, 1, (200, 3))
    p = p[np.hypot(p[:, 0] - f.params["point"][0], p[:, 1] - f.params["point"][1]) > 0.05]
    h = 1e-6
    fd = np.stack([(f.value(p + h * e) - f.value(p - h * e)) / (2 * h) for e in np.eye(3)], axis=1)
    np.testing.assert_allclose(f.gradient(p), fd, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("f", FUNCS, ids=lambda f: f.name)
def test_min_max_bound_dense_sampling_and_are_attained(f):
    pts = box_samples(f.params["world"])
    v = f.value(pts)
    fmin, fmax = f.min(), f.max()
    assert fmin <= v.min() + 1e-12 and fmax >= v.max() - 1e-12
    # Exact extremes are approached by the samples up to the grid's resolution:
    # refine with a local optimizer from the best sample.
    from scipy.optimize import minimize

    lo, hi = np.array(f.params["world"][0]), np.array(f.params["world"][1])
    for sign, target in ((1, fmin), (-1, fmax)):
        starts = pts[np.argsort(sign * v)[:20]]
        best = min(minimize(lambda q: sign * f.value(q)[0], s, bounds=list(zip(lo, hi)),
                            method="L-BFGS-B", options={"ftol": 1e-15, "gtol": 1e-12}).fun
                   for s in starts)
        assert best == pytest.approx(sign * target, abs=1e-6)
    assert f.range() == (fmin, fmax)


def test_closed_form_areas():
    assert Sphere(radius=0.8).area() == pytest.approx(4 * math.pi * 0.64, rel=1e-15)
    cyl = Cylinder(radius=0.6, world=((-1, -1, -0.5), (1, 1, 1.5)))
    assert cyl.area() == pytest.approx(2 * math.pi * 0.6 * 2.0, rel=1e-15)
    hyp = Hyperboloid(radius=0.7, height=1.3)
    assert hyp.area() == pytest.approx(2 * math.pi * 0.7 * math.sqrt(0.49 + 1.69), rel=1e-15)
    assert Torus(radius=0.6, tube=0.25).area() == pytest.approx(4 * math.pi ** 2 * 0.15, rel=1e-15)
    with pytest.raises(InputError, match="no closed-form"):
        MarschnerLobb().area()


def test_sphere_and_cylinder_distance_exact():
    s = Sphere(radius=0.8, point=(0.3, -0.2, 0.1))
    p = RNG.uniform(-2, 2, (500, 3))
    for tau in (0.0, 0.5, -0.3):
        r = math.sqrt(0.64 + tau)
        # Closest point on the sphere: centre + r·(p − c)/|p − c|.
        c = np.array([0.3, -0.2, 0.1])
        q = c + r * (p - c) / np.linalg.norm(p - c, axis=1)[:, None]
        np.testing.assert_allclose(s.distance(p, tau), np.linalg.norm(p - q, axis=1), atol=1e-14)
        assert np.allclose(s.value(q), tau)
    assert np.all(np.isinf(s.distance(p, -1.0)))  # empty level set
    cyl = Cylinder(radius=0.6, point=(0.2, 0.1, 0.0))
    q = p.copy()
    d = p[:, :2] - [0.2, 0.1]
    q[:, :2] = [0.2, 0.1] + 0.6 * d / np.linalg.norm(d, axis=1)[:, None]
    np.testing.assert_allclose(cyl.distance(p), np.linalg.norm(p - q, axis=1), atol=1e-14)


def brute_hyperbola(P, W, k, tau):
    """Minimise the distance over the curve's parametrisation with scipy (independent)."""
    if tau > 0:   # ρ = √(τ + k²w²), over w
        f = lambda w: (math.sqrt(tau + k * k * w * w) - P) ** 2 + (w - W) ** 2
        grid = np.linspace(-6, 6, 1201)
    else:         # |w| = √(ρ² − τ)/k, over ρ ≥ 0 on W's side
        f = lambda r: (r - P) ** 2 + (math.sqrt(r * r - tau) / k - abs(W)) ** 2
        grid = np.linspace(0, 6, 601)
    vals = [f(t) for t in grid]
    i = int(np.argmin(vals))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    res = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-14})
    return math.sqrt(min(res.fun, vals[i]))


@pytest.mark.parametrize("tau", [0.3, -0.2, 1e-4, -1e-4])
def test_hyperboloid_distance_against_brute_force(tau):
    h = Hyperboloid(radius=0.7, height=1.3, point=(0.1, 0.0, 0.0))
    p = RNG.uniform(-2, 2, (150, 3))
    # Include points on the axis and on the plane z = c (the degenerate cases).
    p[:5, :2] = [0.1, 0.0]
    p[5:10, 2] = 0.0
    d = h.distance(p, tau)
    q = p - h.center
    ref = [brute_hyperbola(math.hypot(x, y), z, h.slope, tau) for x, y, z in q]
    np.testing.assert_allclose(d, ref, atol=1e-10)


def test_cone_distance_matches_appendix_formula_and_geometry():
    h = Hyperboloid(radius=0.7, height=1.3)
    p = RNG.uniform(-2, 2, (200, 3))
    d = h.distance(p, 0.0)
    # Independent: distance to the two generating lines in the meridian plane.
    rho, w = np.hypot(p[:, 0], p[:, 1]), p[:, 2]
    lines = []
    for slope in (1.3 / 0.7, -1.3 / 0.7):
        u = np.array([1.0, slope]) / math.hypot(1, slope)
        proj = rho * u[0] + w * u[1]
        lines.append(np.hypot(rho - proj * u[0], w - proj * u[1]))
    np.testing.assert_allclose(d, np.minimum(*lines), atol=1e-14)


def test_torus_distance_against_sampled_surface():
    t = Torus(radius=0.6, tube=0.25)
    th, ph = np.meshgrid(np.linspace(0, 2 * np.pi, 800), np.linspace(0, 2 * np.pi, 400))
    surf = np.stack([(0.6 + 0.25 * np.cos(ph)) * np.cos(th), (0.6 + 0.25 * np.cos(ph)) * np.sin(th),
                     0.25 * np.sin(ph)], axis=-1).reshape(-1, 3)
    from scipy.spatial import cKDTree

    p = RNG.uniform(-1, 1, (300, 3))
    ref, _ = cKDTree(surf).query(p)
    d = t.distance(p)
    assert np.all(d <= ref + 1e-12)          # the exact distance is never above a sample's
    assert np.all(ref - d < 5e-3)            # and the samples are within their spacing
    assert np.allclose(t.value(surf), 0.0, atol=1e-12)


def test_marschner_lobb_distance_reaches_the_surface():
    m = MarschnerLobb()
    p = RNG.uniform(-0.9, 0.9, (300, 3))
    d = m.distance(p, 0.5)
    # Independent reference: points with |F − 0.5| tiny found by dense random sampling.
    g = RNG.uniform(-1, 1, (3_000_000, 3))
    near = g[np.abs(m.value(g) - 0.5) < 0.0005]
    from scipy.spatial import cKDTree

    ref, _ = cKDTree(near).query(p)
    assert np.all(np.isfinite(d))
    # The reference points lie within about |F − 0.5|/|∇F| ≈ 3e-3 of the surface.
    assert np.all(d <= ref + 5e-3)           # never worse than a surface point found
    assert np.median(ref - d) < 0.02         # and close to the sampled distance


def test_configure_is_atomic_and_validates():
    s = Sphere(radius=0.8)
    before = dict(s.params)
    with pytest.raises(InputError):
        s.configure(radius=-1.0)
    with pytest.raises(InputError):
        s.configure(world=((0, 0, 0), (1, 1, 0)))
    assert s.params == before
    s.configure(radius=2.0)
    assert s.area() == pytest.approx(16 * math.pi)
    with pytest.raises(InputError):
        Hyperboloid(height=0.0)


@pytest.mark.parametrize("f", FUNCS, ids=lambda f: f.name)
def test_grid_value_matches_pointwise_value(f):
    xs, ys, zs = np.linspace(-1, 1, 7), np.linspace(-0.5, 1.5, 5), np.linspace(-2, 0, 4)
    Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")
    pts = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    grid = f.grid_value(xs, ys, zs)
    assert grid.shape == (4, 5, 7)
    np.testing.assert_allclose(grid.ravel(), independent_value(f, pts), rtol=1e-13, atol=1e-13)
