"""Tcl regular expressions (ARE syntax) on Python's `re`, and the `regexp`
and `regsub` commands.

`translate(pattern, ...)` rewrites a Tcl Advanced Regular Expression into an
equivalent Python pattern:

- Tcl's defaults are kept: `.` and `[^...]` match a newline and `^`/`$`
  anchor only at the string's ends unless `-linestop`/`-lineanchor`/`-line`
  (or the embedded options n, m, p, w) say otherwise; `$` never matches
  before a final newline.
- Escapes: `\\a \\b(backspace) \\B \\cX \\e \\f \\n \\r \\t \\v \\xhh \\uhhhh
  \\Uhhhhhhhh \\0 \\ooo`, class shorthands `\\d \\s \\w \\D \\S \\W` (also inside
  brackets, where `\\D \\S \\W` are errors as in Tcl), constraints `\\m \\M \\y \\Y
  \\A \\Z`, back-references `\\N` (multi-digit ones when that many groups have
  closed, else octal).
- Brackets: ranges, `[:alpha:]` and the other POSIX classes (with Tcl's
  Unicode meaning), `[.c.]` and `[=c=]` for single characters, `[[:<:]]` and
  `[[:>:]]`.
- Quantifiers `* + ? {m} {m,} {m,n}` (bounds up to 255) and their non-greedy
  forms, groups `( )`, `(?: )`, lookahead `(?= )` `(?! )`; `{` that does not
  start a bound is a literal.
- Metasyntax: a leading `***=` (literal), `***:`, and embedded options
  `(?bceimnpqstwx)` at the start.

What cannot be translated (docs/tcl-library.md) raises TclError: basic REs
(`(?b)`), multi-character collating elements.  The results are those of
Python's leftmost-first matching (where Tcl's POSIX leftmost-longest rule picks
a different alternative, `a|ab` on "ab", the overall extent is corrected, the
submatches may differ), but patterns without back-references, lookahead or word
constraints are matched by RE2 in linear time first (regex_engine: `(a*)*b` on
a long run of a's answers at once instead of backtracking for ever); the rest
run under a time limit that becomes a Tcl error.

That limit is a SIGALRM timer, so it holds in the main thread only, and no
deadline check in the matcher loop can replace it: the loop is Python's `re`,
in C, which looks only for signals (CPython runs their handlers in the main
thread alone) and holds the GIL throughout, so no other thread can stop it
either.  In another thread (the coroutine design without greenlets, a program
embedding the interpreter) RE2's patterns are unaffected, but a back-reference
or lookahead pattern that backtracks exponentially runs to its end.  Doing
better takes a matcher of our own or a second engine with a timeout (the
`regex` package's timeout=), whose syntax differs from re's in corners this
translator relies on.
"""

import re

import rqs.tcl.regex_engine as regex_engine
from rqs.tcl.errors import TclError
from rqs.tcl.regex_classes import CLASS_NAMES, class_char, class_set, shorthand_body
from rqs.tcl.regex_engine import (ANCHOR_BOTH, GROUPS_LIMIT_S, Expired, backtrack_limit,
                                   time_limit)

_cache = {}

class _NotRegular(Exception):
    """The pattern needs the backtracking engine (back-references, lookahead,
    word constraints): RE2 cannot take it."""


_REG_CODES = {
    "parentheses () not balanced": "REG_EPAREN", "brackets [] not balanced": "REG_EBRACK",
    "braces {} not balanced": "REG_EBRACE", "quantifier operand invalid": "REG_BADRPT",
    "invalid repetition count(s)": "REG_BADBR", "invalid escape \\ sequence": "REG_EESCAPE",
    "invalid backreference number": "REG_ESUBREG", "invalid character range": "REG_ERANGE",
    "invalid character class": "REG_ECTYPE", "invalid collating element": "REG_ECOLLATE",
    "regular expression too big": "REG_ESPACE",
}


def _bad(what):
    code = _REG_CODES.get(what, "REG_BADPAT")
    return TclError(f"couldn't compile regular expression pattern: {what}",
                    f"REGEXP {code} {{{what}}}")


