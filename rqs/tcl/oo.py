"""TclOO (cf. tclOO.c, tclOOBasic.c of Tcl 8.6): oo::object's and
oo::class's core methods, and the installation of the `::oo` namespace.

The object system is in the oo_* modules, each of one concern, imported
one way (oo -> oo_life -> oo_call -> oo_chain -> oo_model; oo_context
beside oo_life): oo_model (the records), oo_chain (call chains), oo_call
(invocation), oo_context (`self`, `next`, `nextto`), oo_life (creation,
destruction, oo::copy).  The definition commands are in rqs.tcl.oo_define,
introspection in rqs.tcl.oo_info.
"""

from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.oo_call import call_usage, my_command, object_command, unknown_method_error
from rqs.tcl.oo_context import cmd_next, cmd_nextto, cmd_self
from rqs.tcl.oo_life import cmd_copy, destroy, new_object
from rqs.tcl.oo_model import OO, Class, Method, get_object, get_oo, is_public_name
from rqs.tcl.state import Frame, Var
from rqs.tcl.values import concat, to_str


def core_method(declarer, name, func, public=None):
    m = Method(name, is_public_name(name) if public is None else public, "core", declarer)
    m.func = func
    declarer.c_methods.put(name, m)
    return m


def _m_destroy(interp, ctx, index, argv, skip):
    if len(argv) != skip:
        raise wrong_args(call_usage(argv, skip))
    return destroy(interp, ctx.obj)


def _m_eval(interp, ctx, index, argv, skip):
    obj = ctx.obj
    args = argv[skip:]
    if not args:
        raise wrong_args(call_usage(argv, skip) + " ?arg ...?")
    script = to_str(args[0]) if len(args) == 1 else concat(args)
    caller = interp.frame
    # a namespace frame, not a method's: `self` and `next` are not there
    frame = Frame(obj.ns.vars, obj.ns, caller.level, caller, False, argv)
    try:
        return interp.eval_unit(script, frame)
    except TclError as e:
        e.errorinfo += f'\n    (in "{obj.name()} eval" script line {e.line})'
        e.logged = False
        raise


def _m_unknown(interp, ctx, index, argv, skip):
    if len(argv) <= skip:
        raise wrong_args(call_usage(argv, skip) + " method ?arg ...?")
    name = to_str(argv[skip])
    raise unknown_method_error(ctx.obj, name, ctx.public)


def link_object_var(interp, obj, frame, name):
    """`my variable name` / `variable` declared names: link name in frame to
    the object's variable."""
    if "::" in name:
        raise TclError(f'variable name "{name}" illegal: must not contain namespace '
                       f'separator', "TCL UPVAR INVERTED")
    if "(" in name and name.endswith(")"):
        raise TclError(f"can't define \"{name}\": name refers to an element in an array",
                       "TCL UPVAR LOCAL_ELEMENT")
    nsvars = obj.ns.vars
    cell = nsvars.get(name)
    if cell is None:
        cell = nsvars[name] = Var()
        cell.ns = obj.ns
    if frame.is_proc:
        old = frame.vars.get(name)
        if old is cell:
            return
        frame.vars[name] = cell
        frame.links = True
        cell.links += 1
        if old is not None and old.ns is not None:
            old.links -= 1


def _m_variable(interp, ctx, index, argv, skip):
    f = interp.frame
    for a in argv[skip:]:
        link_object_var(interp, ctx.obj, f, to_str(a))
    return ""


def _m_varname(interp, ctx, index, argv, skip):
    if len(argv) != skip + 1:
        raise wrong_args(call_usage(argv, skip) + " varName")
    name = to_str(argv[skip])
    ns = ctx.obj.ns
    base = name.split("(", 1)[0]
    if base not in ns.vars:
        c = ns.vars[base] = Var()
        c.ns = ns
    return ns.qualify(name)


def _m_cloned(interp, ctx, index, argv, skip):
    if len(argv) != skip + 1:
        raise wrong_args(call_usage(argv, skip) + " originObject")
    src = get_object(interp, to_str(argv[skip]))
    dst = ctx.obj.ns
    for k, c in src.ns.vars.items():
        if not c.defined():
            continue
        n = dst.vars.get(k)
        if n is None:
            n = dst.vars[k] = Var()
            n.ns = dst
        n.value = c.value
        n.arr = dict(c.arr) if c.arr is not None else None
    return ""


