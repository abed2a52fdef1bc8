"""Tcl's `format` and `scan` commands.

`format` is the printf-like formatter of Tcl 8.6:

`tcl_format(fmt, args)` formats the Tcl values `args` under the format string
`fmt` exactly as tclsh 8.6 (64-bit Linux) does:

- conversions `d i u o x X b c s e E f g G %`; flags `- + space 0 #`;
  width and precision as digits or `*`; XPG positional specifiers `%2$s`;
- size modifiers: none and `l` wrap integers to 64 bits, `h` to 16 bits,
  `ll` keeps the full (bignum) value;
- unsigned conversions of negative values show the two's complement of the
  wrapped width; `%#x 0` is `0x0` and `%#o` forces one leading zero as C does;
- `%c` of a code point outside the Basic Multilingual Plane (or negative) gives
  U+FFFD, as Tcl 8.6 built with TCL_UTF_MAX=3 does.

`tcl_scan(string, fmt, nvars)` is `scan`: every conversion, widths,
`%[...]` sets, `%n`, XPG positions and tclsh's -1 end-of-input rule.

Errors carry tclsh's messages (`bad field specifier "q"`, `not enough
arguments for all format specifiers`, ...) and error codes.
"""

import math
import re as _re

import rqs.tcl.values as values
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError

_BAD_INDEX = ("not enough arguments for all format specifiers",
              '"%n$" argument index out of range')
_BAD_INDEX_CODE = ("TCL FORMAT FIELDVARMISMATCH", "TCL FORMAT INDEXRANGE")
_MIXED = 'cannot mix "%" and "%n$" conversion specifiers'
_ENDED = "format string ended in middle of field specifier"


_OVERFLOW = ("max size for a Tcl value exceeded", "TCL FORMAT OVERFLOW")


def _index_error(got_xpg):
    return TclError(_BAD_INDEX[got_xpg], _BAD_INDEX_CODE[got_xpg])


def _mixed_error():
    return TclError(_MIXED, "TCL FORMAT MIXEDSPECTYPES")

def _wrap(value, bits):
    """Truncate `value` to a signed integer of `bits` bits."""
    half = 1 << (bits - 1)
    return ((value + half) & ((1 << bits) - 1)) - half


def get_int32(value):
    """Tcl_GetIntFromObj: an integer in (-2**32, 2**32), cast to C int (its
    error quotes the whole value, TCL VALUE INTEGER)."""
    return values.to_c_int(value)


def _get_double(value):
    number = values.to_double(value)
    if math.isnan(number):
        raise TclError("floating point value is Not a Number",
                       "ARITH DOMAIN {floating point value is Not a Number}")
    return number


def _format_integer(number, conv, size, flags, precision):
    """The text of an integer conversion before width padding."""
    if size == "h":
        number = _wrap(number, 16)
    elif size == "l" or size == "":
        number = _wrap(number, 64)
    negative = number < 0
    if conv in "uoxXb" and negative:
        if size == "ll":
            pass
        else:
            number += 1 << (16 if size == "h" else 64)
            negative = False
    magnitude = -number if negative else number
    if conv in "diu":
        digits = str(magnitude)
    elif conv == "o":
        digits = format(magnitude, "o")
    elif conv == "x":
        digits = format(magnitude, "x")
    elif conv == "X":
        digits = format(magnitude, "X")
    else:
        digits = format(magnitude, "b")
    sign = ""
    if negative:
        sign = "-"
    elif conv in "di" or size == "ll":
        # bignum conversions are signed, so + and space apply to all of them
        if "+" in flags:
            sign = "+"
        elif " " in flags:
            sign = " "
    prefix = ""
    if precision is not None and len(digits) < precision:
        digits = "0" * (precision - len(digits)) + digits
    if "#" in flags:
        if conv == "o":
            if not digits.startswith("0"):
                prefix = "0"
        elif conv == "x":
            prefix = "0x"
        elif conv == "X":
            prefix = "0X"
        elif conv == "b":
            prefix = "0b"
    return sign + prefix, digits


