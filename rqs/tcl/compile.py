"""Compile parsed Tcl scripts to Python closures (cf. Tcl's tclCompile.c).

A compiled script is a *runner* `run(frame) -> value | Sig`.  Each command
becomes a closure `cmd(frame)`; the runner calls them in order and returns
early when one yields a control signal (BREAK, CONTINUE, RETURN), so loops
and procs handle break/continue/return without Python exceptions.

A few core commands (set incr append lappend if while for foreach expr
return break continue catch) are compiled inline when their words allow it.
Inline code stays valid only while no command of that name is redefined:
compiler.epoch[0] changes whenever a command with an inlined name is
created, renamed or deleted (after start-up), and inline closures then fall
back to a normal call.  Command lookups at a call site are cached against
compiler.cmd_epoch[0].  Both counters belong to one interpreter.

Error traces follow tclsh: within one evaluation unit (a proc body, a
script given to eval/uplevel/source, a top-level script) the innermost
command that failed is logged once ("while executing" / "invoked from
within"); the unit's caller adds its own context line, e.g.
'(procedure "p" line 3)'.  Line numbers count from the unit's start, so
inline bodies are compiled with their offset in the unit.
"""

import gc

import rqs.tcl.expr as E
from rqs.tcl.compile_runners import RUNNER_CODES, make_runner, too_deep  # noqa: F401
from rqs.tcl.errors import TclError
from rqs.tcl.execute import RETURN, Sig, command_exception, log_error, signal_exception
from rqs.tcl.parser import Context, Script, VarRef, Word, parse_script
from rqs.tcl.values import to_list, to_str

DIRECT = 2      # `in_proc` value for direct evaluation (a file's top level)
# commands still inlined in direct evaluation: they hold no nested scripts
DIRECT_INLINED = {"set", "incr", "append", "lappend", "break", "continue", "return"}


