"""TclOO's object model: objects, classes, methods and their call chains
(cf. tclOO.c, tclOOCall.c, tclOOMethod.c of Tcl 8.6).

An object is a command plus a namespace of its own (`::oo::ObjN`, whose
path is `::oo::Helpers`, where `self`, `next` and `nextto` live, and which
holds the object's `my`).  A class is an object with class definitions.  A
method call builds (and caches, until the next definition change) the call
chain Tcl builds: filters first, then mixins, the object's own methods and
the class hierarchy, each implementation as late in the chain as it
occurs.  A method body runs as a proc body (rqs.tcl.cmd_proc.Proc binds its
arguments and compiles it) in a MethodFrame: a proc frame in the object's
namespace that knows its call context, for `self`, `next` and `my`.

The definition commands are in rqs.tcl.oo_define, introspection in
rqs.tcl.oo_info; this module installs the `::oo` namespace.
"""

from rqs.tcl.cmd_proc import Proc, _parse_params, run_body
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.compile import Unit
from rqs.tcl.errors import TclControl, TclError
from rqs.tcl.errorstack import note_call
from rqs.tcl.execute import RETURN, Sig
from rqs.tcl.state import Command, Frame, Namespace, Var, new_var
from rqs.tcl.values import concat, make_list, to_str

# chain-building flags (tclOOCall.c's)
PUBLIC, CTOR, DTOR = 1, 2, 4
DEF_PUBLIC, DEF_PROTECTED = 8, 16
BUILDING_MIXINS, TRAVERSED_MIXIN, OBJECT_MIXIN = 32, 64, 128
KNOWN_STATE = DEF_PUBLIC | DEF_PROTECTED
SPECIAL = CTOR | DTOR


def _consistent(flags):
    """Methods reached through a mixin go in the first pass, others in the second."""
    return bool(flags & OBJECT_MIXIN) or \
        (not (flags & BUILDING_MIXINS)) == (not (flags & TRAVERSED_MIXIN))


class HashOrder:
    """The iteration order of a Tcl hash table with string keys, which
    `info class methods` and similar lists show unsorted: buckets in order,
    the newest entry of a bucket first, the table growing fourfold at three
    entries a bucket (tclHash.c's rules)."""

    __slots__ = ("buckets", "count")

    def __init__(self):
        self.buckets = [[] for _ in range(4)]
        self.count = 0

    @staticmethod
    def _hash(key):
        h = 0
        for b in key.encode("utf-8", "surrogateescape"):
            h = (h + (h << 3) + b) & 0xFFFFFFFF
        return h

    def add(self, key):
        n = len(self.buckets)
        self.buckets[self._hash(key) & (n - 1)].insert(0, key)
        self.count += 1
        if self.count >= 3 * n:
            old = self.buckets
            self.buckets = [[] for _ in range(4 * n)]
            mask = 4 * n - 1
            for chain in old:
                for k in chain:
                    self.buckets[self._hash(k) & mask].insert(0, k)

    def remove(self, key):
        self.buckets[self._hash(key) & (len(self.buckets) - 1)].remove(key)
        self.count -= 1

    def keys(self):
        return [k for chain in self.buckets for k in chain]


class MethodTable(dict):
    """name -> Method, remembering Tcl's listing order (made at the first
    method: most objects have none of their own)."""

    __slots__ = ("order",)

    def __init__(self):
        super().__init__()
        self.order = None

    def put(self, name, method):
        if name not in self:
            if self.order is None:
                self.order = HashOrder()
            self.order.add(name)
        self[name] = method

    def drop(self, name):
        del self[name]
        self.order.remove(name)

    def names(self):
        return self.order.keys() if self.order is not None else []


class Method:
    """One method.  kind: "method" (a Tcl body), "forward", "core" (a
    Python function func(interp, ctx, index, argv, skip)), or None for a
    record that only says whether the name is exported."""

    __slots__ = ("name", "public", "kind", "proc", "body", "params", "prefix", "func",
                 "declarer", "on_class")

    def __init__(self, name, public, kind, declarer, on_class=True):
        self.name = name
        self.public = public
        self.kind = kind
        self.declarer = declarer        # the Class or Object defining it
        self.on_class = on_class        # a class's method (not one of an object's own)
        self.proc = self.body = self.params = self.prefix = self.func = None


