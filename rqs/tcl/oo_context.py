"""`self`, `next` and `nextto` (cf. tclOOBasic.c of Tcl 8.6): the commands
of ::oo::Helpers, which read the call context of the method frame they
run in.
"""

from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.oo_call import invoke
from rqs.tcl.oo_chain import render_chain
from rqs.tcl.oo_model import MethodFrame, get_class
from rqs.tcl.values import make_list, to_str


def method_frame(interp, what):
    """The current method frame, or the error `WHAT may only be called from
    inside a method`."""
    f = interp.frame
    if f.__class__ is not MethodFrame:
        raise TclError(f"{what} may only be called from inside a method",
                       "TCL OO CONTEXT_REQUIRED")
    return f


def current_object(interp, what="self"):
    return method_frame(interp, what).oo[0].obj


def cmd_self(interp, argv):
    f = method_frame(interp, "self")
    ctx, index = f.oo
    obj = ctx.obj
    if len(argv) == 1:
        return obj.name()
    if len(argv) > 2:
        raise wrong_args("self subcommand")
    sub = get_index(to_str(argv[1]), ["call", "caller", "class", "filter", "method",
                                      "namespace", "next", "object", "target"],
                    "subcommand")
    m, is_filter, decl = ctx.chain[index]
    if sub == "object":
        return obj.name()
    if sub == "namespace":
        return obj.ns.name
    if sub == "method":
        if ctx.special:
            return ctx.special
        return m.name
    if sub == "class":
        d = m.declarer
        if not m.on_class:
            raise TclError("method not defined by a class", "TCL OO UNMATCHED_CONTEXT")
        return d.name()
    if sub == "caller":
        up = f.up                   # the calling frame must be a method's
        if up.__class__ is not MethodFrame or not up.is_proc:
            raise TclError("caller is not an object", "TCL OO CONTEXT_REQUIRED")
        uctx, uidx = up.oo
        um = uctx.chain[uidx][0]
        return make_list([_declarer_name(uctx, um), uctx.obj.name(),
                          uctx.special or um.name])
    if sub == "next":
        if index + 1 >= len(ctx.chain):
            return ""
        nm = ctx.chain[index + 1][0]
        return make_list([_declarer_name(ctx, nm), ctx.special or nm.name])
    if sub == "filter":
        if not is_filter:
            raise TclError("not inside a filtering context", "TCL OO UNMATCHED_CONTEXT")
        kind = "object" if decl is None else "class"
        return make_list([obj.name() if decl is None else decl.name(), kind, m.name])
    if sub == "target":
        if not is_filter:
            raise TclError("not inside a filtering context", "TCL OO UNMATCHED_CONTEXT")
        for e in ctx.chain[ctx.nfilters:]:
            return make_list([_declarer_name(ctx, e[0]), e[0].name])
        return ""
    # call
    return make_list([render_chain(ctx), index])


def _declarer_name(ctx, m):
    return m.declarer.name()


def _next_error(ctx):
    what = "constructor" if ctx.special == "<constructor>" else \
        "destructor" if ctx.special == "<destructor>" else "method"
    return TclError(f"no next {what} implementation", "TCL OO NOTHING_NEXT")


def cmd_next(interp, argv):
    f = method_frame(interp, "next")
    ctx, index = f.oo
    if index + 1 >= len(ctx.chain):
        raise _next_error(ctx)
    return invoke(interp, ctx, index + 1, argv, 1)


def cmd_nextto(interp, argv):
    f = method_frame(interp, "nextto")
    ctx, index = f.oo
    if len(argv) < 2:
        raise wrong_args("nextto class ?arg...?")
    cname = to_str(argv[1])
    cls = get_class(interp, cname)
    for i in range(index + 1, len(ctx.chain)):
        m = ctx.chain[i][0]
        if m.declarer is cls:
            return invoke(interp, ctx, i, argv, 2)
    what = "constructor" if ctx.special == "<constructor>" else \
        "destructor" if ctx.special == "<destructor>" else "method"
    for i in range(0, index + 1):
        if ctx.chain[i][0].declarer is cls:
            raise TclError(f'{what} implementation by "{cname}" not reachable from here',
                           "TCL OO CLASS_NOT_REACHABLE")
    raise TclError(f'{what} has no non-filter implementation by "{cname}"',
                   "TCL OO CLASS_NOT_THERE")
