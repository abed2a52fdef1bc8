"""Variable commands: set unset incr append lappend global variable upvar array.

Each command is `func(interp, argv)` with argv a list of values; results,
option handling and error messages follow tclsh 8.6 (cf. tclVar.c).
"""

import sys

from rqs.tcl.cmdargs import get_index, make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.hash_order import hash_order
from rqs.tcl.interp_vars import not_array
from rqs.tcl.regex import compile_regex
from rqs.tcl.state import ElemVar, Var, split_var
from rqs.tcl.strmatch import string_match
from rqs.tcl.trace import PRE_READ, array_op, raw_value, read_traces
from rqs.tcl.values import (TclDict, TclList, integer_error, join_list, make_list, parse_int,
                            to_list, to_number,
                            to_int, to_str)


def cmd_set(interp, argv):
    if len(argv) == 2:
        return interp.read_var(interp.frame, to_str(argv[1]))
    if len(argv) == 3:
        return interp.write_var(interp.frame, to_str(argv[1]), argv[2])
    raise wrong_args("set varName ?newValue?")


def cmd_unset(interp, argv):
    i = 1
    nocomplain = False
    # as Tcl: -nocomplain only first, then an optional --
    if i < len(argv) and to_str(argv[i]) == "-nocomplain":
        nocomplain = True
        i += 1
    if i < len(argv) and to_str(argv[i]) == "--":
        i += 1
    for a in argv[i:]:
        interp.unset_var_in(interp.frame, to_str(a), None, nocomplain)
    return ""


def cmd_incr(interp, argv):
    if len(argv) not in (2, 3):
        raise wrong_args("incr varName ?increment?")
    name, idx = split_var(to_str(argv[1]))
    amount = argv[2] if len(argv) == 3 else 1
    return incr_value(interp, interp.frame, name, idx, amount)


def cmd_append(interp, argv):
    if len(argv) < 2:
        raise wrong_args("append varName ?value ...?")
    name = to_str(argv[1])
    f = interp.frame
    if len(argv) == 2:
        return interp.read_var(f, name)
    n2, idx = split_var(name)
    c = interp.find_var(f, n2, False)
    if idx is None and c is not None and c.arr is not None:
        raise TclError(f'can\'t set "{name}": variable is array', "TCL WRITE VARNAME")
    if idx is not None and c is not None and c.arr is None and c.defined():
        raise TclError(f'can\'t set "{name}": variable isn\'t array', not_array(f, n2))
    if c is not None and c.traced:
        # append runs no read traces, only write traces
        old = raw_value(c, idx)
        old = "" if old is None else to_str(old)
        return interp.write_var(f, name, old + "".join(to_str(a) for a in argv[2:]))
    try:
        old = to_str(interp.read_var(f, name))
    except TclError as e:
        if not (e.message.endswith("no such variable") or
                e.message.endswith("no such element in array")):
            raise
        old = ""
    return interp.write_var(f, name, old + "".join(to_str(a) for a in argv[2:]))


def cmd_lappend(interp, argv):
    if len(argv) < 2:
        raise wrong_args("lappend varName ?value ...?")
    name = to_str(argv[1])
    if len(argv) == 2:
        f = interp.frame
        if interp.var_exists_in(f, name):
            v = interp.read_var(f, name)
            to_list(v)
            return v
        return interp.write_var(f, name, "")
    n2, idx = split_var(name)
    c = interp.find_var(interp.frame, n2, False)
    if c is not None and c.traced:
        return _lappend_traced(interp, c, name, n2, idx, argv[2:])
    lst = interp.update_list(name)
    lst.items.extend(argv[2:])
    lst.invalidate()
    return lst


def _lappend_traced(interp, c, name, n2, idx, items):
    """lappend on a traced variable: its read traces (errors ignored; none
    for a proc's local scalar, which Tcl's compiled lappend reads untraced),
    then the new list stored, so the write traces see it."""
    if not (interp.frame.is_proc and c.ns is None and idx is None):
        read_traces(interp, c, n2, idx, ignore_errors=True)
    old = raw_value(c, idx)
    new = TclList(list(to_list(old)) if old is not None else [])
    new.items.extend(items)
    return interp.write_var(interp.frame, name, new)