def is_public_name(name):
    """Methods whose name starts with a lowercase letter are exported."""
    return bool(name) and "a" <= name[0] <= "z"


class Object:
    """A TclOO object: its command, namespace, class and own definitions."""

    def __init__(self, oo, cls, ns):
        self.oo = oo
        self.cls = cls
        self.ns = ns
        self.cmd = None
        self.methods = MethodTable()
        self.mixins = []
        self.filters = []
        self.variables = []
        self.chains = {}            # (name, public, filters) -> Context
        self.fast = {}              # name -> (Context, Method) for objcmd's fast path
        self.fast_my = {}           # the same for `my`
        self.chain_epoch = -1
        self.filtering = False
        self.destroyed = False
        self.destructing = False

    def name(self):
        return self.cmd.fullname()

    def is_class(self):
        return False

    def isa(self, cls):
        """info object isa typeof: through the class only, not the object's mixins."""
        return self.cls.derives_from(cls)


class Class(Object):
    """An object that is a class: superclasses, instances, class definitions."""

    def __init__(self, oo, cls, ns):
        super().__init__(oo, cls, ns)
        self.supers = []
        self.subs = []
        self.instances = {}            # an ordered set: obj -> None
        self.c_methods = MethodTable()
        self.c_mixins = []
        self.mixin_users = []           # classes and objects that mix this class in
        self.c_filters = []
        self.c_variables = []
        self.ctor = None
        self.dtor = None
        self.stereo = {}                # chains of plain instances (see get_context)
        self.stereo_epoch = -1

    def is_class(self):
        return True

    def derives_from(self, other):
        """self is other or one of its subclasses (mixins of a class count)."""
        if self is other:
            return True
        return any(c.derives_from(other) for c in self.supers + self.c_mixins)


def make_class(obj):
    """Turn an Object into a Class in place (oo::objdefine OBJ class oo::class)."""
    if obj.is_class():
        return
    keep = obj.__dict__.copy()
    obj.__class__ = Class
    Class.__init__(obj, obj.oo, obj.cls, obj.ns)
    obj.__dict__.update(keep)
    o = obj.oo.object
    obj.supers = [o]
    o.subs.append(obj)


class MethodFrame(Frame):
    """A proc frame of a method body: `oo` is (Context, chain index)."""

    __slots__ = ("oo",)


class Context:
    """One method invocation: the object, its call chain, how it was called."""

    __slots__ = ("obj", "chain", "unknown", "special", "nfilters", "public")

    def __init__(self, obj, chain, unknown=False, special=None, nfilters=0, public=False):
        self.public = public        # a call from outside the object
        self.obj = obj
        self.chain = chain          # list of (Method, is_filter, filter declarer)
        self.unknown = unknown      # dispatched to the `unknown` method
        self.special = special      # "<constructor>" / "<destructor>" or None
        self.nfilters = nfilters


class OO:
    """Per-interpreter TclOO state (interp.assoc["oo"])."""

    def __init__(self, interp):
        self.interp = interp
        self.epoch = 0              # bumped by every definition change
        self.counter = 0
        self.object = None          # oo::object
        self.cls = None             # oo::class
        self.helpers = None         # the ::oo::Helpers namespace
        self.define = None          # oo_define.define_script (which imports this module)

    def changed(self):
        self.epoch += 1


def get_oo(interp):
    return interp.assoc["oo"]


# ===================================================================== chains

class _Builder:
    __slots__ = ("chain", "nfilters", "obj")

    def __init__(self, obj):
        self.chain = []
        self.nfilters = 0
        self.obj = obj


def _add_method(b, m, is_filter, decl, flags):
    if m is None or m.kind is None or not _consistent(flags):
        return
    chain = b.chain
    for i in range(b.nfilters, len(chain)):
        e = chain[i]
        if e[0] is m and e[1] == is_filter:
            # an implementation comes as late in the chain as it occurs
            del chain[i]
            chain.append((m, is_filter, e[2]))
            return
    chain.append((m, is_filter, decl))


