"""The commonest counted loop compiled to Python source:

    for {set i 0} {$i < N} {incr i} { if {EXPR} {CMD} }

with EXPR a tree rqs.tcl.expr_gen made into source.  The loop is
compile_control._for_counted's, with the `if` condition's lines written
into the loop (no call per round) and a body `incr v ?K?` done in place as
compile_vars' incr closure does it; everything else (a string or traced
variable, a redefined command, signals, errors and their logging) goes
the same way as in _for_counted.  One source per shape, compiled once.
"""

from rqs.tcl.arith import shimmer, truth
from rqs.tcl.errors import TclControl, TclError
from rqs.tcl.execute import CONTINUE, Sig, log_error, loop_exit, step_exit
from rqs.tcl.state import Var

_TEMPLATE = """
def factory(EPOCH, ep, generic, start, cond, bc, bt, bl, ib, ibt, ibl, sc, st_, sl,
            cname, limit, sname, amount, same, iname, ik, interp, read_var{params}):
    def for_counted_gen(f):
        if EPOCH[0] != ep:
            return generic(f)
        r = start(f)
        if r.__class__ is Sig:
            return r
        d = f.vars
        cell = d.get(cname)
        v = cell.value if cell is not None and cell.__class__ is Var else None
        if v.__class__ is int:
            if not v < limit:
                return ""
        elif not cond(f):
            return ""
        while True:
            try:
                if EPOCH[0] != ep:
                    r = bc(f)
                else:
{cond}
                    if {atom}:
{body}
                    else:
                        r = ""
            except TclError as e:
                if not e.logged:
                    log_error(e, bt, bl)
                raise
            except TclControl as e:
                r = interp.control_signal(e)
            if r.__class__ is Sig and r is not CONTINUE:
                return loop_exit(r)
            r = None
            cell = d.get(sname)
            v = None
            if cell is not None and cell.__class__ is Var and EPOCH[0] == ep:
                v = cell.value
                if v.__class__ is int:
                    v += amount
                    cell.value = v
                    if same:
                        if v < limit:
                            continue
                        return ""
                else:
                    v = None
            if v is None:
                try:
                    r = sc(f)
                except TclError as e:
                    if not e.logged:
                        log_error(e, st_, sl)
                    raise
                if r.__class__ is Sig:
                    return step_exit(r)
                r = None
            cell = d.get(cname)
            v = cell.value if cell is not None and cell.__class__ is Var else None
            if v.__class__ is int:
                if not v < limit:
                    return ""
            elif not cond(f):
                return ""
    return for_counted_gen
"""

# the body command called (its errors logged as if1_single logs them)
_CALL_BODY = """\
try:
    r = ib(f)
except TclError as e:
    if not e.logged:
        log_error(e, ibt, ibl)
    raise"""

# the body `incr v K` as compile_vars' incr closure does it, else the call
_INCR_BODY = """\
cell = d.get(iname)
v = cell.value if cell is not None else None
if v.__class__ is int:
    r = v + ik
    cell.value = r
else:
""" + "\n".join("    " + x for x in _CALL_BODY.split("\n"))

_FACTORIES = {}


def _indent(text, n):
    return "\n".join(" " * n + x for x in text.split("\n"))


def counted_if_loop(interp, EPOCH, generic, start, cond, bsingle, ssingle, counted, if_parts):
    """The generated loop for a body that is one `if` whose condition came
    from expr_gen, else None."""
    ic, ib, ibt, ibl = if_parts
    parts = getattr(ic, "gen_parts", None)
    if parts is None:
        return None
    lines, atom, values = parts
    bc, bt, bl = bsingle
    sc, st_, sl = ssingle
    cname, limit, sname, amount = counted
    inc = getattr(ib, "incr_const", None)
    iname, ik = inc if inc is not None else (None, None)
    params = "".join(f", p{i}" for i in range(len(values)))
    src = _TEMPLATE.format(params=params, atom=atom,
                           cond=_indent("\n".join(x.strip("\n") for x in lines), 12)
                           if lines else " " * 20 + "pass",
                           body=_indent(_INCR_BODY if inc is not None else _CALL_BODY, 24))
    fac = _FACTORIES.get(src)
    if fac is None:
        env = {"Sig": Sig, "Var": Var, "TclError": TclError, "TclControl": TclControl,
               "CONTINUE": CONTINUE, "log_error": log_error, "loop_exit": loop_exit,
               "step_exit": step_exit, "shimmer": shimmer, "truth": truth}
        exec(src, env)
        fac = _FACTORIES[src] = env["factory"]
    return fac(EPOCH, EPOCH[0], generic, start, cond, bc, bt, bl, ib, ibt, ibl, sc, st_, sl,
               cname, limit, sname, amount, cname == sname, iname, ik, interp,
               interp.read_var, *values)
