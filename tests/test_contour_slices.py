"""Slice contours (rqs.objects.contours): marching squares on a threshold band.

Truth comes from geometry (circle radius, pi r^2), from connected-component
counts (scipy.ndimage.label) and from scikit-image's find_contours, used
only as a test oracle.
"""

import numpy as np
import pytest
from scipy import ndimage
from skimage import measure

from rqs.algorithms.contours import (
    best_start,
    perimeter,
    resample_closed,
    signed_area,
    slice_contours,
    slice_contours_index,
    volume_contours,
)
from rqs.errors import ParameterError


def circle_field(n, r, cx, cy):
    y, x = np.mgrid[0:n, 0:n].astype(float)
    return (x - cx) ** 2 + (y - cy) ** 2 - r * r


def predicted_contour_count(inside):
    """Inside regions are 4-connected, outside 8-connected, the slice padded
    with outside: every inside component has one outer boundary and every
    enclosed outside component one hole boundary."""
    n_inside = ndimage.label(inside)[1]
    outside = np.pad(~inside, 1, constant_values=True)
    n_outside = ndimage.label(outside, structure=np.ones((3, 3)))[1]
    return n_inside, n_inside + n_outside - 1


def test_circle_points_lie_on_circle():
    n, r, cx, cy = 80, 25.3, 40.2, 39.7
    (curve,) = slice_contours_index(circle_field(n, r, cx, cy), -1e30, 0.0)
    dist = np.hypot(curve[:, 0] - cx, curve[:, 1] - cy)
    # Linear interpolation of F = d^2 - r^2 along a unit edge misplaces the
    # crossing by at most (1/4)/(2 r) times a small factor; 1/r is generous.
    assert np.abs(dist - r).max() < 1.0 / r
    assert np.abs(dist - r).mean() < 0.1 / r


def test_circle_area_converges_to_pi_r_squared():
    errors = []
    for n in (21, 41, 81, 161):
        h = 2.0 / (n - 1)
        r = 0.7
        g = np.linspace(-1, 1, n)
        y, x = np.meshgrid(g, g, indexing="ij")
        curves = slice_contours(x * x + y * y - r * r, 0, -1e30, 0.0, spacing=(h, h, 1), origin=(-1, -1, 0))
        assert len(curves) == 1
        errors.append(abs(signed_area(curves[0]) - np.pi * r * r) / (np.pi * r * r))
    assert all(b < a for a, b in zip(errors, errors[1:]))
    assert errors[-1] < 2e-4


def test_orientation_counter_clockwise_around_inside():
    # A ring: the band 10 <= d <= 20 has an outer boundary (counter-clockwise,
    # area pi 20^2) and a hole boundary (clockwise, area -pi 10^2).
    y, x = np.mgrid[0:61, 0:61].astype(float)
    d = np.hypot(x - 30.1, y - 29.8)
    curves = slice_contours_index(d, 10.0, 20.0)
    areas = sorted(signed_area(c) for c in curves)
    assert len(curves) == 2
    assert areas[0] == pytest.approx(-np.pi * 100, rel=5e-3)
    assert areas[1] == pytest.approx(np.pi * 400, rel=5e-3)


def test_band_interpolates_to_the_end_it_crosses():
    # Values rise linearly in x; band 2.5 <= v <= 6.5 gives the strip x in [2.5, 6.5].
    y, x = np.mgrid[0:5, 0:10].astype(float)
    (curve,) = slice_contours_index(x, 2.5, 6.5)
    xs = np.unique(np.round(curve[:, 0], 12))
    assert xs.min() == pytest.approx(2.5) and xs.max() == pytest.approx(6.5)
    # The strip reaches the bottom and top rows: closed along the grid edge.
    assert signed_area(curve) == pytest.approx(4.0 * 4.0)


def test_curves_leaving_the_grid_are_closed_along_its_edge():
    values = np.ones((7, 9))
    (curve,) = slice_contours_index(values, 0.5, 2.0)
    assert signed_area(curve) == pytest.approx(8.0 * 6.0)
    assert perimeter(curve) == pytest.approx(2 * (8.0 + 6.0))
    # A disc cut by the left edge: the chord along x = 0 is part of the curve.
    y, x = np.mgrid[0:41, 0:41].astype(float)
    (curve,) = slice_contours_index(np.hypot(x + 5.0, y - 20.0), 0.0, 15.0)
    on_edge = curve[np.isclose(curve[:, 0], 0.0)]
    assert on_edge[:, 1].min() < 20 - 13 and on_edge[:, 1].max() > 20 + 13


def test_matches_scikit_image_points():
    rng = np.random.default_rng(7)
    values = ndimage.gaussian_filter(rng.random((50, 60)), 2.0)
    values[:2], values[-2:], values[:, :2], values[:, -2:] = 0, 0, 0, 0  # nothing touches the edge
    level = float(np.quantile(values, 0.6))
    ours = slice_contours_index(values, level, np.inf)
    theirs = measure.find_contours(values, level, fully_connected="low")
    assert len(ours) == len(theirs) > 3
    ours_pts = np.unique(np.round(np.concatenate(ours)[:, ::-1], 9), axis=0)
    theirs_pts = np.unique(np.round(np.concatenate(theirs), 9), axis=0)
    np.testing.assert_allclose(ours_pts, theirs_pts, atol=1e-9)


