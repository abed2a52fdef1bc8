"""Tcl values: strings with cached internal forms (design note "Tcl values").

Every Tcl value is a string.  Inside the interpreter a value is one of these
Python objects, each standing for its string form:

    str        the string itself
    int        a Tcl integer (arbitrary precision); string form str(i)
    float      a Tcl double; string form format_double(x)
    TclList    a list: .items is a Python list of values; string form cached
    TclDict    a dict: .d is an ordered Python dict str -> value; string cached

(bool is never stored; a Python bool given to `to_str` gives "1"/"0".)

Conversions never change the value they read.  `to_list(v)` and `to_dict(v)`
return the *internal* list/dict of a TclList/TclDict (or a fresh or cached
parse of a string): callers must treat it as read-only and build a new list
(`make_list(items)`) to return a changed value.

In-place update (O(1) amortized `lappend`, `dict incr`, `lset`): a command that
changes the value held by a variable asks the interpreter for it with
`interp.update_list(name)` / `interp.update_dict(name)`.  These return the
TclList/TclDict stored in the variable, converted and copied first if any other
reference to it exists (CPython reference count), so it may be mutated.  After
mutating `.items` / `.d`, call `.invalidate()` to drop the cached string.

API (all raise rqs.tcl.errors.TclError with tclsh's exact messages):

    to_str(v) -> str
    to_list(v) -> list of values          ("unmatched open brace in list", ...)
    make_list(pylist) -> TclList          (takes ownership of pylist)
    to_dict(v) -> dict str -> value       ("missing value to go with key")
    make_dict(pydict) -> TclDict          (takes ownership of pydict)
    to_int(v) -> int                      ('expected integer but got "x"')
    to_double(v) -> float                 ('expected floating-point number but got "x"')
    to_bool(v) -> bool                    ('expected boolean value but got "x"')
    to_number(v) -> int | float | None    (None when v is not a number)
    format_double(x) -> str               (Tcl 8.6: "1.0", "1e+20", "Inf", "NaN")
    to_index(v, length) -> int            (end, end-N, N+M; may be out of range)
    split_list(s) -> list[str], join_list(items) -> str (Tcl quoting)
    get_int, get_double, get_bool         aliases of to_int, to_double, to_bool
    quote_element(s, first=False) -> str  one list element as Tcl quotes it
    backslash_subst(s) -> str             Tcl's backslash substitution of s

Command registration: built-in command functions are `func(interp, argv)`
where argv is a list of *values* (argv[0] the command name) and the return
value is a value or None (the empty string).  Modules `rqs.tcl.cmd_*` expose
`COMMANDS = {name: func}`; rqs.tcl.builtins registers them.  Functions given
to the public `interp.register(name, func)` receive argv as list[str]
instead (docs/internals.md) and may return str, int, float, a Python list
(made a Tcl list) or None.
"""

import math
import re
import sys

from rqs.tcl.errors import TclError
from rqs.tcl.values_quote import quote_element

# Tcl integers have no size limit, so neither may their decimal strings
if hasattr(sys, "set_int_max_str_digits"):
    sys.set_int_max_str_digits(0)

__all__ = [
    "TclList", "TclDict", "to_str", "to_list", "make_list", "to_dict", "make_dict",
    "to_int", "to_double", "to_bool", "to_number", "format_double", "to_index",
    "split_list", "join_list", "get_int", "get_double", "get_bool", "quote_element",
    "backslash_subst", "is_true_string",
]


class _Container:
    """A list or dict value whose string form `_s` is built on first use."""

    __slots__ = ("_s",)

    def string(self):
        s = self._s
        if s is None:
            s = self._s = self._build_string()
        return s

    def invalidate(self):
        self._s = None


class TclList(_Container):
    """A list value: `items` (list of values) with a lazily built string form."""

    __slots__ = ("items",)

    def __init__(self, items, s=None):
        self.items = items
        self._s = s

    def _build_string(self):
        return join_list(self.items)

    def __repr__(self):
        return f"TclList({self.items!r})"


