"""Channel commands: puts gets read open close flush eof seek tell
fconfigure fcopy chan encoding.

Channels are in rqs.tcl.channels.  Results and error messages follow tclsh
8.6 on Linux (POSIX error texts in lower case, as Tcl_PosixError gives them).
"""

import rqs.tcl.chan_events as chan_events
import rqs.tcl.chan_pipe as chan_pipe
from rqs.tcl.channels import (FileChannel, channel_table, get_channel, open_file, open_pipeline,
                              posix_message, posix_errorcode, python_encoding,
                              system_encoding, _TRANSLATIONS)
from rqs.tcl.cmd_clock import queue_idle
from rqs.tcl.cmdargs import get_index, make_ensemble, prefix_matches, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.paths import native_path
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import (join_list, make_list, str_list, to_bool, to_c_int, to_int, to_str,
                             too_large)


def cmd_puts(interp, argv):
    """puts ?-nonewline? ?channelId? string"""
    n = len(argv)
    newline = True
    if n == 2:
        chan_name, text = "stdout", argv[1]
    elif n == 3:
        first = to_str(argv[1])
        if first == "-nonewline":
            newline = False
            chan_name, text = "stdout", argv[2]
        else:
            chan_name, text = first, argv[2]
    elif n == 4:
        first = to_str(argv[1])
        if first == "-nonewline":
            chan_name = to_str(argv[2])
        elif to_str(argv[3]) == "nonewline":
            chan_name = first
        else:
            raise wrong_args("puts ?-nonewline? ?channelId? string")
        newline = False
        text = argv[3] if first == "-nonewline" else argv[2]
    else:
        raise wrong_args("puts ?-nonewline? ?channelId? string")
    chan = get_channel(interp, chan_name)
    s = to_str(text)
    chan.write(s + "\n" if newline else s)
    return None


def cmd_gets(interp, argv):
    """gets channelId ?varName?"""
    if len(argv) not in (2, 3):
        raise wrong_args("gets channelId ?varName?")
    chan = get_channel(interp, to_str(argv[1]))
    line = chan.gets()
    if len(argv) == 3:
        interp.set_value(to_str(argv[2]), "" if line is None else line)
        return -1 if line is None else len(line)
    return "" if line is None else line


def cmd_read(interp, argv):
    """read ?-nonewline? channelId | read channelId numChars"""
    usage = ('wrong # args: should be "read channelId ?numChars?" or '
             '"read ?-nonewline? channelId"')
    args = [to_str(a) for a in argv[1:]]
    nonewline = False
    if args and args[0] == "-nonewline":
        nonewline = True
        args = args[1:]
        if len(args) != 1:
            raise TclError(usage, "TCL WRONGARGS")
    if len(args) not in (1, 2):
        raise TclError(usage, "TCL WRONGARGS")
    chan = get_channel(interp, args[0])
    count = None
    if len(args) == 2:
        try:
            count = to_int(args[1])
        except TclError:
            count = -1
        if count < 0:
            raise TclError(f'expected non-negative integer but got "{args[1]}"',
                           "TCL VALUE NUMBER")
    data = chan.read(count)
    if nonewline and data.endswith("\n"):
        data = data[:-1]
    return data


def cmd_open(interp, argv):
    """open fileName ?access? ?permissions?"""
    if len(argv) not in (2, 3, 4):
        raise wrong_args("open fileName ?access? ?permissions?")
    path = to_str(argv[1])
    access = to_str(argv[2]) if len(argv) > 2 else "r"
    perms = to_c_int(argv[3]) if len(argv) > 3 else 0o666       # Tcl_GetInt
    if path.startswith("|"):
        return open_pipeline(interp, str_list(path[1:]), access, str_list)
    if "\0" in path:
        raise TclError(f'couldn\'t open "{path}": filename is invalid on this platform',
                       "POSIX EINVAL {invalid argument}")
    return open_file(interp, native_path(path), access, perms, str_list)


