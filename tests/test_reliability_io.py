"""Reliability of what rqs writes and reads (issue 18).

Channel writes check every count: on a full device or past a file size limit
the command that wrote reports Tcl's own error, exactly as tclsh does, instead
of dropping the bytes. tclsh is run on the same script as the oracle.
"""

import os
import resource
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TCLSH = shutil.which("tclsh")
needs_tclsh = pytest.mark.skipif(TCLSH is None, reason="tclsh is the oracle")


def _limit_file_size(limit):
    def setup():
        # With SIGXFSZ ignored an over-limit write fails with EFBIG instead of
        # killing the process: the case where bytes could be silently lost.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return setup


def rqs_command():
    return [sys.executable, "-P", "-m", "rqs"]


def run_shell(argv, script, cwd, fsize=None):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run(argv, input=script, text=True, capture_output=True, cwd=cwd,
                       env=env, timeout=60,
                       preexec_fn=_limit_file_size(fsize) if fsize else None)
    return p.stdout, p.returncode


def same_as_tclsh(script, cwd, fsize=None):
    want = run_shell([TCLSH], script, cwd, fsize)
    got = run_shell(rqs_command(), script, cwd, fsize)
    assert got == want
    return got[0]


CHANNEL_CASES = {
    "puts_past_buffer": 'puts -nonewline $f [string repeat x 20000]',
    "flush": 'puts $f abc; flush $f',
    "close": 'puts $f abc; close $f',
    "line_buffered": 'fconfigure $f -buffering line; puts $f abc',
    "unbuffered": 'fconfigure $f -buffering none; puts -nonewline $f [string repeat y 5000]',
}


@needs_tclsh
@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("name", sorted(CHANNEL_CASES))
def test_write_to_a_full_device_is_an_error(tmp_path, name):
    script = (f'set f [open /dev/full w]\n'
              f'puts [catch {{{CHANNEL_CASES[name]}}} m]; puts $m; puts $::errorCode\n'
              f'catch {{close $f}}\nputs [file channels file*]\n')
    out = same_as_tclsh(script, tmp_path)
    assert "no space left on device" in out


@needs_tclsh
@pytest.mark.parametrize("name", sorted(CHANNEL_CASES))
def test_write_past_the_file_size_limit_is_an_error(tmp_path, name):
    # 4094 bytes already out: every case's write crosses the 4096-byte limit.
    script = (f'set f [open out.txt w]\nputs -nonewline $f [string repeat a 4094]; flush $f\n'
              f'puts [catch {{{CHANNEL_CASES[name]}}} m]; puts $m; puts $::errorCode\n'
              f'catch {{close $f}}\nputs [file size out.txt]\n')
    out = same_as_tclsh(script, tmp_path, fsize=4096)
    assert "file too large" in out
