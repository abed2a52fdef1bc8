"""rawcon, tricon and splcon from the shell (App. C.3), with the spline commands of C.2.3.

Truth: the sphere's radius, mesh statistics counted from the grid, the
vertex counts a (u, v) grid of splmesh must have, and Tcl's error rules.
"""

import io

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.shell import make_interp
from rqs.tcl.errors import TclError


@pytest.fixture
def interp():
    interp = make_interp("rqs", [])
    for name in ("rawcon", "tricon", "splcon"):
        interp.eval(f"load_module {name}")
    interp.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume float 40 40 40 -function sph0")
    return interp


def surfaces(interp):
    return sorted(interp.eval("info commands surf*").split())


def test_tricon_and_rawcon_of_a_sphere(interp):
    mesh = interp.eval("tricon vol0 -low -1e30 -high 0")
    assert interp.eval(f"objName {mesh}") == "mesh"
    obj = registry(interp).get(mesh)
    radius = np.linalg.norm(obj.vertices, axis=1)
    assert np.abs(radius - 1.0).max() < 0.01
    assert obj.low == -1e30 and obj.high == 0.0
    # mstats reports what the mesh holds.
    stats = interp.eval(f"mstats {mesh}")
    assert f"vertices {len(obj.vertices)}" in stats and f"polygons {len(obj.faces)}" in stats

    loops = interp.eval("rawcon vol0 -low -1e30 -high 0 -npts 10")
    raw = registry(interp).get(loops)
    # One contour per slice that holds nodes strictly inside the sphere.
    g = np.linspace(-1.5, 1.5, 40)
    slices = int((np.abs(g) < 1.0).sum())
    assert len(raw.loops) == slices and len(raw.vertices) == 10 * slices
    assert f"polygons {slices}" in interp.eval(f"mstats {loops}")


def test_default_band_is_0_to_255(interp):
    interp.eval("volume byte 6 5 4")  # all zeros: every node is in 0..255
    handle = interp.eval("rawcon vol1")
    mesh = registry(interp).get(handle)
    assert len(mesh.loops) == 4
    for loop in mesh.loops:
        x, y = mesh.vertices[loop, 0], mesh.vertices[loop, 1]
        area = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
        assert area == pytest.approx(5.0 * 4.0)  # default world {0 0 0}..{5 4 3}


def test_splcon_with_spline_commands(interp):
    spline = interp.eval("splcon vol0 -low -1e30 -high 0")
    assert interp.eval(f"objName {spline}") == "spline"
    g = np.linspace(-1.5, 1.5, 40)
    slices = int((np.abs(g) < 1.0).sum())
    assert interp.eval(f"spline {spline} npatches") == str(25 * (slices - 1))
    mesh = interp.eval(f"splmesh {spline} 7 -ucurves 3 -vcurves 5")
    obj = registry(interp).get(mesh)
    assert len(obj.vertices) == (3 + 1) * (5 + 1)
    assert np.abs(np.linalg.norm(obj.vertices, axis=1) - 1.0).max() < 0.03
    control = registry(interp).get(interp.eval(f"splcontrol {spline} 7"))
    assert len(control.vertices) == 16
    assert interp.eval("spline [splcon vol0 -low -1e30 -high 0 -npts 8] npatches") == str(8 * (slices - 1))


def test_empty_results(interp):
    handle = interp.eval("tricon vol0 -low 100 -high 200")
    assert interp.eval(f"mstats {handle}").startswith("{vertices 0} {polygons 0}")
    assert interp.eval("spline [splcon vol0 -low 100 -high 200] npatches") == "0"
    assert registry(interp).get(interp.eval("rawcon vol0 -low 100 -high 200")).loops == []


def test_status_reports_progress(interp):
    interp.stderr = io.StringIO()
    interp.eval("tricon vol0 -low -1e30 -high 0 -status")
    text = interp.stderr.getvalue()
    assert "tricon: slice 40/40" in text and "triangles" in text


@pytest.mark.parametrize("command, message", [
    ("tricon", "wrong # args"),
    ("tricon sph0", "is not a volume"),
    ("tricon nothing", "is not a volume"),
    ("tricon vol0 -npts 2", "at least 3 points"),
    ("splcon vol0 -npts 1", "at least 3 points"),
    ("rawcon vol0 -npts -4", "at least 3"),
    ("tricon vol0 -npts 2.5", 'expected integer but got "2.5"'),
    ("splcon vol0 -low x", 'expected floating-point number but got "x"'),
    ("rawcon vol0 -low 5 -high 1", "greater than -high"),
    ("tricon vol0 -bogus 1", 'bad option "-bogus"'),
    ("splcon vol0 -high", 'value for "-high" missing'),
])
def test_bad_input_is_a_clear_error_and_creates_nothing(interp, command, message):
    before = surfaces(interp)
    with pytest.raises(TclError, match=message):
        interp.eval(command)
    assert surfaces(interp) == before
    # The next good call takes the next handle: nothing was half-made.
    assert interp.eval("rawcon vol0 -low -1e30 -high 0") == f"surf{len(before)}"


def test_destroyed_volume_is_an_error(interp):
    interp.eval("vol0 destroy")
    with pytest.raises(TclError, match="destroyed|no data"):
        interp.eval("tricon vol0")
