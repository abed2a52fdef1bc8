"""Compiled `for` and `while` loops as Python source: one function per loop.

The loop's body is its commands written one after another, each as the
runners of rqs.tcl.compile_runners run it (its errors logged with its text
and line, a Python exception made into a Tcl error or signal, break,
continue and return signals handled as the loop closures did).  Inlined:

  - an `if` (any elseif/else) whose conditions rqs.tcl.expr_gen made into
    source has those lines written in place, its bodies' commands too;
  - `incr v ?K?` is done in place on a plain integer, as compile_vars'
    closure does it; other cases call that closure;
  - a counted loop's `$v < LIMIT` test and `incr v ?K?` step are done on
    the plain integer cell, any other case (a string, a traced or unset
    variable) through the compiled condition and step.

Each inlined command keeps its closure's epoch check: once its command is
redefined, the closure (and so the normal call) runs instead.  While an
interpreter with limits evaluates (rqs.tcl.interp_limits sets POLL), each
inlined command calls tick(), a step the limit hook counts (no other call
may happen in such a loop).  The function is a runner for info frame: `i`
indexes `texts`/`lines`, the command running, out of range while the
condition or step runs (the loop command itself is then current).

Source depends only on the loop's shape; values are parameters, so each
shape is compiled once.
"""

import re

from rqs.tcl.arith import shimmer, truth
from rqs.tcl.compile_runners import RUNNER_CODES, inline_exception
from rqs.tcl.errors import TclControl, TclError
from rqs.tcl.execute import CONTINUE, RETURN, Sig, log_error, loop_exit, step_exit
from rqs.tcl.state import Var
from rqs.tcl.values import to_list

POLL = [0]          # > 0 while an interpreter with limits evaluates
_MAX_DEPTH = 4      # `if` bodies written inline, one in another (Python's block limit)
_NONE = 1 << 30     # `i` while no body command runs
_FACTORIES = {}
_EXPR_NAME = re.compile(r"\b([pt])(\d+)\b")
_LESS = re.compile(r"\s*\$([A-Za-z_][A-Za-z0-9_]*)\s*<\s*"
                   r"(?:(0|-?[1-9][0-9]*)|\$([A-Za-z_][A-Za-z0-9_]*))\s*")


def tick():
    """A step of Tcl evaluation for the limit hook to count (this module's
    functions count, rqs.tcl.interp_limits)."""


def ticks(n):
    """n steps (this call and n - 1 ticks)."""
    for _ in range(n - 1):
        tick()


