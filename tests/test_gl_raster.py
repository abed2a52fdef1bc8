"""glRaster, its widget command and buffers, and the rasterization of a triangle."""

import numpy as np
import pytest

from rqs.tcl.errors import TclError
from test_gl_harness import grab, make_interp

ORTHO = """
glMatrixMode projection
glLoadIdentity
glOrtho 0 {w} 0 {h} -1 1
glMatrixMode modelview
glLoadIdentity
"""


@pytest.fixture
def interp():
    return make_interp()


def expected_coverage(tri, w, h):
    """Pixels whose centre lies strictly inside the triangle (edge functions)."""
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    inside = np.ones((h, w), bool)
    (x0, y0), (x1, y1), (x2, y2) = tri
    sign = np.sign((x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0))
    for (ax, ay), (bx, by) in (((x0, y0), (x1, y1)), ((x1, y1), (x2, y2)), ((x2, y2), (x0, y0))):
        inside &= sign * ((bx - ax) * (ys - ay) - (by - ay) * (xs - ax)) > 0
    return inside


def test_red_triangle_covers_exactly_the_predicted_pixels(interp, tmp_path):
    w, h = 64, 48
    tri = [(3.3, 2.2), (60.7, 11.1), (21.9, 45.6)]
    interp.eval(f"glRaster .r -width {w} -height {h}")
    interp.eval(ORTHO.format(w=w, h=h))
    interp.eval("glClearColor -color {0 0 0 1}")
    interp.eval("glColor {1 0 0}\nglBegin triangles")
    for x, y in tri:
        interp.eval(f"glVertex {{{x} {y}}}")
    interp.eval("glEnd")
    px = grab(interp, tmp_path)
    assert px.shape == (h, w, 3)
    red = (px[..., 0] == 255) & (px[..., 1] == 0) & (px[..., 2] == 0)
    black = px.sum(axis=2) == 0
    assert np.all(red | black)
    np.testing.assert_array_equal(red, expected_coverage(tri, w, h))


def test_widget_command_and_buffers(interp):
    assert interp.eval("glRaster .a -width 32 -height 16 -db 1") == ".a"
    assert interp.eval(".a current") == "0"
    assert interp.eval(".a mapped") == "1"
    conf = interp.eval(".a configure")
    assert "{-width 32}" in conf and "{-height 16}" in conf and "{-doublebuffer 1}" in conf
    assert interp.eval(".a configure -height") == "-height 16"
    assert interp.eval(".a overlay exists") == "0"
    with pytest.raises(TclError, match="does not exist"):
        interp.eval(".a overlay active")
    interp.eval(".a overlay create -bs 4")
    assert interp.eval(".a overlay exists") == "1"
    with pytest.raises(TclError, match="already exists"):
        interp.eval(".a overlay create")
    interp.eval(".a overlay active")
    assert interp.eval(".a current") == "1"
    assert interp.eval(".a overlay current") == "1"
    assert interp.eval(".a normal current") == "0"
    assert interp.eval("glGetInteger index_bits") == "4"
    interp.eval(".a normal active")
    assert interp.eval("glGetInteger red_bits") == "8"
    assert interp.eval("glGetInteger depth_bits") == "24"
    with pytest.raises(TclError, match="mapped"):
        interp.eval(".a configure -db 0")
    interp.eval(".a configure -width 40")
    assert interp.eval(".a configure -width") == "-width 40"


def test_bad_options_and_names(interp):
    with pytest.raises(TclError, match="bad window path"):
        interp.eval("glRaster r")
    with pytest.raises(TclError, match="bad option"):
        interp.eval("glRaster .b -colour 1")
    with pytest.raises(TclError, match="not supported"):
        interp.eval("glRaster .b -redbits 12")
    with pytest.raises(TclError, match="not supported"):
        interp.eval("glRaster .b -zbs 32")
    interp.eval("glRaster .b -width 8 -height 8")
    with pytest.raises(TclError, match="already exists"):
        interp.eval("glRaster .b")
    with pytest.raises(TclError, match="bad primitive"):
        interp.eval("glBegin triangle")
    with pytest.raises(TclError, match="not supported"):
        interp.eval("glEnable line_smooth")
    with pytest.raises(TclError, match="bad capability"):
        interp.eval("glEnable lights")
    with pytest.raises(TclError, match="underflow"):
        interp.eval("glPopMatrix")
    interp.eval("glBegin points")
    with pytest.raises(TclError, match="between glBegin and glEnd"):
        interp.eval("glRotate -angle 3")
    interp.eval("glEnd")
    with pytest.raises(TclError, match="no glBegin"):
        interp.eval("glEnd")


def test_drawing_goes_to_the_active_raster(interp, tmp_path):
    interp.eval("glRaster .one -width 8 -height 8")
    interp.eval("glClearColor -color {0 0 1 1}")
    interp.eval("glRaster .two -width 8 -height 8")
    interp.eval("glClearColor -color {0 1 0 1}")
    assert np.all(grab(interp, tmp_path, "two.ppm") == [0, 255, 0])
    interp.eval(".one normal active")
    assert np.all(grab(interp, tmp_path, "one.ppm") == [0, 0, 255])
    interp.eval("destroy .one")
    assert not interp.has_command(".one")
    assert np.all(grab(interp, tmp_path, "two2.ppm") == [0, 255, 0])


def test_double_buffer_swap(interp):
    from rqs.gl.session import session

    interp.eval("glRaster .d -width 4 -height 4 -db 1")
    interp.eval("glClearColor -color {1 1 0 1}")
    raster = session(interp).raster()
    assert np.all(raster.composite() == 0)          # the front buffer still shows black
    interp.eval("glSwap")
    assert np.all(raster.composite() == [255, 255, 0])


def test_viewport_maps_the_unit_square(interp, tmp_path):
    interp.eval("glRaster .v -width 32 -height 32")
    interp.eval("glClearColor -color {0 0 0 1}")
    interp.eval("glViewport 8 4 16 8")
    interp.eval("glColor {1 1 1}")
    interp.eval("glRect -1 -1 2 2")
    px = grab(interp, tmp_path)[..., 0]
    expect = np.zeros((32, 32))
    expect[4:12, 8:24] = 255
    np.testing.assert_array_equal(px, expect)
