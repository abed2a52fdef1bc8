"""Ideal areas and volumes (gsap/vp) against closed forms and trimesh."""

import math

import numpy as np
import pytest

from rqs.errors import CoverageError, InputError
from rqs.metrics import gsap, ideal, vp
from rqs.metrics.band import resolve_band
from rqs.metrics.preservation import (
    ideal_enclosed_volume,
    ideal_surface_area,
    surface_area,
)
from rqs.objects.functions import Cylinder, Hyperboloid, Sphere, Torus
from rqs.objects.surface import MeshSurface

BOX = np.array([[-1.5, -1.5, -1.5], [1.5, 1.5, 1.5]])


def cap_area(R, h):
    return 2 * math.pi * R * h


def cap_volume(R, h):
    return math.pi * h * h * (3 * R - h) / 3


@pytest.mark.parametrize("r,tau", [(1.0, 0.0), (0.5, 0.0), (1.0, 0.44), (1.2, -0.8)])
def test_sphere_inside_box(r, tau):
    s = Sphere(radius=r, world=BOX)
    R = math.sqrt(r * r + tau)
    assert ideal.level_area(s, tau, BOX) == pytest.approx(4 * math.pi * R * R, rel=1e-12)
    assert ideal.sublevel_volume(s, tau, BOX) == pytest.approx(4 / 3 * math.pi * R ** 3, rel=1e-12)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_sphere_cut_by_one_plane(axis):
    s = Sphere(radius=1.0, point=(0.1, -0.2, 0.05), world=BOX)
    box = BOX.copy()
    centre = np.array([0.1, -0.2, 0.05])
    box[1, axis] = centre[axis] + 0.4  # removes a cap of height 0.6
    assert ideal.level_area(s, 0.0, box) == pytest.approx(4 * math.pi - cap_area(1, 0.6), rel=1e-9)
    assert ideal.sublevel_volume(s, 0.0, box) == pytest.approx(
        4 / 3 * math.pi - cap_volume(1, 0.6), rel=1e-9)


def test_sphere_two_disjoint_caps_and_level_shift():
    # R = √(1 + 0.21) = 1.1; planes x = 0.9 and y = −0.9 cut disjoint caps of height 0.2.
    s = Sphere(radius=1.0, world=BOX)
    box = np.array([[-1.5, -0.9, -1.5], [0.9, 1.5, 1.5]])
    R = 1.1
    assert ideal.level_area(s, 0.21, box) == pytest.approx(
        4 * math.pi * R * R - 2 * cap_area(R, 0.2), rel=1e-9)
    assert ideal.sublevel_volume(s, 0.21, box) == pytest.approx(
        4 / 3 * math.pi * R ** 3 - 2 * cap_volume(R, 0.2), rel=1e-9)


def test_sphere_zone_between_two_planes():
    # Archimedes: a zone of height h on a sphere of radius R has area 2πRh.
    s = Sphere(radius=1.0, world=BOX)
    box = np.array([[-1.5, -1.5, -0.3], [1.5, 1.5, 0.5]])
    assert ideal.level_area(s, 0.0, box) == pytest.approx(2 * math.pi * 0.8, rel=1e-9)


@pytest.mark.parametrize("d", [0.2, 0.7, -0.5])
def test_cylinder_clipped_by_side(d):
    R, h = 0.9, 3.0
    c = Cylinder(radius=R, world=BOX)
    box = BOX.copy()
    if d >= 0:
        box[1, 0] = d
    else:
        box[0, 0] = d
    a = abs(d)
    arc_out = 2 * math.acos(a / R)
    segment = R * R * math.acos(a / R) - a * math.sqrt(R * R - a * a)
    assert ideal.level_area(c, 0.0, box) == pytest.approx((2 * math.pi - arc_out) * R * h, rel=1e-9)
    assert ideal.sublevel_volume(c, 0.0, box) == pytest.approx((math.pi * R * R - segment) * h, rel=1e-9)


def test_cylinder_inside_box_and_tau():
    c = Cylinder(radius=1.0, world=BOX)
    R = math.sqrt(1.0 - 0.19)
    assert ideal.level_area(c, -0.19, BOX) == pytest.approx(2 * math.pi * R * 3.0, rel=1e-12)
    assert ideal.sublevel_volume(c, -0.19, BOX) == pytest.approx(math.pi * R * R * 3.0, rel=1e-12)