def _instantiating(ctx):
    """The class a create/new method makes an instance of."""
    cls = ctx.obj
    if not cls.is_class():
        raise TclError(f'object "{cls.name()}" is not a class', "TCL OO INSTANTIATE_NONCLASS")
    return cls


def _m_create(interp, ctx, index, argv, skip):
    cls = _instantiating(ctx)
    if len(argv) < skip + 1:
        raise wrong_args(call_usage(argv, skip) + " objectName ?arg ...?")
    name = to_str(argv[skip])
    if name == "":
        raise TclError("object name must not be empty", "TCL OO EMPTY_NAME")
    return new_object(interp, cls, name, None, argv[skip + 1:], argv, skip + 1).name()


def _m_new(interp, ctx, index, argv, skip):
    return new_object(interp, _instantiating(ctx), None, None, argv[skip:], argv, skip).name()


def _m_create_ns(interp, ctx, index, argv, skip):
    if len(argv) < skip + 2:
        raise wrong_args(call_usage(argv, skip) + " objectName namespaceName ?arg ...?")
    name = to_str(argv[skip])
    nsname = to_str(argv[skip + 1])
    return new_object(interp, _instantiating(ctx), name or None, nsname or None,
                      argv[skip + 2:], argv,
                      skip + 2).name()


def _class_ctor(interp, ctx, index, argv, skip):
    """oo::class's constructor: an optional definition script."""
    args = argv[skip:]
    if len(args) > 1:
        raise wrong_args(call_usage(argv, skip) + " ?definitionScript?")
    if args:
        get_oo(interp).define(interp, ctx.obj, to_str(args[0]), False)
    return ""


def install(interp):
    """Create ::oo: oo::object, oo::class, oo::Helpers and oo::copy
    (rqs.tcl.oo_define.install calls this, then adds the definition commands)."""
    oo = interp.assoc["oo"] = OO(interp)
    helpers = interp.find_namespace("::oo::Helpers", interp.global_ns, create=True)
    for nm, fn in (("self", cmd_self), ("next", cmd_next), ("nextto", cmd_nextto)):
        interp.add_command("::oo::Helpers::" + nm, fn)
    oo.helpers = helpers
    obj = oo.object = new_object(interp, None, "::oo::object")
    cls = Class(oo, None, None)
    # oo::class: an instance of itself and a subclass of oo::object
    oo.cls = cls
    cobj = new_object(interp, None, "::oo::class")
    cobj.__class__ = Class
    Class.__init__(cobj, oo, cobj, cobj.ns)
    cobj.cmd = interp.lookup_command("::oo::class")
    oo.cls = cobj
    obj.__class__ = Class
    Class.__init__(obj, oo, cobj, obj.ns)
    obj.cmd = interp.lookup_command("::oo::object")
    cobj.supers = [obj]
    obj.subs.append(cobj)
    cobj.instances = {obj: None, cobj: None}
    for o in (obj, cobj):
        o.ns.commands["my"].func = my_command(o)
        o.cmd.func = object_command(o)
        o.cmd.ondelete = (lambda o=o: destroy(interp, o, from_command=True))
        o.ns.ondelete = (lambda o=o: destroy(interp, o, from_namespace=True))
    core_method(obj, "destroy", _m_destroy)
    core_method(obj, "eval", _m_eval, False)
    core_method(obj, "unknown", _m_unknown, False)
    core_method(obj, "variable", _m_variable, False)
    core_method(obj, "varname", _m_varname, False)
    core_method(obj, "<cloned>", _m_cloned, False)
    core_method(cobj, "create", _m_create)
    core_method(cobj, "new", _m_new)
    core_method(cobj, "createWithNamespace", _m_create_ns, False)
    cobj.methods.put("new", Method("new", False, None, cobj, False))     # no `oo::class new`
    ctor = Method("<constructor>", False, "core", cobj)
    ctor.func = _class_ctor
    cobj.ctor = ctor
    oo.counter = 2
    # ::oo::Slot (Obj3); rqs.tcl.oo_slot makes its seven instances (Obj4-10)
    new_object(interp, cobj, "::oo::Slot")
    interp.add_command("::oo::copy", cmd_copy)
    oo.changed()
