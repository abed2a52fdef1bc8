"""TclOO objects' creation and destruction (cf. tclOO.c of Tcl 8.6): a new
object's namespace, command and `my`, its constructors; destructors and
what a class's destruction takes with it; oo::copy.
"""

from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclControl, TclError
from rqs.tcl.execute import Sig
from rqs.tcl.oo_call import call_method, invoke, make_body_method, my_command, object_command
from rqs.tcl.oo_chain import CTOR, DTOR, special_chain
from rqs.tcl.oo_model import Class, Method, Object, get_object, get_oo, make_class
from rqs.tcl.state import Command, Namespace
from rqs.tcl.values import to_str


def new_object(interp, cls, name=None, nsname=None, args=(), argv=None, skip=0):
    """Create an instance of Class cls named `name` (None: ::oo::ObjN), run
    its constructors with args; returns the Object."""
    oo = get_oo(interp)
    if argv is None:
        argv, skip = list(args), 0
    if name is not None:
        head, tail = interp.split_qualified(name)
        # as tclsh: a missing namespace in the name is created
        ns0 = interp.frame.ns if head is None else interp.find_namespace(head, None, True)
        if tail == "":
            raise TclError(f"can't create object \"{name}\": bad command name",
                           "TCL OO OVERWRITE_OBJECT")
        if tail in ns0.commands:
            raise TclError(f'can\'t create object "{name}": command already exists with '
                           f'that name', "TCL OO OVERWRITE_OBJECT")
        fullname = ns0.qualify(tail)
    if nsname is not None:
        if not nsname.startswith("::"):
            nsname = interp.frame.ns.qualify(nsname) if interp.frame.ns.name != "::" \
                else "::" + nsname
        if interp.find_namespace(nsname) is not None:
            raise TclError(f"can't create namespace \"{nsname}\": already exists",
                           "TCL OO OVERWRITE_NAMESPACE")
        ns = interp.find_namespace(nsname, interp.global_ns, create=True)
    else:
        # ::oo::ObjN, the first N free (the ::oo namespace directly: this is
        # the path of every `new`)
        parent = oo.helpers.parent if oo.helpers is not None else \
            interp.find_namespace("::oo", interp.global_ns, create=True)
        while True:
            oo.counter += 1
            tail = f"Obj{oo.counter}"
            if tail not in parent.children:
                break
        nsname = "::oo::" + tail
        ns = parent.children[tail] = Namespace(nsname, parent)
    is_meta = cls is not None and cls.derives_from(oo.cls)
    obj = (Class if is_meta else Object)(oo, cls, ns)
    if is_meta and oo.object is not None:
        obj.supers = [oo.object]
        oo.object.subs.append(obj)
    ns.path = [oo.helpers] if oo.helpers is not None else []
    # the new namespace's `my` (add_command's checks are for replacing commands)
    ns.commands["my"] = Command("my", my_command(obj), ns)
    if name is None:
        fullname = nsname
    obj.cmd = interp.add_command(fullname, object_command(obj))
    obj.cmd.ondelete = lambda: destroy(interp, obj, from_command=True)
    ns.ondelete = lambda: destroy(interp, obj, from_namespace=True)
    if cls is not None:
        cls.instances[obj] = None
    if cls is not None:
        ctx = special_chain(obj, CTOR)
        if ctx is not None:
            try:
                r = invoke(interp, ctx, 0, argv, skip)
                if r.__class__ is Sig:
                    interp.signal_to_exception(r)
            except TclError:
                if not obj.destroyed:
                    destroy(interp, obj, report=False)
                raise
            except TclControl:
                pass
            if obj.destroyed:
                raise TclError("object deleted in constructor", "TCL OO STILLBORN")
    return obj


