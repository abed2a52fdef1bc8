"""interp: child interpreters, aliases, hidden commands, limits (tclInterp.c).

A child is a new interpreter of the same class as its parent, with a command
named after it in the parent.  What the interp machinery knows about an
interpreter lives in its `assoc` under ASSOC_KEY (`record(interp)`), created
on first use: an interpreter that never meets `interp` pays nothing, and
nothing here runs on the evaluation path of an interpreter without limits.

Aliases are commands of the source interpreter that call the target
command (with its prefix words) in the target interpreter.  Results, return
codes and errors cross as Tcl's TclTransferResult moves them: an error keeps
its ::errorInfo trace and the receiving side adds its own command to it.

Limits (`interp limit`) are checked by a Python profile function installed
only while a limited child evaluates (see `Limits`): a runaway script, even
`while 1 {}`, gets Tcl's own `command count limit exceeded` or `time limit
exceeded` error.  The command count is approximate: it counts evaluation
steps, at least one per command, so a limit stops a script no later than
Tcl would.
"""

import sys
import threading
import time

from rqs.tcl.channels import channel_table
from rqs.tcl.ensemble import rewrite_usage
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclBreak, TclContinue, TclError, TclReturn
from rqs.tcl.execute import BREAK, CONTINUE, RETURN, Sig, complete_return
from rqs.tcl.safe import make_safe
from rqs.tcl.state import Command, Frame
from rqs.tcl.values import concat, join_list, make_dict, to_int, to_list, to_str

ASSOC_KEY = "rqs.tcl.interp"
STD_CHANNELS = ("stdin", "stdout", "stderr")

OPTIONS = ["alias", "aliases", "bgerror", "cancel", "children", "create", "debug", "delete",
           "eval", "exists", "expose", "hide", "hidden", "issafe", "invokehidden", "limit",
           "marktrusted", "recursionlimit", "slaves", "share", "target", "transfer"]
CHILD_OPTIONS = ["alias", "aliases", "bgerror", "debug", "eval", "expose", "hide", "hidden",
                 "issafe", "invokehidden", "limit", "marktrusted", "recursionlimit"]


class Record:
    """The interp machinery's view of one interpreter."""

    def __init__(self, parent=None, name=""):
        self.parent = parent
        self.name = name
        self.children = {}          # name -> child Interp, in creation order
        self.hidden = {}            # token -> Command
        self.aliases = {}           # token -> Alias (aliases defined in this interp)
        self.targets = set()        # aliases elsewhere whose target is this interp
        self.safe = False
        self.deleted = False
        self.cmd = None             # the child's command in the parent
        self.bgerror = ["::tcl::Bgerror"]
        self.debug_frame = 0
        self.limits = None
        self.running = 0            # evaluations of this interp in progress
        self.cancel = None          # (message, errorcode) of a pending interp cancel


def record(interp):
    rec = interp.assoc.get(ASSOC_KEY)
    if rec is None:
        rec = interp.assoc[ASSOC_KEY] = Record()
    return rec


def tcl_hash_order(keys):
    """The order Tcl's string-keyed hash table iterates `keys` in (inserted in
    this order): tclHash.c's string hash, 4 buckets growing 4x at 3 per bucket."""
    nbuckets, rebuild, mask = 4, 12, 3
    buckets = [[] for _ in range(nbuckets)]

    def index(key):
        h = 0
        for i, b in enumerate(key.encode("utf-8")):
            h = b if i == 0 else (h + (h << 3) + b) & 0xFFFFFFFF
        return h & mask
    count = 0
    for key in keys:
        buckets[index(key)].insert(0, key)
        count += 1
        if count >= rebuild:
            old = buckets
            nbuckets *= 4
            rebuild *= 4
            mask = (mask << 2) + 3
            buckets = [[] for _ in range(nbuckets)]
            for chain in old:
                for key2 in chain:
                    buckets[index(key2)].insert(0, key2)
    return [k for chain in buckets for k in chain]


def _path_error(path):
    return TclError(f'could not find interpreter "{path}"',
                    join_list(["TCL", "LOOKUP", "INTERP", path]))


def get_interp(interp, path):
    """The interpreter a path (a list of child names) names from `interp`."""
    s = to_str(path)
    cur = interp
    for word in to_list(path):
        rec = cur.assoc.get(ASSOC_KEY)
        child = rec.children.get(to_str(word)) if rec is not None else None
        if child is None:
            raise _path_error(s)
        cur = child
    return cur