def test_cone_clipped_to_box():
    # Cone ρ = k|z − c| with k = 0.5: at z = ±1.5 (±1.4 from the apex), ρ ≤ 0.8 stays in the box.
    cone = Hyperboloid(radius=0.5, height=1.0, point=(0.0, 0.0, 0.1), world=BOX)
    k, w_top, w_bot = 0.5, 1.4, 1.6
    area = math.pi * k * math.sqrt(1 + k * k) * (w_top ** 2 + w_bot ** 2)
    volume = math.pi * k * k * (w_top ** 3 + w_bot ** 3) / 3
    assert ideal.level_area(cone, 0.0, BOX) == pytest.approx(area, rel=1e-9)
    assert ideal.sublevel_volume(cone, 0.0, BOX) == pytest.approx(volume, rel=1e-9)


def test_cone_cut_by_the_box_sides():
    # A wide cone (k = 2) leaves the box's sides: compare with a fine independent quadrature
    # of the lateral surface, dA = k√(1+k²)|w| dθ dw, over points inside the box.
    cone = Hyperboloid(radius=2.0, height=1.0, world=BOX)
    k = 2.0
    w = np.linspace(-1.5, 1.5, 3001)[:, None]
    theta = np.linspace(0, 2 * math.pi, 3001, endpoint=False)[None, :]
    wm = 0.5 * (w[1:] + w[:-1])
    rho = k * np.abs(wm)
    inside = (np.abs(rho * np.cos(theta)) <= 1.5) & (np.abs(rho * np.sin(theta)) <= 1.5)
    dA = k * math.sqrt(1 + k * k) * np.abs(wm) * (w[1] - w[0]) * (2 * math.pi / 3000)
    expected = float((inside * dA).sum())
    assert ideal.level_area(cone, 0.0, BOX) == pytest.approx(expected, rel=2e-3)


def test_torus_inside_box():
    t = Torus(radius=0.8, tube=0.3, world=BOX)
    s = math.sqrt(0.09 + 0.07)
    assert ideal.level_area(t, 0.07, BOX) == pytest.approx(4 * math.pi ** 2 * 0.8 * s, rel=1e-12)
    # Clipping away nothing through the numerical path gives the same number.
    box = np.array([[-1.2, -1.2, -0.5], [1.2, 1.2, 0.5]])
    assert ideal.level_area(t, 0.07, box) == pytest.approx(4 * math.pi ** 2 * 0.8 * s, rel=1e-9)
    assert ideal.sublevel_volume(t, 0.07, box) == pytest.approx(2 * math.pi ** 2 * 0.8 * s * s, rel=1e-9)


