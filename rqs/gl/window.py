"""An on-screen window for a raster, in interactive sessions with a display.

Rendering always happens offscreen in the EGL context; the window only shows
the raster's composited picture (underlay, normal, overlay).  It is made with
glfw and painted with glDrawPixels in glfw's own GL context, then the
offscreen context is made current again.  glFlush, glFinish and glSwap (and
glAddColor(s), a resize) repaint at once; any other drawing marks the window
dirty.  While the prompt waits for input, Python's PyOS_InputHook (which
readline calls about ten times a second) runs `poll()`: it handles the
window's events (an exposed window is repainted, a window closed by the user
destroys its raster) and repaints dirty windows, so what a command drew is
on the screen when the next prompt shows.  A shell reading input some other
way can call `poll()` itself.

glfw's context is created through EGL, like the offscreen one: with Mesa, a
GLX context made current in a process that already holds an EGL context
fails with BadAccess, and Xlib's default error handler then ends the whole
process.  The window does not take the keyboard focus, so what the user
types keeps going to the terminal.

The few GL 1.x entry points the window needs are called through ctypes with
the addresses glfw's context hands out, so no PyOpenGL is needed.

No window is made in batch runs (a script file, `-c`, a script on stdin:
`::tcl_interactive` is 0), when stdin is not a terminal, without a display,
or with RQS_NO_WINDOW set; `mapped` still reports 1 then: offscreen rasters
are always ready to draw into.
"""

import atexit
import ctypes
import os
import sys

_windows = []
_glfw_ready = False

CURSORS = {"arrow": "ARROW_CURSOR", "left_ptr": "ARROW_CURSOR", "xterm": "IBEAM_CURSOR",
           "crosshair": "CROSSHAIR_CURSOR", "hand1": "HAND_CURSOR", "hand2": "HAND_CURSOR",
           "sb_h_double_arrow": "HRESIZE_CURSOR", "sb_v_double_arrow": "VRESIZE_CURSOR"}

# GL 1.x constants used by the painter.
GL_COLOR_BUFFER_BIT = 0x4000
GL_UNPACK_ALIGNMENT = 0x0CF5
GL_RGB = 0x1907
GL_UNSIGNED_BYTE = 0x1401

_GL_PROTOTYPES = {
    "glViewport": (None, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int),
    "glClearColor": (None, ctypes.c_float, ctypes.c_float, ctypes.c_float, ctypes.c_float),
    "glClear": (None, ctypes.c_uint),
    "glPixelStorei": (None, ctypes.c_uint, ctypes.c_int),
    "glPixelZoom": (None, ctypes.c_float, ctypes.c_float),
    "glRasterPos2f": (None, ctypes.c_float, ctypes.c_float),
    "glDrawPixels": (None, ctypes.c_int, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                     ctypes.c_void_p),
}


def _interactive(interp):
    if interp is None:
        return False
    try:
        return interp.var_exists("::tcl_interactive") and \
            interp.get_var("::tcl_interactive") == "1"
    except Exception:
        return False


def wanted(interp=None):
    """A window is shown only with a display in an interactive session."""
    if os.environ.get("RQS_NO_WINDOW"):
        return False
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return False
    if not _interactive(interp):
        return False
    try:
        return sys.stdin.isatty()
    except (AttributeError, ValueError):
        return False


_last_error = ""


def _on_error(code, description):
    """glfw's error callback: keep the text for the Tcl error that follows."""
    global _last_error
    if isinstance(description, bytes):
        description = description.decode("utf-8", "replace")
    _last_error = description


def _clear_error():
    global _last_error
    _last_error = ""


def _failure(what):
    from rqs.tcl.errors import TclError

    return TclError(f"{what}: {_last_error}" if _last_error else what)


def _init():
    global _glfw_ready
    import glfw

    if not _glfw_ready:
        glfw.set_error_callback(_on_error)
        _clear_error()
        if not glfw.init():
            raise _failure("cannot open a window: glfw could not connect to the display")
        _glfw_ready = True
        atexit.register(_terminate)
    return glfw


