"""Replace a file only once its new contents are complete.

Every file rqs writes is first written to a temporary file in the target's own
directory (so the final rename stays on one file system), flushed to disk, and
then renamed over the target with `os.replace`, which is atomic on POSIX and
Windows. A failed write — a full disk, a size limit, an exception in the writer —
removes the temporary file and leaves the old target as it was; the OSError
becomes a FileAccessError for "write file" (the shell: couldn't write file "PATH": ...).

    with atomic_write(path) as f:          # a binary file object
        f.write(data)

    with atomic_path(path) as tmp:         # a name, for libraries that write by name
        library.save(obj, tmp)

    write_bytes(path, blob, "VDF file")    # the whole contents at once

The temporary name keeps the target's whole base name as its tail, so libraries
that choose a format or compression by extension (`.nii.gz`) choose the same.
"""

import contextlib
import errno
import os
import secrets

from rqs.errors import FileAccessError
from rqs.objects.fileio import access_error, system_errors


@contextlib.contextmanager
def atomic_path(path, action='write file'):
    """Yield a temporary path beside `path`; on success rename it over `path`.
    `action` words the FileAccessError of a failure ("write mesh file")."""
    path = os.fspath(path)
    if '\0' in path:
        raise access_error(action, path, OSError(errno.EINVAL, 'Invalid argument'))
    directory, name = os.path.split(os.path.abspath(path))
    tmp = _create_beside(directory, name, path, action)
    try:
        yield tmp
        with open(tmp, 'rb+') as f:   # the library closed it; make it durable before the rename
            os.fsync(f.fileno())
        _keep_mode(path, tmp)
        os.replace(tmp, path)
    except BaseException as err:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(err, OSError) and not isinstance(err, FileAccessError):
            raise access_error(action, path, err) from err
        raise


@contextlib.contextmanager
def atomic_write(path, action='write file'):
    """Yield a binary file object; its contents replace `path` when the block ends."""
    with atomic_path(path, action) as tmp:
        with open(tmp, 'wb') as f:
            yield f
            f.flush()


def write_bytes(path, blob, what):
    """Replace `path` with `blob`; `what` ("VDF file") words the error."""
    with system_errors(f"write {what}", path), atomic_write(path, f"write {what}") as f:
        f.write(blob)


def _create_beside(directory, name, path, action):
    """Create an empty private file ".XXXXXXXX-name" in `directory`; its path.
    Not tempfile.mkstemp: a refusal by rqs --safe's audit hook names the file it
    was asked to open, so the error must know that name to put the user's in its place."""
    for _ in range(100):
        tmp = os.path.join(directory, '.' + secrets.token_hex(4) + '-' + name)
        try:
            os.close(os.open(tmp, os.O_RDWR | os.O_CREAT | os.O_EXCL, 0o600))
            return tmp
        except FileExistsError:
            continue
        except OSError as err:
            if err.strerror is None:     # the audit hook's PermissionError: its text, the user's name
                refusal = PermissionError(str(err).replace(tmp, path))
                raise FileAccessError(path, f"cannot {action}: {refusal}", action) from refusal
            raise access_error(action, path, err) from err
    raise access_error(action, path, OSError(errno.EEXIST, 'File exists'))


def _keep_mode(path, tmp):
    """Give the new file the old one's permissions, or the umask's for a new file."""
    try:
        mode = os.stat(path).st_mode & 0o7777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(tmp, mode)