class _Gen:
    """The source of one loop function, built command by command."""

    def __init__(self, compiler):
        self.compiler = compiler
        self.lines = []
        self.values = []        # the factory's parameters p0, p1, ... in order
        self.texts = []         # commands written in, for errors and info frame
        self.cmd_lines = []
        self.nexpr = 0
        self.inlined = 0        # inlined commands in a round (limit steps)

    def param(self, value):
        self.values.append(value)
        return f"p{len(self.values) - 1}"

    def emit(self, ind, line):
        self.lines.append("    " * ind + line)

    def command(self, text, line):
        self.texts.append(text)
        self.cmd_lines.append(line)
        return len(self.texts) - 1

    # -- commands -------------------------------------------------------
    def body(self, runner, ind, depth, top):
        """A body runner's commands at indent ind; `top`: the index of the
        loop body's command they are in (None: they are the loop body's)."""
        parts = getattr(runner, "parts", None)
        if parts is None:
            self.raw_call(runner, ind, top)
            return
        for c, text, line in zip(*parts):
            k = self.command(text, line)
            self.one(c, k, ind, depth, k if top is None else top)

    def one(self, c, k, ind, depth, top):
        self.emit(ind, f"i = {k}")
        if getattr(c, "gen_if", None) is not None and depth < _MAX_DEPTH:
            self.inline_if(c, k, ind, depth, top)
        elif getattr(c, "incr_const", None) is not None:
            self.inline_incr(c, k, ind, top)
        else:
            self.call(c, k, ind, top)

    def call(self, c, k, ind, top):
        """The command closure c called as a runner calls it."""
        e = self.emit
        # (the last command's result let go first: a value it holds is shared,
        # and lappend/dict incr on it would copy it: a loop quadratic)
        e(ind, "r = None")
        e(ind, "try:")
        e(ind + 1, f"r = {self.param(c)}(f)")
        self.handlers(k, ind)
        e(ind, "if r.__class__ is Sig:")
        self.sig_exit(ind + 1, top)

    def handlers(self, k, ind, top=False):
        """The except clauses of command k (a body command `top`: a Python
        exception's signal is handled there)."""
        e = self.emit
        e(ind, "except TclError as e:")
        e(ind + 1, "if not e.logged:")
        e(ind + 2, f"log_error(e, texts[{k}], lines[{k}])")
        e(ind + 1, "raise")
        e(ind, "except Exception as exc:")
        e(ind + 1, f"r = inline_exception(interp, exc, texts[{k}], lines[{k}])")
        if top is not False:
            e(ind + 1, "if r.__class__ is Sig:")
            self.sig_exit(ind + 2, top)

    def sig_exit(self, ind, top):
        """r is a signal from (within) body command `top`: as the body's
        runner and the loop closures handled it."""
        if top is not None:
            self.emit(ind, "if r is not RETURN:")
            self.emit(ind + 1, f"interp.sig_cmd = (texts[{top}], lines[{top}])")
        self.emit(ind, "if r is not CONTINUE:")
        self.emit(ind + 1, "return loop_exit(r)")
        self.emit(ind, "break")          # (out of the body's block: on to the step)

    def raw_call(self, runner, ind, top):
        """A runner without parts (empty of commands it is not: a dynamic
        body, a syntax error), called as the loop closures called it."""
        e = self.emit
        e(ind, "try:")
        e(ind + 1, f"r = {self.param(runner)}(f)")
        e(ind, "except TclControl as e:")
        e(ind + 1, "r = interp.control_signal(e)")
        e(ind, "if r.__class__ is Sig:")
        self.sig_exit(ind + 1, top)

    def poll(self, ind):
        """Count one more inlined command of the round (see round_poll)."""
        self.inlined += 1

    def round_poll(self, at, ind):
        """At the round's start: with limits active, one counted step per
        command inlined in the round (and one for the loop itself, whose
        round may make no call at all: `while 1 {}`)."""
        n = self.inlined + 1
        self.lines[at:at] = ["    " * ind + "if POLL[0]:",
                             "    " * (ind + 1) + ("tick()" if n == 1 else f"ticks({n})")]

    def inline_if(self, c, k, ind, depth, top):
        clauses, els = c.gen_if
        e = self.emit
        # (a body's closures were compiled in the loop's epoch, ep)
        self.poll(ind)
        e(ind, "if EPOCH[0] == ep:")
        e(ind + 1, "try:")
        j = ind + 2
        for n, (cond, body) in enumerate(clauses):
            atom = self.condition(cond, j)
            e(j, f"if {atom}:")
            self.block(body, j + 1, depth, top)
            if n < len(clauses) - 1 or els is not None:
                e(j, "else:")
                j += 1
        if els is not None:
            self.block(els, j, depth, top)
        self.handlers(k, ind + 1, top)
        e(ind, "else:")
        self.call(c, k, ind + 1, top)

    def block(self, body, ind, depth, top):
        """An `if` clause's body, `pass` if it has no commands."""
        n = len(self.lines)
        self.body(body, ind, depth + 1, top)
        if len(self.lines) == n:
            self.emit(ind, "pass")

    def inline_incr(self, c, k, ind, top):
        name, amount = c.incr_const
        e = self.emit
        self.poll(ind)
        e(ind, f"cell = d.get({self.param(name)})")
        e(ind, "v = cell.value if cell is not None else None")
        e(ind, "if v.__class__ is int and EPOCH[0] == ep:")
        e(ind + 1, f"cell.value = v + {self.param(amount)}")
        e(ind, "else:")
        self.call(c, k, ind + 1, top)

    # -- conditions -----------------------------------------------------
    def condition(self, cond, ind):
        """Lines computing cond's truth; the expression that holds it."""
        parts = getattr(cond, "gen_parts", None)
        if parts is None:
            return f"{self.param(cond)}(f)"
        lines, atom, values = parts
        self.nexpr += 1
        names = {}
        for n, v in enumerate(values):
            names[f"p{n}"] = self.param(v)

        def rename(m):
            name = m.group(0)
            if m.group(1) == "p":
                return names[name]
            return f"x{self.nexpr}_{m.group(2)}"
        for line in lines:
            for x in line.split("\n"):
                if x.strip():
                    self.emit(ind, _EXPR_NAME.sub(rename, x[8:]))
        return _EXPR_NAME.sub(rename, atom)

    def test(self, cond, counted, ind):
        """`return ""` when the loop's condition is false."""
        e = self.emit
        if counted is not None:
            cname, limit, by_var = counted
            e(ind, f"cell = d.get({self.param(cname)})")
            e(ind, "v = cell.value if cell is not None and cell.__class__ is Var else None")
            if by_var:      # `$v < $w`: both plain integer cells
                e(ind, f"cell = d.get({self.param(limit)})")
                e(ind, "w = cell.value if cell is not None and cell.__class__ is Var else None")
                e(ind, "if v.__class__ is int and w.__class__ is int:")
                lim = "w"
            else:
                e(ind, "if v.__class__ is int:")
                lim = self.param(limit)
            e(ind + 1, f"if not v < {lim}:")
            e(ind + 2, "return \"\"")
            e(ind, f"elif not {self.param(cond)}(f):")
            e(ind + 1, "return \"\"")
            return
        atom = self.condition(cond, ind)
        e(ind, f"if not {atom}:")
        e(ind + 1, "return \"\"")

    def step(self, step, counted, cond, ind):
        """The `for` step (then the condition's test)."""
        e = self.emit
        single = getattr(step, "single", None)
        inc = getattr(single[0], "incr_const", None) if single is not None else None
        same = False
        if inc is not None:
            name, amount = inc
            self.poll(ind)
            e(ind, f"cell = d.get({self.param(name)})")
            e(ind, "v = cell.value if cell is not None and cell.__class__ is Var else None")
            e(ind, "if v.__class__ is int and EPOCH[0] == ep:")
            e(ind + 1, f"v += {self.param(amount)}")
            e(ind + 1, "cell.value = v")
            same = counted is not None and counted[0] == name and not counted[2]
            if same:
                # the condition reads the cell just written
                e(ind + 1, f"if v < {self.param(counted[1])}:")
                e(ind + 2, "continue")
                e(ind + 1, "return \"\"")
            else:
                e(ind, "else:")
                ind += 1
        if single is not None:
            k = self.command(single[1], single[2])
            e(ind, "try:")
            e(ind + 1, f"r = {self.param(single[0])}(f)")
            self.handlers(k, ind)
        else:
            e(ind, f"r = {self.param(step)}(f)")
        e(ind, "if r.__class__ is Sig:")
        e(ind + 1, "return step_exit(r)")
        e(ind, "r = None")     # (the step's value let go: see call)
        if inc is not None and not same:
            ind -= 1
        self.test(cond, counted, ind)

    # -- the function ---------------------------------------------------
    def build(self, name, interp, generic, start):
        """The loop function, its source compiled once per shape."""
        params = "".join(f", {p}" for p in (f"p{n}" for n in range(len(self.values))))
        src = (f"def factory(EPOCH, ep, generic, interp, texts, lines, read_var, start{params}):\n"
               f"    def {name}(f):\n" + "\n".join(self.lines) + f"\n    return {name}\n")
        fac = _FACTORIES.get(src)
        if fac is None:
            env = {"Sig": Sig, "Var": Var, "TclError": TclError, "TclControl": TclControl,
                   "CONTINUE": CONTINUE, "RETURN": RETURN, "log_error": log_error,
                   "loop_exit": loop_exit, "step_exit": step_exit,
                   "inline_exception": inline_exception, "shimmer": shimmer, "truth": truth,
                   "POLL": POLL, "tick": tick, "ticks": ticks,
                   "to_list": to_list}
            exec(compile(src, f"<loop_gen {name}>", "exec"), env)
            fac = env["factory"]
            if len(_FACTORIES) > 2000:
                _FACTORIES.clear()
            _FACTORIES[src] = fac
        EPOCH = self.compiler.epoch
        fn = fac(EPOCH, EPOCH[0], generic, interp, tuple(self.texts), tuple(self.cmd_lines),
                 interp.read_var, start, *self.values)
        RUNNER_CODES.add(fn.__code__)
        return fn


