"""Variable traces: the cells a `trace add variable` watches (cf. tclTrace.c).

An untraced variable costs nothing: the compiled fast paths read and write
`Var.value` and `Var.arr` slots directly.  A traced variable is the same
cell with its class switched to TracedVar (same layout, no new slots), whose
`value` and `arr` are properties that call the traces; an array's dict
becomes a TracedArray whose element reads, writes and deletions do the same.
Removing the last trace switches the cell back.  Every cell's traces live in
one Traces record (RECORDS, keyed by the cell).

Tcl's rules kept here: traces of one variable run most recent first; for an
element the whole-array traces run before the element's own; a variable's
traces are off while one of them runs; read traces run before the value is
read, write traces after it is stored; an error in a read or write trace
becomes `can't read "x": ...` / `can't set "x": ...`; unset traces run after
the variable is gone (their errors are ignored) and the traces go with it.
"""

import sys

from rqs.tcl.errors import TclError
from rqs.tcl.state import ElemVar, Var, split_var
from rqs.tcl.values import join_list, make_list, to_str

_get_value = Var.value.__get__
_set_value = Var.value.__set__
_get_arr = Var.arr.__get__
_set_arr = Var.arr.__set__

OPS = ("array", "read", "write", "unset")
LEGACY_LETTERS = {"r": "read", "w": "write", "u": "unset", "a": "array"}
_VERB = {"read": "read", "write": "set", "array": "trace array"}

RECORDS = {}

# Code objects whose read of Var.value is not a Tcl read of its own: the
# compiled append/lappend (append fires no read trace; lappend's command
# fires it), registered by rqs.tcl.cmd_trace.
QUIET = set()
# Code objects that fired the read already when they call incr_value.
PRE_READ = set()
# interp.read_var, which compiled code calls when its own read found nothing
READERS = set()


class VarTrace:
    """One `trace add variable`: its operations and command prefix; legacy
    traces (`trace variable`) pass the operation as a letter."""

    __slots__ = ("ops", "command", "legacy")

    def __init__(self, ops, command, legacy=False):
        self.ops = frozenset(ops)
        self.command = command
        self.legacy = legacy

    def ops_list(self):
        return [op for op in OPS if op in self.ops]


class Traces:
    """The traces of one cell: on the whole variable and per element."""

    __slots__ = ("interp", "name", "whole", "elems", "active", "owner", "hold", "pending")

    def __init__(self, interp, name, owner):
        self.interp = interp
        self.name = name            # the name it was traced by (the fallback name1)
        self.whole = []             # VarTrace, most recent first
        self.elems = {}             # index -> [VarTrace]
        self.active = False
        self.owner = owner          # the proc frame whose local it is, else None
        self.hold = None            # a reference to the last value read (see TracedVar.value)
        self.pending = None         # the Python frame whose read ran the traces, found nothing

    def empty(self):
        return not self.whole and not any(self.elems.values())


class TracedVar(Var):
    """A Var with traces (the class of a cell while it has any)."""

    __slots__ = ()
    traced = True

    @property
    def value(self):
        rec = RECORDS.get(self)
        if rec is not None and not rec.active and _get_arr(self) is None:
            _read(rec, self, None, sys._getframe(1), _get_value)
        v = _get_value(self)
        if rec is not None:
            # a second reference: compiled lappend/dict updates then copy the
            # value and store it again, so the write traces see the change
            rec.hold = v
        return v

    @value.setter
    def value(self, v):
        _set_value(self, v)
        if v is not None:
            rec = RECORDS.get(self)
            if rec is not None and not rec.active:
                fire(rec, self, None, "write")

    @property
    def arr(self):
        return _get_arr(self)

    @arr.setter
    def arr(self, a):
        if a is not None and type(a) is dict:
            a = TracedArray(a, self)
        _set_arr(self, a)

    def defined(self):
        return _get_value(self) is not None or _get_arr(self) is not None

    def frame_ends(self, frame):
        """The proc frame holding this local returns: the variable is unset."""
        rec = RECORDS.get(self)
        if rec is None or rec.owner is not frame:
            return
        _set_value(self, None)
        _set_arr(self, None)
        fire_unset(rec, self, rec.name)


class TracedArray(dict):
    """The elements of a traced array variable."""

    __slots__ = ("cell",)

    def __init__(self, items, cell):
        super().__init__(items)
        self.cell = cell

    def _fire(self, key, op):
        rec = RECORDS.get(self.cell)
        if rec is not None and not rec.active:
            fire(rec, self.cell, key, op)

    def get(self, key, default=None):
        rec = RECORDS.get(self.cell)
        if rec is not None and not rec.active:
            _read(rec, self.cell, key, sys._getframe(1), lambda c: dict.get(self, key))
        return dict.get(self, key, default)

    def __getitem__(self, key):
        self._fire(key, "read")
        return dict.__getitem__(self, key)

    def __setitem__(self, key, value):
        dict.__setitem__(self, key, value)
        self._fire(key, "write")

    def __delitem__(self, key):
        dict.__delitem__(self, key)
        self._element_unset(key)

    def pop(self, key, *default):
        had = key in self
        r = dict.pop(self, key, *default)
        if had:
            self._element_unset(key)
        return r

    def _element_unset(self, key):
        rec = RECORDS.get(self.cell)
        if rec is None or rec.active:
            return
        fire(rec, self.cell, key, "unset")
        own = rec.elems.pop(key, None)
        if own and rec.empty():
            untrace(self.cell)