class TclDict(_Container):
    """A dict value: `d` (ordered dict str -> value), string form cached."""

    __slots__ = ("d",)

    def __init__(self, d, s=None):
        self.d = d
        self._s = s

    def _build_string(self):
        parts = []
        first = True
        for k, v in self.d.items():
            parts.append(quote_element(k, first))
            parts.append(quote_element(to_str(v)))
            first = False
        return " ".join(parts)

    def __repr__(self):
        return f"TclDict({self.d!r})"


# ---------------------------------------------------------------- strings

def to_str(v):
    t = type(v)
    if t is str:
        return v
    if t is int:
        return str(v)
    if t is float:
        return format_double(v)
    if t is TclList or t is TclDict:
        return v.string()
    if t is bool:
        return "1" if v else "0"
    if v is None:
        return ""
    if isinstance(v, (list, tuple)):
        return join_list([to_str(x) for x in v])
    return str(v)


def format_double(x):
    """Tcl 8.6 double formatting: shortest round-trip digits (as Python's repr
    finds them), fixed notation for decimal exponents -4..16, else d.ddde+N."""
    if x != x:
        return "-NaN" if math.copysign(1.0, x) < 0 else "NaN"
    if x == math.inf:
        return "Inf"
    if x == -math.inf:
        return "-Inf"
    r = repr(x)
    sign = ""
    if r[0] == "-":
        sign = "-"
        r = r[1:]
    if "e" in r:
        mant, e = r.split("e")
        digits = mant.replace(".", "")
        exp = int(e)
    else:
        ip, fp = r.split(".")
        if ip != "0":
            digits = ip + fp
            exp = len(ip) - 1
        else:
            stripped = fp.lstrip("0")
            if not stripped:
                return sign + "0.0"
            exp = -(len(fp) - len(stripped)) - 1
            digits = stripped
    digits = digits.rstrip("0") or "0"
    if exp < -4 or exp > 16:
        s = digits[0]
        if len(digits) > 1:
            s += "." + digits[1:]
        return f"{sign}{s}e{exp:+d}"
    if exp < 0:
        return sign + "0." + "0" * (-exp - 1) + digits
    if len(digits) <= exp + 1:
        return sign + digits + "0" * (exp + 1 - len(digits)) + ".0"
    return sign + digits[: exp + 1] + "." + digits[exp + 1:]


# ---------------------------------------------------------------- backslashes

_SIMPLE_ESC = {"a": "\a", "b": "\b", "f": "\f", "n": "\n", "r": "\r", "t": "\t", "v": "\v"}
_HEX = "0123456789abcdefABCDEF"
_TCL_SPACE = " \t\n\v\f\r"


def backslash_seq(s, i):
    """Decode the backslash sequence starting at s[i] == '\\'.

    Returns (replacement, index after the sequence), following Tcl 8.6's
    Tcl_UtfBackslash: \\xHH (1-2 digits), \\uHHHH (1-4), \\UHHHHHHHH (1-8),
    \\ooo (1-3 octal), backslash-newline plus following blanks -> one space.
    """
    n = len(s)
    j = i + 1
    if j >= n:
        return "\\", j
    c = s[j]
    if c in _SIMPLE_ESC:
        return _SIMPLE_ESC[c], j + 1
    if c == "x" or c == "u" or c == "U":
        maxd = 2 if c == "x" else (4 if c == "u" else 8)
        k = j + 1
        while k < n and k - j - 1 < maxd and s[k] in _HEX:
            k += 1
        if k == j + 1:
            return c, j + 1
        val = int(s[j + 1:k], 16)
        if c == "U" and val > 0x10FFFF:
            # Tcl stops before the digit that makes the value too large
            k2 = j + 1
            val = 0
            while k2 < k and val * 16 + int(s[k2], 16) <= 0x10FFFF:
                val = val * 16 + int(s[k2], 16)
                k2 += 1
            k = k2
            if k == j + 1:
                return c, j + 1
        if val > 0xFFFF or 0xD800 <= val <= 0xDFFF:
            # Tcl 8.6 (TCL_UTF_MAX 3) has no character above U+FFFF
            val = 0xFFFD
        return chr(val), k
    if c == "\n":
        k = j + 1
        while k < n and s[k] in " \t":
            k += 1
        return " ", k
    if "0" <= c <= "7":
        k = j
        while k < n and k - j < 3 and "0" <= s[k] <= "7":
            k += 1
        return chr(int(s[j:k], 8) & 0xFF), k
    return c, j + 1