def _class_chain(b, cls, name, is_filter, flags, decl):
    while True:
        for mx in cls.c_mixins:
            _class_chain(b, mx, name, is_filter, flags | TRAVERSED_MIXIN, decl)
        if flags & CTOR:
            _add_method(b, cls.ctor, is_filter, decl, flags)
        elif flags & DTOR:
            _add_method(b, cls.dtor, is_filter, decl, flags)
        else:
            m = cls.c_methods.get(name)
            if m is not None:
                if not flags & KNOWN_STATE:
                    if flags & PUBLIC:
                        if not m.public:
                            return
                        flags |= DEF_PUBLIC
                    else:
                        flags |= DEF_PROTECTED
                _add_method(b, m, is_filter, decl, flags)
        if len(cls.supers) == 1:
            cls = cls.supers[0]
            continue
        for s in cls.supers:
            _class_chain(b, s, name, is_filter, flags, decl)
        return


def _simple_chain(b, obj, name, is_filter, flags, decl):
    if not flags & (KNOWN_STATE | SPECIAL):
        m = obj.methods.get(name)
        if m is not None:
            if flags & PUBLIC:
                if not m.public:
                    return
                flags |= DEF_PUBLIC
            else:
                flags |= DEF_PROTECTED
    if not flags & SPECIAL:
        for mx in obj.mixins:
            _class_chain(b, mx, name, is_filter, flags | TRAVERSED_MIXIN, decl)
        m = obj.methods.get(name)
        if m is not None:
            _add_method(b, m, is_filter, decl, flags)
    _class_chain(b, obj.cls, name, is_filter, flags, decl)


def _class_filters(b, obj, cls, done, flags):
    cleared = flags & ~(TRAVERSED_MIXIN | OBJECT_MIXIN | BUILDING_MIXINS)
    while True:
        for mx in cls.c_mixins:
            _class_filters(b, obj, mx, done, flags | TRAVERSED_MIXIN)
        if _consistent(flags):
            for f in cls.c_filters:
                if f not in done:
                    done.add(f)
                    _simple_chain(b, obj, f, True, cleared | BUILDING_MIXINS, cls)
                    _simple_chain(b, obj, f, True, cleared, cls)
        if len(cls.supers) == 1:
            cls = cls.supers[0]
            continue
        for s in cls.supers:
            _class_filters(b, obj, s, done, flags)
        return


def build_chain(obj, name, flags, filters=True):
    """The Context for calling method `name` of obj (flags: PUBLIC for a
    call from outside, CTOR/DTOR for those chains), or None when nothing
    (not even `unknown`) implements it."""
    b = _Builder(obj)
    if filters and not flags & SPECIAL:
        done = set()
        for mx in obj.mixins:
            _class_filters(b, obj, mx, done, TRAVERSED_MIXIN | BUILDING_MIXINS | OBJECT_MIXIN)
            _class_filters(b, obj, mx, done, OBJECT_MIXIN)
        for f in obj.filters:
            _simple_chain(b, obj, f, True, BUILDING_MIXINS, None)
            _simple_chain(b, obj, f, True, 0, None)
        _class_filters(b, obj, obj.cls, done, BUILDING_MIXINS)
        _class_filters(b, obj, obj.cls, done, 0)
    count = b.nfilters = len(b.chain)
    _simple_chain(b, obj, name, False, flags | BUILDING_MIXINS, None)
    _simple_chain(b, obj, name, False, flags, None)
    special = "<constructor>" if flags & CTOR else "<destructor>" if flags & DTOR else None
    if len(b.chain) == count:
        if special:
            return None
        _simple_chain(b, obj, "unknown", False, BUILDING_MIXINS, None)
        _simple_chain(b, obj, "unknown", False, 0, None)
        if len(b.chain) == count:
            return None
        return Context(obj, b.chain, True, None, count, bool(flags & PUBLIC))
    return Context(obj, b.chain, False, special, count, bool(flags & PUBLIC))