class Compiler:
    """Compiles scripts for one interpreter, caching by source text.

    `inline` maps a command name to its inline compiler (rqs.tcl.builtins
    gathers them from rqs.tcl.compile_vars and rqs.tcl.compile_control)."""

    def __init__(self, interp, inline):
        self.interp = interp
        self.inline = inline
        self.units = {}
        self.bodies = {}
        self.exprs = {}
        self.epoch = [0]            # bumped when an inlined command is redefined
        self.cmd_epoch = [0]        # bumped on every change to a command table
        self.shadowed = set()       # inlined names that no longer mean the builtin
        self.nesting = 0            # scripts and [..] being compiled, one in another
        self.too_deep = False       # set when one was too deep: its unit is not cached

    # -- entry points ---------------------------------------------------
    def unit(self, src, direct=False):
        """The runner for a script evaluated as a unit outside a proc
        (direct: evaluated command by command, as a file's top level)."""
        key = (src, direct)
        r = self.units.get(key)
        if r is None or r.epoch != self.epoch[0]:
            outer, self.too_deep = self.too_deep, False
            r = self.compile_script(src, 0, DIRECT if direct else False)
            r = Unit(r, self.epoch[0])
            if len(self.units) > 5000:
                self.units.clear()
            if not self.too_deep:       # (compiled deeper down, it could be fine)
                self.units[key] = r
            self.too_deep = outer or self.too_deep
        return r.run

    def proc_body(self, src):
        r = self.bodies.get(src)
        if r is None or r.epoch != self.epoch[0]:
            r = Unit(self.compile_script(src, 0, True), self.epoch[0])
            if len(self.bodies) > 5000:
                self.bodies.clear()
            self.bodies[src] = r
        return r.run

    def expr(self, src):
        """Compiled expression (closure frame -> value), cached."""
        r = self.exprs.get(src)
        if r is None or r[1] != self.epoch[0]:
            r = (E.compile_expr(self, src, 0, False), self.epoch[0])
            if len(self.exprs) > 5000:
                self.exprs.clear()
            self.exprs[src] = r
        return r[0]

    def cond(self, src):
        """Compiled condition (closure frame -> bool), cached."""
        key = ("cond", src)
        r = self.exprs.get(key)
        if r is None or r[1] != self.epoch[0]:
            r = (E.compile_cond(self, src, 0, False), self.epoch[0])
            self.exprs[key] = r
        return r[0]

    # -- scripts --------------------------------------------------------
    def compile_script(self, src, base, in_proc, tail=False, script=None, ctx=None):
        """Runner for src whose first line is line base+1 of its unit.

        With tail (a proc body), a final plain `return VALUE` just yields
        VALUE: the same result without a return signal.  `script` and `ctx`
        are src already parsed (a command substitution's) and its context."""
        if self._nest():
            return too_deep
        # compiling makes many long-lived objects and no garbage: keep the
        # cyclic collector from rescanning them all again and again
        try:
            if not gc.isenabled():
                return self._compile_script(src, base, in_proc, tail, script, ctx)
            gc.disable()
            try:
                return self._compile_script(src, base, in_proc, tail, script, ctx)
            finally:
                gc.enable()
        finally:
            self.nesting -= 1

    def _nest(self):
        """Enter a nested compilation; True (and not entered) past Tcl's
        limit, which counts them with the evaluation levels: 5/4 of the
        nesting limit (TclCompileScript)."""
        self.nesting += 1
        if self.interp.depth + self.nesting < self.interp.max_nesting * 5 // 4 + 6:
            return False
        self.nesting -= 1
        self.too_deep = True
        return True

    def _compile_script(self, src, base, in_proc, tail, script, ctx):
        if script is None:
            script = parse_script(src, in_proc == DIRECT)
            ctx = Context(src, base, in_proc)
        cmds, texts, lines = [], [], []
        last = len(script.commands) - 1 if tail and script.error is None else -1
        for k, cmd in enumerate(script.commands):
            line = base + cmd.line
            if k == last and len(cmd.words) == 2 and cmd.words[0].literal == "return" \
                    and "return" not in self.shadowed and not cmd.words[1].expand \
                    and not (cmd.words[1].literal or "").startswith("-"):
                cmds.append(self._tail_return(cmd.words[1], ctx))
            else:
                cmds.append(self.compile_command(cmd, ctx))
            texts.append(cmd.text)
            lines.append(line)
        if script.error is not None:
            err = script.error

            def parse_fail(f, err=err):
                e = TclError(err.message, err.errorcode)
                e.syntax = True
                raise e
            parse_fail.syntax = True        # (a runner of its own: no `single` fast path)
            cmds.append(parse_fail)
            texts.append(script.error_text)
            lines.append(base + script.error_line)
        return make_runner(cmds, texts, lines, self.interp, in_proc == DIRECT, tail)

    def _tail_return(self, word, ctx):
        g = self.word_getter(word, ctx)
        generic = self.generic_command([_RETURN_WORD, word], ctx)
        EPOCH = self.epoch
        ep = EPOCH[0]

        parts = getattr(g, "expr_parts", None)
        if parts is not None:
            # `return [expr {...}]`: the expression itself (two calls less)
            e, t0, l0 = parts

            def tail_expr(f):
                if EPOCH[0] != ep:
                    return generic(f)
                try:
                    return e(f)
                except TclError as err:
                    if not err.logged:
                        log_error(err, t0, l0)
                    raise
            tail_expr.tail_expr = (e, t0, l0, EPOCH, ep)   # (_tail_expr_runner)
            return tail_expr

        def tail_return(f):
            if EPOCH[0] != ep:
                return generic(f)
            return g(f)
        return tail_return

    def _dict_with_body(self, words, ctx):
        """A dict command whose body word is compiled here (see InlineBody)."""
        bw = words[-1]
        runner = self.compile_script(bw.literal, ctx.line_of(bw.pos) - 1, ctx.in_proc)
        w = Word([bw.literal], braced=True, pos=bw.pos)
        w.literal = InlineBody(bw.literal, runner)
        return self.generic_command(list(words[:-1]) + [w], ctx)

    def compile_command(self, cmd, ctx):
        words = cmd.words
        first = words[0]
        if ctx.in_proc is True and first.literal == "dict" and len(words) >= 4 and \
                words[1].literal in _DICT_BODIES and words[-1].braced and \
                not any(w.expand for w in words):
            return self._dict_with_body(words, ctx)
        if first.literal is not None and not first.expand:
            name = first.literal
            fn = self.inline.get(name)
            if fn is not None and name not in self.shadowed and \
                    (ctx.in_proc != DIRECT or name in DIRECT_INLINED) and \
                    not any(w.expand for w in words):
                self.current = (cmd.text, ctx.base + cmd.line)
                generic = _Lazy(lambda: self.generic_command(words, ctx))
                try:
                    fast = fn(self, words, ctx, generic)
                except TclError:
                    fast = None         # the normal call reports any error at run time
                if fast is not None:
                    return fast
                return self.generic_command(words, ctx)
        return self.generic_command(words, ctx)

    # -- words ----------------------------------------------------------
    def word_getter(self, w, ctx):
        """Closure frame -> value for one word (no expansion)."""
        if w.literal is not None:
            v = w.literal
            return lambda f: v
        parts = w.parts
        if len(parts) == 1:
            return self.part_getter(parts[0], ctx)
        getters = [self.part_getter(p, ctx) for p in parts]
        if len(parts) == 2 and type(parts[0]) is str:
            # "text$var", the commonest concatenation, without the list
            text, g1 = parts[0], getters[1]

            def concat_text(f):
                v = g1(f)
                return text + (v if v.__class__ is str else to_str(v))
            return concat_text

        def concat(f):
            return "".join([to_str(g(f)) for g in getters])
        return concat

    def part_getter(self, p, ctx):
        if type(p) is str:
            return lambda f: p
        if type(p) is VarRef:
            return self.var_getter(p, ctx)
        # command substitution, part of the same unit; evaluated directly,
        # a nested evaluation (cmdsub_direct) instead of a nested compilation
        if ctx.in_proc == DIRECT:
            return self._cmdsub(p, ctx)
        if self._nest():
            return too_deep
        try:
            return self._cmdsub(p, ctx)
        finally:
            self.nesting -= 1

    def _cmdsub(self, p, ctx):
        if p.commands is not None:
            # parsed with the enclosing source: its positions and lines are ctx's
            script, sub_ctx, line0 = Script(p.commands), ctx, ctx.base
        else:
            line0 = ctx.line_of(p.pos) - 1
            script = parse_script(p.script)
            sub_ctx = Context(p.script, line0, ctx.in_proc)
        if len(script.commands) == 1 and script.error is None and ctx.in_proc != DIRECT:
            cmd = script.commands[0]
            c0 = self.compile_command(cmd, sub_ctx)
            t0, l0 = cmd.text, line0 + cmd.line
            interp = self.interp

            def cmdsub1(f):
                try:
                    r = c0(f)
                except TclError as e:
                    if not e.logged:
                        log_error(e, t0, l0)
                    raise
                if r.__class__ is Sig:
                    if r is not RETURN:
                        interp.sig_cmd = (t0, l0)
                    raise signal_exception(interp, r)
                return r
            inline_expr = getattr(c0, "inline_expr", None)
            if inline_expr is not None:
                return self._cmdsub_expr(cmdsub1, inline_expr, t0, l0)
            return cmdsub1
        runner = self.compile_script(p.script, line0, ctx.in_proc, script=script, ctx=sub_ctx)
        interp = self.interp
        if ctx.in_proc == DIRECT:
            # evaluated directly, [script] is a nested evaluation, as in
            # tclsh (Tcl_EvalEx), and counts toward the nesting limit
            def cmdsub_direct(f):
                interp.depth += 1
                try:
                    if interp.depth > interp.max_nesting:
                        raise TclError("too many nested evaluations (infinite loop?)",
                                       "TCL LIMIT STACK")
                    r = runner(f)
                finally:
                    interp.depth -= 1
                if r.__class__ is Sig:
                    raise signal_exception(interp, r)
                return r
            return cmdsub_direct

        def cmdsub(f):
            r = runner(f)
            if r.__class__ is Sig:
                raise signal_exception(interp, r)
            return r
        return cmdsub

    def _cmdsub_expr(self, cmdsub1, inline_expr, t0, l0):
        """[expr {...}] compiled inline: the expression itself, one call less
        than through the expr command's closure (it returns no signals);
        cmdsub1 once `expr` is redefined."""
        e, ep = inline_expr
        EPOCH = self.epoch

        def cmdsub_expr(f):
            if EPOCH[0] != ep:
                return cmdsub1(f)
            try:
                return e(f)
            except TclError as err:
                if not err.logged:
                    log_error(err, t0, l0)
                raise
        cmdsub_expr.expr_parts = (e, t0, l0)
        cmdsub_expr.expr_epoch = (EPOCH, ep)    # (_call_factory)
        return cmdsub_expr

    def var_getter(self, ref, ctx):
        interp = self.interp
        name = ref.name
        read_var = interp.read_var
        if ref.index is None:
            def getvar(f):
                c = f.vars.get(name)
                if c is not None:
                    v = c.value
                    if v is not None:
                        return v
                return read_var(f, name)
            return getvar
        idx_parts = ref.index
        if len(idx_parts) == 1 and type(idx_parts[0]) is str:
            idx = idx_parts[0]

            def getelem_const(f):
                c = f.vars.get(name)
                if c is not None:
                    a = c.arr
                    if a is not None:
                        v = a.get(idx)
                        if v is not None:
                            return v
                return read_var(f, name, idx)
            return getelem_const
        ig = self.index_getter(idx_parts, ctx)

        def getelem(f):
            i = ig(f)
            c = f.vars.get(name)
            if c is not None:
                a = c.arr
                if a is not None:
                    v = a.get(i)
                    if v is not None:
                        return v
            return read_var(f, name, i)
        return getelem

    def index_getter(self, parts, ctx):
        """Closure frame -> str for an array index."""
        if not parts:
            return lambda f: ""
        if len(parts) == 1:
            g = self.part_getter(parts[0], ctx)
            return lambda f: to_str(g(f))
        gs = [self.part_getter(p, ctx) for p in parts]
        return lambda f: "".join([to_str(g(f)) for g in gs])

    # -- generic invocation ----------------------------------------------
    def generic_command(self, words, ctx):
        interp = self.interp
        lookup = interp.lookup_command
        unknown = interp.unknown
        CMD_EPOCH = self.cmd_epoch
        getters = [self.word_getter(w, ctx) for w in words]
        expand = [w.expand for w in words]
        site = [-1, None, None, None]       # epoch, namespace, command, name

        def call(f, argv):
            name = argv[0]
            if site[0] == CMD_EPOCH[0] and site[1] is f.ns and site[3] == name:
                cmd = site[2]
            else:
                sname = name if name.__class__ is str else to_str(name)
                cmd = lookup(sname, f.ns)
                site[0] = CMD_EPOCH[0]
                site[1] = f.ns
                site[2] = cmd
                site[3] = sname
            if cmd is None:
                r = unknown(argv)
                if r is None:
                    return ""
                return r
            try:
                r = cmd.func(interp, argv)
            except TclError:
                raise
            except Exception as e:
                return command_exception(interp, e, argv)
            if r is None:
                return ""
            return r

        if any(expand):
            def run_expand(f):
                argv = []
                for g, x in zip(getters, expand):
                    if x:
                        argv.extend(to_list(g(f)))
                    else:
                        argv.append(g(f))
                if not argv:
                    return ""
                return call(f, argv)
            return run_expand
        n = len(getters)
        if n <= 6:
            lit = words[0].literal
            # plain $name words are read inline by the generated closure
            # and an [expr {...}] word is evaluated inline
            kinds = tuple("v" if _plain_var(w) else
                          "e" if hasattr(g, "expr_epoch") else "g"
                          for w, g in zip(words, getters))
            varnames = [w.parts[0].name if k == "v" else None for w, k in zip(words, kinds)]
            exprs = [g.expr_parts + g.expr_epoch[1:] if k == "e" else (None,) * 4
                     for g, k in zip(getters, kinds)]
            factory = _call_factory(n, lit is not None, kinds)
            return factory(interp, lookup, unknown, CMD_EPOCH, site,
                           lit, getters, varnames, interp.read_var, exprs, self.epoch)
        return lambda f: call(f, [g(f) for g in getters])