def backslash_subst(s):
    """Replace every backslash sequence of s (Tcl's `subst -nocommands -novariables`)."""
    if "\\" not in s:
        return s
    out = []
    i = 0
    n = len(s)
    while i < n:
        k = s.find("\\", i)
        if k < 0:
            out.append(s[i:])
            break
        out.append(s[i:k])
        rep, i = backslash_seq(s, k)
        out.append(rep)
    return "".join(out)


# ---------------------------------------------------------------- lists

def _list_error(msg, code):
    return TclError(msg, f"TCL VALUE LIST {code}")


def parse_list(s, positions=None):
    """Split a string into its list elements (str), as Tcl's TclFindElement.
    With a list `positions`, appends where each element's text starts."""
    items = []
    n = len(s)
    i = 0
    while True:
        while i < n and s[i] in _TCL_SPACE:
            i += 1
        if i >= n:
            return items
        c = s[i]
        if c == "{":
            depth = 1
            j = i + 1
            while j < n:
                ch = s[j]
                if ch == "\\":
                    j += 2
                    continue
                if ch == "{":
                    depth += 1
                elif ch == "}":
                    depth -= 1
                    if depth == 0:
                        break
                j += 1
            if j >= n:
                raise _list_error("unmatched open brace in list", "BRACE")
            if positions is not None:
                positions.append(i + 1)
            items.append(s[i + 1:j])
            j += 1
            if j < n and s[j] not in _TCL_SPACE:
                k = j
                while k < n and s[k] not in _TCL_SPACE and k < j + 20:
                    k += 1
                raise _list_error(
                    f'list element in braces followed by "{s[j:k]}" instead of space', "JUNK")
            i = j
        elif c == '"':
            j = i + 1
            while j < n and s[j] != '"':
                if s[j] == "\\":
                    j += 1
                j += 1
            if j >= n:
                raise _list_error("unmatched open quote in list", "QUOTE")
            if positions is not None:
                positions.append(i + 1)
            items.append(backslash_subst(s[i + 1:j]))
            j += 1
            if j < n and s[j] not in _TCL_SPACE:
                k = j
                while k < n and s[k] not in _TCL_SPACE and k < j + 20:
                    k += 1
                raise _list_error(
                    f'list element in quotes followed by "{s[j:k]}" instead of space', "JUNK")
            i = j
        else:
            j = i
            has_bs = False
            while j < n and s[j] not in _TCL_SPACE:
                if s[j] == "\\":
                    has_bs = True
                    j += 1
                j += 1
            if j > n:
                j = n
            word = s[i:j]
            if positions is not None:
                positions.append(i)
            items.append(backslash_subst(word) if has_bs else word)
            i = j


_list_cache = {}


def to_list(v):
    """The elements of value v (read-only: do not mutate the result)."""
    t = type(v)
    if t is TclList:
        return v.items
    if t is str:
        r = _list_cache.get(v)
        if r is None:
            if not v:
                return []
            r = parse_list(v)
            # parses are cached (as Tcl keeps a value's list form); bounded
            if len(_list_cache) > 2000:
                _list_cache.clear()
            if len(v) < 4_000_000:
                _list_cache[v] = r
        return r
    if t is TclDict:
        out = []
        for k, x in v.d.items():
            out.append(k)
            out.append(x)
        return out
    if t is int or t is float:
        return [v]
    return parse_list(to_str(v))