@pytest.mark.parametrize("seed", range(4))
def test_counts_match_components_with_saddles(seed):
    rng = np.random.default_rng(seed)
    values = rng.random((40, 45))  # many saddle cells
    inside = values >= 0.5
    n_outer, n_total = predicted_contour_count(inside)
    curves = slice_contours_index(values, 0.5, 1.0)
    assert len(curves) == n_total
    assert sum(signed_area(c) > 0 for c in curves) == n_outer


def test_saddle_separates_inside_corners():
    values = np.array([[1.0, 0.0], [0.0, 1.0]])
    curves = slice_contours_index(values, 0.5, 2.0)
    assert len(curves) == 2
    assert all(signed_area(c) > 0 for c in curves)


def test_resample_uniform_in_arc_length():
    theta = np.linspace(0, 2 * np.pi, 7, endpoint=False)
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], dtype=float)
    pts = resample_closed(square, 8)
    np.testing.assert_allclose(pts, [[0, 0], [2, 0], [4, 0], [4, 2], [4, 4], [2, 4], [0, 4], [0, 2]])
    pts = resample_closed(square, 8, start=0.25)
    np.testing.assert_allclose(pts[0], [4, 0])
    hexagon = np.stack([np.cos(theta), np.sin(theta)], axis=1)
    pts = resample_closed(hexagon, 20)
    steps = np.linalg.norm(np.roll(pts, -1, axis=0) - pts, axis=1)
    # Uniform along the polyline; chords across corners may be slightly shorter.
    assert steps.max() == pytest.approx(perimeter(hexagon) / 20)


def test_best_start_undoes_a_shift():
    theta = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    ellipse = np.stack([3 * np.cos(theta), np.sin(theta)], axis=1)
    shifted = np.roll(ellipse, -16, axis=0)  # starts a quarter turn later
    assert best_start(ellipse, shifted) == pytest.approx(0.75, abs=1 / 128)


def test_world_coordinates_and_npts():
    data = np.zeros((3, 20, 20))
    data[1] = circle_field(20, 6, 10, 9)
    curves = slice_contours(data, 1, -1e30, 0.0, npts=30, spacing=(0.5, 0.25, 2.0), origin=(1, 2, 3))
    assert len(curves) == 1 and curves[0].shape == (30, 3)
    assert np.allclose(curves[0][:, 2], 3 + 1 * 2.0)
    centre = curves[0][:, :2].mean(axis=0)
    np.testing.assert_allclose(centre, [1 + 10 * 0.5, 2 + 9 * 0.25], atol=0.05)
    assert slice_contours(data, 0, 1.0, 2.0) == []


@pytest.mark.parametrize("npts", [1, 2, -3])
def test_bad_npts(npts):
    with pytest.raises(ParameterError, match="at least 3"):
        volume_contours(np.zeros((2, 4, 4)), 0, 1, npts=npts)


def test_band_ends_recorded_per_point():
    # Ring 10 <= d <= 20 well inside the grid: the outer curve was
    # interpolated to the high end, the hole's to the low end.
    y, x = np.mgrid[0:61, 0:61].astype(float)
    d = np.hypot(x - 30.1, y - 29.8)
    curves, bands = slice_contours_index(d, 10.0, 20.0, bands=True)
    for curve, band in zip(curves, bands):
        assert len(band) == len(curve)
        expected = 1 if signed_area(curve) > 0 else 0
        assert (band == expected).all()
    world, world_bands = volume_contours(d[None], 10.0, 20.0, npts=16, bands=True)
    assert [len(b) for b in world_bands[0]] == [16, 16]
    for curve, band in zip(world[0], world_bands[0]):
        radius = np.hypot(curve[:, 0] - 30.1, curve[:, 1] - 29.8)
        assert (band == (radius > 15)).all()


def test_every_crossing_used_once_and_segments_stay_in_cells():
    rng = np.random.default_rng(11)
    values = rng.random((30, 35))
    values[[0, -1], :] = 0.0
    values[:, [0, -1]] = 0.0  # nothing inside on the border: no clamping
    inside = values >= 0.5
    crossings = (inside[:, 1:] != inside[:, :-1]).sum() + (inside[1:, :] != inside[:-1, :]).sum()
    curves = slice_contours_index(values, 0.5, 1.0)
    points = np.concatenate(curves)
    assert len(points) == crossings
    assert len(np.unique(np.round(points, 12), axis=0)) == crossings
    for curve in curves:
        step = np.roll(curve, -1, axis=0) - curve
        assert np.abs(step).max() <= 1.0 + 1e-12  # both ends on one cell's edges
