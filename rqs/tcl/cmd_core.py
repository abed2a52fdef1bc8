"""Core Tcl commands: variables, control flow, procs, errors, evaluation.

Each command is `func(interp, argv)` with argv a list of values; results,
option handling and error messages follow tclsh 8.6 (see the Tcl manual
pages of the same names).  Loops and procs exchange break/continue/return
with compiled code as the signals of rqs.tcl.compile.
"""

import os

from rqs.tcl import compile as C
from rqs.tcl.compile import BREAK, CONTINUE, RETURN, Sig
from rqs.tcl.errors import TclControl, TclError, TclExit
from rqs.tcl.interp import Frame, Var, _split_var
from rqs.tcl.values import (TclDict, TclList, make_list, parse_int, to_dict, to_int,
                            to_list, to_str, join_list, backslash_seq)


def wrong_args(usage):
    return TclError(f'wrong # args: should be "{usage}"', "TCL WRONGARGS")


def string_match(pattern, s, nocase=False):
    """Tcl's glob matching (string match): * ? [a-z] and backslash escapes."""
    try:
        from rqs.tcl.cmd_string import string_match as sm
        return sm(pattern, s, nocase)
    except ImportError:
        pass
    if nocase:
        pattern, s = pattern.lower(), s.lower()
    return _glob(pattern, 0, s, 0)


def _glob(p, i, s, j):
    np, ns = len(p), len(s)
    while i < np:
        c = p[i]
        if c == "*":
            while i < np and p[i] == "*":
                i += 1
            if i == np:
                return True
            for k in range(j, ns + 1):
                if _glob(p, i, s, k):
                    return True
            return False
        if j >= ns:
            return False
        if c == "?":
            i += 1
            j += 1
            continue
        if c == "[":
            i += 1
            ok = False
            while i < np and p[i] != "]":
                lo = p[i]
                if i + 2 < np and p[i + 1] == "-" and p[i + 2] != "]":
                    hi = p[i + 2]
                    if min(lo, hi) <= s[j] <= max(lo, hi):
                        ok = True
                    i += 3
                else:
                    if lo == s[j]:
                        ok = True
                    i += 1
            i += 1
            if not ok:
                return False
            j += 1
            continue
        if c == "\\" and i + 1 < np:
            i += 1
            c = p[i]
        if c != s[j]:
            return False
        i += 1
        j += 1
    return j == ns


# ====================================================================== variables

def cmd_set(interp, argv):
    if len(argv) == 2:
        return interp.read_var(interp.frame, to_str(argv[1]))
    if len(argv) == 3:
        return interp.write_var(interp.frame, to_str(argv[1]), argv[2])
    raise wrong_args("set varName ?newValue?")


def cmd_unset(interp, argv):
    i = 1
    nocomplain = False
    while i < len(argv):
        a = to_str(argv[i])
        if a == "-nocomplain":
            nocomplain = True
            i += 1
        elif a == "--":
            i += 1
            break
        else:
            break
    for a in argv[i:]:
        interp.unset_var_in(interp.frame, to_str(a), None, nocomplain)
    return ""


def cmd_incr(interp, argv):
    from rqs.tcl.cmd_inline import incr_value
    if len(argv) not in (2, 3):
        raise wrong_args("incr varName ?increment?")
    name, idx = _split_var(to_str(argv[1]))
    amount = argv[2] if len(argv) == 3 else 1
    return incr_value(interp, interp.frame, name, idx, amount)


def cmd_append(interp, argv):
    if len(argv) < 2:
        raise wrong_args("append varName ?value ...?")
    name = to_str(argv[1])
    f = interp.frame
    if len(argv) == 2:
        return interp.read_var(f, name)
    n2, idx = _split_var(name)
    c = interp._resolve(f, n2, False)
    if idx is None and c is not None and c.arr is not None:
        raise TclError(f'can\'t set "{name}": variable is array', "TCL WRITE VARNAME")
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
    lst = interp.update_list(name)
    lst.items.extend(argv[2:])
    lst.invalidate()
    return lst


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
    if old is not None and frame.is_proc and old.defined():
        raise TclError(f'variable "{local}" already exists', "TCL UPVAR EXISTS")
    d[local] = cell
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
        target = name if name.startswith("::") else "::" + name
        cell = interp._resolve(interp.global_frame, target, True)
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
                           "TCL UPVAR ARRAY_ELEMENT")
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


def _is_level(s):
    return (s.startswith("#") and s[1:].isdigit()) or s.isdigit() or \
        (s.startswith("-") and s[1:].isdigit())


def cmd_upvar(interp, argv):
    args = argv[1:]
    if len(args) < 2:
        raise wrong_args("upvar ?level? otherVar localVar ?otherVar localVar ...?")
    s = to_str(args[0])
    if s.isdigit() or s.startswith("#"):
        target = interp.level_frame(s)
        args = args[1:]
    else:
        target = interp.level_frame("1")
    if not args or len(args) % 2:
        raise wrong_args("upvar ?level? otherVar localVar ?otherVar localVar ...?")
    f = interp.frame
    for i in range(0, len(args), 2):
        other = to_str(args[i])
        local = to_str(args[i + 1])
        n2, idx = _split_var(other)
        if idx is not None:
            base = interp._resolve(target, n2, True)
            if base.value is not None:
                raise TclError(f'bad variable name "{other}": upvar won\'t create a scalar '
                               f'variable that looks like an array element',
                               "TCL UPVAR LOCAL_ELEMENT")
            from rqs.tcl.interp import ElemVar
            cell = ElemVar(base, idx)
        else:
            cell = interp._resolve(target, other, True)
        if target is f and local == other and "::" not in other:
            raise TclError("can't upvar from variable to itself", "TCL UPVAR SELF")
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
            if f.is_proc and old.defined():
                raise TclError(f'variable "{local}" already exists', "TCL UPVAR EXISTS")
        d[local] = cell
        if f.is_proc:
            f.links = True
            cell.links += 1
            if old is not None and old.ns is not None:
                old.links -= 1
    return ""


def cmd_uplevel(interp, argv):
    if len(argv) < 2:
        raise wrong_args("uplevel ?level? command ?arg ...?")
    args = argv[1:]
    s = to_str(args[0])
    if len(args) > 1 and _is_level(s):
        target = interp.level_frame(s)
        args = args[1:]
    elif len(args) > 1 and s.startswith("#"):
        target = interp.level_frame(s)
        args = args[1:]
    else:
        target = interp.level_frame("1") if interp.frame.level >= 1 else None
        if target is None:
            raise TclError('bad level "1"', "TCL LOOKUP LEVEL 1")
    script = to_str(args[0]) if len(args) == 1 else _concat(args)
    return interp.eval_in(script, target, '"uplevel" body')


def _concat(args):
    parts = []
    for a in args:
        s = to_str(a).strip(" \t\n\v\f\r")
        if s:
            parts.append(s)
    return " ".join(parts)


# ====================================================================== array

def _array_cell(interp, name):
    return interp._resolve(interp.frame, name, False)


def cmd_array(interp, argv):
    if len(argv) < 2:
        raise wrong_args("array subcommand ?arg ...?")
    sub = to_str(argv[1])
    subs = ["anymore", "donesearch", "exists", "get", "names", "nextelement", "set",
            "size", "startsearch", "statistics", "unset"]
    full = _prefix(sub, subs, "subcommand")
    fn = _ARRAY.get(full)
    if fn is None:
        raise TclError(f'array {full} is not supported by rqs', "RQS UNSUPPORTED")
    return fn(interp, argv)


