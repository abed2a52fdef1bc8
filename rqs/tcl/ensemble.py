"""Ensembles: commands made of subcommands, configured by `namespace
ensemble` (cf. tclEnsemble.c).

An `Ensemble` is the command function of a user ensemble: it picks the
subcommand (exact, or a unique prefix with -prefixes), maps it to its
target command prefix (-map, else the namespace's command of that name,
limited to -subcommands or to the exported commands) and calls the target
with the -parameters and the remaining words.  A wrong # args error of the
target is reported with the words the user typed ("a b d ?e?" rather than
"bb foo d ?e?"), as Tcl's ensemble rewrite does.

The built-in ensembles (`string`, `dict`, `info`, ...) keep the fast
table dispatch of cmdargs.make_ensemble; `install` adds their subcommands
as `::tcl::NAME::SUB` commands, and `namespace ensemble configure` sees
them as ensembles mapping each subcommand there.  Configuring one swaps
its command function for an Ensemble with that map.
"""

import re

from rqs.tcl.cmdargs import ensemble_choices, get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.execute import BREAK, CONTINUE, Sig, log_error
from rqs.tcl.state import Command
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import join_list, make_list, to_bool, to_dict, to_list, to_str

_CREATE_OPTIONS = ["-command", "-map", "-parameters", "-prefixes", "-subcommands", "-unknown"]
_CONFIG_OPTIONS = ["-map", "-namespace", "-parameters", "-prefixes", "-subcommands", "-unknown"]
_BAD_CODES = {2: "return", 3: "break", 4: "continue"}


