"""Variable access for the interpreter: find, read, write, unset and test
variables as seen from a call frame, with tclsh's errors (cf. tclVar.c).

`VarAccess` is a mixin of rqs.tcl.interp.Interp: its methods are the
interpreter's own (interp.read_var etc., as docs/tcl.md lists them), kept
here so that interp.py holds the command table and evaluation.
"""

import re
import sys

from rqs.tcl.errors import TclError
from rqs.tcl.state import ElemVar, Var, split_var
from rqs.tcl.trace import set_result, var_unset
from rqs.tcl.values import TclDict, TclList, join_list, make_list, to_dict, to_list, to_str

_new = object.__new__


def _missing(c, op, name, frame=None):
    """The errorCode of reading (op READ) or unsetting (UNSET) an undefined
    variable: Tcl's TCL op VARNAME where the variable exists undefined (a
    link's target, a declared namespace variable, a proc's compiled local),
    TCL LOOKUP VARNAME name where no variable has that name."""
    if c is not None or frame is not None and _compiled_local(frame, name):
        return f"TCL {op} VARNAME"
    return join_list(["TCL", "LOOKUP", "VARNAME", name])


def _missing_array(frame, c, name):
    """...and of an element of an undefined array: without the name where the
    array is a proc's local (Tcl's compiled local), with it otherwise."""
    if c is not None and frame.is_proc and frame.vars.get(name) is c or \
            c is None and _compiled_local(frame, name):
        return "TCL LOOKUP VARNAME"
    return join_list(["TCL", "LOOKUP", "VARNAME", name])


def not_array(frame, name):
    """The errorCode of an element of a scalar: without the name for a proc's
    compiled local (TclLookupArrayElement), with it otherwise (TclObjLookupVar)."""
    if _compiled_local(frame, name):
        return "TCL LOOKUP VARNAME"
    return join_list(["TCL", "LOOKUP", "VARNAME", name])


# the names a proc body refers to literally ($name, ${name}, $name(...), the
# variable word of set/incr/append/lappend/unset): Tcl's compiler gives each a
# slot in the frame (a compiled local), which exists even while undefined
_LOCAL_REFS = re.compile(r"\$(?:\{([^}]*)\}|(\w+))"
                         r"|(?:^|[\s\[;{])(?:set|incr|append|lappend|unset)\s+(\w+)")
_LOCALS = {}


def _compiled_local(frame, name):
    p = frame.proc if frame.is_proc else None
    body = getattr(p, "body", None)
    if type(body) is not str or "::" in name:
        return False
    names = _LOCALS.get(body)
    if names is None:
        if len(_LOCALS) > 2000:
            _LOCALS.clear()
        names = _LOCALS[body] = {a or b or c for a, b, c in _LOCAL_REFS.findall(body)}
    return name in names


