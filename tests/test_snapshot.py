"""snapshot, glColorBar and the named colormaps (issue 17: pictures in one line).

The truths are independent of the code under test: matplotlib's tables of
viridis, cividis and coolwarm, the sphere's radial normals, and pixels read
back with PIL or an independent Netpbm reader.
"""

import numpy as np
import pytest
from test_gl_harness import read_pnm

from rqs.tcl.errors import TclError

mpl = pytest.importorskip("matplotlib")


def cmap(name, t):
    """matplotlib's colour of `name` at t, as 0..255 integers."""
    return np.round(np.asarray(mpl.colormaps[name](t))[..., :3] * 255).astype(np.int64)


@pytest.fixture
def interp():
    from rqs.shell import make_interp

    interp = make_interp("test", [])
    interp.eval("load_module march; load_module pdp; load_module ivp")
    interp.eval("set f [fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}]\n"
                "set v [volume float 24 24 24 -function $f]\n"
                "set s [march $v -low [$v min] -high 0]")
    return interp


def pixels(path):
    """RGB (h, w, 3) int64, top row first."""
    return read_pnm(str(path))[2]


BACKGROUND = np.array([20, 20, 26])   # {0.08 0.08 0.1} in bytes


def test_named_colormaps_are_the_published_ones():
    from rqs.gl import colormaps

    t = np.linspace(0, 1, 256)
    for name in ("viridis", "cividis"):
        np.testing.assert_array_equal(colormaps.named(name), cmap(name, t))
    # coolwarm is computed by Moreland's Msh interpolation; matplotlib samples his table
    cool = colormaps.named("coolwarm").astype(np.int64)
    assert np.abs(cool - cmap("coolwarm", t)).max() <= 4
    middle = cool[127:129].mean(axis=0)
    assert np.ptp(middle) < 6 and middle.min() > 215    # a neutral near-white middle
    # the default stays the computed perceptual map: lightness rises from dark to light
    lab = colormaps.srgb_to_lab(colormaps.named("rqs") / 255.0)
    assert np.diff(lab[:, 0]).min() > -0.5 and lab[-1, 0] - lab[0, 0] > 70


def test_srgb_to_lab_inverts_lab_to_srgb():
    from rqs.gl import colormaps

    rgb = np.random.default_rng(1).random((50, 3))
    np.testing.assert_allclose(colormaps.lab_to_srgb(colormaps.srgb_to_lab(rgb)), rgb, atol=1e-9)
    # D65 white is L* = 100, a* = b* = 0
    np.testing.assert_allclose(colormaps.srgb_to_lab([[1.0, 1.0, 1.0]])[0], [100, 0, 0], atol=1e-3)


