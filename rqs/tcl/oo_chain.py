"""TclOO call chains (cf. tclOOCall.c of Tcl 8.6): which implementations a
method call runs, in which order, cached until a definition changes.

Filters come first, then mixins, the object's own methods and the class
hierarchy, each implementation as late in the chain as it occurs.  Also
the method listings (`info object methods`, the unknown-method message)
and a chain's description (`info object call`, `self call`).
"""

from rqs.tcl.oo_leaf import leaf_frame
from rqs.tcl.oo_model import Context
from rqs.tcl.values import make_list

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
        obj.fast.clear()            # (the object's commands hold these two)
        obj.fast_my.clear()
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
                (obj.fast if public else obj.fast_my)[name] = _fast_entry(ctx, m, declared)
    return ctx


def _fast_entry(ctx, m, declared):
    """The object command's cache entry for a chain that starts with body
    method m (rqs.tcl.oo_call.object_command, call_leaf): (context, method,
    declared variables, leaf frame or None, the frame's context pair, the
    proc, the declared names to link (no parameter's, each once), the argv
    length that binds by position alone or -1, the one name to link or None)."""
    proc = m.proc
    names = proc.simple_names or ()
    links = tuple(nm for nm in dict.fromkeys(declared)
                  if nm not in names and all(nm != p for p, _ in proc.params))
    argc = len(names) + 2 if proc.simple_names is not None else -1
    return (ctx, m, declared, leaf_frame(ctx, m, declared), (ctx, 0), proc, links, argc,
            links[0] if len(links) == 1 else None)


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


def unknown_chain(obj, public):
    """The object command without a method name: the `unknown` chain
    alone (no filters), as Tcl's FORCE_UNKNOWN; None when there is none."""
    b = _Builder(obj)
    _simple_chain(b, obj, "unknown", False, BUILDING_MIXINS, None)
    _simple_chain(b, obj, "unknown", False, 0, None)
    if not b.chain:
        return None
    return Context(obj, b.chain, True, None, 0, public)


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
