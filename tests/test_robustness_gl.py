"""Robustness of the C.5 rendering commands against bad input (team rule).

Every bad argument gives a clear Tcl error, never an "internal error" (a
Python exception the interpreter wrapped), and leaves the raster and the
objects as they were.
"""

import pytest

from rqs.shell import make_interp
from rqs.tcl.errors import TclError


@pytest.fixture(scope="module")
def interp():
    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 0.8; volume float 10 10 10 -function sph0")
    interp.eval("march vol0 -low -1 -high 0")
    interp.eval("glRaster .qa -width 16 -height 16")
    interp.qa_stats = interp.eval("mstats surf0")
    return interp


def clean_error(interp, script, fragment):
    with pytest.raises(TclError) as info:
        interp.eval(script)
    message = str(info.value)
    assert "internal error" not in message, f"{script!r}: {message}"
    assert fragment.lower() in message.lower(), f"{script!r}: {message!r} lacks {fragment!r}"
    assert interp.eval("expr {6 * 7}") == "42"
    assert interp.eval("mstats surf0") == interp.qa_stats
    assert interp.eval("info commands .qa") == ".qa"


CASES = [
    ("glRaster", "wrong # args"),
    ("glRaster .qa2 -width abc", 'expected integer but got "abc"'),
    ("glRaster .qa2 -width -5", "at least 1x1"),
    ("glRaster .qa2 -bogus 1", 'bad option "-bogus"'),
    ("glRaster .qa -width 8 -height 8", "already exists"),
    (".qa", "wrong # args"),
    (".qa foo", 'bad option "foo"'),
    (".qa configure -width abc", "expected integer"),
    (".qa overlay foo", 'bad option "foo"'),
    ("glColor", "wrong # args"),
    ("glColor {1 2}", "RGBA colour"),
    ("glColor {a b c}", '"a" is not a number'),
    ("glVertex a b c", '"a" is not a number'),
    ("glBegin FOO", 'bad primitive "FOO"'),
    ("glEnable BOGUS", 'bad capability "BOGUS"'),
    ("glMatrixMode foo", 'bad mode "foo"'),
    ("glLoadMatrix {1 2 3}", "16 numbers"),
    ("glViewport 0 0 -1 -1", "negative"),
    ("glMesh vol0", "not a surface"),
    ("glMesh nosuch", '"nosuch"'),
    ("glMeshErrorImage surf0 abc 1", "floating-point"),
    ("glImage", "wrong # args"),
    ("glImage foo", 'bad command "foo"'),
    ("glImage get /nonexistent/dir/x.ppm", "no such file"),
    ("glImage put /nonexistent.ppm", "no such file"),
    ("glVolumeSlice vol0 999", "outside"),
    ("glVolumeSlice vol0 abc", "expected integer"),
    ("glVolumeSlice sph0 0", "not a volume"),
    ("glContour vol0 -slice 999", "outside"),
    ("glContour vol0 -bogus", 'bad option "-bogus"'),
    ("glContour vol0 -npts 1", "-npts"),
    ("glContour vol0 -npts 100000000", "too large"),
    ("glCallList 999", "not defined"),
    ("glPointSize -1", "positive"),
    ("glGetInteger BOGUS", 'bad parameter "BOGUS"'),
]


@pytest.mark.parametrize("script,fragment", CASES)
def test_bad_gl_arguments(interp, script, fragment):
    clean_error(interp, script, fragment)


def test_absurd_raster_size_is_refused_clearly(interp):
    clean_error(interp, "glRaster .qa3 -width 100000 -height 100000", "100000")


def widget_subcommands(interp, path):
    with pytest.raises(TclError) as info:
        interp.eval(f"{path} qa-bogus")
    names = str(info.value).split("must be ", 1)[1].replace(", or ", ", ").replace(" or ", ", ")
    return [n.strip() for n in names.split(",")]


QUERIES = {"exists", "current", "active"}  # take no arguments


def test_raster_widget_and_buffer_subcommands_refuse_junk(interp):
    subs = widget_subcommands(interp, ".qa")
    assert {"current", "mapped", "configure", "normal", "overlay", "underlay"} <= set(subs)
    for sub in subs:
        if sub == "destroy":
            continue
        with pytest.raises(TclError) as info:
            interp.eval(f".qa {sub} {' '.join(['x'] * 9)}")
        assert "internal error" not in str(info.value)
    for buffer in ("normal", "overlay", "underlay"):
        for sub in set(widget_subcommands(interp, f".qa {buffer}")) - QUERIES:
            with pytest.raises(TclError) as info:
                interp.eval(f".qa {buffer} {sub} {' '.join(['x'] * 9)}")
            assert "internal error" not in str(info.value)
    assert interp.eval("info commands .qa") == ".qa"
    assert interp.eval(".qa current") == "0"


@pytest.mark.parametrize("sub", sorted(QUERIES))
def test_buffer_queries_refuse_extra_arguments(interp, sub):
    with pytest.raises(TclError, match="wrong # args"):
        interp.eval(f".qa normal {sub} x x")