def cmd_close(interp, argv):
    """close channelId ?direction?"""
    if len(argv) not in (2, 3):
        raise wrong_args("close channelId ?direction?")
    name = to_str(argv[1])
    table = channel_table(interp)
    chan = table.get(name)
    if len(argv) == 3:
        side = get_index(to_str(argv[2]), ["read", "write"], "direction")
        attr = "readable" if side == "read" else "writable"
        if not (chan.readable and chan.writable):
            if getattr(chan, attr):
                pass            # closing the only side closes the channel
            else:
                raise TclError(f"Half-close of {side}-side not possible, side not "
                               "opened or already closed")
        else:
            if hasattr(chan, "close_side"):
                chan.close_side(side)
            else:
                if side == "write":
                    chan.flush()
                setattr(chan, attr, False)
            return None
    table.remove(name)
    if getattr(chan, "shares", 0):
        # shared with another interpreter (interp share): that one keeps it open
        chan.shares -= 1
        return None
    try:
        chan.close()
    except OSError as e:
        raise TclError(f'error closing "{name}": {posix_message(e)}', posix_errorcode(e))
    return None


def cmd_flush(interp, argv):
    """flush channelId"""
    if len(argv) != 2:
        raise wrong_args("flush channelId")
    chan = get_channel(interp, to_str(argv[1]))
    if not chan.writable:
        raise TclError(f'channel "{chan.name}" wasn\'t opened for writing')
    if isinstance(chan, FileChannel):
        chan.flush("flushing")
    else:
        chan.flush()
    return None


def cmd_eof(interp, argv):
    """eof channelId"""
    if len(argv) != 2:
        raise wrong_args("eof channelId")
    return 1 if get_channel(interp, to_str(argv[1])).eof() else 0


def cmd_seek(interp, argv):
    """seek channelId offset ?origin?"""
    if len(argv) not in (3, 4):
        raise wrong_args("seek channelId offset ?origin?")
    chan = get_channel(interp, to_str(argv[1]))
    offset = to_int(argv[2])
    # a Tcl wide integer: 64 bits of magnitude, wrapped to signed
    if not -0xFFFFFFFFFFFFFFFF <= offset <= 0xFFFFFFFFFFFFFFFF:
        raise too_large()
    offset = ((offset + (1 << 63)) & ((1 << 64) - 1)) - (1 << 63)
    origin = "start"
    if len(argv) == 4:
        origin = get_index(to_str(argv[3]), ["start", "current", "end"], "origin")
    chan.seek(offset, origin)
    return None


def cmd_tell(interp, argv):
    """tell channelId"""
    if len(argv) != 2:
        raise wrong_args("tell channelId")
    return get_channel(interp, to_str(argv[1])).tell()


_FCONFIG_OPTIONS = ["-blocking", "-buffering", "-buffersize", "-encoding", "-eofchar",
                    "-translation"]


def _fconfigure_get(chan, opt, alone=False):
    """An option's value: in the listing of all, or `alone` (the one asked for)."""
    if opt == "-blocking":
        return 1 if chan.blocking else 0
    if opt == "-buffering":
        return chan.buffering
    if opt == "-buffersize":
        return chan.buffersize
    if opt == "-encoding":
        return chan.encoding
    if opt == "-eofchar":
        v = chan.eofchar_value()
        if isinstance(v, list):
            return make_list(v)
        # asked alone, one direction's is the list of its character ("{}" for none),
        # as Tcl appends it to an empty result (TclGetChannelOption)
        return make_list([v]) if alone else v
    v = chan.translation_value()
    return make_list(v) if isinstance(v, list) else v


def _fconfigure_set(chan, opt, value):
    s = to_str(value)
    if opt == "-blocking":
        try:
            chan.blocking = to_bool(value)
        except TclError as e:           # Tcl_GetBoolean's errorCode
            e.errorcode = "TCL VALUE BOOLEAN"
            raise
    elif opt == "-buffering":
        if s not in ("full", "line", "none"):
            raise TclError("bad value for -buffering: must be one of full, line, or none")
        chan.buffering = s
    elif opt == "-buffersize":
        size = to_c_int(value)          # Tcl_GetInt
        if 1 <= size <= 1 << 20:
            chan.buffersize = size
    elif opt == "-encoding":
        if s == "":
            s = "binary"
        python_encoding(s)
        chan.encoding = s
        chan.decoder = None
    elif opt == "-eofchar":
        items = str_list(value)
        chan.eofchar = items[0] if items else ""
    else:
        items = str_list(value)
        if len(items) not in (1, 2):
            raise TclError("bad value for -translation: must be a one or two element list")
        for t in items:
            if t not in _TRANSLATIONS:
                raise TclError("bad value for -translation: must be one of auto, binary, "
                               "cr, lf, crlf, or platform")
        items = ["lf" if t == "platform" else t for t in items]
        tin, tout = items[0], items[-1]
        if tout == "auto":
            tout = "lf"
        if "binary" in items:
            chan.encoding = "binary"
        if chan.readable:
            chan.in_translation = tin
        if chan.writable:
            chan.out_translation = "lf" if tout == "binary" else tout
        if chan.readable and tin == "binary":
            chan.in_translation = "lf"
    return None


