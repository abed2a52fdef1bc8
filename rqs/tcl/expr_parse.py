"""Parsing Tcl expressions into trees (the parsing half of tclCompExpr.c).

`parse_expr(src)` gives the tree rqs.tcl.expr compiles:

    ("num", value, text) | ("num", value) | ("str", text) | ("var", VarRef)
    ("cmd", CmdSub) | ("quoted", parts) | ("un", op, x) | ("bin", op, l, r)
    ("?", cond, a, b) | ("call", name, [args])

The parser works as Tcl's does, without recursion: one loop reads a
lexeme at a time and keeps a stack of incomplete trees (operators still
waiting for their right operand); precedence decides how far a new
operator closes that stack.  So chains of any length and parentheses of
any depth parse in linear time and bounded Python stack, and every syntax
error comes with tclsh's message, error code (TCL PARSE EXPR MISSING, ...)
and excerpt of the expression (25 bytes around the error, `_@_` marking
the spot).
"""

import re

from rqs.tcl.errors import TclError
from rqs.tcl.parser import CmdSub, ParseError, _Parser
from rqs.tcl.values import _bool_word, parse_int


# precedence, lowest first (Tcl's enum Precedence)
_P_END, _P_START, _P_CLOSE, _P_OPEN, _P_COMMA, _P_COND = 1, 2, 3, 4, 5, 6
_BINPREC = {
    "||": 7, "&&": 8, "|": 9, "^": 10, "&": 11,
    "==": 12, "!=": 12, "eq": 12, "ne": 12, "in": 12, "ni": 12,
    "<": 13, ">": 13, "<=": 13, ">=": 13, "<<": 14, ">>": 14,
    "+": 15, "-": 15, "*": 16, "/": 16, "%": 16, "**": 17,
    ",": _P_COMMA, "?": _P_COND, ":": _P_COND, ")": _P_CLOSE, "END": _P_END,
}
_P_UNARY = 18

_SPACE = " \t\n\v\f\r"
_LIMIT = 25
_MARK = "_@_"

# characters that are a lexeme by themselves
_SINGLE = {"%": "%", "(": "(", ")": ")", "+": "+", ",": ",", "-": "-", "/": "/",
           ":": ":", "?": "?", "^": "^", "~": "~"}
_DOUBLE = {"*": ("*", "**"), "!": ("!", "!="), "&": ("&", "&&"), "|": ("|", "||"),
           "<": ("<", "<=", "<<"), ">": (">", ">=", ">>")}
_WORDOPS = ("eq", "ne", "in", "ni")

_DEC = re.compile(r"[0-9]+(\.[0-9]*)?([eE][+-]?[0-9]+)?|\.[0-9]+([eE][+-]?[0-9]+)?")
_RADIX = re.compile(r"0(?:[xX][0-9a-fA-F]+|[oO][0-7]+|[bB][01]+)")
_OCTAL = re.compile(r"0[0-7]*")
_SPECIAL = re.compile(r"(?i:infinity|inf|nan(?:\([0-9a-fA-F]*\))?)")
_BARE = re.compile(r"[A-Za-z0-9_]*")


def _is_bare(c):
    return c.isascii() and (c.isalnum() or c == "_")


def _number(s, i):
    """The longest Tcl number at s[i:] as (end, value), or None."""
    m = _RADIX.match(s, i) if s[i] == "0" else None
    if m is not None:
        return m.end(), int(m.group(0)[2:], {"x": 16, "o": 8, "b": 2}[m.group(0)[1].lower()])
    m = _DEC.match(s, i)
    if m is not None:
        text = m.group(0)
        if m.group(1) is not None or m.group(2) is not None or text[0] == ".":
            return m.end(), float(text)
        if text[0] == "0" and len(text) > 1:
            m = _OCTAL.match(s, i)
            return m.end(), int(m.group(0), 8)
        return m.end(), int(text)
    m = _SPECIAL.match(s, i)
    if m is not None:
        w = m.group(0).lower()
        return m.end(), float("nan") if w.startswith("nan") else float("inf")
    return None


def _skip_space(s, i, n):
    while i < n:
        c = s[i]
        if c in _SPACE:
            i += 1
        elif c == "\\" and i + 1 < n and s[i + 1] == "\n":
            i += 2
        else:
            break
    return i


def _utf(text):
    """text in Tcl's own UTF-8, where bytes are counted: NUL is C0 80, a lone
    surrogate (from invalid bytes) its three bytes."""
    return text.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80")


