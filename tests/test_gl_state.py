"""Clip planes, polygon modes, culling, depth, display lists, matrices and shading.

Each test draws a small scene whose picture follows from the definitions of
the OpenGL 1.x operations, and compares pixels with that prediction.
"""

import numpy as np
import pytest

from rqs.tcl.errors import TclError
from test_gl_harness import grab, make_interp

N = 32
ORTHO = f"""
glMatrixMode projection
glLoadIdentity
glOrtho 0 {N} 0 {N} -10 10
glMatrixMode modelview
glLoadIdentity
glClearColor -color {{0 0 0 1}}
"""


@pytest.fixture
def gl(tmp_path):
    interp = make_interp()
    interp.eval(f"glRaster .s -width {N} -height {N}")
    interp.eval(ORTHO)
    counter = iter(range(1000))

    def picture():
        return grab(interp, tmp_path, f"p{next(counter)}.ppm")
    return interp, picture


def quad(interp, x0, y0, x1, y1, z=0.0, color="1 1 1", kind="quads"):
    interp.eval(f"glColor {{{color}}}\nglBegin {kind}")
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        interp.eval(f"glVertex {{{x} {y} {z}}}")
    interp.eval("glEnd")


def test_clip_plane_keeps_the_positive_half_space(gl):
    interp, picture = gl
    interp.eval("glClipPlane clip_plane2 {1 0 0 -10}")   # keeps x >= 10
    interp.eval("glEnable clip_plane2")
    quad(interp, 0, 0, N, N)
    px = picture()[..., 0]
    expect = np.zeros((N, N))
    expect[:, 10:] = 255
    np.testing.assert_array_equal(px, expect)
    # the plane was fixed in eye space when given: a later translation does not move it
    interp.eval("glClearColor\nglTranslate -x 5")
    quad(interp, 0, 0, N, N)
    np.testing.assert_array_equal(picture()[..., 0], expect)
    interp.eval("glDisable clip_plane2\nglClearColor")
    quad(interp, -5, 0, N, N)
    assert np.all(picture()[..., 0] == 255)


def test_clip_plane_is_transformed_by_the_modelview_when_set(gl):
    interp, picture = gl
    interp.eval("glTranslate -y 8")
    interp.eval("glClipPlane clip_plane0 {0 -1 0 4}")   # object y <= 4, eye y <= 12
    interp.eval("glLoadIdentity\nglEnable clip_plane0")
    quad(interp, 0, 0, N, N)
    px = picture()[..., 0]
    assert np.all(px[:12] == 255) and np.all(px[12:] == 0)


def test_polygon_mode_line_draws_the_boundary_not_the_diagonal(gl):
    interp, picture = gl
    interp.eval("glPolygonMode front_and_back line")
    quad(interp, 4.5, 4.5, 27.5, 27.5)
    px = picture()[..., 0] > 0
    # the interior, the diagonal included, stays empty
    assert not px[8:24, 8:24].any()
    # each of the four sides is drawn
    assert px[4, 8:24].all() and px[27, 8:24].all() and px[8:24, 4].all() and px[8:24, 27].all()
    assert px.sum() < 4 * 25


def test_polygon_mode_point_and_separate_faces(gl):
    interp, picture = gl
    interp.eval("glPolygonMode front point\nglPointSize 3")
    quad(interp, 8.5, 8.5, 22.5, 22.5)
    px = picture()[..., 0] > 0
    assert px.sum() == 4 * 9           # four 3x3 points at the corners
    assert px[7:10, 7:10].all() and px[21:24, 21:24].all()
    # back faces stay filled: the same quad wound clockwise is filled
    interp.eval("glClearColor")
    interp.eval("glBegin polygon\nglVertex {8.5 8.5}\nglVertex {8.5 22.5}\nglVertex {22.5 22.5}"
                "\nglVertex {22.5 8.5}\nglEnd")
    px = picture()[..., 0] > 0
    assert px[9:22, 9:22].all()


def test_culling_and_front_face(gl):
    interp, picture = gl
    interp.eval("glEnable cull_face")            # culls back faces
    quad(interp, 0, 0, 16, N)                    # counter-clockwise: front
    interp.eval("glBegin quads\nglVertex {16 0}\nglVertex {16 32}\nglVertex {32 32}\n"
                "glVertex {32 0}\nglEnd")        # clockwise: back, culled
    px = picture()[..., 0]
    assert np.all(px[:, :16] == 255) and np.all(px[:, 16:] == 0)
    interp.eval("glFrontFace cw\nglClearColor")
    quad(interp, 0, 0, 16, N)
    assert np.all(picture()[..., 0] == 0)
    interp.eval("glCullFace front_and_back\nglFrontFace ccw\nglClearColor")
    quad(interp, 0, 0, 16, N)
    interp.eval("glBegin points\nglVertex {3.5 3.5}\nglEnd")   # points are never culled
    px = picture()[..., 0]
    assert px.sum() == 255 and px[3, 3] == 255


