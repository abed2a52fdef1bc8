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
