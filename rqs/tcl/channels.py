"""Tcl channels: stdin, stdout, stderr and files, per interpreter.

The table lives in `interp.assoc["rqs.tcl.channels"]` (`channel_table(interp)`).
File channels are named `file3`, `file4`, ... taking the lowest free number
as tclsh does (its names are file descriptor numbers).

A file channel reads raw bytes, decodes them with its encoding and applies its
input translation (auto: CR LF and CR become LF) into a text buffer; output is
translated (`crlf`, `cr`), encoded and buffered (`-buffering full|line|none`,
4096 bytes).  The standard channels write to `interp.stdout` / `interp.stderr`
(text files the tests may swap) and read `interp.stdin` (or sys.stdin).

Pending output is flushed by `flush`, `close`, a seek, and at interpreter exit
(a finalizer on the table), as Tcl flushes its channels when it exits.
"""

import codecs
import errno
import io
import os
import sys
import weakref

from rqs.tcl.errors import TclError
from rqs.tcl.values import join_list

_ASSOC_KEY = "rqs.tcl.channels"

# Tcl_ErrnoMsg texts for the errors file commands meet most.
_ERRNO_TEXT = {
    errno.ENOENT: "no such file or directory",
    errno.EACCES: "permission denied",
    errno.EPERM: "not owner",
    errno.EEXIST: "file already exists",
    errno.EISDIR: "illegal operation on a directory",
    errno.ENOTDIR: "not a directory",
    errno.ENOTEMPTY: "directory not empty",
    errno.EROFS: "read-only file system",
    errno.ENOSPC: "no space left on device",
    errno.EFBIG: "file too large",
    errno.EPIPE: "broken pipe",
    errno.EBADF: "bad file number",
    errno.ESPIPE: "invalid seek",
    errno.EINVAL: "invalid argument",
    errno.EXDEV: "cross-domain link",
    errno.ELOOP: "too many levels of symbolic links",
    errno.ENAMETOOLONG: "file name too long",
}


def posix_message(exc):
    """The lower-case message Tcl gives for an OSError."""
    code = exc.errno
    if code in _ERRNO_TEXT:
        return _ERRNO_TEXT[code]
    return (exc.strerror or str(exc)).lower()


def posix_errorcode(exc):
    name = errno.errorcode.get(exc.errno, "EUNKNOWN")
    return f"POSIX {name} {{{posix_message(exc)}}}"


# Encodings: Tcl names -> Python codec names.
_ENCODINGS = {
    "utf-8": "utf-8", "iso8859-1": "latin-1", "ascii": "ascii", "binary": "latin-1",
    "unicode": "utf-16-le", "utf-16": "utf-16", "cp1252": "cp1252",
    "iso8859-15": "iso8859-15", "iso8859-2": "iso8859-2", "cp437": "cp437",
    "identity": "latin-1", "utf-16le": "utf-16-le", "utf-16be": "utf-16-be",
}


def _tcl_lenient(err):
    """Errors as Tcl 8.6's UTF-8 codec has them. Decoding: C0 80 is NUL (Tcl's
    own form of it), ED A0-BF xx a lone surrogate, any other bad byte stands
    for itself (Latin-1). Encoding: a lone surrogate goes out as its three
    UTF-8 bytes, a character the encoding lacks as '?'."""
    data, k = err.object, err.start
    if isinstance(err, UnicodeDecodeError):
        if "utf" in err.encoding and "8" in err.encoding:
            if data[k:k + 2] == b"\xc0\x80":
                return "\0", k + 2
            if (data[k] == 0xED and k + 2 < len(data) and 0xA0 <= data[k + 1] <= 0xBF
                    and 0x80 <= data[k + 2] <= 0xBF):
                return data[k:k + 3].decode("utf-8", "surrogatepass"), k + 3
        return chr(data[k]), k + 1
    if "utf" in err.encoding and "8" in err.encoding:
        return data[k:err.end].encode("utf-8", "surrogatepass"), err.end
    return "?" * (err.end - err.start), err.end


codecs.register_error("rqs-tcl", _tcl_lenient)


def python_encoding(name):
    """The Python codec for a Tcl encoding name; raises 'unknown encoding'."""
    codec = _ENCODINGS.get(name)
    if codec is None:
        raise TclError(f'unknown encoding "{name}"',
                       join_list(["TCL", "LOOKUP", "ENCODING", name]))
    return codec


# Stands for a data LF inside buffered input in cr/crlf translation.
_DATA_LF = "\ufdd0"

_system_encoding = None