class VarAccess:
    """The variable methods of Interp (which provides frame, global_ns,
    find_namespace and split_qualified)."""

    def find_var(self, frame, name, create):
        """The Var cell (rqs.tcl.state) for a scalar or array name (no
        index) as seen from frame, created if `create`, else None."""
        if "::" in name:
            head, tail = self.split_qualified(name)
            if head is None:
                head = ""
            ns = self.find_namespace(head, frame.ns, create=False)
            c = None if ns is None else ns.vars.get(tail)   # ("a::" names the variable "")
            if c is None and not name.startswith("::") and frame.ns is not self.global_ns:
                # a relative qualified name is also looked up from the global namespace
                alt = self.find_namespace(head, self.global_ns, create=False)
                if alt is not None and (tail in alt.vars or ns is None):
                    ns = alt
                    c = alt.vars.get(tail)
            if ns is None:
                if not create:
                    return None
                raise TclError(f'can\'t set "{name}": parent namespace doesn\'t exist',
                               to_str(make_list(["TCL", "LOOKUP", "VARNAME", name])))
            if c is None and create:
                c = ns.vars[tail] = Var()
                c.ns = ns
            self.qualified_access = (name, c)   # trace hook: the name1 traces report
            return c
        d = frame.vars
        c = d.get(name)
        if c is not None:
            return c
        if not frame.is_proc and frame.ns is not self.global_ns:
            g = self.global_ns.vars.get(name)
            if g is not None:
                return g
        if create:
            c = d[name] = Var()
            if not frame.is_proc:
                c.ns = frame.ns
        return c

    def read_var(self, frame, name, index=None):
        """Value of variable name (or element name(index)); tclsh's errors."""
        if index is None:
            c = frame.vars.get(name)
            if c is not None:
                v = c.value
                if v is not None:
                    return v
            else:
                c = self.find_var(frame, name, False)
            if c is None or not c.defined():
                n2, i2 = split_var(name)
                if i2 is not None:
                    return self.read_var(frame, n2, i2)
                raise TclError(f'can\'t read "{name}": no such variable',
                               _missing(c, "READ", name, frame))
            if c.arr is not None:
                raise TclError(f'can\'t read "{name}": variable is array',
                               "TCL READ VARNAME")
            return c.value
        c = self.find_var(frame, name, False)
        if c is None or not c.defined():
            raise TclError(f'can\'t read "{name}({index})": no such variable',
                           _missing_array(frame, c, name))
        arr = c.arr
        if arr is None:
            raise TclError(f'can\'t read "{name}({index})": variable isn\'t array',
                           not_array(frame, name))
        v = arr.get(index)
        if v is None:
            raise TclError(f'can\'t read "{name}({index})": no such element in array',
                           "TCL READ VARNAME")
        return v

    def write_var(self, frame, name, value, index=None):
        """Set variable name (or element name(index)) in frame; tclsh's errors."""
        if index is None:
            c = frame.vars.get(name)
            if c is not None and c.arr is None:
                if c.traced:
                    c.value = value
                    return set_result(c)        # after its write traces, as Tcl's
                c.value = value
                return value
            if c is None and frame.is_proc and name[-1:] != ")" and "::" not in name:
                # a new plain proc local (foreach's or lassign's first write):
                # the cell find_var makes, without the general lookup
                c = frame.vars[name] = _new(Var)
                c.value = value
                c.arr = c.ns = None
                c.links = 0
                return value
            n2, i2 = split_var(name)
            if i2 is not None:
                return self.write_var(frame, n2, value, i2)
            c = self.find_var(frame, name, True)
            if c.arr is not None:
                raise TclError(f'can\'t set "{name}": variable is array',
                               "TCL WRITE VARNAME")
            if c.traced:
                c.value = value
                return set_result(c)
            c.value = value
            return value
        c = self.find_var(frame, name, True)
        if c.value is not None or c.__class__ is ElemVar:   # (a link to an element)
            raise TclError(f'can\'t set "{name}({index})": variable isn\'t array',
                           not_array(frame, name))
        if c.arr is None:
            c.arr = {}
        if c.traced:
            c.arr[index] = value
            return set_result(c, index)
        c.arr[index] = value
        return value

    def unset_var_in(self, frame, name, index=None, nocomplain=False):
        """unset name (or name(index)) in frame; tclsh's errors unless nocomplain."""
        if index is None:
            c = frame.vars.get(name)
            if c is not None and frame.is_proc and c.ns is None and not c.links and \
                    not c.traced and c.defined() and not name.endswith(")"):
                # a proc's own plain local: what the general path below does
                c.value = None
                c.arr = None
                del frame.vars[name]
                return
            n2, i2 = split_var(name)
            if i2 is not None:
                return self.unset_var_in(frame, n2, i2, nocomplain)
        c = self.find_var(frame, name, False)
        if c is None or not c.defined():
            if nocomplain:
                return
            full = name if index is None else f"{name}({index})"
            raise TclError(f'can\'t unset "{full}": no such variable',
                           _missing(c, "UNSET", name, frame) if index is None
                           else _missing_array(frame, c, name))
        if index is None:
            c.value = None
            c.arr = None
            d = frame.vars
            if frame.is_proc and c.ns is None:
                if d.get(name) is c and not c.links:
                    del d[name]     # (an upvar link stays too: setting it sets the target)
            elif c.ns is not None and not c.links:
                # a namespace variable goes, by its tail, unless a link refers
                # to it (Tcl keeps a referenced Var: setting it again sets
                # the one the links see); one a proc links goes when the
                # proc returns (drop_links)
                key = name.rsplit("::", 1)[-1]
                if c.ns.vars.get(key) is c:
                    del c.ns.vars[key]
            if c.traced:
                var_unset(self, c, name)        # its unset traces (rqs.tcl.trace)
            return
        if c.arr is None:
            if nocomplain:
                return
            raise TclError(f'can\'t unset "{name}({index})": variable isn\'t array',
                           not_array(frame, name))
        if index not in c.arr:
            if nocomplain:
                return
            raise TclError(f'can\'t unset "{name}({index})": no such element in array',
                           join_list(["TCL", "LOOKUP", "ELEMENT", index]))
        del c.arr[index]

    def var_exists_in(self, frame, name):
        """info exists name (a scalar, an array or an element name(index))."""
        c = frame.vars.get(name)
        if c is not None and c.value is not None and not name.endswith(")"):
            return True                 # a set scalar of the frame's own
        n2, i2 = split_var(name)
        c = self.find_var(frame, n2, False)
        if c is None or not c.defined():
            return False
        if i2 is None:
            return True
        return c.arr is not None and i2 in c.arr

    # -- public API --
    def get_var(self, name):
        """The string value of variable `name` at the current level."""
        return to_str(self.read_var(self.frame, name))

    def get_value(self, name):
        """The value of variable `name` at the current level."""
        return self.read_var(self.frame, name)

    def set_var(self, name, value):
        """Set variable `name` at the current level; returns the string."""
        return to_str(self.write_var(self.frame, name, value))

    def set_value(self, name, value):
        """Set variable `name` at the current level; returns the value."""
        return self.write_var(self.frame, name, value)

    def unset_var(self, name):
        """unset `name` at the current level."""
        self.unset_var_in(self.frame, name)

    def var_exists(self, name):
        """info exists `name` at the current level."""
        return self.var_exists_in(self.frame, name)

    def update_list(self, name):
        """The TclList held by variable `name`, unshared, for in-place change
        (creates an empty list if the variable does not exist)."""
        c = self.frame.vars.get(name)
        if c is not None:
            v = c.value
            # referenced by the cell, v and getrefcount's argument only
            if v.__class__ is TclList and sys.getrefcount(v) <= 3:
                return v
        return self._update(name, TclList, lambda v: TclList(list(to_list(v))))

    def update_dict(self, name):
        """The TclDict held by variable `name`, unshared, for in-place change."""
        c = self.frame.vars.get(name)
        if c is not None:
            v = c.value
            if v.__class__ is TclDict and sys.getrefcount(v) <= 3:
                return v
        return self._update(name, TclDict, lambda v: TclDict(dict(to_dict(v))))

    def _update(self, name, cls, convert):
        n2, idx = split_var(name)
        frame = self.frame
        c = self.find_var(frame, n2, True)
        if idx is None:
            if c.arr is not None:
                raise TclError(f'can\'t set "{name}": variable is array', "TCL WRITE VARNAME")
            v = c.value
            if v is None:
                v = c.value = cls([] if cls is TclList else {})
                return v
            if type(v) is cls and sys.getrefcount(v) <= 3:
                return v
            nv = convert(v)
            c.value = nv
            return nv
        if c.value is not None:
            raise TclError(f'can\'t set "{name}": variable isn\'t array', not_array(frame, n2))
        if c.arr is None:
            c.arr = {}
        v = c.arr.get(idx)
        if v is None:
            v = c.arr[idx] = cls([] if cls is TclList else {})
            return v
        if type(v) is cls and sys.getrefcount(v) <= 3:
            return v
        nv = convert(v)
        c.arr[idx] = nv
        return nv

    def level_frame(self, spec):
        """The frame a level spec (N or #N) names, for uplevel/upvar."""
        s = spec if spec.__class__ is str else to_str(spec)
        cur = self.frame
        if s == "1" and cur.level:
            target = cur.level - 1          # the commonest: the caller's level
        else:
            target = _level_target(s, cur.level)
        f = cur
        while f.level > target:
            f = f.up
        return f


def _level_target(s, level):
    """The absolute level that spec s names from `level`; tclsh's error."""
    try:
        if s.startswith("#"):
            target = int(s[1:])
            if target < 0 or not s[1:].isdigit():
                raise ValueError
        else:
            if not s.lstrip("-").isdigit():
                raise ValueError
            n = int(s)
            if n < 0:
                raise ValueError
            target = level - n
    except ValueError:
        raise TclError(f'bad level "{s}"', join_list(["TCL", "LOOKUP", "LEVEL", s]))
    if target < 0 or target > level:
        raise TclError(f'bad level "{s}"', join_list(["TCL", "LOOKUP", "LEVEL", s]))
    return target