def _prefix(word, choices, what, exact_only=()):
    if word in choices:
        return word
    hits = [c for c in choices if c.startswith(word)] if word else []
    if len(hits) == 1 and word not in exact_only:
        return hits[0]
    kind = "ambiguous" if len(hits) > 1 else "bad"
    lst = ", ".join(choices[:-1]) + ", or " + choices[-1] if len(choices) > 1 else choices[0]
    if kind == "ambiguous" and what != "subcommand":
        raise TclError(f'ambiguous {what} "{word}": must be {lst}', "TCL LOOKUP INDEX")
    if what == "subcommand":
        raise TclError(f'unknown or ambiguous subcommand "{word}": must be {lst}',
                       "TCL LOOKUP SUBCOMMAND")
    raise TclError(f'bad {what} "{word}": must be {lst}', "TCL LOOKUP INDEX")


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
        rx = _regex(interp, pattern)
        return [k for k in keys if rx(k)]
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
    for k in _arr_filter(interp, c.arr.keys(), "-glob", pat):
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
        mode = to_str(argv[3])
        if mode not in ("-exact", "-glob", "-regexp"):
            raise TclError(f'bad option "{mode}": must be -exact, -glob, or -regexp',
                           "TCL LOOKUP INDEX option")
        pat = to_str(argv[4])
    elif len(argv) == 4:
        pat = to_str(argv[3])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        return ""
    return make_list(_arr_filter(interp, c.arr.keys(), mode, pat))


def _arr_set(interp, argv):
    if len(argv) != 4:
        raise wrong_args("array set arrayName list")
    name = to_str(argv[2])
    v = argv[3]
    items = to_list(v) if v.__class__ is not TclDict else None
    if items is not None and len(items) % 2:
        raise TclError("list must have an even number of elements",
                       "TCL ARGUMENT FORMAT")
    f = interp.frame
    c = interp._resolve(f, name, True)
    if c.value is not None:
        first = to_str(items[0]) if items else (next(iter(v.d)) if items is None and v.d else "")
        if items is None and not v.d or items == []:
            return ""
        raise TclError(f'can\'t set "{name}({first})": variable isn\'t array',
                       "TCL LOOKUP VARNAME")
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
        del c.arr[k]
    return ""


def _arr_stats(interp, argv):
    if len(argv) != 3:
        raise wrong_args("array statistics arrayName")
    name = to_str(argv[2])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        raise _not_array(name)
    return f"{len(c.arr)} entries in table"


def _searches(interp):
    return interp.assoc.setdefault("tcl.array.searches", {})


def _arr_startsearch(interp, argv):
    if len(argv) != 3:
        raise wrong_args("array startsearch arrayName")
    name = to_str(argv[2])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        raise _not_array(name)
    table = _searches(interp)
    n = 1 + sum(1 for k in table if k.endswith("-" + name))
    sid = f"s-{n}-{name}"
    while sid in table:
        n += 1
        sid = f"s-{n}-{name}"
    table[sid] = [name, list(c.arr.keys()), 0]
    return sid


def _search(interp, argv, what):
    if len(argv) != 4:
        raise wrong_args(f"array {what} arrayName searchId")
    name, sid = to_str(argv[2]), to_str(argv[3])
    c = _array_cell(interp, name)
    if c is None or c.arr is None:
        raise _not_array(name)
    st = _searches(interp).get(sid)
    if st is None or st[0] != name:
        raise TclError(f'couldn\'t find search "{sid}"', "TCL LOOKUP ARRAYSEARCH " + sid)
    return c, sid, st


def _arr_nextelement(interp, argv):
    c, sid, st = _search(interp, argv, "nextelement")
    keys = st[1]
    while st[2] < len(keys):
        k = keys[st[2]]
        st[2] += 1
        if k in c.arr:
            return k
    return ""


def _arr_anymore(interp, argv):
    c, sid, st = _search(interp, argv, "anymore")
    keys = st[1]
    return 1 if any(k in c.arr for k in keys[st[2]:]) else 0


def _arr_donesearch(interp, argv):
    c, sid, st = _search(interp, argv, "donesearch")
    del _searches(interp)[sid]
    return ""


_ARRAY = {"startsearch": _arr_startsearch, "nextelement": _arr_nextelement,
          "anymore": _arr_anymore, "donesearch": _arr_donesearch,
          "exists": _arr_exists, "get": _arr_get, "names": _arr_names, "set": _arr_set,
          "size": _arr_size, "unset": _arr_unset, "statistics": _arr_stats}


def _compile_re(pattern, nocase=False):
    """A compiled Tcl ARE (rqs.tcl.regex) with .search(s) -> match or None;
    matches have .group(g), .span(g) and .ngroups."""
    from rqs.tcl import regex as R
    return R.compile_regex(pattern, nocase=nocase)


def _regex(interp, pattern, nocase=False):
    """A match predicate for an ARE pattern."""
    rx = _compile_re(pattern, nocase)
    return lambda s: rx.search(s) is not None


# ====================================================================== control

def cmd_if(interp, argv):
    """if: conditions are tested in order up to the first true one; the rest
    of the command is still checked for syntax before the body runs."""
    n = len(argv)
    i = 1
    chosen = None
    while True:
        if i >= n:
            raise TclError(f'wrong # args: no expression after "{to_str(argv[i - 1])}" argument',
                           "TCL WRONGARGS")
        cond = argv[i]
        i += 1
        if i < n and to_str(argv[i]) == "then":
            i += 1
        if i >= n:
            raise TclError(f'wrong # args: no script following "{to_str(argv[i - 1])}" argument',
                           "TCL WRONGARGS")
        body = argv[i]
        i += 1
        if chosen is None and _truth(interp, cond):
            chosen = (body, None)
        if i >= n:
            break
        kw = to_str(argv[i])
        if kw == "elseif":
            i += 1
            continue
        if kw == "else":
            i += 1
            if i >= n:
                raise TclError('wrong # args: no script following "else" argument',
                               "TCL WRONGARGS")
        if i != n - 1:
            raise TclError("wrong # args: extra words after \"else\" clause in \"if\" command",
                           "TCL WRONGARGS")
        if chosen is None:
            chosen = (argv[i], None)
        break
    if chosen is None:
        return ""
    return interp.eval_in(to_str(chosen[0]), interp.frame, chosen[1])


def _truth(interp, cond):
    try:
        return interp.compiler.cond(to_str(cond))(interp.frame)
    except TclError as e:
        e.logged = False        # the expression was its own evaluation unit
        raise


class _Script:
    """A script a runtime loop runs many times: compiled once, recompiled
    only when the interpreter's epoch changes (a command was redefined)."""

    __slots__ = ("interp", "src", "context", "run", "epoch")

    def __init__(self, interp, src, context):
        self.interp = interp
        self.src = src
        self.context = context
        self.epoch = -1
        self.run = None

    def __call__(self, f):
        comp = self.interp.compiler
        if self.epoch != comp.epoch[0]:
            self.run = comp.unit(self.src)
            self.epoch = comp.epoch[0]
        try:
            return self.run(f)
        except TclError as e:
            if self.context is not None:
                e.errorinfo += f"\n    ({self.context} line {e.line})"
            e.logged = False
            raise
        except TclControl as e:
            return self.interp._control_to_signal(e)


class _Cond:
    """A loop condition evaluated many times (compiled once)."""

    __slots__ = ("interp", "src", "fn", "epoch")

    def __init__(self, interp, src):
        self.interp = interp
        self.src = src
        self.epoch = -1
        self.fn = None

    def __call__(self, f):
        comp = self.interp.compiler
        if self.epoch != comp.epoch[0]:
            self.fn = comp.cond(self.src)
            self.epoch = comp.epoch[0]
        try:
            return self.fn(f)
        except TclError as e:
            e.logged = False
            raise


def cmd_while(interp, argv):
    if len(argv) != 3:
        raise wrong_args("while test command")
    cond = _Cond(interp, to_str(argv[1]))
    body = _Script(interp, to_str(argv[2]), '"while" body')
    f = interp.frame
    while cond(f):
        r = body(f)
        if r.__class__ is Sig:
            if r is BREAK:
                break
            if r is RETURN:
                return r
        r = None
    return ""


