"""The two matching engines behind Tcl regular expressions (regex.py).

RE2 (the optional `google-re2` package) matches in time linear in the text
for every pattern it can take: those without back-references, lookahead or
the word constraints `\\m \\M \\y \\Y`. It is run in its leftmost-first mode,
whose overall match is Python's for the same pattern; Tcl's leftmost-longest
rule for the extent is applied on top (regex.CompiledRegex._posix_extent)
with anchored RE2 calls, and the submatches are then taken from Python's re
anchored at that very extent (under GROUPS_LIMIT_S), so switching engines
changes no result.

The rest go to Python's backtracking `re`, which can take exponential time.
Its matching loop checks for signals, so Ctrl-C interrupts it, and in the
main thread a timer ends a match after BACKTRACK_LIMIT_S seconds with a Tcl
error instead of letting one `regexp` hang the shell.
"""

import _signal      # (signal's own functions, without the module's enum conversions per call)
import contextlib
import threading

try:
    import re2 as _re2_module
    from re2 import _re2
except ImportError:         # the engine is optional: all patterns then use `re`
    _re2_module = _re2 = None

from rqs.tcl.errors import TclError

BACKTRACK_LIMIT_S = 10.0
# RE2 finds where a match is; Python's re, anchored there, picks the submatches
# (the two engines differ on empty iterations of a loop: `(.?b?)+$`). If that
# takes longer than this, RE2's own submatches stand.
GROUPS_LIMIT_S = 0.5

UNANCHORED = ANCHOR_BOTH = None
if _re2 is not None:
    UNANCHORED = _re2_module._Anchor.UNANCHORED
    ANCHOR_BOTH = _re2_module._Anchor.ANCHOR_BOTH


def available():
    return _re2 is not None


class Re2Pattern:
    """A compiled RE2 program matched on str with char offsets."""

    __slots__ = ("prog", "groups")

    def __init__(self, prog, groups):
        self.prog = prog
        self.groups = groups

    def spans(self, text, pos=0, endpos=None, anchor=None):
        """The (start, end) char spans of groups 0..n of the first match, or None.
        Raises UnicodeEncodeError for a text RE2 cannot take (lone surrogates)."""
        encoded = _encoded(text)
        end = len(text) if endpos is None else endpos
        spans = self.prog.Match(UNANCHORED if anchor is None else anchor, encoded.data,
                                encoded.byte(pos), encoded.byte(end))
        if spans[0][0] < 0:
            return None
        return [encoded.chars(s) for s in spans]


def compile_re2(source, nocase):
    """An Re2Pattern for `source` (Python syntax shared with RE2), or None if
    RE2 is missing or rejects the pattern (too big, unsupported)."""
    if _re2 is None:
        return None
    options = _re2_module.Options()
    options.log_errors = False
    options.case_sensitive = not nocase
    options.max_mem = 64 << 20
    try:
        prog = _re2.RE2(source.encode("utf-8", "surrogatepass"), options)
    except Exception:
        return None
    if not prog.ok():
        return None
    return Re2Pattern(prog, prog.NumberOfCapturingGroups())


class _Encoded:
    """A text's UTF-8 bytes and the map between char and byte offsets."""

    __slots__ = ("text", "data", "starts")

    def __init__(self, text):
        self.text = text
        self.data = text.encode("utf-8")
        # None: ASCII, offsets agree; else the byte offset of each char (and the end)
        self.starts = None if len(self.data) == len(text) else _starts(text)

    def byte(self, char):
        return char if self.starts is None else int(self.starts[char])

    def chars(self, span):
        a, b = span
        if a < 0:
            return (-1, -1)
        if self.starts is None:
            return (a, b)
        import numpy as np
        return (int(np.searchsorted(self.starts, a)), int(np.searchsorted(self.starts, b)))


def _starts(text):
    import numpy as np
    codes = np.frombuffer(text.encode("utf-32-le", "surrogatepass"), dtype=np.uint32)
    width = 1 + (codes >= 0x80) + (codes >= 0x800) + (codes >= 0x10000)
    starts = np.zeros(len(codes) + 1, dtype=np.int64)
    np.cumsum(width, out=starts[1:])
    return starts


# A `regexp -all` loop matches one long text many times: encode it once.
_last = threading.local()


def _encoded(text):
    hit = getattr(_last, "value", None)
    if hit is None or hit.text is not text:
        hit = _last.value = _Encoded(text)
    return hit


# ---------------------------------------------------------------- backtracking

class Expired(Exception):
    """A time_limit ran out."""


@contextlib.contextmanager
def time_limit(seconds):
    """Raise Expired in the block after `seconds`, where a timer can be set (the
    main thread, SIGALRM not in use by anyone else); elsewhere only Ctrl-C stops it."""
    if threading.current_thread() is not threading.main_thread() or \
            _signal.getsignal(_signal.SIGALRM) not in (_signal.SIG_DFL, None) or \
            _signal.getitimer(_signal.ITIMER_REAL)[0] > 0:
        yield
        return

    def expire(signum, frame):
        raise Expired()

    _signal.signal(_signal.SIGALRM, expire)
    try:
        _signal.setitimer(_signal.ITIMER_REAL, seconds)
        yield
    finally:
        _signal.setitimer(_signal.ITIMER_REAL, 0)
        _signal.signal(_signal.SIGALRM, _signal.SIG_DFL)


@contextlib.contextmanager
def backtrack_limit():
    """A Python `re` match that takes more than BACKTRACK_LIMIT_S is a Tcl error."""
    try:
        with time_limit(BACKTRACK_LIMIT_S):
            yield
    except Expired:
        raise TclError(f"couldn't execute regular expression: the match backtracked for more "
                       f"than {BACKTRACK_LIMIT_S:g} s (back-references or lookahead make "
                       f"it exponential)", "REGEXP TOOCOMPLEX") from None
