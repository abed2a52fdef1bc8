"""Volumes: node-centred sampling, Sec. 2.2 quantization, trilinear values, units, limits."""

import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from rqs.errors import InputError
from rqs.objects.functions import Hyperboloid, Sphere
from rqs.objects.volume import Volume, check_dimensions

RNG = np.random.default_rng(7)
WORLD = ((-1.5, -1.5, -1.5), (1.5, 1.5, 1.5))


def grid_values(world, w, h, d, func):
    """Independent node-centred grid: x_i = xmin + i (xmax − xmin)/(w − 1), as numpy [z, y, x]."""
    x = np.linspace(world[0][0], world[1][0], w)
    y = np.linspace(world[0][1], world[1][1], h)
    z = np.linspace(world[0][2], world[1][2], d)
    Z, Y, X = np.meshgrid(z, y, x, indexing="ij")
    return func(X, Y, Z), (x, y, z)


def sphere_formula(X, Y, Z):
    return (X - 0.1) ** 2 + (Y + 0.2) ** 2 + Z ** 2 - 1.0


def test_float_sampling_matches_numpy_grid():
    s = Sphere(radius=1.0, point=(0.1, -0.2, 0.0), world=WORLD)
    vol = Volume.from_function(s, (9, 12, 17), "float")
    ref, _ = grid_values(WORLD, 17, 12, 9, sphere_formula)
    assert vol.data.dtype == np.float32 and vol.data.shape == (9, 12, 17)
    np.testing.assert_array_equal(vol.data, ref.astype(np.float32))
    assert vol.shape == (17, 12, 9)
    assert vol.spacing == pytest.approx((3 / 16, 3 / 11, 3 / 8))
    np.testing.assert_array_equal(vol.origin, WORLD[0])
    assert vol.scale is None


def test_byte_quantization_runs_down_from_the_functions_own_range():
    """Design note 6: v' = 255 − floor((v − min)/(max − min) · 255), min and max the sphere's own."""
    s = Sphere(radius=1.0, point=(0.1, -0.2, 0.0), world=WORLD)
    vol = Volume.from_function(s, (22, 21, 20), "byte")
    ref, _ = grid_values(WORLD, 20, 21, 22, sphere_formula)
    fmin, fmax = s.min(), s.max()
    assert fmin == -1.0  # the centre lies in the world: F's minimum is −r²
    expected = np.array([min(255, max(0, 255 - math.floor((v - fmin) / (fmax - fmin) * 255)))
                         for v in ref.ravel()], dtype=np.uint8).reshape(ref.shape)
    np.testing.assert_array_equal(vol.data, expected)
    assert vol.scale == (fmax, fmin)  # the values of byte 0 and byte 255
    assert vol.to_function_units(255) == fmin and vol.to_function_units(0) == fmax


def test_byte_quantization_is_section_2_2_as_an_option():
    s = Sphere(radius=1.0, point=(0.1, -0.2, 0.0), world=WORLD)
    vol = Volume.from_function(s, (22, 21, 20), "byte", quantize="up")
    ref, _ = grid_values(WORLD, 20, 21, 22, sphere_formula)
    fmin, fmax = ref.min(), ref.max()
    # v' = floor((v − min)/(max − min) · N), N = 255, written out per element.
    expected = np.array([min(255, max(0, math.floor((v - fmin) / (fmax - fmin) * 255)))
                         for v in ref.ravel()], dtype=np.uint8).reshape(ref.shape)
    assert vol.data.dtype == np.uint8
    np.testing.assert_array_equal(vol.data, expected)
    assert vol.scale == pytest.approx((fmin, fmax), rel=1e-15)
    assert vol.data.max() == 255 and vol.data.min() == 0


def test_default_world_and_function_world():
    vol = Volume("float", 5, 4, 3)
    np.testing.assert_array_equal(vol.world, [[0, 0, 0], [4, 3, 2]])
    assert vol.spacing == (1.0, 1.0, 1.0)
    h = Hyperboloid(world=((-2, -1, 0), (2, 1, 3)))
    vol = Volume.from_function(h, (5, 5, 5), "float")
    np.testing.assert_array_equal(vol.world, [[-2, -1, 0], [2, 1, 3]])


def test_value_at_nodes_equals_samples_and_bad_outside():
    vol = Volume.from_array(RNG.uniform(-5, 5, (4, 5, 6)).astype(np.float32),
                            world=((0, 0, 0), (2.5, 2, 1.5)), bad=-99.0)
    k, j, i = np.meshgrid(range(4), range(5), range(6), indexing="ij")
    nodes = np.stack([i.ravel() * 0.5, j.ravel() * 0.5, k.ravel() * 0.5], axis=1)
    np.testing.assert_array_equal(vol.value(nodes), vol.data.ravel().astype(np.float64))
    outside = np.array([[-0.01, 1, 1], [1, 2.01, 1], [1, 1, 1.6], [np.nan, 0, 0]])
    np.testing.assert_array_equal(vol.value(outside), [-99.0] * 4)


def test_trilinear_matches_independent_interpolators():
    data = RNG.uniform(0, 255, (6, 7, 8)).astype(np.uint8)
    world = ((-1, 0, 2), (3, 1.5, 4))
    vol = Volume.from_array(data, world=world)
    x, y, z = (np.linspace(world[0][a], world[1][a], n) for a, n in enumerate((8, 7, 6)))
    oracle = RegularGridInterpolator((z, y, x), data.astype(np.float64))
    p = np.stack([RNG.uniform(-1, 3, 500), RNG.uniform(0, 1.5, 500), RNG.uniform(2, 4, 500)], axis=1)
    np.testing.assert_allclose(vol.value(p), oracle(p[:, ::-1]), rtol=1e-12, atol=1e-12)
    # And by hand at one point: the weighted sum of the cell's 8 corners.
    q = np.array([0.3, 0.4, 2.9])
    fi = (q - world[0]) / (np.array(world[1]) - world[0]) * [7, 6, 5]
    i0 = np.floor(fi).astype(int)
    t = fi - i0
    total = 0.0
    for a in (0, 1):
        for b in (0, 1):
            for c in (0, 1):
                weight = (t[0] if a else 1 - t[0]) * (t[1] if b else 1 - t[1]) * (t[2] if c else 1 - t[2])
                total += weight * float(data[i0[2] + c, i0[1] + b, i0[0] + a])
    assert vol.value(q)[0] == pytest.approx(total, rel=1e-12)


