"""Opening files with the library's errors (rqs.errors).

An OSError becomes a FileAccessError that names the file and what was being
done (`action`, e.g. "read VDF file"), chained to the system's error so the
shell can word it as Tcl does.
"""

import errno
import os
import stat
from contextlib import contextmanager

from rqs.errors import FileAccessError, FileFormatError, InputError
from rqs.objects.memory import available_memory


def access_error(action, path, err):
    """The FileAccessError for an OSError met while doing `action` on `path`."""
    error = FileAccessError(path, f"cannot {action}: {(err.strerror or str(err)).lower()}", action)
    error.__cause__ = err
    return error


@contextmanager
def system_errors(action, path):
    """Turn the OSErrors of a block into FileAccessErrors for `action` on `path`."""
    try:
        yield
    except FileAccessError:
        raise
    except OSError as err:
        raise access_error(action, path, err) from err
    except ValueError as err:
        if "null" not in str(err):
            raise
        # Python's "embedded null byte": no file has such a name
        raise access_error(action, path, OSError(errno.EINVAL, "Invalid argument")) from None


def file_name(path, what):
    """`path` (a str or os.PathLike) as a str; InputError for None, a number, ..."""
    if not isinstance(path, (str, os.PathLike)):
        raise InputError(f"a {what} name must be a string or a path, not {path!r}")
    return os.fspath(path)


def read_bytes(path, what):
    """The contents of a file; `what` ("VDF file") words the error."""
    with system_errors(f"read {what}", path), open(path, "rb") as f:
        return read_bounded(f, path, what)


# A device or pipe has no size to check beforehand (/dev/zero never ends).
STREAM_LIMIT = 64 << 20


def read_bounded(f, path, what):
    """All of the open binary file `f`, refused with a FileFormatError when it
    cannot fit: a regular file's size is checked against the memory left
    (memory.available_memory) before reading; anything else is read up to
    STREAM_LIMIT bytes."""
    info = os.fstat(f.fileno())
    if stat.S_ISREG(info.st_mode):
        avail = available_memory()
        if avail is not None and info.st_size > 0.8 * avail:
            raise FileFormatError(path, f"is too large to read: {info.st_size} bytes, with "
                                        f"{avail} bytes of memory left", what)
        return f.read()
    chunks, size = [], 0
    while True:
        chunk = f.read(min(1 << 20, STREAM_LIMIT + 1 - size))
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)
        size += len(chunk)
        if size > STREAM_LIMIT:
            raise FileFormatError(path, f"is not a regular file and holds more than "
                                        f"{STREAM_LIMIT >> 20} MiB: copy what you need to "
                                        f"a file", what)

