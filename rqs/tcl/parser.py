"""The Tcl parser: the twelve rules of Tcl syntax (Tcl(n) manual page).

A script is parsed once into a list of `Command` nodes; the compiler
(rqs.tcl.compile) turns those into closures.  Each command holds its words,
its source text (for ::errorInfo) and the line it starts on.  A word is a
list of parts: a literal string, a `VarRef` ($name, ${name}, $name(index))
or a `CmdSub` ([script]).

The parser is a small state machine in the manner of Picol: `parse_script`
walks commands, `_parse_word` walks one word, `_parse_parts` collects the
substitutions of a bare or quoted word.  A syntax error stops parsing; the
commands before it are kept (Tcl runs them before reporting the error) and
the error is returned as `Script.error`.
"""

import bisect
import re

from rqs.tcl.errors import TclError
from rqs.tcl.values import backslash_seq
from rqs.tcl.values_quote import brace_levels

_SPACE = " \t\v\f\r"        # word separators (newline ends a command)
# runs of characters with no special meaning inside a quoted / bare word
_BRACE_RUN = re.compile(r'[^{}\\]+')
_CLOSE_RUN = re.compile(r'\}+')
_QUOTED_RUN = re.compile(r'[^$\[\\"]+')
_BARE_RUN = re.compile(r'[^$\[\\ \t\v\f\r\n;]+')
_BARE_RUN_NESTED = re.compile(r'[^$\[\\ \t\v\f\r\n;\]]+')
_WS = " \t\v\f\r\n"


class ParseError(TclError):
    """A syntax error; `incomplete` is true when more input could fix it."""

    def __init__(self, message, pos, incomplete=False, term=None):
        super().__init__(message)       # errorCode NONE, as Tcl (its parser sets none)
        self.pos = pos
        self.incomplete = incomplete
        self._term = term

    @property
    def term(self):
        """Where Tcl points at the error (the unbalanced character): `pos`
        unless the error says otherwise."""
        return self.pos if self._term is None else self._term

    @term.setter
    def term(self, value):
        self._term = value


class VarRef:
    """$name or $name(index): `index` is None or a list of parts."""

    __slots__ = ("name", "index")

    def __init__(self, name, index=None):
        self.name = name
        self.index = index

    def __repr__(self):
        return f"VarRef({self.name!r}, {self.index!r})"


class CmdSub:
    """[script]: the script's source text and its offset in the parsed source.

    `commands` are its commands as the parser found them (positions and
    lines those of the enclosing source), or None where the text was not
    parsed (expressions): the compiler parses `script` then.  Keeping them
    is what makes deep brackets parse in linear time."""

    __slots__ = ("script", "pos", "commands")

    def __init__(self, script, pos, commands=None):
        self.script = script
        self.pos = pos
        self.commands = commands

    def __repr__(self):
        return f"CmdSub({self.script!r})"


class Word:
    """One word: `parts` (list of str | VarRef | CmdSub); `expand` for {*}.

    `literal` is the word's value when it has no substitutions, else None.
    `braced` tells a {braced} word (compilers treat those as code).
    """

    __slots__ = ("parts", "expand", "literal", "braced", "pos")

    def __init__(self, parts, expand=False, braced=False, pos=0):
        self.parts = parts
        self.pos = pos
        self.expand = expand
        self.braced = braced
        if not parts:
            self.literal = ""
        elif len(parts) == 1 and type(parts[0]) is str:
            self.literal = parts[0]
        else:
            self.literal = None


class Command:
    __slots__ = ("words", "text", "line", "pos")

    def __init__(self, words, text, line, pos=0):
        self.words = words
        self.text = text
        self.line = line
        self.pos = pos


class Script:
    """A parsed script: `commands`, and `error` (a ParseError) or None."""

    __slots__ = ("commands", "error", "error_text", "error_line")

    def __init__(self, commands, error=None, error_text="", error_line=1):
        self.commands = commands
        self.error = error
        self.error_text = error_text
        self.error_line = error_line


def _is_name_char(c):
    # Tcl_ParseVarName truncates the character to a byte before isalnum()
    o = ord(c) & 0xFF
    return (48 <= o <= 57) or (65 <= o <= 90) or (97 <= o <= 122) or o == 95


# Tcl refuses command substitutions nested deeper than 5/4 of its nesting
# limit of 1000 ("too many nested compilations"), counted with the scripts
# around them and the evaluation levels (rqs.tcl.compile.Compiler._nest);
# the parser, which recurses once per level, stops a little beyond
MAX_BRACKETS = 1260


