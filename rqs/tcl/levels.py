"""The level word of uplevel and upvar (cf. tclProc.c, TclObjGetFrame).

A word is a level when it is an integer >= 0 (relative) or `#` and an
integer >= 0 (absolute), integers read as Tcl's int (32 bits: values up to
0xffffffff in size wrap).  Any other word starting with a digit or `#` is a
bad level; anything else is not a level at all (the command's first
argument), and the level is then 1.
"""

from rqs.tcl.errors import TclError
from rqs.tcl.values import join_list, parse_int, to_str


def _int32(s):
    n = parse_int(s)
    if n is None or not -0xFFFFFFFF <= n <= 0xFFFFFFFF:
        return None
    return ((n + 0x80000000) & 0xFFFFFFFF) - 0x80000000


def get_frame(interp, word):
    """(frame, True) when `word` is a level, (the caller's frame, False)
    when it is not one; tclsh's `bad level` error otherwise."""
    s = to_str(word)
    cur = interp.frame
    n = _int32(s)
    if n is not None and n >= 0:
        target = cur.level - n
    elif s.startswith("#"):
        target = _int32(s[1:])
        if target is None or target < 0:
            raise _bad(s)
    elif s[:1].isdigit():
        raise _bad(s)
    else:
        if cur.level < 1:
            raise _bad("1")
        return _walk(cur, cur.level - 1), False
    if target < 0 or target > cur.level:
        raise _bad(s)
    return _walk(cur, target), True


def _walk(f, level):
    while f.level > level:
        f = f.up
    return f


def _bad(s):
    return TclError(f'bad level "{s}"', join_list(["TCL", "LOOKUP", "LEVEL", s]))
