"""Compiling Tcl expressions to closures (cf. tclCompExpr.c).

`compile_expr(compiler, src, base, in_proc)` returns a closure
frame -> value; `compile_cond` one frame -> bool for if/while/for.
Operands are read inline, operators come from rqs.tcl.arith, math
functions resolve as ::tcl::mathfunc commands (rqs.tcl.mathfunc).
"""

import operator

import rqs.tcl.mathfunc as mathfunc
from rqs.tcl.arith import BINOPS, UNOPS, _domain, result_value, shimmer, truth
from rqs.tcl.errors import TclError
from rqs.tcl.expr_gen import fusable, generate
from rqs.tcl.expr_parse import parse_expr, parsing_context
from rqs.tcl.parser import Context, Word


_DEEP = 64     # trees deeper than this compile to a flat program (_flat)


def _kids(node):
    k = node[0]
    if k == "un":
        return (node[2],)
    if k == "bin":
        return (node[2], node[3])
    if k == "?":
        return node[1:]
    if k == "call":
        return node[2]
    return ()


class _Survey:
    """What the compiler needs to know of a whole tree, found in one pass
    without recursion: the ids of its constant subtrees (literals and
    operators only: Tcl folds those), whether it calls a function or holds
    a NaN literal (the result then needs a NaN check), and its depth."""

    def __init__(self, root):
        self.const = set()
        self.nan = False
        self.depth = 0
        stack = [(root, 1, False)]
        while stack:
            node, d, seen = stack.pop()
            kids = _kids(node)
            if not seen:
                if d > self.depth:
                    self.depth = d
                if kids:
                    stack.append((node, d, True))
                    stack.extend((c, d + 1, False) for c in kids)
                    continue
            k = node[0]
            if k == "num":
                self.const.add(id(node))
                if node[1] != node[1]:
                    self.nan = True
            elif k == "str":
                self.const.add(id(node))
            elif k == "call":
                self.nan = True
            elif k in ("un", "bin", "?") and all(id(c) in self.const for c in kids):
                self.const.add(id(node))


def _folded(g, node, inline, survey):
    """An operator expression on literals evaluated now, as Tcl's compiler
    folds it.  In compiled code an error found so arrives already traced,
    so the command is logged as "invoked from within"."""
    if node[0] not in ("bin", "un", "?") or id(node) not in survey.const:
        return g
    try:
        value = g(None)
    except TclError as e:
        if not inline:
            return g
        msg, code = e.message, e.errorcode

        def folded_error(f):
            err = TclError(msg, code)
            err.errorinfo = msg
            err.logged = False
            raise err
        return folded_error
    except Exception:
        return g                # not folded: the error comes when it runs
    return lambda f: value


def _nan_checked(g):
    """g whose NaN result is Tcl's domain error (sqrt(-1), a NaN literal)."""
    def final_check(f):
        r = g(f)
        if r.__class__ is float and r != r:
            raise _domain()
        return r
    return final_check


def compile_expr(compiler, src, base, in_proc, inline=False):
    """Closure frame -> value for expression src (cached by the caller);
    inline: compiled into a script (not run by the expr command)."""
    try:
        node = parse_expr(src)
    except TclError as e:
        msg = e.message

        def fail(f, msg=msg, code=e.errorcode):
            err = TclError(msg, code)
            err.errorinfo = msg + parsing_context(src)
            err.logged = False
            raise err
        return fail
    survey = _Survey(node)
    ec = _ExprCompiler(compiler, Context(src, base, in_proc), inline, survey)
    if survey.depth > _DEEP:
        g = _folded(_flat(ec, node), node, inline, survey)
    else:
        g = ec.comp(node)
    if node[0] in ("num", "str", "var", "cmd", "quoted") or \
            (node[0] in ("?", "call") and _converts(node)):
        # numeric strings are normalized (expr {"0x10"} is 16), where Tcl's
        # compiler converts the result (see _converts)
        return lambda f: result_value(g(f))
    if survey.nan or node[0] == "?":
        return _nan_checked(g)
    return g


_PASS = 2       # (_converts) an operand: the state it was entered with


