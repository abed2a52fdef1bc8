"""The `string` ensemble and Tcl glob matching (`string match`).

`string_match(pattern, s, nocase)` implements Tcl_StringCaseMatch (used by
`string match`, `lsearch -glob`, `glob`, `switch -glob`, ...): `*`, `?`,
`[chars]` with ranges in either order (no negation), and `\\x` quoting.

Every subcommand of Tcl 8.6's `string` is here, with tclsh's results and error
messages; subcommand names may be abbreviated to a unique prefix.
"""

import re
import unicodedata

from rqs.tcl.cmdargs import get_index, get_switch, make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import (to_bool, to_str, to_int, to_index, to_list, parse_int, parse_number,
                     is_true_string, join_list, to_c_int)


# ---------------------------------------------------------------- glob matching

# ---------------------------------------------------------------- character classes

def _is_space(c):
    return c.isspace() or c in "\u180e\u200b\u2060\ufeff"


def _category(c):
    return unicodedata.category(c)


def _is_alpha(c):
    return _category(c)[0] == "L"


def _is_digit(c):
    return _category(c) == "Nd"


def _is_alnum(c):
    cat = _category(c)
    return cat[0] == "L" or cat == "Nd"


def _is_wordchar(c):
    cat = _category(c)
    return cat[0] == "L" or cat == "Nd" or cat == "Pc"


def _is_control(c):
    return _category(c) in ("Cc", "Cf")


def _is_graph(c):
    cat = _category(c)
    return cat[0] in "LMNPS"


def _is_print(c):
    return _is_graph(c) or _category(c) == "Zs"


_CHAR_CLASSES = {
    "alnum": _is_alnum,
    "alpha": _is_alpha,
    "ascii": lambda c: ord(c) < 128,
    "control": _is_control,
    "digit": _is_digit,
    "graph": _is_graph,
    "lower": lambda c: _category(c) == "Ll",
    "print": _is_print,
    "punct": lambda c: _category(c)[0] == "P",
    "space": _is_space,
    "upper": lambda c: _category(c) == "Lu",
    "wordchar": _is_wordchar,
    "xdigit": lambda c: c in "0123456789abcdefABCDEF",
}

_CLASSES = ["alnum", "alpha", "ascii", "control", "boolean", "digit", "double", "entier",
            "false", "graph", "integer", "list", "lower", "print", "punct", "space",
            "true", "upper", "wideinteger", "wordchar", "xdigit"]

_INT_PREFIX = re.compile(
    r"[ \t\n\v\f\r]*[+-]?(?:0[xX][0-9a-fA-F]+|0[bB][01]+|0[oO][0-7]+|0[0-7]*|[1-9][0-9]*)")
_DOUBLE_PREFIX = re.compile(
    r"[ \t\n\v\f\r]*[+-]?(?:(?i:infinity|inf|nan)|0[xX][0-9a-fA-F]+|0[bB][01]+|0[oO][0-7]+"
    r"|(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)")
_LEADING_OCTAL = re.compile(r"[ \t\n\v\f\r]*[+-]?0[0-7]*(?=[89])")


def _number_failindex(s, integer):
    """Where tclsh's number parse of s stops: after the longest complete
    number at its start (0 when there is none), as -failindex reports."""
    m = (_INT_PREFIX if integer else _DOUBLE_PREFIX).match(s)
    if not m:
        return 0
    end = m.end()
    if not integer:
        octal = _LEADING_OCTAL.match(s)
        text = m.group(0)
        if octal and "." not in text and "e" not in text.lower():
            end = octal.end()
    return end


# An integer with a leading zero and a digit 8 or 9 is not a number in Tcl.
_BAD_OCTAL = re.compile(r"[ \t\n\v\f\r]*[+-]?0[0-9]*[89][0-9]*[ \t\n\v\f\r]*\Z")


def _list_failindex(s):
    """Index of the start of the first malformed element of list string s."""
    n = len(s)
    i = 0
    while i < n:
        while i < n and s[i] in " \t\n\v\f\r":
            i += 1
        if i >= n:
            break
        start = i
        if s[i] in "{\"":
            close = "}" if s[i] == "{" else '"'
            depth = 1
            j = i + 1
            while j < n:
                if s[j] == "\\":
                    j += 2
                    continue
                if close == "}" and s[j] == "{":
                    depth += 1
                elif s[j] == close:
                    depth -= 1
                    if depth == 0:
                        break
                j += 1
            if j >= n or (j + 1 < n and s[j + 1] not in " \t\n\v\f\r"):
                return start
            i = j + 1
        else:
            while i < n and s[i] not in " \t\n\v\f\r":
                i += 2 if s[i] == "\\" else 1
    return 0


