"""The objects as a Tcl-free library: pickling, from_array/from_function conventions, errors.

scikit-image is the peer for the array conventions: its marching cubes takes
`spacing` in array-axis order, as Volume.from_array does.
"""

import math
import pickle
import random

import numpy as np
import pytest

from rqs.errors import FileAccessError, FileFormatError, InputError
from rqs.objects.base import number_text, points_text
from rqs.objects.functions import (Cylinder, Hyperboloid, MarschnerLobb, Sphere, Torus,
                                   cylinder, hyperboloid, marschner_lobb, sphere, torus)
from rqs.objects.surface import MeshSurface, SplineSurface
from rqs.objects.volume import Volume

RNG = np.random.default_rng(11)


def test_every_object_pickles_and_behaves_the_same():
    ml = MarschnerLobb()
    ml.distance(np.array([[0.1, 0.2, 0.3]]), 0.5)  # fills its KD-tree cache
    functions = [Sphere(radius=0.7, point=(0.1, 0, 0)), Cylinder(), Hyperboloid(height=2.0),
                 Torus(), ml]
    pts = RNG.uniform(-1, 1, (50, 3))
    for f in functions:
        back = pickle.loads(pickle.dumps(f))
        assert type(back) is type(f) and back.params == f.params
        np.testing.assert_array_equal(back.value(pts), f.value(pts))
        np.testing.assert_allclose(back.distance(pts, f.default_tau), f.distance(pts, f.default_tau),
                                   rtol=0, atol=1e-12)
    vol = Volume.from_function(functions[0], (5, 6, 7), "byte")
    back = pickle.loads(pickle.dumps(vol))
    np.testing.assert_array_equal(back.data, vol.data)
    assert back.scale == vol.scale and back.shape == vol.shape
    np.testing.assert_array_equal(back.world, vol.world)
    mesh = MeshSurface(RNG.uniform(size=(4, 3)), [[0, 1, 2], [0, 2, 3]], low=0.0, high=9.0,
                       volume=vol, vertex_data={"error": np.arange(4.0)})
    back = pickle.loads(pickle.dumps(mesh))
    np.testing.assert_array_equal(back.faces, mesh.faces)
    assert back.area() == mesh.area() and back.source.scale == vol.scale
    assert back.source.to_function_units(7) == mesh.source.to_function_units(7)
    spline = SplineSurface(RNG.uniform(size=(2, 4, 4, 3)))
    back = pickle.loads(pickle.dumps(spline))
    np.testing.assert_array_equal(back.patch_mesh(1).vertices, spline.patch_mesh(1).vertices)


def test_library_errors_pickle():
    for err in (InputError("bad"), FileFormatError("a.vdf", "is short", "VDF file"),
                FileAccessError("a.vdf", "cannot read VDF file: no such file", "read VDF file")):
        back = pickle.loads(pickle.dumps(err))
        assert type(back) is type(err) and str(back) == str(err)


def test_from_array_spacing_is_in_array_axis_order_as_scikit_image():
    from skimage.measure import marching_cubes

    s = Sphere(radius=0.6)
    zs, ys, xs = (np.linspace(-1, 1, n) for n in (9, 13, 17))
    data = s.value(np.stack(np.meshgrid(xs, ys, zs, indexing="xy"), -1)
                   .transpose(2, 0, 1, 3).reshape(-1, 3)).reshape(9, 13, 17).astype(np.float32)
    spacing = (2 / 8, 2 / 12, 2 / 16)  # (dz, dy, dx)
    vol = Volume.from_array(data, spacing=spacing, origin=(-1, -1, -1))
    assert vol.shape == (17, 13, 9)
    np.testing.assert_allclose(vol.world, [[-1, -1, -1], [1, 1, 1]], atol=1e-15)
    np.testing.assert_allclose(vol.spacing, spacing[::-1])
    # scikit-image's vertices are (z, y, x) in the same spacing: the same world points.
    verts = marching_cubes(data, 0.0, spacing=spacing)[0] - 1.0
    np.testing.assert_allclose(vol.value(verts[:, ::-1]), 0.0, atol=1e-6)
    # axes="xyz" takes an [x, y, z] array (nibabel's order) and the spacing with it.
    same = Volume.from_array(data.transpose(2, 1, 0), spacing=spacing[::-1], origin=(-1, -1, -1),
                             axes="xyz")
    np.testing.assert_array_equal(same.data, vol.data)
    np.testing.assert_allclose(same.world, vol.world)


@pytest.mark.parametrize("call, message", [
    (lambda: Volume.from_array(np.zeros((4, 4))), "3-D array"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2), dtype=complex)), "real numbers"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2)), dtype="byte"), "uint8"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2), np.int32) + (1 << 25)), "2\\*\\*24"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2)), spacing=(1, 1)), "spacing must be three"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2)), spacing=(1, 0, 1)), "positive"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2)), axes="yxz"), "axes"),
    (lambda: Volume.from_array(np.zeros((2, 2, 2)), spacing=(1, 1, 1),
                               world=((0, 0, 0), (1, 1, 1))), "either world"),
    (lambda: Volume.from_function(Sphere(), "byte"), "shape must be three integers"),
    (lambda: Volume.from_function(Sphere(), (4, 4, 4.5)), "shape must be three integers"),
    (lambda: Volume.from_function(Sphere(), (4, 4, 4), "double"), "byte or float"),
])
def test_mismatches_are_errors_never_reinterpretations(call, message):
    with pytest.raises(InputError, match=message):
        call()