def _converts(root):
    """Whether Tcl converts the result of expression `root` to a number
    where it is one (INST_TRY_CVT_TO_NUMERIC; tclCompExpr.c
    CompileExprTree's `convert`): the state starts at 1, an operator sets
    0, a function call 1, an operand leaves it; a ?: starts its condition
    at 1, its true branch from the condition's state, its false branch at
    1, and ends at 1 if its true branch ended at 1, else where the false
    one ended.  So `$c ? $a : 0` converts, `$c > 0 ? $a : -$a` passes $a on
    as it is.  Without recursion: ?: chains may nest thousands deep."""
    def state(node):
        k = node[0]
        if k == "?":
            return memo[id(node)]
        if k in ("un", "bin"):
            return 0
        if k == "call":
            return 1
        return _PASS

    def after(node, entry):
        s = state(node)
        return entry if s == _PASS else s

    memo = {}
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        if node[0] != "?":
            continue
        if not done:
            stack.append((node, True))
            stack.extend((x, False) for x in node[1:] if x[0] == "?")
            continue
        c = after(node[1], 1)
        memo[id(node)] = 1 if after(node[2], c) == 1 else after(node[3], 1)
    return after(root, 1) == 1


def compile_cond(compiler, src, base, in_proc, inline=False):
    """Closure frame -> bool for a condition."""
    try:
        node = parse_expr(src)
    except TclError:
        g = compile_expr(compiler, src, base, in_proc, inline)
        return lambda f: truth(g(f))
    survey = _Survey(node)
    ec = _ExprCompiler(compiler, Context(src, base, in_proc), inline, survey)
    if survey.depth > _DEEP:
        g = _folded(_flat(ec, node), node, inline, survey)
        return lambda f: truth(g(f))
    return _folded(ec.cond(node), node, inline, survey)


def _flat(ec, root):
    """Closure frame -> value for a deep tree (a chain of thousands of
    operators, parentheses nested thousands deep): the tree becomes a flat
    program for a small stack machine, built and run without recursion,
    with the operators' own functions (arith) and the operands compiled as
    usual.  Shallow trees keep the specialized closures of _ExprCompiler."""
    prog = []                   # [opcode, argument]; jump arguments are labels
    todo = [("node", root)]
    while todo:
        what, x = todo.pop()
        if what == "emit":
            prog.append(list(x))
            continue
        if what == "label":
            x[0] = len(prog)
            continue
        k = x[0]
        if k == "un":
            todo += [("emit", ("op1", UNOPS[x[1]])), ("node", x[2])]
        elif k == "bin" and x[1] in ("&&", "||"):
            skip, end = [0], [0]
            jump = "jf" if x[1] == "&&" else "jt"
            todo += [("label", end), ("emit", ("const", 0 if x[1] == "&&" else 1)),
                     ("label", skip), ("emit", ("jmp", end)), ("emit", ("bool", None)),
                     ("node", x[3]), ("emit", (jump, skip)), ("node", x[2])]
        elif k == "bin":
            todo += [("emit", ("op2", BINOPS[x[1]])), ("node", x[3]), ("node", x[2])]
        elif k == "?":
            other, end = [0], [0]
            todo += [("label", end), ("node", x[3]), ("label", other),
                     ("emit", ("jmp", end)), ("node", x[2]), ("emit", ("jf", other)),
                     ("node", x[1])]
        elif k == "call":
            todo.append(("emit", ("call", (ec.invoker(x[1]), len(x[2])))))
            todo += [("node", a) for a in reversed(x[2])]
        else:
            prog.append(["push", ec.comp_op(x)])
    for ins in prog:
        if ins[0] in ("jf", "jt", "jmp"):
            ins[1] = ins[1][0]
    prog = [tuple(ins) for ins in prog]
    n = len(prog)

    def run_flat(f):
        stack = []
        push = stack.append
        pop = stack.pop
        pc = 0
        while pc < n:
            op, arg = prog[pc]
            pc += 1
            if op == "push":
                push(arg(f))
            elif op == "op2":
                b = pop()
                stack[-1] = arg(stack[-1], b)
            elif op == "op1":
                stack[-1] = arg(stack[-1])
            elif op == "jf":
                if not truth(pop()):
                    pc = arg
            elif op == "jt":
                if truth(pop()):
                    pc = arg
            elif op == "jmp":
                pc = arg
            elif op == "bool":
                stack[-1] = 1 if truth(stack[-1]) else 0
            elif op == "const":
                push(arg)
            else:
                invoke, argc = arg
                args = stack[len(stack) - argc:]
                del stack[len(stack) - argc:]
                push(invoke(f, args))
        return stack[-1]
    return run_flat


