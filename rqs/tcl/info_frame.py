"""`info frame` (cf. tclCmdIL.c InfoFrameCmd).

Nothing is recorded while scripts run: the command frames are read off the
Python stack when `info frame` asks.  Each evaluation unit (a script given
to eval_unit, a proc or lambda body) is one frame; its current command is
the innermost command its compiled runner (rqs.tcl.compile) is executing,
with the line counted from the unit's start.

Differences from tclsh: a proc body reports `type proc` and body-relative
lines even when the proc was defined in a file (tclsh then reports the
file's lines), and a command word's own substitutions are not frames.
"""

import sys

import rqs.tcl.compile as compile_mod
from rqs.tcl.cmd_proc import Proc, _apply_call, source_file
from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list, parse_int, to_str


def _inner_code(outer, name):
    """The code object of the closure `name` defined inside function `outer`."""
    for const in outer.__code__.co_consts:
        if hasattr(const, "co_name") and const.co_name == name:
            return const
    return None


_RUNNERS = {c for c in (_inner_code(compile_mod._make_runner, "run"),
                        _inner_code(compile_mod._make_runner, "run1"),
                        _inner_code(compile_mod.Compiler.part_getter, "cmdsub1"))
            if c is not None}
_PROC_CALL = {Proc.call.__code__, _apply_call.__code__}
_SOURCE = source_file.__code__


def _current_command(loc):
    """(text, line, frame) of the command a runner's Python frame executes."""
    if "t0" in loc:
        return loc["t0"], loc["l0"], loc.get("f")
    i = loc.get("i", 0)
    texts, lines = loc.get("texts"), loc.get("lines")
    if not texts or i >= len(texts):
        return None
    return texts[i], lines[i], loc.get("f")


def frames(interp):
    """The command frames, outermost first: dicts of info frame's keys."""
    eval_unit = type(interp).eval_unit.__code__     # (the interpreter imports this module)
    out = []
    cmd = None
    pf = sys._getframe(1)
    while pf is not None:
        code = pf.f_code
        if code in _RUNNERS:
            if cmd is None:
                cmd = _current_command(pf.f_locals)
        elif code in _PROC_CALL or code is eval_unit:
            if cmd is not None:
                out.append(_describe(pf, code, cmd, interp.frame.level))
            cmd = None
        pf = pf.f_back
    out.reverse()
    return out


def _describe(pf, code, cmd, current_level):
    text, line, frame = cmd
    d = {"type": "eval"}
    if code in _PROC_CALL:
        d["type"] = "proc"
    else:
        up = pf.f_back
        while up is not None and up.f_code.co_name == "eval_in":
            up = up.f_back
        if up is not None and up.f_code is _SOURCE:
            d["type"] = "source"
            d["file"] = to_str(up.f_locals.get("path", ""))
    d["line"] = line
    d["cmd"] = text
    if frame is not None and frame.is_proc and frame.lam is None:
        name = _proc_name(frame)
        if name:
            d["proc"] = name
    if frame is not None:
        d["level"] = current_level - frame.level      # as tclsh: relative to the caller
    return d


def _proc_name(frame):
    p = frame.proc
    cmd = getattr(p, "ns_cmd", None)
    if cmd is not None:
        return cmd.fullname()
    name = getattr(p, "name", None)
    ns = getattr(p, "ns", None)
    if not name or ns is None:
        return name
    return name if name.startswith("::") else ns.qualify(name.rsplit("::", 1)[-1])


def info_frame(interp, a):
    if len(a) > 1:
        raise TclError('wrong # args: should be "info frame ?number?"', "TCL WRONGARGS")
    fs = frames(interp)
    if not a:
        return len(fs)
    s = to_str(a[0])
    n = parse_int(s)
    if n is None:
        raise TclError(f'expected integer but got "{s}"', "TCL VALUE NUMBER")
    k = n if n > 0 else len(fs) + n
    if k < 1 or k > len(fs):
        raise TclError(f'bad level "{s}"', "TCL LOOKUP LEVEL " + s)
    d = fs[k - 1]
    items = []
    for key in ("type", "line", "file", "cmd", "proc", "level"):
        if key in d:
            items += [key, d[key]]
    return make_list(items)
