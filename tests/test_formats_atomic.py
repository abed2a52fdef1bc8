"""atomic_path/atomic_write: a failed write leaves the old file as it was."""

import os
import subprocess
import sys
import textwrap

import pytest

from rqs.errors import FileAccessError
from rqs.objects.formats import atomic_path, atomic_write

OLD = b'the old contents\n'


def _leftovers(directory, name):
    return [f for f in os.listdir(directory) if f != name]


def test_success_replaces_the_file_and_leaves_nothing_else(tmp_path):
    target = tmp_path / 'out.bin'
    target.write_bytes(OLD)
    with atomic_write(target) as f:
        f.write(b'new')
    assert target.read_bytes() == b'new'
    assert _leftovers(tmp_path, 'out.bin') == []


def test_exception_in_the_writer_keeps_the_old_file(tmp_path):
    target = tmp_path / 'out.bin'
    target.write_bytes(OLD)
    with pytest.raises(RuntimeError):
        with atomic_write(target) as f:
            f.write(b'half of it')
            raise RuntimeError('the writer failed')
    assert target.read_bytes() == OLD
    assert _leftovers(tmp_path, 'out.bin') == []


def test_temporary_name_keeps_the_extension_for_libraries(tmp_path):
    with atomic_path(tmp_path / 'brain.nii.gz') as tmp:
        assert tmp.endswith('brain.nii.gz') and os.path.dirname(tmp) == str(tmp_path)
        open(tmp, 'wb').close()


def test_permissions_of_the_old_file_are_kept(tmp_path):
    target = tmp_path / 'out.bin'
    target.write_bytes(OLD)
    os.chmod(target, 0o640)
    with atomic_write(target) as f:
        f.write(b'new')
    assert os.stat(target).st_mode & 0o777 == 0o640


def test_a_missing_directory_is_an_access_error_naming_the_file(tmp_path):
    target = tmp_path / 'no' / 'such' / 'out.bin'
    with pytest.raises(FileAccessError, match='out.bin: cannot write file: no such file'):
        with atomic_write(target) as f:
            f.write(b'x')


_LIMITED = textwrap.dedent('''
    import resource, signal, sys
    import numpy as np
    from rqs.objects.formats import write_vtp
    from rqs.errors import FileAccessError
    # Python ignores SIGXFSZ, so an over-limit write fails with EFBIG; with the
    # default action the kernel kills the process in the middle of the write.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN if sys.argv[2] == 'error' else signal.SIG_DFL)
    resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
    vertices = np.random.default_rng(1).random((5000, 3))
    try:
        write_vtp(sys.argv[1], vertices, np.arange(4998 * 3).reshape(-1, 3) % 5000)
    except FileAccessError as err:
        print('ERROR', err)
''')


@pytest.mark.parametrize('signal_action', ['error', 'killed'])
def test_file_size_limit_keeps_the_old_file(tmp_path, signal_action):
    """A write cut off by RLIMIT_FSIZE — as an error, or by SIGXFSZ killing the
    process mid-write — never leaves a half-written target."""
    target = tmp_path / 'mesh.vtp'
    target.write_bytes(OLD)
    run = subprocess.run([sys.executable, '-c', _LIMITED, str(target), signal_action],
                         capture_output=True, text=True, timeout=120)
    assert target.read_bytes() == OLD
    if signal_action == 'error':
        assert run.returncode == 0, run.stderr
        assert f'ERROR {target}: cannot write file: file too large' in run.stdout
        assert _leftovers(tmp_path, 'mesh.vtp') == []
    else:
        assert run.returncode < 0            # killed by SIGXFSZ, before any rename
