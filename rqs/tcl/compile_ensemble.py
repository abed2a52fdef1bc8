"""Inline compilation of a few subcommands of the built-in ensembles:
`dict incr`, `string length`, `string map` with a literal map (Tcl's
compiler compiles these too, cf. tclCompCmdsSZ.c, tclDictObj.c).

Same protocol as rqs.tcl.compile_vars.  Besides the compiler's epoch (a
command named `dict` or `string` was created, renamed or deleted), each
closure checks that the ensemble's command function is still the one it
was compiled against: `namespace ensemble configure` swaps it
(rqs.tcl.ensemble), and the normal call then sees the new configuration.
"""

import sys

from rqs.tcl.cmd_string import apply_map_plan, map_plan
from rqs.tcl.compile_vars import SMALL_INT_STR, str_getter
from rqs.tcl.errors import TclError
from rqs.tcl.execute import log_error
from rqs.tcl.values import TclDict, parse_int, to_str

_getrefcount = sys.getrefcount


def _ensemble_command(compiler, name):
    """The global Command `name` (the built-in ensemble), or None."""
    return compiler.interp.global_ns.commands.get(name)


def compile_dict(compiler, words, ctx, generic):
    """`dict incr dictVarName key ?increment?` with a plain variable name and
    a literal increment; other subcommands are normal calls."""
    if len(words) not in (4, 5) or words[1].literal != "incr":
        return None
    name = words[2].literal
    if name is None or "::" in name or "(" in name:
        return None
    amount = 1
    extra = []
    if len(words) == 5:
        lit = words[4].literal
        amount = parse_int(lit) if lit is not None else None
        if amount is None:
            return None
        extra = [lit]
    cmd = _ensemble_command(compiler, "dict")
    if cmd is None:
        return None
    func = cmd.func
    kw = words[3]
    kg = compiler.word_getter(kw, ctx) if kw.literal is not None else \
        str_getter(compiler, kw.parts, ctx)
    interp = compiler.interp
    EPOCH = compiler.epoch
    ep = EPOCH[0]

    ek = getattr(kg, "expr_key", None)
    if ek is not None:
        return _dict_incr_expr(interp, cmd, func, EPOCH, generic, name, ek, amount, extra)

    def dict_incr(f):
        if EPOCH[0] != ep or cmd.func is not func:
            return generic(f)
        key = kg(f)
        c = f.vars.get(name)
        if c is not None:
            v = c.value
            # held by the cell, v and getrefcount's argument only: change in place
            if v.__class__ is TclDict and _getrefcount(v) <= 3:
                d = v.d
                old = d.get(key)
                if old is None:
                    d[key] = amount
                    v._s = None
                    return v
                if old.__class__ is int:
                    d[key] = old + amount
                    v._s = None
                    return v
        # anything else (unset, shared, not yet a dict, a string count, a
        # traced cell): the command itself, with the words evaluated once
        return interp.call_command(["dict", "incr", name, key] + extra)
    return dict_incr


def _dict_incr_expr(interp, cmd, func, EPOCH, generic, name, expr_key, amount, extra):
    """dict_incr for `dict incr d [expr {...}] ?K?`, calling the expression
    itself (as compile_vars.str_expr does, errors logged the same way)."""
    e, t0, l0 = expr_key
    ep = EPOCH[0]

    def dict_incr_expr(f):
        if EPOCH[0] != ep or cmd.func is not func:
            return generic(f)
        try:
            key = e(f)
        except TclError as err:
            if not err.logged:
                log_error(err, t0, l0)
            raise
        if key.__class__ is int:
            key = SMALL_INT_STR[key] if 0 <= key < 1024 else str(key)
        elif key.__class__ is not str:
            key = to_str(key)
        c = f.vars.get(name)
        if c is not None:
            v = c.value
            # held by the cell, v and getrefcount's argument only: change in place
            if v.__class__ is TclDict and _getrefcount(v) <= 3:
                d = v.d
                old = d.get(key)
                if old is None:
                    d[key] = amount
                    v._s = None
                    return v
                if old.__class__ is int:
                    d[key] = old + amount
                    v._s = None
                    return v
        return interp.call_command(["dict", "incr", name, key] + extra)
    return dict_incr_expr


def compile_string(compiler, words, ctx, generic):
    """`string length s` and `string map literalMap s`."""
    sub = words[1].literal if len(words) > 1 else None
    cmd = _ensemble_command(compiler, "string")
    if cmd is None:
        return None
    func = cmd.func
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    if sub == "length" and len(words) == 3:
        g = compiler.word_getter(words[2], ctx)

        def string_length(f):
            if EPOCH[0] != ep or cmd.func is not func:
                return generic(f)
            s = g(f)
            return len(s if s.__class__ is str else to_str(s))
        return string_length
    if sub == "map" and len(words) == 4 and words[2].literal is not None:
        mapping = words[2].literal
        g = compiler.word_getter(words[3], ctx)
        try:
            plan = map_plan(mapping, False)     # a bad map is the normal call's error
        except Exception:
            return None

        def string_map_literal(f):
            if EPOCH[0] != ep or cmd.func is not func:
                return generic(f)
            s = g(f)
            return apply_map_plan(plan, s if s.__class__ is str else to_str(s))
        return string_map_literal
    return None