def test_from_array_keeps_exact_values():
    ints = RNG.integers(-1000, 1000, (3, 4, 5)).astype(np.int16)
    vol = Volume.from_array(ints)
    assert vol.dtype == "float" and vol.data.dtype == np.float32
    np.testing.assert_array_equal(vol.data, ints)
    doubles = RNG.standard_normal((2, 3, 4))
    np.testing.assert_array_equal(Volume.from_array(doubles).data, doubles.astype(np.float32))
    raw = RNG.integers(0, 256, (2, 3, 4), dtype=np.uint8)
    assert Volume.from_array(raw).dtype == "byte"
    assert Volume.from_array(raw, dtype="float").data.dtype == np.float32


def test_from_function_shape_is_depth_height_width():
    s = Sphere(radius=0.5)
    vol = Volume.from_function(s, (3, 5, 7))
    assert vol.data.shape == (3, 5, 7) and vol.shape == (7, 5, 3)
    xs = np.linspace(-1, 1, 7)
    np.testing.assert_allclose(vol.data[1, 2, :], xs ** 2 - 0.25, rtol=1e-6)  # z = y = 0
    seen = []
    Volume.from_function(s, (40, 8, 8), progress=lambda done, total: seen.append((done, total)))
    assert seen and seen[-1] == (40, 40) and all(t == 40 for _, t in seen)


def test_vdf_methods_round_trip(tmp_path):
    vol = Volume.from_function(Sphere(radius=0.8), (6, 7, 8), "byte")
    vol.write_vdf(tmp_path / "s.vdf")
    back = Volume.read_vdf(tmp_path / "s.vdf")
    np.testing.assert_array_equal(back.data, vol.data)
    assert back.scale == vol.scale
    np.testing.assert_array_equal(Volume.read_vdf(tmp_path / "s.vdf", "float").data, vol.data)


def test_constructors_match_the_classes_and_check_their_input():
    assert sphere(radius=0.5, point=(0, 0, 0.1)).params == Sphere(radius=0.5, point=(0, 0, 0.1)).params
    assert cylinder().area() == Cylinder().area()
    assert hyperboloid(radius=0.5, height=2).area() == pytest.approx(2 * math.pi * 0.5 * math.hypot(0.5, 2))
    assert torus(radius=0.5, tube=0.2).area() == pytest.approx(4 * math.pi ** 2 * 0.1)
    assert marschner_lobb().params["fm"] == 6.0
    with pytest.raises(InputError, match="point must be three finite numbers"):
        sphere(point=(0, 0))
    with pytest.raises(InputError, match="world must be two points"):
        sphere(world=(0, 1))
    with pytest.raises(InputError, match="has no parameter tube"):
        Sphere(tube=1.0)


def test_number_text_is_tcls_double_format():
    from rqs.tcl.values import format_double

    rng = random.Random(3)
    values = [0.0, -0.0, 1.0, 1e16, -1.5e16, 1e17, 1e-5, 1e-4, 5e-324, math.inf, -math.inf,
              math.nan, 123456789012345678.0]
    values += [rng.uniform(-1, 1) * 10 ** rng.randint(-30, 30) for _ in range(20000)]
    values += [float(rng.randint(-10 ** 18, 10 ** 18)) for _ in range(5000)]
    assert [number_text(x) for x in values] == [format_double(x) for x in values]
    assert points_text((0.0, -1.0, 2.5), (1e20, 0.5, 3.0)) == "{0.0 -1.0 2.5} {1e+20 0.5 3.0}"


def test_messages_name_the_shells_handle_only_when_there_is_one():
    vol = Volume.from_array(np.zeros((2, 2, 2), np.float32))
    vol.destroy()
    with pytest.raises(InputError, match=r'volume "volume" has no data \(it was destroyed; '
                                         r'use "volume create"'):
        vol.min()
    vol.handle = "vol3"
    with pytest.raises(InputError, match='volume "vol3" has no data'):
        vol.min()


def test_subpackages_load_on_first_use_after_a_plain_import():
    # the README's `rqs.objects.formats.read_volume(path)` after `import rqs`, as a notebook
    # types it (was AttributeError: no attribute 'objects'); numpy still loads only then
    import subprocess
    import sys

    code = ("import sys, rqs\n"
            "assert 'numpy' not in sys.modules\n"
            "from rqs.objects.formats import read_volume\n"
            "assert rqs.objects.formats.read_volume is read_volume\n"
            "assert rqs.studies.run_study and rqs.errors.InputError is rqs.InputError\n"
            "for name in ('nosuch', '_private'):\n"
            "    assert not hasattr(rqs, name) and not hasattr(rqs.objects, name)\n")
    subprocess.run([sys.executable, "-P", "-c", code], check=True)


def test_file_names_and_what_is_written_are_checked(tmp_path):
    # QA 2026-12-17 evening: TypeError from os.path, AttributeError 'Volume' ... 'vertices'
    from rqs.objects import meshio

    vol = Volume.from_array(np.zeros((2, 2, 2), np.float32))
    for call, message in [
            (lambda: meshio.read_mesh(None), "a mesh file name must be a string or a path, not None"),
            (lambda: Volume.read(3), "a volume file name must be a string or a path, not 3"),
            (lambda: vol.write_file(None), "a volume file name must be a string or a path"),
            (lambda: meshio.write_mesh(vol, str(tmp_path / "v.ply")),
             r"only a mesh surface can be written to a mesh file, not a Volume \(volume\)")]:
        with pytest.raises(InputError, match=message):
            call()
    assert list(tmp_path.iterdir()) == []
