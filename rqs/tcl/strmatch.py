"""Tcl's glob matching (Tcl_StringCaseMatch, tclUtil.c).

`string_match(pattern, s, nocase)` is what `string match`, `lsearch -glob`,
`glob`, `switch -glob`, `array names` and `info commands` use: `*`, `?`,
`[chars]` with ranges in either order (no negation), and `\\x` quoting.
"""

import re


_glob_cache = {}


def _glob_to_regex(pattern):
    """Translate a Tcl glob pattern to a Python regular expression source."""
    out = []
    i = 0
    n = len(pattern)
    while i < n:
        c = pattern[i]
        if c == "*":
            while i < n and pattern[i] == "*":
                i += 1
            out.append(".*")
            continue
        if c == "?":
            out.append(".")
        elif c == "[":
            # Tcl: the set ends at "]" or at the end of the pattern; a
            # character that reaches the end of the set fails the match.
            i += 1
            parts = []
            while i < n and pattern[i] != "]":
                start = pattern[i]
                i += 1
                if i < n and pattern[i] == "-":
                    i += 1
                    if i >= n:
                        return "(?!)"
                    lo, hi = sorted((start, pattern[i]))
                    i += 1
                    parts.append(re.escape(lo) + "-" + re.escape(hi))
                else:
                    parts.append(re.escape(start))
            if not parts:
                return "(?!)"
            out.append("[" + "".join(parts) + "]")
        elif c == "\\":
            i += 1
            if i >= n:
                return "(?!)"
            out.append(re.escape(pattern[i]))
        else:
            out.append(re.escape(c))
        i += 1
    return "".join(out)


def string_match(pattern, s, nocase=False):
    """Tcl's glob match of the whole string `s` against `pattern`."""
    if pattern == "*":
        return True
    key = (pattern, nocase)
    if nocase:
        s = s.lower()       # Tcl folds both sides, range ends too: [A-z] is [a-z]
    rx = _glob_cache.get(key)
    if rx is None:
        if not any(c in pattern for c in "*?[\\") and not nocase:
            return pattern == s
        rx = re.compile(_glob_to_regex(pattern.lower() if nocase else pattern), re.S)
        if len(_glob_cache) > 1000:
            _glob_cache.clear()
        _glob_cache[key] = rx
    return rx.fullmatch(s) is not None
