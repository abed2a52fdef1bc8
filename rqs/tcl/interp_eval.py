"""Evaluating in a child: `interp eval`, invoking hidden commands, and the
transfer of results, return codes and errors between interpreters (as Tcl's
TclTransferResult moves them: an error keeps its ::errorInfo trace and the
receiving side adds its own command to it).
"""

import sys

from rqs.tcl.cmd_control import error_options
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.execute import BREAK, CONTINUE, RETURN, Sig, complete_return
from rqs.tcl.interp_limits import _counts
from rqs.tcl.interp_record import _from_child, record
from rqs.tcl.values import concat, join_list, to_str


def _transfer(parent, child, r, top=True):
    """What `interp eval` (top: Tcl_EvalObjEx at a top level, which completes
    a return) or an alias (the code as it is) gives its caller for the
    child's outcome `r`, then TclTransferResult."""
    kept = child.assoc.pop("return_opts", None)
    if kept is not None:
        parent.assoc["return_opts"] = kept      # a completed return's options
    if r.__class__ is not Sig:
        return r
    if r is BREAK or r is CONTINUE:
        parent.sig_value = child.sig_value      # `return -code break V`'s V
        return r
    if not top:
        parent.ret = child.ret
        return r
    value, code, level, opts = child.ret
    level -= 1
    if level > 0:
        parent.ret = (value, code, level, opts)
        return RETURN
    if code == 1:
        # the child's Tcl_GetReturnOptions: nothing logged it there, so its
        # error stack as it was, its line, the value as its -errorinfo
        given = {k: v for k, v in (opts or {}).items() if k != "-code" and k != "-level"}
        given["-errorstack"] = child.assoc.get("errorstack", "")
        given["-errorcode"] = given.get("-errorcode", "NONE")
        given["-errorinfo"] = given.get("-errorinfo", value)
        given["-errorline"] = given.get("-errorline", 1)
        e = parent.return_error(value, given)
        e.logged = False
        raise e
    return complete_return(parent, value, code, opts)


def run_in(parent, child, run, top=True):
    """Run run() (which evaluates in `child`) on behalf of `parent`: the
    child's limits apply, its errors are recorded there and transferred
    (`top`: as from a top-level evaluation, see _transfer)."""
    rec = record(child)
    if rec.deleted:
        raise TclError("attempt to call eval in deleted interpreter",
                       "TCL IDELETE {attempt to call eval in deleted interpreter}")
    limits = rec.limits
    rec.running += 1
    profile = sys.getprofile()
    try:
        if limits is not None and limits.active():
            r = limits.run(run)
        else:
            r = run()
    except TclError as e:
        if child is parent:
            raise
        child.record_error(e)
        raise _from_child(e, error_options(child, e)) from None
    finally:
        rec.running -= 1
        if rec.running == 0:
            rec.cancel = None
        if rec.deleted:
            prec = record(parent)
            # a deleted caller that is still running fails its next command too
            sys.setprofile(_deleted_guard if prec.deleted and prec.running else profile)
    if child is parent:
        return r
    return _transfer(parent, child, r, top)


def child_eval(parent, child, script):
    """`interp eval`: evaluate script in child at its current level."""
    def run():
        # Tcl counts the commands' nesting, not the script's: the top unit is level 0
        child.depth -= 1
        try:
            return child.eval_unit(script, child.frame)
        finally:
            child.depth += 1
    return run_in(parent, child, run)


def invoke_hidden(parent, child, words):
    """Call hidden command words[0] of child at its current level (for a
    trusted parent's checked aliases, as Tcl's safe base does)."""
    token = to_str(words[0])
    cmd = record(child).hidden.get(token)
    if cmd is None:
        raise TclError(f'invalid hidden command name "{token}"',
                       join_list(["TCL", "LOOKUP", "HIDDENTOKEN", token]))
    return run_in(parent, child, lambda: child.invoke(cmd, list(words)), False)


def _eval(interp, child, args, usage):
    if not args:
        raise wrong_args(usage)
    script = to_str(args[0]) if len(args) == 1 else concat(args)
    return child_eval(interp, child, script)


def _deleted_guard(frame, event, arg):
    """Profile function armed when an interpreter deleted itself through an
    alias: the next command it would run raises Tcl's error instead."""
    if event == "call" and _counts(frame.f_code):
        sys.setprofile(None)
        raise TclError("attempt to call eval in deleted interpreter", "TCL IDELETE")
