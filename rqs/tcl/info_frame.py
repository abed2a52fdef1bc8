"""`info frame` (cf. tclCmdIL.c InfoFrameCmd).

Nothing is recorded while scripts run: the command frames are read off the
Python stack when `info frame` asks.  Each evaluation unit (a script given
to eval_unit, a proc or lambda body) is one frame; its current command is
the innermost command its compiled runner (rqs.tcl.compile) is executing,
with the line counted from the unit's start.

A proc whose `proc` command stood in a sourced file (or in the body of such
a proc) with a braced body has a `site` (definition_site, found once when it
is defined): its commands then report `type source`, the file and the file's
lines, as tclsh's (TIP 280).  Difference from tclsh: a command word's own
substitutions are not frames.
"""

import os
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


def _unit_origin(pf, code, eval_unit):
    """(file, line of the unit's first line) for a unit's Python frame (a
    proc call or eval_unit) whose commands have file lines, else None: a
    sourced file, a proc with a site, or a script that is a braced word of
    a command in such a unit (namespace eval ns {...}, eval {...})."""
    if code in _PROC_CALL:
        return getattr(pf.f_locals.get("self"), "site", None)
    script = pf.f_locals.get("script")
    up = pf.f_back
    while up is not None and up.f_code.co_name == "eval_in":
        up = up.f_back
    if up is not None and up.f_code is _SOURCE:
        return to_str(up.f_locals.get("path", "")), 1
    if script.__class__ is not str:
        return None
    return _word_site(up, eval_unit, script)


def _word_site(pf, eval_unit, word):
    """Where braced `word` of the innermost command running at or above
    Python frame pf starts: (file, line), or None."""
    cmd = None
    while pf is not None:
        code = pf.f_code
        if code in _RUNNERS:
            if cmd is None:
                cmd = _current_command(pf.f_locals)
                if cmd is None:
                    return None
        elif code in _PROC_CALL or code is eval_unit:
            if cmd is None:
                return None
            origin = _unit_origin(pf, code, eval_unit)
            if origin is None:
                return None
            text = cmd[0]
            start = text.find("{" + word + "}")
            if start < 0:
                return None
            return origin[0], origin[1] + cmd[1] - 1 + text.count("\n", 0, start)
        pf = pf.f_back
    return None


def definition_site(interp, body):
    """Where the body of the proc being defined (by the innermost command
    running) starts in its file: (file, line), or None when that command is
    not in a file or the body is not a braced word of it."""
    return _word_site(sys._getframe(1), type(interp).eval_unit.__code__, body)


def _normalized(path):
    """The file name as tclsh reports it: absolute, its directories resolved."""
    head, tail = os.path.split(os.path.abspath(path))
    return os.path.join(os.path.realpath(head), tail)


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
                out.append(_describe(interp, pf, code, cmd, interp.frame.level))
            cmd = None
        pf = pf.f_back
    out.reverse()
    return out


def _describe(interp, pf, code, cmd, current_level):
    text, line, frame = cmd
    d = {"type": "proc" if code in _PROC_CALL else "eval"}
    origin = _unit_origin(pf, code, type(interp).eval_unit.__code__)
    if origin is not None:
        d["type"] = "source"
        d["file"] = _normalized(origin[0])
        line += origin[1] - 1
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
