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

import rqs.tcl.frame_site as site
from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list, to_c_int, to_str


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
        if code in site.RUNNERS:
            if cmd is None:
                cmd = site.current_command(pf.f_locals)
        elif code in site.PROC_CALLS or code is eval_unit:
            if cmd is not None:
                out.append(_describe(interp, pf, code, cmd, interp.frame.level))
            cmd = None
        pf = pf.f_back
    out.reverse()
    return out


def _describe(interp, pf, code, cmd, current_level):
    text, line, frame = cmd
    d = {"type": "proc" if code in site.PROC_CALLS else "eval"}
    origin = site.unit_origin(pf, code, type(interp).eval_unit.__code__)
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
    n = to_c_int(s)     # TclGetIntFromObj: 'integer value too large' past 32 bits
    k = n if n > 0 else len(fs) + n
    if k < 1 or k > len(fs):
        raise TclError(f'bad level "{s}"', "TCL LOOKUP LEVEL " + s)
    d = fs[k - 1]
    items = []
    for key in ("type", "line", "file", "cmd", "proc", "level"):
        if key in d:
            items += [key, d[key]]
    return make_list(items)
