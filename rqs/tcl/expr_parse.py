"""Parsing Tcl expressions into trees (the parsing half of tclCompExpr.c).

`parse_expr(src)` gives the tree rqs.tcl.expr compiles; errors carry
tclsh's messages ('missing operand at _@_', ...).
"""

import re

from rqs.tcl.errors import TclError
from rqs.tcl.parser import CmdSub, ParseError, _Parser
from rqs.tcl.values import _bool_word, parse_int, parse_number


_BINPREC = {
    "||": 2, "&&": 3, "|": 4, "^": 5, "&": 6, "in": 7, "ni": 7, "eq": 8, "ne": 8,
    "==": 9, "!=": 9, "<": 10, ">": 10, "<=": 10, ">=": 10, "<<": 11, ">>": 11,
    "+": 12, "-": 12, "*": 13, "/": 13, "%": 13, "**": 14,
}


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
