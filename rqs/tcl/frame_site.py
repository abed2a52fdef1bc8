"""Where a command of a Tcl unit stands in its file, read off the Python
stack (for info frame, TIP 280; rqs.tcl.info_frame builds the frames).

Apart from info_frame so that cmd_proc, which asks for a proc's definition
site when `proc` runs in a file, imports this module and registers its unit
functions here, and info_frame needs cmd_proc for neither: imports point
one way.
"""

import sys

import rqs.tcl.compile as compile_mod
from rqs.tcl.values import to_str


def _inner_code(outer, name):
    """The code object of the closure `name` defined inside function `outer`."""
    for const in outer.__code__.co_consts:
        if hasattr(const, "co_name") and const.co_name == name:
            return const
    return None


# the runners compile.py registers (some are generated when first needed)
RUNNERS = compile_mod.RUNNER_CODES
RUNNERS.update(c for c in (_inner_code(compile_mod.Compiler._cmdsub, "cmdsub1"),)
               if c is not None)
# the code objects of the functions that run a proc/lambda body and that
# source a file, registered by their module (rqs.tcl.cmd_proc), which
# imports this one
PROC_CALLS = set()
SOURCES = set()


def mark_units(proc_calls, source):
    """Register the functions whose Python frames are proc/lambda units and
    the one that sources a file."""
    PROC_CALLS.update(f.__code__ for f in proc_calls)
    SOURCES.add(source.__code__)


def current_command(loc):
    """(text, line, frame) of the command a runner's Python frame executes."""
    if "t0" in loc:
        return loc["t0"], loc["l0"], loc.get("f")
    i = loc.get("i", 0)
    texts, lines = loc.get("texts"), loc.get("lines")
    if not texts or i >= len(texts):
        return None
    return texts[i], lines[i], loc.get("f")


def unit_origin(pf, code, eval_unit):
    """(file, line of the unit's first line) for a unit's Python frame (a
    proc call or eval_unit) whose commands have file lines, else None: a
    sourced file, a proc with a site, or a script that is a braced word of
    a command in such a unit (namespace eval ns {...}, eval {...})."""
    if code in PROC_CALLS:
        return getattr(pf.f_locals.get("self"), "site", None)
    script = pf.f_locals.get("script")
    up = pf.f_back
    while up is not None and up.f_code.co_name == "eval_in":
        up = up.f_back
    if up is not None and up.f_code in SOURCES:
        return to_str(up.f_locals.get("path", "")), 1
    if script.__class__ is not str:
        return None
    return word_site(up, eval_unit, script)


def word_site(pf, eval_unit, word):
    """Where braced `word` of the innermost command running at or above
    Python frame pf starts: (file, line), or None."""
    cmd = None
    while pf is not None:
        code = pf.f_code
        if code in RUNNERS:
            if cmd is None:
                cmd = current_command(pf.f_locals)
                if cmd is None:
                    return None
        elif code in PROC_CALLS or code is eval_unit:
            if cmd is None:
                return None
            origin = unit_origin(pf, code, eval_unit)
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
    return word_site(sys._getframe(1), type(interp).eval_unit.__code__, body)