def path_of(interp, ancestor):
    """The path of `interp` seen from `ancestor`, or None if not below it."""
    names = []
    while interp is not ancestor:
        rec = interp.assoc.get(ASSOC_KEY)
        if rec is None or rec.parent is None:
            return None
        names.append(rec.name)
        interp = rec.parent
    return names[::-1]


def _from_child(e):
    """An error of a child as its parent receives it (the trace kept, the
    parent's command to be added)."""
    out = TclError(e.message, e.errorcode)
    out.errorinfo = e.errorinfo
    out.logged = False
    return out


def _child_error(interp, child, message, code):
    """An error raised by an operation on `child`: as the child reports it,
    transferred to `interp` (so the trace reads 'invoked from within')."""
    e = TclError(message, code)
    if child is not interp:
        e.errorinfo = message
    return e


def _get_int(word):
    try:
        return to_int(word)
    except TclError as e:
        raise TclError(e.message, "TCL VALUE INTEGER") from None


def _unsafe(message):
    return TclError(message, "TCL OPERATION INTERP UNSAFE")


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


# ================================================================ evaluating
def _transfer(parent, child, r):
    """What `interp eval` gives its caller for the child's outcome `r`
    (Tcl_EvalObjEx at a top level, then TclTransferResult)."""
    if r.__class__ is not Sig:
        return r
    if r is BREAK or r is CONTINUE:
        return r
    value, code, level, opts = child.ret
    level -= 1
    if level > 0:
        parent.ret = (value, code, level, opts)
        return RETURN
    if code == 1:
        e = parent.return_error(value, opts or {})
        e.logged = False
        raise e
    return complete_return(parent, value, code, opts)


def run_in(parent, child, run):
    """Run run() (which evaluates in `child`) on behalf of `parent`: the
    child's limits apply, its errors are recorded there and transferred."""
    rec = record(child)
    if rec.deleted:
        raise TclError("attempt to call eval in deleted interpreter",
                       "TCL IDELETE {attempt to call eval in deleted interpreter}")
    limits = rec.limits
    rec.running += 1
    profile = sys.getprofile()
    try:
        if limits is not None and limits.active():
            r = limits.run(run)
        else:
            r = run()
    except TclError as e:
        if child is parent:
            raise
        child.record_error(e)
        raise _from_child(e) from None
    finally:
        rec.running -= 1
        if rec.running == 0:
            rec.cancel = None
        if rec.deleted:
            prec = record(parent)
            # a deleted caller that is still running fails its next command too
            sys.setprofile(_deleted_guard if prec.deleted and prec.running else profile)
    if child is parent:
        return r
    return _transfer(parent, child, r)


def child_eval(parent, child, script):
    """`interp eval`: evaluate script in child at its current level."""
    def run():
        # Tcl counts the commands' nesting, not the script's: the top unit is level 0
        child.depth -= 1
        try:
            return child.eval_unit(script, child.frame)
        finally:
            child.depth += 1
    return run_in(parent, child, run)


def invoke_hidden(parent, child, words):
    """Call hidden command words[0] of child at its current level (for a
    trusted parent's checked aliases, as Tcl's safe base does)."""
    token = to_str(words[0])
    cmd = record(child).hidden.get(token)
    if cmd is None:
        raise TclError(f'invalid hidden command name "{token}"',
                       join_list(["TCL", "LOOKUP", "HIDDENTOKEN", token]))
    return run_in(parent, child, lambda: child.invoke(cmd, list(words)))


def _eval(interp, child, args, usage):
    if not args:
        raise wrong_args(usage)
    script = to_str(args[0]) if len(args) == 1 else concat(args)
    return child_eval(interp, child, script)


