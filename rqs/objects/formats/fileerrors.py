"""One translation of what goes wrong while reading into rqs's file errors."""

import contextlib
import gzip
import os
import zlib

import numpy as np

from rqs.errors import FileAccessError, FileFormatError, RQSError


def reason(err):
    """The system's reason, lower-case as Tcl prints it ('no such file or directory')."""
    return err.strerror.lower() if getattr(err, 'strerror', None) else str(err)


def check_file(path, directory=False):
    """Raise FileAccessError unless `path` is a readable file (or directory)."""
    kind = 'directory' if directory else 'file'
    if not os.path.exists(path):
        raise FileAccessError(path, 'no such file or directory', 'read file')
    if os.path.isdir(path) != directory:
        raise FileAccessError(path, 'is a directory, not a file' if not directory
                              else 'is a file, not a directory', 'read file')
    if not os.access(path, os.R_OK):
        raise FileAccessError(path, f'permission denied (cannot read this {kind})', 'read file')


@contextlib.contextmanager
def reading(path, what):
    """Turn a library's failure while reading `path` (a `what` file) into an rqs error."""
    try:
        yield
    except RQSError:
        raise
    except (EOFError, zlib.error) as err:
        raise FileFormatError(path, f'truncated or corrupt compressed data ({err})') from None
    except OSError as err:
        if err.errno is not None:
            other = getattr(err, 'filename', None)
            elsewhere = other and os.path.abspath(other) != os.path.abspath(path)
            where = f' ({other})' if elsewhere else ''
            raise FileAccessError(path, reason(err) + where, 'read file') from None
        if isinstance(err, PermissionError):     # a refusal with no errno: rqs --safe's
            raise FileAccessError(path, str(err), 'read file') from err
        text = str(err)
        if 'gzip' in text.lower() or 'compressed' in text.lower():
            raise FileFormatError(path, f'truncated or corrupt compressed data ({text})') from None
        raise FileFormatError(path, f'not a readable {what} file: {text}') from None
    except MemoryError:
        raise FileAccessError(path, 'not enough memory to read it', 'read file') from None
    except Exception as err:   # each library rejects malformed content its own way
        gzip_problem = _gzip_problem(path)
        if gzip_problem:
            raise FileFormatError(path, gzip_problem) from None
        raise FileFormatError(path, f'not a valid {what} file: {err}') from None


def _gzip_problem(path):
    """Why a .gz file cannot be decompressed, or None (libraries report it obscurely)."""
    if not str(path).lower().endswith('.gz'):
        return None
    try:
        with gzip.open(path, 'rb') as f:
            while f.read(1 << 24):
                pass
    except (EOFError, OSError, zlib.error) as err:
        return f'truncated or corrupt gzip data ({err})'
    return None


SUPPORTED = ('uint8', 'int8', 'uint16', 'int16', 'uint32', 'int32', 'uint64', 'int64',
             'float32', 'float64', 'bool')


def check_dtype(path, dtype):
    """Refuse sample types rqs cannot hold as a scalar volume (complex, RGB, ...)."""
    dtype = np.dtype(dtype)
    if dtype.name not in SUPPORTED:
        raise FileFormatError(path, f'has samples of type {dtype}; rqs reads '
                                    f'scalar samples: {", ".join(SUPPORTED)}')