class _Spec:
    """One parsed % conversion of a format string.

    `position` is the XPG index (0-based) or None; `width` and `precision`
    are ints, "*" or None; `error` is the (message, errorcode) of the error
    the format string itself causes at this conversion (raised after the
    argument checks that tclsh makes first), `mixed` one raised before them.
    Errors are kept as data and raised fresh, since a raised TclError
    collects its own ::errorInfo."""

    __slots__ = ("position", "flags", "width", "precision", "size", "conv",
                 "error", "mixed", "pyspec")

    def __init__(self):
        self.position = None
        self.flags = ""
        self.width = None
        self.precision = None
        self.size = ""
        self.conv = None
        self.error = None
        self.mixed = None
        self.pyspec = None      # Python % spec giving C's result in the common cases


_format_cache = {}


def _python_spec(spec):
    """The Python % format equal to C's for this conversion where one exists
    (fixed width and precision; integers without both - and 0)."""
    if spec.width == "*" or spec.precision == "*":
        return None
    if spec.conv in "diuoxX" and "-" in spec.flags and "0" in spec.flags:
        return None
    if spec.conv in "oxX" and ("#" in spec.flags or "+" in spec.flags or " " in spec.flags
                               or spec.size == "ll"):
        return None
    if spec.conv in "dioxX" and spec.precision is not None and "0" in spec.flags:
        return None
    if spec.conv not in "dioxXeEfgG":
        return None
    text = "%" + "".join(c for c in "-+ #0" if c in spec.flags)
    if spec.width:
        text += str(spec.width)
    if spec.precision is not None:
        text += "." + str(spec.precision)
    return text + ("d" if spec.conv == "i" else spec.conv)


def _count(fmt, i, n):
    """The width or precision written at fmt[i] (an int, "*" or None) and the index after it."""
    if i < n and fmt[i].isdigit():
        j = i
        while j < n and fmt[j].isdigit():
            j += 1
        # strtoul() into a C int, as Tcl reads it: past 2**31 it goes negative
        return _wrap(min(int(fmt[i:j]), (1 << 64) - 1), 32), j
    if i < n and fmt[i] == "*":
        return "*", i + 1
    return None, i


def _parse_format(fmt):
    """The literal strings and _Spec items of a format string (cached).
    Parsing stops at the first conversion that is an error."""
    items = _format_cache.get(fmt)
    if items is not None:
        return items
    items = []
    n = len(fmt)
    i = 0
    got_xpg = got_sequential = False
    while i < n:
        pct = fmt.find("%", i)
        if pct < 0:
            items.append(fmt[i:])
            break
        if pct > i:
            items.append(fmt[i:pct])
        i = pct + 1
        if i < n and fmt[i] == "%":
            items.append("%")
            i += 1
            continue
        spec = _Spec()
        items.append(spec)
        j = i
        while j < n and fmt[j].isdigit():
            j += 1
        if j > i and j < n and fmt[j] == "$":
            if got_sequential:
                spec.mixed = (_MIXED, "TCL FORMAT MIXEDSPECTYPES")
                break
            got_xpg = True
            spec.position = _c_int(_strtoul(fmt[i:j]) - 1)    # objIndex, as Tcl
            i = j + 1
        else:
            if got_xpg:
                spec.mixed = (_MIXED, "TCL FORMAT MIXEDSPECTYPES")
                break
            got_sequential = True
        while i < n and fmt[i] in "-+ 0#":
            spec.flags += fmt[i]
            i += 1
        spec.width, i = _count(fmt, i, n)
        if spec.width.__class__ is int and spec.width < 0:
            spec.error = _OVERFLOW
            break
        if spec.width == "*":
            # tclsh skips digits written after "*" (as in "%1$*2$d")
            while i < n and fmt[i].isdigit():
                i += 1
        if i < n and fmt[i] == ".":
            spec.precision, i = _count(fmt, i + 1, n)
            if spec.precision is None:
                spec.precision = 0
            elif spec.precision.__class__ is int and spec.precision < 0:
                spec.error = _OVERFLOW
                break
        if i < n and fmt[i] == "h":
            spec.size = "h"
            i += 1
        elif i < n and fmt[i] == "l":
            spec.size = "l"
            i += 1
            if i < n and fmt[i] == "l":
                spec.size = "ll"
                i += 1
        if i >= n or fmt[i] == "\0":
            # Tcl's loop reads the format as a C string: a NUL ends it here
            spec.error = (_ENDED, "TCL FORMAT INCOMPLETE")
            break
        spec.conv = fmt[i]
        i += 1
        if spec.conv not in "sdiuoxXbceEfgG":
            spec.error = ('bad field specifier "%s"' % spec.conv, "TCL FORMAT BADTYPE")
            break
        if spec.size == "ll" and spec.conv == "u":
            spec.error = ("unsigned bignum format is invalid", "TCL FORMAT BADUNSIGNED")
            break
        if spec.size != "h":
            spec.pyspec = _python_spec(spec)
    if len(_format_cache) > 500:
        _format_cache.clear()
    _format_cache[fmt] = items
    return items