def get_context(obj, name, public):
    """build_chain for a method call, cached until a definition changes."""
    oo = obj.oo
    filters = not obj.filtering
    if obj.chain_epoch != oo.epoch:
        obj.chains = {}
        obj.fast = {}
        obj.fast_my = {}
        obj.chain_epoch = oo.epoch
    key = (name, public, filters)
    ctx = obj.chains.get(key)
    if ctx is None:
        cls = obj.cls
        if obj.methods or obj.mixins or obj.filters or cls is None:
            ctx = build_chain(obj, name, PUBLIC if public else 0, filters)
        else:
            # a plain instance gets its class's chain (Tcl's class cache), so
            # making many objects does not mean building as many chains
            if cls.stereo_epoch != oo.epoch:
                cls.stereo = {}
                cls.stereo_epoch = oo.epoch
            proto = cls.stereo.get(key)
            if proto is None:
                proto = cls.stereo[key] = build_chain(obj, name, PUBLIC if public else 0,
                                                      filters)
            ctx = None if proto is None else \
                Context(obj, proto.chain, proto.unknown, None, proto.nfilters, public)
        obj.chains[key] = ctx
        if filters and ctx is not None and not ctx.unknown:
            m, is_filter, _ = ctx.chain[0]
            if m.kind == "method" and not is_filter:
                declared = m.declarer.c_variables if m.on_class else m.declarer.variables
                (obj.fast if public else obj.fast_my)[name] = (ctx, m, declared)
    return ctx


def special_chain(obj, flags):
    """The constructor (CTOR) or destructor (DTOR) chain of obj, cached by
    its class when the object has no mixins of its own."""
    cls = obj.cls
    if obj.mixins or cls is None:
        return build_chain(obj, None, flags)
    oo = obj.oo
    if cls.stereo_epoch != oo.epoch:
        cls.stereo = {}
        cls.stereo_epoch = oo.epoch
    key = (None, flags)
    if key not in cls.stereo:
        cls.stereo[key] = build_chain(obj, None, flags)
    proto = cls.stereo[key]
    return None if proto is None else Context(obj, proto.chain, False, proto.special, 0)