def counted(cond_text):
    """(var, limit, whether the limit is a variable's name) of a condition
    `$v < LIMIT` or `$v < $w`, else None."""
    m = _LESS.fullmatch(cond_text)
    if m is None:
        return None
    if m.group(2) is not None:
        return m.group(1), int(m.group(2)), False
    return m.group(1), m.group(3), True


def for_loop(compiler, generic, start, cond, cond_text, step, body):
    """The function of `for start cond step body` (compiled words)."""
    g = _Gen(compiler)
    cnt = counted(cond_text)
    e = g.emit
    e(2, "if EPOCH[0] != ep:")
    e(3, "return generic(f)")
    e(2, f"i = {_NONE}")
    e(2, "r = start(f)")
    e(2, "if r.__class__ is Sig:")
    e(3, "return r")
    e(2, "d = f.vars")
    g.test(cond, cnt, 2)
    e(2, "while True:")
    at = len(g.lines)
    e(3, "while True:")
    g.body(body, 4, 0, None)
    e(4, "break")
    e(3, f"i = {_NONE}")
    g.step(step, cnt, cond, 3)
    g.round_poll(at, 3)
    return g.build("for_gen", compiler.interp, generic, start)


def while_loop(compiler, generic, cond, body):
    """The function of `while cond body` (compiled words)."""
    g = _Gen(compiler)
    e = g.emit
    e(2, "if EPOCH[0] != ep:")
    e(3, "return generic(f)")
    e(2, f"i = {_NONE}")
    e(2, "d = f.vars")
    e(2, "while True:")
    at = len(g.lines)
    g.test(cond, None, 3)
    e(3, "while True:")
    g.body(body, 4, 0, None)
    e(4, "break")
    e(3, f"i = {_NONE}")
    g.round_poll(at, 3)
    return g.build("while_gen", compiler.interp, generic, None)


def foreach_loop(compiler, generic, name, items, body):
    """The function of `foreach name LIST body` in a proc (one variable,
    `items` the list word's getter), as compile_control's foreach1."""
    g = _Gen(compiler)
    e = g.emit
    e(2, "if EPOCH[0] != ep:")
    e(3, "return generic(f)")
    e(2, f"i = {_NONE}")
    e(2, "d = f.vars")
    e(2, f"for item in to_list({g.param(items)}(f)):")
    at = len(g.lines)
    e(3, f"cell = d.get({g.param(name)})")
    e(3, "if cell is not None and cell.arr is None:")
    e(4, "cell.value = item")
    e(3, "else:")
    e(4, f"interp.write_var(f, {g.param(name)}, item)")
    e(3, "while True:")
    g.body(body, 4, 0, None)
    e(4, "break")
    e(3, f"i = {_NONE}")
    g.round_poll(at, 3)
    e(2, 'return ""')
    return g.build("foreach_gen", compiler.interp, generic, None)