_RETURN_WORD = Word(["return"])
_FACTORIES = {}

# A deliberate fast path (most commands have at most six words): the call
# closure of such a command is generated from this template, once per shape
# of its words, so the words are evaluated inline (a plain $name read from
# its cell) and the command lookup is cached per call site.  It calls the
# command as generic_command's call() does, through command_exception.
_CALL_TEMPLATE = """
def factory(interp, lookup, unknown, CMD_EPOCH, site, name0, getters, varnames,
            read_var, exprs, EPOCH):
    {unpack}
    {unpack_names}
    {unpack_exprs}
    def run(f):
{reads}
        argv = [{args}]
        if site[0] == CMD_EPOCH[0] and site[1] is f.ns{namecheck}:
            cmd = site[2]
        else:
            name = argv[0]
            sname = name if name.__class__ is str else to_str(name)
            cmd = lookup(sname, f.ns)
            site[0] = CMD_EPOCH[0]
            site[1] = f.ns
            site[2] = cmd
            site[3] = sname
        if cmd is None:
            r = unknown(argv)
            return "" if r is None else r
        try:
            r = cmd.func(interp, argv)
        except TclError:
            raise
        except Exception as e:
            return command_exception(interp, e, argv)
        if r is None:
            return ""
        return r
    return run
"""