# ---------------------------------------------------------------- firing
def _read(rec, cell, index, caller, current):
    """The read traces for a read made by Python frame `caller`, unless that
    read is no Tcl read (QUIET) or is interp.read_var repeating, for the
    same compiled code, a read that already ran them and found nothing."""
    code = caller.f_code
    if code in QUIET:
        return
    if code in READERS and rec.pending is caller.f_back:
        rec.pending = None
        return
    fire(rec, cell, index, "read")
    rec.pending = caller if current(cell) is None else None


def access_name(rec, cell):
    """name1 for a trace: the name the current frame knows the cell by."""
    f = rec.interp.frame
    for k, c in f.vars.items():
        if c is cell:
            return k
    hint = getattr(rec.interp, "qualified_access", None)    # set by interp.find_var
    if hint is not None and hint[1] is cell:
        return hint[0]
    ns = cell.ns
    if ns is not None:
        for k, c in ns.vars.items():
            if c is cell:
                return ns.qualify(k)
    return rec.name


def _selected(rec, index, op):
    out = [t for t in rec.whole if op in t.ops]
    if index is not None:
        out += [t for t in rec.elems.get(index, ()) if op in t.ops]
    return out


def fire(rec, cell, index, op, name1=None):
    """Run the traces of `cell` for `op` (on element `index`, or the whole
    variable when None); raises the Tcl error a read/write trace gives."""
    traces = _selected(rec, index, op)
    if not traces:
        return
    interp = rec.interp
    if name1 is None:
        name1 = access_name(rec, cell)
    rec.active = True
    try:
        for t in traces:
            word = op[0] if t.legacy else op
            script = t.command + " " + to_str(make_list([name1, "" if index is None else index,
                                                         word]))
            try:
                interp.eval_unit(script, interp.frame)
            except TclError as e:
                if op == "unset":
                    continue
                raise _trace_error(e, name1, index, op) from None
    finally:
        rec.active = False


def _trace_error(e, name1, index, op):
    full = name1 if index is None else f"{name1}({index})"
    err = TclError(f"can't {_VERB[op]} \"{full}\": {e.message}",
                   f"TCL {'WRITE' if op == 'write' else 'READ'} VARNAME")
    err.errorinfo = e.errorinfo + f'\n    ({op} trace on "{full}")'
    err.logged = False          # the command that made the access logs itself next
    return err


def fire_unset(rec, cell, name1):
    """The variable `cell` was unset: its traces go, then its unset traces run."""
    untrace(cell)
    rec.active = True
    try:
        interp = rec.interp
        for index, traces in [(None, rec.whole)] + list(rec.elems.items()):
            for t in traces:
                if "unset" in t.ops:
                    word = "u" if t.legacy else "unset"
                    script = t.command + " " + to_str(make_list(
                        [name1, "" if index is None else index, word]))
                    try:
                        interp.eval_unit(script, interp.frame)
                    except TclError:
                        pass
    finally:
        rec.active = False


def var_unset(interp, cell, name):
    """interp.unset_var_in's hook: a traced variable was unset."""
    rec = RECORDS.get(cell)
    if rec is not None:
        fire_unset(rec, cell, name)


def namespace_deleted(interp, ns):
    """interp.delete_namespace's hook: the unset traces of its variables;
    a variable something still links to becomes a DeadVar (unset, as Tcl's)."""
    for name, cell in list(ns.vars.items()):
        if cell.ns is not ns:
            continue        # a link to another variable (upvar, namespace upvar): only the link goes
        rec = RECORDS.get(cell)
        if rec is not None:
            _set_value(cell, None)
            _set_arr(cell, None)
            fire_unset(rec, cell, ns.qualify(name))
        if type(cell) is Var:
            cell.value = None
            cell.arr = None
            cell.__class__ = DeadVar
            DEAD[cell] = interp


DEAD = {}       # DeadVar -> its interpreter (to name it in errors)


