"""interp: the command, creating and deleting children (tclInterp.c).

A child is a new interpreter of the same class as its parent, with a command
named after it in the parent.  The parts of `interp` live in interp_record
(what it knows of each interpreter), interp_eval (evaluating across
interpreters), interp_alias, interp_hidden and interp_limits; this module
imports them, none of them imports it.
"""

from rqs.tcl.channels import channel_table
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclBreak, TclContinue, TclError, TclReturn
from rqs.tcl.interp_alias import (_alias, _alias_delete, _alias_describe, _aliases, _target,
                                  create_alias)
from rqs.tcl.interp_eval import _eval
from rqs.tcl.interp_hidden import _add_hidden, _expose, _hide, _invokehidden, hide_command
from rqs.tcl.interp_limits import _LIMIT_USAGE, _limit
from rqs.tcl.interp_record import (ASSOC_KEY, STD_CHANNELS, _get_int, _unsafe, get_interp,
                                   record, tcl_hash_order)
from rqs.tcl.safe import make_safe
from rqs.tcl.values import join_list, make_dict, to_list, to_str

OPTIONS = ["alias", "aliases", "bgerror", "cancel", "children", "create", "debug", "delete",
           "eval", "exists", "expose", "hide", "hidden", "issafe", "invokehidden", "limit",
           "marktrusted", "recursionlimit", "slaves", "share", "target", "transfer"]
CHILD_OPTIONS = ["alias", "aliases", "bgerror", "debug", "eval", "expose", "hide", "hidden",
                 "issafe", "invokehidden", "limit", "marktrusted", "recursionlimit"]
SAFE_ALIASES = ("::tcl::mathfunc::min", "::tcl::mathfunc::max", "clock")


# ================================================================ creating
def create_child(parent, name, safe=False):
    """A new child interpreter `name` of `parent` (with its command there)."""
    child = type(parent)()
    prec = record(parent)
    rec = record(child)
    rec.parent = parent
    rec.name = name
    rec.safe = safe or prec.safe
    child.max_nesting = parent.max_nesting
    prec.children[name] = child
    for attr in ("stdout", "stderr", "stdin"):
        if hasattr(parent, attr):
            setattr(child, attr, getattr(parent, attr))
    mine = channel_table(child).channels
    theirs = channel_table(parent).channels
    for std in STD_CHANNELS:
        # every interpreter shares the process's standard channels
        if std in theirs:
            mine[std] = theirs[std]
        else:
            mine.pop(std, None)
    if rec.safe:
        make_safe(child, lambda n: hide_command(child, n, n),
                  lambda token, func: _add_hidden(child, token, func))
        for std in STD_CHANNELS:
            mine.pop(std, None)
    cmd = parent.add_command("::" + name, _child_command(child))
    cmd.ondelete = lambda: delete_interp(child)
    rec.cmd = cmd
    if rec.safe:
        # as tclsh: min and max (Tcl_MakeSafe), then clock (a safe API on unsafe
        # features) are aliases to the trusted parent's commands
        for alias in SAFE_ALIASES:
            if parent.lookup_command(alias, parent.global_ns) is not None:
                create_alias(child, alias, parent, [alias])
    return child


def delete_interp(child):
    """Delete `child` with its children, its aliases and the aliases that
    target it; its command in the parent goes too."""
    rec = record(child)
    if rec.deleted:
        return
    rec.deleted = True
    for grandchild in list(rec.children.values()):
        delete_interp(grandchild)
    for alias in list(rec.targets):
        alias.delete()
    for alias in list(rec.aliases.values()):
        alias.delete()
    parent = rec.parent
    if parent is not None:
        prec = record(parent)
        if prec.children.get(rec.name) is child:
            del prec.children[rec.name]
        cmd = rec.cmd
        if cmd is not None and not cmd.deleted:
            cmd.ondelete = None
            parent.delete_command(cmd)
    table = channel_table(child)
    for name, chan in list(table.channels.items()):
        table.remove(name)
        if name in STD_CHANNELS:
            continue
        if getattr(chan, "shares", 0):
            chan.shares -= 1
            continue
        try:
            chan.close()
        except Exception:       # a failing close must not stop the deletion
            pass


def _create(interp, argv):
    safe = False
    path = None
    last = False
    i = 2
    while i < len(argv):
        if not last and to_str(argv[i]).startswith("-"):
            opt = get_index(to_str(argv[i]), ["-safe", "--"], "option")
            if opt == "-safe":
                safe = True
                i += 1
                continue
            i += 1
            last = True
        if path is not None:
            raise wrong_args("interp create ?-safe? ?--? ?path?")
        if i < len(argv):
            path = argv[i]
        i += 1
    if path is not None:
        words = [to_str(w) for w in to_list(path)] or [""]    # Tcl makes {} a child ""
        parent = get_interp(interp, join_list(words[:-1])) if len(words) > 1 else interp
        name = words[-1]
        result = to_str(path)
    else:
        parent = interp
        k = 0
        while interp.lookup_command(f"interp{k}") is not None \
                or f"interp{k}" in record(interp).children:
            k += 1
        name = result = f"interp{k}"
    if name in record(parent).children:
        raise TclError(f'interpreter named "{name}" already exists, cannot create')
    create_child(parent, name, safe or record(interp).safe)
    return result