def _plain_var(w):
    return (not w.expand and len(w.parts) == 1 and type(w.parts[0]) is VarRef
            and w.parts[0].index is None)


_EXPR_TEMPLATE = """        if EPOCH[0] == ep{i}:
            try:
                v{i} = e{i}(f)
            except TclError as err:
                if not err.logged:
                    log_error(err, t{i}, l{i})
                raise
        else:
            v{i} = g{i}(f)
"""

_READ_TEMPLATE = """        c = f.vars.get(n{i})
        v{i} = c.value if c is not None else None
        if v{i} is None:
            v{i} = read_var(f, n{i})
"""


def _call_factory(n, literal_name, kinds):
    """A closure factory for an n-word command (generated once per shape):
    the words are evaluated inline (plain variables read directly) and the
    command lookup is cached."""
    key = (n, literal_name, kinds)
    fac = _FACTORIES.get(key)
    if fac is None:
        names = [f"g{i}" for i in range(n)]
        args = []
        reads = []
        for i in range(n):
            # words are evaluated left to right, as Tcl does
            if i == 0 and literal_name:
                args.append("name0")
            elif kinds[i] == "v":
                args.append(f"v{i}")
                reads.append(_READ_TEMPLATE.format(i=i))
            elif kinds[i] == "e":
                args.append(f"v{i}")
                reads.append(_EXPR_TEMPLATE.format(i=i))
            else:
                args.append(f"v{i}")
                reads.append(f"        v{i} = g{i}(f)\n")
        unpack = ", ".join(names) + ", = getters"
        unpack_names = ", ".join(f"n{i}" for i in range(n)) + ", = varnames"
        unpack_exprs = "".join(f"e{i}, t{i}, l{i}, ep{i} = exprs[{i}]; "
                               for i in range(n) if kinds[i] == "e") or "pass"
        src = _CALL_TEMPLATE.format(unpack=unpack, unpack_names=unpack_names,
                                    unpack_exprs=unpack_exprs,
                                    reads="".join(reads) or "        pass",
                                    args=", ".join(args),
                                    namecheck="" if literal_name else " and site[3] == argv[0]")
        env = {"TclError": TclError, "command_exception": command_exception,
               "to_str": to_str, "log_error": log_error}
        exec(src, env)
        fac = _FACTORIES[key] = env["factory"]
    return fac


class InlineBody(str):
    """A literal body word of a library command that Tcl compiles inline in a
    proc (`dict for`, `dict map`, `dict with`, `dict update`): a string like
    any other, carrying the body compiled in the enclosing unit, which
    interp.eval_body runs directly (no extra trace level, unit lines)."""

    def __new__(cls, text, runner):
        self = super().__new__(cls, text)
        self.runner = runner
        return self


# dict subcommands whose last word is a body Tcl 8.6 compiles inside procs
_DICT_BODIES = {"for", "map", "with", "update"}


class _Lazy:
    """The normal-call closure of an inlined command, compiled only if the
    inline code ever has to fall back to it (after a redefinition)."""

    __slots__ = ("make", "fn")

    def __init__(self, make):
        self.make = make
        self.fn = None

    def __call__(self, f):
        fn = self.fn
        if fn is None:
            fn = self.fn = self.make()
        return fn(f)


class Unit:
    __slots__ = ("run", "epoch")

    def __init__(self, run, epoch):
        self.run = run
        self.epoch = epoch