_ESCAPE_CHARS = {"a": "\a", "b": "\b", "B": "\\", "e": "\x1b", "f": "\f", "n": "\n",
                 "r": "\r", "t": "\t", "v": "\v"}
_HEX = "0123456789abcdefABCDEF"
_NOTHING = {False: "(?!)", True: r"[^\x00-\x{10ffff}]"}    # a class no character is in


class _Translator:
    """One pass over an ARE producing Python syntax and `-about` facts."""

    def __init__(self, pattern, expanded, linestop, lineanchor, notbol=False, re2=False):
        self.notbol = notbol
        self.re2 = re2              # RE2 syntax (regex_engine); raises _NotRegular
        self.uses_context = False   # constraints that look at the preceding text
        self.end_sensitive = False  # constraints that look at the following text
        self.alternation = False
        self.p = pattern
        self.n = len(pattern)
        self.i = 0
        self.expanded = expanded
        self.linestop = linestop
        self.lineanchor = lineanchor
        self.groups = 0
        self.closed = 0
        self.about = set()
        self.first_quantifier = None

    def _literal(self, ch):
        if not self.re2:
            return re.escape(ch)
        return ch if ch.isascii() and ch.isalnum() else "\\x{%x}" % ord(ch)

    def _shorthand(self, c):
        """\\d \\s \\w \\D \\S \\W outside brackets."""
        if not self.re2:
            return "\\" + c
        return ("[^" if c.isupper() else "[") + shorthand_body(c.lower()) + "]"

    def _needs_backtracking(self):
        if self.re2:
            raise _NotRegular()

    # -- escapes ------------------------------------------------------
    def _char_escape(self, c):
        """Decode a character-entry escape (after the backslash); None if not one."""
        p = self.p
        if c in _ESCAPE_CHARS:
            return _ESCAPE_CHARS[c]
        if c == "c":
            if self.i >= self.n:
                raise _bad("invalid escape \\ sequence")
            ch = p[self.i]
            self.i += 1
            return chr(ord(ch) & 0x1F)
        if c in "xuU":
            limit = {"x": 8, "u": 4, "U": 8}[c]
            j = self.i
            while j < self.n and j - self.i < limit and p[j] in _HEX:
                j += 1
            if j == self.i:
                raise _bad("invalid escape \\ sequence")
            value = int(p[self.i:j], 16)
            self.i = j
            if value > 0x10FFFF:
                raise _bad("invalid escape \\ sequence")
            return chr(value)
        if c == "0":
            j = self.i
            while j < self.n and j - self.i < 2 and p[j] in "01234567":
                j += 1
            value = int("0" + p[self.i:j], 8)
            self.i = j
            return chr(value)
        return None

    def _escape(self):
        """Translate an escape outside brackets; returns (python, is_atom)."""
        p = self.p
        if self.i >= self.n:
            raise _bad("invalid escape \\ sequence")
        c = p[self.i]
        self.i += 1
        ch = self._char_escape(c)
        if ch is not None:
            return self._literal(ch), True
        if c in "dswDSW":
            self.about.update(("REG_UNONPOSIX", "REG_ULOCALE"))
            return self._shorthand(c), True
        if c in "mMyY":
            self._needs_backtracking()
        if c in "mMyYAZ":
            self.uses_context = self.uses_context or c in "mMyYA"
            self.end_sensitive = True
            self.about.update(("REG_UNONPOSIX", "REG_ULOCALE") if c in "mMyY"
                              else ("REG_UNONPOSIX",))
            return {"m": r"\b(?=\w)", "M": r"\b(?<=\w)", "y": r"\b", "Y": r"\B",
                    "A": r"\A", "Z": r"\z" if self.re2 else r"\Z"}[c], False
        if c.isdigit():
            j = self.i
            while j < self.n and p[j].isdigit():
                j += 1
            digits = c + p[self.i:j]
            if len(digits) > 1 and int(digits) > self.closed and all(d in "01234567" for d in digits):
                self.i = j
                return self._literal(chr(int(digits, 8) & 0xFFFF)), True
            if len(digits) > 1 and int(digits) > self.closed:
                digits = c
                j = self.i
            self.i = j
            number = int(digits)
            if number == 0 or number > self.closed:
                raise _bad("invalid backreference number")
            self.about.update(("REG_UBACKREF", "REG_UNONPOSIX"))
            self._needs_backtracking()
            return "(?:\\%d)" % number, True
        if c.isalnum():
            raise _bad("invalid escape \\ sequence")
        return self._literal(c), True

    # -- brackets -----------------------------------------------------
    def _bracket(self):
        """Translate a bracket expression (self.i is after '[')."""
        p = self.p
        if p.startswith("[:<:]]", self.i) or p.startswith("[:>:]]", self.i):
            kind = p[self.i + 2]
            self.i += 6
            self._needs_backtracking()
            self.uses_context = self.end_sensitive = True
            self.about.update(("REG_UNONPOSIX", "REG_ULOCALE"))
            return (r"\b(?=\w)" if kind == "<" else r"\b(?<=\w)"), False
        negate = False
        if self.i < self.n and p[self.i] == "^":
            negate = True
            self.i += 1
        parts = []
        first = True
        prev_char = None        # last single character, a possible range start
        while True:
            if self.i >= self.n:
                raise _bad("brackets [] not balanced")
            c = p[self.i]
            if c == "]" and not first:
                self.i += 1
                break
            first = False
            start_char = None
            if c == "[" and self.i + 1 < self.n and p[self.i + 1] in ":.=":
                kind = p[self.i + 1]
                end = p.find(kind + "]", self.i + 2)
                if end < 0:
                    raise _bad("brackets [] not balanced")
                name = p[self.i + 2:end]
                self.i = end + 2
                if kind == ":":
                    if name not in CLASS_NAMES:
                        raise _bad("invalid character class")
                    self.about.add("REG_ULOCALE")
                    parts.append(class_set(name, self.re2))
                    prev_char = None
                    continue
                start_char = _collating_element(name)
            elif c == "\\":
                self.i += 1
                if self.i >= self.n:
                    raise _bad("brackets [] not balanced")
                e = p[self.i]
                self.i += 1
                if e in "dsw":
                    self.about.update(("REG_UNONPOSIX", "REG_ULOCALE"))
                    parts.append(shorthand_body(e) if self.re2 else "\\" + e)
                    prev_char = None
                    continue
                if e in "DSW":
                    raise _bad("invalid escape \\ sequence")
                ch = self._char_escape(e)
                if ch is None:
                    if e.isalnum():
                        raise _bad("invalid escape \\ sequence")
                    ch = e
                start_char = ch
            else:
                start_char = c
                self.i += 1
            # a range?
            if self.i + 1 < self.n and p[self.i] == "-" and p[self.i + 1] != "]":
                self.i += 1
                e = p[self.i]
                if e == "[" and self.i + 1 < self.n and p[self.i + 1] in ".=":
                    kind = p[self.i + 1]
                    end = p.find(kind + "]", self.i + 2)
                    if end < 0:
                        raise _bad("brackets [] not balanced")
                    end_char = _collating_element(p[self.i + 2:end])
                    self.i = end + 2
                elif e == "\\":
                    self.i += 1
                    if self.i >= self.n:
                        raise _bad("brackets [] not balanced")
                    x = p[self.i]
                    self.i += 1
                    end_char = self._char_escape(x)
                    if end_char is None:
                        if x.isalnum():
                            raise _bad("invalid character range")
                        end_char = x
                else:
                    end_char = e
                    self.i += 1
                if ord(end_char) < ord(start_char):
                    raise _bad("invalid character range")
                parts.append(class_char(start_char) + "-" + class_char(end_char))
                prev_char = "RANGE_END"
                continue
            if start_char == "-" and prev_char == "RANGE_END" and \
                    self.i < self.n and p[self.i] != "]":
                raise _bad("invalid character range")
            parts.append(class_char(start_char))
            prev_char = start_char
        if negate and self.linestop:
            parts.append("\\n")
        if not parts:
            return ("(?s:.)" if negate else _NOTHING[self.re2]), True
        return "[" + ("^" if negate else "") + "".join(parts) + "]", True

    # -- the main loop ------------------------------------------------
    def _bound(self):
        """Parse {m}, {m,}, {m,n} at self.i (on '{'); None if not a bound:
        as Spencer's lexer, a '{' not followed by a digit is a plain character
        (noted REG_UBRACES, REG_UUNSPEC); after a digit it must be a bound."""
        p, k = self.p, self.i + 1
        ws = r"[ \t\n\r\f\v]*" if self.expanded else ""     # (?x): blanks skipped
        if self.expanded:
            while k < self.n and p[k] in " \t\n\r\f\v":
                k += 1
        if k >= self.n or not "0" <= p[k] <= "9":
            self.about.update(("REG_UBRACES", "REG_UUNSPEC"))
            return None
        m = re.compile(rf"\{{{ws}(\d+){ws}(,{ws}(\d*){ws})?\}}").match(p, self.i)
        if not m:
            end = re.compile(rf"\{{{ws}\d+{ws}(,{ws}\d*{ws})?").match(p, self.i).end()
            raise _bad("braces {} not balanced" if end >= self.n
                       else "invalid repetition count(s)")
        low = int(m.group(1))
        high = m.group(3)
        if (high is not None and high != "" and int(high) < low) or low > 255 or \
                (high and int(high) > 255):
            raise _bad("invalid repetition count(s)")
        self.i = m.end()
        self.about.add("REG_UBOUNDS")
        return m.group(0)

    def translate(self):
        out = []
        stack = []
        atom = False
        branch_empty = True
        p = self.p
        while self.i < self.n:
            c = p[self.i]
            if self.expanded and c in " \t\n\r\f\v":
                self.i += 1
                continue
            if self.expanded and c == "#":
                k = p.find("\n", self.i)
                self.i = self.n if k < 0 else k + 1
                continue
            self.i += 1
            if c == "\\":
                text, atom = self._escape()
                out.append(text)
                branch_empty = False
            elif c == "[":
                text, atom = self._bracket()
                out.append(text)
                branch_empty = False
            elif c == "(":
                if p.startswith("?:", self.i):
                    self.i += 2
                    stack.append("group")
                    out.append("(?:")
                    self.about.add("REG_UNONPOSIX")
                elif p.startswith("?=", self.i) or p.startswith("?!", self.i):
                    self._needs_backtracking()
                    self.uses_context = self.end_sensitive = True
                    out.append("(" + p[self.i:self.i + 2])
                    self.i += 2
                    stack.append("look")
                    self.about.update(("REG_ULOOKAHEAD", "REG_UNONPOSIX"))
                elif p.startswith("?", self.i):
                    raise _bad("quantifier operand invalid")
                else:
                    self.groups += 1
                    stack.append("capture")
                    out.append("(")
                atom = False
                branch_empty = True
            elif c == ")":
                if not stack:
                    raise _bad("parentheses () not balanced")
                kind = stack.pop()
                if kind == "capture":
                    self.closed += 1
                out.append(")")
                atom = kind != "look"
                branch_empty = False
            elif c == "|":
                self.alternation = True
                if branch_empty:
                    self.about.add("REG_UUNSPEC")
                out.append("|")
                atom = False
                branch_empty = True
            elif c in "*+?":
                out.append(self._quantifier(atom, c))
                atom = False
            elif c == "{":
                self.i -= 1
                bound = self._bound()
                if bound is None:
                    self.i += 1
                    out.append(r"\{")
                    atom = True
                    branch_empty = False
                    continue
                out.append(self._quantifier(atom, bound))
                atom = False
            elif c == ".":
                out.append(r"[^\n]" if self.linestop else "(?s:.)")
                atom = True
                branch_empty = False
            elif c == "^":
                if self.notbol:
                    out.append(r"(?<=\n)" if self.lineanchor else "(?!)")
                elif self.re2:      # RE2 sees the whole text: \A is its start only
                    out.append("(?m:^)" if self.lineanchor else r"\A")
                else:
                    out.append("(?m:^)" if self.lineanchor else r"(?<![\s\S])")
                atom = False
                branch_empty = False
            elif c == "$":
                self.end_sensitive = True
                out.append("(?m:$)" if self.lineanchor else (r"\z" if self.re2 else r"\Z"))
                atom = False
                branch_empty = False
            else:
                out.append(self._literal(c))
                atom = True
                branch_empty = False
        if stack:
            raise _bad("parentheses () not balanced")
        if branch_empty and "|" in out:
            self.about.add("REG_UUNSPEC")
        return "".join(out)

    def _quantifier(self, atom, text):
        """The Python form of quantifier `text` with its optional non-greedy "?"."""
        if not atom:
            raise _bad("quantifier operand invalid")
        greedy = True
        if self.i < self.n and self.p[self.i] == "?":
            self.i += 1
            greedy = False
        if not greedy:
            self.about.add("REG_UNONPOSIX")
        if self.first_quantifier is None:
            self.first_quantifier = greedy
            if not greedy:
                self.about.add("REG_USHORTEST")
        return text if greedy else text + "?"


