"""Tcl's character classes for rqs.tcl.regex: the POSIX classes ([:alpha:]
and the others, with Tcl 8.6's Unicode meaning over the BMP) and Python's
Unicode \\d \\s \\w spelled out for RE2, whose own are ASCII.  Split from
regex.py."""

import re
import unicodedata

CLASS_NAMES = ("alnum", "alpha", "blank", "cntrl", "digit", "graph", "lower", "print",
               "punct", "space", "upper", "xdigit")
_class_sets = {}


def _class_predicate(name):
    cat = unicodedata.category
    return {
        "alnum": lambda c: cat(c)[0] == "L" or cat(c) == "Nd",
        "alpha": lambda c: cat(c)[0] == "L",
        "blank": lambda c: c in " \t",
        "cntrl": lambda c: cat(c) in ("Cc", "Cf"),
        "digit": lambda c: cat(c) == "Nd",
        "graph": lambda c: cat(c)[0] in "LMNPS",
        "lower": lambda c: cat(c) == "Ll",
        "print": lambda c: cat(c)[0] in "LMNPS" or cat(c) == "Zs",
        "punct": lambda c: cat(c)[0] == "P",
        "space": lambda c: c.isspace(),
        "upper": lambda c: cat(c) == "Lu",
        "xdigit": lambda c: c in "0123456789abcdefABCDEF",
    }[name]


def class_set(name, re2=False):
    """The body of a Python character class for a POSIX class (BMP, as Tcl 8.6);
    `re2`: spelled for RE2, whose \\d and \\s are ASCII only."""
    if re2 and name in ("digit", "space"):
        return shorthand_body(name[0])
    body = _class_sets.get(name)
    if body is not None:
        return body
    if name == "digit":
        body = r"\d"
    elif name == "space":
        body = r"\s"
    elif name == "xdigit":
        body = "0-9a-fA-F"
    elif name == "blank":
        body = r" \t"
    else:
        pred = _class_predicate(name)
        parts = []
        start = None
        prev = None
        for code in range(0x10000):
            if 0xD800 <= code <= 0xDFFF:
                ok = False
            else:
                ok = pred(chr(code))
            if ok and start is None:
                start = code
            if not ok and start is not None:
                parts.append((start, prev))
                start = None
            prev = code
        if start is not None:
            parts.append((start, 0xFFFF))
        body = "".join(class_char(chr(a)) if a == b else
                       class_char(chr(a)) + "-" + class_char(chr(b)) for a, b in parts)
    _class_sets[name] = body
    return body


_shorthands = {}


def shorthand_body(letter):
    """Python's Unicode meaning of \\d, \\s or \\w as an explicit class body for RE2
    (whose shorthands are ASCII), so both engines match the same characters."""
    body = _shorthands.get(letter)
    if body is None:
        import numpy as np
        codes = np.arange(0x110000, dtype="<u4")
        every = np.concatenate((codes[:0xD800], codes[0xE000:])).tobytes().decode("utf-32-le")
        parts = []
        for run in re.finditer("\\" + letter + "+", every):   # Python's own answer
            a, b = run.span()
            for lo, hi in ((a, min(b, 0xD800)), (max(a, 0xD800), b)):   # around surrogates
                if lo < hi:
                    lo, hi = ord(every[lo]), ord(every[hi - 1])
                    parts.append("\\x{%x}" % lo if lo == hi else "\\x{%x}-\\x{%x}" % (lo, hi))
        body = _shorthands[letter] = "".join(parts)
    return body


def class_char(c):
    """A character escaped for use inside a Python character class."""
    if c in "\\]^-[":
        return "\\" + c
    if c == "\n":
        return "\\n"
    if ord(c) < 32 or ord(c) == 127:
        return "\\x%02x" % ord(c)
    return c