def _string_is(cls, s):
    """(result, failindex) of `string is cls s` for a non-empty s."""
    pred = _CHAR_CLASSES.get(cls)
    if pred is not None:
        for i, c in enumerate(s):
            if not pred(c):
                return False, i
        return True, None
    if cls in ("integer", "wideinteger", "entier"):
        v = parse_int(s)
        if v is None:
            return False, _number_failindex(s, True)
        bits = {"integer": 32, "wideinteger": 64}.get(cls)
        if bits and not -(1 << bits) < v < (1 << bits):
            return False, -1        # a number, but out of range
        return True, None
    if cls == "double":
        if parse_number(s) is None or _BAD_OCTAL.match(s):
            return False, _number_failindex(s, False)
        return True, None
    if cls == "boolean":
        ok = s in ("0", "1") or is_true_string(s)
        return ok, (None if ok else 0)
    if cls in ("true", "false"):
        if s in ("0", "1") or is_true_string(s):
            ok = to_bool(s) == (cls == "true")
        else:
            ok = False
        return ok, (None if ok else 0)
    if cls == "list":
        try:
            to_list(s)
            return True, None
        except TclError:
            return False, _list_failindex(s)
    raise AssertionError(cls)


def _cmd_is(interp, argv):
    if len(argv) < 4 or len(argv) > 7:
        raise wrong_args("string is class ?-strict? ?-failindex var? str")
    cls = get_index(to_str(argv[2]), _CLASSES, "class")
    strict = False
    failvar = None
    i = 3
    last = len(argv) - 1
    while i < last:
        if get_index(to_str(argv[i]), ["-strict", "-failindex"], "option") == "-strict":
            strict = True
        else:
            i += 1
            if i >= last:
                raise wrong_args(join_list(["string", "is", to_str(argv[2])])
                                 + " ?-strict? ?-failindex var? str")
            failvar = to_str(argv[i])
        i += 1
    s = to_str(argv[last])
    if not s:
        # the empty string is a list even under -strict
        ok, where = (not strict or cls == "list"), 0
    else:
        ok, where = _string_is(cls, s)
    if not ok and failvar is not None:
        interp.set_var(failvar, where)
    return 1 if ok else 0


# ---------------------------------------------------------------- subcommands

def _cmd_length(interp, argv):
    if len(argv) != 3:
        raise wrong_args("string length string")
    s = argv[2]
    return len(s if type(s) is str else to_str(s))


def _cmd_bytelength(interp, argv):
    if len(argv) != 3:
        raise wrong_args("string bytelength string")
    s = to_str(argv[2])
    # Tcl's internal modified UTF-8: NUL takes two bytes, BMP characters only.
    return len(s.encode("utf-8", "surrogatepass")) + s.count("\0")


def _cmd_cat(interp, argv):
    return "".join(to_str(a) for a in argv[2:])


def _compare_args(argv, name):
    usage = f"string {name} ?-nocase? ?-length int? string1 string2"
    if len(argv) < 4 or len(argv) > 7:
        raise wrong_args(usage)
    nocase = False
    length = None
    i = 2
    while i < len(argv) - 2:
        if get_switch(to_str(argv[i]), ["-nocase", "-length"]) == "-nocase":
            nocase = True
        else:
            if i + 1 >= len(argv) - 2:
                raise wrong_args(usage)
            i += 1
            length = to_c_int(argv[i])     # (TclGetIntFromObj: 32 bits)
        i += 1
    a, b = to_str(argv[-2]), to_str(argv[-1])
    if length is not None and length >= 0:
        a, b = a[:length], b[:length]
    if nocase:
        a, b = _lower(a), _lower(b)     # per character, as Tcl_UniCharToLower
    return a, b


def _cmd_compare(interp, argv):
    a, b = _compare_args(argv, "compare")
    return (a > b) - (a < b)


def _cmd_equal(interp, argv):
    a, b = _compare_args(argv, "equal")
    return 1 if a == b else 0


def _cmd_first(interp, argv):
    if len(argv) not in (4, 5):
        raise wrong_args("string first needleString haystackString ?startIndex?")
    needle, hay = to_str(argv[2]), to_str(argv[3])
    start = 0
    if len(argv) == 5:
        start = max(to_index(argv[4], len(hay)), 0)
    if not needle:
        return -1
    return hay.find(needle, start)


def _cmd_last(interp, argv):
    if len(argv) not in (4, 5):
        raise wrong_args("string last needleString haystackString ?startIndex?")
    needle, hay = to_str(argv[2]), to_str(argv[3])
    end = len(hay)
    if len(argv) == 5:
        last = to_index(argv[4], len(hay))
        if last < 0:
            return -1
        end = min(last + 1, len(hay))     # the match lies at or before startIndex
    if not needle:
        return -1
    return hay.rfind(needle, 0, end)