def python_codec(tcl_name):
    """The Python codec for a Tcl encoding name (names Python knows pass through)."""
    return _ENCODINGS.get(tcl_name, tcl_name)


def system_encoding():
    """Tcl's system encoding, from the locale as tclsh derives it: utf-8 for
    a UTF-8 locale, iso8859-1 for the C/POSIX locale or an unset one."""
    global _system_encoding
    if _system_encoding is None:
        value = ""
        for var in ("LC_ALL", "LC_CTYPE", "LANG"):
            value = os.environ.get(var, "")
            if value:
                break
        text = value.lower().replace("-", "")
        _system_encoding = "utf-8" if "utf8" in text else "iso8859-1"
    return _system_encoding


_TRANSLATIONS = ("auto", "binary", "cr", "lf", "crlf", "platform")


class Channel:
    """A channel.  Subclasses implement the raw byte or text transport."""

    def __init__(self, name, readable, writable):
        self.name = name
        self.readable = readable
        self.writable = writable
        self.buffering = "full"
        self.buffersize = 4096
        self.encoding = system_encoding()
        self.blocking = True
        self.in_translation = "auto"
        self.out_translation = "lf"
        self.eofchar = ""
        self.at_eof = False
        self.text = ""              # decoded, translated input not yet read
        self.pending_cr = False     # a CR at a chunk end, waiting for a LF

    # -- output ---------------------------------------------------------
    def write(self, s):
        if not self.writable:
            raise TclError(f'channel "{self.name}" wasn\'t opened for writing')
        if self.out_translation == "crlf":
            s = s.replace("\n", "\r\n")
        elif self.out_translation == "cr":
            s = s.replace("\n", "\r")
        self._write_text(s)

    def _write_text(self, s):
        raise NotImplementedError

    def flush(self):
        pass

    # -- input ----------------------------------------------------------
    def _check_readable(self):
        if not self.readable:
            raise TclError(f'channel "{self.name}" wasn\'t opened for reading')

    def _translate(self, s, final):
        """Apply the input translation to freshly decoded text."""
        mode = self.in_translation
        if mode in ("lf", "binary"):
            return s
        if self.pending_cr:
            s = "\r" + s
            self.pending_cr = False
        if mode in ("auto", "crlf") and s.endswith("\r") and not final:
            self.pending_cr = True
            s = s[:-1]
        if mode == "auto":
            return s.replace("\r\n", "\n").replace("\r", "\n")
        # In cr and crlf modes a bare LF is data, not a line end: keep it as
        # a placeholder until the text leaves the channel.
        if mode == "crlf":
            return "\n".join(part.replace("\n", _DATA_LF) for part in s.split("\r\n"))
        return s.replace("\n", _DATA_LF).replace("\r", "\n")

    def _fill(self):
        """Read more input into self.text; return False at end of file."""
        raise NotImplementedError

    def gets(self):
        """One line without its terminator, or None at end of file."""
        self._check_readable()
        start = 0
        while True:
            k = self.text.find("\n", start)
            if k >= 0:
                line = self.text[:k]
                self.text = self.text[k + 1:]
                return line.replace(_DATA_LF, "\n")
            start = len(self.text)
            if not self._fill():
                self.at_eof = True
                if self.text:
                    line, self.text = self.text, ""
                    return line.replace(_DATA_LF, "\n")
                return None

    def read(self, count=None):
        """Up to `count` characters (all remaining when None)."""
        self._check_readable()
        if count is None:
            while self._fill():
                pass
            self.at_eof = True
            data, self.text = self.text, ""
            return data.replace(_DATA_LF, "\n")
        while len(self.text) < count:
            if not self._fill():
                self.at_eof = True
                break
        data, self.text = self.text[:count], self.text[count:]
        return data.replace(_DATA_LF, "\n")

    def eof(self):
        return self.at_eof

    def seek(self, offset, origin):
        raise TclError(f'error during seek on "{self.name}": invalid argument',
                       "POSIX EINVAL {invalid argument}")

    def tell(self):
        return -1

    def close(self):
        self.flush()

    # -- configuration --------------------------------------------------
    def translation_value(self):
        if self.readable and self.writable:
            return [self.in_translation, self.out_translation]
        return self.in_translation if self.readable else self.out_translation

    def eofchar_value(self):
        if self.readable and self.writable:
            return [self.eofchar, self.eofchar]
        return self.eofchar


