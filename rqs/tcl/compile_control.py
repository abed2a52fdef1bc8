"""Inline compilation of the control commands if while for foreach lmap
switch try catch expr return break continue (cf. tclCompCmds.c).

Same protocol as rqs.tcl.compile_vars.  Bodies and conditions given as
literal words are compiled here with their line offset in the enclosing
unit, so errors in them are reported against the unit's lines as tclsh
does for compiled code.
"""

import rqs.tcl.expr as E
from rqs.tcl.arith import truth
from rqs.tcl.cmd_control import catch_result, loop_var_error, parse_try, run_try
from rqs.tcl.errors import TclControl, TclError
from rqs.tcl.execute import BREAK, CONTINUE, RETURN, Sig, log_error, loop_exit
from rqs.tcl.loop_gen import for_loop, foreach_loop, while_loop
from rqs.tcl.parser import VarRef, if_clauses
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import TclList, parse_list, to_list, to_str


def _body(compiler, w, ctx):
    """Runner for a literal body word, lines counted in the enclosing unit;
    a non-literal body is evaluated as its own unit at run time."""
    if w.literal is None:
        g = compiler.word_getter(w, ctx)
        interp = compiler.interp

        def dynamic_body(f):
            return interp.eval_in(to_str(g(f)), f)
        return dynamic_body
    b = ctx.line_of(w.pos) - 1
    return compiler.compile_script(w.literal, b, ctx.in_proc)


def _cond(compiler, w, ctx):
    if w.literal is not None:
        b = ctx.line_of(w.pos) - 1
        return E.compile_cond(compiler, w.literal, b, ctx.in_proc, inline=True)
    g = compiler.word_getter(w, ctx)
    cexpr = compiler.expr

    def dyn(f):
        return truth(cexpr(to_str(g(f)))(f))
    return dyn


def _signal_command(sig):
    """The inline compiler of `break` or `continue`: its signal."""
    def compile_signal(compiler, words, ctx, generic):
        if len(words) != 1:
            return None
        EPOCH = compiler.epoch
        ep = EPOCH[0]
        interp = compiler.interp

        def signal(f):
            if EPOCH[0] != ep:
                return generic(f)
            interp.sig_value = ""       # (a `return -code break V` sets V)
            return sig
        return signal
    return compile_signal


compile_break = _signal_command(BREAK)
compile_continue = _signal_command(CONTINUE)


def compile_return(compiler, words, ctx, generic):
    if len(words) > 2:
        return None
    interp = compiler.interp
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    if len(words) == 2:
        if words[1].literal is not None and words[1].literal.startswith("-"):
            return None
        g = compiler.word_getter(words[1], ctx)
    else:
        g = None

    def ret(f):
        if EPOCH[0] != ep:
            return generic(f)
        interp.ret = ("" if g is None else g(f), 0, 1, None)
        return RETURN
    if g is not None:
        w = words[1]
        plain = len(w.parts) == 1 and w.parts[0].__class__ is VarRef and w.parts[0].index is None
        ret.ret_word = (w.parts[0].name if plain else None, g, ep)   # (compile_if)
    return ret


def compile_expr(compiler, words, ctx, generic):
    if len(words) != 2 or words[1].literal is None:
        return None
    b = ctx.line_of(words[1].pos) - 1
    e = E.compile_expr(compiler, words[1].literal, b, ctx.in_proc, inline=True)
    EPOCH = compiler.epoch
    ep = EPOCH[0]

    def ex(f):
        if EPOCH[0] != ep:
            return generic(f)
        return e(f)
    ex.inline_expr = (e, ep)        # for a command substitution [expr {...}] (compile.py)
    return ex


def compile_if(compiler, words, ctx, generic):
    clauses = if_clauses(words)
    if clauses is None:
        return None
    els = clauses.pop()[1] if clauses[-1][0] is None else None
    # a substituted condition or body is substituted before `if` runs (a
    # normal call), not when its clause is reached
    if any(c.literal is None or b.literal is None for c, b in clauses) or \
            (els is not None and els.literal is None):
        return None
    conds = [_cond(compiler, c, ctx) for c, _ in clauses]
    bodies = [_body(compiler, b, ctx) for _, b in clauses]
    ebody = _body(compiler, els, ctx) if els is not None else None
    fn = _if_closure(compiler, generic, conds, bodies, ebody)
    fn.gen_if = (list(zip(conds, bodies)), ebody)      # for a loop to write inline (loop_gen)
    return fn


