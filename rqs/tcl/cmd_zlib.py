"""The `zlib` command (cf. tclZlib.c's ZlibCmd) on Python's zlib, the library
tclsh links: adler32, crc32, compress/decompress (zlib format),
deflate/inflate (raw), gzip/gunzip (gzip headers) and `zlib stream`
(rqs.tcl.zlib_stream).  `zlib push` (channel transforms) is not supported.
"""

import zlib

import rqs.tcl.zlib_codec as Z
import rqs.tcl.zlib_stream as zlib_stream
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import to_c_int, to_str

COMMANDS_ORDER = ["adler32", "compress", "crc32", "decompress", "deflate", "gunzip",
                  "gzip", "inflate", "push", "stream"]


# ---------------------------------------------------------------- the command

def _checksum(func, argv):
    if len(argv) not in (3, 4):
        raise wrong_args(f"zlib {argv[1]} data ?startValue?")
    data = Z.to_bytes(argv[2])
    if len(argv) == 4:
        return func(data, to_c_int(argv[3]) & 0xFFFFFFFF)
    return func(data)


def _level_form(fmt, argv):
    if len(argv) not in (3, 4):
        raise wrong_args(f"zlib {argv[1]} data ?level?")
    level = Z.check_level(argv[3]) if len(argv) == 4 else -1
    return Z.from_bytes(Z.deflate(fmt, Z.to_bytes(argv[2]), level))


def _buffer_form(fmt, argv):
    if len(argv) not in (3, 4):
        raise wrong_args(f"zlib {argv[1]} data ?bufferSize?")
    if len(argv) == 4:
        Z.check_buffer(argv[3])
    return Z.from_bytes(Z.inflate(fmt, Z.to_bytes(argv[2])))


def _gzip(interp, argv):
    if len(argv) == 4:      # the legacy form: zlib gzip data level
        try:
            level = to_c_int(argv[3])
        except TclError:
            level = None
        if level is not None:
            level = Z.check_level(level, "\n    (in -level option)")
            return Z.from_bytes(Z.gzip(Z.to_bytes(argv[2]), level))
    if len(argv) < 3 or len(argv) > 7 or len(argv) % 2 == 0:
        raise wrong_args("zlib gzip data ?-level level? ?-header header?")
    level, header = -1, None
    for i in range(3, len(argv), 2):
        opt = get_index(to_str(argv[i]), ["-header", "-level"], "option")
        if opt == "-header":
            header = argv[i + 1]
        else:
            level = Z.check_level(argv[i + 1], "\n    (in -level option)")
    return Z.from_bytes(Z.gzip(Z.to_bytes(argv[2]), level, header))


def _gunzip(interp, argv):
    if len(argv) < 3 or len(argv) > 5 or len(argv) % 2 == 0:
        raise wrong_args("zlib gunzip data ?-headerVar varName?")
    var = None
    for i in range(3, len(argv), 2):
        opt = get_index(to_str(argv[i]), ["-buffersize", "-headerVar"], "option")
        if opt == "-buffersize":
            Z.check_buffer(argv[i + 1])
        else:
            var = to_str(argv[i + 1])
    data = Z.to_bytes(argv[2])
    out = Z.inflate("gzip", data)
    if var is not None:
        interp.set_var(var, Z.header_value(Z.parse_header(data), len(out)))
    return Z.from_bytes(out)


def cmd_zlib(interp, argv):
    if len(argv) < 2:
        raise wrong_args("zlib command arg ?...?")
    sub = get_index(to_str(argv[1]), COMMANDS_ORDER, "command")
    if sub == "adler32":
        return _checksum(zlib.adler32, argv)
    if sub == "crc32":
        return _checksum(zlib.crc32, argv)
    if sub in ("compress", "deflate"):
        return _level_form("zlib" if sub == "compress" else "raw", argv)
    if sub in ("decompress", "inflate"):
        return _buffer_form("zlib" if sub == "decompress" else "raw", argv)
    if sub == "gzip":
        return _gzip(interp, argv)
    if sub == "gunzip":
        return _gunzip(interp, argv)
    if sub == "stream":
        return zlib_stream.create(interp, argv)
    raise TclError("zlib push is not supported by rqs (it needs stacked channels)",
                   "RQS UNSUPPORTED")


COMMANDS = {"zlib": cmd_zlib}