def _close_brace(s, j, depth):
    """(index of the brace closing `depth` open ones from s[j], j, depth), in
    blocks of growing size, so in time linear in the distance (each block a
    few array operations); (-1, j, depth) from the first block holding a
    backslash, or at the end."""
    import numpy as np
    n = len(s)
    size = 4096
    while j < n:
        end = min(n, j + size)
        block = s[j:end]
        if "\\" in block:
            break
        where, level = brace_levels(block)
        hits = np.flatnonzero(level == -depth)
        if hits.size:
            return j + int(where[hits[0]]), j, depth
        if level.size:
            depth += int(level[-1])
        j = end
        size *= 4
    return -1, j, depth


def _comment_hint(s, i):
    """Tcl's hint for a brace left open from s[i]: a '#' after blank space
    on a line where a '{' opened suggests a comment holding a brace."""
    open_brace = False
    for k in range(i, len(s)):
        c = s[k]
        if c == "{":
            open_brace = True
        elif c == "\n":
            open_brace = False
        elif c == "#" and open_brace and k > 0 and s[k - 1] in " \t\n\v\f\r":
            return ": possible unbalanced brace in comment"
    return ""


class _Parser:
    def __init__(self, src, direct=False):
        self.s = src
        self.n = len(src)
        self.depth = 0          # command substitutions open at this point
        self.direct = direct    # evaluated directly: deep brackets are nested evaluations

    # -- scripts ---------------------------------------------------------
    def script(self, i, nested):
        """Parse commands from i; nested scripts end at ']'.  Returns
        (commands, index of the terminator)."""
        s, n = self.s, self.n
        cmds = []
        while True:
            i = self._skip_to_command(i)
            if i >= n:
                if nested:
                    raise ParseError("missing close-bracket", i, True)
                return cmds, i
            if nested and s[i] == "]":
                return cmds, i
            start = i
            line = self.line_at(start)     # before the words: positions only grow
            words, i = self._command_words(i, nested)
            cmds.append(Command(words, s[start:i], line, start))

    def _skip_to_command(self, i):
        """Index after the blanks, separators and comments before a command."""
        s, n = self.s, self.n
        while i < n:
            c = s[i]
            if c in _WS or c == ";":
                i += 1
            elif c == "\\" and i + 1 < n and s[i + 1] == "\n":
                i += 2
            elif c == "#":
                i = self._skip_comment(i)
            else:
                break
        return i

    def _command_words(self, i, nested):
        """The words of the command at s[i] and the index of its terminator."""
        s, n = self.s, self.n
        words = []
        while True:
            w, i = self._word(i, nested)
            words.append(w)
            # blanks between words
            while i < n:
                c = s[i]
                if c in _SPACE:
                    i += 1
                elif c == "\\" and i + 1 < n and s[i + 1] == "\n":
                    i += 2
                else:
                    break
            if i >= n or s[i] == "\n" or s[i] == ";" or (nested and s[i] == "]"):
                return words, i

    def _skip_comment(self, i):
        s, n = self.s, self.n
        while i < n:
            c = s[i]
            if c == "\\":
                i += 2
                continue
            if c == "\n":
                return i + 1
            i += 1
        return n

    # -- words -----------------------------------------------------------
    def _word(self, i, nested):
        s, n = self.s, self.n
        expand = False
        if s.startswith("{*}", i) and i + 3 < n and s[i + 3] not in _WS and s[i + 3] != ";" \
                and not (nested and s[i + 3] == "]"):
            expand = True
            i += 3
        c = s[i]
        if c == "{":
            text, j = self._braced(i)
            self._check_end(j, nested, "extra characters after close-brace")
            return Word([text] if text else [], expand, True, i + 1), j
        if c == '"':
            try:
                parts, j = self._parts(i + 1, nested, quoted=True)
            except ParseError as e:
                if e.message == 'missing "' and e.pos >= self.n:
                    e.pos = i
                raise
            self._check_end(j, nested, "extra characters after close-quote")
            return Word(parts, expand, False, i + 1), j
        parts, j = self._parts(i, nested, quoted=False)
        return Word(parts, expand, False, i), j

    def _check_end(self, i, nested, msg):
        s, n = self.s, self.n
        if i < n:
            c = s[i]
            if c in _WS or c == ";" or (nested and c == "]"):
                return
            if c == "\\" and i + 1 < n and s[i + 1] == "\n":
                return
            raise ParseError(msg, i)

    def _braced(self, i):
        """A {braced} word starting at s[i] == '{'.  Returns (text, index after)."""
        s = self.s
        depth = 1
        j = i + 1
        # fast paths: a few string searches per run of close braces (a script
        # nested 1,000 deep in braces, as `eval` builds them, is read in
        # linear time), then whole blocks at once; the loop below from the
        # first backslash on
        for _ in range(32):
            k = s.find("}", j)
            if k < 0:
                return self._braced_slow(i, j, depth)
            if s.find("\\", j, k) >= 0:
                return self._braced_slow(i, j, depth)
            depth += s.count("{", j, k)
            m = _CLOSE_RUN.match(s, k).end()
            if m - k >= depth:
                return s[i + 1:k + depth - 1], k + depth
            depth -= m - k
            j = m
        k, j, depth = _close_brace(s, j, depth)
        if k >= 0:
            return s[i + 1:k], k + 1
        return self._braced_slow(i, j, depth)

    def _braced_slow(self, i, j, depth):
        """_braced from j, with `depth` braces open."""
        s, n = self.s, self.n
        out = None
        seg = i + 1
        while j < n:
            c = s[j]
            if c == "\\":
                if j + 1 < n and s[j + 1] == "\n":
                    # backslash-newline is replaced even inside braces
                    if out is None:
                        out = []
                    out.append(s[seg:j])
                    rep, j = backslash_seq(s, j)
                    out.append(rep)
                    seg = j
                    continue
                j += 2
                continue
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    if out is None:
                        return s[i + 1:j], j + 1
                    out.append(s[seg:j])
                    return "".join(out), j + 1
            else:
                j = _BRACE_RUN.match(s, j).end()
                continue
            j += 1
        raise ParseError("missing close-brace" + _comment_hint(s, i), i, True)

    def _parts(self, i, nested, quoted):
        """Parts of a bare word (ends at blank/terminator) or a quoted word
        (ends at the closing quote; returns the index after it)."""
        s, n = self.s, self.n
        parts = []
        buf = []
        while True:
            if i >= n:
                if quoted:
                    raise ParseError('missing "', i, True)
                break
            c = s[i]
            if c == "$" or c == "[":
                i = self._substitution(i, parts, buf)
            elif c == "\\":
                if not quoted and i + 1 < n and s[i + 1] == "\n":
                    break
                rep, i = backslash_seq(s, i)
                buf.append(rep)
            elif quoted:
                if c == '"':
                    i += 1
                    break
                # copy the run of ordinary characters at once
                m = _QUOTED_RUN.match(s, i)
                buf.append(m.group())
                i = m.end()
            else:
                if c in _WS or c == ";" or (nested and c == "]"):
                    break
                m = (_BARE_RUN_NESTED if nested else _BARE_RUN).match(s, i)
                buf.append(m.group())
                i = m.end()
        if buf:
            parts.append("".join(buf))
        return parts, i

    def _substitution(self, i, parts, buf):
        """Add the $var or [command] at s[i] to `parts` (the text gathered in
        `buf` first, or a lone "$" to `buf`); the index after it."""
        s = self.s
        if s[i] == "$":
            part, j = self._var(i)
            if part is None:
                buf.append("$")
                return j
        else:
            cmds, j = self._bracket_commands(i)
            part = CmdSub(s[i + 1:j], i + 1, cmds)
            j += 1
        if buf:
            parts.append("".join(buf))
            buf.clear()
        parts.append(part)
        return j

    def _bracket(self, i):
        """Index of the ']' closing the command substitution at s[i] == '['."""
        return self._bracket_commands(i)[1]

    def _bracket_commands(self, i):
        """The commands of the command substitution at s[i] == '[' and the
        index of its closing ']'."""
        self.depth += 1
        try:
            if self.depth > MAX_BRACKETS:
                what = "evaluations" if self.direct else "compilations"
                e = ParseError(f"too many nested {what} (infinite loop?)", i)
                e.errorcode = "TCL LIMIT STACK"
                raise e
            cmds, j = self.script(i + 1, True)
        except ParseError as e:
            if e.message == "missing close-bracket" and e.pos >= self.n:
                e.pos = i
            raise
        finally:
            self.depth -= 1
        return cmds, j

    def _var(self, i):
        """$... at s[i].  Returns (VarRef, index after) or (None, i+1) for a lone $."""
        s, n = self.s, self.n
        j = i + 1
        if j < n and s[j] == "{":
            k = s.find("}", j + 1)
            if k < 0:
                raise ParseError("missing close-brace for variable name", i, True, j)
            return VarRef(s[j + 1:k]), k + 1
        k = j
        while k < n:
            c = s[k]
            if _is_name_char(c):
                k += 1
            elif c == ":" and k + 1 < n and s[k + 1] == ":":
                k += 2
                while k < n and s[k] == ":":
                    k += 1
            else:
                break
        name = s[j:k]
        if k < n and s[k] == "(":
            try:
                index, k2 = self._index(k + 1)
            except ParseError as e:
                if e.message == "missing )" and e.pos >= n:
                    e.term = k
                raise
            return VarRef(name, index), k2
        if not name:
            return None, i + 1
        return VarRef(name), k

    def _index(self, i):
        """Parts of an array index up to the closing paren."""
        s, n = self.s, self.n
        parts = []
        buf = []
        while True:
            if i >= n:
                raise ParseError("missing )", i, True)
            c = s[i]
            if c == ")":
                i += 1
                break
            if c == "$" or c == "[":
                i = self._substitution(i, parts, buf)
            elif c == "\\":
                rep, i = backslash_seq(s, i)
                buf.append(rep)
            else:
                buf.append(c)
                i += 1
        if buf:
            parts.append("".join(buf))
        return parts, i


