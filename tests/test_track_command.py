"""The track command (App. C.3) through the interpreter: options, results and bad input."""

import io

import numpy as np
import pytest

from rqs.algorithms import track
from rqs.shell import make_interp
from rqs.tcl.errors import TclError


@pytest.fixture
def interp():
    interp = make_interp("rqs", [])
    interp.eval("load_module track.so InstallTrack")
    interp.eval("fsphere -radius 1.0 -point {0 0 0} -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    # Sec. 2.2's upward bytes: levels 0..40 are the sphere's inside.
    interp.eval("volume byte 20 20 20 -function sph0 -quantize up")
    return interp


def surfaces(interp):
    return sorted(interp.eval("info commands surf*").split())


def test_track_returns_a_quad_mesh(interp):
    from rqs.modules.registry import registry

    assert interp.eval("track vol0 -low 0 -high 40") == "surf0"
    surface = registry(interp).get("surf0")
    volume = registry(interp).get("vol0")
    assert surface.faces.shape[1] == 4 and surface.normals.shape == surface.vertices.shape
    assert surface.volume is volume
    assert (float(interp.eval("slow surf0")), float(interp.eval("shigh surf0"))) == (0.0, 40.0)
    expect = track(volume, 0, 40)
    assert np.array_equal(surface.faces, expect.faces)
    polygons = interp.eval("lindex [lindex [mstats surf0] 1] 1")
    assert int(polygons) == len(expect.faces)
    # The 1-voxels are those with levels 0..40; the surface encloses exactly them.
    voxel = np.prod(volume.spacing)
    inside = int(((volume.data >= 0) & (volume.data <= 40)).sum())
    assert surface.enclosed_volume() == pytest.approx(inside * voxel)


def test_normals_and_seed_options(interp):
    from rqs.modules.registry import registry

    interp.eval("track vol0 -low 0 -high 40 -normals -seed {10 10 10}")
    surface = registry(interp).get("surf0")
    assert surface.normals.shape == surface.vertices.shape
    assert np.allclose(np.linalg.norm(surface.normals, axis=1), 1.0)
    assert surface.polygon_count == track(registry(interp).get("vol0"), 0, 40).polygon_count


def test_status_and_empty_band(interp):
    interp.stderr = io.StringIO()
    name = interp.eval("track vol0 -low 300 -high 400 -status")
    assert interp.eval(f"lindex [lindex [mstats {name}] 1] 1") == "0"
    assert "track: 0 faces kept" in interp.stderr.getvalue()


@pytest.mark.parametrize("script, message", [
    ("track", 'wrong # args: should be "track volumeName'),
    ("track sph0", '"sph0" is not a volume object'),
    ("track vol0 -high x", 'expected floating-point number but got "x"'),
    ("track vol0 -normal", None),           # a unique prefix of -normals is accepted
    ("track vol0 -seed", 'value for "-seed" missing'),
    ("track vol0 -seed {1 2}", "expected a voxel {x y z} of integers"),
    ("track vol0 -seed {1 2 x}", '"x" is not a number'),
    ("track vol0 -seed {1.5 2 3}", "expected a voxel {x y z} of integers"),
    ("track vol0 -seed {20 0 0}", r"seed voxel \{20 0 0\} is outside the grid"),
    ("track vol0 -low 0 -high 40 -seed {0 0 0}", r"seed voxel \{0 0 0\} is not inside the band"),
    ("track vol0 -bogus", ('bad option "-bogus": must be -all, -close, -high, -low, -normals, '
                           '-seed, or -status')),
    ("track vol0 -all -seed {10 10 10}", "-seed and -all cannot be given together"),
])
def test_bad_input(interp, script, message):
    before = surfaces(interp)
    if message is None:
        assert interp.eval(script) == "surf0"
        return
    with pytest.raises(TclError, match=message):
        interp.eval(script)
    assert surfaces(interp) == before


def test_destroyed_volume(interp):
    interp.eval("vol0 destroy")
    with pytest.raises(TclError, match='volume "vol0" has no data'):
        interp.eval("track vol0")


def test_two_sheet_hyperboloid_from_the_shell_gives_one_sheet():
    """Sec. 6.2.4: tracking a hyperboloid of two sheets reconstructs one of them."""
    from scipy import ndimage

    from rqs.modules.registry import registry

    interp = make_interp("rqs", [])
    interp.eval("load_module track")
    interp.eval("load_module march")
    interp.eval("hyperboloid -radius 1.0 -height 1.0 -world {-2 -2 -2} {2 2 2}")
    interp.eval("volume float 33 33 33 -function hyp0")
    # F = x² + y² − z² <= −0.5: the insides of both sheets (z < −0.7 and z > 0.7).
    # The sheets are the same size: the first in scan order; -close keeps its box faces.
    tracked = registry(interp).get(interp.eval("track vol0 -low -100 -high -0.5 -close"))
    marched = registry(interp).get(interp.eval("march vol0 -low -100 -high -0.5"))
    data = registry(interp).get("vol0").data
    inside = (data >= -100) & (data <= -0.5)
    labels, count = ndimage.label(inside)
    assert count == 2
    assert tracked.vertices[:, 2].max() < 0 < marched.vertices[:, 2].max()
    assert marched.vertices[:, 2].min() < 0
    # The tracked sheet encloses exactly the voxels of the lower piece.
    voxel = np.prod(registry(interp).get("vol0").spacing)
    lower = int((labels == labels[0, 16, 16]).sum())
    assert tracked.enclosed_volume() == pytest.approx(lower * voxel)
    # Its faces are the lower piece's boundary faces: half of all, the sheets being mirror images.
    padded = np.pad(labels == labels[0, 16, 16], 1).astype(np.int8)
    faces = sum(int(np.abs(np.diff(padded, axis=a)).sum()) for a in range(3))
    padded = np.pad(inside, 1).astype(np.int8)
    assert tracked.polygon_count == faces == sum(
        int(np.abs(np.diff(padded, axis=a)).sum()) for a in range(3)) // 2