def make_list(items):
    return TclList(items)


def split_list(s):
    return [to_str(x) for x in to_list(s)]


def join_list(items):
    """The string form of a list of values, quoted as Tcl does."""
    if not items:
        return ""
    n = len(items)
    if n > 1000:
        x = items[0]
        if type(x) is str and items.count(x) == n:
            # one string repeated (lrepeat): quoted once, joined at C speed
            return quote_element(x, True) + (" " + quote_element(x)) * (n - 1)
    parts = []
    first = True
    for x in items:
        t = type(x)
        if t is TclList or t is TclDict:    # (a list in a list: nested scripts)
            parts.append(quote_element(x.string(), first, True))
        else:
            parts.append(quote_element(to_str(x), first))
        first = False
    return " ".join(parts)


# ---------------------------------------------------------------- dicts

def to_dict(v):
    """The key -> value mapping of v (read-only: do not mutate the result)."""
    t = type(v)
    if t is TclDict:
        return v.d
    items = to_list(v)
    if len(items) % 2:
        raise TclError("missing value to go with key", "TCL VALUE DICTIONARY")
    d = {}
    for i in range(0, len(items), 2):
        d[to_str(items[i])] = items[i + 1]
    return d


def make_dict(d):
    return TclDict(d)


# ---------------------------------------------------------------- numbers

_INT_RE = re.compile(
    r"[ \t\n\v\f\r]*([+-]?)(?:0[xX]([0-9a-fA-F]+)|0[oO]([0-7]+)|0[bB]([01]+)"
    r"|(0[0-7]*)|([1-9][0-9]*))[ \t\n\v\f\r]*\Z")
_DBL_RE = re.compile(
    r"[ \t\n\v\f\r]*[+-]?(?:[0-9]+\.?[0-9]*(?:[eE][+-]?[0-9]+)?|\.[0-9]+(?:[eE][+-]?[0-9]+)?)"
    r"[ \t\n\v\f\r]*\Z")
_SPECIAL_RE = re.compile(
    r"[ \t\n\v\f\r]*([+-]?)(inf(?:inity)?|nan)[ \t\n\v\f\r]*\Z", re.IGNORECASE)


def parse_int(s):
    """The integer a Tcl integer string denotes, or None."""
    if s.isdigit() and s.isascii():
        if s[0] != "0" or len(s) == 1:
            return int(s)
        return int(s, 8) if not ("8" in s or "9" in s) else None
    m = _INT_RE.match(s)
    if m is None:
        return None
    sign, hx, oc, bn, oc0, dec = m.groups()
    if dec is not None:
        r = int(dec)
    elif hx is not None:
        r = int(hx, 16)
    elif oc is not None:
        r = int(oc, 8)
    elif bn is not None:
        r = int(bn, 2)
    else:
        r = int(oc0, 8)
    return -r if sign == "-" else r


def looks_octal(s):
    """Whether s is an integer with a leading 0 and a digit 8 or 9: an
    invalid octal number to Tcl (whose messages say so)."""
    return _BAD_OCTAL.match(s) is not None


def octal_hint(s):
    """The hint Tcl adds to 'expected ... but got "s"' for such a string."""
    return " (looks like invalid octal number)" if looks_octal(s) else ""


def parse_number(s):
    """int or float a Tcl number string denotes, or None."""
    r = parse_int(s)
    if r is not None:
        return r
    if _DBL_RE.match(s):
        if looks_octal(s):
            return None         # 08 is an invalid octal number, not a double
        try:
            return float(s)
        except ValueError:
            return None
    m = _SPECIAL_RE.match(s)
    if m:
        sign, word = m.groups()
        if word.lower().startswith("inf"):
            return -math.inf if sign == "-" else math.inf
        return math.nan
    return None


def to_number(v):
    t = type(v)
    if t is int or t is float:
        return v
    if t is str:
        return parse_number(v)
    if t is bool:
        return int(v)
    return parse_number(to_str(v))


