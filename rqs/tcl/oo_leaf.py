"""Leaf methods: a method body that runs no command at all.

A body such as `incr n $k`, `set total` or `if {$k >= 0} {incr n $k}`
(every command an inline-compiled incr, set, if of conditions that call
nothing, or final return, of the method's parameters, its declared
variables and literals) calls nothing: while it runs no Tcl code runs, so
nothing can see its frame (info level, uplevel, upvar, self) or keep a
reference to it or its variables.  The object command then reuses one
MethodFrame per object and method (rqs.tcl.oo_call.call_leaf) instead of
building a frame, a variable per argument and a link per declared
variable on every call; the declared variables the body uses are checked
to be the namespace's untraced cells on each call.

Whether a body is a leaf holds for the compiled code of one epoch: once
incr, set, if or return is redefined or traced the compiler's epoch changes
and the leaf frame is no longer used.
"""

import re

from rqs.tcl.oo_model import MethodFrame
from rqs.tcl.parser import VarRef, if_clauses, parse_script
from rqs.tcl.state import new_var
from rqs.tcl.values import parse_int

_INLINED = ("incr", "set", "return", "if")
# what a condition may hold and still run no command: no [command], no
# function call or array element (a name or "$x" before "("), no backslash
# or ${...} (whose name this check would not see); every $name is checked
_NOT_LEAF = re.compile(r"[\[\\]|\$\{|[\w:]\s*\(")
_VAR = re.compile(r"\$((?:[A-Za-z0-9_]|::)+)")


# the cell of a variable the namespace does not hold (yet): never any
# namespace's, so the call path's `nsvars.get(name) is not cell` sees it
# missing with no test for None there (unset leaves None)
MISSING = new_var(None)


class LeafFrame(MethodFrame):
    """The frame a leaf method reuses: `cells` its parameters' variables in
    order, `shared` the (name, cell) pairs of the object's variables the
    body uses (cell None: not seen yet), `epoch` the compiler epoch its
    body was judged in, `compiled` the compiler's epoch counter, `code` the
    body's Unit of that epoch once compiled, `argc` the length of a call's
    argv (object, method, the arguments)."""

    __slots__ = ("cells", "shared", "epoch", "compiled", "code", "nsvars", "argc")


def _plain(word, names):
    """Whether a word is a literal or $name of one of `names`."""
    if word.literal is not None:
        return True
    parts = word.parts
    return len(parts) == 1 and type(parts[0]) is VarRef and parts[0].index is None \
        and parts[0].name in names


def _uses(body, names):
    """The variables of `names` that a leaf body uses, or None when the body
    is not a leaf."""
    used = set()
    return used if _leaf_script(body, names, used, True) else None


def _leaf_script(src, names, used, top):
    """Whether script src runs no command (recording the variables it uses
    in `used`): each command an inline incr or set of `names`, an `if` of
    leaf conditions and bodies, and (top: the method's own body) a final
    `return value`."""
    script = parse_script(src)
    if script.error is not None or not script.commands:
        return False
    last = len(script.commands) - 1
    for k, cmd in enumerate(script.commands):
        words = cmd.words
        if any(w.expand for w in words):
            return False
        head = words[0].literal
        if head == "return":
            # only a final `return value` compiles inline (as the body's result)
            if not top or k != last or len(words) != 2 or not _plain(words[1], names) or \
                    (words[1].literal or "").startswith("-"):
                return False
        elif head in ("incr", "set"):
            if len(words) not in (2, 3) or words[1].literal not in names:
                return False
            used.add(words[1].literal)
            if len(words) == 3:
                w = words[2]
                if not _plain(w, names):
                    return False
                if head == "incr" and w.literal is not None and parse_int(w.literal) is None:
                    return False        # (not compiled inline)
        elif head == "if":
            clauses = if_clauses(words)
            if clauses is None:
                return False
            for cond, body in clauses:
                if body.literal is None or not body.braced or \
                        not _leaf_script(body.literal, names, used, False):
                    return False
                if cond is not None and not _leaf_expr(cond, names, used):
                    return False
            continue
        else:
            return False
        for w in words[1:]:
            if w.literal is None:
                used.add(w.parts[0].name)
    return True


def _leaf_expr(word, names, used):
    """Whether a condition word is a braced expression that calls nothing:
    no [command], function call or array element, every $name one of
    `names` (recorded in `used`)."""
    src = word.literal
    if src is None or not word.braced or _NOT_LEAF.search(src):
        return False
    refs = _VAR.findall(src)
    if src.count("$") != len(refs) or any(r not in names for r in refs):
        return False
    used.update(refs)
    return True


def leaf_frame(ctx, m, declared):
    """The reusable frame for method m called through context ctx (entry
    0), or None when its body is not a leaf."""
    proc = m.proc
    names = proc.simple_names
    comp = proc.compiler
    if names is None or len(set(names)) != len(names) or \
            any(c in comp.shadowed for c in _INLINED):
        return None
    ep = comp.epoch[0]
    known = m.leaf
    if known is None or known[0] != ep or known[1] != declared:
        # judged once per method and epoch (objects made in bulk parse nothing)
        known = m.leaf = (ep, list(declared), _uses(proc.body, set(names) | set(declared)))
    used = known[2]
    if used is None:
        return None
    ns = ctx.obj.ns
    cells = tuple(new_var(None) for _ in names)
    f = LeafFrame(dict(zip(names, cells)), ns, 0, None, True, None, proc)
    f.oo = (ctx, 0)
    f.cells = cells
    f.nsvars = ns.vars
    f.shared = [(nm, MISSING) for nm in declared if nm in used and nm not in names]
    f.epoch = ep
    f.compiled = comp.epoch
    f.code = None
    f.argc = len(names) + 2
    return f