# ================================================================ aliases
class Alias:
    """An alias: command `token` of `source` calling `words` in `target`."""

    def __init__(self, token, source, target, words):
        self.token = token
        self.source = source
        self.target = target
        self.words = words          # target command and prefix arguments
        self.cmd = None

    def __call__(self, interp, argv):
        words = self.words + list(argv[1:])
        try:
            r = self._invoke(interp, words)
        except TclError as e:
            raise self._rewrite(e, argv) from None
        srec = record(interp)
        if srec.deleted and srec.running:
            # the interpreter deleted itself: its next command fails (Tcl checks
            # before each command), but this one completes
            sys.setprofile(_deleted_guard)
        if srec.cancel is not None:
            message, code = srec.cancel
            srec.cancel = None
            raise TclError(message, code)
        return r

    def _invoke(self, interp, words):
        target = self.target
        if target is self.source:
            cmd = target.lookup_command(to_str(words[0]), target.global_ns)
            return target.invoke(cmd, words) if cmd is not None else target.unknown(words)
        if record(target).deleted:
            raise TclError("attempt to call eval in deleted interpreter", "TCL IDELETE")
        # the target's commands do not count against the source's limits
        profile = sys.getprofile()
        if profile is not None:
            sys.setprofile(None)
        try:
            return run_in(interp, target, lambda: _invoke_words(target, words))
        finally:
            if profile is not None:
                sys.setprofile(profile)

    def _rewrite(self, e, argv):
        """A wrong # args of the target names the alias, as Tcl rewrites it."""
        if e.errorcode == "TCL WRONGARGS":
            # its first words (the alias's target words) become the alias's name
            rewrite_usage(e, len(self.words), [argv[0]])
        return e

    def loops(self):
        """Whether following the alias (and the aliases it leads to) comes
        back to its own command: calling it would recurse for ever."""
        seen = self
        for _ in range(1000):
            nxt = seen.target.lookup_command(to_str(seen.words[0]), seen.target.global_ns)
            if nxt is None:
                return False
            if nxt is self.cmd:
                return True
            seen = _alias_of(nxt)
            if seen is None:
                return False
        return True

    def renamed(self, interp, cmd, oldfull):
        """After `rename` (Interp.rename_command's hook): a rename that makes
        a loop is undone and refused, as Tcl's TclPreventAliasLoop."""
        if self.loops():
            name = cmd.name
            interp.rename_command(cmd.fullname(), oldfull)
            raise _loop_error(name)

    def delete(self):
        """Remove the alias and its command (visible or hidden)."""
        srec = record(self.source)
        if srec.aliases.get(self.token) is self:
            del srec.aliases[self.token]
        record(self.target).targets.discard(self)
        cmd = self.cmd
        for token, hidden in list(srec.hidden.items()):
            if hidden is cmd:
                del srec.hidden[token]
        if cmd is not None and not cmd.deleted and cmd not in srec.hidden.values():
            cmd.ondelete = None
            self.source.delete_command(cmd)


def _loop_error(name):
    return TclError(f'cannot define or rename alias "{name}": would create a loop',
                    "TCL OPERATION INTERP ALIASLOOP")


def _deleted_guard(frame, event, arg):
    """Profile function armed when an interpreter deleted itself through an
    alias: the next command it would run raises Tcl's error instead."""
    if event == "call" and _counts(frame.f_code):
        sys.setprofile(None)
        raise TclError("attempt to call eval in deleted interpreter", "TCL IDELETE")


def _invoke_words(interp, words):
    cmd = interp.lookup_command(to_str(words[0]), interp.global_ns)
    if cmd is None:
        return interp.unknown(words)
    return interp.invoke(cmd, words)


def _alias_of(cmd):
    func = cmd.func
    return func if isinstance(func, Alias) else None


def create_alias(source, token, target, words):
    """`interp alias source token target cmd ?arg ...?`; returns the token."""
    srec = record(source)
    given = token
    alias = Alias(token, source, target, list(words))
    name = token if token.startswith("::") else "::" + token
    cmd = source.add_command(name, alias)   # replaces (and so deletes) a same-named alias
    alias.cmd = cmd
    if record(target).deleted:
        # the replaced command was the target interpreter's own
        cmd.ondelete = None
        source.delete_command(cmd)
        raise TclError(f'cannot define or rename alias "{given}": interpreter deleted')
    while token in srec.aliases:
        # the token of a renamed alias is taken: Tcl makes this one unique
        token = "::" + token
    alias.token = token
    if alias.loops():
        cmd.ondelete = None
        source.delete_command(cmd)
        raise _loop_error(given)
    cmd.ondelete = alias.delete
    srec.aliases[token] = alias
    record(target).targets.add(alias)
    return given


def _alias_describe(source, token):
    alias = record(source).aliases.get(token)
    return join_list([to_str(w) for w in alias.words]) if alias is not None else ""


