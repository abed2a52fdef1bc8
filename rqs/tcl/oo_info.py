"""`info object` and `info class` (cf. tclOOInfo.c of Tcl 8.6)."""

import rqs.tcl.oo_chain as oo_chain
import rqs.tcl.oo_model as oo_model
from rqs.tcl.cmdargs import get_index, make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import make_list, to_str


def _obj(interp, a, usage, n_min, n_max):
    if not (n_min <= len(a) <= n_max):
        raise wrong_args(usage)
    return oo_model.get_object(interp, to_str(a[0]))


def _cls(interp, a, usage, n_min, n_max):
    if not (n_min <= len(a) <= n_max):
        raise wrong_args(usage)
    return oo_model.get_class(interp, to_str(a[0]))


def _names(objs):
    return make_list([o.name() for o in objs])


def _glob(names, a, k):
    if len(a) > k:
        pat = to_str(a[k])
        return [n for n in names if string_match(pat, n)]
    return names


def _method_of(table, name, owner_kind):
    m = table.get(name)
    if m is None or m.kind is None:
        raise TclError(f'unknown method "{name}"', make_list(["TCL", "LOOKUP", "METHOD", name]))
    return m


def _definition(m):
    if m.kind != "method":
        raise TclError("definition not available for this kind of method",
                       make_list(["TCL", "LOOKUP", "METHOD", m.name]))
    return make_list([m.params, m.body])


def _forward(m):
    if m.kind != "forward":
        raise TclError("prefix argument list not available for this kind of method",
                       make_list(["TCL", "LOOKUP", "METHOD", m.name]))
    return make_list(m.prefix)


def _methodtype(m):
    return oo_chain.method_type(m)


def _list_methods(interp, a, usage, listing, all_names):
    """`info object|class methods NAME ?-all? ?-private?`."""
    if len(a) < 1:
        raise wrong_args(usage)
    all_, private = False, False
    for w in a[1:]:
        opt = get_index(to_str(w), ["-all", "-localprivate", "-private"], "option")
        if opt == "-all":
            all_ = True
        else:
            private = True
    if all_:
        return make_list(all_names(not private))
    return make_list([n for n in listing.names()
                      if listing[n].kind is not None and (private or listing[n].public)])


# ---------------------------------------------------------------- info object

def io_class(interp, a):
    o = _obj(interp, a, "info object class objName ?className?", 1, 2)
    if len(a) == 2:
        c = oo_model.get_class(interp, to_str(a[1]))
        return int(o.cls.derives_from(c))
    return o.cls.name()


def io_methods(interp, a):
    o = oo_model.get_object(interp, to_str(a[0])) if a else None
    return _list_methods(interp, a, "info object methods objName ?-option value ...?",
                         o.methods if o else None,
                         lambda public: oo_chain.method_names(o, public))


def io_mixins(interp, a):
    return _names(_obj(interp, a, "info object mixins objName", 1, 1).mixins)


def io_filters(interp, a):
    return make_list(_obj(interp, a, "info object filters objName", 1, 1).filters)


def io_variables(interp, a):
    return make_list(_obj(interp, a, "info object variables objName", 1, 1).variables)


def io_vars(interp, a):
    o = _obj(interp, a, "info object vars objName ?pattern?", 1, 2)
    names = [k for k, c in o.ns.vars.items() if c.defined()]
    return make_list(_glob(names, a, 1))


def io_namespace(interp, a):
    return _obj(interp, a, "info object namespace objName", 1, 1).ns.name


def io_definition(interp, a):
    o = _obj(interp, a, "info object definition objName methodName", 2, 2)
    return _definition(_method_of(o.methods, to_str(a[1]), "object"))


def io_forward(interp, a):
    o = _obj(interp, a, "info object forward objName methodName", 2, 2)
    return _forward(_method_of(o.methods, to_str(a[1]), "object"))


def io_methodtype(interp, a):
    o = _obj(interp, a, "info object methodtype objName methodName", 2, 2)
    return _methodtype(_method_of(o.methods, to_str(a[1]), "object"))


def io_call(interp, a):
    o = _obj(interp, a, "info object call objName methodName", 2, 2)
    ctx = oo_chain.build_chain(o, to_str(a[1]), oo_chain.PUBLIC)
    if ctx is None:         # not even an `unknown` method
        raise TclError("cannot construct any call chain", "TCL OO NO_CHAIN")
    return oo_chain.render_chain(ctx)


_ISA = ["class", "metaclass", "mixin", "object", "typeof"]