def _link(interp, frame, local, cell, what):
    """Make local name in frame refer to cell (upvar/global/variable)."""
    if "::" in local and what != "upvar":
        local = local.rsplit("::", 1)[-1]
    if "(" in local and local.endswith(")"):
        raise TclError(f"bad variable name \"{local}\": can't create a scalar variable "
                       f"that looks like an array element", "TCL UPVAR LOCAL_ELEMENT")
    if "::" in local:
        raise TclError(f'bad variable name "{local}": can\'t create namespace variable '
                       f'that refers to procedure variable', "TCL UPVAR INVERTED")
    d = frame.vars
    old = d.get(local)
    if old is cell:
        return
    if old is not None and frame.is_proc and old.defined() and not _is_link(old):
        raise TclError(f'variable "{local}" already exists', "TCL UPVAR EXISTS")
    _bind(frame, local, cell, old)


def _is_link(cell):
    """Whether a proc's variable cell came from upvar/global/variable (a
    link may be re-pointed, a variable of the proc may not)."""
    return cell.links > 0 or cell.__class__ is ElemVar


def _bind(frame, local, cell, old):
    """Store the link and count it (a linked variable stays when unset, as
    Tcl's referenced Var); a proc frame drops its links when the call ends."""
    frame.vars[local] = cell
    if frame.is_proc:
        frame.links = True
    cell.links += 1
    if old is not None and old.ns is not None:
        old.links -= 1


def cmd_global(interp, argv):
    f = interp.frame
    if not f.is_proc:
        return ""
    for a in argv[1:]:
        name = to_str(a)
        # looked up from the global frame (a name such as ":v" is not qualified)
        cell = interp.find_var(interp.global_frame, name, True)
        _link(interp, f, name.rsplit("::", 1)[-1], cell, "global")
    return ""


def cmd_variable(interp, argv):
    f = interp.frame
    ns = f.ns
    args = argv[1:]
    for i in range(0, len(args), 2):
        name = to_str(args[i])
        if "::" in name:
            head, tail = interp.split_qualified(name)
            tns = interp.find_namespace(head or "::", ns)
            if tns is None:
                raise TclError(f'can\'t define "{name}": parent namespace doesn\'t exist',
                               "TCL LOOKUP VARNAME")
        else:
            tns, tail = ns, name
        if "(" in tail and tail.endswith(")"):
            raise TclError(f"can't define \"{name}\": name refers to an element in an array",
                           "TCL UPVAR LOCAL_ELEMENT")
        cell = tns.vars.get(tail)
        if cell is None:
            cell = tns.vars[tail] = Var()
            cell.ns = tns
        if i + 1 < len(args):
            if cell.arr is not None:
                raise TclError(f'can\'t set "{name}": variable is array', "TCL WRITE VARNAME")
            cell.value = args[i + 1]
        if f.is_proc:
            _link(interp, f, tail, cell, "variable")
    return ""