class _ExprCompiler:
    """Compiles one expression's tree; operands are compiled by the script
    compiler `c` in the expression's Context `ctx`."""

    def __init__(self, compiler, ctx, inline=False, survey=None):
        self.survey = survey
        self.inline = inline
        self.c = compiler
        self.ctx = ctx

    def comp(self, node):
        k = node[0]
        if k in ("bin", "un", "?") and id(node) in self.survey.const:
            # constant subexpressions are folded, as Tcl's compiler does
            return _folded(self.comp_op(node), node, self.inline, self.survey)
        if k in ("bin", "un") and fusable(node, self.survey) >= 2:
            return generate(self, node, False)      # one function for the tree
        return self.comp_op(node)

    def comp_op(self, node):
        k = node[0]
        if k == "num":
            v = node[1]
            return lambda f: v
        if k == "str":
            v = node[1]
            return lambda f: v
        if k == "var":
            ref = node[1]
            if ref.index is None:
                return self.numvar_getter(ref.name)
            return self.c.var_getter(ref, self.ctx)
        if k == "cmd":
            return self.c.part_getter(node[1], self.ctx)
        if k == "quoted":
            return self.c.word_getter(Word(node[1]), self.ctx)
        if k == "un":
            g = self.comp(node[2])
            fn = UNOPS[node[1]]
            if node[1] == "-":
                def neg(f):
                    v = g(f)
                    if v.__class__ is int:
                        return -v
                    return fn(v)
                return neg
            return lambda f: fn(g(f))
        if k == "bin":
            return self.binop(node)
        if k == "?":
            c = self.cond(node[1])
            a = self.comp_raw(node[2])
            b = self.comp_raw(node[3])
            return lambda f: a(f) if c(f) else b(f)
        if k == "call":
            return self.call(node)
        raise AssertionError(node)

    def comp_raw(self, node):
        """A ?: branch: Tcl passes a variable's value on unchanged."""
        if node[0] == "var":
            return self.c.var_getter(node[1], self.ctx)
        return self.comp(node)

    def binop(self, node):
        op, l, r = node[1], node[2], node[3]
        if op in ("&&", "||"):
            c = self.cond(node)
            return lambda f: 1 if c(f) else 0
        if op == "**" and l[0] == "num" and len(l) > 2 and l[2] != str(l[1]) \
                and l[2][0] in "0123456789.":
            # x ** 1 is x itself in Tcl, so a literal base keeps its spelling
            # (not Inf and NaN, which are no literal of Tcl's)
            text = l[2]
            a = lambda f: text  # noqa: E731
        else:
            a = self.comp(l)
        b = self.comp(r)
        fn = BINOPS[op]
        vname = self.simple_var(l)
        if vname is not None and r[0] == "num" and r[1].__class__ is int and op in "+-":
            k = r[1] if op == "+" else -r[1]
            read_var = self.c.interp.read_var

            def var_addk(f):
                c = f.vars.get(vname)
                x = c.value if c is not None else None
                if x is None:
                    x = read_var(f, vname)
                if x.__class__ is str:
                    x = shimmer(c, x)
                if x.__class__ is int:
                    return x + k
                return fn(x, r[1])
            return var_addk
        rname = self.simple_var(r)
        if vname is not None and rname is not None and op in ("+", "-", "*"):
            read_var = self.c.interp.read_var
            pyop = {"+": lambda x, y: x + y, "-": lambda x, y: x - y,
                    "*": lambda x, y: x * y}[op]
            if op == "+":
                def var_add_var(f):
                    d = f.vars
                    c = d.get(vname)
                    x = c.value if c is not None else None
                    if x is None:
                        x = read_var(f, vname)
                    if x.__class__ is str:
                        x = shimmer(c, x)
                    c = d.get(rname)
                    y = c.value if c is not None else None
                    if y is None:
                        y = read_var(f, rname)
                    if y.__class__ is str:
                        y = shimmer(c, y)
                    if x.__class__ is int and y.__class__ is int:
                        return x + y
                    return fn(x, y)
                return var_add_var

            def var_op_var(f):
                d = f.vars
                c = d.get(vname)
                x = c.value if c is not None else None
                if x is None:
                    x = read_var(f, vname)
                if x.__class__ is str:
                    x = shimmer(c, x)
                c = d.get(rname)
                y = c.value if c is not None else None
                if y is None:
                    y = read_var(f, rname)
                if y.__class__ is str:
                    y = shimmer(c, y)
                if x.__class__ is int and y.__class__ is int:
                    return pyop(x, y)
                return fn(x, y)
            return var_op_var
        if op == "+":
            if r[0] == "num" and r[1].__class__ is int:
                k = r[1]

                def addk(f):
                    x = a(f)
                    if x.__class__ is int:
                        return x + k
                    return fn(x, k)
                return addk

            def add(f):
                x = a(f)
                y = b(f)
                if x.__class__ is int and y.__class__ is int:
                    return x + y
                return fn(x, y)
            return add
        if op == "-":
            if r[0] == "num" and r[1].__class__ is int:
                k = r[1]

                def subk(f):
                    x = a(f)
                    if x.__class__ is int:
                        return x - k
                    return fn(x, k)
                return subk

            def sub(f):
                x = a(f)
                y = b(f)
                if x.__class__ is int and y.__class__ is int:
                    return x - y
                return fn(x, y)
            return sub
        if op == "*":
            def mul(f):
                x = a(f)
                y = b(f)
                if x.__class__ is int and y.__class__ is int:
                    return x * y
                return fn(x, y)
            return mul
        if op == "%" and vname is not None and r[0] == "num" and r[1].__class__ is int \
                and r[1] != 0:
            k = r[1]
            read_var = self.c.interp.read_var

            def var_modk(f):
                c = f.vars.get(vname)
                x = c.value if c is not None else None
                if x is None:
                    x = read_var(f, vname)
                if x.__class__ is str:
                    x = shimmer(c, x)
                if x.__class__ is int:
                    return x % k
                return fn(x, k)
            return var_modk
        if op == "%":
            def mod(f):
                x = a(f)
                y = b(f)
                if x.__class__ is int and y.__class__ is int and y:
                    return x % y
                return fn(x, y)
            return mod
        if op in ("<", ">", "<=", ">=", "==", "!="):
            c = self.cond(node)
            return lambda f: 1 if c(f) else 0
        return lambda f: fn(a(f), b(f))

    def cond(self, node):
        """Closure frame -> bool."""
        k = node[0]
        if k in ("bin", "un") and fusable(node, self.survey) >= 2:
            return generate(self, node, True)
        if k == "bin":
            op = node[1]
            if op == "&&":
                x = self.cond(node[2])
                y = self.cond(node[3])
                return lambda f: x(f) and y(f)
            if op == "||":
                x = self.cond(node[2])
                y = self.cond(node[3])
                return lambda f: x(f) or y(f)
            if op in ("<", ">", "<=", ">=", "==", "!="):
                return self.compare(node)
        if k == "un" and node[1] == "!":
            g = self.comp(node[2])
            return lambda f: not truth(g(f))
        if k == "num":
            v = bool(node[1])
            return lambda f: v
        g = self.comp(node)
        if k == "bin" and node[1] in ("eq", "ne", "in", "ni"):
            return lambda f: g(f) == 1

        def generic(f):
            v = g(f)
            if v.__class__ is int:
                return v != 0
            return truth(v)
        return generic

    def numvar_getter(self, name):
        """$name as an operand: a numeric string is read as its number, and
        stored back in the variable when that keeps its string (Tcl caches
        the integer form of the value the same way)."""
        read_var = self.c.interp.read_var

        def getvar_num(f):
            c = f.vars.get(name)
            x = c.value if c is not None else None
            if x is None:
                x = read_var(f, name)
            if x.__class__ is str:
                return shimmer(c, x)
            return x
        return getvar_num

    def simple_var(self, node):
        """The name of a plain $name operand, else None."""
        if node[0] == "var" and node[1].index is None:
            return node[1].name
        return None

    def compare(self, node):
        op, l, r = node[1], node[2], node[3]
        a = self.comp(l)
        fn = BINOPS[op]
        pyop = {"<": operator.lt, ">": operator.gt, "<=": operator.le, ">=": operator.ge,
                "==": operator.eq, "!=": operator.ne}[op]
        vname = self.simple_var(l)
        if vname is not None and r[0] == "num" and r[1].__class__ is int:
            k = r[1]
            read_var = self.c.interp.read_var
            if op == "<":
                def var_ltk(f):
                    c = f.vars.get(vname)
                    x = c.value if c is not None else None
                    if x is None:
                        x = read_var(f, vname)
                    if x.__class__ is str:
                        x = shimmer(c, x)
                    if x.__class__ is int:
                        return x < k
                    return fn(x, k) == 1
                return var_ltk

            def var_cmpk(f):
                c = f.vars.get(vname)
                x = c.value if c is not None else None
                if x is None:
                    x = read_var(f, vname)
                if x.__class__ is str:
                    x = shimmer(c, x)
                if x.__class__ is int:
                    return pyop(x, k)
                return fn(x, k) == 1
            return var_cmpk
        if r[0] == "num" and r[1].__class__ is int:
            k = r[1]
            if op == "<":
                def ltk(f):
                    x = a(f)
                    if x.__class__ is int:
                        return x < k
                    return fn(x, k) == 1
                return ltk
            if op == "==":
                def eqk(f):
                    x = a(f)
                    if x.__class__ is int:
                        return x == k
                    return fn(x, k) == 1
                return eqk

            def cmpk(f):
                x = a(f)
                if x.__class__ is int:
                    return pyop(x, k)
                return fn(x, k) == 1
            return cmpk
        rname = self.simple_var(r)
        if vname is not None and rname is not None:
            read_var = self.c.interp.read_var

            def var_cmp_var(f):
                d = f.vars
                c = d.get(vname)
                x = c.value if c is not None else None
                if x is None:
                    x = read_var(f, vname)
                if x.__class__ is str:
                    x = shimmer(c, x)
                c = d.get(rname)
                y = c.value if c is not None else None
                if y is None:
                    y = read_var(f, rname)
                if y.__class__ is str:
                    y = shimmer(c, y)
                if x.__class__ is int and y.__class__ is int:
                    return pyop(x, y)
                return fn(x, y) == 1
            return var_cmp_var
        b = self.comp(r)

        def cmp2(f):
            x = a(f)
            y = b(f)
            if x.__class__ is int and y.__class__ is int:
                return pyop(x, y)
            return fn(x, y) == 1
        return cmp2

    def invoker(self, name):
        """Function (frame, argv) -> value calling math function `name`."""
        interp = self.c.interp
        site = [-1, None, None]
        cmd_epoch = self.c.cmd_epoch
        qname = "tcl::mathfunc::" + name

        def invoke(f, argv):
            if site[0] != cmd_epoch[0] or site[1] is not f.ns:
                cmd = interp.lookup_command(qname, f.ns)
                if cmd is None:
                    cmd = interp.lookup_command("::" + qname)
                site[0], site[1], site[2] = cmd_epoch[0], f.ns, cmd
            cmd = site[2]
            if cmd is None:
                raise TclError(f'invalid command name "{qname}"',
                               f"TCL LOOKUP COMMAND {qname}")
            direct = mathfunc.DIRECT.get(cmd.func)
            if direct is not None:
                return direct(interp, name, argv)
            return interp.call_command([qname] + argv)
        return invoke

    def call(self, node):
        name, args = node[1], node[2]
        gs = [self.comp(x) for x in args]
        interp = self.c.interp
        site = [-1, None, None]
        cmd_epoch = self.c.cmd_epoch
        qname = "tcl::mathfunc::" + name if not name.startswith("::") else name

        def callf(f):
            if site[0] != cmd_epoch[0] or site[1] is not f.ns:
                cmd = interp.lookup_command(qname, f.ns)
                if cmd is None and not qname.startswith("::"):
                    cmd = interp.lookup_command("::" + qname)
                site[0], site[1], site[2] = cmd_epoch[0], f.ns, cmd
            cmd = site[2]
            argv = [g(f) for g in gs]
            if cmd is None:
                raise TclError(f'invalid command name "{qname}"',
                               f"TCL LOOKUP COMMAND {qname}")
            direct = mathfunc.DIRECT.get(cmd.func)
            if direct is not None:
                return direct(interp, name, argv)
            return interp.call_command([qname] + argv)
        return callf