def number_text(s):
    """A value as TclParseNumber's 'expected ... but got "s"' quotes it: 50
    bytes of Tcl's UTF-8 at most, whole characters (Tcl_AppendLimitedToObj)."""
    if len(s) <= 16:
        return s
    b = s.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80")
    if len(b) <= 50:
        return s
    k = 50
    while k > 0 and b[k] & 0xC0 == 0x80:
        k -= 1
    return b[:k].replace(b"\xc0\x80", b"\0").decode("utf-8", "surrogatepass")


def integer_error(v):
    """Tcl_GetLongFromObj's own error (incr, dict incr of a key it has): the
    whole value quoted, TCL VALUE INTEGER."""
    return TclError(f'expected integer but got "{to_str(v)}"', "TCL VALUE INTEGER")


def to_int(v):
    t = type(v)
    if t is int:
        return v
    s = v if t is str else to_str(v)
    r = parse_int(s)
    if r is None:
        raise TclError(f'expected integer but got "{number_text(s)}"', "TCL VALUE NUMBER")
    return r


def too_large():
    """Tcl's error for an integer out of the range a command takes."""
    return TclError("integer value too large to represent",
                    "ARITH IOVERFLOW {integer value too large to represent}")


def to_c_int(v):
    """An integer as Tcl_GetIntFromObj reads it (counts, widths): up to 32
    bits of magnitude, wrapped to a signed 32-bit int; larger is an error."""
    n = v if type(v) is int else parse_int(v if type(v) is str else to_str(v))
    if n is None:
        raise TclError(f'expected integer but got "{to_str(v)}"', "TCL VALUE INTEGER")
    if not -0xFFFFFFFF <= n <= 0xFFFFFFFF:
        raise too_large()
    return ((n + 0x80000000) & 0xFFFFFFFF) - 0x80000000


def to_wide(v):
    """An integer as Tcl_GetWideIntFromObj reads it (lsort -integer, binary
    format): up to 64 bits of magnitude, wrapped to a signed 64-bit int;
    larger is an error."""
    n = v if type(v) is int else parse_int(v if type(v) is str else to_str(v))
    if n is None:
        raise TclError(f'expected integer but got "{number_text(to_str(v))}"',
                       "TCL VALUE NUMBER")
    if not -0xFFFFFFFFFFFFFFFF <= n <= 0xFFFFFFFFFFFFFFFF:
        raise too_large()
    return ((n + (1 << 63)) & 0xFFFFFFFFFFFFFFFF) - (1 << 63)


def to_double(v):
    t = type(v)
    if t is float:
        return v
    if t is int:
        return float(v)
    s = v if t is str else to_str(v)
    r = parse_number(s)
    if r is None:
        raise TclError(f'expected floating-point number but got "{number_text(s)}"'
                       f'{octal_hint(s)}',
                       "TCL VALUE NUMBER")
    try:
        return float(r)
    except OverflowError:
        return math.inf if r > 0 else -math.inf


_TRUE = ("true", "yes", "on")
_FALSE = ("false", "no", "off")


def _bool_word(s):
    """True/False for Tcl's boolean words (unique prefixes allowed), else None."""
    w = s.lower()
    if not w:
        return None
    for word in _TRUE:
        if word.startswith(w) and not (w == "o"):
            return True
    for word in _FALSE:
        if word.startswith(w) and not (w == "o"):
            return False
    return None


def to_bool(v):
    t = type(v)
    if t is int:
        return v != 0
    if t is float:
        return v != 0.0
    s = v if t is str else to_str(v)
    if s == "1":
        return True
    if s == "0":
        return False
    b = _bool_word(s)
    if b is not None and s == s.strip():
        return b
    r = parse_number(s)
    if r is not None:
        if r != r:
            raise TclError(f'expected boolean value but got "{number_text(s)}"',
                           "TCL VALUE NUMBER")
        return r != 0
    raise TclError(f'expected boolean value but got "{number_text(s)}"', "TCL VALUE NUMBER")