def cmd_upvar(interp, argv):
    args = argv[1:]
    if len(args) < 2:
        raise wrong_args("upvar ?level? otherVar localVar ?otherVar localVar ...?")
    # Tcl's rule: an odd number of words starts with the level
    if len(args) % 2:
        target = _upvar_level(interp, to_str(args[0]))
        args = args[1:]
    else:
        target = interp.level_frame("1")
    f = interp.frame
    for i in range(0, len(args), 2):
        other = to_str(args[i])
        local = to_str(args[i + 1])
        n2, idx = split_var(other)
        if idx is not None:
            base = interp.find_var(target, n2, True)
            if base.value is not None:
                raise TclError(f'bad variable name "{other}": upvar won\'t create a scalar '
                               f'variable that looks like an array element',
                               "TCL UPVAR LOCAL_ELEMENT")
            if base.arr is None:
                base.arr = {}       # a link to an element makes the array (as Tcl)
            cell = ElemVar(base, idx, local)
        else:
            cell = interp.find_var(target, other, True)
        if (target is f and local == other and "::" not in other) or (
                f.is_proc and target is f and f.vars.get(local) is cell):
            raise TclError("can't upvar from variable to itself", "TCL UPVAR SELF")
        if not f.is_proc and target.is_proc and cell.ns is None and "::" not in other:
            raise TclError(f'bad variable name "{local}": can\'t create namespace variable '
                           "that refers to procedure variable", "TCL UPVAR INVERTED")
        if "(" in local and local.endswith(")"):
            raise TclError(f"bad variable name \"{local}\": can't create a scalar variable "
                           f"that looks like an array element", "TCL UPVAR LOCAL_ELEMENT")
        if "::" in local:
            # creates a namespace variable link
            head, tail = interp.split_qualified(local)
            tns = interp.find_namespace(head or "::", f.ns)
            if tns is None:
                raise TclError(f'can\'t create "{local}": parent namespace doesn\'t exist')
            tns.vars[tail] = cell
            continue
        d = f.vars
        old = d.get(local)
        if old is not None and old is not cell:
            if old.traced:
                raise TclError(f'variable "{local}" has traces: can\'t use for upvar',
                               "TCL UPVAR TRACED")
            if f.is_proc and old.defined() and not _is_link(old):
                raise TclError(f'variable "{local}" already exists', "TCL UPVAR EXISTS")
        _bind(f, local, cell, old)
    return ""


def _upvar_level(interp, spec):
    """The frame upvar's level word names, read as tclsh 8.6 does: an
    integer counts up (a negative one means the default, 1), #N is
    absolute; anything else is a bad level (at the global level, a word
    not starting with a digit is reported as the default level "1")."""
    cur = interp.frame.level
    if spec.startswith("#"):
        return interp.level_frame(spec)
    n = parse_int(spec)
    if n is not None and n >= 0:
        if n > cur:
            raise TclError(f'bad level "{spec}"', join_list(["TCL", "LOOKUP", "LEVEL", spec]))
        return interp.level_frame(str(n))
    if n is None and (cur or spec[:1].isdigit()):
        raise TclError(f'bad level "{spec}"', join_list(["TCL", "LOOKUP", "LEVEL", spec]))
    if cur == 0:
        raise TclError('bad level "1"', "TCL LOOKUP LEVEL 1")
    return interp.level_frame("1")


def _incr_int(v):
    """to_int with incr's errorCode (Tcl's incr reports TCL VALUE INTEGER)."""
    try:
        return to_int(v)
    except TclError:
        raise integer_error(v) from None


def incr_value(interp, f, name, index, amount):
    """incr on any variable: tclsh's messages, creates the variable at 0."""
    if index is None:
        c = interp.find_var(f, name, False)
        if c is not None and c.arr is not None:
            raise TclError(f'can\'t set "{name}": variable is array', "TCL WRITE VARNAME")
    else:
        # Tcl makes the array before it looks at the values
        c = interp.find_var(f, name, True)
        if c.value is None and c.arr is None:
            c.arr = {}
    # Tcl's order: the value must be a number, then the increment; then
    # both must be integers
    try:
        if c is not None and c.traced and sys._getframe(1).f_code in PRE_READ:
            old = raw_value(c, index)       # the compiled incr ran the read traces
            if old is None:
                raise TclError("no such variable")
        else:
            old = interp.read_var(f, name, index)
    except TclError as e:
        if not (e.message.endswith("no such variable") or
                e.message.endswith("no such element in array")):
            raise
        old = 0
    if old.__class__ is not int and to_number(old) is None:
        _incr_int(old)
    if amount.__class__ is not int and to_number(amount) is None:
        _increment(amount)
    old = _incr_int(old)
    amount = _increment(amount)
    return interp.write_var(f, name, old + amount, index)


def _increment(amount):
    """The increment as an integer; its error traced as tclsh's."""
    if amount.__class__ is int:
        return amount
    try:
        return _incr_int(amount)
    except TclError as e:
        e.errorinfo = e.message + "\n    (reading increment)"
        e.logged = False
        raise


def _array_cell(interp, name):
    c = interp.find_var(interp.frame, name, False)
    if c is not None and c.traced:
        array_op(interp, c, name)
    return c