class Ensemble:
    """The configuration and dispatch of one ensemble command."""

    def __init__(self, ns):
        self.ns = ns                # the namespace its subcommands live in
        self.cmd = None             # its Command
        self.map = {}               # subcommand -> list of words (a command prefix)
        self.subcommands = []
        self.unknown = []
        self.prefixes = True
        self.parameters = []
        self.cache = None           # (command epoch, table, sorted names, resolved targets)

    # -- the subcommand table --
    def _target_name(self, name):
        return name if self.ns.parent is None else self.ns.qualify(name)

    def table(self, interp):
        """(subcommand -> target prefix, sorted subcommands) as the ensemble
        sees them now; kept until a command or export list changes (the
        interpreter's command epoch) or the ensemble is configured."""
        epoch = interp.compiler.cmd_epoch[0]
        cache = self.cache
        if cache is not None and cache[0] == epoch:
            return cache[1], cache[2]
        if self.subcommands:
            table = {n: self.map.get(n) or [self._target_name(n)] for n in self.subcommands}
        elif self.map:
            table = self.map
        else:
            ns = self.ns
            table = {n: [self._target_name(n)] for n in ns.commands
                     if any(string_match(p, n) for p in ns.exports)}
        names = sorted(table)
        self.cache = (epoch, table, names, {})
        return table, names

    def target_command(self, interp, name):
        """The Command a target's first word names (from the global
        namespace), remembered with the table."""
        resolved = self.cache[3]
        cmd = resolved.get(name)
        if cmd is None:
            cmd = resolved[name] = interp.lookup_command(name, interp.global_ns)
        return cmd

    def no_match(self, word, names):
        if not names:
            return TclError(f'unknown subcommand "{word}": namespace {self.ns.name} '
                            "does not export any commands",
                            join_list(["TCL", "LOOKUP", "SUBCOMMAND", word]))
        kind = "unknown or ambiguous" if self.prefixes else "unknown"
        return TclError(f'{kind} subcommand "{word}": must be {ensemble_choices(names)}',
                        join_list(["TCL", "LOOKUP", "SUBCOMMAND", word]))

    def find(self, interp, word):
        """(full subcommand name, target prefix) for `word`, else (names, None)."""
        table, names = self.table(interp)
        target = table.get(word)
        if target is not None:
            return word, target
        if self.prefixes and word:
            hits = [n for n in names if n.startswith(word)]
            if len(hits) == 1:
                return hits[0], table[hits[0]]
        return names, None

    # -- dispatch --
    def __call__(self, interp, argv):
        np_ = len(self.parameters)
        if len(argv) < 2 + np_:
            raise wrong_args(join_list([to_str(argv[0])] + self.parameters)
                             + " subcommand ?arg ...?")
        if self.ns.deleted:
            raise TclError("ensemble activated for deleted namespace",
                           "TCL ENSEMBLE DELETED")   # (cannot normally happen)
        word = to_str(argv[1 + np_])
        sub, target = self.find(interp, word)
        if target is None:
            sub, target = self.ask_unknown(interp, argv, word, sub)
            if target is None:
                return sub           # the handler's command ran
        params = list(argv[1:1 + np_])
        source = [argv[0]] + params + [sub]
        stack = interp.assoc.setdefault("ensemble sources", [])
        if sub != word:
            _spell_fix(stack, argv[1 + np_], sub)
        stack.append(source)
        try:
            return call_rewritten(interp, list(target) + params + list(argv[2 + np_:]),
                                  source, len(target) + np_,
                                  self.target_command(interp, to_str(target[0])))
        finally:
            # by identity: a coroutine switch may interleave ensemble calls
            for k in range(len(stack) - 1, -1, -1):
                if stack[k] is source:
                    del stack[k]
                    break

    def ask_unknown(self, interp, argv, word, names):
        """No subcommand `word`: run the -unknown handler (once).  Returns
        (sub, target) to dispatch to, or (result, None) when the handler's
        replacement command has run."""
        if not self.unknown:
            raise self.no_match(word, names)
        words = list(self.unknown) + [self.cmd.fullname()] + list(argv[1:])
        r = _run_handler(interp, words)
        if r.__class__ is Sig:
            code = 3 if r is BREAK else 4 if r is CONTINUE else \
                interp.ret[1] if interp.ret[2] == 0 else 2
            e = TclError(f"unknown subcommand handler returned bad code: "
                         f"{_BAD_CODES.get(code, code)}", "TCL ENSEMBLE UNKNOWN_RESULT")
            e.errorinfo = (e.message + "\n    result of ensemble unknown subcommand handler: "
                           + join_list(words))
            e.logged = False
            raise e
        try:
            prefix = list(to_list(r))
        except TclError as e:
            e.errorinfo = (e.message + "\n    while parsing result of ensemble unknown "
                           "subcommand handler")
            e.logged = False
            raise
        np_ = len(self.parameters)
        if not prefix:
            sub, target = self.find(interp, word)
            if target is None:
                raise self.no_match(word, sub)
            return sub, target
        params = list(argv[1:1 + np_])
        return call_rewritten(interp, prefix + params + list(argv[2 + np_:]),
                              None, 0), None

    # -- configuration --
    def option(self, name):
        """The value of configuration option `name` (one of _CONFIG_OPTIONS)."""
        if name == "-map":
            return _dict_value(self.map)
        if name == "-namespace":
            return self.ns.name
        if name == "-parameters":
            return make_list(list(self.parameters))
        if name == "-prefixes":
            return 1 if self.prefixes else 0
        if name == "-subcommands":
            return make_list(list(self.subcommands))
        return make_list(list(self.unknown))

    def configure(self, name, value, ns):
        """Set option `name` (checked: a bad value changes nothing); the
        command names of a -map are qualified relative to namespace `ns`."""
        self.cache = None
        if name == "-map":
            m = {}
            for k, v in to_dict(value).items():
                words = list(to_list(v))
                if not words:
                    raise TclError("ensemble subcommand implementations must be non-empty "
                                   "lists", "TCL ENSEMBLE EMPTY_TARGET")
                w0 = to_str(words[0])
                if not w0.startswith("::"):
                    words[0] = ns.qualify(w0)
                m[k] = words
            self.map = m
        elif name == "-parameters":
            self.parameters = [to_str(x) for x in to_list(value)]
        elif name == "-prefixes":
            self.prefixes = to_bool(value)
        elif name == "-subcommands":
            self.subcommands = [to_str(x) for x in to_list(value)]
        elif name == "-unknown":
            self.unknown = list(to_list(value))
        else:
            raise TclError("option -namespace is read-only", "TCL ENSEMBLE READ_ONLY")


def _spell_fix(stack, typed, full):
    """A subcommand abbreviated in a word an enclosing ensemble passed on
    (one of its -parameters) is shown in full in that ensemble's usage
    errors too (Tcl's TclSpellFix): the word is found by identity."""
    for source in reversed(stack):
        for j, w in enumerate(source):
            if w is typed:
                source[j] = full
                return