def _delete(interp, argv):
    for path in argv[2:]:
        child = get_interp(interp, path)
        if child is interp:
            raise TclError("cannot delete the current interpreter",
                           "TCL OPERATION INTERP DELETESELF")
        delete_interp(child)
    return ""


# ================================================================ the rest
def _recursionlimit(interp, child, args, usage):
    if len(args) > 1:
        raise wrong_args(usage)
    if not args:
        return child.max_nesting
    if record(interp).safe:
        raise _unsafe("permission denied: safe interpreters cannot change recursion limit")
    n = _get_int(args[0])
    if n <= 0:
        raise TclError("recursion limit must be > 0", "TCL OPERATION INTERP BADLIMIT")
    if n > 0x7FFFFFFF:
        raise TclError("integer value too large to represent",
                       "ARITH IOVERFLOW {integer value too large to represent}")
    child.max_nesting = n
    if child is interp and interp.depth >= n:
        raise TclError("falling back due to new recursion limit", "TCL RECURSION")
    return n


def _bgerror(interp, child, args, usage):
    if len(args) > 1:
        raise wrong_args(usage)
    rec = record(child)
    if args:
        try:
            words = to_list(args[0])
        except TclError:
            words = []
        if not words:
            raise TclError("cmdPrefix must be list of length >= 1",
                           "TCL OPERATION INTERP BGERRORFORMAT")
        rec.bgerror = [to_str(w) for w in words]
    return join_list(rec.bgerror)


def background_error(interp, e):
    """Report TclError `e` of a background script (an `after` event) as Tcl
    does: to the `interp bgerror` handler (called with the message and the
    options dict), or with the default handler to a `bgerror` proc if there
    is one, else its ::errorInfo to stderr."""
    rec = interp.assoc.get(ASSOC_KEY)
    prefix = rec.bgerror if rec is not None else ["::tcl::Bgerror"]
    interp.record_error(e)
    if prefix == ["::tcl::Bgerror"] and interp.lookup_command("::tcl::Bgerror") is None:
        if interp.lookup_command("::bgerror") is None:
            _to_stderr(interp, e.errorinfo + "\n")
            return
        words = ["bgerror", e.message]
    else:
        opts = make_dict({"-code": 1, "-level": 0, "-errorcode": e.errorcode,
                          "-errorinfo": e.errorinfo, "-errorline": e.line})
        words = list(prefix) + [e.message, opts]
    try:
        interp.call_command(words)
    except TclError as failed:
        _to_stderr(interp, "error in background error handler:\n" + failed.errorinfo + "\n")
    except (TclBreak, TclContinue, TclReturn):
        pass                # a handler's other return codes are ignored


def _to_stderr(interp, text):
    chan = channel_table(interp).channels.get("stderr")
    if chan is not None:
        try:
            chan.write(text)
            chan.flush()
        except TclError:
            pass


def _debug(interp, child, args, usage):
    rec = record(child)
    if not args:
        return join_list(["-frame", str(rec.debug_frame)])
    get_index(to_str(args[0]), ["-frame"], "debug option")
    if len(args) == 1:
        return rec.debug_frame
    if len(args) > 2:
        raise wrong_args(usage)
    from rqs.tcl.values import to_bool
    if to_bool(args[1]):
        rec.debug_frame = 1     # a one-way switch, as in Tcl
    return rec.debug_frame


def _marktrusted(interp, child):
    if record(interp).safe:
        raise _unsafe("permission denied: safe interpreter cannot mark trusted")
    record(child).safe = False
    return ""


def _share(interp, argv, transfer):
    if len(argv) != 5:
        raise wrong_args(f"interp {'transfer' if transfer else 'share'} "
                         "srcPath channelId destPath")
    source = get_interp(interp, argv[2])
    name = to_str(argv[3])
    dest = get_interp(interp, argv[4])
    src_table = channel_table(source)
    chan = src_table.get(name)
    dest_table = channel_table(dest)
    if dest_table.channels.get(name) is not chan:
        dest_table.add(chan)
        if not transfer:
            chan.shares = getattr(chan, "shares", 0) + 1
    if transfer and source is not dest:
        src_table.remove(name)
    return ""


def _cancel(interp, argv):
    args = list(argv[2:])
    unwind = False
    while args and to_str(args[0]).startswith("-"):
        opt = get_index(to_str(args[0]), ["-unwind", "--"], "option")
        args.pop(0)
        if opt == "--":
            break
        unwind = True
    if len(args) > 2:
        raise wrong_args("interp cancel ?-unwind? ?--? ?path? ?result?")
    target = get_interp(interp, args[0]) if args else interp
    if len(args) == 2:
        message = to_str(args[1])
    else:
        message = "eval unwound" if unwind else "eval canceled"
    code = join_list(["TCL", "CANCEL", "IUNWIND" if unwind else "ICANCEL", message])
    if target is interp:
        raise TclError(message, code)
    rec = record(target)
    if rec.running:
        rec.cancel = (message, code)
    return ""