def tcl_format(fmt, args):
    """Return the string `format fmt ?arg ...?` produces (args are Tcl values)."""
    out = []
    arg_index = 0
    nargs = len(args)
    got_xpg = False
    for item in _parse_format(fmt):
        if item.__class__ is str:
            out.append(item)
            continue
        if item.mixed is not None:
            raise TclError(*item.mixed)
        if item.position is not None:
            got_xpg = True
            arg_index = item.position
        if arg_index < 0 or arg_index >= nargs:
            raise _index_error(got_xpg)
        flags = item.flags
        width = item.width
        if width == "*":
            if arg_index >= nargs - 1:
                raise _index_error(got_xpg)
            width = get_int32(args[arg_index])
            arg_index += 1
            if width < 0:
                width = -width
                flags += "-"
        elif width is None:
            width = 0
        precision = item.precision
        if precision == "*":
            if arg_index >= nargs - 1:
                raise _index_error(got_xpg)
            precision = max(0, get_int32(args[arg_index]))
            arg_index += 1
        if item.error is not None:
            raise TclError(*item.error)
        conv = item.conv
        value = args[arg_index]
        arg_index += 1
        zero = "0" in flags
        if conv == "s":
            text = values.to_str(value)
            if precision is not None:
                text = text[:precision]
        elif item.pyspec is not None and conv in "dioxX":
            number = value if type(value) is int else values.to_int(value)
            if conv in "di" and -(1 << 63) <= number < (1 << 63) or \
                    conv in "oxX" and 0 <= number < (1 << 63):
                out.append(item.pyspec % number)
                continue
            head, digits = _format_integer(number, conv, item.size, flags, precision)
            if precision is not None:
                zero = False
            if zero and len(head) + len(digits) < width:
                digits = "0" * (width - len(head) - len(digits)) + digits
            text = head + digits
        elif conv == "c":
            code = get_int32(value)
            text = chr(code) if 0 <= code <= 0xFFFF else "\ufffd"
        elif conv in "diuoxXb":
            head, digits = _format_integer(values.to_int(value), conv, item.size,
                                           flags, precision)
            if precision is not None:
                zero = False
            if zero and len(head) + len(digits) < width:
                digits = "0" * (width - len(head) - len(digits)) + digits
            text = head + digits
        else:
            number = value if type(value) is float else _get_double(value)
            if number != number:
                _get_double("nan")
            if item.pyspec is not None and number - number == 0:
                out.append(item.pyspec % number)
                continue
            # C pads infinities with spaces even under the 0 flag
            allowed = "-+ #0" if math.isfinite(number) else "-+ #"
            spec = "%" + "".join(c for c in allowed if c in flags)
            if width:
                spec += str(width)
            if precision is not None:
                spec += "." + str(precision)
            try:
                text = (spec + conv) % number
            except (ValueError, OverflowError, MemoryError):
                raise TclError(*_OVERFLOW)      # "precision too big" for Python
            zero = False
        if len(text) < width:
            pad = ("0" if zero else " ") * (width - len(text))
            text = text + pad if "-" in flags else pad + text
        out.append(text)
    return "".join(out)


