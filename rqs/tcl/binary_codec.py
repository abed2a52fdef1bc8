"""`binary encode` and `binary decode` (hex, base64, uuencode) as tclBinary.c
has them in Tcl 8.6: exact subcommand and option names, the -maxlen and
-wrapchar checks, and the decoders' rules for whitespace, padding and bad
characters (-strict: every one an error naming it and its position).
Values are byte strings held as Latin-1 text, as rqs.tcl.cmd_binary's."""

from rqs.tcl.cmdargs import get_index, index_error, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import to_c_int, to_str

_B64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"
_UUE = "`!\"#$%&'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_"
_SPACE = " \t\n\v\f\r"
_FORMATS = ["base64", "hex", "uuencode"]


def _bytes(value):
    return bytes(ord(c) & 0xFF for c in to_str(value))


def _text(data):
    return bytes(data).decode("latin-1")


def _line_length_error():
    return TclError("line length out of range", "TCL BINARY ENCODE LINE_LENGTH")


def _encode_options(argv, usage, maxlen, check_maxlen, check_wrap):
    """(maxlen, wrapchar) from `?-maxlen len? ?-wrapchar char? data`."""
    n = len(argv) - 2               # the words from the format name on
    if n < 2 or n % 2:
        raise wrong_args(usage)
    wrap = "\n"
    for i in range(3, len(argv) - 1, 2):
        opt = get_index(to_str(argv[i]), ["-maxlen", "-wrapchar"], exact=True)
        if opt == "-maxlen":
            maxlen = to_c_int(argv[i + 1])
            check_maxlen(maxlen)
        else:
            wrap = to_str(argv[i + 1])
            check_wrap(wrap)
    return maxlen, wrap


def _encode_hex(argv):
    if len(argv) != 4:
        raise wrong_args("binary encode hex data")
    return _bytes(argv[3]).hex()


def _check_b64_len(n):
    if n < 0:
        raise _line_length_error()


def _encode_base64(argv):
    usage = "binary encode base64 ?-maxlen len? ?-wrapchar char? data"
    maxlen, wrap = _encode_options(argv, usage, 0, _check_b64_len, lambda w: None)
    data = _bytes(argv[-1])
    out = []
    for k in range(0, len(data), 3):
        d = data[k:k + 3] + b"\0\0"
        out.append(_B64[d[0] >> 2] + _B64[((d[0] & 3) << 4) | (d[1] >> 4)])
        out.append(_B64[((d[1] & 15) << 2) | (d[2] >> 6)] if k + 1 < len(data) else "=")
        out.append(_B64[d[2] & 63] if k + 2 < len(data) else "=")
    text = "".join(out)
    if maxlen > 0 and wrap:
        # a line break after every maxlen characters but the last
        text = wrap.join(text[k:k + maxlen] for k in range(0, len(text), maxlen))
    return text


def _check_uu_len(n):
    if n < 5 or n > 85:
        raise _line_length_error()


def _check_uu_wrap(wrap):
    # only whitespace that decoding skips, one newline at most, last
    rest = wrap.lstrip("\t\v\f\r")
    if rest not in ("", "\n") and not (rest.startswith("\n") and
                                       not rest[1:].strip("\t\v\f\r\n")):
        raise TclError("invalid wrapchar; will defeat decoding", "TCL BINARY ENCODE WRAPCHAR")


def _encode_uu(argv):
    usage = "binary encode uuencode ?-maxlen len? ?-wrapchar char? data"
    maxlen, wrap = _encode_options(argv, usage, 61, _check_uu_len, _check_uu_wrap)
    data = _bytes(argv[-1])
    raw = (maxlen - 1) // 4 * 3         # whole groups of 3 bytes per line
    out = []
    for k in range(0, len(data), raw):
        line = data[k:k + raw]
        out.append(_UUE[len(line)])
        n = bits = 0
        for b in line:
            n = (n << 8) | b
            bits += 8
            while bits > 6:
                out.append(_UUE[(n >> (bits - 6)) & 63])
                bits -= 6
        if bits > 0:
            out.append(_UUE[((n << 8) >> (bits + 2)) & 63])
        out.append(wrap)
    return "".join(out)


def _decode_options(argv, kind):
    if len(argv) < 4 or len(argv) > 5:
        raise wrong_args(f"binary decode {kind} ?options? data")
    if len(argv) == 5:
        get_index(to_str(argv[3]), ["-strict"], exact=True)
    return len(argv) == 5, to_str(argv[-1])


def _bad_char(kind, c, pos):
    return TclError(f'invalid {kind} character "{c}" at position {pos}',
                    "TCL BINARY DECODE INVALID")