def _if_closure(compiler, generic, conds, bodies, ebody):
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    # fast paths (the benchmarks' loops): a body of one command is called
    # directly, without its runner, which saves a Python call per round
    if len(conds) == 1 and ebody is None and getattr(bodies[0], "single", None):
        c0 = conds[0]
        bc, bt, bl = bodies[0].single

        def if1_single(f):
            if EPOCH[0] != ep:
                return generic(f)
            if c0(f):
                try:
                    return bc(f)
                except TclError as e:
                    if not e.logged:
                        log_error(e, bt, bl)
                    raise
            return ""
        rw = getattr(bc, "ret_word", None)
        if rw is not None and rw[2] == ep:
            # `if {c} {return V}`: a proc body's runner returns V itself
            if1_single.guard_return = (c0, rw[0], rw[1], bt, bl, EPOCH, ep)
        return if1_single
    if len(conds) == 1:
        c0, b0 = conds[0], bodies[0]
        if ebody is None:
            def if1(f):
                if EPOCH[0] != ep:
                    return generic(f)
                if c0(f):
                    return b0(f)
                return ""
            return if1

        def if2(f):
            if EPOCH[0] != ep:
                return generic(f)
            if c0(f):
                return b0(f)
            return ebody(f)
        return if2
    pairs = list(zip(conds, bodies))

    def ifn(f):
        if EPOCH[0] != ep:
            return generic(f)
        for c, b in pairs:
            if c(f):
                return b(f)
        if ebody is not None:
            return ebody(f)
        return ""
    return ifn


def compile_while(compiler, words, ctx, generic):
    if len(words) != 3 or words[1].literal is None or words[2].literal is None:
        return None     # a substituted condition is substituted once, by a normal call
    return while_loop(compiler, generic, _cond(compiler, words[1], ctx),
                      _body(compiler, words[2], ctx))


def compile_for(compiler, words, ctx, generic):
    if len(words) != 5 or any(w.literal is None for w in words[1:]):
        return None
    return for_loop(compiler, generic, _body(compiler, words[1], ctx),
                    _cond(compiler, words[2], ctx), words[2].literal,
                    _body(compiler, words[3], ctx), _body(compiler, words[4], ctx))


def compile_lmap(compiler, words, ctx, generic):
    return compile_foreach(compiler, words, ctx, generic, "lmap")


def compile_foreach(compiler, words, ctx, generic, kind="foreach"):
    """foreach (and lmap, which collects the body results)."""
    collect = kind == "lmap"
    n = len(words)
    if n < 4 or n % 2 != 0 or words[-1].literal is None:
        return None
    varlists = []
    lists = []
    for k in range(1, n - 1, 2):
        vw = words[k]
        if vw.literal is None:
            return None
        try:
            names = [to_str(x) for x in to_list(vw.literal)]
        except TclError:
            return None
        if not names:
            return None
        for nm in names:
            if "(" in nm or "::" in nm:
                return None
        varlists.append(names)
        lists.append(compiler.word_getter(words[k + 1], ctx))
    interp = compiler.interp
    write_var = interp.write_var
    bw = words[-1]
    if ctx.in_proc:
        body = _body(compiler, bw, ctx)
        unit = False
    else:
        body = compiler.compile_script(bw.literal, 0, False)
        unit = True
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    in_proc = ctx.in_proc

    def var_error(e, nm):
        # tclsh names the loop variable only outside procs (its bytecode does not)
        return e if in_proc else loop_var_error(e, kind, nm)

    # fast path: one loop variable is set in its cell directly
    single = len(varlists) == 1 and len(varlists[0]) == 1

    def run_body(f):
        try:
            return body(f)
        except TclError as e:
            if unit:
                e.errorinfo += f'\n    ("{kind}" body line {e.line})'
                e.logged = False
            raise
        except TclControl as e:
            return interp.control_signal(e)

    if single and in_proc and not collect:
        return foreach_loop(compiler, generic, varlists[0][0], lists[0], body)
    if single:
        name = varlists[0][0]
        lg = lists[0]

        def foreach1(f):
            if EPOCH[0] != ep:
                return generic(f)
            items = to_list(lg(f))
            out = [] if collect else None
            for x in items:
                c = f.vars.get(name)
                if c is not None and c.arr is None:
                    c.value = x
                else:
                    try:
                        write_var(f, name, x)
                    except TclError as e:
                        raise var_error(e, name)
                r = run_body(f)
                if r.__class__ is not Sig:
                    if collect:
                        out.append(r)
                elif r is not CONTINUE:
                    return loop_exit(r, TclList(out) if collect else "")
                r = None
            return TclList(out) if collect else ""
        return foreach1

    def foreachn(f):
        if EPOCH[0] != ep:
            return generic(f)
        vals = [to_list(g(f)) for g in lists]
        out = [] if collect else None
        rounds = 0
        for names, items in zip(varlists, vals):
            k = (len(items) + len(names) - 1) // len(names)
            rounds = max(rounds, k)
        for r_i in range(rounds):
            for names, items in zip(varlists, vals):
                for j, nm in enumerate(names):
                    idx = r_i * len(names) + j
                    try:
                        write_var(f, nm, items[idx] if idx < len(items) else "")
                    except TclError as e:
                        raise var_error(e, nm)
            r = run_body(f)
            if r.__class__ is not Sig:
                if collect:
                    out.append(r)
            elif r is not CONTINUE:
                return loop_exit(r, TclList(out) if collect else "")
            r = None
        return TclList(out) if collect else ""
    return foreachn


