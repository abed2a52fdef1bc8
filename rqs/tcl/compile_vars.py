"""Inline compilation of the variable commands set, incr, append, lappend
(cf. tclCompCmds.c).

Each `compile_NAME(compiler, words, ctx, generic)`
returns a closure for one command, or None to use the normal call.  Every
closure first checks the interpreter's epoch (EPOCH[0]) so that redefining
the command takes effect at once; `generic` is the normal call it falls
back to.
"""

import sys

from rqs.tcl.cmd_var import cmd_append, cmd_lappend, incr_value
from rqs.tcl.errors import TclError
from rqs.tcl.execute import log_error
from rqs.tcl.state import Var
from rqs.tcl.trace import set_result
from rqs.tcl.values import TclList, parse_int, to_str


_getrefcount = sys.getrefcount
_new = object.__new__
# the strings of small integers, the commonest array indices and dict keys
# made by [expr]: looked up instead of formatted each time
SMALL_INT_STR = tuple(str(i) for i in range(1024))


def new_local(d, name, v):
    """Make the proc local `name` with value v (what write_var's find_var
    makes for a name a proc frame lacks) and return v: the compiled set,
    append and lappend create a local without the general lookup."""
    c = _new(Var)
    c.value = v
    c.arr = c.ns = None
    c.links = 0
    d[name] = c
    return v


def str_getter(compiler, parts, ctx):
    """Closure frame -> str for the parts of an array index or a dict key;
    a lone [expr {...}] calls its compiled expression directly (two calls
    less than through the command substitution and to_str)."""
    if len(parts) == 1 and type(parts[0]) is not str:
        g = compiler.part_getter(parts[0], ctx)
        expr_parts = getattr(g, "expr_parts", None)
        if expr_parts is not None:
            e, t0, l0 = expr_parts
            EPOCH = compiler.epoch
            ep = EPOCH[0]

            def str_expr(f):
                if EPOCH[0] != ep:
                    v = g(f)        # `expr` redefined: the substitution as compiled
                else:
                    try:
                        v = e(f)
                    except TclError as err:
                        if not err.logged:
                            log_error(err, t0, l0)
                        raise
                if v.__class__ is int:
                    return SMALL_INT_STR[v] if 0 <= v < 1024 else str(v)
                return v if v.__class__ is str else to_str(v)
            str_expr.expr_key = expr_parts     # for a command to call itself
            return str_expr
        return lambda f: to_str(g(f))
    return compiler.index_getter(parts, ctx)


def _var_target(compiler, w, ctx):
    """('scalar', name) | ('elem', name, index_getter) | None for a var-name word."""
    if w.literal is not None:
        name = w.literal
        if "::" in name:
            return None
        if name.endswith(")"):
            k = name.find("(")
            if k > 0:
                idx = name[k + 1:-1]
                return ("elem", name[:k], lambda f: idx)
            return None
        if "(" in name:
            return None
        return ("scalar", name)
    parts = w.parts
    if len(parts) >= 3 and type(parts[0]) is str and type(parts[-1]) is str and \
            parts[0].endswith("(") and parts[-1] == ")" and parts[0].count("(") == 1 \
            and "::" not in parts[0] and len(parts[0]) > 1:
        mid = parts[1:-1]
        if all(type(p) is not str or ("(" not in p and ")" not in p) for p in mid):
            ig = str_getter(compiler, mid, ctx)
            return ("elem", parts[0][:-1], ig)
    return None