def _dict_value(m):
    return make_list([x for k, v in m.items() for x in (k, make_list(list(v)))])


def _run_handler(interp, words):
    """Run the -unknown handler's command; its error is traced as Tcl does."""
    cmd = interp.lookup_command(to_str(words[0]))
    try:
        r = interp.unknown(words) if cmd is None else interp.invoke(cmd, words)
    except TclError as e:
        if not e.logged:
            log_error(e, join_list([to_str(w) for w in words]), 1)
        e.errorinfo += "\n    (ensemble unknown subcommand handler)"
        e.logged = False
        raise
    return "" if r is None else r


_WORD = re.compile(r'\s*(?:\{[^{}]*\}|"[^"]*"|\S+)')


def rewrite_usage(e, n_inserted, source):
    """A wrong # args error of a command an ensemble called: its first
    n_inserted words become the words typed (Tcl's ensemble rewrite)."""
    m = e.message
    head = 'wrong # args: should be "'
    if not m.startswith(head) or not m.endswith('"') or e.errorinfo != m:
        return
    usage = m[len(head):-1]
    pos = 0
    for _ in range(n_inserted):
        w = _WORD.match(usage, pos)
        if w is None:
            return
        pos = w.end()
    traced = e._info is not None
    e.message = head + join_list([to_str(x) for x in source]) + usage[pos:] + '"'
    e.args = (e.message,)
    if traced:
        e.errorinfo = e.message


def call_rewritten(interp, argv, source, n_inserted, cmd=None):
    """Call the command argv[0] (resolved from the global namespace unless
    given as `cmd`) with argv; a wrong # args error names the `source` words
    instead of the first n_inserted words of argv."""
    if cmd is None:
        cmd = interp.lookup_command(to_str(argv[0]), interp.global_ns)
    try:
        r = interp.unknown(argv) if cmd is None else interp.invoke(cmd, argv)
    except TclError as e:
        if source is not None and e.errorcode == "TCL WRONGARGS":
            rewrite_usage(e, n_inserted, source)
        raise
    return "" if r is None else r


# ---------------------------------------------------------------- lookup

def _origin(cmd):
    while cmd.origin is not None:
        cmd = cmd.origin
    return cmd


def builtin_ensemble(interp, func):
    """An Ensemble describing the built-in ensemble whose fast command
    function is `func` (cmdargs.make_ensemble), or None."""
    table = getattr(func, "ensemble_table", None)
    if table is None:
        return None
    ns = _builtin_namespace(func.ensemble_name)
    ens = Ensemble(interp.find_namespace(ns, interp.global_ns, create=True))
    ens.map = {sub: [f"{ns}::{sub}"] for sub in table}
    return ens


def _builtin_namespace(name):
    """Where a built-in ensemble's subcommands live: ::tcl::string for
    `string`, ::tcl::prefix for `tcl::prefix`."""
    return "::tcl::" + name.rsplit("::", 1)[-1]


def lookup_ensemble(interp, name):
    """(Command, Ensemble or None) for command `name`; unknown command error."""
    cmd = interp.lookup_command(name)
    if cmd is None:
        raise TclError(f'unknown command "{name}"', join_list(["TCL", "LOOKUP", "COMMAND", name]))
    cmd = _origin(cmd)
    f = cmd.func
    if isinstance(f, Ensemble):
        return cmd, f
    return cmd, builtin_ensemble(interp, f)


# ---------------------------------------------------------------- namespace ensemble

def _ens_create(interp, a):
    args = a[2:]
    if len(args) % 2:
        raise wrong_args("namespace ensemble create ?option value ...?")
    ns = interp.frame.ns
    ens = Ensemble(ns)
    name = ns.name
    for i in range(0, len(args), 2):
        opt = get_index(to_str(args[i]), _CREATE_OPTIONS, "option")
        if opt == "-command":
            name = to_str(args[i + 1])
            if not name.startswith("::"):
                name = ns.qualify(name)
        else:
            ens.configure(opt, args[i + 1], ns)
    cmd = interp.add_command(name, ens)
    ens.cmd = cmd
    _delete_with_namespace(interp, ns, cmd)
    return cmd.fullname()