def _decode_hex(argv):
    strict, text = _decode_options(argv, "hex")
    out = bytearray()
    cut = 0
    i, n = 0, len(text)
    while i < n:
        value = digits = 0
        while digits < 2:
            if i >= n:
                value <<= 4
                break
            c = text[i]
            i += 1
            if c not in "0123456789abcdefABCDEF":
                if strict or c not in _SPACE:
                    raise TclError(f'invalid hexadecimal digit "{c}" at position {i - 1}',
                                   "TCL BINARY DECODE INVALID")
                continue
            value = (value << 4) | int(c, 16)
            digits += 1
        if digits < 2:
            cut += 1
        out.append(value & 0xFF)
    return _text(out[:len(out) - cut] if cut else out)


def _decode_base64(argv):
    strict, text = _decode_options(argv, "base64")
    out = bytearray()
    cut = 0
    i, n = 0, len(text)
    c = ""
    while i < n:
        value = 0
        k = 0
        while k < 4:
            if i < n:
                c = text[i]
                i += 1
            elif k > 1:
                c = "="
            else:
                if strict:
                    raise _bad_char("base64", c, i - 1)
                cut += 3
                break
            if cut:
                if c == "=" and k > 1:
                    value <<= 6
                    cut += 1
                elif not strict:
                    continue            # anything else after padding is skipped
                else:
                    raise _bad_char("base64", c, i - 1)
            elif c in _B64:
                value = (value << 6) | _B64.index(c)
            elif c == "=" and (not strict or k > 1):
                value <<= 6
                if k:
                    cut += 1
            elif strict:
                raise _bad_char("base64", c, i - 1)
            else:
                continue                # not strict: other characters are skipped
            k += 1
        out += bytes(((value >> 16) & 0xFF, (value >> 8) & 0xFF, value & 0xFF))
        if cut and i < n:
            if strict:
                raise _bad_char("base64", c, i - 1)
            break                       # '=' ends the data
    return _text(out[:len(out) - cut] if cut else out)


def _decode_uu(argv):
    strict, text = _decode_options(argv, "uuencode")
    out = bytearray()
    i, n = 0, len(text)
    line_len = -1
    while i < n:
        if line_len < 0:
            c = text[i]
            i += 1
            if not " " <= c <= "`":
                if strict or c not in _SPACE:
                    raise _bad_char("uuencode", c, i - 1)
                continue
            line_len = (ord(c) - 32) & 63
        d = [0, 0, 0, 0]
        k = 0
        while k < 4 and i < n:
            c = text[i]
            i += 1
            d[k] = ord(c) & 0xFF            # kept, as Tcl does, when nothing follows
            if not " " <= c <= "`":
                if strict:
                    if c not in _SPACE:
                        raise _bad_char("uuencode", c, i - 1)
                    if c == "\n":
                        raise TclError("short uuencode data", "TCL BINARY DECODE SHORT")
                continue
            k += 1
        v = [(x - 32) & 63 for x in d]
        if line_len > 0:
            out.append(((v[0] << 2) | (v[1] >> 4)) & 0xFF)
            line_len -= 1
            if line_len > 0:
                out.append(((v[1] << 4) | (v[2] >> 2)) & 0xFF)
                line_len -= 1
                if line_len > 0:
                    out.append(((v[2] << 6) | v[3]) & 0xFF)
                    line_len -= 1
        if line_len == 0 and i < n:
            # the end of a line: skip to the next line's length character
            line_len = -1
            while i < n:
                c = text[i]
                i += 1
                if c == "\n":
                    break
                if " " <= c <= "`":
                    i -= 1
                    break
                if strict or c not in _SPACE:
                    raise _bad_char("uuencode", c, i - 1)
    if line_len > 0 and strict:
        raise TclError("short uuencode data", "TCL BINARY DECODE SHORT")
    return _text(out)


_ENCODERS = {"base64": _encode_base64, "hex": _encode_hex, "uuencode": _encode_uu}
_DECODERS = {"base64": _decode_base64, "hex": _decode_hex, "uuencode": _decode_uu}


def _dispatch(table, what, argv):
    if len(argv) < 3:
        raise wrong_args(f"binary {what} subcommand ?arg ...?")
    name = to_str(argv[2])
    if name not in table:           # no abbreviations here, as tclsh
        raise index_error(name, _FORMATS, "subcommand", "unknown",
                          f"TCL LOOKUP SUBCOMMAND {name}")
    return table[name](argv)


def cmd_encode(interp, argv):
    return _dispatch(_ENCODERS, "encode", argv)


def cmd_decode(interp, argv):
    return _dispatch(_DECODERS, "decode", argv)
