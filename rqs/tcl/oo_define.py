"""oo::define and oo::objdefine (cf. tclOODefineCmds.c of Tcl 8.6).

A definition script runs in the namespace ::oo::define (::oo::objdefine)
in a DefineFrame that names the object being defined; the definition
commands there read it from the frame.  The slots (superclass, mixin,
filter, variable) are oo::Slot objects (rqs.tcl.oo_slot) whose Get and Set
methods are the functions of SLOTS here.
"""

import rqs.tcl.oo as oo
import rqs.tcl.oo_call as oo_call
import rqs.tcl.oo_info as oo_info
import rqs.tcl.oo_model as oo_model
import rqs.tcl.oo_slot as oo_slot
from rqs.tcl.cmdargs import prefix_matches, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.state import Frame
from rqs.tcl.values import join_list, to_str


class DefineFrame(Frame):
    """The frame of a definition script: `target` is the object defined,
    `on_object` whether it is oo::objdefine (or `self` in oo::define)."""

    # single: "oo::define C" in the one-command form (else None), typed: the
    # definition command's name as written there (a prefix, say)
    __slots__ = ("target", "on_object", "single", "typed")


def _context(interp):
    f = interp.frame
    if f.__class__ is not DefineFrame:
        raise TclError("this command may only be called from within the context of an "
                       "::oo::define or ::oo::objdefine command", "TCL OO MONKEY_BUSINESS")
    return f


def _target_class(interp, what):
    return _class_target(_context(interp), what)


def _table(interp):
    """The method table being defined: the class's or the object's."""
    f = _context(interp)
    t = f.target
    if f.on_object:
        return t, t.methods
    return t, t.c_methods


def define_script(interp, target, script, on_object, single_argv=None, head=None):
    """Run a definition script (or, with single_argv, one definition
    command, `head` the words that named it) for target."""
    ooi = oo_model.get_oo(interp)
    nsname = "::oo::objdefine" if on_object else "::oo::define"
    ns = interp.find_namespace(nsname)
    caller = interp.frame
    frame = DefineFrame(ns.vars, ns, caller.level, caller, False)
    frame.target = target
    frame.on_object = on_object
    frame.single = head if single_argv is not None else None
    frame.typed = None
    try:
        if single_argv is not None:
            interp.frame = frame
            try:
                name = to_str(single_argv[0])
                cmd = _find_definer(interp, ns, name)
                word = cmd.name
                frame.typed = name
                if head is not None and getattr(cmd.func, "oo_object", None) is not None:
                    # a slot's wrong # args names the whole command as written, as
                    # tclsh's ensemble-like rewriting of the one-command form does
                    word = f"{head} {name}"
                return interp.invoke(cmd, [word] + list(single_argv[1:]))
            finally:
                interp.frame = caller
        try:
            return interp.eval_unit(script, frame)
        except TclError as e:
            kind = "class" if target.is_class() and not on_object else "object"
            e.errorinfo += f'\n    (in definition script for {kind} "{target.name()}" ' \
                           f'line {e.line})'
            e.logged = False
            raise
    finally:
        ooi.changed()


def _find_definer(interp, ns, name):
    cmd = ns.commands.get(name)
    if cmd is not None:
        return cmd
    hits = prefix_matches(name, sorted(ns.commands))
    if len(hits) == 1:
        return ns.commands[hits[0]]
    raise TclError(f'invalid command name "{name}"', join_list(["TCL", "LOOKUP", "COMMAND",
                                                                 name]))


def cmd_unknown_definition(interp, argv):
    """::oo::UnknownDefinition CMD ?arg ...?: the `namespace unknown`
    handler of the definition namespaces (unique prefixes of the
    definition commands)."""
    if len(argv) < 2:
        raise TclError("bad call of unknown handler", "TCL OO BAD_UNKNOWN")
    f = _context(interp)
    cmd = _find_definer(interp, f.ns, to_str(argv[1]))
    return interp.invoke(cmd, [cmd.name] + list(argv[2:]))


def cmd_define(interp, argv):
    if len(argv) < 3:
        raise wrong_args("oo::define className arg ?arg ...?")
    cls = oo_model.get_class(interp, to_str(argv[1]))
    if len(argv) == 3:
        return define_script(interp, cls, to_str(argv[2]), False)
    return define_script(interp, cls, None, False, argv[2:], _head(argv))


def cmd_objdefine(interp, argv):
    if len(argv) < 3:
        raise wrong_args("oo::objdefine objectName arg ?arg ...?")
    obj = oo_model.get_object(interp, to_str(argv[1]))
    if len(argv) == 3:
        return define_script(interp, obj, to_str(argv[2]), True)
    return define_script(interp, obj, None, True, argv[2:], _head(argv))


def _head(argv):
    return f"{to_str(argv[0])} {to_str(argv[1])}"


def _wrong(interp, usage):
    """wrong # args; in the one-command form tclsh names the whole command,
    as it was written (`oo::define C met`, not `method`)."""
    f = interp.frame
    if f.__class__ is DefineFrame and f.single:
        return wrong_args(f"{f.single} {f.typed} {usage.split(' ', 1)[1]}")
    return wrong_args(usage)


