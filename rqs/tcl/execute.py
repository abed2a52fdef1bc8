"""How compiled code runs: control signals, the trace, the command call.

Return codes travel two ways: inside compiled code as the signal objects
BREAK, CONTINUE and RETURN (no Python exception in hot loops), and through
Python command functions as the exceptions of rqs.tcl.errors (TclBreak,
TclContinue, TclReturn).  Errors are always TclError.
"""

import traceback

import rqs.tcl.errorstack as errorstack
from rqs.tcl.errors import TclBreak, TclContinue, TclControl, TclError, TclExit, TclReturn
from rqs.tcl.values import to_str


class Sig:
    """A control signal returned by compiled code instead of a value."""

    __slots__ = ("name",)

    def __init__(self, name):
        self.name = name

    def __repr__(self):
        return self.name


BREAK = Sig("break")


CONTINUE = Sig("continue")


RETURN = Sig("return")


_LIMIT = 150


def _cmd_text(text):
    # Tcl cuts at 150 bytes of its own UTF-8 (NUL is C0 80 there), backing up to a
    # character's first byte; surrogatepass: lone surrogates come from invalid bytes
    b = text.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80")
    if len(b) <= _LIMIT:
        return text
    k = _LIMIT
    while k > 0 and b[k] & 0xC0 == 0x80:
        k -= 1
    return b[:k].replace(b"\xc0\x80", b"\0").decode("utf-8", "surrogatepass") + "..."


def log_error(e, text, line):
    """Record the failing command of the current unit in e.errorinfo."""
    t = _cmd_text(text)
    if e._info is None:
        e._info = f'{e.message}\n    while executing\n"{t}"'
        if not hasattr(e, "inner"):
            e.inner = t         # the INNER entry of its error stack (rqs.tcl.errorstack)
    else:
        e.errorinfo += f'\n    invoked from within\n"{t}"'
        errorstack.log_inner(e, t)
    e.logged = True
    e.line = line


def signal_exception(interp, sig):
    """The exception that carries signal `sig` through Python code."""
    if sig is BREAK:
        return TclBreak(interp.sig_value)
    if sig is CONTINUE:
        return TclContinue(interp.sig_value)
    value, code, level, opts = interp.ret
    return TclReturn(value, code, level, opts)


def internal_error(exc, argv):
    """A TclError for an unexpected Python exception (design note 14)."""
    name = to_str(argv[0]) if argv else "?"
    msg = f"internal error in \"{name}\": {type(exc).__name__}: {exc}"
    e = TclError(msg, "RQS INTERNAL " + type(exc).__name__)
    tb = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    e.errorinfo = msg + "\n    (Python traceback)\n" + tb.rstrip("\n")
    e.logged = False
    e.pre_info = True
    return e


def command_exception(interp, exc, argv):
    """What a Python exception out of command argv means, for every place
    that calls a command function (after letting TclError through): a
    break/continue/return exception becomes its signal, `exit` and
    interrupts go on, a Python stack overflow is Tcl's nesting error, and
    anything else an internal error (design note 14)."""
    if isinstance(exc, TclControl):
        return interp.control_signal(exc)
    if isinstance(exc, TclExit):
        raise exc
    if isinstance(exc, RecursionError):
        raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
    if isinstance(exc, MemoryError):
        # a value too big for the memory there is (Tcl would panic)
        raise TclError("not enough memory", "TCL MEMORY")
    raise internal_error(exc, argv)


def loop_exit(sig, result=""):
    """What a loop returns when its body (or step) ended with `sig`, BREAK or
    RETURN (CONTINUE just goes on with the next round): the loop's own
    result after `break`, the signal itself for `return`.  Every loop
    writes its body's outcome as

        r = body(f)
        if r.__class__ is Sig and r is not CONTINUE:
            return loop_exit(r)
    """
    return result if sig is BREAK else sig


def step_exit(sig):
    """What a `for` loop returns when its step ended with `sig`: `break`
    ends the loop normally, `continue` and `return` leave it as they are
    (tclsh: `for {} {1} {continue} {}` is a continue, code 4)."""
    return "" if sig is BREAK else sig


def complete_return(interp, value, code, opts):
    """What a `return` gives once its -level has run out (cf. Tcl's
    TclUpdateReturnInfo): its value for -code ok, the error for -code
    error, the break/continue signal, a plain return for -code return,
    else the return signal with level 0 (a catch sees the code)."""
    if code == 0:
        if opts:
            # Tcl keeps them with the result: a catch of this value shows them
            interp.assoc["return_opts"] = (value, opts)
        return value
    if code == 1:
        e = interp.return_error(value, opts or {})
        if opts and to_str(opts.get("-errorinfo", "")) != "":
            errorstack.already_logged(e)    # its frame logs it no more
        raise e
    if code == 3 or code == 4:
        interp.sig_value = value        # `return -code break V`: catch sees V
        if opts:
            interp.assoc["return_opts"] = (value, opts)
        return BREAK if code == 3 else CONTINUE
    interp.ret = (value, 0, 1, opts) if code == 2 else (value, code, 0, opts)
    return RETURN
