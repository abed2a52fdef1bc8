"""TclOO method invocation (cf. tclOOMethod.c of Tcl 8.6): an object's
command and its `my`, running one entry of a call chain -- a Tcl body, a
forward or a core method.

A method body runs as a proc body (rqs.tcl.cmd_proc.run_body compiles and
runs it; Proc binds its arguments) in a MethodFrame: a proc frame in the
object's namespace that knows its call context, for `self`, `next` and
`my` (rqs.tcl.oo_context).
"""

from rqs.tcl.cmd_proc import Proc, _parse_params, proc_signal
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.compile import Unit
from rqs.tcl.errors import TclControl, TclError
from rqs.tcl.execute import RETURN, Sig
from rqs.tcl.errorstack import note_call
from rqs.tcl.oo_chain import get_context, method_names, unknown_chain
from rqs.tcl.oo_leaf import MISSING
from rqs.tcl.oo_model import Method, MethodFrame, is_public_name
from rqs.tcl.state import Var, new_var
from rqs.tcl.values import make_list, quote_element, to_str


def call_method(interp, obj, name, argv, skip, public):
    """Call method `name` of obj; its arguments are argv[skip:]."""
    ctx = get_context(obj, name, public)
    if ctx is None:         # not even an `unknown` method (deleted by the user)
        raise TclError(f'impossible to invoke method "{name}": no defined method or unknown '
                       f'method', make_list(["TCL", "LOOKUP", "METHOD", name]))
    if ctx.unknown:
        skip -= 1
    return invoke(interp, ctx, 0, argv, skip)


def call_unknown(interp, obj, argv, public):
    """The object command (or `my`) without a method name."""
    ctx = unknown_chain(obj, public)
    if ctx is None:
        raise wrong_args(f"{to_str(argv[0])} method ?arg ...?")
    return invoke(interp, ctx, 0, argv, 1)


def invoke(interp, ctx, index, argv, skip):
    """Run entry `index` of the chain (a filter sets the object's filter
    state for its duration, as TclOOInvokeContext does)."""
    m, is_filter, _ = ctx.chain[index]
    obj = ctx.obj
    was = obj.filtering
    if was is is_filter:
        return _run(interp, ctx, index, m, argv, skip)
    obj.filtering = is_filter
    try:
        return _run(interp, ctx, index, m, argv, skip)
    finally:
        obj.filtering = was


def _run(interp, ctx, index, m, argv, skip):
    kind = m.kind
    if kind == "method":
        return run_body_method(interp, ctx, index, m, argv, skip)
    if kind == "forward":
        return run_forward(interp, ctx, m, argv, skip)
    return m.func(interp, ctx, index, argv, skip)


def call_usage(argv, skip):
    """The words that called a method, as tclsh's wrong # args message shows
    them (not quoted)."""
    return " ".join(to_str(a) for a in argv[:skip])


def method_usage(proc, argv, skip):
    parts = [call_usage(argv, skip)]
    for nm, d in proc.fixed:        # quoted as Proc.usage quotes them
        parts.append(quote_element(nm if d is None else f"?{nm}?", True))
    if proc.has_args:
        parts.append("?arg ...?")
    return " ".join(parts)


def _method_where(frame):
    """An error trace's line for a method body: `(class "C" method "m"`."""
    ctx, index = frame.oo
    m = ctx.chain[index][0]
    d = m.declarer.name()
    if ctx.special == "<constructor>":
        return f'(class "{d}" constructor'
    if ctx.special == "<destructor>":
        return f'(class "{d}" destructor'
    return f'({"class" if m.on_class else "object"} "{d}" method "{m.name}"'


_new = object.__new__


