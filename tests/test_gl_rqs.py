"""glMesh, glMeshErrorImage, glContour and glVolumeSlice, and the mesh buffer cache."""

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.objects.surface import MeshSurface
from rqs.objects.volume import Volume
from rqs.tcl.errors import TclError
from test_gl_harness import grab, make_interp, read_pnm

N = 32


@pytest.fixture
def interp():
    interp = make_interp()
    interp.eval(f"glRaster .m -width {N} -height {N}")
    interp.eval(f"glMatrixMode projection\nglOrtho 0 {N} 0 {N} -10 10\nglMatrixMode modelview")
    interp.eval("glClearColor -color {0 0 0 1}")
    return interp


def square_mesh(x0, y0, x1, y1, quads=False):
    v = np.array([[x0, y0, 0], [x1, y0, 0], [x1, y1, 0], [x0, y1, 0]], float)
    faces = np.array([[0, 1, 2, 3]]) if quads else np.array([[0, 1, 2], [0, 2, 3]])
    return MeshSurface(v, faces, normals=np.tile([0, 0, 1.0], (4, 1)))


def add(interp, obj, prefix):
    return registry(interp).add(obj, prefix)


def test_mesh_covers_its_faces_and_uses_its_normals(interp, tmp_path):
    surf = add(interp, square_mesh(4, 8, 20, 24), "surf")
    interp.eval("glColor {1 1 0}")
    interp.eval(f"glMesh {surf}")
    px = grab(interp, tmp_path)
    expect = np.zeros((N, N, 3), np.int64)
    expect[8:24, 4:20] = [255, 255, 0]
    np.testing.assert_array_equal(px, expect)
    # lit: the mesh's own normals face the default light, whatever glNormal says
    interp.eval("glClearColor\nglEnable lighting\nglEnable light0\nglNormal {0 0 -1}")
    interp.eval(f"glMesh {surf}")
    assert abs(grab(interp, tmp_path, "l.ppm")[16, 10, 0] - round(0.84 * 255)) <= 1


def test_quad_mesh_in_line_mode_hides_the_diagonal(interp, tmp_path):
    surf = add(interp, square_mesh(4.5, 4.5, 27.5, 27.5, quads=True), "surf")
    interp.eval("glPolygonMode front_and_back line")
    interp.eval(f"glMesh {surf}")
    px = grab(interp, tmp_path)[..., 0] > 0
    assert not px[8:24, 8:24].any() and px[4, 8:24].all() and px[8:24, 27].all()


def test_buffers_are_uploaded_once_and_rebuilt_on_change(interp, tmp_path):
    from rqs.gl import draw_rqs

    mesh = square_mesh(0, 0, 8, 8)
    surf = add(interp, mesh, "surf")
    interp.eval(f"glMesh {surf}")
    entry = draw_rqs._cache[mesh]
    interp.eval(f"glMesh {surf}")
    assert draw_rqs._cache[mesh] is entry           # redrawn from the same buffers
    mesh.vertices[:, 0] += 16                        # changed in place
    interp.eval(f"glClearColor\nglMesh {surf}")
    assert draw_rqs._cache[mesh] is not entry
    px = grab(interp, tmp_path)[..., 0]
    assert np.all(px[:8, 16:24] == 255) and np.all(px[:8, :16] == 0)
    mesh.vertices = mesh.vertices + [0, 16, 0]       # replaced
    interp.eval(f"glClearColor\nglMesh {surf}")
    assert np.all(grab(interp, tmp_path, "b.ppm")[16:24, 16:24, 0] == 255)


def test_mesh_loops_are_drawn_as_closed_lines(interp, tmp_path):
    v = np.array([[4.5, 4.5, 0], [20.5, 4.5, 0], [20.5, 20.5, 0]], float)
    surf = add(interp, MeshSurface(v, loops=[np.array([0, 1, 2])]), "surf")
    interp.eval(f"glMesh {surf}")
    px = grab(interp, tmp_path)[..., 0] > 0
    assert px[4, 6:19].all() and px[6:19, 20].all() and px[12, 12]
    assert not px[10, 16]


def test_error_image_in_colour_index_mode(interp, tmp_path):
    interp.eval(f"glRaster .e -width {N} -height {N} -rgb 0")
    interp.eval(f"glMatrixMode projection\nglOrtho 0 {N} 0 {N} -10 10\nglMatrixMode modelview")
    interp.eval("glShadeModel flat")
    mesh = square_mesh(0, 0, 32, 32)
    mesh.vertex_data["error"] = np.array([0.0, 0.5, 1.0, 2.0])
    surf = add(interp, mesh, "surf")
    interp.eval(f"glMeshErrorImage {surf} 0 2")
    interp.eval(f"glImage get {tmp_path / 'e.pgm'}")
    _m, _v, px = read_pnm(tmp_path / "e.pgm")
    px = px[::-1]
    # flat: each triangle takes its last vertex's index, round(e / 2 * 255)
    assert px[28, 2] == 255 and px[2, 28] == 128      # (0,2,3) ends at 3; (0,1,2) at 2


