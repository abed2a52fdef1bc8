"""C.1 datatypes: point, RGB, RGBA, colormap and the `colormap FILE` reader."""

import pytest

from rqs.modules.datatypes import (format_colormap, parse_colormap, parse_point, parse_point3,
                                   parse_rgb, parse_rgba, read_ppm_colormap)
from rqs.tcl.errors import TclError


def test_points():
    assert parse_point("1 2") == [1.0, 2.0]
    assert parse_point("1 2 3") == [1.0, 2.0, 3.0, 1.0]      # w defaults to 1.0
    assert parse_point("1 2 3 0.5") == [1.0, 2.0, 3.0, 0.5]
    assert parse_point3("2 4 6 2") == (1.0, 2.0, 3.0)          # homogeneous → Cartesian
    assert parse_point3(".1 5 -1e2") == (0.1, 5.0, -100.0)
    for bad, form in (("1", "point"), ("1 2 3 4 5", "point"), ("a b", "point"), ("{1 2", "point")):
        with pytest.raises(TclError, match=r"expected a point \{x y \?z\? \?w\?\}"):
            parse_point(bad)
    with pytest.raises(TclError, match=r'expected a 3-D point \{x y z \?w\?\} but got "1 2"'):
        parse_point3("1 2")
    with pytest.raises(TclError, match='"q" is not a number'):
        parse_point3("1 q 3")
    with pytest.raises(TclError, match="w must not be 0"):
        parse_point3("1 2 3 0")


def test_rgb_clamps_integers():
    assert parse_rgb("0 128 255") == (0, 128, 255)
    assert parse_rgb("-5 300 12") == (0, 255, 12)
    with pytest.raises(TclError, match=r"expected an RGB colour \{r g b\}"):
        parse_rgb("1 2")
    with pytest.raises(TclError, match='"1.5" is not an integer'):
        parse_rgb("1.5 2 3")


def test_rgba_clamps_floats_and_defaults_alpha():
    assert parse_rgba("0.5 0.25 1") == (0.5, 0.25, 1.0, 1.0)
    assert parse_rgba("-1 2 0.5 0.3") == (0.0, 1.0, 0.5, 0.3)
    with pytest.raises(TclError, match=r"expected an RGBA colour \{r g b \?a\?\}"):
        parse_rgba("1 2 3 4 5")


def test_colormap_list():
    assert parse_colormap("2 {1 2 3} {255 0 7}") == [(1, 2, 3), (255, 0, 7)]
    assert format_colormap([(1, 2, 3), (255, 0, 7)]) == "2 {1 2 3} {255 0 7}"
    with pytest.raises(TclError, match="the count says 3 entries but 2 follow"):
        parse_colormap("3 {1 2 3} {4 5 6}")
    with pytest.raises(TclError, match="is not an integer"):
        parse_colormap("x {1 2 3}")
    with pytest.raises(TclError, match="RGB colour"):
        parse_colormap("1 {1 2}")


def test_colormap_file_p3_and_p6(tmp_path):
    p3 = tmp_path / "a.ppm"
    p3.write_text("P3\n# a comment\n3 1\n255\n0 0 0  128 64 32\n255 255 255\n")
    assert read_ppm_colormap(str(p3)) == [(0, 0, 0), (128, 64, 32), (255, 255, 255)]
    p6 = tmp_path / "b.ppm"
    p6.write_bytes(b"P6\n2 1\n255\n" + bytes([1, 2, 3, 250, 251, 252]))
    assert read_ppm_colormap(str(p6)) == [(1, 2, 3), (250, 251, 252)]
    # maxval 15 rescales to 0..255.
    p3b = tmp_path / "c.ppm"
    p3b.write_text("P3 2 1 15 0 15 5 15 0 0")
    assert read_ppm_colormap(str(p3b)) == [(0, 255, 85), (255, 0, 0)]


@pytest.mark.parametrize("content, message", [
    (b"P5\n2 1\n255\n\x00\x00", "not a PPM image"),
    (b"P3\n2 2\n255\n" + b"0 " * 12, "n×1 image, not 2×2"),
    (b"P3\n2 1\n255\n1 2 3", "expected 6 pixel values, found 3"),
    (b"P6\n2 1\n255\n\x01\x02", "expected 6 bytes of pixel data, found 2"),
    (b"P3\n2", "header is incomplete"),
    (b"P3\n1 1\n255\n1 2 300", "exceeds maxval"),
    (b"P3\nx 1\n255\n", "bad PPM header field"),
])
def test_colormap_file_errors(tmp_path, content, message):
    path = tmp_path / "bad.ppm"
    path.write_bytes(content)
    with pytest.raises(TclError, match=message) as err:
        read_ppm_colormap(str(path))
    assert str(path) in err.value.message


def test_colormap_missing_file(tmp_path):
    with pytest.raises(TclError, match="couldn't read colormap"):
        read_ppm_colormap(str(tmp_path / "nothing.ppm"))