def _terminate():
    """Close the windows and glfw before the interpreter goes away."""
    global _glfw_ready
    if not _glfw_ready:
        return
    import glfw

    for win in list(_windows):
        win.close()
    try:
        glfw.terminate()
    except Exception:
        pass
    _glfw_ready = False


class _GL:
    """The window context's GL 1.x functions, looked up once the context is current."""

    def __init__(self, glfw):
        for name, (restype, *argtypes) in _GL_PROTOTYPES.items():
            address = glfw.get_proc_address(name)
            if not address:
                raise RuntimeError(f"the window's GL context has no {name}")
            setattr(self, name, ctypes.CFUNCTYPE(restype, *argtypes)(address))


class Window:
    def __init__(self, raster):
        glfw = _init()
        self.glfw = glfw
        self.raster = raster
        glfw.default_window_hints()
        glfw.window_hint(glfw.CLIENT_API, glfw.OPENGL_API)
        glfw.window_hint(glfw.CONTEXT_CREATION_API, glfw.EGL_CONTEXT_API)
        glfw.window_hint(glfw.RESIZABLE, False)
        glfw.window_hint(glfw.FOCUSED, False)         # the keyboard stays with the terminal
        glfw.window_hint(glfw.FOCUS_ON_SHOW, False)
        from rqs.gl.session import context

        ctx = context()
        _clear_error()
        try:
            self.handle = glfw.create_window(raster.width, raster.height, raster.path,
                                             None, None)
        finally:
            ctx.__enter__()
        if not self.handle:
            raise _failure("cannot open a window for the raster")
        self.gl = None
        self.cursor = None
        self.dirty = True
        try:
            self._current(lambda: self._setup())
        except Exception:
            glfw.destroy_window(self.handle)
            raise
        glfw.set_window_refresh_callback(self.handle, lambda _w: self.refresh())
        self.set_cursor(raster.cursor)
        _windows.append(self)

    def _setup(self):
        self.glfw.swap_interval(0)    # a repaint never waits for the screen's refresh
        self.gl = _GL(self.glfw)

    def _current(self, paint):
        """Run `paint` with the window's context current, then the offscreen one again."""
        from rqs.gl.session import context

        ctx = context()
        glfw = self.glfw
        glfw.make_context_current(self.handle)
        try:
            paint()
        finally:
            glfw.make_context_current(None)
            ctx.__enter__()  # the EGL context draws again

    def set_cursor(self, name):
        shape = CURSORS.get(name)
        cursor = self.glfw.create_standard_cursor(getattr(self.glfw, shape)) if shape else None
        self.glfw.set_cursor(self.handle, cursor)
        if self.cursor is not None:
            self.glfw.destroy_cursor(self.cursor)
        self.cursor = cursor

    def resize(self, width, height):
        self.glfw.set_window_size(self.handle, width, height)
        self.refresh()

    def refresh(self):
        """Paint the raster's picture into the window."""
        if not self.raster.layers or self.handle is None:
            return
        self.dirty = False
        pixels = self.raster.composite()       # read with the offscreen context current
        data = pixels.tobytes()
        height, width = pixels.shape[:2]

        def paint():
            gl = self.gl
            fb_w, fb_h = self.glfw.get_framebuffer_size(self.handle)
            gl.glViewport(0, 0, fb_w, fb_h)
            gl.glClearColor(0.0, 0.0, 0.0, 1.0)
            gl.glClear(GL_COLOR_BUFFER_BIT)
            gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
            gl.glPixelZoom(fb_w / width, fb_h / height)   # a scaled screen fills the window
            gl.glRasterPos2f(-1.0, -1.0)
            gl.glDrawPixels(width, height, GL_RGB, GL_UNSIGNED_BYTE, data)
            self.glfw.swap_buffers(self.handle)

        self._current(paint)

    def close(self):
        if self in _windows:
            _windows.remove(self)
        if self.handle is not None:
            handle, self.handle = self.handle, None
            self.glfw.destroy_window(handle)
            if self.cursor is not None:
                self.glfw.destroy_cursor(self.cursor)
                self.cursor = None
            self.glfw.poll_events()   # the server unmaps it now, not at the next prompt


