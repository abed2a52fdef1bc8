"""The emulation against Mesa's native fixed-function pipeline.

Where Mesa offers a compatibility-profile context through EGL, the same
command scripts are rendered by OpenGL itself (PyOpenGL, in a separate
process so its context never meets moderngl's) and by rqs; at least 99% of
the pixels must agree within 3/255 per channel.  Run as a script, this file
is the native renderer: `python test_gl_native.py SCRIPT OUT.ppm SIZE`.
"""

import os
import subprocess
import sys

import numpy as np
import pytest

SIZE = 64

CUBE_FACES = [  # (normal, four corners counter-clockwise seen from outside)
    ((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
    ((0, 0, -1), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
    ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
    ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
    ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
    ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
]


def cube(scale=0.8):
    lines = ["glBegin quads"]
    for normal, corners in CUBE_FACES:
        lines.append("glNormal {%g %g %g}" % normal)
        for c in corners:
            lines.append("glVertex {%g %g %g}" % tuple(scale * x for x in c))
    lines.append("glEnd")
    return "\n".join(lines)


LIT_SCENE = f"""
glMatrixMode projection
glLoadIdentity
glFrustum -1 1 -1 1 1.5 10
glMatrixMode modelview
glLoadIdentity
glClearColor -color {{0.1 0.1 0.2 1}}
glClearDepth 1
glEnable depth_test
glEnable lighting
glEnable light0
glEnable light1
glLight light1 position {{-2 1 2 1}}
glLight light1 diffuse {{0.8 0.4 0.2 1}}
glLight light1 specular {{1 1 1 1}}
glLight light1 linear_attenuation 0.1
glMaterial front specular {{0.6 0.6 0.6 1}}
glMaterial front shininess 30
glMaterial front diffuse {{0.3 0.5 0.9 1}}
glTranslate -z -4
glRotate -angle 30 -x 1 -y 0.5 -z 0
glRotate -angle 20 -x 0 -y 1 -z 0
{cube()}
"""

SPOT_SCENE = """
glMatrixMode projection
glLoadIdentity
glOrtho -1.5 1.5 -1.5 1.5 -10 10
glMatrixMode modelview
glLoadIdentity
glClearColor -color {0 0 0 1}
glEnable lighting
glEnable light2
glLight light2 position {0 0 3 1}
glLight light2 diffuse {1 1 1 1}
glLight light2 spot_direction {0 0 -1}
glLight light2 spot_cutoff 25
glLight light2 spot_exponent 4
glLight light2 quadratic_attenuation 0.05
glLightModel light_model_local_viewer true
glLightModel light_model_ambient {0.1 0.05 0.05 1}
glEnable color_material
glColorMaterial front ambient_and_diffuse
glColor {0.9 0.8 0.3}
glNormal {0 0 1}
""" + "\n".join(
    "glBegin triangle_strip\n" + "\n".join(
        f"glVertex {{{x:.3f} {y:.3f} 0}}\nglVertex {{{x:.3f} {y + 0.2:.3f} 0}}"
        for x in np.linspace(-1.4, 1.4, 15)) + "\nglEnd"
    for y in np.linspace(-1.4, 1.2, 14))

TWO_SIDED_FLAT = """
glMatrixMode projection
glLoadIdentity
glOrtho -1 1 -1 1 -5 5
glMatrixMode modelview
glClearColor -color {0 0 0 1}
glEnable lighting
glEnable light0
glLightModel light_model_two_side 1
glMaterial back diffuse {0.9 0.2 0.2 1}
glMaterial back ambient {0.3 0 0 1}
glShadeModel flat
glBegin triangles
glNormal {0.3 0.2 0.9}
glVertex {-0.9 -0.9 0}
glNormal {0 0 1}
glVertex {-0.1 0.8 0}
glNormal {-0.4 0.1 0.9}
glVertex {-0.8 0.7 0}
glEnd
glShadeModel smooth
glBegin polygon
glNormal {0.3 0.2 -0.9}
glVertex {0.1 -0.9 0}
glNormal {0 0 -1}
glVertex {0.1 0.8 0}
glNormal {-0.4 0.1 -0.9}
glVertex {0.9 0.6 0}
glVertex {0.9 -0.7 0}
glEnd
"""

MODES_SCENE = """
glMatrixMode projection
glLoadIdentity
glOrtho 0 64 0 64 -10 10
glMatrixMode modelview
glClearColor -color {0 0 0 1}
glPolygonMode front line
glLineWidth 2
glColor {1 0.5 0}
glBegin quads
glVertex {5.2 5.3 0}
glVertex {30.1 6.4 0}
glVertex {28.7 29.9 0}
glVertex {4.4 27.2 0}
glEnd
glPolygonMode back point
glPointSize 3
glColor {0 1 0.5}
glBegin triangles
glVertex {40.3 4.2 0}
glVertex {42.5 30.6 0}
glVertex {60.2 10.7 0}
glEnd
glPolygonMode front fill
glEnable cull_face
glClipPlane clip_plane1 {1 1 0 -70}
glEnable clip_plane1
glColor {0.2 0.4 1}
glBegin triangle_fan
glVertex {20 45 0}
glVertex {2 34 0}
glVertex {38 34 0}
glVertex {40 62 0}
glVertex {4 60 0}
glEnd
glDisable clip_plane1
glColor {1 1 1}
glBegin line_strip
glVertex {44.5 40.5 0}
glVertex {62.5 44.5 0}
glVertex {48.5 62.5 0}
glEnd
glBegin points
glVertex {58 56 0}
glEnd
"""

FOG_SCENE = f"""
glMatrixMode projection
glLoadIdentity
glFrustum -0.5 0.5 -0.5 0.5 0.5 6
glMatrixMode modelview
glLoadIdentity
glClearColor -color {{0 0 0 1}}
glClearDepth 1
glEnable depth_test
glEnable fog
glTranslate -z -2.2
glRotate -angle 35 -x 1 -y 1 -z 0
glColor {{1 0.9 0.6}}
{cube(0.6)}
"""

GLU_SCENE = """
glMatrixMode projection
glLoadIdentity
glOrtho -2 2 -2 2 -10 10
glMatrixMode modelview
glLoadIdentity
glClearColor -color {0 0 0 1}
glClearDepth 1
glEnable depth_test
glEnable lighting
glEnable light0
glLight light0 position {1 2 3 0}
glPushMatrix
glTranslate -x -1 -y 1
glRotate -angle 60 -x 1 -y 0 -z 0
gluSphere -radius 0.8 -slices 24 -stacks 16 -normals smooth
glPopMatrix
glPushMatrix
glTranslate -x 1 -y 1
glRotate -angle -70 -x 1 -y 0 -z 0
gluCylinder -baseRadius 0.7 -topRadius 0.3 -height 1.2 -slices 16 -stacks 3 -normals flat
glPopMatrix
glPushMatrix
glTranslate -x -1 -y -1
glRotate -angle 30 -x 1 -y 0 -z 0
gluDisk -innerRadius 0.3 -outerRadius 0.9 -slices 20 -loops 3 -normals smooth
glPopMatrix
glDisable lighting
glColor {1 1 0}
glPushMatrix
glTranslate -x 1 -y -1
glRotate -angle 50 -x 1 -y 0 -z 0
gluSphere -radius 0.7 -slices 10 -stacks 6 -drawstyle line
glPopMatrix
"""

GLU_STYLES_SCENE = """
glMatrixMode projection
glLoadIdentity
glOrtho -2 2 -2 2 -10 10
glMatrixMode modelview
glLoadIdentity
glClearColor -color {0 0 0 1}
glColor {0.2 1 0.6}
glPushMatrix
glTranslate -x -1 -y 1
gluDisk -innerRadius 0.4 -outerRadius 0.8 -slices 12 -loops 2 -drawstyle silhouette
glPopMatrix
glPushMatrix
glTranslate -x 1 -y 1
glRotate -angle 80 -x 1 -y 0 -z 0
gluCylinder -baseRadius 0.6 -topRadius 0.6 -height 1 -slices 8 -stacks 2 -drawstyle line
glPopMatrix
glPushMatrix
glTranslate -x -1 -y -1
glRotate -angle 20 -x 1 -y 0 -z 0
gluSphere -radius 0.8 -slices 8 -stacks 6 -drawstyle point
glPopMatrix
glEnable cull_face
glPushMatrix
glTranslate -x 1 -y -1
glRotate -angle 70 -x 1 -y 0 -z 0
gluCylinder -baseRadius 0.7 -topRadius 0.7 -height 0.8 -slices 12 -stacks 1 -orientation inside
glPopMatrix
"""

SCENES = {"glu": GLU_SCENE, "glu_styles": GLU_STYLES_SCENE, "fog": FOG_SCENE, "lit": LIT_SCENE, "spot": SPOT_SCENE, "two_sided_flat": TWO_SIDED_FLAT,
          "modes": MODES_SCENE}


# --- the native renderer ---------------------------------------------------------------


def native_render(script, out, size):
    """Render `script` with Mesa's compatibility profile and write a PPM (top row first)."""
    import ctypes

    os.environ["PYOPENGL_PLATFORM"] = "egl"
    from OpenGL import EGL, GL
    from OpenGL.EGL.EXT.platform_base import eglGetPlatformDisplayEXT

    dpy = eglGetPlatformDisplayEXT(0x31DD, None, None)   # EGL_PLATFORM_SURFACELESS_MESA
    major, minor = EGL.EGLint(), EGL.EGLint()
    EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    cfg, n = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(dpy, (EGL.EGLint * 3)(EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                                              EGL.EGL_NONE), ctypes.pointer(cfg), 1, ctypes.pointer(n))
    # EGL_CONTEXT_OPENGL_PROFILE_MASK = EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT
    ctx = EGL.eglCreateContext(dpy, cfg if n.value else None, EGL.EGL_NO_CONTEXT,
                               (EGL.EGLint * 3)(0x30FD, 0x2, EGL.EGL_NONE))
    EGL.eglMakeCurrent(dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx)
    if b"Compatibility" not in GL.glGetString(GL.GL_VERSION):
        sys.exit(3)
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    color, depth = GL.glGenRenderbuffers(2)
    for rb, fmt, attach in ((color, GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                            (depth, GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, size, size)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attach, GL.GL_RENDERBUFFER, rb)
    GL.glViewport(0, 0, size, size)
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    for line in script.splitlines():
        line = line.strip()
        if line:
            _native_command(GL, line)
    GL.glFinish()
    px = np.frombuffer(GL.glReadPixels(0, 0, size, size, GL.GL_RGB, GL.GL_UNSIGNED_BYTE),
                       np.uint8).reshape(size, size, 3)
    with open(out, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (size, size) + px[::-1].tobytes())


def _nums(text):
    return [float(x) for x in text.strip("{}").split()]


def _enum(GL, name):
    return getattr(GL, "GL_" + name.upper())


def _native_command(GL, line):
    import shlex

    words = shlex.split(line.replace("{", '"').replace("}", '"'))
    cmd, args = words[0], words[1:]
    opts = dict(zip(args[::2], args[1::2]))
    if cmd == "glMatrixMode":
        GL.glMatrixMode(_enum(GL, args[0]))
    elif cmd == "glLoadIdentity":
        GL.glLoadIdentity()
    elif cmd in ("glOrtho", "glFrustum"):
        getattr(GL, cmd)(*map(float, args))
    elif cmd == "glTranslate":
        GL.glTranslated(*(float(opts.get(k, 0)) for k in ("-x", "-y", "-z")))
    elif cmd == "glRotate":
        GL.glRotated(float(opts.get("-angle", 0)), float(opts.get("-x", 0)),
                     float(opts.get("-y", 0)), float(opts.get("-z", 1)))
    elif cmd in ("glEnable", "glDisable"):
        getattr(GL, cmd)(_enum(GL, args[0]))
    elif cmd == "glClearColor":
        GL.glClearColor(*(_nums(opts["-color"]) + [1.0])[:4])
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    elif cmd == "glClearDepth":
        GL.glClearDepth(float(args[0]))
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
    elif cmd == "glLight":
        values = _nums(args[2])
        if args[1] == "position" and len(values) == 3:
            values.append(1.0)
        light = getattr(GL, "GL_LIGHT" + args[0][-1])
        if len(values) == 1:
            GL.glLightf(light, _enum(GL, args[1]), values[0])
        else:
            GL.glLightfv(light, _enum(GL, args[1]), values)
    elif cmd == "glLightModel":
        if args[0] == "light_model_ambient":
            GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, _nums(args[1]) + [1.0][len(_nums(args[1])) - 3:])
        else:
            GL.glLightModeli(_enum(GL, args[0]), 1 if args[1] in ("1", "true") else 0)
    elif cmd == "glMaterial":
        values = _nums(args[2])
        face, param = _enum(GL, args[0]), _enum(GL, args[1])
        if len(values) == 1:
            GL.glMaterialf(face, param, values[0])
        else:
            GL.glMaterialfv(face, param, values)
    elif cmd == "glColorMaterial":
        GL.glColorMaterial(_enum(GL, args[0]), _enum(GL, args[1]))
    elif cmd == "glColor":
        GL.glColor4d(*(_nums(args[0]) + [1.0])[:4])
    elif cmd == "glNormal":
        GL.glNormal3d(*_nums(args[0]))
    elif cmd == "glVertex":
        v = _nums(args[0])
        GL.glVertex4d(*(v + [0.0, 1.0][len(v) - 2:]))
    elif cmd == "glBegin":
        GL.glBegin(_enum(GL, args[0]))
    elif cmd == "glEnd":
        GL.glEnd()
    elif cmd == "glShadeModel":
        GL.glShadeModel(_enum(GL, args[0]))
    elif cmd == "glPolygonMode":
        GL.glPolygonMode(_enum(GL, args[0]), _enum(GL, args[1]))
    elif cmd == "glCullFace":
        GL.glCullFace(_enum(GL, args[0]))
    elif cmd == "glClipPlane":
        GL.glClipPlane(_enum(GL, args[0]), _nums(args[1]))
    elif cmd == "glPointSize":
        GL.glPointSize(float(args[0]))
    elif cmd == "glLineWidth":
        GL.glLineWidth(float(args[0]))
    elif cmd == "glPushMatrix":
        GL.glPushMatrix()
    elif cmd == "glPopMatrix":
        GL.glPopMatrix()
    elif cmd in ("gluSphere", "gluCylinder", "gluDisk"):
        _native_quadric(cmd, opts)
    else:
        raise SystemExit(f"native renderer: no translation for {cmd}")


def _native_quadric(cmd, opts):
    try:
        from OpenGL import GLU

        q = GLU.gluNewQuadric()
    except Exception:   # no libGLU on this machine
        sys.exit(4)
    GLU.gluQuadricNormals(q, {"none": GLU.GLU_NONE, "flat": GLU.GLU_FLAT,
                              "smooth": GLU.GLU_SMOOTH}[opts.get("-normals", "none")])
    GLU.gluQuadricOrientation(q, GLU.GLU_INSIDE if opts.get("-orientation") == "inside"
                              else GLU.GLU_OUTSIDE)
    GLU.gluQuadricDrawStyle(q, getattr(GLU, "GLU_" + opts.get("-drawstyle", "fill").upper()))

    def num(name, default):
        return float(opts.get(name, default))

    if cmd == "gluSphere":
        GLU.gluSphere(q, num("-radius", 1), int(num("-slices", 20)), int(num("-stacks", 20)))
    elif cmd == "gluCylinder":
        GLU.gluCylinder(q, num("-baseRadius", 1), num("-topRadius", 1), num("-height", 1),
                        int(num("-slices", 5)), int(num("-stacks", 5)))
    else:
        GLU.gluDisk(q, num("-innerRadius", 0), num("-outerRadius", 1), int(num("-slices", 5)),
                    int(num("-loops", 5)))
    GLU.gluDeleteQuadric(q)


# --- the tests ------------------------------------------------------------------------------


def _native(tmp_path, name, script):
    script_path = tmp_path / f"{name}.tcl"
    script_path.write_text(script)
    out = tmp_path / f"{name}_native.ppm"
    proc = subprocess.run([sys.executable, __file__, str(script_path), str(out), str(SIZE)],
                          capture_output=True, text=True, timeout=120)
    if proc.returncode == 3 or "EGL" in proc.stderr and proc.returncode != 0:
        pytest.skip("Mesa offers no compatibility-profile context through EGL here")
    if proc.returncode == 4:
        pytest.skip("the system's libGLU is not available for the native GLU comparison")
    if proc.returncode != 0 and "No module named 'OpenGL'" in proc.stderr:
        pytest.skip("PyOpenGL is not installed")
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.mark.parametrize("name", sorted(SCENES))
def test_matches_native_fixed_function(name, tmp_path):
    from test_gl_harness import make_interp, read_pnm

    script = SCENES[name]
    native_path = _native(tmp_path, name, script)
    _m, _v, native = read_pnm(native_path)
    interp = make_interp()
    interp.eval(f"glRaster .n -width {SIZE} -height {SIZE}")
    for line in script.strip().splitlines():
        interp.eval(line)
    ours_path = tmp_path / f"{name}_rqs.ppm"
    interp.eval(f"glImage get {ours_path}")
    _m, _v, ours = read_pnm(ours_path)
    assert ours.shape == native.shape
    close = np.all(np.abs(ours - native) <= 3, axis=2)
    lit = np.any(native > 30, axis=2).sum()
    assert lit > 100           # the scene draws something worth comparing
    assert close.mean() >= 0.99, f"{(~close).sum()} of {close.size} pixels differ"


if __name__ == "__main__":
    native_render(open(sys.argv[1]).read(), sys.argv[2], int(sys.argv[3]))
