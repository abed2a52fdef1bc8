"""An on-screen window for a raster, in interactive sessions with a display.

Rendering always happens offscreen in the EGL context; the window only shows
the raster's composited picture (underlay, normal, overlay).  It is made with
glfw and painted with glDrawPixels in glfw's own GL context (PyOpenGL), then
the EGL context is made current again.  Every GL command that finishes a
picture (glEnd, glFlush, glFinish, glSwap) repaints.  While the prompt waits
for input, Python's PyOS_InputHook (which readline calls about ten times a
second) handles the window's events, as matplotlib and IPython do for Tk;
a shell reading input some other way can call `poll()` itself.

Without a display, or when stdin is not a terminal (batch runs, tests), no
window is made and `mapped` still reports 1: offscreen rasters are always
ready to draw into.
"""

import os
import sys

_windows = []
_glfw_ready = False

CURSORS = {"arrow": "ARROW_CURSOR", "left_ptr": "ARROW_CURSOR", "xterm": "IBEAM_CURSOR",
           "crosshair": "CROSSHAIR_CURSOR", "hand1": "HAND_CURSOR", "hand2": "HAND_CURSOR",
           "sb_h_double_arrow": "HRESIZE_CURSOR", "sb_v_double_arrow": "VRESIZE_CURSOR"}


def wanted():
    """A window is shown only with a display in an interactive session."""
    if os.environ.get("RQS_NO_WINDOW"):
        return False
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return False
    try:
        return sys.stdin.isatty()
    except (AttributeError, ValueError):
        return False


def _init():
    global _glfw_ready
    import glfw

    if not _glfw_ready:
        if not glfw.init():
            from rqs.tcl.errors import TclError

            raise TclError("cannot open a window: glfw could not connect to the display")
        _glfw_ready = True
    return glfw


class Window:
    def __init__(self, raster):
        glfw = _init()
        self.glfw = glfw
        self.raster = raster
        glfw.window_hint(glfw.RESIZABLE, False)
        self.handle = glfw.create_window(raster.width, raster.height, raster.path, None, None)
        if not self.handle:
            from rqs.tcl.errors import TclError

            raise TclError("cannot open a window for the raster")
        glfw.set_window_refresh_callback(self.handle, lambda _w: self.refresh())
        self.set_cursor(raster.cursor)
        _windows.append(self)

    def set_cursor(self, name):
        shape = CURSORS.get(name)
        if shape:
            cursor = self.glfw.create_standard_cursor(getattr(self.glfw, shape))
            self.glfw.set_cursor(self.handle, cursor)

    def resize(self, width, height):
        self.glfw.set_window_size(self.handle, width, height)

    def refresh(self):
        """Paint the raster's picture into the window."""
        from OpenGL import GL

        from rqs.gl.session import context

        ctx = context()
        pixels = self.raster.composite()
        glfw = self.glfw
        glfw.make_context_current(self.handle)
        try:
            w, h = glfw.get_framebuffer_size(self.handle)
            GL.glViewport(0, 0, w, h)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            GL.glRasterPos2f(-1.0, -1.0)
            GL.glDrawPixels(pixels.shape[1], pixels.shape[0], GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                            pixels.tobytes())
            glfw.swap_buffers(self.handle)
        finally:
            glfw.make_context_current(None)
            ctx.__enter__()  # the EGL context draws again

    def close(self):
        if self in _windows:
            _windows.remove(self)
        self.glfw.destroy_window(self.handle)


def open_window(raster):
    window = Window(raster)
    _install_input_hook()
    return window


_hook = None


def _install_input_hook():
    """Poll the windows from PyOS_InputHook unless another hook is installed."""
    global _hook
    import ctypes

    if _hook is not None:
        return
    hook_type = ctypes.CFUNCTYPE(ctypes.c_int)

    def hook():
        try:
            poll()
        except Exception:  # a failing window must not break the prompt
            pass
        return 0

    _hook = hook_type(hook)
    slot = ctypes.c_void_p.in_dll(ctypes.pythonapi, "PyOS_InputHook")
    if not slot.value:
        slot.value = ctypes.cast(_hook, ctypes.c_void_p).value


def poll():
    """Handle window events; a closed window destroys its raster."""
    if not _windows:
        return
    glfw = _windows[0].glfw
    glfw.poll_events()
    for win in list(_windows):
        if glfw.window_should_close(win.handle):
            session = win.raster.session
            if win.raster.path in session.rasters:
                session.destroy_raster(win.raster.path)