def compile_set(compiler, words, ctx, generic):
    if len(words) not in (2, 3):
        return None
    t = _var_target(compiler, words[1], ctx)
    if t is None:
        return None
    interp = compiler.interp
    read_var = interp.read_var
    write_var = interp.write_var
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    if t[0] == "scalar":
        name = t[1]
        if len(words) == 2:
            def get(f):
                if EPOCH[0] != ep:
                    return generic(f)
                c = f.vars.get(name)
                if c is not None:
                    v = c.value
                    if v is not None:
                        return v
                return read_var(f, name)
            return get
        g = compiler.word_getter(words[2], ctx)
        ex = getattr(g, "expr_parts", None)
        if ex is not None:
            return _set_expr(EPOCH, generic, write_var, name, ex)

        def set_(f):
            if EPOCH[0] != ep:
                return generic(f)
            v = g(f)
            d = f.vars
            c = d.get(name)
            if c is not None:
                if c.arr is None:
                    if c.traced:
                        c.value = v
                        return set_result(c)    # what its write traces left, as Tcl's set
                    c.value = v
                    return v
            elif f.is_proc:
                return new_local(d, name, v)
            return write_var(f, name, v)
        return set_
    name, ig = t[1], t[2]
    if len(words) == 2:
        def getelem(f):
            if EPOCH[0] != ep:
                return generic(f)
            return read_var(f, name, ig(f))
        return getelem
    g = compiler.word_getter(words[2], ctx)

    def setelem(f):
        if EPOCH[0] != ep:
            return generic(f)
        i = ig(f)
        v = g(f)
        c = f.vars.get(name)
        if c is not None:
            a = c.arr
            if a is not None:
                if c.traced:
                    a[i] = v
                    return set_result(c, i)
                a[i] = v
                return v
        return write_var(f, name, v, i)
    return setelem


def compile_incr(compiler, words, ctx, generic):
    if len(words) not in (2, 3):
        return None
    t = _var_target(compiler, words[1], ctx)
    if t is None:
        return None
    interp = compiler.interp
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    amount = 1
    ag = None
    if len(words) == 3:
        if words[2].literal is not None:
            amount = parse_int(words[2].literal)
            if amount is None:
                return None
        else:
            ag = compiler.word_getter(words[2], ctx)
    if t[0] == "scalar":
        name = t[1]
        if ag is None:
            k = amount

            def incr(f):
                if EPOCH[0] != ep:
                    return generic(f)
                d = f.vars
                c = d.get(name)
                if c is not None:
                    v = c.value
                    if v.__class__ is int:
                        v += k
                        c.value = v
                        return v
                    if v.__class__ is str and c.__class__ is Var:
                        v = parse_int(v)        # (`set n 0`: a string; incr_value's parse)
                        if v is not None:
                            v += k
                            c.value = v
                            return v
                elif f.is_proc:
                    return new_local(d, name, k)    # incr makes the variable (Tcl 8.5+)
                return incr_value(interp, f, name, None, k)
            incr.incr_const = (name, k)     # a `for` step the loop may do itself
            return incr

        def incr_dyn(f):
            if EPOCH[0] != ep:
                return generic(f)
            k = ag(f)
            if k.__class__ is str:
                # a command's result (`incr n [f]`): the integer incr_value reads
                n = parse_int(k)
                if n is not None:
                    k = n
            if k.__class__ is int:
                d = f.vars
                c = d.get(name)
                if c is not None:
                    v = c.value
                    if v.__class__ is int:
                        v += k
                        c.value = v
                        return v
                    if v.__class__ is str and c.__class__ is Var:
                        v = parse_int(v)
                        if v is not None:
                            v += k
                            c.value = v
                            return v
                elif f.is_proc:
                    return new_local(d, name, k)
            return incr_value(interp, f, name, None, k)
        return incr_dyn
    name, ig = t[1], t[2]
    ek = getattr(ig, "expr_key", None)
    if ek is not None and ag is None:
        return _incr_elem_expr(interp, EPOCH, generic, name, ek, amount)

    def incr_elem(f):
        if EPOCH[0] != ep:
            return generic(f)
        i = ig(f)
        k = amount if ag is None else ag(f)
        c = f.vars.get(name)
        if c is not None and k.__class__ is int:
            a = c.arr
            if a is not None:
                v = a.get(i)
                if v.__class__ is int:
                    v += k
                    a[i] = v
                    return v
        return incr_value(interp, f, name, i, k)
    return incr_elem


def _incr_elem_expr(interp, EPOCH, generic, name, expr_key, k):
    """incr_elem for `incr a([expr {...}]) ?K?`, calling the expression
    itself (as str_expr does: its errors logged as the substitution)."""
    e, t0, l0 = expr_key
    ep = EPOCH[0]

    def incr_elem_expr(f):
        if EPOCH[0] != ep:
            return generic(f)
        try:
            i = e(f)
        except TclError as err:
            if not err.logged:
                log_error(err, t0, l0)
            raise
        if i.__class__ is int:
            i = SMALL_INT_STR[i] if 0 <= i < 1024 else str(i)
        elif i.__class__ is not str:
            i = to_str(i)
        c = f.vars.get(name)
        if c is not None:
            a = c.arr
            if a is not None:
                v = a.get(i)
                if v.__class__ is int:
                    v += k
                    a[i] = v
                    return v
        return incr_value(interp, f, name, i, k)
    return incr_elem_expr