class FileChannel(Channel):
    """A channel on an open file descriptor."""

    def __init__(self, name, fd, readable, writable, path):
        super().__init__(name, readable, writable)
        try:
            self.raw = io.FileIO(fd, "r+" if readable and writable else
                                 ("r" if readable else "w"), closefd=True)
        except IsADirectoryError:
            # POSIX lets a directory be opened read-only; reading it fails later.
            self.raw = _DirectoryRaw(fd)
        self.path = path
        self.wbuf = bytearray()
        self.decoder = None

    def _codec(self):
        return python_encoding(self.encoding)

    def _write_text(self, s):
        self.wbuf += s.encode(self._codec(), "rqs-tcl")
        if self.buffering == "none" or len(self.wbuf) >= self.buffersize or \
                (self.buffering == "line" and "\n" in s):
            self.flush()

    def flush(self, doing="writing"):
        """Write the buffered output; `doing` words the error as Tcl does for the
        command that flushed (puts: writing, flush: flushing, close: no prefix)."""
        if self.wbuf:
            data = bytes(self.wbuf)
            self.wbuf.clear()
            try:
                _write_all(self.raw, data)
            except OSError as e:
                prefix = f'error {doing} "{self.name}": ' if doing else ""
                raise TclError(prefix + posix_message(e), posix_errorcode(e)) from None

    def _fill(self):
        self.flush()
        if self.decoder is None:
            self.decoder = codecs.getincrementaldecoder(self._codec())("rqs-tcl")
        try:
            chunk = self.raw.read(self.buffersize)
        except OSError as e:
            raise TclError(f'error reading "{self.name}": {posix_message(e)}',
                           posix_errorcode(e)) from None
        final = not chunk
        decoded = self.decoder.decode(chunk or b"", final)
        self.text += self._translate(decoded, final)
        return not final

    def _reset_input(self):
        self.text = ""
        self.pending_cr = False
        self.decoder = None
        self.at_eof = False

    def seek(self, offset, origin):
        self.flush()
        whence = {"start": 0, "current": 1, "end": 2}[origin]
        if whence == 1:
            offset = self.tell() + offset
            whence = 0
        try:
            self.raw.seek(offset, whence)
        except OSError as e:
            raise TclError(f'error during seek on "{self.name}": {posix_message(e)}',
                           posix_errorcode(e)) from None
        self._reset_input()

    def tell(self):
        try:
            pos = self.raw.tell()
        except OSError:
            return -1
        if self.text or self.pending_cr:
            # Approximate: the buffered text re-encoded (exact unless CRs were dropped).
            pos -= len(self.text.encode(self._codec(), "rqs-tcl")) + self.pending_cr
        return pos + len(self.wbuf)

    def close(self):
        try:
            self.flush(doing="")
        finally:
            self.raw.close()


def _write_all(raw, data):
    """Write all of `data` or raise: a short write (a nearly full disk, a file
    size limit) is retried with the rest, so the call that cannot go on
    reports the system's error instead of the bytes being dropped."""
    view = memoryview(data)
    while view:
        n = raw.write(view)
        if n is None:           # a non-blocking descriptor that is full
            raise OSError(errno.EAGAIN, os.strerror(errno.EAGAIN))
        if n == 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        view = view[n:]


class _DirectoryRaw:
    """The raw side of a channel opened on a directory (as tclsh allows)."""

    def __init__(self, fd):
        self.fd = fd

    def read(self, n):
        raise IsADirectoryError(errno.EISDIR, "is a directory")

    write = read

    def seek(self, offset, whence):
        return 0

    def tell(self):
        return 0

    def close(self):
        os.close(self.fd)


class PipeChannel(FileChannel):
    """A command pipeline opened with `open "|cmd ..."`: reads the last
    process's output and/or writes the first one's input.  Closing waits for
    the processes; a failure becomes tclsh's "child process exited
    abnormally" error."""

    def __init__(self, name, procs, readable, writable):
        Channel.__init__(self, name, readable, writable)
        self.procs = procs
        self.path = ""
        self.wbuf = bytearray()
        self.decoder = None
        self.raw = procs[-1].stdout if readable else None
        self.wraw = procs[0].stdin if writable else None

    def flush(self, doing="writing"):
        if self.wbuf and self.wraw is not None:
            data = bytes(self.wbuf)
            self.wbuf.clear()
            try:
                self.wraw.write(data)
                self.wraw.flush()
            except OSError as e:
                raise TclError(f'error {doing or "writing"} "{self.name}": {posix_message(e)}',
                               posix_errorcode(e)) from None

    def _fill(self):
        if self.raw is None:
            return False
        return super()._fill()

    def seek(self, offset, origin):
        raise TclError(f'error during seek on "{self.name}": invalid argument',
                       "POSIX EINVAL {invalid argument}")

    def tell(self):
        return -1

    def close_side(self, side):
        if side == "write" and self.wraw is not None:
            self.flush()
            self.wraw.close()
            self.wraw = None
            self.writable = False

    def close(self):
        try:
            self.flush()
        finally:
            if self.wraw is not None:
                self.wraw.close()
            for p in self.procs:
                p.wait()
            if self.raw is not None:
                self.raw.close()
        for p in self.procs:
            code = p.returncode
            if code > 0:
                raise TclError("child process exited abnormally",
                               f"CHILDSTATUS {p.pid} {code}")
            if code < 0:
                raise TclError("child killed", f"CHILDKILLED {p.pid} SIG{-code}")