def _alias_delete(source, token):
    alias = record(source).aliases.get(token)
    if alias is None:
        raise TclError(f'alias "{token}" not found', f"TCL LOOKUP ALIAS {token}")
    alias.delete()
    return ""


def _alias(interp, argv):
    if len(argv) < 4:
        raise wrong_args("interp alias slavePath slaveCmd ?masterPath masterCmd? ?arg ...?")
    source = get_interp(interp, argv[2])
    token = to_str(argv[3])
    if len(argv) == 4:
        return _alias_describe(source, token)
    if len(argv) == 5 and to_str(argv[4]) == "":
        return _alias_delete(source, token)
    if len(argv) > 5:
        target = get_interp(interp, argv[4])
        return create_alias(source, token, target, argv[5:])
    raise wrong_args("interp alias slavePath slaveCmd ?masterPath masterCmd? ?arg ...?")


def _aliases(child):
    return join_list(tcl_hash_order(record(child).aliases))


def _target(interp, argv):
    if len(argv) != 4:
        raise wrong_args("interp target path alias")
    path = to_str(argv[2])
    source = get_interp(interp, argv[2])
    token = to_str(argv[3])
    alias = record(source).aliases.get(token)
    if alias is None:
        raise TclError(f'alias "{token}" in path "{path}" not found',
                       f"TCL LOOKUP ALIAS {token}")
    names = path_of(alias.target, interp)
    if names is None:
        raise TclError(f'target interpreter for alias "{token}" in path "{path}" is '
                       "not my descendant", "TCL OPERATION INTERP TARGETSHROUDED")
    return join_list(names)


# ================================================================ hidden commands
def _add_hidden(interp, token, func):
    record(interp).hidden[token] = Command(token, func, interp.global_ns)


def hide_command(child, name, token, interp=None):
    """Move global command `name` of child into its hidden table as `token`."""
    if "::" in token:
        raise _child_error(interp, child, "cannot use namespace qualifiers in hidden "
                           "command token (rename)", "TCL VALUE HIDDENTOKEN")
    cmd = child.lookup_command(name, child.global_ns)
    if cmd is None:
        raise _child_error(interp, child, f'unknown command "{name}"',
                           join_list(["TCL", "LOOKUP", "COMMAND", name]))
    if cmd.ns is not child.global_ns:
        raise _child_error(interp, child, "can only hide global namespace commands "
                           "(use rename then hide)", "TCL HIDE NON_GLOBAL")
    rec = record(child)
    if token in rec.hidden:
        raise _child_error(interp, child, f'hidden command named "{token}" already exists',
                           "TCL HIDE ALREADY_HIDDEN")
    hidden = Command(token, cmd.func, child.global_ns, cmd.proc)
    hidden.strargs = cmd.strargs
    hidden.ondelete = cmd.ondelete
    cmd.ondelete = None     # hiding is no deletion: the hook goes with the command
    child.delete_command(cmd)
    rec.hidden[token] = hidden
    alias = _alias_of(cmd)
    if alias is not None:
        alias.cmd = hidden
    return ""


def expose_command(child, token, name, interp=None):
    """Move hidden command `token` of child back as global command `name`."""
    if "::" in name:
        raise _child_error(interp, child, "cannot expose to a namespace (use expose to "
                           "toplevel, then rename)", "TCL EXPOSE NON_GLOBAL")
    rec = record(child)
    hidden = rec.hidden.get(token)
    if hidden is None:
        raise _child_error(interp, child, f'unknown hidden command "{token}"',
                           join_list(["TCL", "LOOKUP", "HIDDENTOKEN", token]))
    if name in child.global_ns.commands:
        raise _child_error(interp, child, f'exposed command "{name}" already exists',
                           "TCL EXPOSE COMMAND_EXISTS")
    del rec.hidden[token]
    cmd = child.add_command("::" + name, hidden.func, hidden.proc)
    cmd.strargs = hidden.strargs
    cmd.ondelete = hidden.ondelete
    if hidden.proc is not None:
        hidden.proc.ns_cmd = cmd
    alias = _alias_of(cmd)
    if alias is not None:
        alias.cmd = cmd
    return ""


