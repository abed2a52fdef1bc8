"""GL 1.x lighting: pictures against the lighting equation evaluated in numpy.

The reference below is written from the OpenGL 1.x specification (sec.
2.13.1): c = e + a·A_scene + Σ att·spot·(a·A_l + max(n·L, 0)·d·D_l +
[n·L > 0]·max(n·h, 0)^s·s·S_l), clamped per vertex, then interpolated.
With an orthographic view colours interpolate linearly in window space, so
every covered pixel's expected colour is the barycentric mix of its
triangle's vertex colours.
"""

import numpy as np

from test_gl_harness import grab, make_interp

W = H = 64


def normalize(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def light_vertex(p, n, lights, mat, scene_ambient=(0.2, 0.2, 0.2), local_viewer=False):
    """One vertex's RGB by the GL 1.x equation; eye coordinates (identity modelview)."""
    p, n = np.asarray(p, float), np.asarray(n, float)
    c = np.array(mat["emission"][:3]) + np.array(mat["ambient"][:3]) * scene_ambient
    for lt in lights:
        pos = np.asarray(lt["position"], float)
        if pos[3] != 0:
            d = pos[:3] / pos[3] - p
            dist = np.linalg.norm(d)
            vp = d / dist
            k0, k1, k2 = lt.get("attenuation", (1, 0, 0))
            att = 1.0 / (k0 + k1 * dist + k2 * dist * dist)
        else:
            vp, att = normalize(pos[:3]), 1.0
        spot = 1.0
        if lt.get("cutoff", 180) != 180:
            cs = np.dot(-vp, normalize(lt["direction"]))
            spot = cs ** lt.get("exponent", 0) if cs >= np.cos(np.radians(lt["cutoff"])) else 0.0
        term = np.array(mat["ambient"][:3]) * lt.get("ambient", (0, 0, 0))
        ndl = np.dot(n, vp)
        if ndl > 0:
            term = term + ndl * np.array(mat["diffuse"][:3]) * lt["diffuse"]
            eye_dir = normalize(-p) if local_viewer else np.array([0, 0, 1.0])
            h = normalize(vp + eye_dir)
            s = mat.get("shininess", 0)
            f = max(np.dot(n, h), 0) ** s if s else 1.0
            term = term + f * np.array(mat["specular"][:3]) * lt.get("specular", (0, 0, 0))
        c = c + att * spot * term
    return np.clip(c, 0, 1)


DEFAULT_MAT = {"ambient": (0.2, 0.2, 0.2), "diffuse": (0.8, 0.8, 0.8),
               "specular": (0, 0, 0), "emission": (0, 0, 0), "shininess": 0}


def barycentric_image(tri_xy, colors):
    """Expected picture: each pixel centre inside the triangle mixes the vertex colours."""
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    (x0, y0), (x1, y1), (x2, y2) = tri_xy
    det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    l1 = ((xs - x0) * (y2 - y0) - (x2 - x0) * (ys - y0)) / det
    l2 = ((x1 - x0) * (ys - y0) - (xs - x0) * (y1 - y0)) / det
    l0 = 1 - l1 - l2
    inside = (l0 > 0.02) & (l1 > 0.02) & (l2 > 0.02)   # away from the edges
    img = l0[..., None] * colors[0] + l1[..., None] * colors[1] + l2[..., None] * colors[2]
    return img, inside


def setup(interp):
    interp.eval(f"glRaster .l -width {W} -height {H}")
    interp.eval("glMatrixMode projection\nglLoadIdentity\nglOrtho -1 1 -1 1 -10 10")
    interp.eval("glMatrixMode modelview\nglLoadIdentity")
    interp.eval("glClearColor -color {0 0 0 1}")
    interp.eval("glEnable lighting\nglEnable light0")


def draw_triangle(interp, verts, normals):
    interp.eval("glBegin triangles")
    for v, n in zip(verts, normals):
        interp.eval(f"glNormal {{{n[0]} {n[1]} {n[2]}}}")
        interp.eval(f"glVertex {{{v[0]} {v[1]} {v[2]}}}")
    interp.eval("glEnd")


def to_window(v):
    return ((v[0] + 1) * W / 2, (v[1] + 1) * H / 2)


def check(px, verts, colors, tol=2.0):
    img, inside = barycentric_image([to_window(v) for v in verts], np.array(colors) * 255)
    assert inside.sum() > 200
    diff = np.abs(px[inside].astype(float) - img[inside])
    assert diff.max() <= tol, diff.max()


VERTS = [(-0.9, -0.8, 0.2), (0.85, -0.6, -0.3), (-0.2, 0.9, 0.1)]


def test_default_light_on_a_facing_triangle(tmp_path):
    interp = make_interp()
    setup(interp)
    normals = [(0, 0, 1)] * 3
    draw_triangle(interp, VERTS, normals)
    light = {"position": (0, 0, 1, 0), "diffuse": (1, 1, 1), "specular": (1, 1, 1)}
    expect = [light_vertex(v, n, [light], DEFAULT_MAT) for v, n in zip(VERTS, normals)]
    np.testing.assert_allclose(expect[0], 0.84)
    check(grab(interp, tmp_path), VERTS, expect)


def test_positional_spot_light_with_attenuation_specular_and_local_viewer(tmp_path):
    interp = make_interp()
    setup(interp)
    interp.eval("glLight light0 position {0.2 0.3 2.0 1}")
    interp.eval("glLight light0 diffuse {0.9 0.7 0.5}")
    interp.eval("glLight light0 specular {0.6 0.6 0.9}")
    interp.eval("glLight light0 ambient {0.1 0.2 0.05}")
    interp.eval("glLight light0 constant_attenuation 0.5")
    interp.eval("glLight light0 linear_attenuation 0.2")
    interp.eval("glLight light0 quadratic_attenuation 0.1")
    interp.eval("glLight light0 spot_direction {-0.1 -0.1 -1}")
    interp.eval("glLight light0 spot_cutoff 60")
    interp.eval("glLight light0 spot_exponent 3")
    interp.eval("glLightModel light_model_local_viewer true")
    interp.eval("glLightModel light_model_ambient {0.1 0.1 0.3}")
    interp.eval("glMaterial front specular {0.8 0.8 0.8}")
    interp.eval("glMaterial front shininess 20")
    interp.eval("glMaterial front emission {0.05 0 0}")
    interp.eval("glMaterial front diffuse {0.7 0.8 0.6}")
    normals = [normalize(n) for n in [(0.3, 0.1, 1), (-0.2, 0.3, 1), (0.1, -0.4, 1)]]
    # a local viewer at the eye: move the geometry away from it
    interp.eval("glTranslate -z -3")
    draw_triangle(interp, VERTS, normals)
    mat = {"ambient": (0.2, 0.2, 0.2), "diffuse": (0.7, 0.8, 0.6), "specular": (0.8, 0.8, 0.8),
           "emission": (0.05, 0, 0), "shininess": 20}
    # the light was placed before the translation: eye coordinates as given
    light = {"position": (0.2, 0.3, 2.0, 1), "diffuse": (0.9, 0.7, 0.5),
             "specular": (0.6, 0.6, 0.9), "ambient": (0.1, 0.2, 0.05),
             "attenuation": (0.5, 0.2, 0.1), "direction": (-0.1, -0.1, -1),
             "cutoff": 60, "exponent": 3}
    eye_verts = [(x, y, z - 3) for x, y, z in VERTS]
    expect = [light_vertex(v, n, [light], mat, (0.1, 0.1, 0.3), local_viewer=True)
              for v, n in zip(eye_verts, normals)]
    check(grab(interp, tmp_path), VERTS, expect)


def test_two_lights_colour_material_and_two_sided_back_face(tmp_path):
    interp = make_interp()
    setup(interp)
    interp.eval("glEnable light1")
    interp.eval("glLight light1 position {-1 0.5 0.5 0}")
    interp.eval("glLight light1 diffuse {0 0.5 1}")
    interp.eval("glLightModel light_model_two_side true")
    interp.eval("glMaterial back diffuse {1 0.2 0.2}")
    # face first: enabling with the default front_and_back would copy the current
    # colour (white) into the back material too, as GL does
    interp.eval("glColorMaterial front ambient_and_diffuse")
    interp.eval("glEnable color_material")
    interp.eval("glColor {0.2 0.9 0.4}")
    # clockwise in the window: a back face, lit with the back material and -n
    verts = [VERTS[0], VERTS[2], VERTS[1]]
    normals = [(0, 0, -1)] * 3
    draw_triangle(interp, verts, normals)
    lights = [{"position": (0, 0, 1, 0), "diffuse": (1, 1, 1)},
              {"position": (-1, 0.5, 0.5, 0), "diffuse": (0, 0.5, 1)}]
    back = dict(DEFAULT_MAT, diffuse=(1, 0.2, 0.2))
    expect = [light_vertex(v, np.array([0, 0, 1.0]), lights, back) for v in verts]
    check(grab(interp, tmp_path), verts, expect)
    # the front face tracks glColor through colour material
    interp.eval("glClearColor")
    draw_triangle(interp, VERTS, [(0, 0, 1)] * 3)
    front = dict(DEFAULT_MAT, ambient=(0.2, 0.9, 0.4), diffuse=(0.2, 0.9, 0.4))
    expect = [light_vertex(v, np.array([0, 0, 1.0]), lights, front) for v in VERTS]
    check(grab(interp, tmp_path, "2.ppm"), VERTS, expect)


def test_spot_cutoff_leaves_only_ambient(tmp_path):
    interp = make_interp()
    setup(interp)
    interp.eval("glLight light0 position {0 0 5 1}")
    interp.eval("glLight light0 spot_direction {0 0 1}")   # pointing away from the scene
    interp.eval("glLight light0 spot_cutoff 10")
    interp.eval("glLight light0 ambient {0.5 0.5 0.5}")
    draw_triangle(interp, VERTS, [(0, 0, 1)] * 3)
    px = grab(interp, tmp_path)
    # only the scene ambient 0.2 * 0.2 remains: the spot term multiplies the light's ambient too
    assert abs(px[32, 20, 0] - round(0.04 * 255)) <= 1


def test_lit_sphere_is_brightest_facing_the_light(tmp_path):
    interp = make_interp()
    setup(interp)
    interp.eval("glLight light0 position {1 1 1 0}")
    interp.eval("glMaterial front_and_back diffuse {0.9 0.9 0.9}")
    interp.eval("glMaterial front_and_back ambient {0.3 0.3 0.3}")
    interp.eval("glEnable depth_test\nglClearDepth 1.0")
    interp.eval("gluSphere -radius 0.9 -slices 64 -stacks 64 -normals smooth")
    px = grab(interp, tmp_path)[..., 0].astype(float)
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    x, y = xs / W * 2 - 1, ys / H * 2 - 1
    r2 = (x * x + y * y) / 0.81
    inner = r2 < 0.8
    n = np.stack([x / 0.9, y / 0.9, np.sqrt(np.clip(1 - r2, 0, 1))], -1)
    ndl = np.clip(n @ normalize([1, 1, 1]), 0, None)
    expect = np.clip(0.3 * 0.2 + 0.9 * ndl, 0, 1) * 255
    diff = np.abs(px[inner] - expect[inner])
    # Gouraud shading interpolates across the kink of max(n.L, 0): a few
    # pixels on the terminator deviate a little more
    assert np.percentile(diff, 99) <= 2 and diff.max() <= 6
    iy, ix = np.unravel_index(np.argmax(np.where(inner, px, 0)), px.shape)
    peak = np.array([x[iy, ix], y[iy, ix]]) / 0.9
    assert np.linalg.norm(peak - normalize([1, 1, 1])[:2]) < 0.1


def test_colour_index_lighting(tmp_path):
    interp = make_interp()
    interp.eval(f"glRaster .i -width {W} -height {H} -rgb 0")
    interp.eval("glMatrixMode projection\nglOrtho -1 1 -1 1 -10 10\nglMatrixMode modelview")
    interp.eval("glEnable lighting\nglEnable light0")
    interp.eval("glMaterial front color_indexes {10 100 200}")
    interp.eval("glLight light0 position {0 0.6 0.8 0}")
    draw_triangle(interp, VERTS, [(0, 0, 1)] * 3)
    px = grab(interp, tmp_path, "i.pgm")
    # d = 0.3R+0.59G+0.11B of the diffuse light (1) times n.L; no specular light colour? light0's
    # specular is white: s = (n.h)^0 = 1 with shininess 0, so s' = 1 and the index is the specular one
    assert px[30, 25] == 200
    interp.eval("glLight light0 specular {0 0 0}")
    interp.eval("glClearColor -color 0")
    draw_triangle(interp, VERTS, [(0, 0, 1)] * 3)
    px = grab(interp, tmp_path, "j.pgm")
    d = 0.8
    assert px[30, 25] == int(np.floor(10 + d * (100 - 10)))