def _text(b):
    """A %.*s piece of Tcl's message (AppendPrintfToObjVA) back to a string:
    only whole characters, so a character cut at either end of the byte
    range is left out."""
    n = len(b)
    k = n - 1
    while k > 0 and n - k < 4 and b[k] & 0xC0 == 0x80:
        k -= 1
    if n and n - k < _utf_length(b[k]):
        b = b[:k]
    k = 0
    while k < min(len(b), 3) and b[k] & 0xC0 == 0x80:
        k += 1
    return b[k:].decode("utf-8", "rqs-tcl")     # (the handler rqs.tcl.channels registers)


def _utf_length(lead):
    return 2 if 0xC0 <= lead < 0xE0 else 3 if 0xE0 <= lead < 0xF0 else \
        4 if 0xF0 <= lead < 0xF8 else 1


def _excerpt(src, start, scanned, mark):
    """Tcl's quote of the expression around s[start:start+scanned], in
    bytes of UTF-8 as tclsh counts them, each piece cut to whole characters."""
    b = _utf(src)
    bs = len(_utf(src[:start]))
    bn = len(_utf(src[start:start + scanned]))
    total = len(b)
    if bs < _LIMIT:
        head = _text(b[:bs])
    else:
        head = "..." + _text(b[bs - (_LIMIT - 3):bs])
    mid = _text(b[bs:bs + bn]) if bn < _LIMIT else _text(b[bs:bs + _LIMIT - 3]) + "..."
    rest = bs + bn
    tail = _text(b[rest:]) if rest + _LIMIT > total else _text(b[rest:rest + _LIMIT - 3]) + "..."
    return head + mid + (_MARK if mark else "") + tail


def _short(text):
    """text as Tcl quotes a long word: 22 bytes and '...' past 24."""
    b = _utf(text)
    if len(b) < _LIMIT:
        return text
    return _text(b[:_LIMIT - 3]) + "..."


def parsing_context(src):
    """The errorInfo line Tcl adds for an expression that failed to parse."""
    return f'\n    (parsing expression "{_short(src)}")'


class _Fail(Exception):
    """A syntax error found at lexeme s[start:start+scanned]."""

    def __init__(self, msg, code, start, scanned, mark=False, post=None, sub=None):
        super().__init__(msg)
        self.msg, self.code, self.sub = msg, code, sub
        self.start, self.scanned, self.mark, self.post = start, scanned, mark, post


class _Node:
    """An operator of the tree being built (Tcl's OpNode)."""

    __slots__ = ("lex", "prec", "left", "right", "prev", "name", "idx")

    def __init__(self, lex, prec, prev, left=None, name=None, idx=0):
        self.idx = idx          # place in the parser's node list
        self.lex = lex
        self.prec = prec
        self.prev = prev        # the incomplete tree below this one on the stack
        self.left = left
        self.right = None
        self.name = name        # a function's name


_EMPTY = ("empty",)             # the empty argument list of f()