class StdChannel(Channel):
    """stdin, stdout or stderr: text streams looked up on the interpreter."""

    def __init__(self, interp, name):
        super().__init__(name, name == "stdin", name != "stdin")
        self._interp = weakref.ref(interp)
        self.buffering = {"stdin": "line", "stdout": "line", "stderr": "none"}[name]
        if name == "stdin":
            self.in_translation = "auto"

    def _stream(self):
        interp = self._interp()
        stream = getattr(interp, self.name, None) if interp is not None else None
        if stream is None:
            stream = getattr(sys, self.name)
        return stream

    def _write_text(self, s):
        stream = self._stream()
        if stream is None:  # the process started with this descriptor closed
            return
        try:
            self._write_to(stream, s)
        except OSError as e:
            raise self._write_error(e) from None

    def _write_to(self, stream, s):
        codec = python_encoding(self.encoding)
        raw = getattr(stream, "buffer", None)
        stream_codec = (getattr(stream, "encoding", None) or "utf-8").lower().replace("_", "-")
        if raw is not None and codecs.lookup(stream_codec).name != codecs.lookup(codec).name:
            # the channel's encoding differs from the stream's: write bytes
            stream.flush()
            raw.write(s.encode(codec, "rqs-tcl"))
            if self.buffering != "full":
                raw.flush()
            return
        try:
            stream.write(s)
        except UnicodeEncodeError:
            if raw is None:
                raise
            # a lone surrogate (from invalid UTF-8 in a script): the bytes Tcl writes
            stream.flush()
            raw.write(s.encode(codec, "rqs-tcl"))
        if self.buffering == "none" or (self.buffering == "line" and "\n" in s):
            stream.flush()

    def _write_error(self, e):
        """Tcl's `error writing "stdout": broken pipe`; what could not be written is dropped."""
        stream = self._stream()
        try:
            # Point the descriptor at /dev/null so Python's own flush at exit is quiet.
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, stream.fileno())
            os.close(devnull)
        except (OSError, ValueError, AttributeError):
            pass
        return TclError(f'error writing "{self.name}": {posix_message(e)}', posix_errorcode(e))

    def flush(self):
        if not self.writable:
            return
        stream = self._stream()
        if stream is None:
            return
        try:
            stream.flush()
        except OSError as e:
            raise self._write_error(e) from None

    def _fill(self):
        line = self._stream().readline()
        if not line:
            return False
        self.text += self._translate(line, False)
        return True

    def tell(self):
        return -1


class ChannelTable:
    """The channels of one interpreter, by name."""

    def __init__(self, interp):
        self.channels = {}
        for name in ("stdin", "stdout", "stderr"):
            self.channels[name] = StdChannel(interp, name)
        weakref.finalize(self, _flush_all, self.channels)

    def get(self, name):
        chan = self.channels.get(name)
        if chan is None:
            raise TclError(f'can not find channel named "{name}"',
                           join_list(["TCL", "LOOKUP", "CHANNEL", name]))
        return chan

    def new_name(self):
        k = 3
        while f"file{k}" in self.channels:
            k += 1
        return f"file{k}"

    def add(self, chan):
        self.channels[chan.name] = chan
        return chan.name

    def remove(self, name):
        self.channels.pop(name, None)


def _flush_all(channels):
    for chan in list(channels.values()):
        try:
            chan.flush()
        except Exception:       # at exit nothing can be reported
            pass


def channel_table(interp):
    """The interpreter's channel table (created on first use)."""
    table = interp.assoc.get(_ASSOC_KEY)
    if table is None:
        table = interp.assoc[_ASSOC_KEY] = ChannelTable(interp)
        if getattr(interp, "flush_channels", None) is None:
            # the shell and the test harness call interp.flush_channels() at exit
            channels = table.channels
            try:
                interp.flush_channels = lambda: _flush_all(channels)
            except AttributeError:
                pass
    return table