def _collating_element(name):
    if len(name) == 1:
        return name
    names = {"NUL": "\0", "space": " ", "tab": "\t", "newline": "\n", "hyphen": "-",
             "hyphen-minus": "-", "period": ".", "full-stop": ".", "slash": "/",
             "backslash": "\\", "reverse-solidus": "\\", "underscore": "_",
             "low-line": "_", "left-square-bracket": "[", "right-square-bracket": "]",
             "circumflex": "^", "tilde": "~", "comma": ",", "colon": ":",
             "semicolon": ";", "zero": "0", "one": "1", "two": "2", "three": "3",
             "four": "4", "five": "5", "six": "6", "seven": "7", "eight": "8",
             "nine": "9", "carriage-return": "\r", "vertical-line": "|",
             "left-brace": "{", "right-brace": "}", "left-parenthesis": "(",
             "right-parenthesis": ")", "asterisk": "*", "plus-sign": "+",
             "question-mark": "?", "dollar-sign": "$", "number-sign": "#",
             "percent-sign": "%", "ampersand": "&", "apostrophe": "'",
             "quotation-mark": '"', "exclamation-mark": "!", "commercial-at": "@",
             "equals-sign": "=", "less-than-sign": "<", "greater-than-sign": ">",
             "grave-accent": "`", "alert": "\a", "backspace": "\b", "form-feed": "\f",
             "vertical-tab": "\v"}
    if name in names:
        return names[name]
    raise _bad("invalid collating element")


