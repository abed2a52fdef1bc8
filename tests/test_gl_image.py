"""glImage get and put: PPM/PGM/PNG files, subimages, raster position, zoom, unpack modes."""

import shutil
import subprocess

import numpy as np
import pytest

from rqs.tcl.errors import TclError
from test_gl_harness import grab, make_interp, read_pnm

N = 16


@pytest.fixture
def interp():
    interp = make_interp()
    interp.eval(f"glRaster .i -width {N} -height {N}")
    interp.eval(f"glMatrixMode projection\nglOrtho 0 {N} 0 {N} -1 1\nglMatrixMode modelview")
    interp.eval("glClearColor -color {0 0 0 1}")
    return interp


def write_ppm(path, rgb_top_first):
    h, w = rgb_top_first.shape[:2]
    path.write_bytes(b"P6\n%d %d\n255\n" % (w, h) + rgb_top_first.astype(np.uint8).tobytes())


def test_get_subimage_and_file_orientation(interp, tmp_path):
    interp.eval("glColor {1 0 0}\nglRect 0 0 4 2")       # bottom-left corner
    path = tmp_path / "sub.ppm"
    interp.eval(f"glImage get {path} -x 2 -y 1 -width 5 -height 3")
    magic, maxval, px = read_pnm(path)
    assert magic == b"P6" and maxval == 255 and px.shape == (3, 5, 3)
    # files hold the top row first: the red row y = 1 is the file's last row
    assert np.all(px[2, :2] == [255, 0, 0]) and np.all(px[2, 2:] == 0) and np.all(px[:2] == 0)
    with pytest.raises(TclError, match="outside"):
        interp.eval(f"glImage get {path} -x 10 -width 10")


def test_png_get(interp, tmp_path):
    from PIL import Image

    interp.eval("glColor {0 0.5 1}\nglRect 0 8 16 8")
    path = tmp_path / "a.png"
    interp.eval(f"glImage get {path}")
    img = np.asarray(Image.open(path))
    assert img.shape == (N, N, 3)
    assert np.all(img[:8] == [0, 128, 255]) and np.all(img[8:] == 0)


def test_put_at_raster_position_with_zoom(interp, tmp_path):
    image = np.zeros((2, 3, 3), np.uint8)
    image[0] = [255, 0, 0]      # top row red
    image[1] = [0, 0, 255]      # bottom row blue
    path = tmp_path / "in.ppm"
    write_ppm(path, image)
    interp.eval("glRasterPos 4 5\nglPixelZoom 2 3")
    interp.eval(f"glImage put {path}")
    px = grab(interp, tmp_path)
    expect = np.zeros((N, N, 3), np.int64)
    expect[5:8, 4:10] = [0, 0, 255]      # the bottom image row, 3 pixels tall
    expect[8:11, 4:10] = [255, 0, 0]
    np.testing.assert_array_equal(px, expect)


def test_put_round_trip_and_unpack_skip(interp, tmp_path):
    rng = np.random.default_rng(4)
    image = rng.integers(0, 256, (5, 7, 3)).astype(np.uint8)
    path = tmp_path / "r.ppm"
    write_ppm(path, image)
    interp.eval("glRasterPos 0 0")
    interp.eval(f"glImage put {path}")
    px = grab(interp, tmp_path, "r2.ppm")
    np.testing.assert_array_equal(px[:5, :7], image[::-1])
    interp.eval("glClearColor\nglPixelStore unpack_skip_pixels 2\nglPixelStore unpack_skip_rows 1")
    interp.eval(f"glImage put {path}")
    px = grab(interp, tmp_path, "r3.ppm")
    # GL skips rows from the bottom of the image in memory, pixels from the left
    np.testing.assert_array_equal(px[:4, :5], image[::-1][1:, 2:])
    assert np.all(px[4:] == 0) and np.all(px[:, 5:] == 0)


def test_put_checks_the_colour_model(interp, tmp_path):
    path = tmp_path / "g.pgm"
    path.write_bytes(b"P5\n2 2\n255\n" + bytes([1, 2, 3, 4]))
    with pytest.raises(TclError, match="colour-index"):
        interp.eval(f"glImage put {path}")
    interp.eval("glRaster .c -width 4 -height 4 -rgb 0")
    interp.eval("glRasterPos -1 -1")        # the identity projection: window (0, 0)
    interp.eval(f"glImage put {path}")
    interp.eval(f"glImage get {tmp_path / 'c.pgm'}")
    _m, _v, px = read_pnm(tmp_path / "c.pgm")
    assert np.all(px[2:, :2] == [[1, 2], [3, 4]])


def test_invalid_raster_position_draws_nothing(interp, tmp_path):
    path = tmp_path / "w.ppm"
    write_ppm(path, np.full((2, 2, 3), 255))
    interp.eval("glRasterPos 40 4")
    interp.eval(f"glImage put {path}")
    assert np.all(grab(interp, tmp_path) == 0)
    with pytest.raises(TclError, match="couldn't read"):
        interp.eval(f"glImage put {tmp_path / 'missing.ppm'}")
    with pytest.raises(TclError, match="bad command"):
        interp.eval(f"glImage take {path}")


def test_get_refuses_a_name_whose_format_it_cannot_tell(interp, tmp_path):
    # QA B4: as meshwrite does; no suffix or .ppm/.pgm/.pnm is PNM, .png is PNG.
    with pytest.raises(TclError, match="cannot tell the image format"):
        interp.eval(f"glImage get {tmp_path / 'out.xyz'}")
    assert not (tmp_path / "out.xyz").exists()
    interp.eval(f"glImage get {tmp_path / 'plain'}")
    assert (tmp_path / "plain").read_bytes().startswith(b"P6")


@pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh not installed")
def test_file_errors_give_tcls_reason(interp, tmp_path):
    """A directory as the image file: the reason is Tcl's errno text, as tclsh's
    `open DIR w` and rqs's other writers say it (QA B36: was Python's "Is a directory")."""
    script = f'catch {{open {tmp_path} w}} r; puts [lindex [split $r :] end]'
    reason = subprocess.run(["tclsh"], input=script, capture_output=True, text=True).stdout.strip()
    assert reason == "illegal operation on a directory"
    for command in (f"glImage get {tmp_path}", f"glImage put {tmp_path}"):
        with pytest.raises(TclError) as err:
            interp.eval(command)
        assert str(err.value).endswith(f'image "{tmp_path}": {reason}')
