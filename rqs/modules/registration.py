"""How library-backed commands enter the interpreter: error translation and lazy registration.

Every command of rqs.modules and rqs.gl goes through here, so the library's
exceptions (rqs.errors) reach the user as Tcl errors with the library's
message, worded as the shell always worded them, and never as "internal
error" tracebacks.  Registration is lazy: a package lists its commands by
implementation module, and the module (with numpy, moderngl) is imported on
the first call of one of them, so the shell starts without them
(docs/internals.md, "Start-up and registration").  This module imports no numpy.
"""

import functools
import importlib

from rqs.errors import FileAccessError, FileFormatError, RQSError
from rqs.tcl.channels import posix_message
from rqs.tcl.errors import TclError


def tcl_error(exc):
    """The TclError for a library exception: its message, files named as Tcl names them."""
    if isinstance(exc, FileAccessError) and exc.action:
        cause = exc.__cause__
        if isinstance(cause, OSError) and cause.errno is None:
            reason = str(cause)     # a message, not a system error (rqs --safe's refusal): keep its case
        elif isinstance(cause, OSError):
            reason = posix_message(cause)
        else:
            reason = exc.problem
        return TclError(f'couldn\'t {exc.action} "{exc.path}": {reason}')
    if isinstance(exc, FileFormatError) and exc.what:
        return TclError(f'{exc.what} "{exc.path}" {exc.problem}')
    return TclError(str(exc))


def translated(func):
    """`func` as a command whose library exceptions become Tcl errors."""
    @functools.wraps(func)
    def command(interp, argv):
        try:
            return func(interp, argv)
        except RQSError as exc:
            raise tcl_error(exc) from None
    return command


def _lazy(module, name):
    impl = []   # the implementation, looked up on the first call

    def command(interp, argv):
        if not impl:
            impl.append(translated(importlib.import_module(module).COMMANDS[name]))
        return impl[0](interp, argv)
    command.__name__ = name
    return command


def register_lazily(interp, package, table, keep=()):
    """Register `table` = {module under `package`: command names} as lazy, translated commands.

    Each module defines the commands in a dict COMMANDS {name: func(interp, argv)};
    a test checks every table against its modules.  Names in `keep` that the
    interpreter already has are left as they are.
    """
    for module, names in table.items():
        for name in names:
            if name in keep and interp.has_command(name):
                continue
            interp.register(name, _lazy(f"{package}.{module}", name))