class Match:
    """A match with absolute spans: `spans[g]` is (start, end) or (-1, -1)."""

    __slots__ = ("spans", "text", "ngroups")

    def __init__(self, spans, text):
        self.ngroups = len(spans) - 1
        self.spans = spans
        self.text = text

    @classmethod
    def of(cls, m, offset, text):
        """The Match of a Python `re` match found in text[offset:]."""
        return cls([(a + offset, b + offset) if a >= 0 else (-1, -1)
                    for a, b in (m.span(g) for g in range(m.re.groups + 1))], text)

    def span(self, g=0):
        return self.spans[g]

    def start(self):
        return self.spans[0][0]

    def end(self):
        return self.spans[0][1]

    def group(self, g=0):
        a, b = self.spans[g]
        return self.text[a:b] if a >= 0 else ""


class CompiledRegex:
    """A translated Tcl regular expression: `rx` (Python pattern), `groups`,
    `about` (the -about flag names, in Tcl's order), and `re2`, the same
    pattern for the linear-time engine where it can take it (regex_engine).

    Tcl matches from a start offset on the *substring* there (as if the
    string began at the offset, with ^ not matching unless -lineanchor sees a
    newline).  Python's search(pos) gives the same result unless the pattern
    looks at the preceding text (\\A, \\m, \\y, lookahead...); such patterns
    are matched on the substring with a variant compiled for that case."""

    __slots__ = ("rx", "groups", "about", "notbol_rx", "prefer", "re2", "make_notbol", "risky")

    def __init__(self, rx, groups, about, notbol_rx, prefer=None, re2=None, make_notbol=None):
        self.rx = rx
        self.groups = groups
        self.about = about
        self.notbol_rx = notbol_rx
        self.prefer = prefer
        self.re2 = re2
        self.make_notbol = make_notbol      # compiles the not-at-beginning variant
        # a quantified group can make Python's re backtrack exponentially even where
        # RE2 found the match; without one its anchored match is polynomial: no timer
        self.risky = re.search(r"\)[*+?{]", rx.pattern) is not None

    def search_at(self, s, offset=0, notbol=None):
        """The first match at or after `offset`, as a Match, or None.  `notbol`:
        the text does not begin at its start (Tcl's -start past the end of "")."""
        if notbol and offset == 0:
            if self.notbol_rx is None:
                self.notbol_rx = self.make_notbol()
            with backtrack_limit():
                m = self.notbol_rx.search(s)
            return Match.of(m, 0, s) if m else None
        if self.re2 is not None and (offset == 0 or self.notbol_rx is None):
            try:
                spans = self.re2.spans(s, offset)
            except UnicodeEncodeError:      # a lone surrogate: only `re` takes it
                pass
            else:
                return self._refine(s, spans) if spans else None
        with backtrack_limit():
            if offset == 0 or self.notbol_rx is None:
                m = self.rx.search(s, offset)
                if m is not None and self.prefer is not None:
                    m = self._posix_extent(s, m)
                return Match.of(m, 0, s) if m else None
            sub = s[offset:]
            m = self.notbol_rx.search(sub)
            return Match.of(m, offset, s) if m else None

    def _ends(self, s, start, end):
        """The candidate ends of Tcl's extent, best first (see _posix_extent)."""
        if self.prefer == "longest":
            return range(min(len(s), end + _LONGEST_WINDOW), end, -1)
        return range(start, end)

    def _posix_extent(self, s, m):
        """Tcl's rule for the match's extent at its start: the longest match
        (an RE with alternatives) or the shortest (an RE whose first
        quantifier is non-greedy).  Only used for REs with no constraint on
        the following text, so fullmatch up to a chosen end is exact."""
        start, end = m.span()
        for e in self._ends(s, start, end):
            mm = self.rx.fullmatch(s, start, e)
            if mm is not None:
                return mm
        return m

    def _refine(self, s, spans, posix=True):
        """The Match for the match RE2 found: RE2 says where a match starts (and
        whether there is one at all, in linear time); Python's re, anchored there,
        gives the match it would have found itself, which the engines' handling
        of empty loop iterations can make differ (`(\\W*|\\w)+` on "\\tb").
        Should that take over GROUPS_LIMIT_S, RE2's own answer stands."""
        start = spans[0][0]
        m = self._python(lambda: self.rx.match(s, start))
        if m is not None:
            spans = Match.of(m, 0, s).spans
        if posix and self.prefer is not None:
            for e in self._ends(s, start, spans[0][1]):
                better = self.re2.spans(s, start, e, ANCHOR_BOTH)
                if better is not None:
                    # no constraint on what follows: fullmatch up to e is exact
                    m = self._python(lambda: self.rx.fullmatch(s, start, e))
                    spans = Match.of(m, 0, s).spans if m is not None else better
                    break
        return Match(spans, s)

    def _python(self, match):
        return _limited(match) if self.risky else match()

    def search(self, s, pos=0):
        """The first (leftmost-first) match at or after `pos`, or None."""
        if self.re2 is not None:
            try:
                spans = self.re2.spans(s, pos)
            except UnicodeEncodeError:
                pass
            else:
                return self._refine(s, spans, posix=False) if spans else None
        with backtrack_limit():
            m = self.rx.search(s, pos)
        return Match.of(m, 0, s) if m else None


