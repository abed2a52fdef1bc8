"""The compiled marching squares gives the numpy kernel's contours exactly.

rqs.algorithms.contours._slice_contours_numpy is the reference: the same
points (bit for bit), band ends, curve order and starting points.
"""

import numpy as np
import pytest

from rqs.algorithms import contours, native
from rqs.algorithms.native import contours as compiled

pytestmark = pytest.mark.skipif(not native.available(), reason="compiled kernels not built")


def assert_same(values, low, high):
    """Both kernels on one slice; returns the number of curves."""
    got = compiled.slice_contours(np.asarray(values)[None], 0, low, high)
    want = contours._slice_contours_numpy(values, low, high, bands=True)
    assert got is not None
    assert len(got[0]) == len(want[0])
    for a, b in zip(got[0], want[0]):
        assert a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b)
    for a, b in zip(got[1], want[1]):
        assert a.dtype == b.dtype and np.array_equal(a, b)
    return len(want[0])


def disc(n, r=0.7):
    g = np.linspace(-1.0, 1.0, n)
    return g[:, None] ** 2 + g[None, :] ** 2 - r * r


@pytest.mark.parametrize("band", [(-np.inf, 0.0), (-0.2, 0.1), (0.0, np.inf)])
def test_discs_and_rings(band):
    assert assert_same(disc(37), *band) >= 1


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.int8, np.uint16,
                                   np.int16, np.uint32, np.int32])
def test_random_fields_every_dtype(dtype):
    """Noise: many curves, holes, saddles (cases 5 and 10), curves along the border."""
    rng = np.random.default_rng(7)
    values = (rng.random((23, 31)) * 100).astype(dtype)
    assert assert_same(values, 30, 70) > 3
    assert assert_same(values, 50, np.inf) > 3
    assert assert_same(values, -np.inf, 20) > 3


def test_saddles_grid_corners_nan_and_inf():
    checker = (np.indices((9, 9)).sum(axis=0) % 2).astype(float)
    assert assert_same(checker, 0.5, 1.5) > 0             # every cell a saddle
    values = disc(20)
    values[3:6, 4:9] = np.nan
    values[12, :] = np.inf
    values[15, 2:5] = -np.inf
    assert_same(values, -0.3, 0.2)
    assert_same(values, -np.inf, 0.0)
    assert_same(np.ones((6, 6)), 0.5, 1.5)                 # all inside: the border curve
    assert assert_same(np.zeros((6, 6)), 0.5, 1.5) == 0


@pytest.mark.parametrize("shape", [(1, 1), (1, 7), (7, 1), (2, 2), (3, 65)])
def test_thin_slices(shape):
    values = np.random.default_rng(3).random(shape)
    assert_same(values, 0.2, 0.7)
    assert_same(values, 0.0, 1.0)


def test_bool_slices_and_volume_slices(monkeypatch):
    """Whole volumes slice by slice (the path rawcon, tricon and splcon take), bool too."""
    g = np.linspace(-1.0, 1.0, 30)
    sphere = g[:, None, None] ** 2 + g[None, :, None] ** 2 + g[None, None, :] ** 2 - 0.5
    for data, band in [(sphere.astype(np.float32), (-1.0, 0.0)), (sphere < 0.1, (1, 1)),
                       (sphere[:, ::2, 1::3], (-0.4, 0.0))]:     # a non-contiguous view
        got = contours.volume_contours_index(data, *band, bands=True)
        monkeypatch.setattr(compiled, "_native", None)
        want = contours.volume_contours_index(data, *band, bands=True)
        monkeypatch.undo()
        assert sum(map(len, want[0])) > 10
        for got_slice, want_slice in zip(got[0] + got[1], want[0] + want[1]):
            assert len(got_slice) == len(want_slice)
            for a, b in zip(got_slice, want_slice):
                assert a.dtype == b.dtype and np.array_equal(a, b)


def test_numpy_runs_where_the_kernel_does_not():
    values = np.arange(30, dtype=np.int64).reshape(5, 6)
    assert compiled.slice_contours(values[None], 0, 5, 20) is None
    (curve,) = contours.slice_contours_index(values, 5, 20)
    assert np.array_equal(curve, contours._slice_contours_numpy(values, 5, 20)[0])


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.int16, bool])
def test_gradients_at_points_are_identical(dtype):
    """The normals of rawcon, tricon and march -close: trilinear node gradients."""
    from rqs.algorithms import normals
    from rqs.algorithms.native.normals import gradient_at

    rng = np.random.default_rng(9)
    data = rng.random((9, 11, 13)) * 50
    data = data > 25 if dtype == bool else data.astype(dtype)
    points = rng.random((500, 3)) * [14, 12, 10] - 1       # some outside: clipped
    points[:20] = np.floor(points[:20])                      # on nodes and the top faces
    for spacing in [(1.0, 1.0, 1.0), (0.5, 2.0, 0.0)]:
        got = gradient_at(data, points, spacing)
        assert np.array_equal(got, normals._gradient_at_numpy(data, points, spacing))
    thin = rng.random((1, 1, 6))
    assert np.array_equal(gradient_at(thin, points[:50], (1, 1, 1)),
                          normals._gradient_at_numpy(thin, points[:50], (1, 1, 1)))