def get_channel(interp, name):
    return channel_table(interp).get(name)


def flush_all(interp):
    """Flush every channel of `interp` (the shell calls this before exiting)."""
    table = interp.assoc.get(_ASSOC_KEY)
    if table is not None:
        _flush_all(table.channels)


# ---------------------------------------------------------------- open

_ACCESS = {
    "r": (os.O_RDONLY, True, False),
    "r+": (os.O_RDWR, True, True),
    "w": (os.O_WRONLY | os.O_CREAT | os.O_TRUNC, False, True),
    "w+": (os.O_RDWR | os.O_CREAT | os.O_TRUNC, True, True),
    "a": (os.O_WRONLY | os.O_CREAT | os.O_APPEND, False, True),
    "a+": (os.O_RDWR | os.O_CREAT | os.O_APPEND, True, True),
}
_POSIX_FLAGS = ["RDONLY", "WRONLY", "RDWR", "APPEND", "BINARY", "CREAT", "EXCL",
                "NOCTTY", "NONBLOCK", "TRUNC"]


def parse_access(access, to_list):
    """(os flags, readable, writable, binary) for an `open` access argument."""
    binary = False
    if access and access[0].islower() or access in _ACCESS:
        mode = access
        if mode.endswith("b") and mode[:-1] in _ACCESS:
            mode = mode[:-1]
            binary = True
        elif len(mode) == 3 and mode[1] == "b" and (mode[0] + mode[2]) in _ACCESS:
            mode = mode[0] + mode[2]
            binary = True
        if mode not in _ACCESS:
            raise TclError(f'illegal access mode "{access}"')
        flags, readable, writable = _ACCESS[mode]
        return flags, readable, writable, binary
    flags = 0
    base = None
    for word in to_list(access):
        if word not in _POSIX_FLAGS:
            raise TclError(f'invalid access mode "{word}": must be RDONLY, WRONLY, RDWR, '
                           "APPEND, BINARY, CREAT, EXCL, NOCTTY, NONBLOCK, or TRUNC")
        if word in ("RDONLY", "WRONLY", "RDWR"):
            base = word
        elif word == "BINARY":
            binary = True
        else:
            flags |= getattr(os, "O_" + word)
    if base is None:
        raise TclError("access mode must include either RDONLY, WRONLY, or RDWR")
    flags |= getattr(os, "O_" + base)
    return flags, base != "WRONLY", base != "RDONLY", binary


def open_pipeline(interp, words, access, to_list):
    """`open "|cmd arg ... | cmd ..."`: a PipeChannel over the pipeline."""
    import subprocess
    flags, readable, writable, binary = parse_access(access, to_list)
    commands = [[]]
    for w in words:
        if w == "|":
            commands.append([])
        else:
            commands[-1].append(w)
    if not all(commands):
        raise TclError("illegal use of | or |& in command")
    procs = []
    prev = subprocess.PIPE if writable else None
    for k, cmd in enumerate(commands):
        last = k == len(commands) - 1
        out = subprocess.PIPE if (readable or not last) else None
        try:
            p = subprocess.Popen([w.split("\0", 1)[0] for w in cmd], stdin=prev, stdout=out)
        except OSError as e:
            for q in procs:
                q.kill()
            raise TclError(f'couldn\'t execute "{cmd[0]}": {posix_message(e)}',
                           posix_errorcode(e)) from None
        if procs and procs[-1].stdout is not None:
            procs[-1].stdout.close()
        procs.append(p)
        prev = p.stdout
    table = channel_table(interp)
    chan = PipeChannel(table.new_name(), procs, readable, writable)
    if binary:
        chan.encoding = "binary"
        chan.in_translation = chan.out_translation = "lf"
    return table.add(chan)


def open_file(interp, path, access, permissions, to_list):
    """Open `path` as a new file channel and return its name."""
    flags, readable, writable, binary = parse_access(access, to_list)
    try:
        fd = os.open(path, flags, permissions)
    except OSError as e:
        raise TclError(f'couldn\'t open "{path}": {posix_message(e)}',
                       posix_errorcode(e)) from None
    table = channel_table(interp)
    chan = FileChannel(table.new_name(), fd, readable, writable, path)
    if not readable:
        chan.in_translation = "auto"
    if binary:
        chan.encoding = "binary"
        chan.in_translation = chan.out_translation = "lf"
    return table.add(chan)
