"""A coroutine's proc body as one Python generator: the fast path of
rqs.tcl.coroutine for simple generator procs.

A greenlet switch costs more than a whole resume does in tclsh, so a
coroutine whose command is a proc with a body made only of commands that
cannot reach any other Tcl code runs as a Python generator instead: `yield`
in that body is a Python `yield`, and resuming it is `gen.send(value)` on
the resumer's own stack.  Such a body ("safe") has, at any depth of while,
for, if and foreach (of one loop variable) with literal bodies and conditions:
  - `yield ?word?` and `set name [yield ?word?]`;
  - set, incr, append, lappend of local scalars, expr, break, continue,
    return, and while/for/if/foreach without yield made of those (compiled
    as usual);
  - words that are literals, local scalars, or the substitution of one of
    set/incr/append/lappend/expr; conditions and expressions that call no
    function and substitute no command;
  - calls of procs that cannot yield: a proc whose body is made of the
    commands above (without yield) and calls of such procs
    (_Generator.yield_free); it runs as any proc call does, on the
    resumer's stack, with the coroutine's frame as its caller's.
No trace can be set on its variables (nothing else can reach its frame),
and no Tcl code runs in it but these, as long as no command of those names
is redefined (compiler.epoch, and each command's function checked by name
and cmd_epoch: a proc redefined or traced, a built-in replaced) and
`yield` is still the built-in.  If that
changes while the coroutine lives, the generator asks (MIGRATE) to be run
on a stack of its own from then on, and calls its commands normally there
(rqs.tcl.coroutine then drives it on the greenlet or thread of the general
design).

The body becomes the source of one generator function (a Tcl loop a Python
loop), so a resume runs one Python frame, not a chain of `yield from`.
Each command is the compiler's own closure, its error logged with its text
and line as the runners of rqs.tcl.compile do; the proc's own line is
added as by Proc.call.
"""

import re
import weakref

import rqs.tcl.cmd_format as cmd_format
import rqs.tcl.cmd_list as cmd_list
import rqs.tcl.expr as E
from rqs.tcl.cmd_proc import Proc, cmd_apply, proc_signal
from rqs.tcl.errors import TclError, TclReturn
from rqs.tcl.errorstack import note_call
from rqs.tcl.execute import (BREAK, CONTINUE, RETURN, Sig, command_exception, log_error,
                             signal_exception)
from rqs.tcl.parser import CmdSub, Context, VarRef, if_clauses, parse_script
from rqs.tcl.state import Var, new_frame
from rqs.tcl.values import to_list, to_str

# what the generator yields when it must go on on a stack of its own
MIGRATE = object()

_VAR_CMDS = {"set", "incr", "append", "lappend"}
# commands that only compute a value from their arguments (no variable, no
# script): called as usual while they still are these built-ins
_PURE = {name: cmd_list.COMMANDS[name] for name in (
    "list", "llength", "lindex", "lrange", "concat", "join", "split", "lrepeat", "lreverse",
    "linsert", "lreplace")}
_PURE["format"] = cmd_format.COMMANDS["format"]
# the commands of a safe body that never end with a signal (a proc may)
_RESULT_ONLY = set(_PURE) | _VAR_CMDS | {"expr"}
_FUNC_CALL = re.compile(r"[A-Za-z0-9_]\s*\(")
_TRUE = {"1", "true", "yes", "on"}
_MAX_NESTING = 8        # Tcl loops/ifs nested in each other (Python allows 20 blocks)
_MAX_CALL_DEPTH = 8     # procs judged inside each other (yield_free)


class _NoCmd:
    func = None


_NO_CMD = _NoCmd()      # a site's command while its name finds none
# compiled bodies by proc: (body, epoch, generator function or None)
_cache = weakref.WeakKeyDictionary()
# and of lambdas, by (body, namespace): (epoch, generator function or None)
_lambdas = {}