def _path_arg(interp, argv, usage):
    if len(argv) > 3:
        raise wrong_args(usage)
    return get_interp(interp, argv[2]) if len(argv) == 3 else interp


def _exists(interp, argv):
    if len(argv) > 3:
        raise wrong_args("interp exists ?path?")
    try:
        _path_arg(interp, argv, "")
    except TclError:
        return 0
    return 1


def _children(interp, argv, usage):
    child = _path_arg(interp, argv, usage)
    return join_list(tcl_hash_order(record(child).children))


# the subcommands shared by `interp NAME path ...` and the child command
def _shared(interp, child, opt, args, usage):
    if opt == "alias":
        if len(args) >= 1:
            token = to_str(args[0])
            if len(args) == 1:
                return _alias_describe(child, token)
            if to_str(args[1]) == "":
                if len(args) == 2:
                    return _alias_delete(child, token)
            else:
                return create_alias(child, token, interp, args[1:])
        raise wrong_args(f"{usage} aliasName ?targetName? ?arg ...?")
    if opt == "eval":
        return _eval(interp, child, args, f"{usage} arg ?arg ...?")
    if opt == "invokehidden":
        return _invokehidden(interp, child, args,
                             f"{usage} ?-namespace ns? ?-global? ?--? cmd ?arg ..?")
    if opt == "hide":
        return _hide(interp, child, args, f"{usage} cmdName ?hiddenCmdName?")
    if opt == "expose":
        return _expose(interp, child, args, f"{usage} hiddenCmdName ?cmdName?")
    if opt == "limit":
        return _limit(interp, child, args, usage)
    if opt == "recursionlimit":
        return _recursionlimit(interp, child, args, f"{usage} ?newlimit?")
    if opt == "bgerror":
        return _bgerror(interp, child, args, f"{usage} ?cmdPrefix?")
    if opt == "debug":
        return _debug(interp, child, args, f"{usage} ?-frame ?bool??")
    if args:
        raise wrong_args(usage)
    if opt == "aliases":
        return _aliases(child)
    if opt == "hidden":
        return join_list(list(record(child).hidden))
    if opt == "issafe":
        return 1 if record(child).safe else 0
    if opt == "marktrusted":
        return _marktrusted(interp, child)
    raise AssertionError(opt)


def _child_command(child):
    def run(interp, argv):
        if len(argv) < 2:
            raise wrong_args(f"{to_str(argv[0])} cmd ?arg ...?")
        opt = get_index(to_str(argv[1]), CHILD_OPTIONS, "option")
        if record(child).deleted:
            raise TclError(f'invalid command name "{to_str(argv[0])}"')
        return _shared(interp, child, opt, list(argv[2:]), f"{to_str(argv[0])} {opt}")
    return run


_PATH_USAGE = {
    "eval": "path arg ?arg ...?",
    "invokehidden": "path ?-namespace ns? ?-global? ?--? cmd ?arg ..?",
    "hide": "path cmdName ?hiddenCmdName?", "expose": "path hiddenCmdName ?cmdName?",
    "recursionlimit": "path ?newlimit?", "bgerror": "path ?cmdPrefix?",
    "debug": "path ?-frame ?bool??", "marktrusted": "path",
}


def cmd_interp(interp, argv):
    """interp subcommand ?arg ...?"""
    if len(argv) < 2:
        raise wrong_args("interp cmd ?arg ...?")
    opt = get_index(to_str(argv[1]), OPTIONS, "option")
    if opt == "create":
        return _create(interp, argv)
    if opt == "delete":
        return _delete(interp, argv)
    if opt == "alias":
        return _alias(interp, argv)
    if opt == "target":
        return _target(interp, argv)
    if opt in ("share", "transfer"):
        return _share(interp, argv, opt == "transfer")
    if opt == "cancel":
        return _cancel(interp, argv)
    if opt == "exists":
        return _exists(interp, argv)
    if opt in ("children", "slaves"):
        return _children(interp, argv, f"interp {opt} ?path?")
    if opt in ("aliases", "hidden", "issafe"):
        child = _path_arg(interp, argv, f"interp {opt} ?path?")
        return _shared(interp, child, opt, [], f"interp {opt}")
    if opt == "limit":
        if len(argv) < 4:
            raise wrong_args(_LIMIT_USAGE)
        child = get_interp(interp, argv[2])
        return _limit(interp, child, list(argv[3:]), f"interp limit {to_str(argv[2])}")
    usage = _PATH_USAGE[opt]
    if len(argv) < 3 or (opt == "marktrusted" and len(argv) != 3) \
            or (opt == "recursionlimit" and len(argv) > 4):
        raise wrong_args(f"interp {opt} {usage}")
    child = get_interp(interp, argv[2])
    if opt == "eval" and len(argv) < 4:
        raise wrong_args(f"interp {opt} {usage}")
    return _shared(interp, child, opt, list(argv[3:]), f"interp {opt} path")


COMMANDS = {"interp": cmd_interp}