# ---------------------------------------------------------------- methods

def d_method(interp, argv):
    if len(argv) != 4:
        raise _wrong(interp, "method name args body")
    owner, table = _table(interp)
    name = to_str(argv[1])
    table.put(name, oo_call.make_body_method(interp, name, argv[2], argv[3], owner, None,
                                        table is not owner.methods))
    return ""


def d_forward(interp, argv):
    if len(argv) < 3:
        raise _wrong(interp, "forward name cmdName ?arg ...?")
    owner, table = _table(interp)
    name = to_str(argv[1])
    m = oo_model.Method(name, oo_model.is_public_name(name), "forward", owner, table is not owner.methods)
    m.prefix = list(argv[2:])
    table.put(name, m)
    return ""


def d_constructor(interp, argv):
    if len(argv) != 3:
        raise _wrong(interp, "constructor arguments body")
    cls = _target_class(interp, "constructor")
    if to_str(argv[2]) == "":
        cls.ctor = None
    else:
        cls.ctor = oo_call.make_body_method(interp, "<constructor>", argv[1], argv[2], cls, False)
    return ""


def d_destructor(interp, argv):
    if len(argv) != 2:
        raise _wrong(interp, "destructor body")
    cls = _target_class(interp, "destructor")
    if to_str(argv[1]) == "":
        cls.dtor = None
    else:
        cls.dtor = oo_call.make_body_method(interp, "<destructor>", "", argv[1], cls, False)
    return ""


def _set_export(interp, argv, public):
    word = "export" if public else "unexport"
    if len(argv) < 2:
        raise _wrong(interp, f"{word} name ?name ...?")
    owner, table = _table(interp)
    for a in argv[1:]:
        name = to_str(a)
        m = table.get(name)
        if m is None:
            table.put(name, oo_model.Method(name, public, None, owner, table is not owner.methods))
        else:
            m.public = public
    return ""


def d_export(interp, argv):
    return _set_export(interp, argv, True)


def d_unexport(interp, argv):
    return _set_export(interp, argv, False)


def d_deletemethod(interp, argv):
    if len(argv) < 2:
        raise _wrong(interp, "deletemethod name ?name ...?")
    owner, table = _table(interp)
    for a in argv[1:]:
        name = to_str(a)
        if name not in table:      # an export-only record counts, as in tclsh
            raise TclError(f"method {name} does not exist",
                           join_list(["TCL", "LOOKUP", "METHOD", name]))
        table.drop(name)
    return ""


def d_renamemethod(interp, argv):
    if len(argv) != 3:
        raise _wrong(interp, "renamemethod oldName newName")
    owner, table = _table(interp)
    old, new = to_str(argv[1]), to_str(argv[2])
    m = table.get(old)
    if m is None:
        raise TclError(f"method {old} does not exist", join_list(["TCL", "LOOKUP", "METHOD", old]))
    if new == old:
        raise TclError("cannot rename method to itself", "TCL OO RENAME_TO_SELF")
    if new in table:
        raise TclError(f"method called {new} already exists", "TCL OO DUPLICATE_METHOD")
    table.drop(old)
    m.name = new
    if m.proc is not None:
        m.proc.name = new
    table.put(new, m)
    return ""


def d_self(interp, argv):
    f = _context(interp)
    if len(argv) < 2:
        raise _wrong(interp, "self arg ?arg ...?")
    target = f.target
    if len(argv) == 2:
        return define_script(interp, target, to_str(argv[1]), True)
    # the words that named what follows: `oo::define C se` or, in a script, `self`
    head = f"{f.single} {f.typed}" if f.single else to_str(argv[0])
    return define_script(interp, target, None, True, argv[1:], head)


def d_class(interp, argv):
    f = _context(interp)
    if len(argv) != 2:
        raise _wrong(interp, "class className")
    obj = f.target
    cls = oo_model.get_class(interp, to_str(argv[1]))
    if cls is obj.cls:
        return ""
    if cls is obj:
        raise TclError("may not change classes into an instance of themselves",
                       "TCL OO MONKEY_BUSINESS")
    if cls.derives_from(oo_model.get_oo(interp).cls):
        oo_model.make_class(obj)          # Tcl 8.6.13 lets an object become a class
    if obj in obj.cls.instances:
        obj.cls.instances.pop(obj, None)
    obj.cls = cls
    cls.instances[obj] = None
    return ""


# ---------------------------------------------------------------- slots
# The Get and Set methods of the slot objects (rqs.tcl.oo_slot): getter(f)
# lists what the definition frame f's target holds, setter(interp, f, names)
# replaces it.

def _class_target(f, what):
    """The class a class definition (constructor, a class slot) works on in
    definition frame f (Tcl's checks)."""
    if f.on_object:
        raise TclError("attempt to misuse API", "TCL OO MONKEY_BUSINESS")
    t = f.target
    if not t.is_class():
        raise TclError(f"{what} only makes sense on classes", "TCL OO MONKEY_BUSINESS")
    return t


def _super_get(f):
    return [s.name() for s in _class_target(f, "superclass").supers]