def test_depth_test_orders_by_depth(gl):
    interp, picture = gl
    interp.eval("glEnable depth_test\nglClearDepth 1")
    # glOrtho's near -10/far 10: window depth grows as eye z falls; z=+1 is nearer
    quad(interp, 0, 0, 20, N, z=1, color="1 0 0")
    quad(interp, 12, 0, N, N, z=-1, color="0 0 1")
    px = picture()
    assert np.all(px[:, :20] == [255, 0, 0]) and np.all(px[:, 20:] == [0, 0, 255])
    interp.eval("glDepthFunc greater\nglClearDepth 0\nglClearColor")
    quad(interp, 0, 0, 20, N, z=1, color="1 0 0")
    quad(interp, 12, 0, N, N, z=-1, color="0 0 1")
    px = picture()
    # "greater" keeps the farther fragment: blue wins where they overlap
    assert np.all(px[:, :12] == [255, 0, 0]) and np.all(px[:, 12:] == [0, 0, 255])
    interp.eval("glDisable depth_test\nglClearColor")
    quad(interp, 0, 0, 20, N, z=1, color="1 0 0")
    quad(interp, 12, 0, N, N, z=-1, color="0 0 1")
    assert np.all(picture()[:, 12:20] == [0, 0, 255])    # drawing order wins


def test_display_lists(gl):
    interp, picture = gl
    interp.eval("glNewList 3 compile")
    quad(interp, 0, 0, 8, 8, color="0 1 0")
    interp.eval("glTranslate -x 8")
    interp.eval("glEndList")
    assert np.all(picture() == 0)                 # compile only: nothing drawn yet
    assert interp.eval("glIsList 3") == "1" and interp.eval("glIsList 4") == "0"
    interp.eval("glCallList 3\nglCallList 3\nglCallList 3")
    px = picture()[..., 1]
    expect = np.zeros((N, N))
    expect[:8, :24] = 255
    np.testing.assert_array_equal(px, expect)
    interp.eval("glNewList 4 compile_and_execute\nglCallList 3\nglEndList")
    px = picture()[..., 1]
    expect[:8, 24:] = 255
    np.testing.assert_array_equal(px, expect)
    interp.eval("glDeleteLists 3 2")
    assert interp.eval("glIsList 3") == "0" and interp.eval("glIsList 4") == "0"
    with pytest.raises(TclError, match="not defined"):
        interp.eval("glCallList 3")


def test_push_and_pop_restore_the_matrix(gl):
    interp, picture = gl
    interp.eval("glPushMatrix\nglTranslate -x 16 -y 16")
    quad(interp, 0, 0, 8, 8, color="1 0 0")
    interp.eval("glPopMatrix")
    quad(interp, 0, 0, 8, 8, color="0 1 0")
    px = picture()
    assert np.all(px[16:24, 16:24] == [255, 0, 0]) and np.all(px[:8, :8] == [0, 255, 0])
    assert px.sum() == 64 * 255 * 2


def test_matrix_commands_compose_as_gl(gl):
    interp, picture = gl
    # glLoadMatrix takes column-major lists: this is a translation by (4, 20)
    interp.eval("glLoadMatrix {1 0 0 0  0 1 0 0  0 0 1 0  4 20 0 1}")
    interp.eval("glRotate -angle 90")            # about z: (x, y) -> (-y, x)
    interp.eval("glScale -x 2 -y 1")
    quad(interp, 0, 0, 2, 4)                     # scaled to 4x4, rotated to x in [-4, 0]
    px = picture()[..., 0]
    expect = np.zeros((N, N))
    expect[20:24, 0:4] = 255
    np.testing.assert_array_equal(px, expect)


def test_flat_shading_takes_the_provoking_vertex(gl):
    interp, picture = gl
    interp.eval("glShadeModel flat\nglBegin quads")
    for color, (x, y) in zip(("1 0 0", "0 1 0", "0 0 1", "1 1 0"),
                             ((0, 0), (N, 0), (N, N), (0, N))):
        interp.eval(f"glColor {{{color}}}\nglVertex {{{x} {y}}}")
    interp.eval("glEnd")
    assert np.all(picture() == [255, 255, 0])    # a quad's 4th vertex
    interp.eval("glBegin polygon")
    for color, (x, y) in zip(("0 1 1", "0 1 0", "0 0 1", "1 1 0"),
                             ((0, 0), (N, 0), (N, N), (0, N))):
        interp.eval(f"glColor {{{color}}}\nglVertex {{{x} {y}}}")
    interp.eval("glEnd")
    assert np.all(picture() == [0, 255, 255])    # a polygon's first vertex


