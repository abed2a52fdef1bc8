"""Every algorithm entry point refuses a bad argument with an rqs error that names it
(QA B20: march(v, "a", 0) raised TypeError), before any work; good calls still work."""

import numpy as np
import pytest

import rqs
from rqs import algorithms as alg
from rqs.errors import InputError, ParameterError
from rqs.objects.volume import Volume

VOLUME = Volume.from_function(rqs.sphere(radius=0.8), (8, 8, 8), "float")
DATA = VOLUME.data
UNIT, ZERO = (1.0, 1.0, 1.0), (0.0, 0.0, 0.0)

CASES = [
    (lambda: alg.march(VOLUME, "a", 0), ParameterError, "low must be a number, not 'a'"),
    (lambda: alg.march(VOLUME, 0, None), ParameterError, "high must be a number, not None"),
    (lambda: alg.march(VOLUME, [1], 0), ParameterError, r"low must be a number, not \[1\]"),
    (lambda: alg.march(None), InputError, "expected a Volume or an array"),
    (lambda: alg.march(rqs.sphere(), -1, 0), InputError,
     r"expected a Volume or an array data\[z, y, x\], not a Sphere \(function\)"),
    (lambda: alg.tricon(alg.march(VOLUME, -1, 0)), InputError, r"not a MeshSurface \(surface\)"),
    (lambda: alg.march(np.full((3, 3, 3), "a")), InputError, "samples must be numbers"),
    (lambda: alg.march(np.full((3, 3, 3), None)), InputError, "samples must be numbers"),
    (lambda: alg.march(VOLUME, -1, 0, progress=5), ParameterError, "progress must be a function"),
    (lambda: alg.march_array(DATA, "ab", ZERO, -1, 0), InputError, "spacing must be three"),
    (lambda: alg.march_array(DATA, (1, 2), ZERO, -1, 0), InputError, "spacing must be three"),
    (lambda: alg.march_array(DATA, UNIT, ZERO, "a", 0), ParameterError, "low must be a number"),
    (lambda: alg.march_array(DATA[0], UNIT, ZERO, -1, 0), InputError, "expected a 3-d array"),
    (lambda: alg.track_array(DATA, UNIT, ZERO, "a", 0), ParameterError, "low must be a number"),
    (lambda: alg.track(VOLUME, "a", 0), ParameterError, "low must be a number"),
    (lambda: alg.track(VOLUME, -1, 0, seed="a"), ParameterError, "seed must be a voxel"),
    (lambda: alg.track(VOLUME, -1, 0, seed=(1, 2)), ParameterError, "seed must be a voxel"),
    (lambda: alg.track(VOLUME, -1, 0, seed=(3.5, 3, 3)), ParameterError,
     "seed must be an integer, not 3.5"),
    (lambda: alg.rawcon(VOLUME, "a", 0), ParameterError, "low must be a number"),
    (lambda: alg.rawcon(DATA, -1, 0, origin=(0, np.nan, 0)), InputError, "origin must be three"),
    (lambda: alg.rawcon(DATA, -1, 0, spacing=(0, 1, 1)), InputError, "spacing must be positive"),
    (lambda: alg.tricon(VOLUME, -1, 0, progress="x"), ParameterError, "progress must be"),
    (lambda: alg.splcon(DATA, -1, 0, spacing="abc"), InputError, "spacing must be three"),
    (lambda: alg.slice_contours(VOLUME, "a", -1, 0), ParameterError, "slice must be an integer"),
    (lambda: alg.slice_contours(VOLUME, 1.5, -1, 0), ParameterError, "slice must be an integer"),
    (lambda: alg.slice_contours(VOLUME, 3, "a", 0), ParameterError, "low must be a number"),
    (lambda: alg.slice_contours(VOLUME, 3, -1, 0, npts="a"), ParameterError, "npts must be an"),
    (lambda: alg.volume_contours(VOLUME, "a", 0), ParameterError, "low must be a number"),
]


@pytest.mark.parametrize("call, kind, message", CASES)
def test_bad_arguments_raise_rqs_errors(call, kind, message):
    with pytest.raises(kind, match=message):
        call()


def test_numpy_scalars_and_one_node_axes_are_accepted():
    # numpy numbers are numbers; a one-slice volume has spacing 0 along z (C.2.2)
    low, high = np.float32(-1), np.int64(0)
    a = alg.march(VOLUME, low, high)
    b = alg.march(VOLUME, -1.0, 0.0)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    assert alg.track(VOLUME, -1, 0, seed=np.array([4, 4, 4])).faces.shape[1] == 4
    flat = Volume.from_array(DATA[3:4])
    assert flat.spacing[2] == 0.0
    assert len(alg.rawcon(flat, -1, 0).loops) == len(alg.slice_contours(VOLUME, 3, -1, 0))