def io_isa(interp, a):
    if len(a) < 2:
        raise wrong_args("info object isa category objName ?arg ...?")
    cat = get_index(to_str(a[0]), _ISA, "category")
    o = oo_model.lookup_object(interp, to_str(a[1]))
    if cat == "object":
        if len(a) != 2:
            raise wrong_args("info object isa object objName")
        return int(o is not None)
    usage = {"class": "info object isa class objName",
             "metaclass": "info object isa metaclass objName",
             "mixin": "info object isa mixin objName className",
             "typeof": "info object isa typeof objName className"}[cat]
    if len(a) != (3 if cat in ("mixin", "typeof") else 2):
        raise wrong_args(usage)
    if o is None:
        return 0
    ooi = oo_model.get_oo(interp)
    if cat == "class":
        return int(o.is_class())
    if cat == "metaclass":
        return int(o.is_class() and o.derives_from(ooi.cls))
    c = oo_model.lookup_object(interp, to_str(a[2]))
    if c is None or not c.is_class():
        return 0
    if cat == "mixin":
        return int(c in o.mixins)
    return int(o.isa(c))


_INFO_OBJECT = {
    "call": io_call, "class": io_class, "definition": io_definition, "filters": io_filters,
    "forward": io_forward, "isa": io_isa, "methods": io_methods, "methodtype": io_methodtype,
    "mixins": io_mixins, "namespace": io_namespace, "variables": io_variables,
    "vars": io_vars}
INFO_OBJECT = make_ensemble("info object", _INFO_OBJECT, skip=2)


# ---------------------------------------------------------------- info class

def ic_superclasses(interp, a):
    return _names(_cls(interp, a, "info class superclasses className", 1, 1).supers)


def ic_subclasses(interp, a):
    c = _cls(interp, a, "info class subclasses className ?pattern?", 1, 2)
    return make_list(_glob([s.name() for s in c.subs], a, 1))


def ic_instances(interp, a):
    c = _cls(interp, a, "info class instances className ?pattern?", 1, 2)
    return make_list(_glob([s.name() for s in c.instances], a, 1))


def ic_mixins(interp, a):
    return _names(_cls(interp, a, "info class mixins className", 1, 1).c_mixins)


def ic_filters(interp, a):
    return make_list(_cls(interp, a, "info class filters className", 1, 1).c_filters)


def ic_variables(interp, a):
    return make_list(_cls(interp, a, "info class variables className", 1, 1).c_variables)


def ic_methods(interp, a):
    c = oo_model.get_class(interp, to_str(a[0])) if a else None
    return _list_methods(interp, a, "info class methods className ?-option value ...?",
                         c.c_methods if c else None,
                         lambda public: oo_chain.class_method_names(c, public))


def ic_definition(interp, a):
    c = _cls(interp, a, "info class definition className methodName", 2, 2)
    return _definition(_method_of(c.c_methods, to_str(a[1]), "class"))


def ic_forward(interp, a):
    c = _cls(interp, a, "info class forward className methodName", 2, 2)
    return _forward(_method_of(c.c_methods, to_str(a[1]), "class"))


def ic_methodtype(interp, a):
    c = _cls(interp, a, "info class methodtype className methodName", 2, 2)
    return _methodtype(_method_of(c.c_methods, to_str(a[1]), "class"))


def ic_constructor(interp, a):
    c = _cls(interp, a, "info class constructor className", 1, 1)
    if c.ctor is None or c.ctor.kind != "method":
        return ""
    return make_list([c.ctor.params, c.ctor.body])


def ic_destructor(interp, a):
    c = _cls(interp, a, "info class destructor className", 1, 1)
    if c.dtor is None or c.dtor.kind != "method":
        return ""
    return c.dtor.body


def ic_call(interp, a):
    c = _cls(interp, a, "info class call className methodName", 2, 2)
    probe = oo_model.Object(c.oo, c, c.ns)        # a stereotypical instance
    ctx = oo_chain.build_chain(probe, to_str(a[1]), oo_chain.PUBLIC)
    if ctx is None:         # not even an `unknown` method
        raise TclError("cannot construct any call chain", "TCL OO NO_CHAIN")
    return oo_chain.render_chain(ctx)


_INFO_CLASS = {
    "call": ic_call, "constructor": ic_constructor, "definition": ic_definition,
    "destructor": ic_destructor, "filters": ic_filters, "forward": ic_forward,
    "instances": ic_instances, "methods": ic_methods, "methodtype": ic_methodtype,
    "mixins": ic_mixins, "subclasses": ic_subclasses, "superclasses": ic_superclasses,
    "variables": ic_variables}
INFO_CLASS = make_ensemble("info class", _INFO_CLASS, skip=2)


def info_object(interp, a):
    """`info object ...`: a is the words after `info object`."""
    return INFO_OBJECT(interp, ["info object"] + list(a))


def info_class(interp, a):
    return INFO_CLASS(interp, ["info class"] + list(a))


def install(interp):
    """::oo::InfoObject and ::oo::InfoClass, the ensembles `info object`
    and `info class` are in tclsh."""
    interp.add_command("::oo::InfoObject",
                       make_ensemble("::oo::InfoObject", _INFO_OBJECT, skip=2))
    interp.add_command("::oo::InfoClass", make_ensemble("::oo::InfoClass", _INFO_CLASS, skip=2))