def cmd_format(interp, argv):
    """format formatString ?arg ...?"""
    if len(argv) < 2:
        raise wrong_args("format formatString ?arg ...?")
    return tcl_format(values.to_str(argv[1]), argv[2:])


# ---------------------------------------------------------------------------
# scan


_SCAN_NUMBER = {
    "d": _re.compile(r"[+-]?[0-9]+"),
    "u": _re.compile(r"[+-]?[0-9]+"),
    "o": _re.compile(r"[+-]?[0-7]+"),
    "x": _re.compile(r"[+-]?(?:0[xX](?=[0-9a-fA-F]))?[0-9a-fA-F]+"),
    "X": _re.compile(r"[+-]?(?:0[xX](?=[0-9a-fA-F]))?[0-9a-fA-F]+"),
    "b": _re.compile(r"[+-]?(?:0[bB](?=[01]))?[01]+"),
    "i": _re.compile(r"[+-]?(?:0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)"),
}
_SCAN_FLOAT = _re.compile(
    r"[+-]?(?:(?i:inf(?:inity)?)|(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)")
_INT_BASES = {"d": 10, "u": 10, "o": 8, "x": 16, "X": 16, "b": 2}
_INT_MIN, _INT_MAX = -(1 << 63), (1 << 63) - 1
_SCAN_SPACE = " \t\n\v\f\r"


def _strtoul(digits):
    """strtoul of a run of digits: saturates at ULONG_MAX."""
    return min(int(digits), 2**64 - 1)


def _c_int(v):
    """An unsigned long stored in a C int (its low 32 bits, signed): how a
    huge %n$ index wraps or goes negative in Tcl."""
    v &= 0xFFFFFFFF
    return v - ((v & 0x80000000) << 1)


def _scan_index_error(got_xpg):
    if got_xpg:
        return TclError('"%n$" argument index out of range', "TCL FORMAT INDEXRANGE")
    return TclError("different numbers of variable names and field specifiers",
                    "TCL FORMAT FIELDVARMISMATCH")


def _parse_charset(fmt, i):
    """Parse a %[...] set starting after '['; return (predicate, next index)."""
    n = len(fmt)
    negate = False
    if i < n and fmt[i] == "^":
        negate = True
        i += 1
    chars = set()
    ranges = []
    start = i
    while i < n and (fmt[i] != "]" or i == start):
        ch = fmt[i]
        if i + 2 < n and fmt[i + 1] == "-" and fmt[i + 2] != "]":
            lo, hi = sorted((ch, fmt[i + 2]))
            ranges.append((lo, hi))
            i += 3
        else:
            chars.add(ch)
            i += 1
    if i >= n:
        raise TclError("unmatched [ in format string", "TCL FORMAT BRACKET")

    def member(c):
        inside = c in chars or any(lo <= c <= hi for lo, hi in ranges)
        return inside != negate
    return member, i + 1