def test_smooth_shading_interpolates(gl):
    interp, picture = gl
    interp.eval("glBegin lines\nglColor {1 0 0}\nglVertex {0 16.5}\nglColor {0 0 1}\n"
                "glVertex {32 16.5}\nglEnd")
    px = picture()[16].astype(float)
    t = (np.arange(N) + 0.5) / N
    assert np.abs(px[:, 0] - 255 * (1 - t)).max() <= 1.5
    assert np.abs(px[:, 2] - 255 * t).max() <= 1.5


def test_primitive_types_cover_as_predicted(gl):
    interp, picture = gl
    interp.eval("glBegin triangle_strip")
    for x, y in ((0, 0), (0, 8), (8, 0), (8, 8), (16, 0), (16, 8)):
        interp.eval(f"glVertex {{{x} {y}}}")
    interp.eval("glEnd\nglBegin triangle_fan\nglVertex {24 24}")
    for x, y in ((32, 24), (32, 32), (24, 32), (16, 32)):
        interp.eval(f"glVertex {{{x} {y}}}")
    interp.eval("glEnd\nglBegin quad_strip")
    for x, y in ((0, 16), (0, 20), (8, 16), (8, 20)):
        interp.eval(f"glVertex {{{x} {y}}}")
    interp.eval("glEnd\nglBegin line_loop\nglVertex {20.5 10.5}\nglVertex {28.5 10.5}\n"
                "glVertex {28.5 14.5}\nglEnd")
    px = picture()[..., 0] > 0
    assert px[0:8, 0:16].all()
    # the fan: the square right of x = 24 and the triangle left of it above x + y = 48
    assert px[24:32, 24:32].all() and px[31, 17] and not px[25, 17]
    assert px[16:20, 0:8].all()
    assert px[10, 20:28].all() and px[10:14, 28].all()
    assert not px[12, 22]                         # loop interior empty


def test_point_size_and_line_width(gl):
    interp, picture = gl
    interp.eval("glPointSize 4\nglBegin points\nglVertex {8 8}\nglEnd")
    interp.eval("glLineWidth 3\nglBegin lines\nglVertex {16 20.5}\nglVertex {30 20.5}\nglEnd")
    px = picture()[..., 0] > 0
    assert px[6:10, 6:10].all() and px[:16, :16].sum() == 16
    assert px[19:22, 17:29].all() and px[:, 16:].sum() == 3 * 14
    with pytest.raises(TclError, match="positive"):
        interp.eval("glPointSize 0")


def test_raster_pos_and_get_integer(gl):
    interp, _picture = gl
    from rqs.gl.session import session

    interp.eval("glRasterPos 3 4")
    st = session(interp).layer().state
    assert st.raster_pos_valid and np.allclose(st.raster_pos[:3], [3, 4, 0.5])
    interp.eval("glRasterPos 300 4")
    assert not st.raster_pos_valid
    assert interp.eval("glGetInteger alpha_bits") == "8"
    with pytest.raises(TclError, match="bad parameter"):
        interp.eval("glGetInteger stencil_bits")


def test_interrupt_during_a_draw_leaves_the_raster_usable(gl, monkeypatch):
    from rqs.gl import pipeline as P

    interp, picture = gl
    real = P.Pipeline.draw_arrays
    calls = []

    def interrupted(self, *args, **kwargs):
        calls.append(1)
        if len(calls) == 1:
            raise KeyboardInterrupt
        return real(self, *args, **kwargs)

    monkeypatch.setattr(P.Pipeline, "draw_arrays", interrupted)
    with pytest.raises(KeyboardInterrupt):
        quad(interp, 0, 0, 8, 8)
    quad(interp, 0, 0, 8, 8)             # glBegin works again: no batch was left open
    assert np.all(picture()[:8, :8] == 255)


def test_destroy_releases_the_framebuffers(gl):
    from rqs.gl.session import session

    interp, _picture = gl
    interp.eval(".s overlay create")
    raster = session(interp).raster()
    fbos = [layer.fbo for layer in raster.layers.values()]
    interp.eval("destroy .s")
    assert all(type(fbo.mglo).__name__ == "InvalidObject" for fbo in fbos)
    assert not interp.has_command(".s")
    with pytest.raises(TclError, match="glRaster"):
        interp.eval("glBegin points")