def run_body_method(interp, ctx, index, m, argv, skip, declared=None):
    """A method with a Tcl body: its arguments bound in a MethodFrame, the
    variables its declarer declares (`declared`, looked up when None)
    linked there, then run as a proc body -- the protocol of
    rqs.tcl.cmd_proc.run_body, kept inline here as Proc.call keeps it (a
    Python call and a Var constructor call less per method call)."""
    proc = m.proc
    code = proc.code
    if code is None or code.epoch != proc.epoch[0]:
        ep = proc.epoch[0]
        code = proc.code = Unit(proc.compiler.compile_script(proc.body, 0, True, tail=True), ep)
    caller = interp.frame
    names = proc.simple_names
    n = len(argv) - skip
    if names is not None and n == len(names):
        if n == 1:
            a = _new(Var)
            a.value = argv[skip]
            a.arr = a.ns = None
            a.links = 0
            vars_ = {names[0]: a}
        elif n == 0:
            vars_ = {}
        else:
            vars_ = {nm: new_var(v) for nm, v in zip(names, argv[skip:])}
    else:
        if n < proc.nreq or (n > len(proc.fixed) and not proc.has_args):
            raise wrong_args(method_usage(proc, argv, skip))
        vars_ = proc.bind([None] + list(argv[skip:]))
    ns = ctx.obj.ns
    # built as state.new_frame builds a Frame (no class call), with the context
    frame = _new(MethodFrame)
    frame.vars = vars_
    frame.ns = ns
    frame.level = caller.level + 1
    frame.up = caller
    frame.is_proc = True
    frame.argv = argv
    frame.proc = proc
    frame.lam = None
    frame.links = False
    frame.oo = (ctx, index)
    if declared is None:
        declared = m.declarer.c_variables if m.on_class else m.declarer.variables
    # the declared variables are linked as `variable` links a name, and
    # unlinked below rather than by Frame.drop_links (which would cost a
    # third of the call), unless the body linked more names itself
    if declared:
        nsvars = ns.vars
        for name in declared:
            if name not in vars_:
                cell = nsvars.get(name)
                if cell is None:
                    cell = nsvars[name] = new_var(None)
                    cell.ns = ns
                vars_[name] = cell
                cell.links += 1
    depth = interp.depth = interp.depth + 1
    if depth > interp.max_nesting:
        interp.depth -= 1
        if declared:
            _unlink(vars_, declared, nsvars)
        raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
    interp.frame = frame
    try:
        r = code.run(frame)
    except TclError as e:
        e.errorinfo += f"\n    {_method_where(frame)} line {e.line})"
        e.logged = False
        note_call(e, argv)              # its error stack (rqs.tcl.errorstack)
        raise
    except TclControl as e:
        r = interp.control_signal(e)
    finally:
        interp.frame = caller
        interp.depth -= 1
        if frame.links:
            frame.drop_links()
        elif declared:
            _unlink(vars_, declared, nsvars)
    if r.__class__ is Sig:
        if r is RETURN:
            ret = interp.ret
            if ret[1] == 0 and ret[2] == 1:
                return ret[0]
        return proc_signal(interp, r, argv)
    return r


def _unlink(vars_, declared, nsvars):
    """The end of a method call's links to its declared variables."""
    for name in declared:
        cell = vars_.get(name)
        # (a parameter of that name is a local: ns None, not linked)
        if cell is not None and cell.ns is not None:
            cell.links -= 1
            # (a traced cell stays: its value is not read, which would run
            # its read traces)
            if cell.links <= 0 and not cell.traced and cell.value is None \
                    and cell.arr is None and nsvars.get(name) is cell:
                del nsvars[name]        # undefined and unlinked: gone, as in Tcl