def _super_set(interp, f, names):
    cls = _class_target(f, "superclass")
    ooi = oo_model.get_oo(interp)
    if cls is ooi.object:
        raise TclError("may not modify the superclass of the root object",
                       "TCL OO MONKEY_BUSINESS")
    supers = []
    for n in names:
        s = oo_model.get_class(interp, n)
        if s in supers:
            raise TclError("class should only be a direct superclass once",
                           "TCL OO REPETITIOUS")
        if s.derives_from(cls):
            raise TclError("attempt to form circular dependency graph", "TCL OO LOOP")
        supers.append(s)
    if not supers:
        supers = [ooi.cls] if cls.derives_from(ooi.cls) and cls is not ooi.cls \
            and ooi.cls in cls.supers else [ooi.object]
    for s in cls.supers:
        if cls in s.subs:
            s.subs.remove(cls)
    cls.supers = supers
    for s in supers:
        s.subs.append(cls)
    ooi.changed()


def _set_mixins(interp, owner, on_class, names):
    ooi = oo_model.get_oo(interp)
    classes = []
    for n in names:
        c = oo_model.get_class(interp, n)
        if on_class and c.derives_from(owner):
            raise TclError("may not mix a class into itself", "TCL OO SELF_MIXIN")
        if c not in classes:
            classes.append(c)
    old = owner.c_mixins if on_class else owner.mixins
    for c in old:
        if owner in c.mixin_users:
            c.mixin_users.remove(owner)
        if not on_class and owner.cls is not c:
            c.instances.pop(owner, None)
    if on_class:
        owner.c_mixins = classes
    else:
        owner.mixins = classes
    for c in classes:
        c.mixin_users.append(owner)
        if not on_class and owner not in c.instances:
            c.instances[owner] = None   # an object mixing a class in is its instance
    ooi.changed()


def _class_mixin_get(f):
    return [c.name() for c in _class_target(f, "mixin").c_mixins]


def _class_mixin_set(interp, f, names):
    _set_mixins(interp, _class_target(f, "mixin"), True, names)


def _obj_mixin_get(f):
    return [c.name() for c in f.target.mixins]


def _obj_mixin_set(interp, f, names):
    _set_mixins(interp, f.target, False, names)


def _declared(names):
    out = []
    for n in names:
        if "::" in n:
            raise TclError(f'invalid declared variable name "{n}": must not contain '
                           f'namespace separators', "TCL OO BAD_DECLVAR")
        if "(" in n and n.endswith(")"):
            raise TclError(f'invalid declared variable name "{n}": must not refer to '
                           f'an array element', "TCL OO BAD_DECLVAR")
        if n not in out:
            out.append(n)
    return out


def _list_slot(attr, what=None, convert=list):
    """The getter and setter of a slot that is a list attribute of the
    target: of the class (a class slot, `what` naming it) or the object."""
    def target(f):
        return _class_target(f, what) if what else f.target

    def get(f):
        return list(getattr(target(f), attr))

    def set_(interp, f, names):
        setattr(target(f), attr, convert(names))    # filters: duplicates stay, as in tclsh
        oo_model.get_oo(interp).changed()
    return get, set_


# Tcl's table of slots, in its order (which [info class instances oo::Slot] shows)
SLOTS = [
    ("::oo::define::filter", *_list_slot("c_filters", "filter")),
    ("::oo::define::mixin", _class_mixin_get, _class_mixin_set),
    ("::oo::define::superclass", _super_get, _super_set),
    ("::oo::define::variable", *_list_slot("c_variables", "variable", _declared)),
    ("::oo::objdefine::filter", *_list_slot("filters")),
    ("::oo::objdefine::mixin", _obj_mixin_get, _obj_mixin_set),
    ("::oo::objdefine::variable", *_list_slot("variables", None, _declared)),
]


DEFINE = {
    "constructor": d_constructor, "deletemethod": d_deletemethod, "destructor": d_destructor,
    "export": d_export, "forward": d_forward, "method": d_method,
    "renamemethod": d_renamemethod, "self": d_self, "unexport": d_unexport,
}
OBJDEFINE = {
    "class": d_class, "deletemethod": d_deletemethod, "export": d_export,
    "forward": d_forward, "method": d_method, "renamemethod": d_renamemethod,
    "unexport": d_unexport,
}


def install(interp):
    """All of TclOO: the object system (rqs.tcl.oo), then the definition commands."""
    oo.install(interp)
    oo_info.install(interp)
    oo_model.get_oo(interp).define = define_script
    interp.add_command("::oo::define", cmd_define)
    interp.add_command("::oo::objdefine", cmd_objdefine)
    interp.add_command("::oo::UnknownDefinition", cmd_unknown_definition)
    for nsname, table in (("::oo::define", DEFINE), ("::oo::objdefine", OBJDEFINE)):
        for name, func in table.items():
            interp.add_command(f"{nsname}::{name}", func)
        # prefixes of the definition commands (`meth` for `method`), as tclsh
        interp.find_namespace(nsname).unknown = ["::oo::UnknownDefinition"]
    # superclass, mixin, filter, variable: oo::Slot objects
    oo_slot.install(interp, SLOTS, _context, define_script)
