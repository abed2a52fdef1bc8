"""The error stack: `info errorstack` and the `-errorstack` return option
(cf. tclBasic.c, TclLogCommandInfo).

As an error unwinds, its TclError collects `INNER cmd` (the innermost
failing command, as execute.log_error saw it), then `CALL {proc args}` for
each proc or lambda it leaves and `UP n` for each uplevel it leaves.  Where
it is caught, the frame it was caught in adds its own entry (CALL for a
proc, UP n inside an uplevel), as Tcl logs the failing command there too.
An error made by `return -errorstack L` starts from L instead (the procs it
then leaves add their CALLs as before).  An error made already logged (a
level-0 `return -code error` or `error` given a non-empty -errorinfo: Tcl's
ERR_ALREADY_LOGGED) logs nothing in the frame it is raised in: no CALL or UP
for that frame, and caught there its stack is L or, none given, the
interpreter's last one as it is (Tcl resets the stack only when it logs);
the next frame that logs it starts a fresh stack (INNER: its command).  An
uplevel that stays at its own level adds no UP, but in a proc that proc's
CALL; so does any script run as a unit of its own (eval, a non-literal
catch or if body): Tcl logs the error again where each bytecode unit ends.

Tcl's INNER entry names the bytecode instruction that failed; here it is
the command's text.
"""

from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list, to_list, to_str


def _stack(e):
    st = getattr(e, "estack", None)
    if st is None:
        st = e.estack = ["INNER", getattr(e, "inner", None) or ""]
    return st


def note_call(e, argv):
    """`e` leaves the proc (or lambda) called with argv: its CALL, added where
    Tcl logs the error in that frame (TclLogCommandInfo) -- so not for the
    first frame an error made already logged (-errorinfo given) leaves."""
    if not _left_unlogged(e):
        _stack(e).extend(("CALL", make_list(list(argv))))


def left_unit(interp, e, frame):
    """`e` leaves a script evaluated as a unit of its own (eval, a catch or
    if of a non-literal body, namespace eval): Tcl's bytecode ends there and
    the command that ran it logs the error again, in the same frame (its
    CALL or UP once more) -- or, already logged, for the first time."""
    if _left_unlogged(e):
        return
    if frame is not interp.frame and frame.argv:
        # a namespace eval's frame: Tcl's CALL names its command
        _stack(e).extend(("CALL", make_list(list(frame.argv))))
    else:
        _stack(e).extend(_frame_entry(interp))


def _frame_entry(interp):
    """What TclLogCommandInfo adds for the current frame: UP n inside an
    uplevel, a proc's CALL, nothing at the top level."""
    frame = interp.frame
    ups = _uplevels(interp)
    if ups and ups[-1][0] is frame and ups[-1][1]:
        return ("UP", str(ups[-1][1]))
    if frame.argv:      # a proc's, a lambda's, a namespace eval's frame
        return ("CALL", make_list(list(frame.argv)))
    return ()


def _left_unlogged(e):
    """Whether `e` leaves the frame it was raised in already logged (which
    logs nothing); the frames after it log it again."""
    if not getattr(e, "unlogged_frame", False):
        return False
    e.unlogged_frame = False
    if getattr(e, "estack", None) is None:
        e.inner_pending = True      # the next command logged is its INNER
    return True


def _uplevels(interp):
    return interp.assoc.setdefault("errorstack.uplevels", [])


def run_uplevel(interp, script, target, direct=False):
    """uplevel's evaluation of `script` in frame `target` (direct: command
    by command, not compiled): an error leaving it notes `UP n` (n the
    levels it went up)."""
    caller = interp.frame
    ups = _uplevels(interp)
    ups.append((target, caller.level - target.level))
    try:
        return interp.eval_in(script, target, '"uplevel" body', direct, False)
    except TclError as e:
        if _left_unlogged(e):
            pass
        elif caller.level != target.level:
            _stack(e).extend(("UP", str(caller.level - target.level)))
        elif target.is_proc and target.argv is not None:
            # as TclLogCommandInfo: no uplevel'd frame, so the proc's own CALL
            _stack(e).extend(("CALL", make_list(list(target.argv))))
        raise
    finally:
        ups.pop()


def given(e, stack):
    """`e` comes from `return -code error -errorstack stack`."""
    e.estack = list(stack)


def already_logged(e):
    """`e` comes from a level-0 return (or error) given a non-empty
    -errorinfo: the frame it starts in logs nothing (ERR_ALREADY_LOGGED)."""
    e.unlogged_frame = True


def log_inner(e, text):
    """The command `text` logs `e` in the frame after an unlogged one: Tcl's
    stack reset there, so the command is its INNER."""
    if getattr(e, "inner_pending", False):
        e.inner_pending = False
        e.inner = text


def final(interp, e):
    """The error stack of `e` where it is caught now (remembered for `info
    errorstack`)."""
    done = getattr(e, "estack_final", None)
    if done is not None:
        interp.assoc["errorstack"] = done
        return done
    if getattr(e, "unlogged_frame", False):
        # caught in the frame it was raised in, which logged nothing
        st = getattr(e, "estack", None)
        done = make_list(st) if st is not None else interp.assoc.get("errorstack", "")
        e.estack_final = done
        interp.assoc["errorstack"] = done
        return done
    st = list(_stack(e))
    st.extend(_frame_entry(interp))
    done = e.estack_final = make_list(st)
    interp.assoc["errorstack"] = done
    return done


def current(interp):
    """`info errorstack`: the stack of the last error caught or reported."""
    return interp.assoc.get("errorstack", "")


def check_option(value):
    """A `-errorstack` value as a list, with tclsh's errors (TclError)."""
    try:
        items = to_list(value)
    except TclError:
        raise TclError(f'bad -errorstack value: expected a list but got "{to_str(value)}"',
                       "TCL RESULT NONLIST_ERRORSTACK") from None
    if len(items) % 2:
        raise TclError(f'forbidden odd-sized list for -errorstack: "{to_str(value)}"',
                       "TCL RESULT ODDSIZEDLIST_ERRORSTACK")
    return items
