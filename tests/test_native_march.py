"""The compiled march kernel gives the numpy kernel's output exactly.

rqs.algorithms._mc_kernel is the reference: the same vertices in the same
order, the same faces and band ends, bit for bit, and the same normals to
float rounding (NaN where numpy has NaN), whatever the slab size or the
number of threads.
"""

import numpy as np
import pytest

from rqs.algorithms import _mc_kernel as reference
from rqs.algorithms import native
from rqs.algorithms.native import march as compiled

pytestmark = pytest.mark.skipif(not native.available(), reason="compiled kernels not built")


def sphere(n, dtype=np.float32):
    g = np.linspace(-1.0, 1.0, n)
    return (g[:, None, None] ** 2 + g[None, :, None] ** 2 + g[None, None, :] ** 2
            - 0.64).astype(dtype)


def assert_same(data, low, high, workers=1, **options):
    expected = reference.marching_cubes(data, low, high, **options)
    got = compiled.marching_cubes(data, low, high, workers=workers, **options)
    for name, e, g in zip(("vertices", "faces", "normals", "vertex_band"), expected, got):
        if e is None:
            assert g is None, name
            continue
        assert g.dtype == e.dtype and g.shape == e.shape, name
        if name == "normals":   # the order of a sum of squares may differ by one rounding
            np.testing.assert_allclose(g, e, rtol=0, atol=1e-15, equal_nan=True)
        else:
            assert np.array_equal(g, e, equal_nan=e.dtype.kind == "f"), name
    return expected


@pytest.mark.parametrize("n", [2, 3, 17, 64])
@pytest.mark.parametrize("band", [(-np.inf, 0.0), (-0.3, 0.1), (0.0, np.inf)])
def test_sphere(n, band):
    assert_same(sphere(n), *band)


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.int8, np.uint16,
                                   np.int16, np.uint32, np.int32])
def test_random_fields_of_every_dtype(dtype):
    rng = np.random.default_rng(7)
    data = (rng.random((19, 23, 70)) * 100).astype(dtype)
    surface = assert_same(data, 20, 60, spacing=(0.5, 2.0, 1.5), origin=(1.0, -2.0, 3.0))
    assert len(surface[1]) > 1000
    assert_same(data, 50, np.inf, normals=False)


def test_all_256_cube_cases():
    # Cube `code` (bit 4x + 2z + y of the kernel's code: that corner inside) is the
    # cell at nodes x 2i.., y 2j.., z 1.. with code = 16 j + i, in a 4 x 34 x 34
    # volume whose border keeps every case's normals on the interior formula.
    rng = np.random.default_rng(1)
    data = rng.random((4, 34, 34)) * 0.9
    for code in range(256):
        j, i = divmod(code, 16)
        for bit in range(8):
            x, z, y = bit >> 2 & 1, bit >> 1 & 1, bit & 1
            if code >> bit & 1:
                data[1 + z, 1 + 2 * j + y, 1 + 2 * i + x] += 1.0
    cases = ((data[1:3, 1:33, 1:33] >= 1.0).astype(int)
             .reshape(2, 16, 2, 16, 2).transpose(1, 3, 4, 0, 2).reshape(256, 8)
             @ (1 << np.arange(8)))
    assert list(cases) == list(range(256))      # row (x, z, y) of each cube, as the bits
    for volume in (data, data.astype(np.float32), (data * 100).astype(np.uint8)):
        scale = 100 if volume.dtype == np.uint8 else 1
        surface = assert_same(volume, scale, 2 * scale)
        assert len(surface[1]) > 256
        for code in (1, 90, 254):                               # one cell alone
            j, i = divmod(code, 16)
            cell = volume[1:3, 1 + 2 * j:3 + 2 * j, 1 + 2 * i:3 + 2 * i]
            assert len(assert_same(cell, scale, 2 * scale)[1]) > 0


def test_degenerate_and_one_node_sizes():
    for shape in [(2, 2, 2), (1, 5, 5), (5, 1, 5), (2, 2, 9), (9, 2, 2), (3, 65, 2)]:
        data = np.random.default_rng(3).random(shape).astype(np.float32)
        assert_same(data, 0.5, np.inf)


def test_uint8_and_bool_volumes():
    rng = np.random.default_rng(5)
    data = (rng.random((30, 31, 33)) * 255).astype(np.uint8)
    for band in [(0, 120), (100, 200), (1, 255), (0, 255), (300, 400)]:
        assert_same(data, *band)
    assert_same(data > 128, 1, 1)


def test_nan_nodes_and_infinite_bands():
    data = sphere(40)
    data[10:20, 5:9, 30:38] = np.nan
    assert_same(data, -0.5, 0.2)
    assert_same(data, -np.inf, np.inf)
    assert_same(data.astype(np.float64), -np.inf, 0.0)


@pytest.mark.parametrize("slab_cells", [1, 300, 5000, 1 << 19])
@pytest.mark.parametrize("workers", [1, 2, 3, 8])
def test_slabs_and_threads_do_not_change_the_output(slab_cells, workers, monkeypatch):
    monkeypatch.setattr(compiled, "THREADED_NODES", 0)
    assert_same(sphere(37), -0.2, 0.1, workers=workers, slab_cells=slab_cells)
    assert_same(sphere(29, np.float64), -np.inf, 0.0, workers=workers, slab_cells=slab_cells)


def test_progress_reaches_the_last_layer():
    calls = []
    surface = compiled.marching_cubes(sphere(50), -np.inf, 0.0,
                                      progress=lambda d, t: calls.append((d, t)))
    assert calls[-1] == (50, 50) and len(calls) > 1
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)
    assert_same(sphere(50), -np.inf, 0.0, progress=lambda d, t: None)
    assert len(surface[0])


def test_numpy_runs_where_the_kernel_does_not(monkeypatch):
    for data in (np.ones((4, 4, 4), dtype=np.int64), np.ones((4, 4, 4), dtype=">f4")):
        assert native.dtype_code(data.dtype) is None
        assert_same(data, 0.5, 1.5)
    monkeypatch.setattr(compiled, "_native", None)
    monkeypatch.setattr(native, "_native", None)
    assert native.implementation() == "numpy" and not native.available()
    assert_same(sphere(20), -np.inf, 0.0)


def test_threads_come_from_rqs_threads(monkeypatch):
    from rqs.errors import InputError

    monkeypatch.setenv("RQS_THREADS", "3")
    assert native.threads() == 3
    for bad in ("0", "two", "-1"):
        monkeypatch.setenv("RQS_THREADS", bad)
        with pytest.raises(InputError, match="RQS_THREADS"):
            native.threads()
    monkeypatch.delenv("RQS_THREADS")
    assert native.threads() >= 1