def test_error_image_in_rgba_uses_the_perceptual_colormap(interp, tmp_path):
    from rqs.gl.colormaps import perceptual

    mesh = square_mesh(0, 0, 32, 32)
    mesh.vertex_data["error"] = np.full(4, 3.0)
    surf = add(interp, mesh, "surf")
    interp.eval(f"glMeshErrorImage {surf} 1 5")
    px = grab(interp, tmp_path)
    cmap = perceptual(256)
    assert np.abs(px[16, 16] - cmap[128].astype(int)).max() <= 1   # (3 - 1) / 4 of the way
    lightness = cmap.astype(float) @ [0.299, 0.587, 0.114]
    assert np.all(np.diff(lightness) > -1.0)          # dark to light
    interp.eval(f"glMeshErrorImage {surf} 1 4 -colormap {{2 {{0 0 0}} {{255 0 0}}}}")
    assert np.all(grab(interp, tmp_path, "c.ppm")[16, 16] == [255, 0, 0])
    bare = add(interp, square_mesh(0, 0, 1, 1), "surf")
    with pytest.raises(TclError, match="no per-vertex error"):
        interp.eval(f"glMeshErrorImage {bare} 0 1")


def test_volume_slice_draws_the_slice_as_an_image(interp, tmp_path):
    data = np.zeros((3, 4, 5), np.uint8)
    data[1] = np.arange(20).reshape(4, 5) * 10
    vol = add(interp, Volume.from_array(data), "vol")
    interp.eval("glRasterPos 2 3")
    interp.eval(f"glVolumeSlice {vol} 1")
    px = grab(interp, tmp_path)
    np.testing.assert_array_equal(px[3:7, 2:7, 0], data[1])     # slice row y at window y + 3
    interp.eval(f"glClearColor\nglVolumeSlice {vol} 1 -low 50 -high 100")
    px = grab(interp, tmp_path, "s.ppm")[3:7, 2:7, 1]
    np.testing.assert_array_equal(px, np.where((data[1] >= 50) & (data[1] <= 100), 255, 0))
    with pytest.raises(TclError, match="outside"):
        interp.eval(f"glVolumeSlice {vol} 3")


def test_contour_of_a_disc_lies_on_the_circle(interp, tmp_path):
    y, x = np.mgrid[0:32, 0:32]
    disc = (np.hypot(x - 15.5, y - 15.5) <= 10).astype(np.uint8) * 200
    vol = add(interp, Volume.from_array(np.stack([disc, disc])), "vol")
    # node (i, j) is at world (i, j); pixel (i, j) has its centre at (i + 0.5, j + 0.5)
    interp.eval(f"glContour {vol} -low 100 -high 255")
    px = grab(interp, tmp_path)[..., 0] > 0
    r = np.hypot(*(np.array(np.nonzero(px)[::-1]) + 0.5 - 15.5))
    assert px.sum() > 40 and np.all(np.abs(r - 10) < 1.5)
    interp.eval(f"glClearColor\nglContour {vol} -low 100 -high 255 -npts 12 -display control")
    assert (grab(interp, tmp_path, "c.ppm")[..., 0] > 0).sum() > 30
    interp.eval(f"glClearColor\nglContour {vol} -low 100 -high 255 -npts 12 -display spline")
    px = grab(interp, tmp_path, "s.ppm")[..., 0] > 0
    r = np.hypot(*(np.array(np.nonzero(px)[::-1]) + 0.5 - 15.5))
    assert px.sum() > 40 and np.all(np.abs(r - 10) < 1.5)
    assert "-display" in interp.eval(f"glContour {vol} -help")
    with pytest.raises(TclError, match="at least 3"):
        interp.eval(f"glContour {vol} -npts 2")
    with pytest.raises(TclError, match="outside"):
        interp.eval(f"glContour {vol} -slice 2")


def test_mesh_in_a_display_list_and_bad_surfaces(interp, tmp_path):
    from rqs.objects.surface import SplineSurface

    surf = add(interp, square_mesh(0, 0, 8, 8), "surf")
    interp.eval(f"glNewList 1 compile\nglMesh {surf}\nglTranslate -x 8\nglEndList")
    interp.eval("glCallList 1\nglCallList 1")
    px = grab(interp, tmp_path)[..., 0]
    assert np.all(px[:8, :16] == 255) and np.all(px[:, 16:] == 0) and np.all(px[8:] == 0)
    spline = add(interp, SplineSurface(np.zeros((1, 4, 4, 3))), "surf")
    with pytest.raises(TclError, match="splmesh"):
        interp.eval(f"glMesh {spline}")
    with pytest.raises(TclError, match="surface"):
        interp.eval("glMesh nothing")


def test_the_readme_picture_script_draws_the_sphere(tmp_path):
    # scripts/render_sphere.rqs marched bytes 0..37, which since the downward quantization
    # (design note 6) are the box's corners: four corner triangles and a pdp of 1.4.  The
    # truth: the unit sphere's disk fills pi * (120 / 1.15)^2 pixels of each 240-pixel view,
    # and a 32^3 march lies within half a voxel (3/31 / 2) of the sphere
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "scripts" / "render_sphere.rqs"
    out = tmp_path / "sphere.ppm"
    run = subprocess.run([sys.executable, "-P", "-m", "rqs", str(script), str(out)],
                         capture_output=True, text=True, timeout=300, check=True)
    low, high = (float(x) for x in run.stdout.split("pdp range ")[1].rstrip(")\n").split())
    assert 0 <= low < high < 0.5 * 3 / 31
    px = read_pnm(out)[2]
    background = np.array([0.08, 0.08, 0.1]) * 255
    for half in (px[:, :240], px[:, 240:]):
        covered = (np.abs(half - background).max(axis=2) > 2).sum()   # dark lit rims too
        assert covered == pytest.approx(np.pi * (120 / 1.15) ** 2, rel=0.03)