def _cmd_index(interp, argv):
    if len(argv) != 4:
        raise wrong_args("string index string charIndex")
    s = to_str(argv[2])
    i = to_index(argv[3], len(s))
    return s[i] if 0 <= i < len(s) else ""


def _cmd_range(interp, argv):
    if len(argv) != 5:
        raise wrong_args("string range string first last")
    s = to_str(argv[2])
    first = max(to_index(argv[3], len(s)), 0)
    last = min(to_index(argv[4], len(s)), len(s) - 1)
    return s[first:last + 1] if first <= last else ""


def _cmd_match(interp, argv):
    usage = "string match ?-nocase? pattern string"
    if len(argv) == 5:
        get_switch(to_str(argv[2]), ["-nocase"])
        return 1 if string_match(to_str(argv[3]), to_str(argv[4]), True) else 0
    if len(argv) != 4:
        raise wrong_args(usage)
    return 1 if string_match(to_str(argv[2]), to_str(argv[3])) else 0


def _cmd_map(interp, argv):
    usage = "string map ?-nocase? charMap string"
    nocase = False
    if len(argv) == 5:
        get_switch(to_str(argv[2]), ["-nocase"])
        nocase = True
    elif len(argv) != 4:
        raise wrong_args(usage)
    mapping = argv[-2]
    s = argv[-1]
    return string_map(mapping, s if type(s) is str else to_str(s), nocase)


_map_plans = {}


def map_plan(mapping, nocase):
    """(kind, data) for a mapping list: 'none', ('replace', key, value) or a
    compiled alternation with its replacement function.  Cached by the
    mapping's string, since scripts reuse one literal map many times."""
    cache_key = (to_str(mapping), nocase)
    plan = _map_plans.get(cache_key)
    if plan is not None:
        return plan
    items = to_list(mapping)
    if len(items) % 2:
        raise TclError("char map list unbalanced", "TCL OPERATION MAP UNBALANCED")
    pairs = [(to_str(items[k]), to_str(items[k + 1])) for k in range(0, len(items), 2)]
    pairs = [(k, v) for k, v in pairs if k]
    if not pairs:
        plan = ("none",)
    elif len(pairs) == 1 and not nocase:
        plan = ("replace", pairs[0][0], pairs[0][1])
    elif not nocase and all(len(k) == 1 for k, _ in pairs):
        # one-character keys: each character is replaced on its own, the
        # first pair for a key winning, which is what str.translate does
        table = {}
        for k, v in pairs:
            table.setdefault(ord(k), v)
        if len(table) <= 8 and not any(chr(k) in v for k in table for v in table.values()):
            # no replacement holds a key: replacing key by key is the same,
            # and str.replace is several times faster than translate
            plan = ("replaces", tuple((chr(k), v) for k, v in table.items()))
        else:
            plan = ("translate", table)
    else:
        # A regex alternation tries keys left to right, which is Tcl's order.
        alternation = "|".join(re.escape(k) for k, _ in pairs)
        rx = re.compile(alternation, re.I | re.S if nocase else re.S)
        if nocase:
            table = [(k.lower(), v) for k, v in pairs]

            def repl(m):
                text = m.group(0).lower()
                for k, v in table:
                    if k == text:
                        return v
                return m.group(0)
        else:
            table = dict(reversed(pairs))

            def repl(m):
                return table[m.group(0)]
        plan = ("regex", rx, repl)
    if len(_map_plans) > 500:
        _map_plans.clear()
    _map_plans[cache_key] = plan
    return plan


def string_map(mapping, s, nocase=False):
    """`string map`: at each position the first key (in list order) that
    matches is replaced; empty keys are ignored.  `mapping` is a list value."""
    return apply_map_plan(map_plan(mapping, nocase), s)


def apply_map_plan(plan, s):
    """`string map` of s by a plan of map_plan (the inline `string map`
    of a literal map keeps its plan: rqs.tcl.compile_ensemble)."""
    kind = plan[0]
    if kind == "none" or not s:
        return s
    if kind == "replaces":
        for k, v in plan[1]:
            s = s.replace(k, v)
        return s
    if kind == "translate":
        return s.translate(plan[1])
    if kind == "replace":
        return s.replace(plan[1], plan[2])
    return plan[1].sub(plan[2], s)


def _cmd_repeat(interp, argv):
    if len(argv) != 4:
        raise wrong_args("string repeat string count")
    count = to_c_int(argv[3])
    s = to_str(argv[2])
    if count > 0 and len(s.encode("utf-8", "surrogatepass")) * count > 2147483647:
        raise TclError("result exceeds max size for a Tcl value (2147483647 bytes)",
                       "TCL MEMORY")
    return s * max(count, 0)


