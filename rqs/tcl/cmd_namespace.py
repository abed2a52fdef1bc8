"""The `namespace` command (cf. tclNamesp.c)."""

from rqs.tcl.cmdargs import make_ensemble, wrong_args
from rqs.tcl.ensemble import ns_ensemble
from rqs.tcl.errors import TclError
from rqs.tcl.hash_order import hash_order
from rqs.tcl.state import Frame, Var
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import concat, join_list, make_list, to_list, to_str


def _ns_or_error(interp, name):
    ns = interp.find_namespace(name)
    if ns is None:
        raise _not_found(interp, name)
    return ns


def _not_found(interp, name):
    """tclsh's error for a namespace that does not exist: the current
    namespace is named for a relative name only."""
    where = "" if name.startswith("::") else f' in "{interp.frame.ns.name}"'
    return TclError(f'namespace "{name}" not found{where}',
                    join_list(["TCL", "LOOKUP", "NAMESPACE", name]))


def _ns_current(interp, a):
    if len(a) != 1:
        raise wrong_args("namespace current")
    return interp.frame.ns.name


def _ns_eval(interp, a):
    if len(a) < 3:
        raise wrong_args("namespace eval name arg ?arg...?")
    name = to_str(a[1])
    if not name and interp.frame.ns is not interp.global_ns:
        raise TclError('can\'t create namespace "": only global namespace can have empty name',
                       'TCL OPERATION NAMESPACE CREATEGLOBAL')
    ns = interp.find_namespace(name, None, create=True)
    script = to_str(a[2]) if len(a) == 3 else concat(a[2:])
    cur = interp.frame
    frame = Frame(ns.vars, ns, cur.level + 1, cur, False, ["namespace"] + list(a))
    try:
        return interp.eval_in(script, frame, f'in namespace eval "{ns.name}" script')
    finally:
        if interp.assoc.get(_DYING):
            _reap(interp)


def _ns_inscope(interp, a):
    if len(a) < 3:
        raise wrong_args("namespace inscope name arg ?arg...?")
    name = to_str(a[1])
    ns = _ns_or_error(interp, name)
    cur = interp.frame
    frame = Frame(ns.vars, ns, cur.level + 1, cur, False, ["namespace"] + list(a))
    script = to_str(a[2])
    if len(a) > 3:
        # the extra arguments are appended as list elements
        script = to_str(a[2]) + " " + join_list([to_str(x) for x in a[3:]])
    return interp.eval_in(script, frame, f'in namespace inscope "{ns.name}" script')