def _scalar_and_one_value(compiler, words, ctx):
    """(variable name, value getter) for `cmd scalarVar value`, else None
    (the command then runs as a normal call)."""
    if len(words) != 3:
        return None
    t = _var_target(compiler, words[1], ctx)
    if t is None or t[0] != "scalar":
        return None
    return t[1], compiler.word_getter(words[2], ctx)


def compile_append(compiler, words, ctx, generic):
    target = _scalar_and_one_value(compiler, words, ctx)
    if target is None:
        return None
    name, g = target
    interp = compiler.interp
    EPOCH = compiler.epoch
    ep = EPOCH[0]

    def append(f):
        if EPOCH[0] != ep:
            return generic(f)
        x = g(f)
        if x.__class__ is not str:
            x = to_str(x)
        d = f.vars
        c = d.get(name)
        if c is not None:
            v = c.value
            if v.__class__ is str:
                # drop the variable's reference so CPython can grow v in place
                c.value = None
                v += x
                if c.traced:
                    c.value = v
                    return set_result(c)    # what its write traces left, as Tcl's
                c.value = v
                return v
        elif f.is_proc:
            return new_local(d, name, x)
        # the value word is evaluated already: the command gets its value
        return cmd_append(interp, ["append", name, x])
    return append


def compile_lappend(compiler, words, ctx, generic):
    target = _scalar_and_one_value(compiler, words, ctx)
    if target is None:
        return None
    name, g = target
    interp = compiler.interp
    EPOCH = compiler.epoch
    ep = EPOCH[0]

    ex = getattr(g, "expr_parts", None)
    if ex is not None:
        return _lappend_expr(interp, EPOCH, generic, name, ex)

    def lappend(f):
        if EPOCH[0] != ep:
            return generic(f)
        x = g(f)
        d = f.vars
        c = d.get(name)
        if c is not None:
            v = c.value
            if v.__class__ is TclList and _getrefcount(v) <= 3:
                v.items.append(x)
                v._s = None
                return v
            if v == "" and v.__class__ is str and not c.traced:
                v = c.value = TclList([x])   # (`set l {}` first: the list it makes)
                return v
        elif f.is_proc:
            return new_local(d, name, TclList([x]))
        return cmd_lappend(interp, ["lappend", name, x])
    return lappend


# `set v [expr {...}]` and `lappend v [expr {...}]`: the command calls the
# compiled expression itself, its errors logged as the substitution
# (compile.Compiler._cmdsub_expr); `expr` redefined changes the epoch, so
# the command's own check covers it

def _set_expr(EPOCH, generic, write_var, name, expr_parts):
    e, t0, l0 = expr_parts
    ep = EPOCH[0]

    def set_expr(f):
        if EPOCH[0] != ep:
            return generic(f)
        try:
            v = e(f)
        except TclError as err:
            if not err.logged:
                log_error(err, t0, l0)
            raise
        d = f.vars
        c = d.get(name)
        if c is not None:
            if c.arr is None:
                if c.traced:
                    c.value = v
                    return set_result(c)
                c.value = v
                return v
        elif f.is_proc:
            return new_local(d, name, v)
        return write_var(f, name, v)
    return set_expr


def _lappend_expr(interp, EPOCH, generic, name, expr_parts):
    e, t0, l0 = expr_parts
    ep = EPOCH[0]

    def lappend_expr(f):
        if EPOCH[0] != ep:
            return generic(f)
        try:
            x = e(f)
        except TclError as err:
            if not err.logged:
                log_error(err, t0, l0)
            raise
        d = f.vars
        c = d.get(name)
        if c is not None:
            v = c.value
            if v.__class__ is TclList and _getrefcount(v) <= 3:
                v.items.append(x)
                v._s = None
                return v
            if v == "" and v.__class__ is str and not c.traced:
                v = c.value = TclList([x])   # (`set l {}` first: the list it makes)
                return v
        elif f.is_proc:
            return new_local(d, name, TclList([x]))
        return cmd_lappend(interp, ["lappend", name, x])
    return lappend_expr