def start(interp, target, argv, yield_func):
    """(generator, frame, argv for proc_signal, whether it calls procs) that
    runs command `target` with argv, a proc or `apply` of a lambda; None where the body is not
    safe (or the command is traced, or argv is wrong: the normal call
    reports it)."""
    if target.traces is not None:
        return None
    if target.func is cmd_apply:
        return _start_lambda(interp, argv, yield_func)
    proc = target.proc
    if proc is None or getattr(target.func, "__self__", None) is not proc:
        return None
    comp = interp.compiler
    hit = _cache.get(proc)
    if hit is None or hit[0] != proc.body or hit[1] != comp.epoch[0]:
        hit = _cache[proc] = (proc.body, comp.epoch[0],
                              _Generator(comp, proc.ns, yield_func).build(proc.body))
    make = hit[2]
    if make is None:
        return None
    try:
        vars_ = proc.bind(argv)
    except TclError:
        return None
    caller = interp.global_frame    # a coroutine's frames start at level #0
    frame = new_frame(vars_, proc.ns, caller.level + 1, caller, True, argv, proc)
    return make(frame, argv, proc_error), frame, argv, make.calls


def _start_lambda(interp, argv, yield_func):
    """start() for `apply {params body ?ns?} arg...` with plain parameters
    (no defaults, no args): cmd_proc's cmd_apply and _apply_call."""
    if len(argv) < 2:
        return None
    lam = argv[1]
    parts = to_list(lam)
    if len(parts) not in (2, 3):
        return None
    names = [to_list(p) for p in to_list(parts[0])]
    if any(len(p) != 1 or not _local(to_str(p[0])) or to_str(p[0]) == "args" for p in names) \
            or len(names) != len(argv) - 2:
        return None
    ns = interp.global_ns
    if len(parts) == 3:
        nsname = to_str(parts[2])
        ns = interp.find_namespace(nsname if nsname.startswith("::") else "::" + nsname,
                                   interp.global_ns)
        if ns is None:
            return None
    body = to_str(parts[1])
    comp = interp.compiler
    key = (body, ns)
    hit = _lambdas.get(key)
    if hit is None or hit[0] != comp.epoch[0]:
        if len(_lambdas) > 500:
            _lambdas.clear()
        hit = _lambdas[key] = (comp.epoch[0],
                               _Generator(comp, ns, yield_func).build(body))
    make = hit[1]
    if make is None:
        return None
    proc = Proc(interp, "lambda", [(to_str(p[0]), None) for p in names], body, ns)
    vars_ = {to_str(p[0]): Var(v) for p, v in zip(names, argv[2:])}
    caller = interp.global_frame
    frame = new_frame(vars_, ns, caller.level + 1, caller, True, argv, proc)
    frame.lam = lam

    def lambda_error(e, argv):
        t = to_str(lam)
        if len(t) > 60:         # tclsh's limit (_apply_call cuts at 40)
            t = t[:60] + "..."
        e.errorinfo += f'\n    (lambda term "{t}" line {e.line})'
        e.logged = False
        note_call(e, argv)
    return make(frame, argv, lambda_error), frame, ["apply"], make.calls


def result(interp, r, argv):
    """The coroutine's result when its generator returned r (Proc.call's
    end, then what Coroutine._body does with a signal the proc passes on:
    `return -code return` ends the coroutine with its value)."""
    if r.__class__ is Sig:
        if r is RETURN:
            ret = interp.ret
            if ret[1] == 0 and ret[2] == 1:
                return ret[0]
        r = proc_signal(interp, r, argv)
        if r.__class__ is Sig:
            try:
                interp.signal_to_exception(r)
            except TclReturn as e:
                if e.return_code == 0 and e.level <= 1:
                    return e.value
                raise
    return "" if r is None else r


def proc_error(e, argv):
    """A proc body's error, as Proc.call reports it."""
    name = to_str(argv[0])
    if len(name) > 60:
        name = name[:60] + "..."
    e.errorinfo += f'\n    (procedure "{name}" line {e.line})'
    e.logged = False
    note_call(e, argv)


def _signal(interp, sig, text, line):
    """The exception for signal `sig` of a command substitution (as
    compile's cmdsub1 raises it); the command around it makes it a signal
    again (execute.command_exception)."""
    if sig is not RETURN:
        interp.sig_cmd = (text, line)
    return signal_exception(interp, sig)


