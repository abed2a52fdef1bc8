"""oo::Slot and the definition slots (cf. TclOODefineSlots in
tclOODefineCmds.c and the slot script of tclOO.c, Tcl 8.6).

`superclass`, `mixin`, `filter` and `variable` in a definition script are
objects of class oo::Slot: its methods -append, -clear, -set and unknown
(a bare list: --default-operation, -append, or -set for superclass and
mixin) are Tcl's own script, and reach the definition frame with `uplevel
1`, where each slot object's own Get and Set methods read and replace what
the target defines (the getter and setter functions rqs.tcl.oo_define
gives `install`).
"""

from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.oo_call import call_usage
from rqs.tcl.oo_life import new_object
from rqs.tcl.oo_model import Method, get_class, get_object
from rqs.tcl.parser import parse_script
from rqs.tcl.values import make_list, to_list, to_str

# Tcl 8.6's slot script (tclOO.c evaluates it at start-up; its -append body
# has `[list` and 16 spaces where the C string literals meet)
SLOT_SCRIPT = """\
::oo::define ::oo::Slot {
    method Get {} {error unimplemented}
    method Set list {error unimplemented}
    method -set args {
        uplevel 1 [list [namespace which my] Set $args]
    }
    method -append args {
        uplevel 1 [list [namespace which my] Set [list\
""" "                {*}[uplevel 1 [list [namespace which my] Get]] {*}$args]]" """
    }
    method -clear {} {uplevel 1 [list [namespace which my] Set {}]}
    forward --default-operation my -append
    method unknown {args} {
        set def --default-operation
        if {[llength $args] == 0} {
            return [uplevel 1 [list [namespace which my] $def]]
        } elseif {![string match -* [lindex $args 0]]} {
            return [uplevel 1 [list [namespace which my] $def {*}$args]]
        }
        next {*}$args
    }
    export -set -append -clear
    unexport unknown destroy
}
::oo::objdefine ::oo::define::superclass forward --default-operation my -set
::oo::objdefine ::oo::define::mixin forward --default-operation my -set
::oo::objdefine ::oo::objdefine::mixin forward --default-operation my -set
"""


_DEFINITIONS = []     # SLOT_SCRIPT as (command, target, [definition words]), parsed once


def _definitions():
    """SLOT_SCRIPT's definitions, one definition command each: applied one
    by one (the one-command form of oo::define), an interpreter's start
    parses and compiles no script."""
    if not _DEFINITIONS:
        for cmd in parse_script(SLOT_SCRIPT).commands:
            words = [w.literal for w in cmd.words]
            if words[0] == "::oo::define" and len(words) == 3:
                for sub in parse_script(words[2]).commands:
                    _DEFINITIONS.append((words[0], words[1], [w.literal for w in sub.words]))
            else:
                _DEFINITIONS.append((words[0], words[1], words[2:]))
        assert all(None not in d for _, _, d in _DEFINITIONS)    # literal words only
    return _DEFINITIONS


def _accessors(getter, setter, context):
    """The Get and Set core methods of one slot object."""

    def get(interp, ctx, index, argv, skip):
        if len(argv) != skip:
            raise wrong_args(call_usage(argv, skip))
        return make_list(getter(context(interp)))

    def set_(interp, ctx, index, argv, skip):
        if len(argv) != skip + 1:
            raise wrong_args(call_usage(argv, skip) + " list")
        setter(interp, context(interp), [to_str(x) for x in to_list(argv[skip])])
        return ""
    return get, set_


def install(interp, slots, context, define):
    """Create the slot objects (name, getter, setter) as instances of
    ::oo::Slot, in order (they take tclsh's ::oo::ObjN numbers 4 to 10),
    then define what SLOT_SCRIPT defines, with `define` (oo_define's
    define_script); `context(interp)` is the definition frame a Get or Set
    runs in, or the error of a call from anywhere else."""
    cls = get_class(interp, "::oo::Slot")
    for name, getter, setter in slots:
        obj = new_object(interp, cls, name)
        for mname, func in zip(("Get", "Set"), _accessors(getter, setter, context)):
            m = Method(mname, False, "core", obj, on_class=False)
            m.func = func
            obj.methods.put(mname, m)
    for command, target, words in _definitions():
        on_object = command == "::oo::objdefine"
        define(interp, get_object(interp, target), None, on_object, words, f"{command} {target}")