def _invokehidden(interp, child, args, usage):
    if record(interp).safe:
        raise _unsafe("not allowed to invoke hidden commands from safe interpreter")
    namespace = None
    from_global = False
    i = 0
    while i < len(args):
        word = to_str(args[i])
        if not word.startswith("-"):
            break
        opt = get_index(word, ["-global", "-namespace", "--"], "option")
        i += 1
        if opt == "--":
            break
        if opt == "-global":
            from_global = True
        else:
            if i >= len(args):
                raise wrong_args(usage)
            # Tcl makes the namespace if it is not there
            namespace = child.find_namespace(to_str(args[i]), child.global_ns, create=True)
            i += 1
    if i >= len(args):
        raise wrong_args(usage)
    words = list(args[i:])
    token = to_str(words[0])
    cmd = record(child).hidden.get(token)
    if cmd is None:
        raise _child_error(interp, child, f'invalid hidden command name "{token}"',
                           join_list(["TCL", "LOOKUP", "HIDDENTOKEN", token]))

    def run():
        if namespace is None and not from_global:
            return child.invoke(cmd, words)
        # -namespace / -global: a call frame of that namespace, one level above
        # the current one (or the global one), as Tcl pushes for it
        old = child.frame
        ns = namespace or child.global_ns
        base = child.global_frame if from_global else old
        child.frame = Frame(ns.vars, ns, base.level + 1, base, False, None)
        try:
            return child.invoke(cmd, words)
        finally:
            child.frame = old
    return run_in(interp, child, run)


# ================================================================ limits
class Limits:
    """The command and time limits of one interpreter.

    While the interpreter evaluates with a limit set, a profile function
    counts the calls of the compiled code and the command functions (an
    inline `while 1 {}` makes such calls too) and checks the limits.  A
    profile function that raises is switched off by Python; a one-shot
    trace function switches it back on at the next call, so a `catch` in
    the child cannot outrun an exceeded limit."""

    def __init__(self, interp):
        self.interp = interp
        self.cmd_value = None
        self.cmd_granularity = 1
        self.cmd_handlers = {}      # owner interp -> script
        self.time_limit = None      # seconds since the epoch (float)
        self.time_granularity = 10
        self.time_handlers = {}
        self.count = 0
        self.ticks = 0
        self.exceeded = False

    def active(self):
        return self.cmd_value is not None or self.time_limit is not None

    def run(self, func):
        old_profile = sys.getprofile()
        old_trace = sys.gettrace()
        self.check()
        hook = self._hook

        def rearm(frame, event, arg):
            sys.settrace(old_trace)
            sys.setprofile(hook)
        self.rearm = rearm
        # a coroutine started meanwhile (its own thread, rqs.tcl.coroutine) is
        # this interpreter's code too: its thread starts with the hook
        old_thread_profile = threading.getprofile()
        threading.setprofile(hook)
        sys.setprofile(hook)
        try:
            return func()
        finally:
            sys.setprofile(old_profile)
            sys.settrace(old_trace)
            threading.setprofile(old_thread_profile)

    def _hook(self, frame, event, arg):
        if event != "call":
            return
        if not _counts(frame.f_code):
            return
        self.count += 1
        self.ticks += 1
        if self.ticks >= 64 or self.exceeded or \
                (self.cmd_value is not None and self.count > self.cmd_value):
            # once exceeded, every step fails until the limit is raised
            self.ticks = 0
            try:
                sys.setprofile(None)
                self.check()
            except TclError:
                self.exceeded = True
                sys.settrace(self.rearm)
                raise
            self.exceeded = False
            sys.setprofile(self._hook)

    def check(self):
        """Raise Tcl's limit error when a limit is exceeded (after its
        handlers had their chance to raise it)."""
        if self.cmd_value is not None and self.count > self.cmd_value:
            self._call_handlers(self.cmd_handlers)
            if self.cmd_value is not None and self.count > self.cmd_value:
                raise TclError("command count limit exceeded", "TCL LIMIT COMMANDS")
        if self.time_limit is not None and time.time() >= self.time_limit:
            self._call_handlers(self.time_handlers)
            if self.time_limit is not None and time.time() >= self.time_limit:
                raise TclError("time limit exceeded", "TCL LIMIT TIME")

    def _call_handlers(self, handlers):
        for owner, script in list(handlers.items()):
            if record(owner).deleted:
                continue
            try:
                owner.eval_unit(script, owner.global_frame)
            except TclError:
                pass            # a failing handler leaves the limit as it is


_COUNTED = set()


def _counts(code):
    """Whether a call of `code` is a step of Tcl evaluation (compiled code or
    a command function)."""
    return code.co_filename in _COUNTED or code.co_name.startswith("cmd_")


