"""Colour-index mode, colormaps, overlays and underlays: the files written hold
the expected indices and colours."""

import numpy as np
import pytest

from rqs.tcl.errors import TclError
from test_gl_harness import make_interp, read_pnm

N = 16
ORTHO = f"glMatrixMode projection\nglOrtho 0 {N} 0 {N} -1 1\nglMatrixMode modelview"


def get(interp, path, extra=""):
    interp.eval(f"glImage get {path} {extra}")
    magic, maxval, px = read_pnm(path)
    return magic, maxval, px[::-1]


def test_index_buffer_writes_indices_to_pgm(tmp_path):
    interp = make_interp()
    interp.eval(f"glRaster .c -width {N} -height {N} -rgb 0 -bs 8")
    interp.eval(ORTHO)
    interp.eval("glClearColor -color 3")
    interp.eval("glColor 77\nglRect 0 0 8 16")
    interp.eval("glColor 300\nglRect 8 0 4 16")        # masked to 8 bits: 300 & 255 = 44
    magic, maxval, px = get(interp, tmp_path / "c.pgm")
    assert magic == b"P5" and maxval == 255
    assert np.all(px[:, :8] == 77) and np.all(px[:, 8:12] == 44) and np.all(px[:, 12:] == 3)
    with pytest.raises(TclError, match="colour-index mode"):
        interp.eval("glColor {1 0 0}")


def test_index_buffer_with_more_bits_writes_16_bit_pgm(tmp_path):
    interp = make_interp()
    interp.eval(f"glRaster .c -width {N} -height {N} -rgb 0 -bs 12")
    interp.eval(ORTHO + "\nglColor 3000\nglRect 0 0 16 16")
    magic, maxval, px = get(interp, tmp_path / "c.pgm")
    assert maxval == 4095 and np.all(px == 3000)


def test_colormap_commands_and_png_palette(tmp_path):
    from PIL import Image

    interp = make_interp()
    interp.eval(f"glRaster .c -width {N} -height {N} -rgb 0 -bs 4")
    interp.eval(ORTHO)
    interp.eval("glAddColors {3 {10 20 30} {200 0 0} {0 250 5}}")
    interp.eval("glAddColor 9 1 2 3")
    interp.eval("glClearColor -color 1\nglColor 9\nglRect 0 0 4 4")
    path = tmp_path / "c.png"
    interp.eval(f"glImage get {path}")
    img = Image.open(path)
    assert img.mode == "P"
    rgb = np.asarray(img.convert("RGB"))[::-1]
    assert np.all(rgb[:4, :4] == [1, 2, 3]) and np.all(rgb[8:, 8:] == [200, 0, 0])
    with pytest.raises(TclError, match="outside the colormap"):
        interp.eval("glAddColor 16 0 0 0")
    with pytest.raises(TclError, match="do not fit"):
        interp.eval("glAddColors {17" + " {0 0 0}" * 17 + "}")
    interp.eval("glRaster .rgb -width 4 -height 4")
    with pytest.raises(TclError, match="colour-index"):
        interp.eval("glAddColor 1 0 0 0")


def test_overlay_and_underlay_composite_with_index_zero_transparent(tmp_path):
    interp = make_interp()
    interp.eval(f"glRaster .o -width {N} -height {N}")
    interp.eval(ORTHO)
    # the normal RGBA buffer: cleared transparent, a green block on the right
    interp.eval("glClearColor -color {0 0 0 0}\nglColor {0 1 0}\nglRect 10 0 6 16")
    interp.eval(".o underlay create")
    interp.eval(".o underlay active")
    interp.eval(ORTHO)
    interp.eval("glAddColor 5 0 0 255\nglClearColor -color 5")          # blue everywhere
    interp.eval(".o overlay create -bs 2")
    interp.eval(".o overlay active")
    interp.eval(ORTHO)
    interp.eval("glAddColor 2 255 255 0\nglClearColor -color 0")         # transparent
    interp.eval("glColor 2\nglRect 0 12 16 4")                          # yellow band at the top
    magic, _maxval, overlay = get(interp, tmp_path / "o.pgm")
    assert magic == b"P5" and np.all(overlay[12:] == 2) and np.all(overlay[:12] == 0)
    magic, _maxval, shown = get(interp, tmp_path / "all.ppm", "-composite")
    assert magic == b"P6"
    assert np.all(shown[12:] == [255, 255, 0])          # overlay on top
    assert np.all(shown[:12, 10:] == [0, 255, 0])       # normal above underlay
    assert np.all(shown[:12, :10] == [0, 0, 255])       # underlay where the others are clear
    interp.eval(".o normal active")
    magic, _maxval, normal = get(interp, tmp_path / "n.ppm")
    assert magic == b"P6" and np.all(normal[:, 10:] == [0, 255, 0]) and np.all(normal[:, :10] == 0)


def test_colour_index_smooth_shading_interpolates_indices(tmp_path):
    interp = make_interp()
    interp.eval("glRaster .c -width 32 -height 4 -rgb 0")
    interp.eval("glMatrixMode projection\nglOrtho 0 32 0 4 -1 1\nglMatrixMode modelview")
    interp.eval("glBegin quads\nglColor 0\nglVertex {0 0}\nglColor 64\nglVertex {32 0}\n"
                "glVertex {32 4}\nglColor 0\nglVertex {0 4}\nglEnd")
    _m, _v, px = get(interp, tmp_path / "s.pgm")
    # both triangles of the quad give index 64 x / 32 at a pixel centre x; GL keeps
    # the integer part
    x = np.arange(32) + 0.5
    expect = np.floor(2 * x)
    assert np.abs(px[0] - expect).max() <= 1
