"""`zlib stream mode ?-option value ...?` (cf. tclZlib.c's ZlibStreamCmd): a
command ::tcl::zlib::streamcmd_N that compresses (compress, deflate, gzip)
or decompresses (decompress, inflate, gunzip) data piece by piece, with the
subcommands add, checksum, close, eof, finalize, flush, fullflush, get,
header, put and reset.
"""

import zlib

import rqs.tcl.zlib_codec as Z
from rqs.tcl.cmdargs import get_index, index_error, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.values import make_list, to_int, to_str

MODES = ["compress", "decompress", "deflate", "gunzip", "gzip", "inflate"]
_FORMAT = {"compress": "zlib", "decompress": "zlib", "deflate": "raw", "inflate": "raw",
           "gzip": "gzip", "gunzip": "gzip"}
# the creation options of each mode, as Tcl lists them
_OPTIONS = {"compress": ["-dictionary", "-level"], "deflate": ["-dictionary", "-level"],
            "gzip": ["-header", "-level"], "decompress": ["-dictionary"],
            "inflate": ["-dictionary"], "gunzip": []}
SUBCOMMANDS = ["add", "checksum", "close", "eof", "finalize", "flush", "fullflush", "get",
               "header", "put", "reset"]
_FLUSH = {"-flush": zlib.Z_SYNC_FLUSH, "-fullflush": zlib.Z_FULL_FLUSH,
          "-finalize": zlib.Z_FINISH}
_PUT_OPTIONS = ["-dictionary", "-finalize", "-flush", "-fullflush"]


class Stream:
    def __init__(self, mode, level, header, dictionary):
        self.mode = mode
        self.fmt = _FORMAT[mode]
        self.compressing = mode in ("compress", "deflate", "gzip")
        self.level, self.header, self.dictionary = level, header, dictionary
        self.reset()

    def reset(self):
        self.out = b""          # output not yet taken by get
        self.inbuf = b""        # input not yet decompressed
        self.eof = False
        self.finished = False   # a compressing stream after -finalize
        self.seen = b""         # a gunzip stream's first bytes, for its header
        self.check = zlib.crc32(b"") if self.fmt == "gzip" else zlib.adler32(b"")
        extra = {"zdict": self.dictionary} if self.dictionary else {}
        if not self.compressing:
            self.z = zlib.decompressobj(Z.WBITS[self.fmt], **extra)
        elif self.fmt == "gzip" and self.header is not None:
            # Python's zlib cannot set a gzip header: write it, then raw deflate
            self.z = Z.compressor("raw", self.level)
            self.out = Z.header_from_dict(self.header, self.level)
            self.size = 0
        else:
            self.z = zlib.compressobj(self.level, zlib.DEFLATED, Z.WBITS[self.fmt], 9, **extra)

    def _sum(self, data):
        if self.fmt == "gzip":
            self.check = zlib.crc32(data, self.check)
        elif self.fmt == "zlib":
            self.check = zlib.adler32(data, self.check)

    def put(self, data, flush):
        if not self.compressing:
            if self.eof:
                raise TclError("already past compressed stream end", "TCL ZLIB STATE")
            self.inbuf += data
            if self.fmt == "gzip" and len(self.seen) < 1024:
                self.seen += data
            return
        if self.finished:
            raise Z.zlib_error(-2)
        if not data and flush in (zlib.Z_SYNC_FLUSH, zlib.Z_FULL_FLUSH):
            return      # Tcl flushes nothing when there is no new data
        self._sum(data)
        out = self.z.compress(data)
        if flush is not None:
            out += self.z.flush(flush)
        if self.header is not None and self.fmt == "gzip":
            self.size += len(data)
            if flush == zlib.Z_FINISH:
                out += (self.check & 0xFFFFFFFF).to_bytes(4, "little") + \
                    (self.size & 0xFFFFFFFF).to_bytes(4, "little")
        if flush == zlib.Z_FINISH:
            self.finished = True
        self.out += out

    def get(self, count):
        if self.compressing:
            n = len(self.out) if count < 0 else count
            data, self.out = self.out[:n], self.out[n:]
            return data
        if self.eof:
            data = self.out[:count] if count >= 0 else self.out
            self.out = self.out[len(data):]
            return data
        try:
            data = self.z.decompress(self.inbuf, max(count, 0))
        except zlib.error as e:
            raise Z.zlib_error(Z.error_code_of(e)) from None
        self.inbuf = self.z.unconsumed_tail
        if self.z.eof:
            self.eof = True
            self.inbuf = b""
        self._sum(data)
        return data

    def header_dict(self):
        if self.mode != "gunzip":
            raise TclError("only gunzip streams can produce header information",
                           "TCL ZLIB BADOP")
        return make_list([x for kv in (Z.parse_header(self.seen) or {}).items() for x in kv])