def compile_catch(compiler, words, ctx, generic):
    if len(words) not in (2, 3, 4):
        return None
    if len(words) > 2 and not ctx.in_proc:
        return None         # Tcl compiles it only where it has local variables
    for w in words[2:]:
        if w.literal is None or "::" in w.literal or "(" in w.literal:
            return None
    body = _body(compiler, words[1], ctx)
    if words[1].literal is None:
        # a script from a substitution runs as its own unit; the catch
        # command itself is then logged before the error is caught (as
        # Tcl's compiled catch does)
        text, line = compiler.current
        dyn = body

        def body(f):
            try:
                return dyn(f)
            except TclError as e:
                if not e.logged:
                    log_error(e, text, line)
                raise
    rvar = words[2].literal if len(words) > 2 else None
    ovar = words[3].literal if len(words) > 3 else None
    interp = compiler.interp
    EPOCH = compiler.epoch
    ep = EPOCH[0]

    def catch(f):
        if EPOCH[0] != ep:
            return generic(f)
        depth = interp.depth
        try:
            r = body(f)
        except TclError as e:
            interp.depth = depth
            return catch_result(interp, f, e, rvar, ovar)
        except TclControl as e:
            return catch_result(interp, f, interp.control_signal(e), rvar, ovar)
        return catch_result(interp, f, r, rvar, ovar)
    return catch


def compile_switch(compiler, words, ctx, generic):
    """switch with literal patterns and bodies (-exact, -glob, -nocase, --)."""
    i = 1
    n = len(words)
    mode = "-exact"
    nocase = False
    dashdash = False
    while i < n:
        w = words[i].literal
        if w is None or not w.startswith("-"):
            break
        if w == "--":
            dashdash = True
            i += 1
            break
        if w in ("-exact", "-glob"):
            mode = w
        elif w == "-nocase":
            nocase = True
        else:
            return None
        i += 1
    if n - i < 2:
        return None
    sg = compiler.word_getter(words[i], ctx)
    i += 1
    arms = []           # (pattern, body word text, position in src)
    if n - i == 1:
        w = words[i]
        if w.literal is None or not w.braced:
            return None
        pos = []
        try:
            items = parse_list(w.literal, pos)
        except TclError:
            return None
        for k in range(0, len(items) - 1, 2):
            arms.append((items[k], items[k + 1], w.pos + pos[k + 1]))
        if len(items) % 2 or not items:
            return None
    else:
        # tclsh compiles arms given as separate words only after "--"
        # (otherwise an arm's error names it: ("a" arm line 1))
        rest = words[i:]
        if len(rest) % 2 or not dashdash:
            return None
        for k in range(0, len(rest), 2):
            if rest[k].literal is None or rest[k + 1].literal is None:
                return None
            arms.append((rest[k].literal, rest[k + 1].literal, rest[k + 1].pos))
    if not arms or arms[-1][1] == "-":
        return None
    bodies = []
    for pat, body, pos in arms:
        if body == "-":
            bodies.append(None)
        else:
            b = ctx.line_of(pos) - 1
            bodies.append(compiler.compile_script(body, b, ctx.in_proc))
    # fall-through: an arm whose body is "-" runs the next real body
    for k in range(len(bodies) - 2, -1, -1):
        if bodies[k] is None:
            bodies[k] = bodies[k + 1]
    pats = [a[0] for a in arms]
    has_default = pats[-1] == "default"
    EPOCH = compiler.epoch
    ep = EPOCH[0]
    if mode == "-exact" and not nocase:
        table = {}
        for k, p in enumerate(pats):
            if has_default and k == len(pats) - 1:
                break
            table.setdefault(p, bodies[k])
        default = bodies[-1] if has_default else None

        def switch_exact(f):
            if EPOCH[0] != ep:
                return generic(f)
            s = sg(f)
            if s.__class__ is not str:
                s = to_str(s)
            b = table.get(s, default)
            if b is None:
                return ""
            return b(f)
        return switch_exact

    def switch_match(f):
        if EPOCH[0] != ep:
            return generic(f)
        s = to_str(sg(f))
        for k, p in enumerate(pats):
            if has_default and k == len(pats) - 1:
                return bodies[k](f)
            if mode == "-glob":
                hit = string_match(p, s, nocase)
            else:
                hit = p.lower() == s.lower()
            if hit:
                return bodies[k](f)
        return ""
    return switch_match


def compile_try(compiler, words, ctx, generic):
    """try with literal handler words: bodies compiled in the enclosing unit."""
    if len(words) < 2 or any(w.literal is None for w in words[1:]):
        return None
    try:
        body, handlers, fin = parse_try([w.literal for w in words])
    except TclError:
        return None         # the normal call reports the error when run
    if not ctx.in_proc and any(vars_ for _, _, vars_, _ in handlers):
        return None         # as Tcl's: handler variables need a proc's local slots
    interp = compiler.interp
    run_body = _body(compiler, words[body], ctx)
    hs = [(kw, what, vars_, None if words[k].literal == "-" else
           _body(compiler, words[k], ctx))
          for kw, what, vars_, k in handlers]
    run_fin = None if fin is None else _body(compiler, words[fin], ctx)
    EPOCH = compiler.epoch
    ep = EPOCH[0]

    def try_(f):
        if EPOCH[0] != ep:
            return generic(f)
        return run_try(interp, f, run_body, hs, run_fin)
    return try_
