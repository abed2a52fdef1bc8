"""Leaf procedures: a body that runs no command at all.

A proc such as `proc add {a b} { return [expr {$a + $b}] }` evaluates one
expression of its own arguments and calls nothing: no command, no math
function, no other variable (whose read trace could run a script).  While
its body runs no Tcl code runs, so nothing can see its frame (info level,
uplevel, upvar) or keep a reference to it or its variables; Proc.call then
reuses one frame and its argument variables for every call instead of
building new ones (rqs.tcl.cmd_proc.Proc.call_leaf).  Whether a body is a
leaf holds for the compiled code of one epoch: once `expr` or `return` is
redefined or traced the body calls commands again, and Proc.compile asks
anew.
"""

import re

from rqs.tcl.parser import parse_script
from rqs.tcl.state import Frame, new_var

# what an expression may hold and still run no command: no [command], no
# function call or array element (a name or "$x" before "("), no backslash
# or ${...} (whose name this check would not see); every $name is checked
_NOT_LEAF = re.compile(r"[\[\\]|\$\{|[\w:]\s*\(")
_VAR = re.compile(r"\$((?:[A-Za-z0-9_]|::)+)")


class LeafFrame(Frame):
    """The frame a leaf proc reuses; `cells` are its argument variables in
    order, `code` the compiled body it was made for."""

    __slots__ = ("cells", "code")


def _leaf_expr(src):
    """The expression of a body `return [expr {E}]` or `expr {E}`, else None."""
    script = parse_script(src)
    if script.error is not None or len(script.commands) != 1:
        return None
    words = script.commands[0].words
    if len(words) == 2 and words[0].literal == "return" and not words[1].expand:
        parts = words[1].parts
        if len(parts) != 1 or type(parts[0]) is str or not hasattr(parts[0], "script"):
            return None
        return _leaf_expr(parts[0].script)
    if len(words) == 2 and words[0].literal == "expr" and words[1].braced:
        return words[1].literal
    return None


def is_leaf(body, names):
    """Whether a body with parameters `names` (all plain) runs no command."""
    e = _leaf_expr(body)
    if e is None or _NOT_LEAF.search(e):
        return False
    return all(m.group(1) in names for m in _VAR.finditer(e)) and \
        e.count("$") == len(_VAR.findall(e))


def leaf_frame(proc, code):
    """The reusable frame for `proc` whose body compiled to `code`, or None
    when it is no leaf (or `expr`/`return` no longer compile inline)."""
    names = proc.simple_names
    comp = proc.compiler
    if names is None or len(set(names)) != len(names) or \
            "expr" in comp.shadowed or "return" in comp.shadowed or \
            not is_leaf(proc.body, names):
        return None
    cells = tuple(new_var(None) for _ in names)
    f = LeafFrame(dict(zip(names, cells)), proc.ns, 0, None, True, None, proc)
    f.cells = cells
    f.code = code
    return f
