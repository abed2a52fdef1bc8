"""What an interpreter holds: variables, namespaces, commands, call frames.

Plain data with no behaviour of the language: the interpreter
(rqs.tcl.interp) owns instances of these, and command families read and
link them (upvar, namespace, info) through the interpreter passed in.
"""

import os

from rqs.tcl.errors import TclError
from rqs.tcl.values import to_str


class Var:
    """A variable cell; frames link the same cell for upvar/global/variable.

    `value` holds a scalar, `arr` (a dict) an array; both None: undefined.
    """

    __slots__ = ("value", "arr", "ns", "links")
    traced = False              # True for rqs.tcl.trace.TracedVar (a traced cell)

    def __init__(self, value=None):
        self.value = value
        self.arr = None
        self.ns = None          # namespace that owns it (None for proc locals)
        self.links = 0          # proc frames linking it (global/upvar/variable)

    def defined(self):
        return self.value is not None or self.arr is not None


class EnvArray(dict):
    """The ::env array: setting or unsetting an element changes the process
    environment too (Tcl traces env the same way), so `exec` children see it."""

    def __setitem__(self, key, value):
        # the C environment ends a value at a NUL and refuses some names
        # (empty, with "=" or NUL): Tcl keeps such an element in the array
        s = to_str(value)
        if "\0" in s:
            value = s = s[:s.index("\0")]
        try:
            os.environ[key] = s
        except (OSError, ValueError):
            pass
        super().__setitem__(key, value)

    def __delitem__(self, key):
        os.environ.pop(key, None)
        super().__delitem__(key)

    def pop(self, key, *default):
        os.environ.pop(key, None)
        return super().pop(key, *default)


class ElemVar(Var):
    """A variable linked by upvar to one element of an array variable.

    It belongs to the array's element table (`elems`, the array's dict when
    linked): once the array is unset, a new array of the same name is
    another table, and the link is dangling, as Tcl's dead element."""

    __slots__ = ("cell", "key", "elems", "name")

    def __init__(self, cell, key, name):
        self.cell = cell
        self.key = key
        self.elems = cell.arr
        self.name = name        # the link's name, for the dangling error
        self.arr = None
        self.ns = None
        self.links = 0

    @property
    def value(self):
        a = self.cell.arr
        return None if a is not self.elems else a.get(self.key)

    @value.setter
    def value(self, v):
        a = self.cell.arr
        if a is not self.elems:
            if v is None:
                return
            raise TclError(f'can\'t set "{self.name}": upvar refers to element in deleted '
                           'array', "TCL WRITE VARNAME")
        if v is None:
            a.pop(self.key, None)
            return
        a[self.key] = v


class Namespace:
    __slots__ = ("name", "parent", "children", "commands", "vars", "exports",
                 "path", "deleted", "unknown", "ondelete")

    def __init__(self, name, parent):
        self.name = name            # fully qualified, "::" for the global one
        self.parent = parent
        self.children = {}
        self.commands = {}
        self.vars = {}
        self.exports = []
        self.path = []
        self.deleted = False
        self.ondelete = None        # called once when deleted (a TclOO object's namespace)

    def qualify(self, tail):
        return ("::" + tail) if self.name == "::" else (self.name + "::" + tail)

    def tail(self):
        return self.name.rsplit("::", 1)[-1]


class Command:
    """A command: `func(interp, argv_values)`; `proc` set for procs;
    `origin` is the command an imported one refers to."""

    __slots__ = ("name", "func", "proc", "ns", "origin", "imports", "deleted", "strargs",
                 "ondelete", "traces")

    def __init__(self, name, func, ns, proc=None):
        self.name = name
        self.func = func
        self.ns = ns
        self.proc = proc
        self.origin = None
        self.imports = []
        self.deleted = False
        self.strargs = False
        self.ondelete = None        # called once when deleted (a TclOO object's command)
        self.traces = None          # rqs.tcl.cmd_trace.CommandTraces once traced

    def fullname(self):
        return self.ns.qualify(self.name)


class Frame:
    """A call frame.  `vars` is the frame's own dict for procs, the
    namespace's dict otherwise.  `level` counts var frames (info level)."""

    __slots__ = ("vars", "ns", "level", "up", "is_proc", "argv", "proc", "lam", "links")

    def __init__(self, vars, ns, level, up, is_proc, argv=None, proc=None):
        self.vars = vars
        self.ns = ns
        self.level = level
        self.up = up
        self.is_proc = is_proc
        self.argv = argv
        self.proc = proc
        self.lam = None
        self.links = False      # set when global/upvar/variable linked a name here

    def drop_links(self):
        """At the end of a proc: a namespace variable that is still undefined
        and that nothing else refers to disappears, as in Tcl (where a link
        holds a reference to the variable)."""
        for c in self.vars.values():       # (a proc's own dict, not ns.vars)
            ns = c.ns
            if ns is None:
                if c.traced:
                    c.frame_ends(self)      # a traced local's unset traces
                continue
            c.links -= 1
            if c.links <= 0 and not c.defined() and not c.traced:     # traces keep it
                for k, v in list(ns.vars.items()):
                    if v is c:
                        del ns.vars[k]
                        break


# Proc calls make a Frame and a Var per argument on every call: built
# without the class call (which CPython 3.11 does not specialize), these
# two cost about half as much.  They set every slot __init__ sets.
_new = object.__new__


def new_var(value):
    """Var(value), faster."""
    c = _new(Var)
    c.value = value
    c.arr = None
    c.ns = None
    c.links = 0
    return c


def new_frame(vars, ns, level, up, is_proc, argv, proc):
    """Frame(vars, ns, level, up, is_proc, argv, proc), faster."""
    f = _new(Frame)
    f.vars = vars
    f.ns = ns
    f.level = level
    f.up = up
    f.is_proc = is_proc
    f.argv = argv
    f.proc = proc
    f.lam = None
    f.links = False
    return f

def split_var(name):
    """'a(b)' -> ('a', 'b'); 'a' -> ('a', None); '(b)' -> ('', 'b'), as Tcl's."""
    if name.endswith(")"):
        k = name.find("(")
        if k >= 0:
            return name[:k], name[k + 1:-1]
    return name, None