def call_leaf(interp, fast, argv):
    """A call of a leaf method (rqs.tcl.oo_leaf) from the object command's
    cache entry `fast`: its frame and argument variables reused, each object
    variable it uses checked to be the namespace's and untraced; any doubt
    (the frame in use, a recompiled body, a changed variable) takes the
    ordinary call.  The body runs no command, so there is no nesting to
    count and no signal to expect: only errors to trace, as run_body does."""
    f = fast[3]
    code = f.proc.code
    if code is not f.code or f.up is not None or f.compiled[0] != f.epoch or \
            len(argv) != f.argc:
        if code is not None and code.epoch == f.epoch:
            f.code = code               # compiled (by an ordinary call) in its epoch
        return run_body_method(interp, fast[0], 0, fast[1], argv, 2, fast[2])
    nsvars = f.nsvars
    for name, cell in f.shared:
        c = nsvars.get(name)
        if c is not cell or c.traced:
            _leaf_rebind(f)
            return run_body_method(interp, fast[0], 0, fast[1], argv, 2, fast[2])
    cells = f.cells
    if len(cells) == 1:
        cells[0].value = argv[2]
    else:
        for c, v in zip(cells, argv[2:]):
            c.value = v
    caller = interp.frame
    f.level = caller.level + 1
    f.up = caller
    f.argv = argv
    interp.frame = f
    try:
        return code.run(f)
    except TclError as e:
        e.errorinfo += f"\n    {_method_where(f)} line {e.line})"
        e.logged = False
        note_call(e, argv)
        raise
    finally:
        interp.frame = caller
        f.up = f.argv = None
        for c in cells:
            c.value = None              # (the arguments are not kept alive)
        for name, c in f.shared:
            if c.value is None and c.arr is None and c.links <= 0 and nsvars.get(name) is c:
                del nsvars[name]        # undefined and unlinked: gone, as in Tcl


def _leaf_rebind(f):
    """A leaf frame takes the namespace's present cells of the variables its
    body uses (after an unset or a trace); the call that noticed goes the
    ordinary way, which makes a missing one."""
    nsvars = f.nsvars
    shared = []
    for name, _ in f.shared:
        c = nsvars.get(name)
        if c is None:
            f.vars.pop(name, None)
            shared.append((name, MISSING))
        else:
            f.vars[name] = c
            shared.append((name, c))
    f.shared = shared


def run_forward(interp, ctx, m, argv, skip):
    """A forwarded method: its prefix, resolved in the object's namespace."""
    prefix = list(m.prefix)
    cmdname = to_str(prefix[0])
    cmd = interp.lookup_command(cmdname, ctx.obj.ns)
    full = prefix + list(argv[skip:])
    if cmd is None:
        return interp.unknown(full)
    return interp.invoke(cmd, full)


def make_body_method(interp, name, params, body, declarer, public=None, on_class=True):
    m = Method(name, is_public_name(name) if public is None else public, "method", declarer,
               on_class)
    m.params = to_str(params)
    m.body = to_str(body)
    m.proc = Proc(interp, name, _parse_params(params), m.body, declarer.ns)
    return m


def unknown_method_error(obj, name, public=True):
    """Tcl's message: the methods a caller from outside (public) or inside could call."""
    names = method_names(obj, public=public)
    if not names:
        return TclError(f'object "{obj.name()}" has no visible methods',
                        f"TCL LOOKUP METHOD {name}")
    return TclError(f'unknown method "{name}": must be {_or_list(names)}',
                    make_list(["TCL", "LOOKUP", "METHOD", name]))


def _or_list(names):
    if len(names) == 1:
        return names[0]
    return ", ".join(names[:-1]) + " or " + names[-1]


