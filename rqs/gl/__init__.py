"""The OpenGL rendering module (Appendix C.5): glRaster, GL, GLU and RQS drawing.

`install(interp)` registers every command lazily (rqs.modules.registration):
the first call of one imports its implementation (numpy, moderngl), so the
shell starts without them (docs/internals.md, "Start-up and registration").
"""

# command name -> module (under rqs.gl) that defines it in its COMMANDS table
COMMAND_MODULES = {
    "raster": ("glRaster", "destroy"),
    "commands": (
        "glBegin", "glEnd", "glVertex", "glColor", "glNormal", "glRect", "glClearColor",
        "glClearDepth", "glEnable", "glDisable", "glCullFace", "glDepthFunc", "glFrontFace",
        "glShadeModel", "glPolygonMode", "glPointSize", "glLineWidth", "glClipPlane",
        "glViewport", "glMatrixMode", "glOrtho", "glFrustum", "glMultMatrix", "glLoadMatrix",
        "glLoadIdentity", "glRotate", "glScale", "glTranslate", "glPushMatrix", "glPopMatrix",
        "glRasterPos", "glPixelZoom", "glPixelStore", "glAddColor", "glAddColors",
        "glGetInteger", "glFlush", "glFinish", "glSwap", "glNewList", "glEndList",
        "glCallList", "glIsList", "glDeleteLists",
    ),
    "lighting": ("glLight", "glLightModel", "glMaterial", "glColorMaterial"),
    "glu": ("gluNewQuadric", "gluDeleteQuadric", "gluSphere", "gluCylinder", "gluDisk",
            "gluLookAt"),
    "draw_rqs": ("glMesh", "glMeshErrorImage", "glContour", "glVolumeSlice"),
    "image": ("glImage",),
    "colorbar": ("glColorBar",),
    "snapshot": ("snapshot",),
}


def install(interp):
    """Register the C.5 commands in `interp` without importing numpy or moderngl."""
    from rqs.modules.registration import register_lazily

    # A real Tk destroy, if one is ever loaded, wins.
    register_lazily(interp, "rqs.gl", COMMAND_MODULES, keep=("destroy",))


def command_names():
    return [name for names in COMMAND_MODULES.values() for name in names]