def _delete_with_namespace(interp, ns, cmd):
    """An ensemble command goes when its namespace is deleted."""
    prev = ns.ondelete

    def hook():
        if prev is not None:
            prev()
        if not cmd.deleted:
            interp.delete_command(cmd)
    ns.ondelete = hook


def _ens_configure(interp, a):
    if len(a) < 3 or (len(a) > 4 and len(a) % 2 == 0):
        raise wrong_args("namespace ensemble configure cmdname ?-option value ...? ?arg ...?")
    name = to_str(a[2])
    cmd, ens = lookup_ensemble(interp, name)
    if ens is None:
        raise TclError(f'"{name}" is not an ensemble command',
                       join_list(["TCL", "LOOKUP", "ENSEMBLE", name]))
    if len(a) == 3:
        return make_list([x for opt in _CONFIG_OPTIONS for x in (opt, ens.option(opt))])
    if len(a) == 4:
        return ens.option(get_index(to_str(a[3]), _CONFIG_OPTIONS, "option"))
    # check every option before changing any, on a copy
    new = Ensemble(ens.ns)
    new.__dict__.update(ens.__dict__)
    for i in range(3, len(a), 2):
        new.configure(get_index(to_str(a[i]), _CONFIG_OPTIONS, "option"), a[i + 1],
                      interp.frame.ns)
    if isinstance(cmd.func, Ensemble):
        cmd.func.__dict__.update(new.__dict__)
    else:
        new.cmd = cmd       # a built-in ensemble now dispatches as configured
        cmd.func = new
        interp.commands_changed()
    return ""


def _ens_exists(interp, a):
    if len(a) != 3:
        raise wrong_args("namespace ensemble exists cmdname")
    cmd = interp.lookup_command(to_str(a[2]))
    if cmd is None:
        return 0
    f = _origin(cmd).func
    return 1 if isinstance(f, Ensemble) or hasattr(f, "ensemble_table") else 0


def ns_ensemble(interp, a):
    """`namespace ensemble create|configure|exists` (argv from `ensemble`)."""
    if len(a) < 2:
        raise wrong_args("namespace ensemble subcommand ?arg ...?")
    sub = get_index(to_str(a[1]), ["configure", "create", "exists"], "subcommand")
    return {"configure": _ens_configure, "create": _ens_create, "exists": _ens_exists}[sub](
        interp, a)


# ---------------------------------------------------------------- built-ins

def _direct(name, sub, func, skip):
    """The command ::tcl::NAME::SUB: the subcommand function called with
    the argv it expects; its usage errors name the command as called."""
    lead = [name, sub][skip:]
    usage_head = f'wrong # args: should be "{name} {sub}'

    def direct(interp, argv):
        try:
            return func(interp, lead + list(argv[1:]))
        except TclError as e:
            if e.errorcode == "TCL WRONGARGS" and e.message.startswith(usage_head):
                rewrite_usage(e, 2, [argv[0]])
            raise
    direct.__name__ = direct.__qualname__ = f"cmd_{name}_{sub}"
    return direct


def install(interp):
    """Add each built-in ensemble's subcommands as ::tcl::NAME::SUB."""
    tcl_ns = interp.find_namespace("::tcl", interp.global_ns, create=True)
    for cmd in list(interp.global_ns.commands.values()) + list(tcl_ns.commands.values()):
        table = getattr(cmd.func, "ensemble_table", None)
        if table is None:
            continue
        ns = interp.find_namespace(_builtin_namespace(cmd.func.ensemble_name),
                                   interp.global_ns, create=True)
        # straight into the new namespace: a fresh interpreter has nothing there to
        # replace, and this runs for every interpreter (add_command costs 40x more)
        for sub, func in _directs(cmd.func).items():
            if sub not in ns.commands:
                ns.commands[sub] = Command(sub, func, ns)
    interp.commands_changed()


_DIRECTS = {}


def _directs(ensemble_func):
    """{subcommand: its ::tcl::NAME::SUB function} of a built-in ensemble,
    made once (they do not depend on the interpreter)."""
    d = _DIRECTS.get(ensemble_func)
    if d is None:
        name, skip = ensemble_func.ensemble_name, ensemble_func.ensemble_skip
        d = _DIRECTS[ensemble_func] = {sub: _direct(name, sub, func, skip)
                                       for sub, func in ensemble_func.ensemble_table.items()}
    return d
