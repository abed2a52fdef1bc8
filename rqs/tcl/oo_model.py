"""TclOO's data model: objects, classes, methods, call contexts and the
per-interpreter state (cf. tclOOInt.h of Tcl 8.6).

An object is a command plus a namespace of its own (`::oo::ObjN`, whose
path is `::oo::Helpers`, where `self`, `next` and `nextto` live, and which
holds the object's `my`).  A class is an object with class definitions.
The other oo_* modules work on these records: oo_chain builds call chains,
oo_call runs them, oo_context answers `self`/`next`, oo_life creates and
destroys objects, oo installs `::oo`.
"""

from rqs.tcl.errors import TclError
from rqs.tcl.state import Frame
from rqs.tcl.values import make_list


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
                 "declarer", "on_class", "leaf")

    def __init__(self, name, public, kind, declarer, on_class=True):
        self.name = name
        self.public = public
        self.kind = kind
        self.declarer = declarer        # the Class or Object defining it
        self.on_class = on_class        # a class's method (not one of an object's own)
        self.proc = self.body = self.params = self.prefix = self.func = None
        self.leaf = None                # (epoch, declared, variables used): rqs.tcl.oo_leaf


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
        self.fast = {}              # name -> (Context, Method, declared, LeafFrame or None)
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