def cmd_for(interp, argv):
    if len(argv) != 5:
        raise wrong_args("for start test next command")
    start, cond, nxt, body = (to_str(a) for a in argv[1:])
    f = interp.frame
    r = interp.eval_in(start, f, '"for" initial command')
    if r.__class__ is Sig:
        return r
    cond = _Cond(interp, cond)
    body = _Script(interp, body, '"for" body')
    nxt = _Script(interp, nxt, '"for" loop-end command')
    while cond(f):
        r = body(f)
        if r.__class__ is Sig:
            if r is BREAK:
                break
            if r is RETURN:
                return r
        r = None
        r = nxt(f)
        if r.__class__ is Sig:
            if r is BREAK:
                break
            if r is RETURN:
                return r
        r = None
    return ""


def _foreach_setup(interp, argv, usage):
    if len(argv) < 4 or len(argv) % 2 != 0:
        raise wrong_args(usage)
    varlists = []
    lists = []
    for k in range(1, len(argv) - 1, 2):
        names = [to_str(x) for x in to_list(argv[k])]
        if not names:
            raise TclError(f"{to_str(argv[0])} varlist is empty", "TCL OPERATION FOREACH NEEDVARS")
        varlists.append(names)
        lists.append(to_list(argv[k + 1]))
    rounds = 0
    for names, items in zip(varlists, lists):
        rounds = max(rounds, (len(items) + len(names) - 1) // len(names))
    return varlists, lists, rounds


def _assign_round(interp, varlists, lists, r_i):
    f = interp.frame
    for names, items in zip(varlists, lists):
        for j, nm in enumerate(names):
            idx = r_i * len(names) + j
            try:
                interp.write_var(f, nm, items[idx] if idx < len(items) else "")
            except TclError:
                raise TclError(f'couldn\'t set loop variable: "{nm}"', "TCL WRITE VARNAME")


def cmd_foreach(interp, argv):
    varlists, lists, rounds = _foreach_setup(
        interp, argv, "foreach varList list ?varList list ...? command")
    body = _Script(interp, to_str(argv[-1]), '"foreach" body')
    f = interp.frame
    for r_i in range(rounds):
        _assign_round(interp, varlists, lists, r_i)
        r = body(f)
        if r.__class__ is Sig:
            if r is BREAK:
                break
            if r is RETURN:
                return r
    return ""


def cmd_lmap(interp, argv):
    varlists, lists, rounds = _foreach_setup(
        interp, argv, "lmap varList list ?varList list ...? command")
    body = _Script(interp, to_str(argv[-1]), '"lmap" body')
    f = interp.frame
    out = []
    for r_i in range(rounds):
        _assign_round(interp, varlists, lists, r_i)
        r = body(f)
        if r.__class__ is Sig:
            if r is BREAK:
                break
            if r is RETURN:
                return r
            continue
        out.append(r)
    return make_list(out)


def cmd_break(interp, argv):
    if len(argv) != 1:
        raise wrong_args("break")
    return BREAK


def cmd_continue(interp, argv):
    if len(argv) != 1:
        raise wrong_args("continue")
    return CONTINUE


_SWITCH_OPTS = ["-exact", "-glob", "-indexvar", "-matchvar", "-nocase", "-regexp", "--"]


def cmd_switch(interp, argv):
    i = 1
    mode = "-exact"
    nocase = False
    matchvar = indexvar = None
    n = len(argv)
    # the last two words are never options (switch -- x is string "--", patterns "x")
    while i < n - 2:
        a = to_str(argv[i])
        if not a.startswith("-"):
            break
        if a == "--":
            i += 1
            break
        if a in ("-exact", "-glob", "-regexp"):
            mode = a
        elif a == "-nocase":
            nocase = True
        elif a == "-matchvar":
            i += 1
            if i >= n:
                raise TclError('missing variable name argument to -matchvar option',
                               "TCL OPERATION SWITCH NOVAR")
            matchvar = to_str(argv[i])
        elif a == "-indexvar":
            i += 1
            if i >= n:
                raise TclError('missing variable name argument to -indexvar option',
                               "TCL OPERATION SWITCH NOVAR")
            indexvar = to_str(argv[i])
        else:
            raise TclError(f'bad option "{a}": must be -exact, -glob, -indexvar, -matchvar, '
                           f'-nocase, -regexp, or --', "TCL LOOKUP INDEX option " + a)
        i += 1
    if (matchvar or indexvar) and mode != "-regexp":
        opt = "-matchvar" if matchvar else "-indexvar"
        raise TclError(f"{opt} option requires -regexp option", "TCL OPERATION SWITCH MODERX")
    if n - i < 2:
        raise wrong_args("switch ?-option ...? string ?pattern body ...? ?default body?")
    string = to_str(argv[i])
    i += 1
    if n - i == 1:
        pairs = list(to_list(argv[i]))
        if len(pairs) == 0:
            raise wrong_args("switch ?-option ...? string {?pattern body ...? ?default body?}")
    else:
        pairs = list(argv[i:])
    if len(pairs) % 2:
        raise TclError("extra switch pattern with no body", "TCL OPERATION SWITCH BADARM")
    if to_str(pairs[-1]) == "-":
        raise TclError(f'no body specified for pattern "{to_str(pairs[-2])}"',
                       "TCL OPERATION SWITCH FALLTHROUGH")
    cmp_s = string.lower() if nocase else string
    for k in range(0, len(pairs), 2):
        pat = to_str(pairs[k])
        hit = False
        if k == len(pairs) - 2 and pat == "default":
            hit = True
        elif mode == "-exact":
            hit = (pat.lower() if nocase else pat) == cmp_s
        elif mode == "-glob":
            hit = string_match(pat, string, nocase)
        else:
            m = _regex_match(interp, pat, string, nocase)
            if m is not None:
                hit = True
                ng = getattr(m, "ngroups", None)
                if ng is None:
                    ng = m.re.groups
                if matchvar:
                    interp.write_var(interp.frame, matchvar,
                                     make_list([m.group(g) or "" for g in range(ng + 1)]))
                if indexvar:
                    spans = [m.span(g) for g in range(ng + 1)]
                    interp.write_var(interp.frame, indexvar, make_list(
                        [make_list([a, b - 1 if a >= 0 else -1]) for a, b in spans]))
        if hit:
            j = k + 1
            while j < len(pairs) and to_str(pairs[j]) == "-":
                j += 2
            if j >= len(pairs):
                raise TclError(f'no body specified for pattern "{to_str(pairs[j - 1])}"',
                               "TCL OPERATION SWITCH FALLTHROUGH")
            return interp.eval_in(to_str(pairs[j]), interp.frame,
                                  f'"{_trunc(to_str(pairs[k]), 50)}" arm')
    if matchvar:
        interp.write_var(interp.frame, matchvar, "")
    if indexvar:
        interp.write_var(interp.frame, indexvar, "")
    return ""


def _trunc(s, n):
    return s if len(s) <= n else s[:n] + "..."


def _regex_match(interp, pat, s, nocase):
    return _compile_re(pat, nocase).search(s)


# ====================================================================== errors

def _options_dict(d):
    return TclDict(dict(d))


def error_options(interp, e):
    opts = {"-code": 1, "-level": 0}
    opts["-errorcode"] = e.errorcode
    opts["-errorinfo"] = e.errorinfo if e.errorinfo is not None else e.message
    opts["-errorline"] = e.line
    return opts


def catch_result(interp, f, r, rvar, ovar):
    """Store catch's result/options for r (value, signal or TclError); return the code."""
    if isinstance(r, TclError):
        interp.record_error(r)
        code = 1
        value = r.message
        opts = error_options(interp, r)
    elif r.__class__ is Sig:
        if r is BREAK:
            code, value, opts = 3, "", {"-code": 3, "-level": 0}
        elif r is CONTINUE:
            code, value, opts = 4, "", {"-code": 4, "-level": 0}
        else:
            value, rcode, level, ropts = interp.ret
            code = 2
            opts = {"-code": rcode, "-level": level}
            if ropts:
                for k, v in ropts.items():
                    if k not in ("-code", "-level"):
                        opts[k] = v
            if rcode == 1 and "-errorcode" not in opts:
                opts["-errorcode"] = "NONE"
            if level == 0:
                code = rcode
    else:
        code, value, opts = 0, r, {"-code": 0, "-level": 0}
    if rvar is not None:
        try:
            interp.write_var(f, rvar, value)
        except TclError:
            raise TclError("couldn't save command result in variable", "TCL OPERATION CATCH")
    if ovar is not None:
        try:
            interp.write_var(f, ovar, _options_dict(opts))
        except TclError:
            raise TclError("couldn't save return options in variable", "TCL OPERATION CATCH")
    return code


def cmd_catch(interp, argv):
    if len(argv) < 2 or len(argv) > 4:
        raise wrong_args("catch script ?resultVarName? ?optionVarName?")
    rvar = to_str(argv[2]) if len(argv) > 2 else None
    ovar = to_str(argv[3]) if len(argv) > 3 else None
    f = interp.frame
    try:
        r = interp._eval_unit(to_str(argv[1]), f)
    except TclError as e:
        return catch_result(interp, f, e, rvar, ovar)
    except TclControl as e:
        return catch_result(interp, f, interp._control_to_signal(e), rvar, ovar)
    return catch_result(interp, f, r, rvar, ovar)


def cmd_error(interp, argv):
    if len(argv) < 2 or len(argv) > 4:
        raise wrong_args("error message ?errorInfo? ?errorCode?")
    e = TclError(to_str(argv[1]), to_str(argv[3]) if len(argv) > 3 else "NONE")
    if len(argv) > 2 and to_str(argv[2]) != "":
        e.errorinfo = to_str(argv[2])
        e.logged = True
    raise e


def cmd_throw(interp, argv):
    if len(argv) != 3:
        raise wrong_args("throw type message")
    if not to_list(argv[1]):
        raise TclError("type must be non-empty list", "TCL OPERATION THROW BADEXCEPTION")
    raise TclError(to_str(argv[2]), to_str(argv[1]))


_CODES = {"ok": 0, "error": 1, "return": 2, "break": 3, "continue": 4}


def _code_value(v):
    s = to_str(v)
    if s in _CODES:
        return _CODES[s]
    i = parse_int(s)
    if i is None:
        raise TclError(f'bad completion code "{s}": must be ok, error, return, break, '
                       f'continue, or an integer', "TCL RESULT ILLEGAL_CODE")
    return i


def parse_return_options(args):
    """(options dict, value) for `return`'s arguments."""
    opts = {}
    i = 0
    n = len(args)
    while i + 1 < n:
        k = to_str(args[i])
        if k == "-options":
            d = to_dict(args[i + 1])
            opts.update(d)
        else:
            opts[k] = args[i + 1]
        i += 2
    value = args[i] if i < n else ""
    code = _code_value(opts.get("-code", 0))
    lv = opts.get("-level", 1)
    level = parse_int(to_str(lv))
    if level is None or level < 0:
        raise TclError(f'bad -level value: expected non-negative integer but got "{to_str(lv)}"',
                       "TCL RESULT ILLEGAL_LEVEL")
    return opts, code, level, value


def cmd_return(interp, argv):
    opts, code, level, value = parse_return_options(argv[1:])
    extra = {k: v for k, v in opts.items() if k not in ("-code", "-level")}
    if level == 0:
        if code == 0:
            return value
        if code == 1:
            raise interp.return_error(value, extra)
        if code == 3:
            return BREAK
        if code == 4:
            return CONTINUE
        if code == 2:
            interp.ret = (value, 0, 1, extra)
            return RETURN
    interp.ret = (value, code, level, extra)
    return RETURN


def parse_try(argv):
    """(body, handlers, finally) of a try command's words (values): handlers
    are (kind, code or pattern list, variable names, script word)."""
    n = len(argv)
    if n < 2:
        raise wrong_args("try body ?handler ...? ?finally script?")
    handlers = []
    fin = None
    i = 2
    while i < n:
        kw = to_str(argv[i])
        if kw == "on" or kw == "trap":
            if i + 4 > n:
                raise TclError(f'wrong # args to {kw} clause: must be "... {kw} '
                               f'{"code" if kw == "on" else "pattern"} variableList script"',
                               "TCL OPERATION TRY ON ARGUMENTS" if kw == "on" else
                               "TCL OPERATION TRY TRAP ARGUMENTS")
            what = argv[i + 1]
            if kw == "on":
                what = _code_value(what)
            else:
                what = [to_str(x) for x in to_list(what)]
            vars_ = [to_str(x) for x in to_list(argv[i + 2])]
            handlers.append((kw, what, vars_, i + 3))
            i += 4
        elif kw == "finally":
            if i + 2 != n:
                if i + 1 >= n:
                    raise TclError('wrong # args to finally clause: must be "... finally script"',
                                   "TCL OPERATION TRY FINALLY ARGUMENTS")
                raise TclError("finally clause must be last", "TCL OPERATION TRY FINALLY NONTERMINAL")
            fin = i + 1
            i += 2
        else:
            raise TclError(f'bad handler type "{kw}": must be finally, on, or trap',
                           "TCL LOOKUP INDEX handler " + kw)
    if handlers and to_str(argv[handlers[-1][3]]) == "-":
        raise TclError('last non-finally clause must not have a body of "-"',
                       "TCL OPERATION TRY BADFALLTHROUGH")
    return 1, handlers, fin


def cmd_try(interp, argv):
    body, handlers, fin = parse_try(argv)

    def runner(k):
        src = to_str(argv[k])
        return lambda f: interp._eval_unit(src, f)
    hs = [(kw, what, vars_, None if to_str(argv[k]) == "-" else runner(k))
          for kw, what, vars_, k in handlers]
    return run_try(interp, interp.frame, runner(body), hs,
                   None if fin is None else runner(fin))


def run_try(interp, f, body, handlers, fin):
    """Run try's body, the first matching handler and the finally script;
    each is a callable frame -> value | signal (a handler None falls through)."""
    try:
        r = body(f)
    except TclError as e:
        r = e
    except TclControl as e:
        r = interp._control_to_signal(e)
    code, value, opts = _outcome(interp, r)
    result = r
    for idx, (kw, what, vars_, script) in enumerate(handlers):
        if kw == "on":
            match = what == code
        else:
            if code != 1:
                continue
            ec = [to_str(x) for x in to_list(opts.get("-errorcode", "NONE"))]
            match = ec[:len(what)] == what
        if not match:
            continue
        j = idx
        while handlers[j][3] is None:
            j += 1
        script = handlers[j][3]
        if len(vars_) > 2:
            raise TclError("bad variable list", "TCL OPERATION TRY BADVARS")
        if vars_:
            interp.write_var(f, vars_[0], value)
        if len(vars_) > 1:
            interp.write_var(f, vars_[1], TclDict(dict(opts)))
        try:
            result = script(f)
        except TclError as e:
            result = e
        except TclControl as e:
            result = interp._control_to_signal(e)
        break
    if fin is not None:
        saved_ret = interp.ret
        try:
            fr = fin(f)
        except TclControl as e:
            fr = interp._control_to_signal(e)
        if fr.__class__ is Sig:
            return fr
        interp.ret = saved_ret
    if isinstance(result, TclError):
        raise result
    return result


def _outcome(interp, r):
    if isinstance(r, TclError):
        interp.record_error(r)
        return 1, r.message, error_options(interp, r)
    if r.__class__ is Sig:
        if r is BREAK:
            return 3, "", {"-code": 3, "-level": 0}
        if r is CONTINUE:
            return 4, "", {"-code": 4, "-level": 0}
        value, rcode, level, ropts = interp.ret
        opts = {"-code": rcode, "-level": level}
        opts.update({k: v for k, v in (ropts or {}).items() if k not in ("-code", "-level")})
        return 2, value, opts
    return 0, r, {"-code": 0, "-level": 0}


# ====================================================================== eval

def cmd_eval(interp, argv):
    if len(argv) < 2:
        raise wrong_args("eval arg ?arg ...?")
    script = to_str(argv[1]) if len(argv) == 2 else _concat(argv[1:])
    return interp.eval_in(script, interp.frame, '"eval" body')


def subst(interp, s, backslashes=True, commands=True, variables=True):
    """Tcl's subst on string s."""
    from rqs.tcl.parser import _Parser
    p = _Parser(s)
    out = []
    i = 0
    n = len(s)
    f = interp.frame
    while i < n:
        c = s[i]
        if c == "\\" and backslashes:
            rep, i = backslash_seq(s, i)
            out.append(rep)
        elif c == "$" and variables:
            ref, j = p._var(i)
            if ref is None:
                out.append("$")
                i += 1
                continue
            if ref.index is None:
                out.append(to_str(interp.read_var(f, ref.name)))
            else:
                idx = "".join(_subst_part(interp, x) for x in ref.index)
                out.append(to_str(interp.read_var(f, ref.name, idx)))
            i = j
        elif c == "[" and commands:
            _, j = p.script(i + 1, True)
            try:
                r = interp._eval_unit(s[i + 1:j], f)
            except TclControl as e:
                r = interp._control_to_signal(e)
            i = j + 1
            if r.__class__ is Sig:
                if r is BREAK:
                    break
                if r is CONTINUE:
                    continue
                return r
            out.append(to_str(r))
        else:
            k = i + 1
            while k < n and s[k] not in "\\$[":
                k += 1
            out.append(s[i:k])
            i = k
    return "".join(out)


def _subst_part(interp, part):
    from rqs.tcl.parser import VarRef
    if type(part) is str:
        return part
    if type(part) is VarRef:
        if part.index is None:
            return to_str(interp.read_var(interp.frame, part.name))
        idx = "".join(_subst_part(interp, x) for x in part.index)
        return to_str(interp.read_var(interp.frame, part.name, idx))
    r = interp._eval_unit(part.script, interp.frame)
    return "" if r.__class__ is Sig else to_str(r)


def cmd_subst(interp, argv):
    flags = {"-nobackslashes": True, "-nocommands": True, "-novariables": True}
    opts = set()
    for a in argv[1:-1]:
        s = to_str(a)
        full = None
        for k in flags:
            if k.startswith(s) and len(s) > 1:
                full = k if full is None else "ambiguous"
        if full is None or full == "ambiguous":
            raise TclError(f'bad option "{s}": must be -nobackslashes, -nocommands, or '
                           f'-novariables', "TCL LOOKUP INDEX option " + s)
        opts.add(full)
    if len(argv) < 2:
        raise wrong_args("subst ?-nobackslashes? ?-nocommands? ?-novariables? string")
    return subst(interp, to_str(argv[-1]), "-nobackslashes" not in opts,
                 "-nocommands" not in opts, "-novariables" not in opts)


def source_file(interp, path, encoding=None):
    """Read and evaluate a script file; like tclsh, in the system encoding by default."""
    from rqs.tcl.channels import python_codec, system_encoding

    codec = python_codec(encoding or system_encoding())
    try:
        import codecs

        codecs.lookup(codec)
    except LookupError:
        raise TclError(f'unknown encoding "{encoding}"', f"TCL LOOKUP ENCODING {encoding}")
    try:
        with open(path, encoding=codec, errors="surrogateescape", newline="") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise TclError(f'couldn\'t read file "{path}": no such file or directory',
                       "POSIX ENOENT {no such file or directory}")
    except IsADirectoryError:
        raise TclError(f'couldn\'t read file "{path}": illegal operation on a directory',
                       "POSIX EISDIR {illegal operation on a directory}")
    except PermissionError:
        raise TclError(f'couldn\'t read file "{path}": permission denied',
                       "POSIX EACCES {permission denied}")
    k = text.find("\x1a")
    if k >= 0:
        text = text[:k]
    text = text.replace("\r\n", "\n")
    old = interp.script_file
    interp.script_file = path
    try:
        r = interp.eval_in(text, interp.frame, f'file "{path}"', direct=True)
    finally:
        interp.script_file = old
    if r.__class__ is Sig and r is RETURN:
        value, code, level, opts = interp.ret
        if level <= 1:
            if code == 1:
                raise interp.return_error(value, opts or {})
            if code == 0:
                return value
            if code == 3:
                return BREAK
            if code == 4:
                return CONTINUE
        interp.ret = (value, code, level - 1, opts)
    return r


def cmd_source(interp, argv):
    args = [to_str(a) for a in argv[1:]]
    enc = None
    if len(args) == 3 and args[0] == "-encoding":
        enc = args[1]
        args = args[2:]
    if len(args) != 1:
        raise wrong_args("source ?-encoding name? fileName")
    return source_file(interp, args[0], enc)


def cmd_exit(interp, argv):
    if len(argv) > 2:
        raise wrong_args("exit ?returnCode?")
    code = to_int(argv[1]) if len(argv) == 2 else 0
    raise TclExit(code)


def cmd_expr(interp, argv):
    if len(argv) < 2:
        raise wrong_args("expr arg ?arg ...?")
    src = to_str(argv[1]) if len(argv) == 2 else " ".join(to_str(a) for a in argv[1:])
    try:
        return interp.compiler.expr(src)(interp.frame)
    except TclError as e:
        e.logged = False        # the expression was its own evaluation unit
        raise


# ====================================================================== procs

class Proc:
    """A procedure: parameters, body source, compiled body (cached)."""

    def __init__(self, interp, name, params, body, ns):
        self.name = name
        self.body = body
        self.ns = ns
        self.params = params          # list of (name, default or None)
        self.has_args = bool(params) and params[-1][0] == "args"
        self.fixed = params[:-1] if self.has_args else params
        self.nreq = 0
        for i, (nm, d) in enumerate(self.fixed):
            if d is None:
                self.nreq = i + 1
        self.code = None
        self.compiler = interp.compiler
        simple = not self.has_args and all(d is None for _, d in params)
        self.simple_names = tuple(nm for nm, _ in params) if simple else None

    def usage(self, argv0):
        parts = [argv0]
        for nm, d in self.fixed:
            parts.append(nm if d is None else f"?{nm}?")
        if self.has_args:
            parts.append("?arg ...?")
        return " ".join(parts)

    def call(self, interp, argv):
        """Invoke the procedure (the command function; a bound method is the
        quickest callable CPython has for this)."""
        caller = interp.frame
        n = len(argv) - 1
        names = self.simple_names
        if names is not None and n == len(names):
            # the common case: no defaults, no args, right count
            if n == 1:
                vars_ = {names[0]: Var(argv[1])}
            elif n == 2:
                vars_ = {names[0]: Var(argv[1]), names[1]: Var(argv[2])}
            else:
                vars_ = {nm: Var(v) for nm, v in zip(names, argv[1:])}
        else:
            vars_ = self.bind(argv)
        frame = Frame(vars_, self.ns, caller.level + 1, caller, True, argv, self)
        code = self.code
        if code is None or code.epoch != self.compiler.epoch[0]:
            ep = self.compiler.epoch[0]
            code = self.code = C._Unit(
                self.compiler.compile_script(self.body, 0, True, tail=True), ep)
        depth = interp.depth = interp.depth + 1
        if depth > interp.max_nesting:
            interp.depth -= 1
            raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
        interp.frame = frame
        try:
            r = code.run(frame)
        except TclError as e:
            name = to_str(argv[0])
            if len(name) > 60:
                name = name[:60] + "..."
            e.errorinfo += f'\n    (procedure "{name}" line {e.line})'
            e.logged = False
            raise
        except TclControl as e:
            r = interp._control_to_signal(e)
        finally:
            interp.frame = caller
            interp.depth -= 1
            if frame.links:
                frame.drop_links()
        if r.__class__ is Sig:
            if r is RETURN:
                ret = interp.ret
                if ret[1] == 0 and ret[2] == 1:
                    return ret[0]
            return proc_signal(interp, r, argv)
        return r

    __call__ = call

    def bind(self, argv):
        """Local variables for a call with argv (defaults, args, arity errors)."""
        vars_ = {}
        n = len(argv) - 1
        fixed = self.fixed
        nf = len(fixed)
        if n < self.nreq or (n > nf and not self.has_args):
            raise TclError(f'wrong # args: should be "{self.usage(to_str(argv[0]))}"',
                           "TCL WRONGARGS")
        i = 1
        for nm, d in fixed:
            vars_[nm] = Var(argv[i] if i <= n else d)
            i += 1
        if self.has_args:
            vars_["args"] = Var(TclList(list(argv[nf + 1:])) if n > nf else "")
        return vars_


def proc_signal(interp, r, argv):
    """What a proc (or apply) returns when its body ends with signal r."""
    if r is RETURN:
        value, code, level, opts = interp.ret
        if code == "tailcall":
            return _do_tailcall(interp, value)
        level -= 1
        if level > 0:
            interp.ret = (value, code, level, opts)
            return RETURN
        if code == 0:
            return value
        if code == 1:
            e = interp.return_error(value, opts or {})
            e.logged = False
            raise e
        if code == 3:
            return BREAK
        if code == 4:
            return CONTINUE
        if code == 2:
            interp.ret = (value, 0, 1, opts)
            return RETURN
        interp.ret = (value, code, 0, opts)
        return RETURN
    word = "break" if r is BREAK else "continue"
    e = TclError(f'invoked "{word}" outside of a loop', "TCL RESULT UNEXPECTED")
    name = to_str(argv[0])
    e.errorinfo = f'{e.message}\n    (procedure "{name}" line 1)'
    e.logged = False
    raise e


def _parse_params(interp, name, spec):
    params = []
    for p in to_list(spec):
        parts = to_list(p)
        if not parts:
            raise TclError('argument with no name', "TCL OPERATION PROC FORMALNAME")
        if len(parts) > 2:
            raise TclError(f'too many fields in argument specifier "{to_str(p)}"',
                           "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        pname = to_str(parts[0])
        if "::" in pname:
            raise TclError(f'formal parameter "{pname}" is not a simple name',
                           "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        if pname.endswith(")") and "(" in pname:
            raise TclError(f'formal parameter "{pname}" is an array element',
                           "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        params.append((pname, parts[1] if len(parts) == 2 else None))
    return params


def cmd_proc(interp, argv):
    if len(argv) != 4:
        raise wrong_args("proc name args body")
    name = to_str(argv[1])
    params = _parse_params(interp, name, argv[2])
    head, tail = interp.split_qualified(name)
    if head is None:
        ns = interp.frame.ns
    else:
        ns = interp.find_namespace(head, None)
        if ns is None:
            raise TclError(f"can't create procedure \"{name}\": unknown namespace",
                           "TCL LOOKUP NAMESPACE " + head)
    proc = Proc(interp, tail, params, to_str(argv[3]), ns)
    target = ns.qualify(tail)
    interp.add_command(target, proc.call, proc=proc)
    return ""


def _do_tailcall(interp, argv):
    return interp.call_command(argv)


def cmd_tailcall(interp, argv):
    f = interp.frame
    if not f.is_proc:
        raise TclError("tailcall can only be called from a proc, lambda or method",
                       "TCL TAILCALL ILLEGAL")
    if len(argv) < 2:
        raise wrong_args("tailcall command ?arg ...?")
    # resolve the command now, in the proc's namespace
    cmdname = to_str(argv[1])
    cmd = interp.lookup_command(cmdname)
    target = list(argv[1:])
    if cmd is not None:
        target[0] = cmd.fullname()
    interp.ret = (target, "tailcall", 1, None)
    return RETURN


def cmd_apply(interp, argv):
    if len(argv) < 2:
        raise wrong_args("apply lambdaExpr ?arg ...?")
    lam = argv[1]
    parts = to_list(lam)
    if len(parts) not in (2, 3):
        raise TclError(f"can't interpret \"{to_str(lam)}\" as a lambda expression",
                       "TCL VALUE LAMBDA")
    params = _parse_params(interp, "lambda", parts[0])
    ns = interp.global_ns
    if len(parts) == 3:
        nsname = to_str(parts[2])
        if not nsname.startswith("::"):
            nsname = "::" + nsname
        ns = interp.find_namespace(nsname, interp.global_ns, create=True)
    proc = Proc(interp, "lambda", params, to_str(parts[1]), ns)
    return _apply_call(interp, proc, argv, lam)


def _apply_call(interp, proc, argv, lam):
    caller = interp.frame
    n = len(argv) - 2
    if n < proc.nreq or (n > len(proc.fixed) and not proc.has_args):
        usage = proc.usage("lambdaExpr").replace("lambdaExpr", "apply lambdaExpr", 1)
        raise TclError(f'wrong # args: should be "{usage}"', "TCL WRONGARGS")
    vars_ = {}
    i = 2
    for nm, d in proc.fixed:
        vars_[nm] = Var(argv[i] if i < len(argv) else d)
        i += 1
    if proc.has_args:
        rest = list(argv[2 + len(proc.fixed):])
        vars_["args"] = Var(TclList(rest) if rest else "")
    frame = Frame(vars_, proc.ns, caller.level + 1, caller, True, argv, proc)
    frame.lam = lam
    code = interp.compiler.proc_body(proc.body)
    interp.depth += 1
    if interp.depth > interp.max_nesting:
        interp.depth -= 1
        raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
    interp.frame = frame
    try:
        r = code(frame)
    except TclError as e:
        t = to_str(lam)
        if len(t) > 40:
            t = t[:40] + "..."
        e.errorinfo += f'\n    (lambda term "{t}" line {e.line})'
        e.logged = False
        raise
    except TclControl as e:
        r = interp._control_to_signal(e)
    finally:
        interp.frame = caller
        interp.depth -= 1
        if frame.links:
            frame.drop_links()
    if r.__class__ is Sig:
        return proc_signal(interp, r, ["apply"])
    return r


def cmd_rename(interp, argv):
    if len(argv) != 3:
        raise wrong_args("rename oldName newName")
    interp.rename_command(to_str(argv[1]), to_str(argv[2]))
    return ""


# ====================================================================== info

def _glob_filter(names, pattern):
    if pattern is None:
        return names
    return [n for n in names if string_match(pattern, n)]


def _defined_vars(d):
    return [k for k, c in d.items() if c.defined()]


def cmd_info(interp, argv):
    subs = ["args", "body", "class", "cmdcount", "commands", "complete", "coroutine",
            "default", "errorstack", "exists", "frame", "functions", "globals", "hostname",
            "level", "library", "loaded", "locals", "nameofexecutable", "object",
            "patchlevel", "procs", "script", "sharedlibextension", "tclversion", "vars"]
    if len(argv) < 2:
        raise wrong_args("info subcommand ?arg ...?")
    sub = _prefix(to_str(argv[1]), subs, "subcommand")
    fn = _INFO.get(sub)
    if fn is None:
        raise TclError(f"info {sub} is not supported by rqs", "RQS UNSUPPORTED")
    return fn(interp, argv[2:])


def _get_proc(interp, name):
    cmd = interp.lookup_command(name)
    if cmd is None or cmd.proc is None:
        raise TclError(f'"{name}" isn\'t a procedure', "TCL LOOKUP PROCEDURE " + name)
    return cmd.proc


def _info_args(interp, a):
    if len(a) != 1:
        raise wrong_args("info args procname")
    p = _get_proc(interp, to_str(a[0]))
    return make_list([nm for nm, d in p.params])


def _info_body(interp, a):
    if len(a) != 1:
        raise wrong_args("info body procname")
    return _get_proc(interp, to_str(a[0])).body


def _info_default(interp, a):
    if len(a) != 3:
        raise wrong_args("info default procname arg varname")
    pname, arg, var = to_str(a[0]), to_str(a[1]), to_str(a[2])
    p = _get_proc(interp, pname)
    for nm, d in p.params:
        if nm == arg:
            try:
                interp.write_var(interp.frame, var, "" if d is None else d)
            except TclError:
                raise TclError(f'couldn\'t store default value in variable "{var}"',
                               "TCL OPERATION INFO DEFAULT")
            return 0 if d is None else 1
    raise TclError(f'procedure "{pname}" doesn\'t have an argument "{arg}"',
                   "TCL LOOKUP ARGUMENT " + arg)


def _info_commands(interp, a, procs_only=False):
    if len(a) > 1:
        raise wrong_args("info procs ?pattern?" if procs_only else "info commands ?pattern?")
    pat = to_str(a[0]) if a else None
    ns = interp.frame.ns
    if pat is not None and "::" in pat:
        head, tail = interp.split_qualified(pat)
        tns = interp.find_namespace(head or "::", ns)
        if tns is None:
            return ""
        out = [tns.qualify(n) for n, c in tns.commands.items()
               if (not procs_only or c.proc is not None) and string_match(tail, n)]
        return make_list(out)
    names = []
    seen = set()
    for n, c in ns.commands.items():
        if not procs_only or c.proc is not None:
            names.append(n)
            seen.add(n)
    if ns is not interp.global_ns and not procs_only:
        for n, c in interp.global_ns.commands.items():
            if n not in seen:
                names.append(n)
    return make_list(_glob_filter(names, pat))


def _info_complete(interp, a):
    if len(a) != 1:
        raise wrong_args("info complete command")
    from rqs.tcl.parser import is_complete
    return 1 if is_complete(to_str(a[0])) else 0


def _info_exists(interp, a):
    if len(a) != 1:
        raise wrong_args("info exists varName")
    return 1 if interp.var_exists_in(interp.frame, to_str(a[0])) else 0


def _info_globals(interp, a):
    if len(a) > 1:
        raise wrong_args("info globals ?pattern?")
    names = _defined_vars(interp.global_ns.vars)
    return make_list(_glob_filter(names, to_str(a[0]) if a else None))


def _info_locals(interp, a):
    if len(a) > 1:
        raise wrong_args("info locals ?pattern?")
    f = interp.frame
    if not f.is_proc:
        return ""
    names = [k for k, c in f.vars.items() if c.defined() and c.ns is None]
    return make_list(_glob_filter(names, to_str(a[0]) if a else None))


def _info_vars(interp, a):
    if len(a) > 1:
        raise wrong_args("info vars ?pattern?")
    f = interp.frame
    pat = to_str(a[0]) if a else None
    if pat is not None and "::" in pat:
        head, tail = interp.split_qualified(pat)
        tns = interp.find_namespace(head or "::", f.ns)
        if tns is None:
            return ""
        return make_list([tns.qualify(k) for k, c in tns.vars.items()
                          if (c.defined() or True) and string_match(tail, k)])
    if f.is_proc:
        names = [k for k, c in f.vars.items() if c.defined() or c.ns is not None]
    else:
        names = [k for k, c in f.vars.items() if c.defined() or f.ns is not interp.global_ns]
        if f.ns is not interp.global_ns:
            # a namespace sees the global variables too
            for k, c in interp.global_ns.vars.items():
                if c.defined() and k not in names:
                    names.append(k)
    return make_list(_glob_filter(names, pat))


def _info_level(interp, a):
    f = interp.frame
    if not a:
        return f.level
    if len(a) != 1:
        raise wrong_args("info level ?number?")
    s = to_str(a[0])
    n = parse_int(s)
    if n is None:
        raise TclError(f'expected integer but got "{s}"', "TCL VALUE NUMBER")
    target = n if n > 0 else f.level + n
    if target <= 0 or target > f.level:
        raise TclError(f'bad level "{s}"', "TCL LOOKUP LEVEL " + s)
    fr = f
    while fr.level > target:
        fr = fr.up
    while fr is not None and not fr.is_proc and fr.argv is None and fr.level == target:
        break
    if fr.argv is None:
        return ""
    if fr.lam is not None:
        return make_list(["apply"] + list(fr.argv[1:]))
    return make_list(list(fr.argv))


def _info_script(interp, a):
    if len(a) > 1:
        raise wrong_args("info script ?filename?")
    if a:
        interp.script_file = to_str(a[0])
    return interp.script_file


def _simple(value, usage):
    def fn(interp, a):
        if a:
            raise wrong_args(usage)
        return value() if callable(value) else value
    return fn


def _info_functions(interp, a):
    from rqs.tcl.mathfunc import FUNCS
    names = list(FUNCS) + ["rand", "srand"]
    return make_list(_glob_filter(names, to_str(a[0]) if a else None))


_INFO = {
    "args": _info_args, "body": _info_body, "default": _info_default,
    "commands": _info_commands,
    "procs": lambda interp, a: _info_commands(interp, a, True),
    "complete": _info_complete, "exists": _info_exists, "globals": _info_globals,
    "locals": _info_locals, "vars": _info_vars, "level": _info_level,
    "script": _info_script, "functions": _info_functions,
    "patchlevel": _simple("8.6.13", "info patchlevel"),
    "tclversion": _simple("8.6", "info tclversion"),
    "nameofexecutable": _simple(lambda: os.path.abspath(__import__("sys").argv[0])
                                if __import__("sys").argv and __import__("sys").argv[0] else "",
                                "info nameofexecutable"),
    "hostname": _simple(lambda: __import__("socket").gethostname(), "info hostname"),
    "sharedlibextension": _simple(".so", "info sharedlibextension"),
    "library": _simple("", "info library"),
    "cmdcount": _simple(0, "info cmdcount"),
}


# ====================================================================== namespace

def cmd_namespace(interp, argv):
    subs = ["children", "code", "current", "delete", "ensemble", "eval", "exists", "export",
            "forget", "import", "inscope", "origin", "parent", "path", "qualifiers",
            "tail", "unknown", "upvar", "which"]
    if len(argv) < 2:
        raise wrong_args("namespace subcommand ?arg ...?")
    sub = _prefix(to_str(argv[1]), subs, "subcommand")
    fn = _NS.get(sub)
    if fn is None:
        raise TclError(f"namespace {sub} is not supported by rqs", "RQS UNSUPPORTED")
    return fn(interp, [to_str(argv[0]) + " " + sub] + list(argv[2:]))


def _ns_or_error(interp, name):
    ns = interp.find_namespace(name)
    if ns is None:
        raise TclError(f'namespace "{name}" not found in "{interp.frame.ns.name}"',
                       "TCL LOOKUP NAMESPACE " + name)
    return ns


def _ns_current(interp, a):
    if len(a) != 1:
        raise wrong_args("namespace current")
    return interp.frame.ns.name


def _ns_eval(interp, a):
    if len(a) < 3:
        raise wrong_args("namespace eval name arg ?arg...?")
    name = to_str(a[1])
    ns = interp.find_namespace(name, None, create=True)
    script = to_str(a[2]) if len(a) == 3 else _concat(a[2:])
    cur = interp.frame
    frame = Frame(ns.vars, ns, cur.level + 1, cur, False, None)
    return interp.eval_in(script, frame, f'in namespace eval "{ns.name}" script')


def _ns_inscope(interp, a):
    if len(a) < 3:
        raise wrong_args("namespace inscope name arg ?arg...?")
    name = to_str(a[1])
    ns = interp.find_namespace(name)
    if ns is None:
        raise TclError(f'namespace "{name}" not found in "{interp.frame.ns.name}"')
    cur = interp.frame
    frame = Frame(ns.vars, ns, cur.level + 1, cur, False, None)
    script = to_str(a[2])
    if len(a) > 3:
        # the extra arguments are appended as list elements
        script = to_str(a[2]) + " " + join_list([to_str(x) for x in a[3:]])
    return interp.eval_in(script, frame, f'in namespace inscope "{ns.name}" script')


def _ns_exists(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace exists name")
    return 1 if interp.find_namespace(to_str(a[1])) is not None else 0


def _ns_delete(interp, a):
    for x in a[1:]:
        name = to_str(x)
        ns = interp.find_namespace(name)
        if ns is None:
            raise TclError(f'unknown namespace "{name}" in namespace delete command',
                           "TCL LOOKUP NAMESPACE " + name)
        if ns is interp.global_ns:
            interp.delete_namespace(ns)
            continue
        interp.delete_namespace(ns)
    return ""


def _ns_qualifiers(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace qualifiers string")
    s = to_str(a[1])
    k = s.rfind("::")
    if k < 0:
        return ""
    head = s[:k]
    while head.endswith(":"):
        head = head[:-1]
    return head


def _ns_tail(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace tail string")
    s = to_str(a[1])
    k = s.rfind("::")
    return s if k < 0 else s[k + 2:]


def _ns_parent(interp, a):
    if len(a) > 2:
        raise wrong_args("namespace parent ?name?")
    ns = interp.frame.ns if len(a) == 1 else _ns_or_error(interp, to_str(a[1]))
    return "" if ns.parent is None else ns.parent.name


def _ns_children(interp, a):
    if len(a) > 3:
        raise wrong_args("namespace children ?name? ?pattern?")
    ns = interp.frame.ns if len(a) < 2 else _ns_or_error(interp, to_str(a[1]))
    names = [c.name for c in ns.children.values()]
    if len(a) == 3:
        pat = to_str(a[2])
        if not pat.startswith("::"):
            pat = ns.qualify(pat)
        names = [n for n in names if string_match(pat, n)]
    return make_list(sorted(names))


def _ns_code(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace code arg")
    s = to_str(a[1])
    if s.startswith("::namespace inscope "):
        return s
    return make_list(["::namespace", "inscope", interp.frame.ns.name, s])


def _ns_which(interp, a):
    args = [to_str(x) for x in a[1:]]
    kind = "-command"
    if len(args) == 2 and args[0] in ("-command", "-variable"):
        kind = args[0]
        args = args[1:]
    if len(args) != 1:
        raise wrong_args("namespace which ?-command? ?-variable? name")
    name = args[0]
    if kind == "-command":
        cmd = interp.lookup_command(name)
        return "" if cmd is None else cmd.fullname()
    f = interp.frame
    n2, _ = _split_var(name)
    cell = interp._resolve(f, name, False)
    if cell is None or (not cell.defined() and cell.ns is None):
        return ""
    if cell.ns is None:
        return ""
    ns = cell.ns
    for k, c in ns.vars.items():
        if c is cell:
            return ns.qualify(k)
    return ""


def _ns_export(interp, a):
    ns = interp.frame.ns
    args = [to_str(x) for x in a[1:]]
    if not args:
        return make_list(list(ns.exports))
    if args[0] == "-clear":
        ns.exports = []
        args = args[1:]
    for p in args:
        if "::" in p:
            raise TclError(f'invalid export pattern "{p}": pattern can\'t specify a namespace',
                           "TCL EXPORT INVALID")
        if p not in ns.exports:
            ns.exports.append(p)
    return ""


def _ns_import(interp, a):
    args = [to_str(x) for x in a[1:]]
    force = False
    if args and args[0] == "-force":
        force = True
        args = args[1:]
    cur = interp.frame.ns
    if not args:
        return make_list([n for n, c in cur.commands.items() if c.origin is not None])
    for pat in args:
        head, tail = interp.split_qualified(pat)
        if head is None:
            raise TclError(f'no namespace specified in import pattern "{pat}"',
                           "TCL IMPORT ORIGIN")
        src = interp.find_namespace(head, cur)
        if src is None:
            raise TclError(f'unknown namespace in import pattern "{pat}"',
                           "TCL LOOKUP NAMESPACE " + pat)
        if src is cur:
            raise TclError('import pattern "%s" tries to import from namespace "%s" into itself'
                           % (pat, src.tail()), "TCL IMPORT SELF")
        for n, c in list(src.commands.items()):
            if not string_match(tail, n):
                continue
            if not any(string_match(e, n) for e in src.exports):
                continue
            if n in cur.commands and not force:
                ex = cur.commands[n]
                if ex.origin is not None and _origin(ex) is _origin(c):
                    continue
                raise TclError(f'can\'t import command "{n}": already exists',
                               "TCL IMPORT OVERWRITE")
            target = _origin(c)

            def make(target):
                return lambda interp, argv: interp.invoke(target, argv)
            imp = interp.add_command(cur.qualify(n), make(target), proc=target.proc)
            imp.origin = target
            target.imports.append(imp)
    return ""


def _origin(c):
    while c.origin is not None:
        c = c.origin
    return c


def _ns_forget(interp, a):
    cur = interp.frame.ns
    for x in a[1:]:
        pat = to_str(x)
        head, tail = interp.split_qualified(pat)
        if head is None:
            for n, c in list(cur.commands.items()):
                if c.origin is not None and string_match(pat, n):
                    interp._remove_command(c)
            continue
        src = interp.find_namespace(head, cur)
        if src is None:
            raise TclError(f'unknown namespace in namespace forget pattern "{pat}"',
                           "TCL LOOKUP NAMESPACE " + pat)
        for n, c in list(cur.commands.items()):
            if c.origin is not None and string_match(tail, n) and _origin(c).ns is src:
                interp._remove_command(c)
    return ""


def _ns_origin(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace origin name")
    name = to_str(a[1])
    cmd = interp.lookup_command(name)
    if cmd is None:
        raise TclError(f'invalid command name "{name}"', "TCL LOOKUP COMMAND " + name)
    return _origin(cmd).fullname()


def _ns_path(interp, a):
    ns = interp.frame.ns
    if len(a) == 1:
        return make_list([p.name for p in ns.path])
    if len(a) != 2:
        raise wrong_args("namespace path ?pathList?")
    out = []
    for x in to_list(a[1]):
        p = interp.find_namespace(to_str(x))
        if p is None:
            raise TclError(f'namespace "{to_str(x)}" not found in "{ns.name}"',
                           "TCL LOOKUP NAMESPACE " + to_str(x))
        out.append(p)
    ns.path = out
    interp.compiler.cmd_epoch[0] += 1
    return ""


def _ns_upvar(interp, a):
    if len(a) < 2 or len(a) % 2 != 0:
        raise wrong_args("namespace upvar ns ?otherVar myVar ...?")
    ns = _ns_or_error(interp, to_str(a[1]))
    f = interp.frame
    for i in range(2, len(a), 2):
        other = to_str(a[i])
        local = to_str(a[i + 1])
        cell = interp._resolve(Frame(ns.vars, ns, 0, None, False), other, True)
        f.vars[local] = cell
    return ""


_NS = {"current": _ns_current, "eval": _ns_eval, "exists": _ns_exists, "delete": _ns_delete,
       "qualifiers": _ns_qualifiers, "tail": _ns_tail, "parent": _ns_parent,
       "children": _ns_children, "code": _ns_code, "which": _ns_which, "export": _ns_export,
       "import": _ns_import, "forget": _ns_forget, "origin": _ns_origin, "path": _ns_path,
       "inscope": _ns_inscope, "upvar": _ns_upvar}


# ====================================================================== misc

COMMANDS = {
    "set": cmd_set, "unset": cmd_unset, "incr": cmd_incr, "append": cmd_append,
    "lappend": cmd_lappend, "global": cmd_global, "variable": cmd_variable,
    "upvar": cmd_upvar, "uplevel": cmd_uplevel, "array": cmd_array,
    "if": cmd_if, "while": cmd_while, "for": cmd_for, "foreach": cmd_foreach,
    "lmap": cmd_lmap, "break": cmd_break, "continue": cmd_continue, "switch": cmd_switch,
    "catch": cmd_catch, "error": cmd_error, "throw": cmd_throw, "return": cmd_return,
    "try": cmd_try, "eval": cmd_eval, "subst": cmd_subst, "source": cmd_source,
    "exit": cmd_exit, "expr": cmd_expr, "proc": cmd_proc, "tailcall": cmd_tailcall,
    "apply": cmd_apply, "rename": cmd_rename, "info": cmd_info, "namespace": cmd_namespace,
}