class DeadVar(Var):
    """A variable of a deleted namespace that an upvar/variable link still
    refers to: it is unset, and setting it is Tcl's error."""

    __slots__ = ()

    @property
    def value(self):
        return _get_value(self)

    @value.setter
    def value(self, v):
        if v is not None:
            raise self._dead(None)

    @property
    def arr(self):
        return _get_arr(self)

    @arr.setter
    def arr(self, a):
        if a is not None and _get_arr(self) is None:
            # (the element being set is the caller's `index`: interp.write_var)
            raise self._dead(sys._getframe(1).f_locals.get("index"))

    def defined(self):
        return _get_value(self) is not None or _get_arr(self) is not None

    def _dead(self, index):
        interp = DEAD.get(self)
        name = "?"
        if interp is not None:
            name = next((k for k, c in interp.frame.vars.items() if c is self), name)
        full = name if index is None else f"{name}({index})"
        return TclError(f'can\'t set "{full}": upvar refers to variable in deleted namespace',
                        "TCL WRITE VARNAME")


def set_result(cell, index=None):
    """What `set` returns after a traced variable's write traces ran: its
    value then, or "" if they unset it (Tcl's TclPtrSetVarIdx)."""
    v = raw_value(cell, index)
    return "" if v is None else v


def raw_value(cell, index=None):
    """A traced cell's value (element `index`) without running its traces."""
    if index is None:
        return _get_value(cell)
    a = _get_arr(cell)
    return None if a is None else dict.get(a, index)


def read_traces(interp, cell, name, index, ignore_errors=False):
    """Run the read traces of `cell` (element `index`) for a command that
    reads it itself (lappend: its errors are ignored, as Tcl's)."""
    rec = RECORDS.get(cell)
    if rec is None or rec.active:
        return
    try:
        fire(rec, cell, index, "read", name)
    except TclError:
        if not ignore_errors:
            raise


def array_op(interp, cell, name):
    """An `array` subcommand is about to work on traced `cell`."""
    rec = RECORDS.get(cell)
    if rec is not None and not rec.active:
        fire(rec, cell, None, "array", name)


# ---------------------------------------------------------------- adding
def _locate(interp, name, create):
    """(cell, index) for a trace on `name`; tclsh's errors (TclObjLookupVar's,
    naming the variable's first part) where one is added (`create`), none
    where one is looked for or removed ((None, index) then)."""
    n1, index = split_var(name)
    try:
        cell = interp.find_var(interp.frame, n1, create)
    except TclError:
        raise TclError(f'can\'t trace "{name}": parent namespace doesn\'t exist',
                       _lookup_code(n1)) from None
    if cell is None:
        return None, index
    if type(cell) is ElemVar:
        if index is not None:
            if not create:
                return None, index
            raise TclError(f'can\'t trace "{name}": variable isn\'t array', _lookup_code(n1))
        return cell.cell, cell.key
    if index is not None and _get_value(cell) is not None:
        if not create:
            return None, index
        raise TclError(f'can\'t trace "{name}": variable isn\'t array', _lookup_code(n1))
    return cell, index


def _lookup_code(n1):
    return join_list(["TCL", "LOOKUP", "VARNAME", n1])


def _owner(interp, cell):
    """The proc frame a local cell belongs to (the outermost one linking it)."""
    if cell.ns is not None:
        return None
    owner = None
    f = interp.frame
    while f is not None:
        if f.is_proc and any(c is cell for c in f.vars.values()):
            owner = f
        f = f.up
    return owner


def add_trace(interp, name, ops, command, legacy=False):
    cell, index = _locate(interp, name, True)
    QUIET.add(type(interp).write_var.__code__)    # it reads values only to check them
    READERS.add(type(interp).read_var.__code__)
    rec = RECORDS.get(cell)
    if rec is None:
        rec = Traces(interp, split_var(name)[0], _owner(interp, cell))
        if rec.owner is not None:
            rec.owner.links = True      # so the frame's end runs drop_links
        if type(cell) is Var:
            a = _get_arr(cell)
            cell.__class__ = TracedVar
            if a is not None and type(a) is dict:
                _set_arr(cell, TracedArray(a, cell))
        RECORDS[cell] = rec
    t = VarTrace(ops, command, legacy)
    if index is None:
        rec.whole.insert(0, t)
    else:
        rec.elems.setdefault(index, []).insert(0, t)


def untrace(cell):
    """Drop every trace of `cell` and make it a plain Var again."""
    RECORDS.pop(cell, None)
    if type(cell) is TracedVar:
        a = _get_arr(cell)
        if type(a) is TracedArray:
            _set_arr(cell, dict(a))
        cell.__class__ = Var


def traces_of(interp, name):
    """The VarTrace list on `name` (most recent first), [] if none."""
    cell, index = _locate(interp, name, False)
    rec = RECORDS.get(cell) if cell is not None else None
    if rec is None:
        return []
    return rec.whole if index is None else rec.elems.get(index, [])


def remove_trace(interp, name, ops, command, legacy=None):
    cell, index = _locate(interp, name, False)
    rec = RECORDS.get(cell) if cell is not None else None
    if rec is None:
        return
    lst = rec.whole if index is None else rec.elems.get(index, [])
    ops = frozenset(ops)
    for i, t in enumerate(lst):
        if t.ops == ops and t.command == command and (legacy is None or t.legacy == legacy):
            del lst[i]
            break
    if rec.empty():
        untrace(cell)
