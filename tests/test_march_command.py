"""The march command (App. C.3) through the interpreter: results, progress and bad input."""

import io

import numpy as np
import pytest

from rqs.algorithms import march
from rqs.shell import make_interp
from rqs.tcl.errors import TclError


@pytest.fixture
def interp():
    interp = make_interp("rqs", [])
    interp.eval("load_module march.so InstallMarch")
    interp.eval("fsphere -radius 1.0 -point {0 0 0} -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume byte 24 24 24 -function sph0")
    interp.eval("volume float 20 20 20 -function sph0")
    return interp


def polygons(interp, surface):
    """The polygon count mstats reports: {vertices N} {polygons M} {extents ...}."""
    assert interp.eval(f"lindex [lindex [mstats {surface}] 1] 0") == "polygons"
    return int(interp.eval(f"lindex [lindex [mstats {surface}] 1] 1"))


def surfaces(interp):
    return sorted(interp.eval("info commands surf*").split())


def test_march_returns_a_mesh_with_the_band_as_given(interp):
    from rqs.modules.registry import registry

    assert interp.eval("march vol0 -low 0 -high 40") == "surf0"
    assert interp.eval("objName surf0") == "mesh"
    assert float(interp.eval("slow surf0")) == 0.0
    assert float(interp.eval("shigh surf0")) == 40.0
    surface = registry(interp).get("surf0")
    volume = registry(interp).get("vol0")
    assert surface.volume is volume
    expect = march(volume, 0, 40)
    assert polygons(interp, "surf0") == len(expect.faces) > 0
    assert np.array_equal(surface.vertices, expect.vertices)
    # Byte levels: 40 is F = min + 40/255 (max - min) in the sphere's units.
    level = volume.to_function_units(40.0)
    assert np.allclose(np.linalg.norm(surface.vertices, axis=1), np.sqrt(level + 1.0), atol=0.1)


def test_defaults_are_0_and_255(interp):
    from rqs.modules.registry import registry

    interp.eval("march vol0")               # every byte value is inside 0..255: nothing to cut
    assert float(interp.eval("slow surf0")) == 0.0 and float(interp.eval("shigh surf0")) == 255.0
    assert polygons(interp, "surf0") == 0
    # On the float volume (F from -1 to 5.75) the band 0..255 is the sphere's outside,
    # so its surface faces into the sphere: negative enclosed volume.
    interp.eval("march vol1")
    inverted = registry(interp).get("surf1")
    assert polygons(interp, "surf1") > 0
    assert inverted.enclosed_volume() == pytest.approx(-4 / 3 * np.pi, rel=0.05)


def test_empty_band_is_an_empty_surface(interp):
    for script in ("march vol0", "march vol0 -low 256 -high 300", "march vol1 -low 10 -high 20"):
        name = interp.eval(script)
        assert polygons(interp, name) == 0


def test_status_reports_progress_on_the_interpreters_stderr(interp):
    interp.stderr = io.StringIO()
    interp.eval("march vol0 -low 0 -high 40 -status")
    text = interp.stderr.getvalue()
    assert "march: " in text and "100%" in text and "triangles" in text


@pytest.mark.parametrize("script, message", [
    ("march", 'wrong # args: should be "march volumeName'),
    ("march nosuch", '"nosuch" is not a volume object'),
    ("march sph0", '"sph0" is not a volume object'),
    ("march vol0 -low abc", 'expected floating-point number but got "abc"'),
    ("march vol0 -high", 'value for "-high" missing'),
    ("march vol0 -bogus 3", 'bad option "-bogus": must be -close, -high, -low, or -status'),
    ("march vol0 -low NaN", "-low must be a number"),
])
def test_bad_input_is_a_clear_error_and_creates_nothing(interp, script, message):
    before = surfaces(interp)
    with pytest.raises(TclError, match=message.replace("(", r"\(").replace("?", r"\?")):
        interp.eval(script)
    assert surfaces(interp) == before


def test_destroyed_volume(interp):
    interp.eval("vol0 destroy")
    with pytest.raises(TclError, match='volume "vol0" has no data'):
        interp.eval("march vol0")
    assert surfaces(interp) == []


def test_interactive_sessions_show_progress_on_large_volumes(interp, monkeypatch):
    import rqs.modules.plugin as plugin

    interp.stderr = io.StringIO()
    interp.eval("march vol0 -low 0 -high 40")
    assert interp.stderr.getvalue() == ""             # batch: quiet without -status
    interp.eval("set ::tcl_interactive 1")
    monkeypatch.setattr(plugin, "LARGE_VOLUME", 24 ** 3)
    interp.eval("march vol0 -low 0 -high 40")
    assert "100%" in interp.stderr.getvalue()
    interp.stderr = io.StringIO()
    monkeypatch.setattr(plugin, "LARGE_VOLUME", 24 ** 3 + 1)
    interp.eval("march vol0 -low 0 -high 40")
    assert interp.stderr.getvalue() == ""


def test_inverted_band_is_an_error_like_the_contour_commands(interp):
    # QA finding I1: an inverted band is a typing slip; rawcon/tricon/splcon refuse it too.
    interp.eval("load_module track")
    for command in ("march", "track"):
        with pytest.raises(TclError, match=f"{command}: -low 3.0 is greater than -high 1.0"):
            interp.eval(f"{command} vol0 -low 3 -high 1")