def _counted_files():
    import rqs.tcl.compile as compile_mod
    import rqs.tcl.compile_control as compile_control
    import rqs.tcl.compile_vars as compile_vars
    for module in (compile_mod, compile_control, compile_vars):
        _COUNTED.add(module.__file__)


_counted_files()


_LIMIT_USAGE = "interp limit path limitType ?-option value ...?"


def _limit(interp, child, args, usage_head):
    if not args:
        raise wrong_args(f"{usage_head} limitType ?-option value ...?")
    kind = get_index(to_str(args[0]), ["commands", "time"], "limit type")
    if child is interp:
        raise TclError("limits on current interpreter inaccessible",
                       "TCL OPERATION INTERP SELF")
    rec = record(child)
    if rec.limits is None:
        rec.limits = Limits(child)
    lim = rec.limits
    if kind == "commands":
        names = ["-command", "-granularity", "-value"]
    else:
        names = ["-command", "-granularity", "-milliseconds", "-seconds"]
    opts = args[1:]

    def value_of(name):
        if name == "-command":
            handlers = lim.cmd_handlers if kind == "commands" else lim.time_handlers
            return handlers.get(interp, "")
        if name == "-granularity":
            return lim.cmd_granularity if kind == "commands" else lim.time_granularity
        if name == "-value":
            return "" if lim.cmd_value is None else lim.cmd_value
        if lim.time_limit is None:
            return ""
        ms = int(round(lim.time_limit * 1000))
        return ms // 1000 if name == "-seconds" else ms % 1000

    if not opts:
        return make_dict({n: value_of(n) for n in names})
    if len(opts) == 1:
        return value_of(get_index(to_str(opts[0]), names, "option"))
    if len(opts) % 2:
        raise wrong_args(f"{usage_head} {to_str(args[0])} ?-option value ...?")
    pending = {}
    for k in range(0, len(opts), 2):
        name = get_index(to_str(opts[k]), names, "option")
        word = opts[k + 1]
        s = to_str(word)
        if name == "-command":
            pending[name] = s
            continue
        if s == "" and name != "-granularity":
            pending[name] = None
            continue
        n = _get_int(word)
        if name == "-granularity" and n < 1:
            raise TclError("granularity must be at least 1", "TCL OPERATION INTERP BADVALUE")
        if name == "-value" and n < 0:
            raise TclError("command limit value must be at least 0",
                           "TCL OPERATION INTERP BADVALUE")
        if name == "-seconds" and n < 0:
            raise TclError("seconds must be at least 0", "TCL OPERATION INTERP BADVALUE")
        if name == "-milliseconds" and n < 0:
            raise TclError("milliseconds must be at least 0", "TCL OPERATION INTERP BADVALUE")
        pending[name] = n
    for name, value in pending.items():
        if name == "-command":
            handlers = lim.cmd_handlers if kind == "commands" else lim.time_handlers
            if value:
                handlers[interp] = value
            else:
                handlers.pop(interp, None)
        elif name == "-granularity":
            if kind == "commands":
                lim.cmd_granularity = value
            else:
                lim.time_granularity = value
        elif name == "-value":
            lim.cmd_value = value
    if kind == "time" and ("-seconds" in pending or "-milliseconds" in pending):
        secs = pending["-seconds"] if "-seconds" in pending else value_of("-seconds")
        millis = pending["-milliseconds"] if "-milliseconds" in pending \
            else value_of("-milliseconds")
        if secs is None or (secs == "" and millis in (None, "")):
            lim.time_limit = None       # `-seconds {}` lifts the time limit
        else:
            lim.time_limit = (secs or 0) + (millis or 0) / 1000.0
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


def _hide(interp, child, args, usage):
    if len(args) not in (1, 2):
        raise wrong_args(usage)
    if record(interp).safe:
        raise _unsafe("permission denied: safe interpreter cannot hide commands")
    name = to_str(args[0])
    token = to_str(args[1]) if len(args) == 2 else name
    return hide_command(child, name, token, interp)


def _expose(interp, child, args, usage):
    if len(args) not in (1, 2):
        raise wrong_args(usage)
    if record(interp).safe:
        raise _unsafe("permission denied: safe interpreter cannot expose commands")
    token = to_str(args[0])
    name = to_str(args[1]) if len(args) == 2 else token
    return expose_command(child, token, name, interp)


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