def parse_script(src, direct=False):
    """Parse a whole script.  Never raises: a syntax error is kept in
    Script.error with the commands before it.  (direct: to be evaluated
    directly, as a file's top level.)"""
    p = _Parser(src, direct)
    cmds = []
    i = 0
    s, n = src, len(src)
    # parse command by command so that an error keeps the good prefix
    while True:
        try:
            got, j = p.script_one(i)
        except ParseError as e:
            # the text Tcl shows: from the failing command's start
            start = i
            while start < n and (s[start] in _WS or s[start] == ";"):
                start += 1
            # (up to the character Tcl points at, its parse term, and one
            # byte past it: half a character, which is dropped)
            t = e.term
            end = min(t + 1, n)
            if end > t and (s[t] >= "\x80" or s[t] == "\0"):
                end = t
            text = s[start:end]
            return Script(cmds, e, text, s.count("\n", 0, start) + 1)
        if got is None:
            return Script(cmds)
        cmds.append(got)
        i = j


def _script_one(self, i):
    """Parse one command from i: (Command | None at end, index after it)."""
    i = self._skip_to_command(i)
    if i >= self.n:
        return None, i
    line = self.line_at(i)      # before the words, whose brackets count lines too
    words, j = self._command_words(i, False)
    return Command(words, self.s[i:j], line, i), j