def cmd_fconfigure(interp, argv):
    """fconfigure channelId ?-option? ?-option value ...?"""
    if len(argv) < 2:
        raise wrong_args("fconfigure channelId ?-option value ...?")
    chan = get_channel(interp, to_str(argv[1]))
    # a channel kind's own read-only options (a socket's -peername ...: rqs.tcl.cmd_socket)
    extra = chan.extra_options() if hasattr(chan, "extra_options") else {}
    if len(argv) == 2:
        out = []
        for opt in _FCONFIG_OPTIONS:
            out += [opt, _fconfigure_get(chan, opt)]
        return make_list(out + [x for kv in extra.items() for x in kv])
    if len(argv) == 3:
        if to_str(argv[2]) in extra:
            return extra[to_str(argv[2])]
        return _fconfigure_get(chan, _fconfig_option(to_str(argv[2])), True)
    if len(argv) % 2:
        raise TclError(f'value for "{to_str(argv[-1])}" missing')
    for k in range(2, len(argv), 2):
        _fconfigure_set(chan, _fconfig_option(to_str(argv[k])), argv[k + 1])
    return None


def _fconfig_option(word):
    # tclsh: a prefix of two characters or more; its own wording, no errorcode
    hits = prefix_matches(word, _FCONFIG_OPTIONS) if len(word) > 1 else []
    if len(hits) == 1:
        return hits[0]
    raise TclError(f'bad option "{word}": should be one of -blocking, -buffering, '
                   "-buffersize, -encoding, -eofchar, or -translation")


def cmd_fcopy(interp, argv):
    """fcopy input output ?-size size? ?-command callback?

    The copy is done at once; with -command the callback is queued as an
    idle event with the byte count, as the event loop would report it."""
    usage = "fcopy input output ?-size size? ?-command callback?"
    if len(argv) < 3 or len(argv) % 2 == 0:
        raise wrong_args(usage)
    src = get_channel(interp, to_str(argv[1]))
    dst = get_channel(interp, to_str(argv[2]))
    size = None
    callback = None
    for k in range(3, len(argv), 2):
        opt = get_index(to_str(argv[k]), ["-command", "-size"], "option")
        if opt == "-size":
            size = to_int(argv[k + 1])
            if size < 0:
                size = None
        else:
            callback = to_str(argv[k + 1])
    if not src.readable:
        raise TclError(f'channel "{src.name}" wasn\'t opened for reading')
    if not dst.writable:
        raise TclError(f'channel "{dst.name}" wasn\'t opened for writing')
    data = src.read(size)
    dst.write(data)
    count = len(data.encode(python_encoding(dst.encoding), "rqs-tcl")) \
        if dst.encoding != "binary" else len(data)
    if callback is not None:
        queue_idle(interp, join_list([callback, str(count)]))
        return None
    return count


def channel_names(usage):
    """`chan names ?pattern?` / `file channels ?pattern?`: the open channels."""
    def names_command(interp, argv):
        if len(argv) > 3:
            raise wrong_args(usage)
        names = list(channel_table(interp).channels)
        if len(argv) == 3:
            pat = to_str(argv[2])
            names = [n for n in names if string_match(pat, n)]
        return make_list(names)
    return names_command


def _chan_blocked(interp, argv):
    if len(argv) != 3:
        raise wrong_args("chan blocked channelId")
    chan = get_channel(interp, to_str(argv[2]))
    return 1 if getattr(chan, "blocked", False) else 0     # (a non-blocking socket's read)


