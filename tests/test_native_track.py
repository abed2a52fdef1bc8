"""The compiled track kernel gives the numpy kernel's output exactly.

Each step of rqs.algorithms._track_kernel (the padded 1-voxels, the sorted
boundary face keys, the face across each edge, the seed's component and the
shared quad corners) is compared with its compiled namesake on the same
input, dtype included.
"""

import numpy as np
import pytest

from rqs.algorithms import _track_kernel as reference
from rqs.algorithms import native
from rqs.algorithms.native import track as compiled

pytestmark = pytest.mark.skipif(not native.available(), reason="compiled kernels not built")


def sphere(n, dtype=np.float32):
    g = np.linspace(-1.0, 1.0, n)
    return (g[:, None, None] ** 2 + g[None, :, None] ** 2 + g[None, None, :] ** 2
            - 0.64).astype(dtype)


def same(a, b):
    return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b)


def assert_same(data, low, high, seed=None):
    """Run both kernels step by step on the same input; returns the tracked face count."""
    padded = reference.inside_padded(data, low, high)
    got = compiled.inside_padded(data, low, high)
    if padded is None:
        assert got is None
        return 0
    assert same(got, padded)
    keys = reference.boundary_faces(padded)
    assert same(compiled.boundary_faces(padded), keys)
    if not len(keys):
        return 0
    neighbours = reference.face_neighbours(keys, padded)
    assert same(compiled.face_neighbours(keys, padded), neighbours)
    start = reference.seed_face(keys, padded, seed)
    mask = reference.surface_component(keys, neighbours, start)
    assert same(compiled.surface_component(keys, neighbours, start), mask)
    faces, lattice = reference.face_quads(keys[mask], padded.shape)
    got_faces, got_lattice = compiled.face_quads(keys[mask], padded.shape)
    assert same(got_faces, faces) and same(got_lattice, lattice)
    return len(faces)


@pytest.mark.parametrize("n", [1, 2, 3, 16, 65])
@pytest.mark.parametrize("band", [(-np.inf, 0.0), (-0.3, 0.1)])
def test_sphere(n, band):
    assert_same(sphere(n), *band)


def test_hollow_sphere_from_either_sheet():
    data = sphere(40)
    assert_same(data, -0.3, 0.1)
    assert_same(data, -0.3, 0.1, seed=(20, 20, 4))
    assert_same(data, -0.3, 0.1, seed=(20, 4, 20))


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.int16, np.int32])
def test_random_fields(dtype):
    rng = np.random.default_rng(11)
    data = (rng.random((17, 21, 70)) * 100).astype(dtype)
    assert assert_same(data, 30, 70) > 0
    assert assert_same(data, 50, np.inf) > 0


def test_degenerate_sizes_and_bool_volumes():
    rng = np.random.default_rng(2)
    for shape in [(2, 2, 2), (1, 1, 1), (1, 5, 1), (3, 2, 65), (9, 1, 9)]:
        data = rng.random(shape).astype(np.float32)
        assert_same(data, 0.3, 0.8)
        assert_same(data > 0.4, 1, 1)
    assert_same(np.zeros((3, 3, 3), np.uint8), 1, 2)
    assert_same(np.ones((3, 3, 3), np.uint8), 1, 2)


def test_numpy_runs_where_the_kernel_does_not(monkeypatch):
    data = np.ones((4, 5, 6), dtype=np.int64)
    assert native.dtype_code(data.dtype) is None
    assert_same(data, 0.5, 1.5)
    monkeypatch.setattr(compiled, "_native", None)
    assert assert_same(sphere(20), -np.inf, 0.0) > 0


def whole_tracks(monkeypatch, data, low, high, **options):
    """track_array through the compiled kernel and through numpy's, on the same input."""
    from rqs.algorithms.tracking import track_array

    spacing = options.pop("spacing", (1.0, 1.0, 1.0))
    origin = options.pop("origin", (0.0, 0.0, 0.0))
    got = track_array(data, spacing, origin, low, high, **options)
    with monkeypatch.context() as m:
        m.setattr(compiled, "_native", None)
        want = track_array(data, spacing, origin, low, high, **options)
    return got, want


def assert_same_surface(got, want):
    for name in ("vertices", "faces", "normals", "vertex_band"):
        a, b = getattr(got, name), getattr(want, name)
        assert a.dtype == b.dtype and a.shape == b.shape, name
        assert np.array_equal(a, b), name       # bit for bit: no tolerance


@pytest.mark.parametrize("options", [
    {}, {"close": True}, {"every": True}, {"seed": (20, 20, 4)},
    {"spacing": (0.5, 1.25, 3.0), "origin": (-1.0, 2.0, 0.25)},
])
def test_whole_track_is_identical(monkeypatch, options):
    """Pieces, box walls, corners, band ends and gradient normals: C against numpy."""
    data = sphere(40)
    data[:, :, 35:] = sphere(40)[:, :, :5]      # a second, smaller piece cut by the box
    got, want = whole_tracks(monkeypatch, data, -0.3, 0.1, **options)
    assert len(got.faces) > 0
    assert_same_surface(got, want)


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.int16, bool])
def test_whole_track_on_random_fields(monkeypatch, dtype):
    rng = np.random.default_rng(5)
    data = rng.random((15, 19, 23)) * 100
    data = data > 50 if dtype == bool else data.astype(dtype)
    bands = [(1, 1)] if dtype == bool else [(30, 70), (-np.inf, 50), (50, np.inf)]
    for low, high in bands:
        for options in ({}, {"every": True, "close": True}):
            got, want = whole_tracks(monkeypatch, data, low, high, **options)
            assert len(got.faces) > 0
            assert_same_surface(got, want)


def test_whole_track_with_nan_flat_and_thin_grids(monkeypatch):
    """NaN 0-voxels (nearer band end), flat grey levels (face normals), one-node axes."""
    data = sphere(24, np.float64)
    data[5:9, 3:20, 10:14] = np.nan
    data[:, :, :6] = -0.1                                   # flat: zero gradient
    got, want = whole_tracks(monkeypatch, data, -0.3, 0.1, every=True, close=True)
    assert_same_surface(got, want)
    for shape in [(1, 7, 9), (6, 1, 5), (1, 1, 4)]:
        thin = np.random.default_rng(1).random(shape)
        got, want = whole_tracks(monkeypatch, thin, 0.2, 0.7, every=True, close=True)
        assert len(got.faces) > 0
        assert_same_surface(got, want)