def _limited(match):
    """match() under GROUPS_LIMIT_S; None if it ran out."""
    try:
        with time_limit(GROUPS_LIMIT_S):
            return match()
    except Expired:
        return None


# How far past Python's match a longer POSIX match is looked for.
_LONGEST_WINDOW = 64

_ABOUT_ORDER = ("REG_UBACKREF", "REG_ULOOKAHEAD", "REG_UBOUNDS", "REG_UBRACES",
                "REG_UBSALNUM", "REG_UPBOTCH", "REG_UBBS", "REG_UNONPOSIX", "REG_UUNSPEC",
                "REG_UUNPORT", "REG_ULOCALE", "REG_UEMPTYMATCH", "REG_UIMPOSSIBLE",
                "REG_USHORTEST")


def compile_regex(pattern, nocase=False, expanded=False, linestop=False, lineanchor=False):
    """Translate and compile a Tcl ARE (cached); raises TclError."""
    key = (pattern, nocase, expanded, linestop, lineanchor)
    hit = _cache.get(key)
    if hit is not None:
        return hit
    body = pattern
    literal = False
    if body.startswith("***="):
        body = body[4:]
        literal = True
    elif body.startswith("***:"):
        body = body[4:]
    if not literal and body.startswith("(?"):
        end = body.find(")")
        letters = body[2:end] if end > 0 else ""
        if end > 0 and letters and all(ch in "bceimnpqstwx" for ch in letters):
            body = body[end + 1:]
            for ch in letters:
                if ch == "b":
                    raise TclError("couldn't compile regular expression pattern: basic "
                                   "regular expressions ((?b)) are not supported by rqs")
                if ch == "c":
                    nocase = False
                elif ch == "i":
                    nocase = True
                elif ch in "nm":
                    linestop = lineanchor = True
                elif ch == "p":
                    linestop, lineanchor = True, False
                elif ch == "w":
                    linestop, lineanchor = False, True
                elif ch == "s":
                    linestop = lineanchor = False
                elif ch == "q":
                    literal = True
                elif ch == "x":
                    expanded = True
                elif ch == "t":
                    expanded = False
    notbol_source = None
    prefer = None
    if literal:
        source, groups, about = re.escape(body), 0, set()
    else:
        tr = _Translator(body, expanded, linestop, lineanchor)
        source = tr.translate()
        groups, about = tr.groups, tr.about
        if not tr.end_sensitive and not tr.uses_context:
            if tr.first_quantifier is False:
                prefer = "shortest"
            elif tr.alternation:
                prefer = "longest"
        if tr.uses_context:
            notbol_source = _Translator(body, expanded, linestop, lineanchor,
                                        notbol=True).translate()
    flags = re.IGNORECASE if nocase else 0
    try:
        rx = re.compile(source, flags)
        notbol_rx = re.compile(notbol_source, flags) if notbol_source else None
    except re.error as e:
        raise TclError(f"couldn't compile regular expression pattern: {e}") from None
    except (OverflowError, RecursionError):
        raise _bad("regular expression too big") from None
    if rx.search("") is not None:
        about.add("REG_UEMPTYMATCH")
    linear = None
    if not literal and notbol_source is None and regex_engine.available():
        try:
            re2_source = _Translator(body, expanded, linestop, lineanchor, re2=True).translate()
        except _NotRegular:
            pass
        else:
            linear = regex_engine.compile_re2(re2_source, nocase)
    elif literal:
        linear = regex_engine.compile_re2(source, nocase)
    def make_notbol():
        if literal:
            return rx
        return re.compile(_Translator(body, expanded, linestop, lineanchor,
                                      notbol=True).translate(), flags)

    compiled = CompiledRegex(rx, groups, [a for a in _ABOUT_ORDER if a in about], notbol_rx,
                             prefer, linear, make_notbol)
    if len(_cache) > 500:
        _cache.clear()
    _cache[key] = compiled
    return compiled