def _arr_exists(interp, argv):
    if len(argv) != 3:
        raise wrong_args("array exists arrayName")
    c = _array_cell(interp, to_str(argv[2]))
    return 1 if c is not None and c.arr is not None else 0


def _not_array(name):
    return TclError(f'"{name}" isn\'t an array', "TCL LOOKUP ARRAY")


def _arr_filter(interp, keys, mode, pattern):
    if pattern is None:
        return list(keys)
    if mode == "-exact":
        return [k for k in keys if k == pattern]
    if mode == "-regexp":
        rx = compile_regex(pattern)
        return [k for k in keys if rx.search(k) is not None]
    return [k for k in keys if string_match(pattern, k)]


def _arr_get(interp, argv):
    if len(argv) not in (3, 4):
        raise wrong_args("array get arrayName ?pattern?")
    name = to_str(argv[2])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        return ""
    pat = to_str(argv[3]) if len(argv) == 4 else None
    out = []
    for k in _arr_filter(interp, hash_order(c.arr), "-glob", pat):
        out.append(k)
        out.append(c.arr[k])
    return make_list(out)


def _arr_names(interp, argv):
    if len(argv) not in (3, 4, 5):
        raise wrong_args("array names arrayName ?mode? ?pattern?")
    name = to_str(argv[2])
    mode = "-glob"
    pat = None
    if len(argv) == 5:
        mode = get_index(to_str(argv[3]), ["-exact", "-glob", "-regexp"])
        pat = to_str(argv[4])
    elif len(argv) == 4:
        pat = to_str(argv[3])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        return ""
    return make_list(_arr_filter(interp, hash_order(c.arr), mode, pat))


def _arr_set(interp, argv):
    if len(argv) != 4:
        raise wrong_args("array set arrayName list")
    name = to_str(argv[2])
    v = argv[3]
    if split_var(name)[1] is not None:
        raise TclError(f'can\'t set "{name}": variable isn\'t array',
                       join_list(["TCL", "LOOKUP", "VARNAME", name]))
    f = interp.frame
    c = interp.find_var(f, name, True)
    if c.traced:
        array_op(interp, c, name)       # before the list is read, as Tcl
    items = to_list(v) if v.__class__ is not TclDict else None
    if items is not None and len(items) % 2:
        raise TclError("list must have an even number of elements",
                       "TCL ARGUMENT FORMAT")
    if c.value is not None or type(c) is ElemVar:
        # (Tcl checks the whole array first where nothing is to be set, or where
        # a proc's local links to an element)
        if (items == [] or items is None and not v.d
                or type(c) is ElemVar and f.is_proc and f.vars.get(name) is c):
            raise TclError(f'can\'t array set "{name}": variable isn\'t array',
                           "TCL WRITE ARRAY")
        first = to_str(items[0]) if items else next(iter(v.d))
        raise TclError(f'can\'t set "{name}({first})": variable isn\'t array',
                       join_list(["TCL", "LOOKUP", "VARNAME", name]))
    if c.arr is None:
        c.arr = {}
    if items is None:
        for k, x in v.d.items():
            c.arr[k] = x
    else:
        for i in range(0, len(items), 2):
            c.arr[to_str(items[i])] = items[i + 1]
    return ""


def _arr_size(interp, argv):
    if len(argv) != 3:
        raise wrong_args("array size arrayName")
    c = _array_cell(interp, to_str(argv[2]))
    if c is None or c.arr is None:
        return 0
    return len(c.arr)


def _arr_unset(interp, argv):
    if len(argv) not in (3, 4):
        raise wrong_args("array unset arrayName ?pattern?")
    name = to_str(argv[2])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        return ""
    if len(argv) == 3:
        interp.unset_var_in(interp.frame, name, None, True)
        return ""
    pat = to_str(argv[3])
    for k in [k for k in c.arr if string_match(pat, k)]:
        if c.arr is not None and k in c.arr:     # an unset trace may have removed it
            del c.arr[k]
    return ""


def _arr_stats(interp, argv):
    if len(argv) != 3:
        raise wrong_args("array statistics arrayName")
    name = to_str(argv[2])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        raise _not_array(name)
    return hash_stats(list(c.arr))


