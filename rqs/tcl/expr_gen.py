"""Expressions compiled to Python source: one function per expression.

rqs.tcl.expr compiles each operator to a closure; a tree of several
operators (`$i % 3 == 0`, `($i * 7919) % 100003`) then costs a Python call
per operator.  Here such a tree becomes the source of one function that
computes it with the same steps: each operand read as numvar_getter reads
it, each operator's integer case done inline (Python ints are Tcl's
integers, bignums included) and every other case handed to the operator's
own function in rqs.tcl.arith, so values, errors and their order are those
of the closures.  Operands of other kinds (commands, strings, calls, ?:,
folded constants) stay closures, called from the function.

A function's source depends only on the tree's shape (names and constants
are its parameters), so it is compiled once per shape.
"""

import rqs.tcl.arith as A

# operators whose integer case is one Python operator (% and / need a
# nonzero divisor; both floor like Tcl's)
_INT_OPS = {"+": "+", "-": "-", "*": "*", "%": "%", "/": "//",
            "&": "&", "|": "|", "^": "^"}
_COMPARE = {"<": "<", ">": ">", "<=": "<=", ">=": ">=", "==": "==", "!=": "!="}
_MAX_DEPTH = 24          # deeper trees keep the closures (Python's nesting limits)
_FACTORIES = {}


def fusable(node, survey, depth=0):
    """How many operators of node's tree the source would fuse (-1: too
    deep to generate)."""
    if depth > _MAX_DEPTH:
        return -1
    k = node[0]
    if id(node) in survey.const:
        return 0
    if k == "bin" and (node[1] in _INT_OPS or node[1] in _COMPARE or node[1] in ("&&", "||")):
        a = fusable(node[2], survey, depth + 1)
        b = fusable(node[3], survey, depth + 1)
        return -1 if a < 0 or b < 0 else a + b + 1
    if k == "un" and node[1] in ("-", "!"):
        a = fusable(node[2], survey, depth + 1)
        return -1 if a < 0 else a + 1
    return 0