def object_command(obj, public=True):
    """The command of obj, or (public False) its `my`: a method call from
    inside, where unexported methods are visible too."""
    oo = obj.oo
    cache = obj.fast if public else obj.fast_my     # (cleared, never replaced)

    def objcmd(interp, argv):
        if len(argv) < 2:
            return call_unknown(interp, obj, argv, public)
        name = argv[1]
        if name.__class__ is not str:
            name = to_str(name)
        # the common case: a cached chain that starts with a body method
        # (no filters: a filter would come first)
        if obj.chain_epoch == oo.epoch:
            fast = cache.get(name)
            if fast is not None:
                f = fast[3]
                if f is not None:
                    # call_leaf's common case, inline: one argument at most, the
                    # frame free, its body's code of its epoch, one object
                    # variable or none, that cell the namespace's and untraced
                    code = f.proc.code
                    shared = f.shared
                    if code is f.code and f.up is None and f.compiled[0] == f.epoch and \
                            len(argv) == f.argc and len(argv) < 4 and len(shared) < 2:
                        nsvars = f.nsvars
                        if shared:
                            sname, cell = shared[0]
                            c = nsvars.get(sname)
                            if c is not cell or c.traced:
                                return call_leaf(interp, fast, argv)
                        cells = f.cells
                        if cells:
                            c = cells[0]
                            c.value = argv[2]
                        caller = interp.frame
                        f.level = caller.level + 1
                        f.up = caller
                        f.argv = argv
                        interp.frame = f
                        try:
                            return code.run(f)
                        except TclError as e:
                            e.errorinfo += f"\n    {_method_where(f)} line {e.line})"
                            e.logged = False
                            note_call(e, argv)
                            raise
                        finally:
                            interp.frame = caller
                            f.up = f.argv = None
                            if cells:
                                c.value = None
                            if shared and cell.value is None and cell.arr is None and \
                                    cell.links <= 0 and nsvars.get(sname) is cell:
                                del nsvars[sname]
                    return call_leaf(interp, fast, argv)
                # a body method: run_body_method with what it reads per
                # call worked out once per cache entry (oo_chain._fast_entry):
                # the context pair, the declared names that are no parameter,
                # the argv length that binds by position alone
                ctx, m, declared, _, pair, proc, links, argc, vname = fast
                code = proc.code
                if len(argv) != argc or code is None or code.epoch != proc.epoch[0]:
                    return run_body_method(interp, ctx, 0, m, argv, 2, declared)
                caller = interp.frame
                if argc == 3:
                    a = _new(Var)
                    a.value = argv[2]
                    a.arr = a.ns = None
                    a.links = 0
                    vars_ = {proc.simple_names[0]: a}
                elif argc == 2:
                    vars_ = {}
                else:
                    vars_ = {nm: new_var(v) for nm, v in zip(proc.simple_names, argv[2:])}
                ns = ctx.obj.ns
                frame = _new(MethodFrame)
                frame.vars = vars_
                frame.ns = ns
                frame.level = caller.level + 1
                frame.up = caller
                frame.is_proc = True
                frame.argv = argv
                frame.proc = proc
                frame.lam = None
                frame.links = False
                frame.oo = pair
                cell = None
                if vname is not None:       # one name to link, the common case
                    nsvars = ns.vars
                    cell = nsvars.get(vname)
                    if cell is None:
                        cell = nsvars[vname] = new_var(None)
                        cell.ns = ns
                    vars_[vname] = cell
                    cell.links += 1
                elif links:                 # several (unlinked by _unlink)
                    nsvars = ns.vars
                    for nm in links:
                        c = nsvars.get(nm)
                        if c is None:
                            c = nsvars[nm] = new_var(None)
                            c.ns = ns
                        vars_[nm] = c
                        c.links += 1
                depth = interp.depth = interp.depth + 1
                if depth > interp.max_nesting:
                    interp.depth -= 1
                    if links:
                        _unlink(vars_, links, nsvars)
                    raise TclError("too many nested evaluations (infinite loop?)",
                                   "TCL LIMIT STACK")
                interp.frame = frame
                try:
                    r = code.run(frame)
                except TclError as e:
                    e.errorinfo += f"\n    {_method_where(frame)} line {e.line})"
                    e.logged = False
                    note_call(e, argv)
                    raise
                except TclControl as e:
                    r = interp.control_signal(e)
                finally:
                    interp.frame = caller
                    interp.depth -= 1
                    if frame.links:
                        frame.drop_links()
                    elif cell is not None and vars_.get(vname) is cell and cell.ns is not None:
                        # _unlink's work for one declared name, inline (its common case)
                        cell.links -= 1
                        if cell.links <= 0 and not cell.traced and cell.value is None \
                                and cell.arr is None and nsvars.get(vname) is cell:
                            del nsvars[vname]
                    elif links:
                        _unlink(vars_, links, nsvars)
                if r.__class__ is Sig:
                    if r is RETURN:
                        ret = interp.ret
                        if ret[1] == 0 and ret[2] == 1:
                            return ret[0]
                    return proc_signal(interp, r, argv)
                return r
        return call_method(interp, obj, name, argv, 2, public)
    objcmd.oo_object = obj if public else None
    return objcmd


def my_command(obj):
    return object_command(obj, False)