def _parse_scan_format(fmt, num_vars):
    """Validate a scan format; return (specs, result size).

    Each spec is a literal (str), a whitespace marker None, or a dict with
    keys conv, suppress, index, width, size, charset.
    """
    specs = []
    n = len(fmt)
    i = 0
    got_xpg = got_seq = False
    index = 0
    assigned = {}
    xpg_size = 0
    while i < n:
        ch = fmt[i]
        i += 1
        if ch in _SCAN_SPACE:
            specs.append(None)
            continue
        if ch != "%" or (i < n and fmt[i] == "%"):
            if ch == "%":
                i += 1
            specs.append(ch)
            continue
        ch = fmt[i] if i < n else "\0"
        i += 1
        suppress = False
        position = None
        if ch == "*":
            suppress = True
            ch = fmt[i] if i < n else "\0"
            i += 1
        elif ch.isdigit():
            j = i
            while j < n and fmt[j].isdigit():
                j += 1
            if j < n and fmt[j] == "$":
                # strtoul (saturating) into a C int, as ValidateFormat: a
                # huge index wraps or goes negative, and is then out of range
                position = _c_int(_strtoul(fmt[i - 1:j]))
                i = j + 1
                ch = fmt[i] if i < n else "\0"
                i += 1
        if not suppress:
            if position is not None:
                if got_seq:
                    raise _mixed_error()
                got_xpg = True
                if position <= 0 or (num_vars and position > num_vars):
                    raise _scan_index_error(True)
                index = position - 1
                if not num_vars:
                    xpg_size = max(xpg_size, position)   # %9999$ is legal without vars
            else:
                if got_xpg:
                    raise _mixed_error()
                got_seq = True
        width = None
        if ch.isdigit():
            j = i
            while j < n and fmt[j].isdigit():
                j += 1
            width = int(fmt[i - 1:j])
            i = j
            ch = fmt[i] if i < n else "\0"
            i += 1
        size = ""
        if ch == "l":
            size = "l"
            if i < n and fmt[i] == "l":
                size = "ll"
                i += 1
            ch = fmt[i] if i < n else "\0"
            i += 1
        elif ch in "Lh":
            size = "l" if ch == "L" else "h"
            ch = fmt[i] if i < n else "\0"
            i += 1
        charset = None
        if ch in "cs[n":
            if ch == "c" and width:
                raise TclError("field width may not be specified in %c conversion",
                               "TCL FORMAT BADWIDTH")
            if size in ("l", "ll"):
                raise TclError("field size modifier may not be specified in %%%s conversion"
                               % ch, "TCL FORMAT BADSIZE")
            if ch == "[":
                charset, i = _parse_charset(fmt, i)
        elif ch not in "diuoxXbfeEgG":
            raise TclError('bad scan conversion character "%s"' % ch, "TCL FORMAT BADTYPE")
        elif ch == "u" and size == "ll":
            raise TclError("unsigned bignum scans are invalid", "TCL FORMAT BADUNSIGNED")
        if not suppress:
            if num_vars and index >= num_vars:
                raise _scan_index_error(got_xpg)
            assigned[index] = assigned.get(index, 0) + 1
            spec_index = index
            index += 1
        else:
            spec_index = None
        specs.append({"conv": ch, "index": spec_index, "width": width or None,
                      "size": size, "charset": charset})
    total = num_vars or xpg_size or index
    for k in range(total):
        count = assigned.get(k, 0)
        if count > 1:
            raise TclError('variable is assigned by multiple "%n$" conversion specifiers',
                           "TCL FORMAT POLYASSIGNED")
        if count == 0 and not xpg_size:
            raise TclError("variable is not assigned by any conversion specifiers",
                           "TCL FORMAT UNASSIGNED")
    return specs, total


_PARTIAL_INT = _re.compile(r"[+-]?(?:0[xXbBoO]?)?")
# (a number that failed has no digits: an exponent cannot follow)
_PARTIAL_FLOAT = (_re.compile(r"[+-]?\.?"),
                  _re.compile(r"[+-]?(?i:i(?:n(?:f(?:i(?:n(?:i(?:t(?:y)?)?)?)?)?)?)?)"))


def _failed_underflow(text, width, partial):
    """Whether a failed number scan ran out of input (Tcl reports -1 then):
    its partial number reached the end of the text, or all `width` chars."""
    patterns = partial if isinstance(partial, tuple) else (partial,)
    used = max(p.match(text).end() if p.match(text) else 0 for p in patterns)
    if width:
        return used == width and used <= len(text)
    return used == len(text)


def _scan_int(text, spec):
    """Scan an integer prefix of text; return (value or None, consumed, underflow)."""
    conv = spec["conv"]
    m = _SCAN_NUMBER[conv].match(text)
    if not m:
        return None, 0, _failed_underflow(text, spec["width"], _PARTIAL_INT)
    digits = m.group(0)
    if conv == "i":
        body = digits.lstrip("+-")
        if body[:2] in ("0x", "0X"):
            value = int(body[2:], 16)
        elif len(body) > 1 and body[0] == "0":
            value = int(body, 8)
        else:
            value = int(body)
        if digits.startswith("-"):
            value = -value
    else:
        value = int(digits, _INT_BASES[conv])
    if spec["size"] == "ll":
        if conv == "u" and value < 0:
            raise TclError("unsigned bignum scans are invalid")
    else:
        # Tcl_GetLongFromObj accepts anything within the unsigned 64-bit
        # range (wrapping it to a C long); beyond that scan clamps.
        if -(1 << 64) < value < (1 << 64):
            value = _wrap(value, 64)
        else:
            value = _INT_MIN if value < 0 else _INT_MAX
        if conv == "u" and value < 0:
            value += 1 << 64
    return value, m.end(), False


