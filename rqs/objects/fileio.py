"""Opening files with the library's errors (rqs.errors).

An OSError becomes a FileAccessError that names the file and what was being
done (`action`, e.g. "read VDF file"), chained to the system's error so the
shell can word it as Tcl does.
"""

from contextlib import contextmanager

from rqs.errors import FileAccessError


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


def read_bytes(path, what):
    """The contents of a file; `what` ("VDF file") words the error."""
    with system_errors(f"read {what}", path), open(path, "rb") as f:
        return f.read()