def _cmd_replace(interp, argv):
    if len(argv) not in (5, 6):
        raise wrong_args("string replace string first last ?string?")
    s = to_str(argv[2])
    n = len(s)
    first = to_index(argv[3], n)
    last = to_index(argv[4], n)
    if last < first or first >= n or last < 0:
        return argv[2]
    first = max(first, 0)
    last = min(last, n - 1)
    new = to_str(argv[5]) if len(argv) == 6 else ""
    return s[:first] + new + s[last + 1:]


def _cmd_reverse(interp, argv):
    if len(argv) != 3:
        raise wrong_args("string reverse string")
    return to_str(argv[2])[::-1]


def _case_command(name, convert):
    def command(interp, argv):
        if len(argv) not in (3, 4, 5):
            raise wrong_args(f"string {name} string ?first? ?last?")
        s = to_str(argv[2])
        n = len(s)
        if len(argv) == 3:
            return convert(s)
        first = max(to_index(argv[3], n), 0)
        # without "last" the range is the one (clamped) first character
        last = to_index(argv[4], n) if len(argv) == 5 else first
        last = min(last, n - 1)
        if first > last:
            return s
        return s[:first] + convert(s[first:last + 1]) + s[last + 1:]
    return command


def _per_char(method, simple):
    """A case conversion mapping each character to one character, as Tcl's
    Tcl_UniCharToUpper/Lower/Title do with UnicodeData's simple mappings (no
    'ß' -> 'SS' expansion): where Python's full mapping has several
    characters, `simple(c)` gives the one character."""
    def convert(s):
        if s.isascii():
            return method(s)
        out = []
        for c in s:
            m = method(c)
            out.append(m if len(m) == 1 else simple(c))
        return "".join(out)
    return convert


def _simple_upper(c):
    # the Greek letters with ypogegrammeni: the simple uppercase is the titlecase letter
    t = c.title()
    return t if len(t) == 1 else c


_upper = _per_char(str.upper, _simple_upper)
_lower = _per_char(str.lower, lambda c: "i" if c == "\u0130" else c)
_title = _per_char(str.title, lambda c: c)


def _totitle(s):
    if not s:
        return s
    return _title(s[0]) + _lower(s[1:])


# Tcl 8.6's default set of characters `string trim` removes.
_TRIM_DEFAULT = ("\x00\t\n\v\f\r \x85\xa0\u1680\u180e\u2000\u2001\u2002\u2003\u2004"
                 "\u2005\u2006\u2007\u2008\u2009\u200a\u200b\u2028\u2029\u202f\u205f"
                 "\u3000\ufeff")


def _trim_command(name, method):
    def command(interp, argv):
        if len(argv) not in (3, 4):
            raise wrong_args(f"string {name} string ?chars?")
        chars = to_str(argv[3]) if len(argv) == 4 else _TRIM_DEFAULT
        return getattr(to_str(argv[2]), method)(chars)
    return command


def _string_and_index(argv, name):
    """The string and index of `string wordstart|wordend string index`."""
    if len(argv) != 4:
        raise wrong_args(f"string {name} string index")
    s = to_str(argv[2])
    return s, to_index(argv[3], len(s))


def _cmd_wordstart(interp, argv):
    s, i = _string_and_index(argv, "wordstart")
    if i >= len(s):
        i = len(s) - 1
    if i < 0:
        return 0
    while i > 0 and _is_wordchar(s[i]) and _is_wordchar(s[i - 1]):
        i -= 1
    return i


def _cmd_wordend(interp, argv):
    s, i = _string_and_index(argv, "wordend")
    if i < 0:
        i = 0
    if i >= len(s):
        return len(s)
    if not _is_wordchar(s[i]):
        return i + 1
    while i < len(s) and _is_wordchar(s[i]):
        i += 1
    return i


_SUBCOMMANDS = {
    "bytelength": _cmd_bytelength,
    "cat": _cmd_cat,
    "compare": _cmd_compare,
    "equal": _cmd_equal,
    "first": _cmd_first,
    "index": _cmd_index,
    "is": _cmd_is,
    "last": _cmd_last,
    "length": _cmd_length,
    "map": _cmd_map,
    "match": _cmd_match,
    "range": _cmd_range,
    "repeat": _cmd_repeat,
    "replace": _cmd_replace,
    "reverse": _cmd_reverse,
    "tolower": _case_command("tolower", _lower),
    "totitle": _case_command("totitle", _totitle),
    "toupper": _case_command("toupper", _upper),
    "trim": _trim_command("trim", "strip"),
    "trimleft": _trim_command("trimleft", "lstrip"),
    "trimright": _trim_command("trimright", "rstrip"),
    "wordend": _cmd_wordend,
    "wordstart": _cmd_wordstart,
}
cmd_string = make_ensemble("string", _SUBCOMMANDS)


COMMANDS = {"string": cmd_string}