def _chan_pending(interp, argv):
    if len(argv) != 4:
        raise wrong_args("chan pending mode channelId")
    mode = get_index(to_str(argv[2]), ["input", "output"], "mode")
    chan = get_channel(interp, to_str(argv[3]))
    if mode == "input":
        return len(chan.text) if chan.readable else -1
    return len(getattr(chan, "wbuf", b"")) if chan.writable else -1


def _chan_truncate(interp, argv):
    if len(argv) not in (3, 4):
        raise wrong_args("chan truncate channelId ?length?")
    chan = get_channel(interp, to_str(argv[2]))
    raw = getattr(chan, "raw", None)
    if raw is None or not hasattr(raw, "truncate") or not chan.writable:
        raise TclError(f'error during truncate on "{chan.name}": invalid argument',
                       "POSIX EINVAL {invalid argument}")
    chan.flush()
    length = to_int(argv[3]) if len(argv) == 4 else chan.tell()
    raw.truncate(length)
    return None


def _chan_unsupported(name):
    def sub(interp, argv):
        raise TclError(f"chan {name} is not supported by rqs (it needs the event loop or "
                       "reflected channels)")
    return sub


def _same_as(name, func):
    """`chan NAME ...` is the command NAME with the same arguments."""
    def sub(interp, argv):
        return func(interp, [name] + list(argv[2:]))
    return sub


# chan: the subcommands that need no event loop or reflected channels
cmd_chan = make_ensemble("chan", {
    "blocked": _chan_blocked, "close": _same_as("close", cmd_close),
    "configure": _same_as("configure", cmd_fconfigure), "copy": _same_as("copy", cmd_fcopy),
    "create": _chan_unsupported("create"), "eof": _same_as("eof", cmd_eof),
    "event": chan_events.chan_event, "flush": _same_as("flush", cmd_flush),
    "gets": _same_as("gets", cmd_gets), "names": channel_names("chan names ?pattern?"),
    "pending": _chan_pending, "pipe": chan_pipe.chan_pipe, "pop": _chan_unsupported("pop"),
    "postevent": _chan_unsupported("postevent"), "push": _chan_unsupported("push"),
    "puts": _same_as("puts", cmd_puts), "read": _same_as("read", cmd_read),
    "seek": _same_as("seek", cmd_seek), "tell": _same_as("tell", cmd_tell),
    "truncate": _chan_truncate,
})


_TCL_ENCODINGS = ["ascii", "binary", "cp1252", "cp437", "identity", "iso8859-1",
                  "iso8859-15", "iso8859-2", "unicode", "utf-16", "utf-16be", "utf-16le",
                  "utf-8"]


def _convert(direction):
    """encoding convertto|convertfrom ?encoding? data: binary strings are
    represented as Tcl does, one character per byte."""
    def sub(interp, argv):
        if len(argv) not in (3, 4):
            raise wrong_args(f"encoding {direction} ?encoding? data")
        name = to_str(argv[2]) if len(argv) == 4 else system_encoding()
        codec = python_encoding(name)
        data = to_str(argv[-1])
        if name in ("binary", "identity"):
            return data
        if direction == "convertto":
            return data.encode(codec, "rqs-tcl").decode("latin-1")
        raw = data.encode("latin-1", "replace")
        return raw.decode(codec, "rqs-tcl")
    return sub


def _encoding_system(interp, argv):
    if len(argv) == 3:
        python_encoding(to_str(argv[2]))
        return None
    return system_encoding()


cmd_encoding = make_ensemble("encoding", {
    "convertfrom": _convert("convertfrom"), "convertto": _convert("convertto"),
    "dirs": lambda interp, argv: make_list([]),
    "names": lambda interp, argv: make_list(list(_TCL_ENCODINGS)),
    "system": _encoding_system,
})


COMMANDS = {
    "chan": cmd_chan, "fcopy": cmd_fcopy, "encoding": cmd_encoding, "puts": cmd_puts,
    "gets": cmd_gets, "read": cmd_read, "open": cmd_open, "close": cmd_close,
    "flush": cmd_flush, "eof": cmd_eof, "seek": cmd_seek, "tell": cmd_tell,
    "fconfigure": cmd_fconfigure,
}
