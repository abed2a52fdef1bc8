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
from rqs.tcl.expr_parse import parse_expr
from rqs.tcl.parser import Context, Word


def _constant(node):
    """Whether node holds only literals and operators (Tcl folds those)."""
    k = node[0]
    if k in ("num", "str"):
        return True
    if k in ("var", "cmd", "quoted", "call"):
        return False
    return all(_constant(x) for x in node[1:] if isinstance(x, tuple))


def _folded(g, node, inline):
    """An operator expression on literals evaluated now, as Tcl's compiler
    folds it.  In compiled code an error found so arrives already traced,
    so the command is logged as "invoked from within"."""
    if node[0] not in ("bin", "un", "?") or not _constant(node):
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
    return lambda f: value


def compile_expr(compiler, src, base, in_proc, inline=False):
    """Closure frame -> value for expression src (cached by the caller);
    inline: compiled into a script (not run by the expr command)."""
    try:
        node = parse_expr(src)
    except TclError as e:
        msg = e.message

        def fail(f, msg=msg, code=e.errorcode):
            err = TclError(msg, code)
            err.errorinfo = f'{msg}\n    (parsing expression "{_trunc(src)}")'
            err.logged = False
            raise err
        return fail
    g = _ExprCompiler(compiler, Context(src, base, in_proc), inline).comp(node)
    if node[0] in ("num", "str", "var", "cmd", "quoted"):
        # a lone operand: numeric strings are normalized
        return lambda f: result_value(g(f))
    if "'call'" in repr(node):
        # sqrt() of a negative number is NaN; only a NaN result is an error
        def final_check(f):
            r = g(f)
            if r.__class__ is float and r != r:
                raise _domain()
            return r
        return final_check
    return g


def compile_cond(compiler, src, base, in_proc, inline=False):
    """Closure frame -> bool for a condition."""
    try:
        node = parse_expr(src)
    except TclError:
        g = compile_expr(compiler, src, base, in_proc, inline)
        return lambda f: truth(g(f))
    ec = _ExprCompiler(compiler, Context(src, base, in_proc), inline)
    return _folded(ec.cond(node), node, inline)


def _trunc(s):
    return s if len(s) <= 150 else s[:150] + "..."


class _ExprCompiler:
    """Compiles one expression's tree; operands are compiled by the script
    compiler `c` in the expression's Context `ctx`."""

    def __init__(self, compiler, ctx, inline=False):
        self.inline = inline
        self.c = compiler
        self.ctx = ctx

    def comp(self, node):
        k = node[0]
        if k in ("bin", "un", "?") and _constant(node):
            # constant subexpressions are folded, as Tcl's compiler does
            return _folded(self.comp_op(node), node, self.inline)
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
        if op == "**" and l[0] == "num" and len(l) > 2 and l[2] != str(l[1]):
            # x ** 1 is x itself in Tcl, so a literal base keeps its spelling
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
            x = self.cond(node[2])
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
