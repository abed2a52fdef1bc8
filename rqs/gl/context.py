"""The one moderngl context of the process (design note 13).

The context is core profile, created offscreen through EGL (Mesa llvmpipe,
or the GPU where there is one).  Every raster renders into framebuffers of
this context; a window, when there is one, only shows their pixels.

Mesa hangs in a child process forked after a context exists, so the first
context switches multiprocessing to `spawn` and a forked child that tries to
draw gets an error instead of a hang.
"""

import os

from rqs.tcl.errors import TclError

_context = None
_owner_pid = None
_fork_hook_installed = False

INSTALL_HINT = "apt-get install libegl1 libgl1-mesa-dri"


def _missing_library(message):
    """Name the system library a failed context creation points to."""
    text = message.lower()
    if "libegl" in text or "egl" in text and "not found" in text:
        return "libEGL (package libegl1)"
    if "libgl" in text or "dri" in text or "swrast" in text or "llvmpipe" in text:
        return "the Mesa OpenGL drivers (package libgl1-mesa-dri)"
    return "libEGL or the Mesa drivers (packages libegl1, libgl1-mesa-dri)"


def _forked_child():
    global _context
    _context = None  # the parent's context is unusable here; never touch it


def get_context():
    """The process's moderngl context, created on first use."""
    global _context, _owner_pid, _fork_hook_installed
    if _context is not None:
        if _owner_pid != os.getpid():
            raise TclError("OpenGL is unavailable in a forked child process: "
                           "start workers with multiprocessing's 'spawn' method")
        return _context
    if _owner_pid is not None and _owner_pid != os.getpid():
        raise TclError("OpenGL is unavailable in a forked child process: "
                       "start workers with multiprocessing's 'spawn' method")
    try:
        import moderngl
    except ImportError as exc:
        raise TclError(f"cannot load moderngl ({exc}): pip install moderngl") from None
    try:
        ctx = moderngl.create_standalone_context(backend="egl")
    except Exception as exc:  # glcontext raises plain Exceptions with the loader's text
        lib = _missing_library(str(exc))
        raise TclError(f"cannot create an OpenGL context through EGL: {exc}; "
                       f"missing {lib}? Install with: {INSTALL_HINT}") from None
    if ctx.version_code < 330:
        raise TclError(f"OpenGL 3.3 or later is needed, the driver offers {ctx.version_code}; "
                       f"install the Mesa drivers: {INSTALL_HINT}")
    _context = ctx
    _owner_pid = os.getpid()
    if not _fork_hook_installed:
        os.register_at_fork(after_in_child=_forked_child)
        _fork_hook_installed = True
    _prefer_spawn()
    return ctx


def _prefer_spawn():
    """Make multiprocessing start workers with spawn unless the program chose already."""
    import multiprocessing

    if multiprocessing.get_start_method(allow_none=True) is None:
        multiprocessing.set_start_method("spawn")


def has_context():
    return _context is not None and _owner_pid == os.getpid()
