"""`expr`: parse Tcl 8.6 expressions and compile them to closures.

Grammar (lowest to highest precedence, as expr(n)):
    ?:  ||  &&  |  ^  &  in ni  eq ne  == !=  < > <= >=  << >>  + -  * / %  **
    unary - + ~ !
Operands: numbers (decimal, 0x, 0o, 0b, leading-0 octal, doubles, Inf/NaN),
$variables, [commands], "quoted" and {braced} strings, boolean words, and
math functions f(arg, ...) resolved as ::tcl::mathfunc commands.

Integers are Python ints (arbitrary precision, as Tcl's bignums); doubles
are Python floats formatted by values.format_double.  A compiled expression
is a closure `frame -> value`; `compile_cond` gives `frame -> bool` for the
conditions of if/while/for, with fast paths for integer comparisons.
"""

import math
import re

from rqs.tcl.errors import TclError
from rqs.tcl.parser import CmdSub, ParseError, _Parser
from rqs.tcl.values import (format_double, parse_int, parse_number, to_bool, to_list,
                            to_str, _bool_word)

_BINPREC = {
    "||": 2, "&&": 3, "|": 4, "^": 5, "&": 6, "in": 7, "ni": 7, "eq": 8, "ne": 8,
    "==": 9, "!=": 9, "<": 10, ">": 10, "<=": 10, ">=": 10, "<<": 11, ">>": 11,
    "+": 12, "-": 12, "*": 13, "/": 13, "%": 13, "**": 14,
}
_OPS3 = ()
_OPS2 = ("**", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||")
_OPS1 = "+-*/%<>&|^~!?:(),"
_SPACE = " \t\n\v\f\r"


class _Tok:
    __slots__ = ("kind", "val", "pos", "end")

    def __init__(self, kind, val, pos, end):
        self.kind = kind    # 'op', 'operand', 'func', 'end'
        self.val = val
        self.pos = pos
        self.end = end


def _err(src, msg, pos=None):
    if pos is None:
        return TclError(f'{msg}\nin expression "{src}"', "TCL PARSE EXPR")
    return TclError(f'{msg} at _@_\nin expression "{src[:pos]}_@_{src[pos:]}"',
                    "TCL PARSE EXPR")


_NUM_RE = re.compile(
    r"0[xX][0-9a-fA-F]+|0[oO][0-7]+|0[bB][01]+|"
    r"(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_WORD_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:::[A-Za-z0-9_]+)*|::[A-Za-z_][A-Za-z0-9_:]*")


class _Lexer:
    def __init__(self, src):
        self.src = src
        self.p = _Parser(src)
        self.i = 0

    def next(self):
        s = self.src
        n = len(s)
        i = self.i
        while i < n and s[i] in _SPACE:
            i += 1
        if i >= n:
            self.i = i
            return _Tok("end", None, i, i)
        c = s[i]
        if c.isdigit() or (c == "." and i + 1 < n and s[i + 1].isdigit()):
            m = _NUM_RE.match(s, i)
            text = m.group(0)
            j = m.end()
            # a number run into letters or digits is one invalid bareword
            k = i
            while k < n and (s[k].isalnum() or s[k] == "_"):
                k += 1
            v = parse_int(text) if "." not in text and "e" not in text.lower() \
                or text.lower().startswith("0x") else None
            if v is None:
                try:
                    v = float(text)
                except ValueError:
                    v = None
                if "." not in text and "e" not in text.lower():
                    v = None
            if k > j or v is None:
                w = s[i:max(k, j)]
                hint = ""
                low = w.lower()
                if low.startswith("0b"):
                    hint = " (invalid binary number?)"
                elif low.startswith("0o") or (len(w) > 1 and w[0] == "0" and w[1].isdigit()):
                    hint = " (invalid octal number?)"
                raise TclError(
                    f'invalid bareword "{w}"\nin expression "{s}";\n'
                    f'should be "${w}" or "{{{w}}}" or "{w}(...)" or ...' + hint,
                    "TCL PARSE EXPR BAREWORD")
            self.i = j
            return _Tok("operand", ("num", v, text), i, j)
        if c == "$":
            ref, j = self.p._var(i)
            if ref is None:
                raise _err(s, 'invalid character "$"')
            self.i = j
            return _Tok("operand", ("var", ref), i, j)
        if c == "[":
            try:
                j = self.p._bracket(i)
            except ParseError as e:
                raise _err(s, e.message)
            self.i = j + 1
            return _Tok("operand", ("cmd", CmdSub(s[i + 1:j], i + 1)), i, j + 1)
        if c == '"':
            try:
                parts, j = self.p._parts(i + 1, False, quoted=True)
            except ParseError as e:
                raise _err(s, e.message)
            self.i = j
            if not parts:
                return _Tok("operand", ("str", ""), i, j)
            if len(parts) == 1 and type(parts[0]) is str:
                return _Tok("operand", ("str", parts[0]), i, j)
            return _Tok("operand", ("quoted", parts), i, j)
        if c == "{":
            try:
                text, j = self.p._braced(i)
            except ParseError as e:
                raise _err(s, e.message)
            self.i = j
            return _Tok("operand", ("str", text), i, j)
        two = s[i:i + 2]
        if two in _OPS2:
            self.i = i + 2
            return _Tok("op", two, i, i + 2)
        if c in _OPS1:
            self.i = i + 1
            return _Tok("op", c, i, i + 1)
        if c == '"':
            pass
        m = _WORD_RE.match(s, i)
        if m is not None:
            w = m.group(0)
            j = m.end()
            if w in ("eq", "ne", "in", "ni"):
                self.i = j
                return _Tok("op", w, i, j)
            k = j
            while k < n and s[k] in _SPACE:
                k += 1
            if k < n and s[k] == "(":
                self.i = k + 1
                return _Tok("func", w, i, k + 1)
            if _bool_word(w) is not None:
                self.i = j
                return _Tok("operand", ("str", w), i, j)
            low = w.lower()
            if low in ("inf", "infinity", "nan"):
                self.i = j
                return _Tok("operand", ("num", parse_number(w)), i, j)
            raise TclError(
                f'invalid bareword "{w}"\nin expression "{s}";\n'
                f'should be "${w}" or "{{{w}}}" or "{w}(...)" or ...',
                "TCL PARSE EXPR BAREWORD")
        raise _err(s, f'invalid character "{c}"')


class _ExprParser:
    def __init__(self, src):
        self.src = src
        self.lex = _Lexer(src)
        self.tok = self.lex.next()
        self.depth = 0

    def advance(self):
        self.tok = self.lex.next()

    def parse(self):
        if self.tok.kind == "end":
            raise _err(self.src, "empty expression")
        node = self.expr(0)
        t = self.tok
        if t.kind != "end":
            if t.kind == "op" and t.val == ")":
                raise _err(self.src, "unbalanced close paren")
            if t.kind == "op" and t.val == ",":
                raise _err(self.src, 'unexpected "," outside function argument list')
            raise _err(self.src, "missing operator", t.pos)
        return node

    def expr(self, minprec):
        left = self.unary()
        while True:
            t = self.tok
            if t.kind != "op":
                if t.kind in ("operand", "func"):
                    raise _err(self.src, "missing operator", t.pos)
                return left
            op = t.val
            if op == "?":
                if minprec > 1:
                    return left
                self.advance()
                a = self.expr(0)
                if not (self.tok.kind == "op" and self.tok.val == ":"):
                    raise _err(self.src, 'missing operator ":"', self.tok.pos)
                self.advance()
                b = self.expr(1)
                left = ("?", left, a, b)
                continue
            prec = _BINPREC.get(op)
            if prec is None or prec < minprec:
                return left
            self.advance()
            if op == "**":
                right = self.expr(prec)          # right associative
            else:
                right = self.expr(prec + 1)
            left = ("bin", op, left, right)

    def unary(self):
        t = self.tok
        if t.kind == "op" and t.val in "-+~!" and len(t.val) == 1:
            self.advance()
            return ("un", t.val, self.unary())
        return self.primary()

    def primary(self):
        t = self.tok
        if t.kind == "operand":
            self.advance()
            return t.val
        if t.kind == "func":
            name = t.val
            self.advance()
            args = []
            if self.tok.kind == "op" and self.tok.val == ")":
                self.advance()
                return ("call", name, args)
            if self.tok.kind == "end":
                raise _err(self.src, "unbalanced open paren")
            while True:
                args.append(self.expr(0))
                tk = self.tok
                if tk.kind == "op" and tk.val == ",":
                    self.advance()
                    continue
                if tk.kind == "op" and tk.val == ")":
                    self.advance()
                    return ("call", name, args)
                if tk.kind == "end":
                    raise _err(self.src, "unbalanced open paren")
                raise _err(self.src, "missing operator", tk.pos)
        if t.kind == "op" and t.val == "(":
            self.advance()
            if self.tok.kind == "op" and self.tok.val == ")":
                raise _err(self.src, "empty subexpression", self.tok.pos)
            if self.tok.kind == "end":
                raise _err(self.src, "unbalanced open paren")
            node = self.expr(0)
            if not (self.tok.kind == "op" and self.tok.val == ")"):
                if self.tok.kind == "end":
                    raise _err(self.src, "unbalanced open paren")
                raise _err(self.src, "missing operator", self.tok.pos)
            self.advance()
            return node
        raise _err(self.src, "missing operand", t.pos)


def parse_expr(src):
    try:
        return _ExprParser(src).parse()
    except ParseError as e:
        raise TclError(e.message, "TCL PARSE EXPR")


# ====================================================================== values

def _nonnum(v, op):
    s = to_str(v)
    if s == "":
        return TclError(f'can\'t use empty string as operand of "{op}"',
                        "ARITH DOMAIN {empty string}")
    return TclError(f'can\'t use non-numeric string as operand of "{op}"',
                    "ARITH DOMAIN {non-numeric string}")


def _nan_operand(op):
    return TclError(f'can\'t use non-numeric floating-point value as operand of "{op}"',
                    "ARITH DOMAIN {non-numeric floating-point value}")


def num(v, op):
    c = v.__class__
    if c is int:
        return v
    if c is float:
        if v != v:
            raise _nan_operand(op)
        return v
    r = parse_number(v if c is str else to_str(v))
    if r is None:
        raise _nonnum(v, op)
    if r != r:
        raise _nan_operand(op)
    return r


def num_or_none(v):
    c = v.__class__
    if c is int or c is float:
        return v
    return parse_number(v if c is str else to_str(v))


def intarg(v, op):
    r = num(v, op)
    if r.__class__ is float:
        raise TclError(f'can\'t use floating-point value as operand of "{op}"',
                       "ARITH DOMAIN {floating-point value}")
    return r


def _domain():
    return TclError("domain error: argument not in valid range",
                    "ARITH DOMAIN {domain error: argument not in valid range}")


def _check(r):
    if r.__class__ is float and r != r:
        raise _domain()
    return r


def _fadd(a, b):
    try:
        return _check(a + b)
    except OverflowError:
        return _check(float(a) + float(b))


def op_add(a, b):
    return _fadd(num(a, "+"), num(b, "+"))


def op_sub(a, b):
    a = num(a, "-")
    b = num(b, "-")
    try:
        return _check(a - b)
    except OverflowError:
        return _check(float(a) - float(b))


def op_mul(a, b):
    a = num(a, "*")
    b = num(b, "*")
    try:
        return _check(a * b)
    except OverflowError:
        return _check(float(a) * float(b))


def _divzero():
    return TclError("divide by zero", "ARITH DIVZERO {divide by zero}")


def op_div(a, b):
    a = num(a, "/")
    b = num(b, "/")
    if a.__class__ is int and b.__class__ is int:
        if b == 0:
            raise _divzero()
        return a // b
    a = float(a) if a.__class__ is int else a
    b = float(b) if b.__class__ is int else b
    if b == 0.0:
        if a == 0.0 or a != a:
            raise _domain()
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return _check(a / b)


def op_mod(a, b):
    a = intarg(a, "%")
    b = intarg(b, "%")
    if b == 0:
        raise _divzero()
    return a % b


def op_pow(a, b):
    a0 = a
    a = num(a, "**")
    b = num(b, "**")
    if b.__class__ is int and b == 1 and a.__class__ is int:
        return a0           # Tcl returns the base operand itself
    if a.__class__ is int and b.__class__ is int:
        if b < 0:
            if a == 0:
                raise TclError("exponentiation of zero by negative power",
                               "ARITH DOMAIN {exponentiation of zero by negative power}")
            if a == 1:
                return 1
            if a == -1:
                return -1 if b % 2 else 1
            return 0
        if a in (0, 1):
            return a if b else 1
        if a == -1:
            return -1 if b % 2 else 1
        # a result of over a billion bits: Tcl refuses it the same way
        if b * (abs(a).bit_length() - 1) > 2 ** 30:
            raise TclError("exponent too large", "ARITH DOMAIN {exponent too large}")
        try:
            return a ** b
        except MemoryError:
            raise TclError("exponent too large", "ARITH DOMAIN {exponent too large}")
    if a == 0 and b < 0:
        raise TclError("exponentiation of zero by negative power",
                       "ARITH DOMAIN {exponentiation of zero by negative power}")
    try:
        return _check(math.pow(float(a), float(b)))
    except OverflowError:
        return math.inf
    except ValueError:
        raise _domain()


_INT_MAX = 2 ** 31 - 1


def _too_large():
    return TclError("integer value too large to represent",
                    "ARITH IOVERFLOW {integer value too large to represent}")


def op_shl(a, b):
    a = intarg(a, "<<")
    b = intarg(b, "<<")
    if b < 0:
        raise TclError("negative shift argument", "NONE")
    if a == 0:
        return 0
    if b > _INT_MAX:
        raise _too_large()
    try:
        return a << b
    except MemoryError:
        raise _too_large()


def op_shr(a, b):
    a = intarg(a, ">>")
    b = intarg(b, ">>")
    if b < 0:
        raise TclError("negative shift argument", "NONE")
    if b > a.bit_length():
        return -1 if a < 0 else 0
    return a >> b


def op_band(a, b):
    return intarg(a, "&") & intarg(b, "&")


def op_bor(a, b):
    return intarg(a, "|") | intarg(b, "|")


def op_bxor(a, b):
    return intarg(a, "^") ^ intarg(b, "^")


def op_lt(a, b):
    if a.__class__ is int and b.__class__ is int:
        return 1 if a < b else 0
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x < y else 0
    return 1 if to_str(a) < to_str(b) else 0


def op_gt(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x > y else 0
    return 1 if to_str(a) > to_str(b) else 0


def op_le(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x <= y else 0
    return 1 if to_str(a) <= to_str(b) else 0


def op_ge(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x >= y else 0
    return 1 if to_str(a) >= to_str(b) else 0


def op_eq(a, b):
    x, y = num_or_none(a), num_or_none(b)
    if x is not None and y is not None:
        return 1 if x == y else 0
    return 1 if to_str(a) == to_str(b) else 0


def op_ne(a, b):
    return 1 - op_eq(a, b)


def op_seq(a, b):
    return 1 if to_str(a) == to_str(b) else 0


def op_sne(a, b):
    return 0 if to_str(a) == to_str(b) else 1


def op_in(a, b):
    s = to_str(a)
    for x in to_list(b):
        if to_str(x) == s:
            return 1
    return 0


def op_ni(a, b):
    return 1 - op_in(a, b)


BINOPS = {
    "+": op_add, "-": op_sub, "*": op_mul, "/": op_div, "%": op_mod, "**": op_pow,
    "<<": op_shl, ">>": op_shr, "&": op_band, "|": op_bor, "^": op_bxor,
    "<": op_lt, ">": op_gt, "<=": op_le, ">=": op_ge, "==": op_eq, "!=": op_ne,
    "eq": op_seq, "ne": op_sne, "in": op_in, "ni": op_ni,
}


def un_minus(a):
    a = num(a, "-")
    return -a


def un_plus(a):
    return num(a, "+")


def un_not(a):
    c = a.__class__
    if c is int:
        return 0 if a else 1
    if c is float:
        if a != a:
            raise _nan_operand("!")
        return 0 if a else 1
    s = to_str(a)
    r = parse_number(s)
    if r is not None:
        return 0 if r else 1
    b = _bool_word(s)
    if b is None:
        raise _nonnum(a, "!")
    return 0 if b else 1


def un_bnot(a):
    return ~intarg(a, "~")


UNOPS = {"-": un_minus, "+": un_plus, "!": un_not, "~": un_bnot}


def not_a_number():
    return TclError("floating point value is Not a Number",
                    "ARITH DOMAIN {floating point value is Not a Number}")


def truth(v):
    """Boolean value of an operand of && || ?: (tclsh's messages)."""
    c = v.__class__
    if c is int:
        return v != 0
    if c is float:
        if v != v:
            raise not_a_number()
        return v != 0.0
    return to_bool(v)


def shimmer(cell, s):
    """The number a variable's string s denotes when s is that number's
    canonical form (then the cell keeps the number); else s unchanged."""
    r = parse_number(s)
    if r is None:
        return s
    if r.__class__ is int:
        if str(r) != s:
            return s
    elif format_double(r) != s:
        return s
    if cell is not None and cell.value is s:
        cell.value = r
    return r


def result_value(v):
    """expr's result: numeric strings become numbers (expr {"0x10"} is 16)."""
    c = v.__class__
    if c is int or c is float:
        return v
    s = to_str(v)
    r = parse_number(s)
    if r is None:
        return v
    if r.__class__ is float and r != r:
        raise _domain()
    return r


# ====================================================================== compile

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
    ctx = _Ctx(compiler, base, in_proc, src, inline)
    g = ctx.comp(node)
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
    ctx = _Ctx(compiler, base, in_proc, src, inline)
    return _folded(ctx.cond(node), node, inline)


def _trunc(s):
    return s if len(s) <= 150 else s[:150] + "..."


class _Ctx:
    def __init__(self, compiler, base, in_proc, src, inline=False):
        self.inline = inline
        self.c = compiler
        self.base = base
        self.in_proc = in_proc
        self.src = src
        from rqs.tcl.compile import _newlines
        self.nl = _newlines(src)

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
            return self.c.var_getter(ref, self.src, self.nl, self.base, self.in_proc)
        if k == "cmd":
            return self.c.part_getter(node[1], self.src, self.nl, self.base, self.in_proc)
        if k == "quoted":
            from rqs.tcl.parser import Word
            return self.c.word_getter(Word(node[1]), self.src, self.nl, self.base,
                                      self.in_proc)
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
            return self.c.var_getter(node[1], self.src, self.nl, self.base, self.in_proc)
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
        import operator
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
        from rqs.tcl import mathfunc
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