def _line_at(self, pos):
    """1-based line of pos, counted incrementally (positions only grow)."""
    lp = getattr(self, "_lp", 0)
    if pos < lp:
        self._lp, self._ln = 0, 1
        lp = 0
    self._ln = getattr(self, "_ln", 1) + self.s.count("\n", lp, pos)
    self._lp = pos
    return self._ln


_Parser.line_at = _line_at


_Parser.script_one = _script_one


def is_complete(src):
    """Tcl's `info complete`: false when a brace, quote or bracket is open,
    or when the script ends in a backslash-newline (the command continues)."""
    if not _complete_words(src):
        return False
    return not _ends_in_continuation(src)


def _ends_in_continuation(src):
    """True for a script whose last two characters are an unescaped backslash
    and a newline, as tclsh's parser marks them incomplete."""
    if not src.endswith("\\\n"):
        return False
    run = len(src) - 1 - len(src[:-1].rstrip("\\"))
    return run % 2 == 1


def _complete_words(src):
    p = _Parser(src)
    i = 0
    while True:
        try:
            got, i = p.script_one(i)
        except ParseError as e:
            if e.incomplete:
                return False
            # skip past the bad command and keep looking
            nl = src.find("\n", e.pos)
            if nl < 0:
                return True
            i = nl + 1
            continue
        if got is None:
            return True


def newlines(src):
    """The offsets of the newlines in src (line numbers by bisection)."""
    out = []
    i = src.find("\n")
    while i >= 0:
        out.append(i)
        i = src.find("\n", i + 1)
    return out


def if_clauses(words):
    """[(condition word or None for else, body word)] of a parsed `if`
    command's words (optional then, elseif, else as Tcl reads them), or None
    when they are not such an if (the compiled fast paths' common reading)."""
    n = len(words)
    i = 1
    clauses = []
    while True:
        if i >= n:
            return None
        c = words[i]
        i += 1
        if i < n and words[i].literal == "then":
            i += 1
        if i >= n:
            return None
        clauses.append((c, words[i]))
        i += 1
        if i >= n:
            return clauses
        kw = words[i].literal
        if kw == "elseif":
            i += 1
            continue
        if kw == "else":
            i += 1
        if i != n - 1:
            return None
        clauses.append((None, words[i]))
        return clauses


class Context:
    """Where the words being compiled come from, passed to every compile
    step: the newline offsets `nl` of their source text, the line `base`
    that text starts after in its evaluation unit, and `in_proc` (True in a
    proc body, compile.DIRECT at a file's top level, else False)."""

    __slots__ = ("nl", "base", "in_proc")

    def __init__(self, src, base, in_proc):
        self.nl = newlines(src)
        self.base = base
        self.in_proc = in_proc

    def line_of(self, pos):
        """The unit line of offset `pos` in the source text."""
        return self.base + bisect.bisect_left(self.nl, pos) + 1
