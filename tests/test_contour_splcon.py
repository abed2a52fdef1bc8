"""splcon (Sec. 3.4): the exact B-spline fit of Eq. 3.5 and Catmull-Rom lofting.

Truth: Eq. 3.5 evaluated directly, the interpolation property of
Catmull-Rom splines (Eq. 3.8 at v = 0, 1), the sphere's radius, and the
analytic sphere area for the lofted surface's area integral (Eq. 4.1, H = 1).
"""

import numpy as np
import pytest

from rqs.algorithms import splcon
from rqs.algorithms.bspline_fit import (
    evaluate_closed_bspline,
    fit_closed_bspline,
    interpolation_residual,
)
from rqs.algorithms.contours import slice_contours
from rqs.algorithms.loft import loft_patches
from rqs.errors import ParameterError
from rqs.objects.surface import SplineSurface


@pytest.mark.parametrize("k", [3, 4, 25, 101])
def test_fit_satisfies_eq_3_5(k):
    rng = np.random.default_rng(k)
    points = rng.normal(size=(k, 3)) * 10
    control = fit_closed_bspline(points)
    # Eq. 3.5 written out, independently of the code's residual helper.
    direct = (np.roll(control, 1, axis=0) + 4 * control + np.roll(control, -1, axis=0)) / 6
    assert np.abs(direct - points).max() < 1e-12
    assert interpolation_residual(control, points) < 1e-12
    # The curve of Eq. 3.3 at U = 0 of each segment is the data point.
    np.testing.assert_allclose(evaluate_closed_bspline(control, 4)[::4], points, atol=1e-12)


def test_fit_of_regular_polygon_is_scaled_polygon():
    # For points on a circle the circulant eigenvalue at frequency 1 is
    # (4 + 2 cos(2 pi / K)) / 6, so the control polygon is the same polygon
    # scaled by its inverse.
    k = 12
    t = 2 * np.pi * np.arange(k) / k
    points = np.stack([np.cos(t), np.sin(t)], axis=1)
    scale = 6 / (4 + 2 * np.cos(2 * np.pi / k))
    np.testing.assert_allclose(fit_closed_bspline(points), scale * points, atol=1e-13)


def test_loft_interpolates_control_curves_and_ends():
    rng = np.random.default_rng(3)
    k, slices = 6, 4
    controls = rng.normal(size=(slices, k, 3))
    surface = SplineSurface(loft_patches(controls))
    assert surface.npatches == k * (slices - 1)
    u = np.linspace(0, 1, 5)
    for j in range(slices - 1):
        for i in range(k):
            p = np.full(5, j * k + i)
            for v, level in ((0.0, j), (1.0, j + 1)):
                pts, _, _ = surface.evaluate(p, u, np.full(5, v))
                # B-spline segment i of control polygon `level` (Eq. 3.3).
                geom = controls[level][(i + np.arange(-1, 3)) % k]
                w = np.stack([u**3, u**2, u, np.ones(5)], axis=1) @ (
                    np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]) / 6)
                np.testing.assert_allclose(pts, w @ geom, atol=1e-12)
    # End conditions P^-1 = P^0 and P^n+1 = P^n in the geometry matrices.
    patches = loft_patches(controls)
    np.testing.assert_array_equal(patches[0][:, 0], patches[0][:, 1])
    np.testing.assert_array_equal(patches[-1][:, 3], patches[-1][:, 2])
    assert len(loft_patches(controls[:1])) == 0


def sphere_volume(n, r=1.0):
    g = np.linspace(-1.5, 1.5, n)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    h = g[1] - g[0]
    return x * x + y * y + z * z - r * r, (h, h, h), (-1.5, -1.5, -1.5)


def test_sphere_surface_points_near_sphere():
    field, spacing, origin = sphere_volume(64)
    surface = splcon(field, -1e30, 0.0, spacing=spacing, origin=origin)
    rng = np.random.default_rng(0)
    p = rng.integers(0, surface.npatches, 20000)
    u, v = rng.random(20000), rng.random(20000)
    pts, du, dv = surface.evaluate(p, u, v)
    radius = np.linalg.norm(pts, axis=1)
    assert np.abs(radius - 1.0).max() < 0.02
    # Normals dI/du x dI/dv point outwards.
    normal = np.cross(du, dv)
    assert (np.einsum("ij,ij->i", normal, pts) > 0).mean() > 0.999
    # Its area (Eq. 4.1 with H = 1, Monte Carlo in (patch, u, v)) is the
    # sphere's less the caps beyond the first and last contour slices.
    area = surface.npatches * np.linalg.norm(normal, axis=1).mean()
    g = np.linspace(-1.5, 1.5, 64)
    zs = g[(np.abs(g) < 1.0)]
    caps = 2 * np.pi * (1 - zs.max()) * 2
    assert area == pytest.approx(4 * np.pi - caps, rel=0.02)


def test_control_points_do_not_twist():
    field, spacing, origin = sphere_volume(48)
    surface = splcon(field, -1e30, 0.0, npts=25, spacing=spacing, origin=origin)
    # Patch (j, i=0) has P_{0, j} at [1, 1]: its angle about the z axis
    # should stay put from slice to slice.
    first = surface.patches[0::25, 1, 1]
    angle = np.unwrap(np.arctan2(first[:, 1], first[:, 0]))
    assert np.abs(np.diff(angle)).max() < 2 * np.pi / 25 / 2


def test_npts_zero_and_errors_and_empty():
    field, spacing, origin = sphere_volume(20)
    surface = splcon(field, -1e30, 0.0, npts=0, spacing=spacing, origin=origin)
    # One chain of contours; with -npts 0 it keeps its largest point count.
    counts = [len(c) for z in range(20) for c in slice_contours(field, z, -1e30, 0.0)]
    assert surface.npatches == max(counts) * (len(counts) - 1)
    assert splcon(np.zeros((4, 6, 6)), 1.0, 2.0).npatches == 0
    for bad in (1, 2, -1):
        with pytest.raises(ParameterError, match="npts"):
            splcon(field, -1e30, 0.0, npts=bad)