def test_resampling_a_volume_is_trilinear():
    s = Sphere(world=WORLD)
    fine = Volume.from_function(s, (33, 33, 33), "float")
    coarse = Volume.from_function(fine, (11, 10, 12), "float")
    x, y, z = (np.linspace(-1.5, 1.5, n) for n in (33, 33, 33))
    oracle = RegularGridInterpolator((z, y, x), fine.data.astype(np.float64))
    _, (cx, cy, cz) = grid_values(WORLD, 12, 10, 11, sphere_formula)
    Z, Y, X = np.meshgrid(cz, cy, cx, indexing="ij")
    expected = oracle(np.stack([Z.ravel(), Y.ravel(), X.ravel()], axis=1)).reshape(11, 10, 12)
    np.testing.assert_allclose(coarse.data, expected.astype(np.float32), rtol=1e-6, atol=1e-6)
    np.testing.assert_array_equal(coarse.world, fine.world)


def test_byte_from_byte_keeps_units_and_scale():
    s = Sphere(world=WORLD)
    src = Volume.from_function(s, (17, 17, 17), "byte")
    dst = Volume.from_function(src, (17, 17, 17), "byte")
    np.testing.assert_array_equal(dst.data, src.data)   # the same nodes: the same bytes
    assert dst.scale == src.scale


def test_units_round_trip():
    s = Sphere(world=WORLD)
    vol = Volume.from_function(s, (16, 16, 16), "byte")
    fmin, fmax = vol.scale
    assert vol.to_function_units(0) == pytest.approx(fmin)
    assert vol.to_function_units(255) == pytest.approx(fmax)
    for level in (0.0, 17.5, 212.0, 255.0):
        assert vol.from_function_units(vol.to_function_units(level)) == pytest.approx(level)
    levels = np.array([1.0, 100.0])
    np.testing.assert_allclose(vol.to_function_units(levels), fmin + levels / 255 * (fmax - fmin))
    plain = Volume("float", 2, 2, 2)
    assert plain.to_function_units(3.5) == 3.5 and plain.from_function_units(3.5) == 3.5


def test_create_destroy_clear_world():
    vol = Volume("byte", 3, 3, 3, bad=7.6)
    vol.clear()
    assert np.all(vol.data == 8)
    vol.create(5, 2, 4)
    assert vol.data.shape == (4, 2, 5) and np.all(vol.data == 0)
    np.testing.assert_array_equal(vol.world, [[0, 0, 0], [4, 1, 3]])  # default world follows
    vol.set_world(((0, 0, 0), (1, 1, 1)))
    vol.create(3, 3, 3)
    np.testing.assert_array_equal(vol.world, [[0, 0, 0], [1, 1, 1]])  # an explicit one stays
    vol.destroy()
    assert vol.data is None
    with pytest.raises(InputError, match="destroyed"):
        vol.min()
    with pytest.raises(InputError, match="min < max"):
        Volume("float", 3, 3, 3).set_world(((0, 0, 0), (1, 0, 1)))


def test_limits_refused_before_allocation():
    for dims in ((0, 4, 4), (4, -1, 4), (4, 4, 0)):
        with pytest.raises(InputError, match="positive"):
            check_dimensions("byte", *dims)
    with pytest.raises(InputError, match="memory"):
        Volume("float", 1 << 20, 1 << 20, 1 << 10)
    with pytest.raises(InputError, match="byte or float"):
        check_dimensions("double", 2, 2, 2)


def test_single_node_axis():
    vol = Volume.from_array(np.arange(6, dtype=np.float32).reshape(1, 2, 3))
    assert vol.spacing == (1.0, 1.0, 0.0)
    np.testing.assert_allclose(vol.value([[1.5, 0.5, 0.0], [0, 0, 0.1]]), [3.0, vol.bad])


def test_a_file_too_large_for_a_float_volume_is_refused_before_converting(tmp_path):
    """A clinician's 400³ uint8 scan fits as bytes but not as float32 under the
    process's memory limit: refused with the sizes, as the grid form (QA B40: it was
    numpy's MemoryError, 'not enough memory', after the read)."""
    raw = tmp_path / "scan.raw"
    with open(raw, "wb") as f:
        f.truncate(400 ** 3)                                # sparse: nothing written
    script = f"""
import resource, numpy as np, rqs
from rqs.objects.formats import read_raw
used = int(open("/proc/self/statm").read().split()[0]) * resource.getpagesize()
resource.setrlimit(resource.RLIMIT_AS, (used + 200 * 2**20, resource.RLIM_INFINITY))
data = read_raw({str(raw)!r}, (400, 400, 400), dtype="uint8", mmap=False)
try:
    rqs.Volume.from_volume_data(data, "float")
except rqs.InputError as err:
    print("refused:", err)
print(rqs.Volume.from_volume_data(data, "byte").shape)
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    need = 400 ** 3 * 4 / 2 ** 20                           # float32 samples, MiB
    assert f"refused: a float volume of 400x400x400 needs about {need:.1f} MiB" in out.stdout
    assert out.stdout.rstrip().endswith("(400, 400, 400)")