def is_true_string(s):
    """Whether s is one of Tcl's boolean *words* (not numbers), as `string is boolean`."""
    return _bool_word(s) is not None


get_int = to_int
get_double = to_double
get_bool = to_bool


# ---------------------------------------------------------------- indices

# ("e" and "en" alone are end too: Tcl 8.6 compares "end" to the prefix
# given; no white space before or right after end, as around a number)
_INDEX_RE = re.compile(
    r"(?:(end(?=[+-]|\Z)|en?\Z)|[ \t\n\v\f\r]*([+-]?[0-9a-fA-FxXoObB]+))"
    r"(?:([+-])([+-]?[0-9a-fA-FxXoObB]+))?[ \t\n\v\f\r]*\Z")


def to_index(v, length):
    """Resolve a Tcl index (N, end, end-N, end+N, N+M, N-M) against a list length.

    The result may lie outside 0..length-1; callers decide what that means.
    """
    t = type(v)
    if t is int:        # (a computed integer is taken as it is: the hot path)
        return v
    r = _index_cache.get(v) if t is str else None
    if r is None:
        r = index_spec(v)
    if not r[0]:
        return r[1]
    i = length - 1 + r[1]
    # (Tcl 8.6 adds in a C int: end+2147483647 wraps around)
    return i if -0x80000000 <= i <= 0x7FFFFFFF else (i + 0x80000000) % 0x100000000 - 0x80000000


# parsed indices by their text, as Tcl keeps an index's internal rep; bounded
_index_cache = {}


def index_spec(v):
    """(from_end, offset) of Tcl index v: the index is offset, or length-1+offset
    when from_end; a bad index raises Tcl's error."""
    if type(v) is int:
        return (False, v)
    s = v if type(v) is str else to_str(v)
    r = _index_cache.get(s)
    if r is not None:
        return r
    m = _INDEX_RE.match(s)
    if m is not None:
        end, base, op, off = m.groups()
        b = 0 if end else parse_int(base)
        if b is not None and not end and not -0x80000000 <= b <= 0x7FFFFFFF:
            b = _int32(b)
        if b is not None:
            if op is not None:
                o = parse_int(off)
                if o is not None and not -0x80000000 <= o <= 0x7FFFFFFF:
                    o = _int32(o)
                if o is not None:   # (a C int sum, wrapped as in Tcl 8.6)
                    b = ((b + o if op == "+" else b - o) + 0x80000000) % 0x100000000 - 0x80000000
                else:
                    b = None
            if b is not None:
                r = (bool(end), b)
                if len(_index_cache) > 2000:
                    _index_cache.clear()
                _index_cache[s] = r
                return r
    hint = s[4:] if s.startswith("end") and len(s) > 4 else s.split("+")[0]
    raise TclError(
        f'bad index "{s}": must be integer?[+-]integer? or end?[+-]integer?'
        + (" (looks like invalid octal number)" if _BAD_OCTAL.match(hint) else ""),
        "TCL VALUE INDEX")


_BAD_OCTAL = re.compile(r"[ \t\n\v\f\r]*[+-]?0[oO]?[0-7]*[89][0-9]*[ \t\n\v\f\r]*\Z")


def _int32(n):
    """An index's integer beyond 32 bits as Tcl 8.6 reads it
    (Tcl_GetIntFromObj): up to 32 bits of magnitude, wrapped to a signed
    32-bit int; else None (a bad index)."""
    if not -0xFFFFFFFF <= n <= 0xFFFFFFFF:
        return None
    return (n + 0x80000000) % 0x100000000 - 0x80000000


def concat(args):
    """Tcl_ConcatObj: the words trimmed of white space, joined by one space
    (`concat`, `eval` and `uplevel` of several words)."""
    parts = []
    for a in args:
        s = to_str(a).strip(" \t\n\v\f\r")
        if s:
            parts.append(s)
    return " ".join(parts)


def str_list(v):
    """The elements of list value v as strings."""
    return [to_str(x) for x in to_list(v)]
