"""Tcl return codes and the exceptions that carry them through Python.

A command signals an error by raising TclError(message).  The other
exceptions implement the non-error return codes (return, break, continue)
and are caught by the interpreter at the right level.
"""

TCL_OK = 0
TCL_ERROR = 1
TCL_RETURN = 2
TCL_BREAK = 3
TCL_CONTINUE = 4


class TclError(Exception):
    """A Tcl error: `message` is the result, `errorcode` the ::errorCode list.

    `errorinfo` is filled in by the interpreter as the error unwinds
    (the "while executing ..." trace); commands leave it None.
    """

    # a script's syntax error not yet logged (rqs.tcl.compile logs it twice)
    syntax = False

    def __init__(self, message, errorcode="NONE", errorinfo=None):
        super().__init__(message)
        self.message = message
        self.errorcode = errorcode
        self._info = errorinfo
        # set while unwinding: `logged` once the innermost command of the
        # current evaluation unit is in errorinfo; `line` its line there
        self.logged = errorinfo is not None
        self.line = 1

    def __str__(self):
        return self.message

    @property
    def errorinfo(self):
        """The ::errorInfo trace so far (the message until a trace starts)."""
        return self.message if self._info is None else self._info

    @errorinfo.setter
    def errorinfo(self, value):
        self._info = value


class TclControl(Exception):
    """Base of the non-error return codes."""

    code = TCL_OK


class TclReturn(TclControl):
    """`return` with its options (-code, -level, ...)."""

    code = TCL_RETURN

    def __init__(self, value="", code=TCL_OK, level=1, options=None):
        super().__init__(value)
        self.value = value
        self.return_code = code
        self.level = level
        self.options = options or {}


class TclBreak(TclControl):
    code = TCL_BREAK


class TclContinue(TclControl):
    code = TCL_CONTINUE


class TclExit(Exception):
    """`exit ?code?`: the shell ends the process with status `code`."""

    def __init__(self, code=0):
        super().__init__(code)
        self.code = code