def _ns_exists(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace exists name")
    return 1 if interp.find_namespace(to_str(a[1])) is not None else 0


def _ns_delete(interp, a):
    if interp.assoc.get(_DYING):
        _reap(interp)
    found = []
    for x in a[1:]:         # every name is checked before any is deleted
        name = to_str(x)
        ns = interp.find_namespace(name)
        if ns is None:
            raise TclError(f'unknown namespace "{name}" in namespace delete command',
                           join_list(["TCL", "LOOKUP", "NAMESPACE", name]))
        found.append(ns)
    for ns in found:
        if ns is not interp.global_ns and _active(interp, ns):
            # as Tcl's: a namespace a `namespace eval` is in dies when that ends;
            # until then it is gone from its parent but keeps its contents
            if ns.parent is not None and ns.parent.children.get(ns.tail()) is ns:
                del ns.parent.children[ns.tail()]
            interp.assoc.setdefault(_DYING, set()).add(ns)
        else:
            interp.delete_namespace(ns)
    return ""


# namespaces deleted while a frame was in them: deleted when none is, at the
# end of a namespace eval or the next namespace delete (not on the call path)
_DYING = "rqs.tcl.namespace.dying"


def _active(interp, ns):
    """Whether a frame (namespace eval, a proc of it) is in ns (the global
    frame does not count, as in Tcl)."""
    f = interp.frame
    while f is not None:
        if f.ns is ns and f is not interp.global_frame:
            return True
        f = f.up
    return False


def _reap(interp):
    dying = interp.assoc[_DYING]
    for ns in [ns for ns in dying if not _active(interp, ns)]:
        dying.discard(ns)
        interp.delete_namespace(ns)


def _ns_qualifiers(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace qualifiers string")
    s = to_str(a[1])
    k = s.rfind("::")
    if k < 0:
        return ""
    head = s[:k]
    while head.endswith(":"):
        head = head[:-1]
    return head


def _ns_tail(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace tail string")
    s = to_str(a[1])
    k = s.rfind("::")
    return s if k < 0 else s[k + 2:]


def _ns_parent(interp, a):
    if len(a) > 2:
        raise wrong_args("namespace parent ?name?")
    ns = interp.frame.ns if len(a) == 1 else _ns_or_error(interp, to_str(a[1]))
    return "" if ns.parent is None else ns.parent.name


def _ns_children(interp, a):
    if len(a) > 3:
        raise wrong_args("namespace children ?name? ?pattern?")
    if len(a) < 2:
        ns = interp.frame.ns
    else:
        ns = _ns_or_error(interp, to_str(a[1]))
    names = [ns.children[k].name for k in hash_order(ns.children)]    # Tcl's hash order
    if len(a) == 3:
        pat = to_str(a[2])
        if not pat.startswith("::"):
            pat = ns.qualify(pat)
        names = [n for n in names if string_match(pat, n)]
    return make_list(names)


def _ns_code(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace code arg")
    s = to_str(a[1])
    if s.startswith("::namespace inscope "):
        return s
    return make_list(["::namespace", "inscope", interp.frame.ns.name, s])


def _ns_which(interp, a):
    args = [to_str(x) for x in a[1:]]
    kind = "-command"
    if len(args) == 2 and args[0] in ("-command", "-variable"):
        kind = args[0]
        args = args[1:]
    if len(args) != 1:
        raise wrong_args("namespace which ?-command? ?-variable? name")
    name = args[0]
    if kind == "-command":
        cmd = interp.lookup_command(name)
        return "" if cmd is None else cmd.fullname()
    f = interp.frame
    cell = interp.find_var(f, name, False)
    if cell is None or (not cell.defined() and cell.ns is None):
        return ""
    ns = cell.ns
    if ns is None:      # (a global made without its namespace recorded, as ::env)
        ns = interp.global_ns if any(c is cell for c in interp.global_ns.vars.values()) \
            else None
        if ns is None:
            return ""
    for k, c in ns.vars.items():
        if c is cell:
            return ns.qualify(k)
    return ""


def _ns_export(interp, a):
    ns = interp.frame.ns
    args = [to_str(x) for x in a[1:]]
    if not args:
        return make_list(list(ns.exports))
    if args[0] == "-clear":
        ns.exports = []
        args = args[1:]
    for p in args:
        if "::" in p:
            raise TclError(f'invalid export pattern "{p}": pattern can\'t specify a namespace',
                           "TCL EXPORT INVALID")
        if p not in ns.exports:
            ns.exports.append(p)
    interp.commands_changed()       # (ensembles list the exported commands)
    return ""


def _ns_import(interp, a):
    args = [to_str(x) for x in a[1:]]
    force = False
    if args and args[0] == "-force":
        force = True
        args = args[1:]
    cur = interp.frame.ns
    if not args:
        return make_list([n for n, c in cur.commands.items() if c.origin is not None])
    for pat in args:
        if not pat:
            raise TclError("empty import pattern", "TCL IMPORT EMPTY")
        head, tail = interp.split_qualified(pat)
        if head is None:
            raise TclError(f'no namespace specified in import pattern "{pat}"',
                           "TCL IMPORT ORIGIN")
        src = interp.find_namespace(head, cur)
        if src is None:
            raise TclError(f'unknown namespace in import pattern "{pat}"',
                           join_list(["TCL", "LOOKUP", "NAMESPACE", pat]))
        if src is cur:
            raise TclError('import pattern "%s" tries to import from namespace "%s" into itself'
                           % (pat, src.tail()), "TCL IMPORT SELF")
        for n, c in list(src.commands.items()):
            if not string_match(tail, n):
                continue
            if not any(string_match(e, n) for e in src.exports):
                continue
            if n in cur.commands and not force:
                ex = cur.commands[n]
                if ex.origin is not None and _origin(ex) is _origin(c):
                    continue
                raise TclError(f'can\'t import command "{n}": already exists',
                               "TCL IMPORT OVERWRITE")
            link = c
            while link is not None:
                if link.ns is cur and link.name == n:
                    raise TclError(f'import pattern "{pat}" would create a loop containing '
                                   f'command "{link.fullname()}"', "TCL IMPORT LOOP")
                link = link.origin
            # an import calls what it was imported from (origin: that command, which a
            # redefinition replaces in place)
            holder = []
            imp = interp.add_command(cur.qualify(n), _imported(holder), proc=_origin(c).proc)
            holder.append(imp)
            imp.origin = c
            c.imports.append(imp)
    return ""


def _imported(holder):
    """The function of an imported command (holder[0]): it calls the
    command it was imported from, as that is now."""
    def imported(interp, argv):
        return interp.invoke(holder[0].origin, argv)
    return imported


def _origin(c):
    while c.origin is not None:
        c = c.origin
    return c


def _ns_forget(interp, a):
    cur = interp.frame.ns
    for x in a[1:]:
        pat = to_str(x)
        head, tail = interp.split_qualified(pat)
        if head is None:
            for n, c in list(cur.commands.items()):
                if c.origin is not None and string_match(pat, n):
                    interp.delete_command(c)
            continue
        src = interp.find_namespace(head, cur)
        if src is None:
            raise TclError(f'unknown namespace in namespace forget pattern "{pat}"',
                           join_list(["TCL", "LOOKUP", "NAMESPACE", pat]))
        # what was imported (under any name now) from, or originally defined
        # as, the matching commands of src
        for c in list(cur.commands.values()):
            if c.origin is None:
                continue
            for o in (c.origin, _origin(c)):
                if o.ns is src and string_match(tail, o.name):
                    interp.delete_command(c)
                    break
    return ""


def _ns_origin(interp, a):
    if len(a) != 2:
        raise wrong_args("namespace origin name")
    name = to_str(a[1])
    cmd = interp.lookup_command(name)
    if cmd is None:
        raise TclError(f'invalid command name "{name}"',
                       join_list(["TCL", "LOOKUP", "COMMAND", name]))
    return _origin(cmd).fullname()


def _ns_path(interp, a):
    ns = interp.frame.ns
    if len(a) == 1:
        return make_list([p.name for p in ns.path if not p.deleted])
    if len(a) != 2:
        raise wrong_args("namespace path ?pathList?")
    out = []
    for x in to_list(a[1]):
        out.append(_ns_or_error(interp, to_str(x)))
    ns.path = out
    interp.commands_changed()
    return ""


def _ns_unknown(interp, a):
    """namespace unknown ?script?: the handler of commands not found from
    the current namespace (unset: the global one's, by default ::unknown)."""
    if len(a) > 2:
        raise wrong_args("namespace unknown ?script?")
    ns = interp.frame.ns
    if len(a) == 1:
        handler = getattr(ns, "unknown", None)
        if handler:
            return make_list(list(handler))
        return "::unknown" if ns is interp.global_ns else ""
    words = list(to_list(a[1]))
    ns.unknown = words or None
    return make_list(words)


def _ns_upvar(interp, a):
    if len(a) < 2 or len(a) % 2 != 0:
        raise wrong_args("namespace upvar ns ?otherVar myVar ...?")
    ns = _ns_or_error(interp, to_str(a[1]))
    f = interp.frame
    for i in range(2, len(a), 2):
        other = to_str(a[i])
        local = to_str(a[i + 1])
        if "::" in other:
            cell = interp.find_var(Frame(ns.vars, ns, 0, None, False), other, True)
        else:       # the variable of that namespace, created there (no global fallback)
            cell = ns.vars.get(other)
            if cell is None:
                cell = ns.vars[other] = Var()
                cell.ns = ns
        f.vars[local] = cell
    return ""


cmd_namespace = make_ensemble("namespace", {
    "children": _ns_children, "code": _ns_code, "current": _ns_current,
    "delete": _ns_delete, "ensemble": ns_ensemble, "eval": _ns_eval, "exists": _ns_exists, "export": _ns_export,
    "forget": _ns_forget, "import": _ns_import, "inscope": _ns_inscope,
    "origin": _ns_origin, "parent": _ns_parent, "path": _ns_path,
    "qualifiers": _ns_qualifiers, "tail": _ns_tail, "unknown": _ns_unknown, "upvar": _ns_upvar,
    "which": _ns_which,
}, names=["children", "code", "current", "delete", "ensemble", "eval", "exists", "export",
          "forget", "import", "inscope", "origin", "parent", "path", "qualifiers", "tail",
          "unknown", "upvar", "which"], skip=1)


COMMANDS = {"namespace": cmd_namespace}

