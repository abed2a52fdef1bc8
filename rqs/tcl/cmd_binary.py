"""The `binary` command: format, scan, encode, decode.

A binary string is a Tcl string whose characters are bytes (U+0000..U+00FF);
a character beyond U+00FF contributes its low byte, as in Tcl.
"""

import math
import struct as _struct

import rqs.tcl.binary_codec as binary_codec
import rqs.tcl.values as values
from rqs.tcl.cmdargs import make_ensemble, wrong_args
from rqs.tcl.errors import TclError


_BIN_INT = {"c": (1, "<"), "s": (2, "<"), "S": (2, ">"), "t": (2, "<"), "i": (4, "<"),
            "I": (4, ">"), "n": (4, "<"), "w": (8, "<"), "W": (8, ">"), "m": (8, "<")}
_FLT_MAX = _struct.unpack("<f", b"\xff\xff\x7f\x7f")[0]
_BIN_FLOAT = {"f": "<f", "r": "<f", "R": ">f", "d": "<d", "q": "<d", "Q": ">d"}


def _to_bytes(s):
    return bytes(ord(c) & 0xFF for c in s)


def _from_bytes(b):
    return b.decode("latin-1")


_MAX_COUNT = 0x7FFFFFFF


def _binary_fields(fmt, scanning):
    """Yield (type, count, unsigned) for each field: count is None, '*' or int."""
    i = 0
    n = len(fmt)
    while i < n:
        c = fmt[i]
        if c.isspace():
            i += 1
            continue
        i += 1
        unsigned = False
        if scanning and i < n and fmt[i] == "u":
            unsigned = True
            i += 1
        count = None
        if i < n and fmt[i] == "*":
            count = "*"
            i += 1
        elif i < n and fmt[i].isdigit():
            j = i
            while j < n and fmt[j].isdigit():
                j += 1
            count = int(fmt[i:j])
            i = j
            if count > _MAX_COUNT and not scanning:
                # Tcl reads the count into a C int; no value is that long
                raise TclError("max size for a Tcl value exceeded", "TCL MEMORY")
        yield c, count, unsigned


def _bad_field(c):
    return TclError(f'bad field specifier "{c}"', "TCL FORMAT BADFIELD")