class _Gen:
    """Source of one expression's function, built by walking its tree."""

    def __init__(self, ec):
        self.ec = ec
        self.lines = []
        self.values = []         # the factory's arguments, in order
        self.ntemp = 0
        self.indent = 2
        self.ints = set()        # atoms known to hold a Python int

    def param(self, value):
        name = f"p{len(self.values)}"
        self.values.append(value)
        return name

    def temp(self):
        self.ntemp += 1
        return f"t{self.ntemp}"

    def emit(self, line):
        self.lines.append("    " * self.indent + line)

    # -- values ---------------------------------------------------------
    def value(self, node):
        """The atom (local or parameter name) holding node's value."""
        ec = self.ec
        k = node[0]
        if k == "num" or k == "str":
            p = self.param(node[1])
            if node[1].__class__ is int:
                self.ints.add(p)
            return p
        if id(node) in ec.survey.const or k not in ("var", "bin", "un"):
            return self.call(ec.comp(node))
        if k == "var":
            if node[1].index is not None:
                return self.call(ec.comp(node))
            return self.read(node[1].name)
        if k == "un":
            return self.unary(node)
        op = node[1]
        if op in _INT_OPS:
            return self.arith(node)
        if op in _COMPARE or op in ("&&", "||"):
            b = self.cond(node)
            t = self.temp()
            self.emit(f"{t} = 1 if {b} else 0")
            return t
        if op == "**":
            return self.call(ec.comp(node))     # (its literal-base rule: expr.binop)
        a = self.value(node[2])
        b = self.value(node[3])
        t = self.temp()
        self.emit(f"{t} = {self.param(A.BINOPS[op])}({a}, {b})")
        return t

    def call(self, g):
        t = self.temp()
        self.emit(f"{t} = {self.param(g)}(f)")
        return t

    def read(self, name):
        """$name as numvar_getter reads it (rqs.tcl.expr)."""
        n = self.param(name)
        t = self.temp()
        self.emit(f"c = f.vars.get({n})")
        self.emit(f"{t} = c.value if c is not None else None")
        self.emit(f"if {t} is None:")
        self.emit(f"    {t} = read_var(f, {n})")
        self.emit(f"if {t}.__class__ is str:")
        self.emit(f"    {t} = shimmer(c, {t})")
        return t

    def int_test(self, *atoms):
        return " and ".join(f"{a}.__class__ is int" for a in atoms if a not in self.ints)

    def fast_else(self, test, fast, slow, t):
        """t = fast when test holds (always when test is empty), else slow."""
        if not test:
            self.emit(f"{t} = {fast}")
            return
        self.emit(f"if {test}:")
        self.emit(f"    {t} = {fast}")
        self.emit("else:")
        self.emit(f"    {t} = {slow}")

    def arith(self, node):
        op = node[1]
        a = self.value(node[2])
        b = self.value(node[3])
        t = self.temp()
        fn = self.param(A.BINOPS[op])
        test = self.int_test(a, b)
        if op in ("%", "/"):
            if b in self.ints and self.values[int(b[1:])] != 0:
                pass        # a nonzero constant divisor
            elif b in self.ints:
                self.emit(f"{t} = {fn}({a}, {b})")      # always the error
                return t
            else:
                test = (test + " and " if test else "") + b
        self.fast_else(test, f"{a} {_INT_OPS[op]} {b}", f"{fn}({a}, {b})", t)
        return t

    def unary(self, node):
        op = node[1]
        a = self.value(node[2])
        t = self.temp()
        fn = self.param(A.UNOPS[op])
        fast = {"-": f"-{a}", "+": a, "~": f"~{a}", "!": f"0 if {a} else 1"}[op]
        self.fast_else(self.int_test(a), fast, f"{fn}({a})", t)
        return t

    # -- conditions -----------------------------------------------------
    def cond(self, node):
        """The atom holding node's truth (a Python bool), as
        _ExprCompiler.cond computes it."""
        ec = self.ec
        k = node[0]
        if id(node) in ec.survey.const:
            return self.truth(self.value(node))
        if k == "bin":
            op = node[1]
            if op in ("&&", "||"):
                x = self.cond(node[2])
                t = self.temp()
                self.emit(f"if {'' if op == '&&' else 'not '}{x}:")
                self.indent += 1
                y = self.cond(node[3])
                self.emit(f"{t} = {y}")
                self.indent -= 1
                self.emit("else:")
                self.emit(f"    {t} = {x}")
                return t
            if op in _COMPARE:
                a = self.value(node[2])
                b = self.value(node[3])
                t = self.temp()
                fn = self.param(A.BINOPS[op])
                self.fast_else(self.int_test(a, b), f"{a} {_COMPARE[op]} {b}",
                               f"{fn}({a}, {b}) == 1", t)
                return t
            if op in ("eq", "ne", "in", "ni"):
                v = self.value(node)
                t = self.temp()
                self.emit(f"{t} = {v} == 1")
                return t
        if k == "un" and node[1] == "!":
            a = self.value(node[2])
            t = self.temp()
            self.fast_else(self.int_test(a), f"{a} == 0", f"not truth({a})", t)
            return t
        return self.truth(self.value(node))

    def truth(self, a):
        t = self.temp()
        self.fast_else(self.int_test(a), f"{a} != 0", f"truth({a})", t)
        return t


def generate(ec, node, as_cond):
    """Function frame -> value (as_cond: -> bool) for node's tree."""
    g = _Gen(ec)
    atom = g.cond(node) if as_cond else g.value(node)
    g.emit(f"return {atom}")
    params = "".join(f", p{i}" for i in range(len(g.values)))
    src = (f"def factory(read_var{params}):\n    def expr_fn(f):\n" + "\n".join(g.lines)
           + "\n    return expr_fn\n")
    fac = _FACTORIES.get(src)
    if fac is None:
        env = {"shimmer": A.shimmer, "truth": A.truth}
        exec(src, env)
        fac = env["factory"]
        if len(_FACTORIES) > 2000:
            _FACTORIES.clear()
        _FACTORIES[src] = fac
    fn = fac(ec.c.interp.read_var, *g.values)
    fn.gen_parts = (g.lines[:-1], atom, g.values)   # for a loop to hold the lines (loop_gen)
    return fn