def open_window(raster):
    window = Window(raster)
    _install_input_hook()
    window.refresh()
    return window


# --- the input hook ----------------------------------------------------------------
#
# readline waits for a key in select() with a 0.1 s timeout while PyOS_InputHook
# is set, and calls the hook after every wake-up, also after a Ctrl-C
# interrupted select().  A hook written in Python then runs the pending SIGINT
# handler itself: the KeyboardInterrupt is raised inside the ctypes callback,
# which can only report it as unraisable, and readline, finding no signal
# left, would go on reading: Ctrl-C at the prompt would be lost.  So an
# interrupt caught there is handed back: the hook is swapped for a C function
# that runs no Python (libc's getpid, which keeps readline's 0.1 s timeout),
# SIGINT is sent again to the main thread, whose select() now turns it into
# the KeyboardInterrupt that input() raises, and the hook is put back a moment
# later (picked up within 0.1 s, so the windows never stay unpolled).

_hook = None            # the ctypes callback (kept alive here)
_hook_function = None   # the Python function behind it
_hook_address = None
_previous_unraisablehook = None
REDELIVER_DELAY = 0.02  # s, before SIGINT is sent again
REINSTALL_DELAY = 0.25  # s, before the hook is put back


def _hook_slot():
    return ctypes.c_void_p.in_dll(ctypes.pythonapi, "PyOS_InputHook")


def _install_input_hook():
    """Poll the windows from PyOS_InputHook unless another hook is installed."""
    global _hook, _hook_function, _hook_address, _previous_unraisablehook

    if _hook is not None:
        return
    hook_type = ctypes.CFUNCTYPE(ctypes.c_int)

    def hook():
        try:
            poll()
        except Exception:  # a failing window must not break the prompt
            pass
        return 0

    _hook_function = hook
    _hook = hook_type(hook)
    _hook_address = ctypes.cast(_hook, ctypes.c_void_p).value
    slot = _hook_slot()
    if slot.value:
        return  # another toolkit polls from the hook; `poll()` is then up to the shell
    slot.value = _hook_address
    _previous_unraisablehook = sys.unraisablehook
    sys.unraisablehook = _unraisable


def _unraisable(info):
    if info.object is _hook_function and info.exc_type is not None \
            and issubclass(info.exc_type, KeyboardInterrupt):
        _redeliver_interrupt()
        return
    _previous_unraisablehook(info)


def _placeholder_address():
    """A hook that runs no Python code: libc's getpid (int (void), no effects)."""
    return ctypes.cast(ctypes.CDLL(None).getpid, ctypes.c_void_p).value


def _redeliver_interrupt():
    """Make the Ctrl-C that the hook swallowed reach input() as KeyboardInterrupt."""
    import signal
    import threading
    import time

    slot = _hook_slot()
    if slot.value != _hook_address:
        return
    slot.value = _placeholder_address()
    main = threading.main_thread().ident

    def later():
        time.sleep(REDELIVER_DELAY)
        signal.pthread_kill(main, signal.SIGINT)
        time.sleep(REINSTALL_DELAY)
        if slot.value == _placeholder_address():
            slot.value = _hook_address

    threading.Thread(target=later, name="rqs-window-sigint", daemon=True).start()


def poll():
    """Handle window events and repaint what was drawn since; a closed window
    destroys its raster."""
    if not _windows:
        return
    glfw = _windows[0].glfw
    glfw.poll_events()
    for win in list(_windows):
        if glfw.window_should_close(win.handle):
            session = win.raster.session
            if win.raster.path in session.rasters:
                session.destroy_raster(win.raster.path)
            else:
                win.close()
    for win in list(_windows):
        if win.dirty:
            win.refresh()