def _bits_field(c, count, value):
    """Bytes for b/B (binary digits) or h/H (hex digits)."""
    digits = values.to_str(value)
    if count == "*":
        count = len(digits)
    elif count is None:
        count = 1
    digits = digits[:count]
    per = 8 if c in "bB" else 2
    base = 2 if c in "bB" else 16
    out = bytearray((count + per - 1) // per)
    for k, d in enumerate(digits):
        try:
            v = int(d, base)
        except ValueError:
            kind = "binary" if base == 2 else "hexadecimal"
            raise TclError(f'expected {kind} string but got "{values.to_str(value)}" '
                           "instead") from None
        byte, pos = divmod(k, per)
        width = 1 if base == 2 else 4
        if c in "bh":
            out[byte] |= v << (pos * width)
        else:
            out[byte] |= v << ((per - 1 - pos) * width)
    return bytes(out)


def _binary_format_check(fmt, args):
    """tclsh's first pass over a binary format: field letters, argument
    counts and list lengths are checked before any value is converted."""
    arg = 0
    for c, count, _ in _binary_fields(fmt, False):
        if c in "aAbBhH" or c in _BIN_INT or c in _BIN_FLOAT:
            if arg >= len(args):
                raise TclError("not enough arguments for all format specifiers",
                               "TCL FORMAT FIELDVARMISMATCH")
            if count is not None and count != "*" and c not in "aAbBhH":
                if len(values.to_list(args[arg])) < count:
                    raise TclError("number of elements in list does not match count",
                                   "TCL FORMAT BADCOUNT")
            arg += 1
        elif c == "x":
            if count == "*":
                raise TclError('cannot use "*" in format string with "x"',
                               "TCL FORMAT BADCOUNT")
        elif c == "@":
            if count is None:
                raise TclError('missing count for "@" field specifier', "TCL FORMAT NOCOUNT")
        elif c != "X":
            raise _bad_field(c)


def binary_format(fmt, args):
    """The binary string `binary format fmt ?arg ...?` builds."""
    _binary_format_check(fmt, args)
    buf = bytearray()
    pos = 0
    arg = 0

    def put(data):
        nonlocal pos
        end = pos + len(data)
        if end > len(buf):
            buf.extend(b"\0" * (end - len(buf)))
        buf[pos:end] = data
        pos = end

    def next_arg():
        nonlocal arg
        if arg >= len(args):
            raise TclError("not enough arguments for all format specifiers",
                           "TCL FORMAT FIELDVARMISMATCH")
        arg += 1
        return args[arg - 1]

    for c, count, _ in _binary_fields(fmt, False):
        if c in "aA":
            data = _to_bytes(values.to_str(next_arg()))
            if count == "*":
                put(data)
            else:
                size = 1 if count is None else count
                put(data[:size] + (b"\0" if c == "a" else b" ") * max(0, size - len(data)))
        elif c in "bBhH":
            put(_bits_field(c, count, next_arg()))
        elif c in _BIN_INT or c in _BIN_FLOAT:
            value = next_arg()
            if count is None:
                items = [value]
            else:
                items = values.to_list(value)
                if count != "*":
                    if len(items) < count:
                        raise TclError("number of elements in list does not match count",
                                       "TCL FORMAT BADCOUNT")
                    items = items[:count]
            for item in items:
                if c in _BIN_INT:
                    size, order = _BIN_INT[c]
                    # (Tcl_GetWideIntFromObj: 64 bits at most, then cut to size)
                    number = values.to_wide(item) & ((1 << (8 * size)) - 1)
                    put(number.to_bytes(size, "little" if order == "<" else "big"))
                else:
                    number = values.to_double(item)
                    if _BIN_FLOAT[c][1] == "f" and abs(number) > _FLT_MAX:
                        # FormatNumber: past the range of a float (Inf too) is +-FLT_MAX
                        number = math.copysign(_FLT_MAX, number)
                    put(_struct.pack(_BIN_FLOAT[c], number))
        elif c == "x":
            if count == "*":
                count = 0
            put(b"\0" * (1 if count is None else count))
        elif c == "X":
            if count == "*":
                pos = 0
            else:
                pos = max(0, pos - (1 if count is None else count))
        elif c == "@":
            if count is None:
                raise TclError("missing count for \"@\" field specifier",
                               "TCL FORMAT NOCOUNT")
            if count == "*":
                pos = len(buf)
            else:
                if count > len(buf):
                    buf.extend(b"\0" * (count - len(buf)))
                pos = count
        else:
            raise _bad_field(c)
    return _from_bytes(bytes(buf))


def binary_scan(data_str, fmt):
    """[(value, ...)] for `binary scan`: the values in field order, stopping
    where the data runs out (as tclsh, which then sets no more variables)."""
    data = _to_bytes(data_str)
    n = len(data)
    pos = 0
    found = []
    for c, count, unsigned in _binary_fields(fmt, True):
        if c in "aA":
            size = n - pos if count == "*" else (1 if count is None else count)
            if pos + size > n:
                break
            chunk = data[pos:pos + size]
            pos += size
            if c == "A":
                chunk = chunk.rstrip(b" \0")
            found.append(_from_bytes(chunk))
        elif c in "bBhH":
            per = 8 if c in "bB" else 2
            if count == "*":
                count = (n - pos) * per
            elif count is None:
                count = 1
            nbytes = (count + per - 1) // per
            if pos + nbytes > n:
                break
            digits = []
            for k in range(count):
                byte = data[pos + k // per]
                if c == "b":
                    digits.append(str((byte >> (k % 8)) & 1))
                elif c == "B":
                    digits.append(str((byte >> (7 - k % 8)) & 1))
                elif c == "h":
                    digits.append("%x" % ((byte >> (4 * (k % 2))) & 0xF))
                else:
                    digits.append("%x" % ((byte >> (4 * (1 - k % 2))) & 0xF))
            pos += nbytes
            found.append("".join(digits))
        elif c in _BIN_INT or c in _BIN_FLOAT:
            size = _BIN_INT[c][0] if c in _BIN_INT else (4 if c in "frR" else 8)
            if count == "*":
                number = (n - pos) // size
            else:
                number = 1 if count is None else count
            if pos + number * size > n:
                break
            items = []
            for _ in range(number):
                raw = data[pos:pos + size]
                pos += size
                if c in _BIN_INT:
                    order = "little" if _BIN_INT[c][1] == "<" else "big"
                    items.append(int.from_bytes(raw, order, signed=not unsigned))
                else:
                    items.append(_struct.unpack(_BIN_FLOAT[c], raw)[0])
            found.append(items[0] if count is None else values.make_list(items))
        elif c == "x":
            step = (n - pos) if count == "*" else (1 if count is None else count)
            if pos + step > n:
                break
            pos += step
        elif c == "X":
            pos = 0 if count == "*" else max(0, pos - (1 if count is None else count))
        elif c == "@":
            if count is None:
                raise TclError("missing count for \"@\" field specifier",
                               "TCL FORMAT NOCOUNT")
            if count == "*":
                pos = n
            elif count > n:
                break
            else:
                pos = count
        else:
            raise _bad_field(c)
    return found


def _binary_format_cmd(interp, argv):
    if len(argv) < 3:
        raise wrong_args("binary format formatString ?arg ...?")
    return binary_format(values.to_str(argv[2]), argv[3:])


def _binary_scan_cmd(interp, argv):
    if len(argv) < 4:
        raise wrong_args("binary scan value formatString ?varName ...?")
    fmt = values.to_str(argv[3])
    names = [values.to_str(a) for a in argv[4:]]
    found = binary_scan(values.to_str(argv[2]), fmt)
    if len(found) > len(names):
        raise TclError("not enough arguments for all format specifiers",
                       "TCL FORMAT FIELDVARMISMATCH")
    for name, value in zip(names, found):
        interp.set_value(name, value)
    return len(found)


cmd_binary = make_ensemble("binary", {
    "decode": binary_codec.cmd_decode, "encode": binary_codec.cmd_encode,
    "format": _binary_format_cmd, "scan": _binary_scan_cmd,
})


COMMANDS = {"binary": cmd_binary}