# ===================================================================== calls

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
    """The object command without a method name: the `unknown` chain
    alone (no filters), as Tcl's FORCE_UNKNOWN."""
    b = _Builder(obj)
    _simple_chain(b, obj, "unknown", False, BUILDING_MIXINS, None)
    _simple_chain(b, obj, "unknown", False, 0, None)
    if not b.chain:
        raise wrong_args(f"{to_str(argv[0])} method ?arg ...?")
    return invoke(interp, Context(obj, b.chain, True, None, 0, public), 0, argv, 1)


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
    for nm, d in proc.fixed:
        parts.append(nm if d is None else f"?{nm}?")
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
    linked there, then run as a proc body (rqs.tcl.cmd_proc.run_body)."""
    proc = m.proc
    caller = interp.frame
    names = proc.simple_names
    n = len(argv) - skip
    if names is not None and n == len(names):
        if n == 1:
            vars_ = {names[0]: new_var(argv[skip])}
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
    if not declared:
        return run_body(interp, proc, frame, argv, _method_where)
    # the declared variables are linked as `variable` links a name, and
    # unlinked here rather than by Frame.drop_links (which would cost a
    # third of the call), unless the body linked more names itself
    nsvars = ns.vars
    for name in declared:
        if name not in vars_:
            cell = nsvars.get(name)
            if cell is None:
                cell = nsvars[name] = Var()
                cell.ns = ns
            vars_[name] = cell
            cell.links += 1
    try:
        return run_body(interp, proc, frame, argv, _method_where)
    finally:
        if not frame.links:
            for name in declared:
                cell = vars_.get(name)
                # (a parameter of that name is a local: ns None, not linked)
                if cell is not None and cell.ns is not None:
                    cell.links -= 1
                    if cell.links <= 0 and cell.value is None and cell.arr is None \
                            and not cell.traced and nsvars.get(name) is cell:
                        del nsvars[name]        # undefined and unlinked: gone, as in Tcl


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


# ============================================================ method listing

def _class_names(cls, public, found):
    """Record the names cls and its ancestors define: name -> (listed, implemented)."""
    for mx in cls.c_mixins:
        _class_names(mx, public, found)
    while True:
        for nm in cls.c_methods.names():
            m = cls.c_methods[nm]
            if nm not in found:
                found[nm] = [not public or m.public, m.kind is not None]
            elif m.kind is not None:
                found[nm][1] = True
        if len(cls.supers) != 1:
            break
        cls = cls.supers[0]
    for s in cls.supers:
        _class_names(s, public, found)


def method_names(obj, public=True):
    """Sorted names of the methods obj answers to (public ones only by default)."""
    found = {}
    for nm in obj.methods.names():
        m = obj.methods[nm]
        found[nm] = [not public or m.public, m.kind is not None]
    _class_names(obj.cls, public, found)
    for mx in obj.mixins:
        _class_names(mx, public, found)
    return sorted(nm for nm, (listed, impl) in found.items() if listed and impl)


def class_method_names(cls, public=True):
    found = {}
    _class_names(cls, public, found)
    return sorted(nm for nm, (listed, impl) in found.items() if listed and impl)


# ============================================================ the context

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


# ============================================================ objects

def lookup_object(interp, name):
    """The Object the command `name` is, or None."""
    cmd = interp.lookup_command(name)
    if cmd is None:
        return None
    while cmd.origin is not None:
        cmd = cmd.origin
    return getattr(cmd.func, "oo_object", None)


def get_object(interp, name):
    o = lookup_object(interp, name)
    if o is None:
        raise TclError(f"{name} does not refer to an object",
                       make_list(["TCL", "LOOKUP", "OBJECT", name]))
    return o


def get_class(interp, name):
    o = lookup_object(interp, name)
    if o is None:
        raise TclError(f"{name} does not refer to an object",
                       make_list(["TCL", "LOOKUP", "OBJECT", name]))
    if not o.is_class():
        raise TclError(f'"{name}" is not a class', make_list(["TCL", "LOOKUP", "CLASS", name]))
    return o


def _object_command(obj):
    oo = obj.oo

    def objcmd(interp, argv):
        if len(argv) < 2:
            return call_unknown(interp, obj, argv, True)
        name = argv[1]
        if name.__class__ is not str:
            name = to_str(name)
        # the common case: a cached chain that starts with a body method
        # (no filters: a filter would come first)
        if obj.chain_epoch == oo.epoch:
            fast = obj.fast.get(name)
            if fast is not None:
                return run_body_method(interp, fast[0], 0, fast[1], argv, 2, fast[2])
        return call_method(interp, obj, name, argv, 2, True)
    objcmd.oo_object = obj
    return objcmd


def _my_command(obj):
    oo = obj.oo

    def my(interp, argv):
        if len(argv) < 2:
            return call_unknown(interp, obj, argv, False)
        name = argv[1]
        if name.__class__ is not str:
            name = to_str(name)
        if obj.chain_epoch == oo.epoch:
            fast = obj.fast_my.get(name)
            if fast is not None:
                return run_body_method(interp, fast[0], 0, fast[1], argv, 2, fast[2])
        return call_method(interp, obj, name, argv, 2, False)
    my.oo_object = None
    return my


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
    ns.commands["my"] = Command("my", _my_command(obj), ns)
    if name is None:
        fullname = nsname
    obj.cmd = interp.add_command(fullname, _object_command(obj))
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


# ============================================================ core methods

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


# ============================================================ helpers: self, next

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


def render_chain(ctx):
    """[info object call]'s description of a chain."""
    out = []
    for m, is_filter, decl in ctx.chain:
        kind = "filter" if is_filter else "unknown" if ctx.unknown else "method"
        dname = m.declarer.name() if m.on_class else "object"
        out.append(make_list([kind, ctx.special or m.name, dname, method_type(m)]))
    return make_list(out)


def method_type(m):
    """What [info class methodtype] says of m."""
    if m.kind == "core":
        return f'core method: "{m.name}"'
    return m.kind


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


# ============================================================ oo::copy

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


# ============================================================ installation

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
        o.ns.commands["my"].func = _my_command(o)
        o.cmd.func = _object_command(o)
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
    slot = new_object(interp, cobj, "::oo::Slot")
    slot.ctor = None
    oo.counter = 10
    interp.add_command("::oo::copy", cmd_copy)
    oo.changed()