def _exception(interp, exc, text, line):
    """A Python exception out of a compiled command, as compile's runners
    treat it (execute.command_exception), logged as that command."""
    try:
        return command_exception(interp, exc, text.split(None, 1)[:1] or ["?"])
    except TclError as e:
        if not e.logged:
            log_error(e, text, line)
        raise


class _Unsafe(Exception):
    """The body is not one this module runs."""


class _Generator:
    """Writes the generator function of one proc body."""

    def __init__(self, compiler, ns, yield_func):
        self.c = compiler
        self.interp = compiler.interp
        self.ns = ns
        self.lines = []
        self.env = {"TclError": TclError, "Sig": Sig, "BREAK": BREAK, "CONTINUE": CONTINUE,
                    "to_list": to_list,
                    "MIGRATE": MIGRATE, "log_error": log_error, "_exception": _exception,
                    "_signal": _signal,
                    "interp": self.interp,
                    "EPOCH": compiler.epoch, "ep": compiler.epoch[0],
                    "CMD_EPOCH": compiler.cmd_epoch}
        self.builtins = dict(_PURE, **{"yield": yield_func})
        self.sites = {}
        self.needs = set()          # (name, ns) of the commands the command being checked calls
        self.expect = {}            # (name, ns) -> the function it had when judged
        self.judging = set()        # the procs yield_free is judging now
        self.calls = False          # whether the body calls a proc

    def site(self, key):
        """The code that tells whether command key = (name, namespace it is
        called from) still is the function seen when the body was judged (a
        cache by cmd_epoch of its Command, whose function is compared on
        each test: an execution trace replaces it)."""
        code = self.sites.get(key)
        if code is None:
            name, ns = key
            expect = self.expect[key]
            site = [-1, _NO_CMD]    # cmd_epoch, its Command
            interp, cmd_epoch = self.interp, self.c.cmd_epoch

            def ok():
                cmd = interp.lookup_command(name, ns)
                site[0] = cmd_epoch[0]
                site[1] = _NO_CMD if cmd is None else cmd
                return site[1].func is expect
            s, f, k = self.add(site), self.add(ok), self.add(expect)
            code = self.sites[key] = \
                f"({s}[0] == CMD_EPOCH[0] and {s}[1].func is {k} or {f}())"
        return code

    def guard(self, needs):
        """The condition on which a command must go on a stack of its own."""
        keys = sorted(needs, key=lambda k: (k[0], k[1].name))
        return " or ".join(["EPOCH[0] != ep"] + [f"not {self.site(k)}" for k in keys])

    def need(self, name, func):
        """The command being checked calls `name` (from self.ns), now `func`."""
        key = (name, self.ns)
        self.expect[key] = func
        self.needs.add(key)
        if getattr(func, "__self__", None).__class__ is Proc:
            self.calls = True

    def yield_free(self, cmd):
        """Whether Command cmd is a proc whose body cannot reach a yield (nor
        any Tcl code but its own): made of what safe_plain accepts, `return`
        and calls of such procs (a recursive call counts as one); the
        built-ins and procs it calls go into self.needs."""
        proc = cmd.proc
        if cmd.traces is not None or proc is None or \
                getattr(cmd.func, "__self__", None) is not proc:
            return False
        if proc in self.judging:
            return True
        if len(self.judging) >= _MAX_CALL_DEPTH:
            return False
        outer = self.ns
        self.judging.add(proc)
        self.ns = proc.ns
        try:
            s = parse_script(proc.body)
            return s.error is None and all(self.safe_plain(c.words) for c in s.commands)
        finally:
            self.ns = outer
            self.judging.discard(proc)

    def checked(self, check, *args):
        """check(*args), and the built-ins it found called."""
        outer, self.needs = self.needs, set()
        try:
            return check(*args), self.needs
        finally:
            self.needs = outer | self.needs

    def build(self, src):
        """The function (frame, argv, where) -> generator, or None if
        unsafe; where(error, argv) adds the proc's line to an error."""
        try:
            self.emit_script(src, 0, 2, None)
        except (_Unsafe, TclError):
            return None
        code = ["def make(f, argv, where):",
                "    r = ''",
                "    try:",
                *self.lines,
                "    except TclError as e:",
                "        where(e, argv)",
                "        raise",
                "    finally:",
                "        if f.links:",
                "            f.drop_links()",
                "    return r",
                "    yield"]
        try:
            exec("\n".join(code), self.env)
        except (SyntaxError, RecursionError, MemoryError):
            return None
        make = self.env["make"]
        make.calls = self.calls
        return make

    def add(self, obj):
        name = f"k{len(self.env)}"
        self.env[name] = obj
        return name

    def emit(self, ind, line):
        self.lines.append("    " * ind + line)

    # -- safety ---------------------------------------------------------
    def safe_word(self, w):
        if w.expand:
            return False
        if w.literal is not None:
            return True
        for p in w.parts:
            if type(p) is VarRef:
                if p.index is not None or "::" in p.name:
                    return False
            elif type(p) is CmdSub:
                s = parse_script(p.script)
                if s.error is not None or len(s.commands) != 1 or \
                        not self.safe_simple(s.commands[0].words):
                    return False
        return True

    def safe_expr(self, w):
        src = w.literal
        return src is not None and "[" not in src and "::" not in src and \
            not _FUNC_CALL.search(src)

    def safe_simple(self, words):
        """set/incr/append/lappend of a local scalar, expr {...}, a _PURE
        command or a call of a proc that cannot yield (yield_free)."""
        name = words[0].literal
        if name is None or name in self.c.shadowed or any(w.expand for w in words):
            return False
        if name in _PURE:
            self.need(name, self.builtins[name])
            return all(self.safe_word(w) for w in words[1:])
        if name == "expr":
            return len(words) == 2 and self.safe_expr(words[1])
        if name not in _VAR_CMDS:
            # a call of a proc that cannot yield runs here, as any command
            cmd = self.interp.lookup_command(name, self.ns)
            if cmd is None or not self.yield_free(cmd):
                return False
            self.need(name, cmd.func)
            return all(self.safe_word(w) for w in words[1:])
        if len(words) < 2 or not _local(words[1].literal):
            return False
        if name in ("set", "incr") and len(words) > 3:
            return False
        return all(self.safe_word(w) for w in words[2:])

    def safe_plain(self, words):
        """A command compiled as usual that calls no other Tcl code: a
        simple one, `return`, or a while/for/if of safe parts without
        yield."""
        if self.safe_simple(words):
            return True
        name = words[0].literal
        if name is None or name in self.c.shadowed or any(w.expand for w in words):
            return False
        if name in ("break", "continue"):
            return len(words) == 1
        if name == "return":
            return all(self.safe_word(w) for w in words[1:])
        if name == "while" and len(words) == 3:
            return self.safe_expr(words[1]) and self.safe_script(words[2])
        if name == "for" and len(words) == 5:
            return self.safe_script(words[1]) and self.safe_expr(words[2]) and \
                self.safe_script(words[3]) and self.safe_script(words[4])
        if name == "foreach":
            return _loop_var(words) is not None and self.safe_word(words[2]) and \
                self.safe_script(words[3])
        if name == "if":
            clauses = if_clauses(words)
            return clauses is not None and all(
                (c is None or self.safe_expr(c)) and self.safe_script(b) for c, b in clauses)
        return False

    def safe_script(self, w):
        if w.literal is None:
            return False
        s = parse_script(w.literal)
        return s.error is None and all(self.safe_plain(c.words) for c in s.commands)

    # -- code -----------------------------------------------------------
    def emit_script(self, src, base, ind, loop, depth=0):
        """The statements of script src (its first line is line base+1 of
        the body) at indentation ind; loop: None outside a loop, else the
        code of its step (a list of (closure, text, line, needs))."""
        if depth > _MAX_NESTING:
            raise _Unsafe()
        parsed = parse_script(src)
        if parsed.error is not None:
            raise _Unsafe()
        ctx = Context(src, base, True)
        if not parsed.commands:
            self.emit(ind, "r = ''")
        for cmd in parsed.commands:
            self.statement(cmd, ctx, ind, loop, depth)

    def statement(self, cmd, ctx, ind, loop, depth):
        words = cmd.words
        name = words[0].literal
        if name is None or name in self.c.shadowed or any(w.expand for w in words):
            raise _Unsafe()
        n = len(words)
        text, line = cmd.text, ctx.base + cmd.line
        if name == "yield":
            ok, needs = self.checked(lambda: n == 1 or n == 2 and self.safe_word(words[1]))
            if not ok:
                raise _Unsafe()
            self.need("yield", self.builtins["yield"])
            return self.gen_yield(words, ctx, None, words, text, line, ind, loop,
                                  needs | {("yield", self.ns)})
        if name == "set" and n == 3 and len(words[2].parts) == 1 and \
                type(words[2].parts[0]) is CmdSub and _local(words[1].literal):
            sub = words[2].parts[0]
            inner = parse_script(sub.script)
            if inner.error is None and len(inner.commands) == 1 and \
                    inner.commands[0].words[0].literal == "yield":
                yw = inner.commands[0].words
                ok, needs = self.checked(lambda: len(yw) == 1 or len(yw) == 2 and
                                         self.safe_word(yw[1]))
                if not ok:
                    raise _Unsafe()
                self.need("yield", self.builtins["yield"])
                needs = needs | {("yield", self.ns)}
                yctx = Context(sub.script, ctx.line_of(sub.pos) - 1, True)
                return self.gen_yield(yw, yctx, words[1].literal, words, text, line, ind,
                                      loop, needs, ctx)
        if name == "set" and n == 3 and len(words[2].parts) == 1 and \
                type(words[2].parts[0]) is CmdSub and _local(words[1].literal):
            inner = parse_script(words[2].parts[0].script)
            if inner.error is None and len(inner.commands) == 1:
                ok, needs = self.checked(self.safe_simple, inner.commands[0].words)
                if ok:
                    return self.gen_set_sub(words, ctx, text, line, ind, loop, needs)
        if name in ("break", "continue") and n == 1:
            if loop is None:
                raise _Unsafe()
            if name == "continue":
                self.emit_step(loop, ind)
            self.emit(ind, name)
            return
        ok, needs = self.checked(self.safe_plain, words)
        if ok:
            return self.plain(self.c.compile_command(cmd, ctx), text, line, ind, loop, needs)
        if name == "while" and n == 3:
            return self.gen_loop(None, words[1], None, words[2], ctx, text, line, ind, depth)
        if name == "for" and n == 5:
            return self.gen_loop(words[1], words[2], words[3], words[4], ctx, text, line,
                                 ind, depth)
        if name == "if":
            return self.gen_if(words, ctx, text, line, ind, loop, depth)
        if name == "foreach":
            return self.gen_foreach(words, ctx, text, line, ind, depth)
        raise _Unsafe()

    def emit_try(self, ind, text, line):
        self.emit(ind, "except TclError as e:")
        self.emit(ind + 1, f"if not e.logged: log_error(e, {text!r}, {line})")
        self.emit(ind + 1, "raise")
        self.emit(ind, "except Exception as exc:")
        self.emit(ind + 1, f"r = _exception(interp, exc, {text!r}, {line})")

    def emit_sig(self, ind, loop, text, line):
        """What a command's break/continue signal does here."""
        self.emit(ind, "if r.__class__ is Sig:")
        if loop is None:
            self.emit(ind + 1, f"interp.sig_cmd = ({text!r}, {line})")
            self.emit(ind + 1, "return r")
            return
        self.emit(ind + 1, "if r is BREAK: break")
        self.emit(ind + 1, "if r is not CONTINUE: return r")
        self.emit_step(loop, ind + 1)
        self.emit(ind + 1, "continue")

    def emit_step(self, loop, ind):
        for c, text, line, needs in loop:
            self.emit(ind, "try:")
            self.emit(ind + 1, f"if {self.guard(needs)}: yield MIGRATE")
            self.emit(ind + 1, f"{c}(f)")
            self.emit_try(ind, text, line)

    def plain(self, closure, text, line, ind, loop, needs):
        c = self.add(closure)
        self.emit(ind, "try:")
        self.emit(ind + 1, f"if {self.guard(needs)}: yield MIGRATE")
        self.emit(ind + 1, f"r = {c}(f)")
        self.emit_try(ind, text, line)
        self.emit_sig(ind, loop, text, line)

    def gen_yield(self, yw, yctx, var, words, text, line, ind, loop, needs, ctx=None):
        """`yield ?word?`, or `set var [yield ?word?]` (words: the whole command)."""
        generic = self.add(self.c.generic_command(words, ctx or yctx))
        self.emit(ind, "try:")
        self.emit(ind + 1, f"if {self.guard(needs)}:")
        self.emit(ind + 2, "yield MIGRATE")
        self.emit(ind + 2, f"r = {generic}(f)")
        self.emit(ind + 1, "else:")
        self.emit(ind + 2, f"r = yield {self.value(yw, yctx, ind + 2)}")
        if var is not None:
            self.emit(ind + 2, f"c = f.vars.get({var!r})")
            self.emit(ind + 2, "if c is not None and c.arr is None: c.value = r")
            self.emit(ind + 2, f"else: r = interp.write_var(f, {var!r}, r)")
        self.emit_try(ind, text, line)
        self.emit_sig(ind, loop, text, line)

    def gen_set_sub(self, words, ctx, text, line, ind, loop, needs):
        """`set name [cmd ...]` of a safe command: cmd called here and the
        local set, as gen_yield sets one (two Python calls fewer than the
        compiled set and its command substitution)."""
        var = words[1].literal
        generic = self.add(self.c.generic_command(words, ctx))
        self.emit(ind, "try:")
        self.emit(ind + 1, f"if {self.guard(needs)}:")
        self.emit(ind + 2, "yield MIGRATE")
        self.emit(ind + 2, f"r = {generic}(f)")
        self.emit(ind + 1, "else:")
        self.emit(ind + 2, f"r = {self.value([None, words[2]], ctx, ind + 2)}")
        self.emit(ind + 2, f"c = f.vars.get({var!r})")
        self.emit(ind + 2, "if c is not None and c.arr is None: c.value = r")
        self.emit(ind + 2, f"else: r = interp.write_var(f, {var!r}, r)")
        self.emit_try(ind, text, line)
        self.emit_sig(ind, loop, text, line)

    def value(self, yw, ctx, ind):
        """The code of yield's value: its word's getter, or a `[cmd]` word's
        command called here (as compile's cmdsub1, one call less)."""
        if len(yw) == 1:
            return "''"
        w = yw[1]
        if len(w.parts) == 1 and type(w.parts[0]) is CmdSub:
            p = w.parts[0]
            base = ctx.line_of(p.pos) - 1
            cmd = parse_script(p.script).commands[0]
            c = self.add(self.c.compile_command(cmd, Context(p.script, base, True)))
            self.emit(ind, "try:")
            self.emit(ind + 1, f"v = {c}(f)")
            self.emit(ind, "except TclError as e:")
            self.emit(ind + 1, f"if not e.logged: log_error(e, {cmd.text!r}, {base + cmd.line})")
            self.emit(ind + 1, "raise")
            if cmd.words[0].literal not in _RESULT_ONLY:
                # a callee's break/continue/return code goes on as cmdsub1 sends it
                self.emit(ind, f"if v.__class__ is Sig: raise _signal(interp, v, {cmd.text!r}, "
                               f"{base + cmd.line})")
            return "v"
        return f"{self.add(self.c.word_getter(w, ctx))}(f)"

    def simple_list(self, w, ctx):
        """A for loop's start or step: [(closure, text, line, needs)] of simple commands."""
        if w.literal is None:
            raise _Unsafe()
        base = ctx.line_of(w.pos) - 1
        s = parse_script(w.literal)
        sub = Context(w.literal, base, True)
        if s.error is not None:
            raise _Unsafe()
        out = []
        for c in s.commands:
            ok, needs = self.checked(self.safe_simple, c.words)
            if not ok:
                raise _Unsafe()
            out.append((self.add(self.c.compile_command(c, sub)), c.text, base + c.line, needs))
        return out

    def cond(self, w, ctx):
        if not self.safe_expr(w):
            raise _Unsafe()
        if w.literal.strip() in _TRUE:
            return "True"
        c = E.compile_cond(self.c, w.literal, ctx.line_of(w.pos) - 1, True, inline=True)
        return f"{self.add(c)}(f)"

    def gen_loop(self, init_w, cond_w, step_w, body_w, ctx, text, line, ind, depth):
        if body_w.literal is None:
            raise _Unsafe()
        cond = self.cond(cond_w, ctx)
        step = self.simple_list(step_w, ctx) if step_w is not None else []
        self.emit(ind, "try:")
        if init_w is not None:
            self.emit_step(self.simple_list(init_w, ctx), ind + 1)
        self.emit(ind + 1, f"while {cond}:")
        self.emit_script(body_w.literal, ctx.line_of(body_w.pos) - 1, ind + 2, step, depth + 1)
        self.emit_step(step, ind + 2)
        self.emit(ind + 1, "r = ''")
        self.emit(ind, "except TclError as e:")
        self.emit(ind + 1, f"if not e.logged: log_error(e, {text!r}, {line})")
        self.emit(ind + 1, "raise")

    def gen_foreach(self, words, ctx, text, line, ind, depth):
        """`foreach name list body` (one local loop variable): a Python for
        loop over the list, which is read once, as foreach does."""
        var = _loop_var(words)
        if var is None or words[3].literal is None:
            raise _Unsafe()
        ok, needs = self.checked(self.safe_word, words[2])
        if not ok:
            raise _Unsafe()
        items = f"it{len(self.env)}"
        getter = self.add(self.c.word_getter(words[2], ctx))
        self.emit(ind, "try:")
        self.emit(ind + 1, f"if {self.guard(needs)}: yield MIGRATE")
        self.emit(ind + 1, f"for {items} in to_list({getter}(f)):")
        self.emit(ind + 2, f"c = f.vars.get({var!r})")
        self.emit(ind + 2, f"if c is not None and c.arr is None: c.value = {items}")
        self.emit(ind + 2, f"else: interp.write_var(f, {var!r}, {items})")
        self.emit_script(words[3].literal, ctx.line_of(words[3].pos) - 1, ind + 2, [],
                         depth + 1)
        self.emit(ind + 1, "r = ''")
        self.emit(ind, "except TclError as e:")
        self.emit(ind + 1, f"if not e.logged: log_error(e, {text!r}, {line})")
        self.emit(ind + 1, "raise")

    def gen_if(self, words, ctx, text, line, ind, loop, depth):
        clauses = if_clauses(words)
        if clauses is None or any(b.literal is None for _, b in clauses):
            raise _Unsafe()
        self.emit(ind, "try:")
        kw = "if"
        for c, b in clauses:
            if c is None:
                self.emit(ind + 1, "else:")
            else:
                self.emit(ind + 1, f"{kw} {self.cond(c, ctx)}:")
            kw = "elif"
            self.emit_script(b.literal, ctx.line_of(b.pos) - 1, ind + 2, loop, depth + 1)
        if clauses[-1][0] is not None:
            self.emit(ind + 1, "else:")
            self.emit(ind + 2, "r = ''")
        self.emit(ind, "except TclError as e:")
        self.emit(ind + 1, f"if not e.logged: log_error(e, {text!r}, {line})")
        self.emit(ind + 1, "raise")


def _local(name):
    return name is not None and "::" not in name and "(" not in name


def _loop_var(words):
    """The loop variable of `foreach name list body` when it is one local
    name, else None."""
    if len(words) != 4 or words[1].literal is None:
        return None
    try:
        names = to_list(words[1].literal)
    except TclError:
        return None
    if len(names) != 1:
        return None
    name = to_str(names[0])
    return name if _local(name) else None