def test_plain_snapshot_is_framed_and_lit(interp, tmp_path):
    out = tmp_path / "s.ppm"
    assert interp.eval(f"snapshot $s {out}") == ""
    px = pixels(out)
    assert px.shape == (360, 360, 3)
    inside = np.any(px != BACKGROUND, axis=2)
    rows, cols = np.nonzero(inside[30:])        # below the panel's label
    # framed: the sphere fills most of the panel and is centred in it
    assert rows.max() - rows.min() > 0.8 * 330 and cols.max() - cols.min() > 0.8 * 360
    assert abs((cols.max() + cols.min()) / 2 - 180) < 6
    # lit: shading varies across the surface, brightest towards the key light (upper left)
    lum = px[30:].sum(axis=2).astype(float)
    sphere = lum[inside[30:]]
    assert sphere.std() > 40
    h, w = lum.shape
    upper_left = lum[h // 4:h // 2, w // 4:w // 2][inside[30:][h // 4:h // 2, w // 4:w // 2]]
    lower_right = lum[h // 2:3 * h // 4, w // 2:3 * w // 4][inside[30:][h // 2:3 * h // 4,
                                                                        w // 2:3 * w // 4]]
    assert upper_left.mean() > lower_right.mean() + 60


def test_error_snapshot_has_a_colour_bar_with_the_range_colours(interp, tmp_path):
    out = tmp_path / "e.ppm"
    result = interp.eval(f"snapshot $s {out} -error pdp -reference $f -colormap viridis")
    # the range is the one pdpImage measures (its result, %e)
    expect = interp.eval("pdpImage $f $s").split()
    assert result.split() == expect
    px = pixels(out)
    assert px.shape == (360, 360 + 130, 3)
    right = px[:, 360:]
    low_rows = np.nonzero(np.all(right == cmap("viridis", 0.0), axis=2))[0]
    high_rows = np.nonzero(np.all(right == cmap("viridis", 1.0), axis=2))[0]
    # the bar: the minimum's colour at its bottom, the maximum's at its top (image rows
    # grow downwards), each over a band as wide as the bar
    assert len(low_rows) >= 10 and len(high_rows) >= 10
    assert high_rows.max() < low_rows.min()
    # halfway up the bar, the colour of the middle of the range
    mid_row = (high_rows.min() + low_rows.max()) // 2
    col = np.nonzero(np.all(right[low_rows.max()] == cmap("viridis", 0.0), axis=1))[0][0]
    assert np.abs(right[mid_row, col] - cmap("viridis", 0.5)).max() <= 12
    # the surface itself is coloured by its error: viridis's blues and greens, which the
    # plain tan surface never shows
    def bluish(path):
        p = pixels(path)[40:320, 40:320]
        return (p[..., 2] > p[..., 0])[np.any(p != BACKGROUND, axis=2)].mean()
    interp.eval(f"snapshot $s {tmp_path / 'plain.ppm'}")
    assert bluish(out) > 0.2 and bluish(tmp_path / "plain.ppm") == 0


def test_stored_error_is_used_without_a_reference(interp, tmp_path):
    with pytest.raises(TclError, match="no per-vertex error.*-reference.*pdpImage"):
        interp.eval(f"snapshot $s {tmp_path / 'x.ppm'} -error pdp")
    assert not (tmp_path / "x.ppm").exists()
    stored = interp.eval("ivpImage $f $s")
    assert interp.eval(f"snapshot $s {tmp_path / 'x.ppm'} -error ivp") == stored


def test_side_by_side_panels_share_one_range_and_frame(interp, tmp_path):
    interp.eval("set s2 [march [volume float 12 12 12 -function $f] -low -1 -high 0]")
    out = tmp_path / "two.png"
    result = interp.eval(f"snapshot $s $s2 {out} -error pdp -reference $f "
                         "-labels {fine coarse} -size 700x300")
    from PIL import Image

    img = np.asarray(Image.open(out).convert("RGB")).astype(np.int64)
    assert img.shape == (300, 700, 3)
    lo, hi = map(float, result.split())
    ranges = [list(map(float, interp.eval(f"pdpImage $f {s}").split())) for s in ("$s", "$s2")]
    assert lo == pytest.approx(min(r[0] for r in ranges), rel=1e-6)
    assert hi == pytest.approx(max(r[1] for r in ranges), rel=1e-6)
    # both spheres are drawn at the same scale: equal silhouette widths
    panel = (700 - 130) // 2
    widths = []
    for k in range(2):
        inside = np.any(img[40:, k * panel:(k + 1) * panel] != BACKGROUND, axis=2)
        cols = np.nonzero(inside.any(axis=0))[0]
        widths.append(cols.max() - cols.min())
    assert abs(widths[0] - widths[1]) <= 0.04 * widths[0]


def test_meshes_without_normals_get_area_weighted_normals():
    from rqs.gl.snapshot import vertex_normals
    from rqs.objects.surface import MeshSurface  # noqa: F401  (the type snapshot draws)

    # an octahedron: every vertex normal is the vertex direction
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    faces = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                      [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    np.testing.assert_allclose(vertex_normals(v, faces), v, atol=1e-12)
    # a big and a small triangle sharing a vertex: the big one dominates
    v = np.array([[0, 0, 0], [10, 0, 0], [0, 10, 0], [0, -0.1, 0], [0, 0, 0.1]], float)
    n = vertex_normals(v, np.array([[0, 1, 2], [0, 3, 4]]))
    assert n[0] @ [0, 0, 1] > 0.99


def test_a_surface_without_normals_is_shaded(interp, tmp_path):
    from rqs.modules.registry import get_surface

    surf = get_surface(interp, interp.eval("set s"))
    surf.normals = None
    interp.eval(f"snapshot $s {tmp_path / 'n.ppm'}")
    px = pixels(tmp_path / "n.ppm")[30:]
    lum = px.sum(axis=2)[np.any(px != BACKGROUND, axis=2)]
    assert lum.std() > 40
    assert surf.normals is None          # the user's surface is left as it was


def test_snapshot_leaves_the_active_raster_alone(interp, tmp_path):
    interp.eval("glRaster .r -width 16 -height 16\nglClearColor -color {0 1 0 1}\n"
                "glMatrixMode projection\nglOrtho 0 1 0 1 -1 1")
    from rqs.gl.session import session

    raster = session(interp).current
    interp.eval(f"snapshot $s {tmp_path / 'a.ppm'} -error pdp -reference $f")
    interp.eval(f"glImage get {tmp_path / 'r.ppm'}")
    assert np.all(pixels(tmp_path / "r.ppm") == [0, 255, 0])
    assert session(interp).current is raster and list(session(interp).rasters) == [".r"]
    assert raster.layer.state.viewport == (0, 0, 16, 16)
    assert raster.layer.state.projection[0, 0] == pytest.approx(2.0)


@pytest.mark.parametrize("args, message", [
    ("$s", "wrong # args"),
    ("$s out.ppm -size 10", 'bad size "10"'),
    ("$s out.ppm -error area", 'bad -error "area"|bad value "area"|must be none, pdp'),
    ("$s out.ppm -reference $f", "-reference needs -error"),
    ("$s out.ppm -error pdp -reference $f -colormap rainbow", 'bad colormap "rainbow"'),
    ("$s $s out.ppm -labels {one}", "1 labels for 2 surfaces"),
    ("$s out.ppm -view {30}", "a view {azimuth elevation}"),
    ("$s out.txt", "cannot tell the image format"),
    ("vol0 out.ppm", '"vol0" is not a surface'),
    ("$s out.ppm -size 20x20 -error pdp -reference $f", "too small"),
])
def test_bad_arguments_are_clear_errors(interp, args, message):
    with pytest.raises(TclError, match=message):
        interp.eval(f"snapshot {args}")


def test_gl_colorbar_draws_into_the_raster_and_keeps_its_state(interp, tmp_path):
    interp.eval("glRaster .c -width 120 -height 300\nglClearColor -color {0 0 0 1}\n"
                "glMatrixMode modelview\nglRotate -angle 30 -x 0 -y 0 -z 1")
    interp.eval("glColorBar 0 1 -colormap cividis -x 10 -y 10 -width 20 -height 256 "
                "-label err")
    interp.eval(f"glImage get {tmp_path / 'c.ppm'}")
    px = pixels(tmp_path / "c.ppm")[::-1]        # bottom row first, as GL counts y
    # one row per colormap entry: row 10 + k is entry k
    t = np.linspace(0, 1, 256)
    np.testing.assert_array_equal(px[10:266, 20], cmap("cividis", t))
    np.testing.assert_array_equal(px[10, 10:30], np.tile(cmap("cividis", 0.0), (20, 1)))
    # text beside the ends and above the bar
    assert px[10:30, 33:60].max() > 150 and px[250:266, 33:60].max() > 150
    assert px[270:295, 5:40].max() > 150
    # the modelview the script set is still the current matrix
    from rqs.gl.session import session

    m = session(interp).layer().state.modelview
    assert m[0, 1] == pytest.approx(-0.5)