def _counter(interp):
    n = interp.assoc.get("zlib streams", 0) + 1
    interp.assoc["zlib streams"] = n
    return n


def create(interp, argv):
    """zlib stream mode ?-option value ...?: the new stream's command name."""
    usage = "zlib stream mode ?-option value...?"
    if len(argv) < 3 or len(argv) % 2 == 0:
        raise wrong_args(usage)
    mode = get_index(to_str(argv[2]), MODES, "mode")
    allowed = _OPTIONS[mode]
    level, header, dictionary = -1, None, None
    for i in range(3, len(argv), 2):
        word = to_str(argv[i])
        if not allowed:
            raise TclError(f'bad option "{word}": no valid options',
                           f"TCL LOOKUP INDEX option {word}")
        opt = get_index(word, allowed, "option")
        if opt == "-level":
            level = Z.check_level(argv[i + 1])
        elif opt == "-header":
            header = argv[i + 1]
        else:
            dictionary = Z.to_bytes(argv[i + 1])
    stream = Stream(mode, level, header, dictionary)
    name = f"::tcl::zlib::streamcmd_{_counter(interp)}"
    interp.add_command(name, lambda interp, a: _stream_command(interp, a, stream, name))
    return name


def _put_args(argv, usage):
    """(data, flush mode) of `put|add ?-flag? ?-dictionary d? data`."""
    if len(argv) < 3:
        raise wrong_args(usage)
    flush = None
    i = 2
    while i < len(argv) - 1:
        word = to_str(argv[i])
        opt = get_index(word, _PUT_OPTIONS, "option")
        if opt == "-dictionary":
            i += 2
            continue
        if flush is not None:
            raise TclError('"-flush", "-fullflush" and "-finalize" options are mutually '
                           "exclusive")
        flush = _FLUSH[opt]
        i += 1
    if i != len(argv) - 1:
        raise wrong_args(usage)
    return Z.to_bytes(argv[-1]), flush


def _stream_command(interp, argv, stream, name):
    if len(argv) < 2:
        raise wrong_args(f"{name} option data ?...?")
    sub = get_index(to_str(argv[1]), SUBCOMMANDS, "option")

    def no_more_args():
        if len(argv) != 2:
            raise wrong_args(f"{name} {sub}")

    if sub in ("put", "add"):
        data, flush = _put_args(argv, f"{name} {sub} ?-option value...? data")
        stream.put(data, flush)
        return Z.from_bytes(stream.get(-1)) if sub == "add" else ""
    if sub in ("flush", "fullflush", "finalize"):
        no_more_args()
        stream.put(b"", _FLUSH["-" + sub])
        return ""
    if sub == "get":
        if len(argv) > 3:
            raise wrong_args(f"{name} get ?count?")
        count = to_int(argv[2]) if len(argv) == 3 else -1
        return Z.from_bytes(stream.get(count))
    no_more_args()
    if sub == "checksum":
        return stream.check & 0xFFFFFFFF
    if sub == "eof":
        return 1 if stream.eof else 0
    if sub == "header":
        return stream.header_dict()
    if sub == "reset":
        stream.reset()
        return ""
    if sub == "close":
        cmd = interp.lookup_command(name)
        if cmd is not None:
            interp.delete_command(cmd)
        return ""
    raise index_error(sub, SUBCOMMANDS)
