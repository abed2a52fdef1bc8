"""The OpenGL rendering module (Appendix C.5): glRaster, GL, GLU and RQS drawing.

`install(interp)` registers every command as a small trampoline; the first
call of any of them imports the implementation (numpy, moderngl), so the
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


def _trampoline(module, name):
    impl = []   # the implementation, looked up on the first call

    def command(interp, argv):
        if not impl:
            import importlib

            impl.append(importlib.import_module(f"rqs.gl.{module}").COMMANDS[name])
        return impl[0](interp, argv)
    command.__name__ = name
    return command


def install(interp):
    """Register the C.5 commands in `interp` without importing numpy or moderngl."""
    for module, names in COMMAND_MODULES.items():
        for name in names:
            if name == "destroy" and interp.has_command("destroy"):
                continue  # a real Tk destroy, if one is ever loaded, wins
            interp.register(name, _trampoline(module, name))


def command_names():
    return [name for names in COMMAND_MODULES.values() for name in names]