def octahedron_sphere(radius, subdivisions):
    """A closed triangulated sphere (vertices on the sphere), built by subdivision."""
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                  [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    for _ in range(subdivisions):
        verts = list(v)
        cache = {}

        def mid(i, j):
            key = (min(i, j), max(i, j))
            if key not in cache:
                m = (v[i] + v[j]) / 2
                cache[key] = len(verts)
                verts.append(m / np.linalg.norm(m))
            return cache[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
        v, f = np.array(verts), np.array(nf)
    return v * radius, f


def test_gsap_and_vp_agree_with_trimesh():
    import trimesh

    v, f = octahedron_sphere(1.0, 4)
    s = Sphere(radius=1.0, world=BOX)
    mesh = MeshSurface(v, f, low=-10.0, high=0.0)
    tm = trimesh.Trimesh(v, f, process=False)
    assert gsap(s, mesh).value == pytest.approx(tm.area - 4 * math.pi, rel=1e-9)
    assert gsap(s, mesh, relative=True).value == pytest.approx((tm.area - 4 * math.pi) / (4 * math.pi), rel=1e-9)
    assert gsap(s, mesh, absolute=True).value == pytest.approx(abs(tm.area - 4 * math.pi) / (4 * math.pi), rel=1e-9)
    ideal_v = 4 / 3 * math.pi
    assert vp(s, mesh, relative=True).value == pytest.approx((tm.volume - ideal_v) / ideal_v, rel=1e-9)
    assert vp(s, mesh).value == pytest.approx(tm.volume - ideal_v, rel=1e-9)


def test_vp_open_mesh_is_an_error():
    v, f = octahedron_sphere(1.0, 1)
    mesh = MeshSurface(v, f[:-1], low=-10.0, high=0.0)
    with pytest.raises(InputError, match="the surface is not closed: it has 3 boundary edges"):
        vp(Sphere(radius=1.0, world=BOX), mesh)


def test_band_with_both_ends_gives_both_sheets():
    # A shell 0.25 ≤ F ≤ 0.69 of the unit sphere: radii √1.25 and 1.3; both ends crossed.
    s = Sphere(radius=1.0, world=BOX)
    mesh = MeshSurface(np.eye(3), [[0, 1, 2]], low=0.25, high=0.69)
    band = resolve_band(s, mesh)
    assert band.active_taus() == [0.25, 0.69]
    area = 4 * math.pi * (1.25 + 1.69)
    assert ideal_surface_area(s, mesh) == pytest.approx(area, rel=1e-12)
    vol = 4 / 3 * math.pi * (1.3 ** 3 - 1.25 ** 1.5)
    assert ideal_enclosed_volume(s, mesh) == pytest.approx(vol, rel=1e-12)


def test_marschner_lobb_area_against_marching_cubes_extrapolation():
    # Independent truth: march's area at 64³ and 128³, Richardson-extrapolated (second order).
    from rqs.algorithms import march
    from rqs.objects.functions import MarschnerLobb
    from rqs.objects.volume import Volume

    f = MarschnerLobb()
    areas = []
    for n in (64, 128):
        vol = Volume.from_function(f, (n, n, n), "float")
        areas.append(march(vol, -1.0, 0.5, normals=False).area())
    extrapolated = (4 * areas[1] - areas[0]) / 3
    assert ideal.level_area(f, 0.5, f.world) == pytest.approx(extrapolated, rel=5e-3)


@pytest.mark.parametrize("tau", [0.3, 0.5])
def test_marschner_lobb_volume_against_monte_carlo(tau):
    from rqs.objects.functions import MarschnerLobb

    f = MarschnerLobb()
    box = np.array([[-0.7, -0.5, -0.8], [0.9, 0.6, 0.5]]) if tau == 0.5 else f.world
    rng = np.random.default_rng(7)
    p = rng.uniform(box[0], box[1], (2_000_000, 3))
    inside = f.value(p) <= tau
    frac = inside.mean()
    size = float(np.prod(box[1] - box[0]))
    sigma = size * math.sqrt(frac * (1 - frac) / len(p))
    assert abs(ideal.sublevel_volume(f, tau, box) - size * frac) < 4 * sigma


class ParametricSphere:
    """The unit sphere as two patches (upper and lower half), θ = 2πu, φ = π(v + patch)/2."""

    npatches = 2
    low = high = volume = None

    def evaluate(self, patch, u, v):
        th, ph = 2 * np.pi * u, np.pi * (v + patch) / 2
        p = np.stack([np.sin(ph) * np.cos(th), np.sin(ph) * np.sin(th), np.cos(ph)], 1)
        du = 2 * np.pi * np.stack([-np.sin(ph) * np.sin(th), np.sin(ph) * np.cos(th), 0 * th], 1)
        dv = np.pi / 2 * np.stack([np.cos(ph) * np.cos(th), np.cos(ph) * np.sin(th), -np.sin(ph)], 1)
        return p, du, dv


def test_gsap_on_a_parametric_surface_uses_eq_4_1():
    surf = ParametricSphere()
    s = Sphere(radius=1.0, world=BOX)
    assert surface_area(surf) == pytest.approx(4 * math.pi, rel=1e-12)
    assert abs(gsap(s, surf, relative=True).value) < 1e-12
    s2 = Sphere(radius=0.5, world=BOX)
    assert gsap(s2, surf, relative=True).value == pytest.approx(3.0, rel=1e-12)


def _sqrt_quadratic_integral(A, B, w):
    """Antiderivative of √(A w² + B) (A > 0), for w where the root is real."""
    root = math.sqrt(max(A * w * w + B, 0.0))
    return 0.5 * w * root + B / (2 * math.sqrt(A)) * math.log(abs(math.sqrt(A) * w + root))


@pytest.mark.parametrize("tau", [0.3, -0.2])
def test_hyperboloid_one_and_two_sheets_inside_the_sides(tau):
    # ρ² = τ + k²w²; the circle stays inside the box sides, so A = 2π∫√(τ + k²(1+k²)w²) dw.
    k = 0.6
    hyp = Hyperboloid(radius=0.6, height=1.0, world=BOX)
    A, B = k * k * (1 + k * k), tau
    F = lambda w: _sqrt_quadratic_integral(A, B, w)
    if tau > 0:
        expected = 2 * math.pi * (F(1.5) - F(-1.5))
        volume = math.pi * (tau * 3.0 + k * k * 2 * 1.5 ** 3 / 3)
    else:
        w0 = math.sqrt(-tau) / k
        expected = 2 * 2 * math.pi * (F(1.5) - F(w0))
        volume = 2 * math.pi * (tau * (1.5 - w0) + k * k * (1.5 ** 3 - w0 ** 3) / 3)
    assert ideal.level_area(hyp, tau, BOX) == pytest.approx(expected, rel=1e-9)
    assert ideal.sublevel_volume(hyp, tau, BOX) == pytest.approx(volume, rel=1e-9)


def test_spline_surface_area_matches_a_fine_tessellation():
    from rqs.algorithms import splcon
    from rqs.objects.volume import Volume

    s = Sphere(radius=1.0, world=BOX)
    vol = Volume.from_function(s, (16, 16, 16), "float")
    spline = splcon(vol, low=-10.0, high=0.0)
    n = 32
    t = np.linspace(0, 1, n + 1)
    u, v = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
    patches = np.arange(spline.npatches)
    pts, _, _ = spline.evaluate(np.repeat(patches, u.size), np.tile(u, len(patches)),
                                np.tile(v, len(patches)))
    g = pts.reshape(len(patches), n + 1, n + 1, 3)
    a, b, c, d = g[:, :-1, :-1], g[:, 1:, :-1], g[:, 1:, 1:], g[:, :-1, 1:]
    area = 0.5 * (np.linalg.norm(np.cross(b - a, c - a), axis=-1).sum()
                  + np.linalg.norm(np.cross(c - a, d - a), axis=-1).sum())
    assert surface_area(spline) == pytest.approx(area, rel=1e-3)


def test_parametric_surface_outside_the_reference_world_is_an_error():
    small = Sphere(radius=0.5, world=((-0.9, -0.9, -0.9), (0.9, 0.9, 0.9)))
    with pytest.raises(CoverageError, match="the reference does not cover the surface"):
        gsap(small, ParametricSphere())


def test_torus_cut_through_its_tube():
    # Above w = h the tube's outer and inner halves share dA = s(R + s cos φ) dφ dθ over
    # φ ∈ [φ₀, π − φ₀], sin φ₀ = h/s: removed area 2πsR(π − 2φ₀).
    R, s, h = 0.8, 0.3, 0.1
    t = Torus(radius=R, tube=s, world=BOX)
    box = np.array([[-1.5, -1.5, -1.5], [1.5, 1.5, h]])
    phi0 = math.asin(h / s)
    expected = 4 * math.pi ** 2 * R * s - 2 * math.pi * s * R * (math.pi - 2 * phi0)
    assert ideal.level_area(t, 0.0, box) == pytest.approx(expected, rel=1e-9)


def test_unconverged_quadrature_is_a_tcl_error_not_a_python_warning(recwarn):
    # QA B8: a degenerate Marschner-Lobb level (its maximum) made scipy print
    # IntegrationWarnings with Python file names; now it is a clear Tcl error.
    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError

    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so InstallRQS; fmarschnerlobb")
    interp.eval("volume float 14 14 14 -function ml0; set m [vol0 max]")
    with pytest.raises(TclError, match="did not converge"):
        # Against the band's own level (its maximum), not ml0's F = 0 (issue 12).
        interp.eval("gsap ml0 [march vol0 -low $m -high $m] -relative -tau band")
    assert not [w for w in recwarn if "Integration" in type(w.message).__name__]