_scan_cache = {}


def _scan_format_cached(fmt, num_vars):
    """_parse_scan_format, cached; a format error is cached and re-raised."""
    key = (fmt, num_vars)
    hit = _scan_cache.get(key)
    if hit is None:
        try:
            hit = _parse_scan_format(fmt, num_vars)
        except TclError as e:
            hit = e
        if len(_scan_cache) > 500:
            _scan_cache.clear()
        _scan_cache[key] = hit
    if isinstance(hit, TclError):
        raise TclError(hit.message, hit.errorcode)
    return hit


def tcl_scan(string, fmt, num_vars):
    """Scan `string` under `fmt`; return (values by index, count).

    `values` has one slot per result variable (None where nothing was
    assigned); the count is that of the values assigned, or -1 when the
    input ran out before the first conversion (suppressed ones included),
    as tclsh reports.
    """
    specs, total = _scan_format_cached(fmt, num_vars)
    results = [None] * total
    pos = 0
    n = len(string)
    conversions = 0
    underflow = False
    for spec in specs:
        if spec is None:
            while pos < n and string[pos] in _SCAN_SPACE:
                pos += 1
            continue
        if isinstance(spec, str):
            if pos >= n:
                underflow = True
                break
            if string[pos] != spec:
                break
            pos += 1
            continue
        conv = spec["conv"]
        index = spec["index"]
        if conv == "n":
            if index is not None:
                # tclsh counts bytes of its internal UTF-8 here, not characters
                done = string[:pos]
                results[index] = pos if done.isascii() and "\0" not in done else \
                    len(done.encode("utf-8", "surrogatepass")) + done.count("\0")
            conversions += 1
            continue
        if pos >= n:
            underflow = True
            break
        if conv not in "c[":
            while pos < n and string[pos] in _SCAN_SPACE:
                pos += 1
            if pos >= n:
                underflow = True
                break
        width = spec["width"]
        text = string[pos:pos + width] if width else string[pos:]
        if conv == "c":
            value = ord(string[pos])
            pos += 1
        elif conv == "s":
            end = 0
            while end < len(text) and text[end] not in _SCAN_SPACE:
                end += 1
            value = text[:end]
            pos += end
        elif conv == "[":
            member = spec["charset"]
            end = 0
            while end < len(text) and member(text[end]):
                end += 1
            if end == 0:
                break
            value = text[:end]
            pos += end
        elif conv in "feEgG":
            m = _SCAN_FLOAT.match(text)
            if not m:
                underflow = _failed_underflow(text, width, _PARTIAL_FLOAT)
                break
            value = float(m.group(0))
            pos += m.end()
        else:
            value, used, underflow = _scan_int(text, spec)
            if value is None:
                break
            pos += used
        if index is not None:
            results[index] = value
        conversions += 1
    if underflow and conversions == 0:
        return results, -1
    return results, sum(v is not None for v in results)


def cmd_scan(interp, argv):
    """scan string format ?varName ...?"""
    if len(argv) < 3:
        raise wrong_args("scan string format ?varName ...?")
    names = argv[3:]
    results, conversions = tcl_scan(values.to_str(argv[1]),
                                    values.to_str(argv[2]), len(names))
    # Scanned numbers stay Python int/float values: their string forms are
    # what tclsh shows (format_double for doubles).
    if names:
        failed = None
        for name, value in zip(names, results):
            if value is not None:
                try:
                    interp.set_value(values.to_str(name), value)
                except TclError as e:
                    failed = failed or e        # every variable is set; the first error
        if failed is not None:
            raise failed
        return conversions
    if conversions == -1:
        return ""
    return values.make_list(["" if v is None else v for v in results])


COMMANDS = {"format": cmd_format, "scan": cmd_scan}
