"""Shared helpers for the GL tests, and tests of the module's start-up contract.

`make_interp()` gives an interpreter with the C.5 commands: the real
rqs.Interp when it can run scripts, else a line-by-line runner (each line
one command, split by Tcl list rules, no substitution), which is all the GL
test scripts need.  `read_pnm` is an independent Netpbm reader.
"""

import subprocess
import sys

import numpy as np


class LineInterp:
    """Just enough of rqs.Interp to run the GL scripts of these tests."""

    def __init__(self):
        self.assoc = {}
        self.commands = {}

    def register(self, name, func):
        self.commands[name] = func

    def unregister(self, name):
        del self.commands[name]

    def has_command(self, name):
        return name in self.commands

    def eval(self, script):
        from rqs.tcl.values import split_list

        result = ""
        for line in script.splitlines():
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            words = split_list(line)
            if words[0] not in self.commands:
                from rqs.tcl.errors import TclError

                raise TclError(f'invalid command name "{words[0]}"')
            value = self.commands[words[0]](self, words)
            result = "" if value is None else str(value)
        return result


def make_interp():
    interp = None
    try:
        from rqs import Interp

        interp = Interp()
        interp.eval("set ::gl_test_probe 1")
    except Exception:
        interp = LineInterp()
    import rqs.gl

    rqs.gl.install(interp)
    return interp


def read_pnm(path):
    """(magic, maxval, pixels top row first): (h, w, 3) for P6, (h, w) for P5."""
    import re

    blob = open(path, "rb").read()
    m = re.match(rb"(P[56])\s+(\d+)\s+(\d+)\s+(\d+)\s", blob)
    magic, w, h, maxval = m.group(1), int(m.group(2)), int(m.group(3)), int(m.group(4))
    body = blob[m.end():]
    dtype = ">u2" if maxval > 255 else np.uint8
    data = np.frombuffer(body, dtype=dtype)
    if magic == b"P6":
        return magic, maxval, data[: w * h * 3].reshape(h, w, 3).astype(np.int64)
    return magic, maxval, data[: w * h].reshape(h, w).astype(np.int64)


def grab(interp, tmp_path, name="out.ppm", extra=""):
    """glImage get into a file and read it back independently, bottom row first."""
    path = str(tmp_path / name)
    interp.eval(f"glImage get {path} {extra}")
    _magic, _maxval, px = read_pnm(path)
    return px[::-1]


def test_install_imports_neither_numpy_nor_moderngl():
    code = ("import sys\n"
            "class I:\n"
            "    def __init__(self): self.c = {}\n"
            "    def register(self, n, f): self.c[n] = f\n"
            "    def has_command(self, n): return n in self.c\n"
            "import rqs.gl\n"
            "i = I(); rqs.gl.install(i)\n"
            "print(len(i.c), 'numpy' in sys.modules, 'moderngl' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    count, has_numpy, has_moderngl = out.stdout.split()
    import rqs.gl

    assert int(count) == len(rqs.gl.command_names())
    assert has_numpy == "False" and has_moderngl == "False"


def test_every_c52_command_is_registered():
    # the command names of C.5.2-C.5.4, typed from the specification's headings
    spec = """glAddColor glAddColors glBegin glEnd glCallList glClearColor glClearDepth
    glClipPlane glColor glColorMaterial glCullFace glDeleteLists glDepthFunc glDisable
    glEnable glFinish glFlush glFrontFace glFrustum glGetInteger glIsList glLight
    glLightModel glLineWidth glLoadIdentity glLoadMatrix glMaterial glMatrixMode
    glMultMatrix glNewList glEndList glOrtho glPixelStore glPixelZoom glPointSize
    glPolygonMode glPushMatrix glPopMatrix glRasterPos glRect glRotate glScale
    glShadeModel glSwap glTranslate glVertex glViewport gluCylinder gluDeleteQuadric
    gluDisk gluLookAt gluNewQuadric gluSphere glContour glImage glMesh glMeshErrorImage
    glVolumeSlice glRaster glNormal""".split()
    interp = LineInterp()
    import rqs.gl

    rqs.gl.install(interp)
    missing = [name for name in spec if not interp.has_command(name)]
    assert missing == []


def test_no_raster_is_a_clear_error():
    import pytest
    from rqs.tcl.errors import TclError

    interp = make_interp()
    with pytest.raises(TclError, match="glRaster"):
        interp.eval("glBegin triangles")


def test_context_failure_names_the_library_and_the_fix(monkeypatch):
    import pytest
    import moderngl

    from rqs.gl import context
    from rqs.tcl.errors import TclError

    def fail(**_kwargs):
        raise Exception("libEGL.so.1: cannot open shared object file: No such file or directory")

    monkeypatch.setattr(context, "_context", None)
    monkeypatch.setattr(moderngl, "create_standalone_context", fail)
    with pytest.raises(TclError) as err:
        context.get_context()
    assert "libEGL" in err.value.message
    assert "apt-get install libegl1 libgl1-mesa-dri" in err.value.message


def test_a_forked_child_gets_an_error_not_a_hang(monkeypatch):
    import pytest

    from rqs.gl import context
    from rqs.tcl.errors import TclError

    context.get_context()
    # as the fork hook leaves it in a child: the context belongs to another process
    monkeypatch.setattr(context, "_owner_pid", -1)
    with pytest.raises(TclError, match="spawn"):
        context.get_context()
