"""Tcl's quoting of one list element (TclScanElement/TclConvertElement),
and the brace nesting of a text, which the parser also reads.  Split from
values.py; values re-exports quote_element and brace_levels."""

import re


_PLAIN = re.compile(r'[^ \t\n\v\f\r{}\[\]$\\";]*\Z')


def quote_element(s, first=False, canonical=False):
    """One list element as Tcl's TclScanElement/TclConvertElement quote it.
    (canonical: s is the string of a list or dict, whose braces nest where
    it has no backslash: every element in it is plain, braced or escaped.)"""
    if not s:
        return "{}"
    if _PLAIN.match(s):
        if s[0] == "#" and first:
            return "{" + s + "}"
        return s
    return _quote_complex(s, first, canonical)


_CLOSE_RUN = re.compile(r"\}+")
_BRACE_CALLERS = re.compile(r"[\[$; \f\n\r\t\v]")


def _braces_balanced(s):
    """Whether the braces of s (which has no backslash) nest: never more
    closed than opened, all closed at the end.  String searches per run
    of close braces, so that a script nested 1,000 deep in braces (as
    `list eval $script` builds it) is quoted in linear time."""
    depth = 0
    j = 0
    for _ in range(32):
        k = s.find("}", j)
        if k < 0:
            return depth + s.count("{", j) == 0
        depth += s.count("{", j, k)
        m = _CLOSE_RUN.match(s, k).end()
        depth -= m - k
        if depth < 0:
            return False
        j = m
    # many runs: the rest at once, as an array
    if j >= len(s):
        return depth == 0
    _, level = brace_levels(s[j:])
    if not level.size:
        return depth == 0
    return bool(level.min() >= -depth and level[-1] == -depth)


def brace_levels(text):
    """(positions of the braces in text (which has no backslashes), the
    nesting after each relative to text's start): numpy arrays, in a few
    passes at C speed."""
    import numpy as np
    try:
        a = np.frombuffer(text.encode("latin-1"), dtype=np.uint8)
    except UnicodeEncodeError:
        a = np.frombuffer(text.encode("utf-32-le", "surrogatepass"), dtype=np.uint32)
    opens = a == 123
    where = np.flatnonzero(opens | (a == 125))
    step = opens[where].view(np.int8) * 2 - 1
    return where, np.cumsum(step, dtype=np.int32)   # (a str is shorter than 2**31)


def _quote_complex(s, first, canonical=False):
    if "\\" not in s:
        prefer_escape = "]" in s or '"' in s
        prefer_brace = _BRACE_CALLERS.search(s) is not None
        balanced = canonical or _braces_balanced(s)
        return _quote_choice(s, first, not balanced, prefer_escape, prefer_brace,
                             prefer_escape or prefer_brace)
    require_escape = False
    prefer_escape = False
    prefer_brace = False
    forbid_none = False
    nesting = 0
    n = len(s)
    i = 0
    while i < n:
        c = s[i]
        if c == "{":
            nesting += 1
        elif c == "}":
            nesting -= 1
            if nesting < 0:
                require_escape = True
        elif c == "]" or c == '"':
            forbid_none = True
            prefer_escape = True
        elif c in "[$; \f\n\r\t\v":
            forbid_none = True
            prefer_brace = True
        elif c == "\\":
            if i == n - 1:
                require_escape = True
            elif s[i + 1] == "\n":
                require_escape = True
                i += 1
            else:
                if s[i + 1] in "{}\\":
                    i += 1
                forbid_none = True
                prefer_brace = True
        i += 1
    if nesting != 0:
        require_escape = True
    return _quote_choice(s, first, require_escape, prefer_escape, prefer_brace, forbid_none)


def _quote_choice(s, first, require_escape, prefer_escape, prefer_brace, forbid_none):
    """How TclConvertElement quotes s, from what TclScanElement found."""
    if require_escape:
        return _escape_element(s, first)
    if s[0] == "{" or s[0] == '"' or (s[0] == "#" and first):
        return "{" + s + "}"
    if forbid_none and prefer_escape and not prefer_brace:
        # only ] or " call for quoting: escape those, keep the balanced braces
        return _escape_element(s, first, braces=False)
    if forbid_none or (s[0] == "#" and first):
        return "{" + s + "}"
    return s


_ESC_MAP = {"\f": "\\f", "\n": "\\n", "\r": "\\r", "\t": "\\t", "\v": "\\v"}


def _escape_element(s, first, braces=True):
    out = []
    start = 0
    if s[0] == "#" and first:
        out.append("\\#")
        start = 1
    special = "][$; \\\"{}" if braces else "][$; \\\""
    for c in s[start:]:
        if c in special:
            out.append("\\" + c)
        elif c in _ESC_MAP:
            out.append(_ESC_MAP[c])
        else:
            out.append(c)
    return "".join(out)
