"""What the zlib commands share (cmd_zlib, zlib_stream): binary strings as
bytes, zlib's errors as Tcl words them, Tcl's compression parameters (memory
level 9, so the bytes are tclsh's) and gzip headers (Tcl's GenerateHeader and
ExtractHeader), which Python's zlib does not write or report.

Data are binary strings (one character per byte; a character above U+00FF
stands for its low byte, as Tcl_GetByteArrayFromObj in 8.6).
"""

import struct
import zlib

from rqs.tcl.cmdargs import get_index
from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list, to_bool, to_c_int, to_int, to_list, to_str

WBITS = {"zlib": 15, "raw": -15, "gzip": 31}
MIN_BUFFER, MAX_BUFFER = 16, 65536
# zlib's zError texts and Tcl's errorCode words, by zlib's return code
_Z_ERRORS = {-2: ("stream error", "STREAM"), -3: ("data error", "DATA"),
             -4: ("insufficient memory", "MEM"), -5: ("buffer error", "BUF"),
             2: ("need dictionary", "NEED_DICT")}


def to_bytes(v):
    return bytes(ord(c) & 0xFF for c in to_str(v))


def from_bytes(b):
    return b.decode("latin-1")


def zlib_error(code):
    text, word = _Z_ERRORS.get(code, ("stream error", "STREAM"))
    return TclError(text, f"TCL ZLIB {word}")


def error_code_of(exc):
    """zlib's return code in a Python zlib.error ("Error -3 while ...")."""
    parts = str(exc).split()
    try:
        return int(parts[1])
    except (IndexError, ValueError):
        return -2


def check_level(v, extra=None):
    level = to_c_int(v)
    if not 0 <= level <= 9:
        e = TclError("level must be 0 to 9", "TCL VALUE COMPRESSIONLEVEL")
        if extra:
            e.errorinfo += extra
        raise e
    return level


def check_buffer(v):
    n = to_int(v)
    if not MIN_BUFFER <= n <= MAX_BUFFER:
        raise TclError(f"buffer size must be {MIN_BUFFER} to {MAX_BUFFER}",
                       "TCL VALUE BUFFERSIZE")
    return n


def compressor(fmt, level=-1, wbits=None):
    return zlib.compressobj(level, zlib.DEFLATED, WBITS[fmt] if wbits is None else wbits, 9)


def deflate(fmt, data, level=-1):
    c = compressor(fmt, level)
    return c.compress(data) + c.flush()


def inflate(fmt, data):
    """The data of one whole stream; what follows its end is ignored (as Tcl)."""
    d = zlib.decompressobj(WBITS[fmt])
    try:
        out = d.decompress(data)
    except zlib.error as e:
        raise zlib_error(error_code_of(e)) from None
    if not d.eof:           # the input ended inside the stream (raw and empty: as Tcl)
        raise zlib_error(-3 if fmt == "raw" and not data else -2)
    return out


# ---------------------------------------------------------------- gzip headers

_FTEXT, _FHCRC, _FEXTRA, _FNAME, _FCOMMENT = 1, 2, 4, 8, 16


def _latin1(v):
    return to_str(v).encode("latin-1", "replace")


def header_from_dict(value, level):
    """The gzip header Tcl's GenerateHeader makes of a -header dictionary:
    comment, crc (a header CRC), filename, os (default 0), time, type binary|text."""
    items = to_list(value)
    if len(items) % 2:
        raise TclError("missing value to go with key", "TCL VALUE DICTIONARY")
    h = {to_str(k): v for k, v in zip(items[::2], items[1::2])}
    flags, tail = 0, b""
    if "comment" in h:
        comment = _latin1(h["comment"])
    if "crc" in h and to_bool(h["crc"]):
        flags |= _FHCRC
    if "filename" in h:
        flags |= _FNAME
        tail += _latin1(h["filename"]) + b"\0"
    os_code = to_c_int(h["os"]) & 0xFF if "os" in h else 0
    mtime = to_int(h["time"]) & 0xFFFFFFFF if "time" in h else 0
    if "type" in h and get_index(to_str(h["type"]), ["binary", "text"], "type",
                                 exact=True) == "text":
        flags |= _FTEXT
    if "comment" in h:
        flags |= _FCOMMENT
        tail += comment + b"\0"
    head = struct.pack("<BBBBIBB", 0x1F, 0x8B, 8, flags, mtime, _xfl(level), os_code) + tail
    if flags & _FHCRC:
        head += struct.pack("<H", zlib.crc32(head) & 0xFFFF)
    return head


def _xfl(level):
    """zlib's extra flags byte: 2 at the best compression, 4 at the fastest."""
    return 2 if level == 9 else 4 if 0 <= level < 2 else 0


def gzip(data, level=-1, header=None):
    if header is None:
        return deflate("gzip", data, level)
    body = deflate("raw", data, level)
    return header_from_dict(header, level) + body + \
        struct.pack("<II", zlib.crc32(data), len(data) & 0xFFFFFFFF)


def parse_header(data):
    """The header dictionary `zlib gunzip -headerVar` reports (sizes aside),
    or None when the header is incomplete."""
    if len(data) < 10:
        return None
    flags, mtime, os_code = data[3], struct.unpack("<I", data[4:8])[0], data[9]
    pos, found = 10, {}
    if flags & _FEXTRA:
        if len(data) < pos + 2:
            return None
        pos += 2 + struct.unpack("<H", data[pos:pos + 2])[0]
    for flag, key in ((_FNAME, "filename"), (_FCOMMENT, "comment")):
        if flags & flag:
            end = data.find(b"\0", pos)
            if end < 0:
                return None
            found[key] = data[pos:end].decode("latin-1")
            pos = end + 1
    d = {}
    if "comment" in found:
        d["comment"] = found["comment"]
    d["crc"] = 1 if flags & _FHCRC else 0
    if "filename" in found:
        d["filename"] = found["filename"]
    d["os"] = os_code
    if mtime:
        d["time"] = mtime
    d["type"] = "text" if flags & _FTEXT else "binary"
    return d


def header_value(header, size):
    header = dict(header or {})
    header["size"] = size
    return make_list([x for kv in header.items() for x in kv])