def _string_hash(key):
    """Tcl's string hash (tclHash.c): h = h*9 + byte, in 32 bits."""
    h = 0
    for b in key.encode("utf-8", "surrogatepass"):    # (a lone surrogate: its Tcl bytes)
        h = (h * 9 + b) & 0xFFFFFFFF
    return h


def hash_stats(keys):
    """Tcl_HashStats of a Tcl hash table holding `keys` (4 buckets, four
    times more each time the entries reach three per bucket)."""
    n = len(keys)
    buckets = 4
    while n >= buckets * 3:
        buckets *= 4
    chains = [0] * buckets
    for k in keys:
        chains[_string_hash(k) & (buckets - 1)] += 1
    counts = [0] * 11
    average = 0.0
    for j in chains:
        counts[min(j, 10)] += 1
        if j:
            average += (j + 1.0) * (j / n) / 2.0
    lines = [f"{n} entries in table, {buckets} buckets"]
    lines += [f"number of buckets with {i} entries: {counts[i]}" for i in range(10)]
    lines.append(f"number of buckets with 10 or more entries: {counts[10]}")
    lines.append(f"average search distance for entry: {average:.1f}")
    return "\n".join(lines)


def _searches(interp, cell):
    """The active searches of array `cell`: {id: [keys, position]}."""
    table = interp.assoc.setdefault("tcl.array.searches", {})
    return table.setdefault(id(cell), (cell, {}))[1]


def _arr_startsearch(interp, argv):
    if len(argv) != 3:
        raise wrong_args("array startsearch arrayName")
    name = to_str(argv[2])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        raise _not_array(name)
    table = _searches(interp, c)
    # as Tcl: one more than the newest search still active on this array
    n = 1 + max((int(k.split("-", 2)[1]) for k in table), default=0)
    sid = f"s-{n}-{name}"
    table[sid] = [hash_order(c.arr), 0, list(c.arr)]
    return sid


def _search(interp, argv, what):
    if len(argv) != 4:
        raise wrong_args(f"array {what} arrayName searchId")
    name, sid = to_str(argv[2]), to_str(argv[3])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        raise _not_array(name)
    code = join_list(["TCL", "LOOKUP", "ARRAYSEARCH", sid])
    parts = sid.split("-", 2)
    if len(parts) != 3 or parts[0] != "s" or not parts[1].isdigit():
        raise TclError(f'illegal search identifier "{sid}"', code)
    if parts[2] != name:
        raise TclError(f'search identifier "{sid}" isn\'t for variable "{name}"', code)
    table = _searches(interp, c)
    st = table.get(sid)
    if st is not None and st[2] != list(c.arr):
        table.clear()           # an element was added or removed: Tcl ends every search
        st = None
    if st is None:
        raise TclError(f'couldn\'t find search "{sid}"', code)
    return c, sid, st


def _arr_nextelement(interp, argv):
    c, sid, st = _search(interp, argv, "nextelement")
    keys = st[0]
    if st[1] < len(keys):
        st[1] += 1
        return keys[st[1] - 1]
    return ""


def _arr_anymore(interp, argv):
    c, sid, st = _search(interp, argv, "anymore")
    return 1 if st[1] < len(st[0]) else 0


def _arr_donesearch(interp, argv):
    c, sid, st = _search(interp, argv, "donesearch")
    del _searches(interp, c)[sid]
    return ""


cmd_array = make_ensemble("array", {
    "anymore": _arr_anymore, "donesearch": _arr_donesearch, "exists": _arr_exists,
    "get": _arr_get, "names": _arr_names, "nextelement": _arr_nextelement, "set": _arr_set,
    "size": _arr_size, "startsearch": _arr_startsearch, "statistics": _arr_stats,
    "unset": _arr_unset})


COMMANDS = {
    "set": cmd_set, "unset": cmd_unset, "incr": cmd_incr, "append": cmd_append,
    "lappend": cmd_lappend, "global": cmd_global, "variable": cmd_variable,
    "upvar": cmd_upvar, "array": cmd_array,
}