def destroy(interp, obj, from_command=False, from_namespace=False, report=True):
    """Destroy obj: its destructors, then (for a class) its instances and
    subclasses, then its namespace and command.  A destructor's error is
    raised only for `$obj destroy` itself (report), as in tclsh, whose
    result is the destructor's."""
    if obj.destroyed or obj.destructing:
        return ""
    obj.destructing = True
    oo = obj.oo
    err = None
    result = ""
    ctx = special_chain(obj, DTOR)
    if ctx is not None:
        try:
            result = invoke(interp, ctx, 0, [obj.name(), "destroy"], 2)
        except TclError as e:
            err = e
        except TclControl as e:
            result = interp.control_signal(e)
    if obj.is_class():
        # as Tcl: classes mixing this one in and subclasses go first, the
        # newest first, then the instances, the newest first
        for user in reversed(list(obj.mixin_users)):
            if user.is_class() and obj in user.c_mixins:
                destroy(interp, user, report=False)
        for sub in reversed(list(obj.subs)):
            destroy(interp, sub, report=False)
        for inst in reversed(list(obj.instances)):
            if inst.cls is not obj and obj in inst.mixins:
                # an object that mixes the class in loses it first, as in tclsh
                inst.mixins.remove(obj)
                oo.changed()
            destroy(interp, inst, report=False)
        for user in list(obj.mixin_users):
            if obj in user.mixins:
                user.mixins.remove(obj)
            if user.is_class() and obj in user.c_mixins:
                user.c_mixins.remove(obj)
        for s in obj.supers:
            if obj in s.subs:
                s.subs.remove(obj)
        for mx in obj.c_mixins:
            if obj in mx.mixin_users:
                mx.mixin_users.remove(obj)
    for mx in obj.mixins:
        if obj in mx.mixin_users:
            mx.mixin_users.remove(obj)
        mx.instances.pop(obj, None)
    if obj.cls is not None and obj in obj.cls.instances:
        obj.cls.instances.pop(obj, None)
    obj.destroyed = True
    if obj.is_class():
        oo.changed()            # other objects' chains may have gone through it
    if not from_namespace and not obj.ns.deleted:
        obj.ns.ondelete = None
        interp.delete_namespace(obj.ns)
    if not from_command and not obj.cmd.deleted:
        obj.cmd.ondelete = None
        interp.delete_command(obj.cmd)
    if not report or from_command or from_namespace:
        return ""
    if err is not None:
        raise err
    return result           # the destructor's result, a break or return signal too


def cmd_copy(interp, argv):
    if len(argv) < 2 or len(argv) > 4:
        raise wrong_args("oo::copy sourceName ?targetName? ?targetNamespace?")
    src = get_object(interp, to_str(argv[1]))
    name = to_str(argv[2]) if len(argv) > 2 and to_str(argv[2]) else None
    nsname = to_str(argv[3]) if len(argv) > 3 and to_str(argv[3]) else None
    oo = get_oo(interp)
    # a copy runs no constructor: make it bare, then copy the definitions
    dst = new_object(interp, None, name, nsname)
    if src.is_class():
        make_class(dst)
    dst.cls = src.cls
    src.cls.instances[dst] = None
    for nm in src.methods.names():
        dst.methods.put(nm, _copy_method(interp, src.methods[nm], dst))
    dst.mixins = list(src.mixins)
    for mx in dst.mixins:
        mx.mixin_users.append(dst)
        mx.instances[dst] = None
    dst.filters = list(src.filters)
    dst.variables = list(src.variables)
    if src.is_class():
        for s in dst.supers:
            s.subs.remove(dst)
        dst.supers = list(src.supers)
        for s in dst.supers:
            s.subs.append(dst)
        for nm in src.c_methods.names():
            dst.c_methods.put(nm, _copy_method(interp, src.c_methods[nm], dst))
        dst.c_mixins = list(src.c_mixins)
        for mx in dst.c_mixins:
            mx.mixin_users.append(dst)
        dst.c_filters = list(src.c_filters)
        dst.c_variables = list(src.c_variables)
        dst.ctor = _copy_method(interp, src.ctor, dst) if src.ctor else None
        dst.dtor = _copy_method(interp, src.dtor, dst) if src.dtor else None
    oo.changed()
    try:
        call_method(interp, dst, "<cloned>", [dst.name(), "<cloned>", src.name()], 2, False)
    except TclError:
        destroy(interp, dst, report=False)
        raise
    return "" if dst.destroyed else dst.name()


def _copy_method(interp, m, owner):
    if m.kind == "method":
        c = make_body_method(interp, m.name, m.params, m.body, owner, m.public, m.on_class)
    else:
        c = Method(m.name, m.public, m.kind, owner, m.on_class)
        c.prefix, c.func = m.prefix, m.func
    return c
