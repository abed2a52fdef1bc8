"""GLU quadrics and gluLookAt: silhouettes, draw styles, orientation and the view."""

import numpy as np
import pytest

from rqs.tcl.errors import TclError
from test_gl_harness import grab, make_interp

N = 64


@pytest.fixture
def interp():
    interp = make_interp()
    interp.eval(f"glRaster .g -width {N} -height {N}")
    interp.eval("glMatrixMode projection\nglOrtho -1 1 -1 1 -10 10\nglMatrixMode modelview")
    interp.eval("glClearColor -color {0 0 0 1}")
    return interp


def disc_mask(radius, inner=0.0):
    ys, xs = np.mgrid[0:N, 0:N] + 0.5
    r = np.hypot(xs / N * 2 - 1, ys / N * 2 - 1)
    return (r < radius) & (r >= inner)


def test_sphere_covers_its_disc_and_returns_ids(interp, tmp_path):
    first = int(interp.eval("gluSphere -radius 0.8 -slices 48 -stacks 48"))
    px = grab(interp, tmp_path)[..., 0] > 0
    # the polygonal outline is inscribed in the circle: compare away from the rim
    assert px[disc_mask(0.78)].all() and not px[~disc_mask(0.81)].any()
    second = int(interp.eval("gluNewQuadric"))
    assert second == first + 1
    interp.eval(f"gluDeleteQuadric {first}")
    with pytest.raises(TclError, match="does not exist"):
        interp.eval(f"gluDeleteQuadric {first}")


def test_sphere_front_faces_are_outside(interp, tmp_path):
    interp.eval("glEnable cull_face")          # back faces culled: the near half remains
    interp.eval("gluSphere -radius 0.8 -slices 32 -stacks 32")
    assert (grab(interp, tmp_path)[..., 0] > 0)[disc_mask(0.75)].all()
    interp.eval("glClearColor\nglCullFace front")
    interp.eval("gluSphere -radius 0.8 -slices 32 -stacks 32")   # the far half, seen from inside
    assert (grab(interp, tmp_path, "b.ppm")[..., 0] > 0)[disc_mask(0.75)].all()
    interp.eval("glClearColor")
    interp.eval("gluSphere -radius 0.8 -slices 32 -stacks 32 -orientation inside")
    # inside orientation: what was the back is now the front, and is culled
    assert (grab(interp, tmp_path, "c.ppm")[..., 0] > 0)[disc_mask(0.75)].all()


def test_disk_with_hole_and_silhouette(interp, tmp_path):
    interp.eval("gluDisk -innerRadius 0.4 -outerRadius 0.9 -slices 64 -loops 3")
    px = grab(interp, tmp_path)[..., 0] > 0
    assert px[disc_mask(0.88, 0.42)].all() and not px[disc_mask(0.38)].any()
    interp.eval("glClearColor")
    interp.eval("gluDisk -innerRadius 0.4 -outerRadius 0.9 -slices 64 -drawstyle silhouette")
    px = grab(interp, tmp_path, "s.ppm")[..., 0] > 0
    assert not px[disc_mask(0.85, 0.45)].any()            # only the two circles
    assert px[disc_mask(0.93, 0.86)].sum() > 100 and px[disc_mask(0.43, 0.36)].sum() > 40


def test_cylinder_seen_from_the_side(interp, tmp_path):
    # the axis along z, seen along -x after a rotation: a rectangle 2r wide, height long
    interp.eval("glRotate -angle 90 -y 1 -z 0")
    interp.eval("glTranslate -z -0.5")
    interp.eval("gluCylinder -baseRadius 0.5 -topRadius 0.5 -height 1.0 -slices 32 -stacks 2")
    px = grab(interp, tmp_path)[..., 0] > 0
    ys, xs = np.mgrid[0:N, 0:N] + 0.5
    x, y = xs / N * 2 - 1, ys / N * 2 - 1
    assert px[(np.abs(x) < 0.47) & (np.abs(y) < 0.47)].all()
    assert not px[(np.abs(x) > 0.53) | (np.abs(y) > 0.53)].any()


def test_line_and_point_styles(interp, tmp_path):
    interp.eval("gluSphere -radius 0.8 -slices 8 -stacks 8 -drawstyle line")
    lines = grab(interp, tmp_path)[..., 0] > 0
    interp.eval("glClearColor")
    interp.eval("gluSphere -radius 0.8 -slices 8 -stacks 8 -drawstyle point")
    points = grab(interp, tmp_path, "p.ppm")[..., 0] > 0
    filled = disc_mask(0.8).sum()
    assert 0 < points.sum() < lines.sum() < filled / 2
    with pytest.raises(TclError, match="bad value"):
        interp.eval("gluSphere -drawstyle wire")


def test_smooth_normals_light_a_sphere(interp, tmp_path):
    interp.eval("glEnable lighting\nglEnable light0\nglEnable depth_test\nglClearDepth")
    interp.eval("gluSphere -radius 0.8 -slices 32 -stacks 32 -normals smooth")
    px = grab(interp, tmp_path)[..., 0].astype(float)
    # default light from +z: centre brightest (0.04 + 0.8), darker towards the rim
    assert abs(px[32, 32] - 0.84 * 255) <= 2
    assert px[32, 56] < px[32, 44] < px[32, 33]


def test_look_at_places_the_eye(interp, tmp_path):
    interp.eval("glMatrixMode projection\nglLoadIdentity\nglOrtho -1 1 -1 1 0.1 10\n"
                "glMatrixMode modelview")
    # looking down -x from x = 5 with +z up, the right is f x up = +y: world (0, y, z)
    # appears at window (y, z)
    interp.eval("gluLookAt -eye {5 0 0} -lookat {0 0 0} -up {0 0 1}")
    interp.eval("glColor {1 1 1}\nglPointSize 1\nglBegin points\nglVertex {0 0.5 0.25}\nglEnd")
    px = grab(interp, tmp_path)[..., 0]
    iy, ix = np.argwhere(px > 0)[0]
    assert (ix + 0.5) / N * 2 - 1 == pytest.approx(0.5, abs=1 / N)
    assert (iy + 0.5) / N * 2 - 1 == pytest.approx(0.25, abs=1 / N)