class _ExprParser:
    def __init__(self, src):
        self.s = src
        self.n = len(src)
        self.p = _Parser(src)

    # ---------------------------------------------------------------- lexemes
    def lexeme(self, i):
        """(kind, lex, value, scanned) of the lexeme at s[i] (after blanks):
        kind is 'leaf', 'unary', 'binary', 'bare' (a bareword), 'plusminus',
        'invalid' or 'partial'."""
        s, n = self.s, self.n
        if i >= n:
            return "binary", "END", None, 0
        c = s[i]
        if c in _SINGLE:
            lex = _SINGLE[c]
            if lex in "+-":
                return "plusminus", lex, None, 1
            if lex == "(":
                return "unary", "(", None, 1
            if lex == "~":
                return "unary", "~", None, 1
            return "binary", lex, None, 1
        if c in _DOUBLE:
            two = s[i:i + 2]
            for op in _DOUBLE[c][1:]:
                if two == op:
                    return "binary", op, None, 2
            if c == "!":
                return "unary", "!", None, 1
            return "binary", c, None, 1
        if c == "=":
            if s.startswith("==", i):
                return "binary", "==", None, 2
            return "partial", "=", None, 1
        if c in "$[\"{":
            return "leaf", c, None, 0
        two = s[i:i + 2]
        if two in _WORDOPS and (i + 2 >= n or not (s[i + 2].isascii() and s[i + 2].isalpha())):
            return "binary", two, None, 2
        got = _number(s, i)
        if got is not None:
            end, value = got
            text = s[i:end]
            if end >= n or not _is_bare(s[end]):
                return "leaf", "num", (value, text), end - i
            if value.__class__ is float and any(not _is_bare(ch) for ch in text):
                return "leaf", "num", (value, text), end - i
            if self.lexeme(end)[0] in ("binary", "plusminus"):
                return "leaf", "num", (value, text), end - i
        if not _is_bare(c) or c == "_":
            return "invalid", c, None, 1
        end = _BARE.match(s, i).end()
        return "bare", s[i:end], None, end - i

    def operand(self, c, i):
        """The leaf at s[i] (c its first character): (tree, index after)."""
        p, s = self.p, self.s
        if c == "$":
            ref, j = p._var(i)
            if ref is None:
                raise _Fail('invalid character "$"', "BADCHAR", i, 1)
            return ("var", ref), j
        if c == "[":
            cmds, j = p._bracket_commands(i)     # parsed once (rqs.tcl.parser.CmdSub)
            return ("cmd", CmdSub(s[i + 1:j], i + 1, cmds)), j + 1
        if c == '"':
            try:
                parts, j = p._parts(i + 1, False, quoted=True)
            except ParseError as e:
                if e.message == 'missing "' and e.pos >= self.n:
                    e.pos = e.term = i
                raise
            if not parts:
                return ("str", ""), j
            if len(parts) == 1 and type(parts[0]) is str:
                return ("str", parts[0]), j
            return ("quoted", parts), j
        text, j = p._braced(i)
        return ("str", text), j

    # ---------------------------------------------------------------- parse
    def parse(self):
        s, n = self.s, self.n
        nodes = [_Node("START", _P_START, None)]
        incomplete = nodes[0]
        last_op = True          # was the last lexeme an operator?
        complete = None         # the complete tree just parsed (a tuple or a _Node)
        i = 0
        while True:
            i = _skip_space(s, i, n)
            kind, lex, value, scanned = self.lexeme(i)
            if kind == "invalid":
                raise _Fail(f'invalid character "{lex}"', "BADCHAR", i, scanned)
            if kind == "partial":
                raise _Fail(f'incomplete operator "{lex}"', "PARTOP", i, scanned)
            if kind == "bare":
                j = _skip_space(s, i + scanned, n)
                if j < n and s[j] == "(":
                    kind, lex, value = "unary", "FUNC", lex
                elif _bool_word(lex) is not None:
                    kind, lex, value = "leaf", "bool", lex
                else:
                    raise self.bareword(i, scanned)
            elif kind == "plusminus":
                kind = "unary" if last_op else "binary"
                if kind == "unary":
                    lex = "u" + lex

            if kind == "leaf":
                if not last_op:
                    raise _Fail("missing operator at " + _MARK, "MISSING", i, 0, True)
                if lex == "num":
                    v, text = value
                    complete = ("num", v, text)
                    i += scanned
                elif lex == "bool":
                    complete = ("str", value)
                    i += scanned
                else:
                    try:
                        complete, i = self.operand(lex, i)
                    except ParseError as e:
                        if e.errorcode == "TCL LIMIT STACK":
                            raise TclError(e.message, e.errorcode)
                        term = e.term
                        raise _Fail(e.message, "UNBALANCED" if e.incomplete else None,
                                    term, 1 if e.incomplete else 0)
                last_op = False
                continue

            if kind == "unary":
                if not last_op:
                    raise _Fail("missing operator at " + _MARK, "MISSING", i, 0, True)
                prec = _P_OPEN if lex == "(" else _P_UNARY
                node = _Node(lex, prec, incomplete, name=value if lex == "FUNC" else None,
                             idx=len(nodes))
                nodes.append(node)
                incomplete = node
                i += scanned
                continue

            # a binary operator (or ')' or the end)
            prec = _BINPREC[lex]
            if last_op:
                last = nodes[-1]
                if lex == ")" and last.lex == "(":
                    if nodes[-2].lex == "FUNC":
                        # f(): an empty argument list; read the ')' again
                        complete = _EMPTY
                        last_op = False
                        continue
                    raise _Fail("empty subexpression at " + _MARK, "EMPTY", i, 0, True)
                if last.prec > prec:
                    if last.lex == "(":
                        raise _Fail("unbalanced open paren", "UNBALANCED", i, scanned)
                    if last.lex == ",":
                        raise _Fail("missing function argument at " + _MARK, "MISSING",
                                    i, 0, True)
                    if last.lex == "START":
                        raise _Fail("empty expression", "EMPTY", i, scanned)
                elif lex == ")":
                    raise _Fail("unbalanced close paren", "UNBALANCED", i, scanned)
                elif lex == "," and last.lex == "(" and len(nodes) > 1 \
                        and nodes[-2].lex == "FUNC":
                    raise _Fail("missing function argument at " + _MARK, "UNBALANCED",
                                i, 0, True)
                raise _Fail("missing operand at " + _MARK, "MISSING", i, 0, True)

            # join the complete tree to the incomplete ones it belongs to
            while True:
                inc = incomplete
                if inc.prec < prec:
                    break
                if inc.prec == prec:
                    if lex == "**":
                        break               # right associative
                    if inc.lex == "?" and not (complete.__class__ is _Node
                                               and complete.lex == ":"):
                        break
                    if inc.lex == ":" and lex == "?":
                        break
                if inc.lex == "(" and lex != ")":
                    raise _Fail("unbalanced open paren", "UNBALANCED", i, scanned)
                if inc.lex == "?" and not (complete.__class__ is _Node and complete.lex == ":"):
                    raise _Fail('missing operator ":" at ' + _MARK, "MISSING", i, 0, True)
                if complete.__class__ is _Node and complete.lex == ":" and inc.lex != "?":
                    raise _Fail('unexpected operator ":" without preceding "?"',
                                "SURPRISE", i, scanned)
                inc.right = complete
                if inc.lex == "START":
                    return self.tree(inc.right)
                complete = inc
                incomplete = inc.prev
                if inc.lex == "(":
                    break                   # a ')' closes one '('
            if lex == ")":
                if inc.lex != "(":
                    raise _Fail("unbalanced close paren", "UNBALANCED", i, scanned)
                i += scanned
                last_op = False
                continue
            if lex == ",":
                if inc.lex != "(" or nodes[inc.idx - 1].lex != "FUNC":
                    raise _Fail('unexpected "," outside function argument list',
                                "SURPRISE", i, scanned)
            if complete.__class__ is _Node and complete.lex == ":":
                raise _Fail('unexpected operator ":" without preceding "?"',
                            "SURPRISE", i, scanned)
            node = _Node(lex, prec, incomplete, left=complete, idx=len(nodes))
            nodes.append(node)
            incomplete = node
            last_op = True
            i += scanned

    def bareword(self, i, scanned):
        w = self.s[i:i + scanned]
        sw = _short(w)
        post = f'should be "${sw}" or "{{{sw}}}" or "{sw}(...)" or ...'
        code, sub = "BAREWORD", None
        if w[0] == "0":
            got = _number(w, 0)
            stop = got[0] if got else 0
            if stop == 1 or (stop < len(w) and w[stop].isdigit()):
                c = w[1] if len(w) > 1 else ""
                if c == "b":
                    post += " (invalid binary number?)"
                    code, sub = "BADNUMBER", "BINARY"
                elif c == "o" or c.isdigit():
                    post += " (invalid octal number?)"
                    code, sub = "BADNUMBER", "OCTAL"
        return _Fail(f'invalid bareword "{sw}"', code, i, scanned, post=post, sub=sub)

    # ---------------------------------------------------------------- tree
    def tree(self, root):
        """The tuple tree of the _Node graph under root, built without
        recursion (post-order with an explicit stack)."""
        done = {}
        stack = [root]
        while stack:
            node = stack[-1]
            if node.__class__ is not _Node:
                stack.pop()
                continue
            kids = [k for k in (node.left, node.right)
                    if k.__class__ is _Node and id(k) not in done]
            if kids:
                stack.extend(kids)
                continue
            stack.pop()
            done[id(node)] = self.build(node, done)
        return done[id(root)] if root.__class__ is _Node else root

    @staticmethod
    def build(node, done):
        def sub(k):
            return done[id(k)] if k.__class__ is _Node else k
        lex = node.lex
        if lex == "(":
            return sub(node.right)
        if lex == ",":
            return ("args", sub(node.left), sub(node.right))
        if lex == ":":
            return (":", sub(node.left), sub(node.right))
        if lex == "?":
            colon = sub(node.right)
            return ("?", sub(node.left), colon[1], colon[2])
        if lex == "FUNC":
            inner = sub(node.right)
            args = []
            # flatten the comma chain ((a, b), c) without recursion
            while inner[0] == "args":
                args.append(inner[2])
                inner = inner[1]
            if inner is not _EMPTY:
                args.append(inner)
            args.reverse()
            return ("call", node.name, args)
        if lex[0] == "u" and len(lex) == 2:
            return ("un", lex[1], sub(node.right))
        if lex in ("!", "~"):
            return ("un", lex, sub(node.right))
        if lex in _WORDOPS:
            # string operators read a number literal as it is spelled (Tcl's
            # literal keeps its text): 01 eq 1 is false
            return ("bin", lex, _spelled(sub(node.left)), _spelled(sub(node.right)))
        return ("bin", lex, sub(node.left), sub(node.right))


def _spelled(t):
    return ("str", t[2]) if t[0] == "num" and len(t) > 2 else t


def parse_expr(src):
    """The tree of expression src; a TclError with tclsh's message, error
    code and excerpt for a syntax error."""
    try:
        return _ExprParser(src).parse()
    except _Fail as f:
        msg = f.msg + f'\nin expression "{_excerpt(src, f.start, f.scanned, f.mark)}"'
        if f.post:
            msg += ";\n" + f.post
        code = "TCL PARSE EXPR"
        if f.code:
            code += " " + f.code + (" " + f.sub if f.sub else "")
        else:
            code = "NONE"
        raise TclError(msg, code)
