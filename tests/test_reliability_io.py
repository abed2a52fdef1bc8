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
import time
import sys
from pathlib import Path

import numpy as np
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


# Every writer, made to fail midway by a file size limit the new contents
# cross: the old file must stay byte for byte and no temporary file be left.
WRITERS = {
    "meshwrite.ply": "meshwrite $s {F}",
    "meshwrite.obj": "meshwrite $s {F}",
    "meshwrite.stl": "meshwrite $s {F}",
    "meshwrite.vtp": "meshwrite $s {F}",
    "meshwrite.vtk": "meshwrite $s {F}",
    "surfwrite.ply": "$s write {F}",
    "volume.vdf": "vol0 write -vdf {F}",
    "volume.raw": "vol1 write -raw {F}",
    "volume.nii": "vol1 write -file {F}",
    "volume.nrrd": "vol1 write -file {F}",
    "image.ppm": "glImage get {F}",
    "image.png": "glImage get {F}",
}
OLD = b"the old contents, which must survive\n"
LIMIT = 2048


def test_every_writer_keeps_the_old_file_when_a_write_fails_midway(tmp_path):
    for name in WRITERS:
        (tmp_path / name).write_bytes(OLD)
    noise = np.random.default_rng(0).integers(0, 256, (96, 96, 3), dtype=np.uint8)
    (tmp_path / "in" / "noise.ppm").parent.mkdir()
    (tmp_path / "in" / "noise.ppm").write_bytes(b"P6\n96 96\n255\n" + noise.tobytes())
    lines = ["load_module march; load_module rqs.so InstallRQS",
             "fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}",
             "volume byte 24 24 24 -function sph0",
             "volume float 24 24 24 -function sph0",
             "set s [march vol1 -low -10 -high 0]",
             "glRaster .r -width 96 -height 96",
             "glImage put in/noise.ppm"]   # a PNG of noise does not compress
    for name, command in WRITERS.items():
        lines.append(f"puts [list {name} [catch {{{command.format(F=name)}}} m] $m]")
    env = dict(os.environ, PYTHONPATH=str(ROOT), PYTHONDONTWRITEBYTECODE="1")
    p = subprocess.run(rqs_command(), input="\n".join(lines) + "\n", text=True,
                       capture_output=True, cwd=tmp_path, env=env, timeout=120,
                       preexec_fn=_limit_file_size(LIMIT))
    assert p.returncode == 0, p.stderr
    results = {}
    for line in p.stdout.splitlines():
        name, code, message = line.split(" ", 2)
        results[name] = (code, message)
    assert sorted(results) == sorted(WRITERS), p.stdout + p.stderr
    for name, (code, message) in results.items():
        assert code == "1", f"{name}: the write should have failed: {message}"
        assert "file too large" in message.lower(), (name, message)
        assert name in message, (name, message)       # the error names the target
        assert "Traceback" not in message and "internal error" not in message
        assert (tmp_path / name).read_bytes() == OLD, name
    assert sorted(os.listdir(tmp_path)) == sorted([*WRITERS, "in"]), "a temporary file was left"


def test_a_successful_write_replaces_the_file_and_leaves_no_temporary(tmp_path):
    for name in WRITERS:
        (tmp_path / name).write_bytes(OLD)
    from rqs.shell import make_interp
    interp = make_interp("rqs", [])
    old = os.getcwd()
    os.chdir(tmp_path)
    try:
        interp.eval("load_module march; load_module rqs.so InstallRQS")
        interp.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
        interp.eval("volume byte 8 8 8 -function sph0; volume float 8 8 8 -function sph0")
        interp.eval("set s [march vol1 -low -10 -high 0]")
        interp.eval("glRaster .r -width 16 -height 16")
        for name, command in WRITERS.items():
            interp.eval(command.format(F=name))
    finally:
        os.chdir(old)
    for name in WRITERS:
        assert (tmp_path / name).read_bytes() != OLD, name
    assert sorted(os.listdir(tmp_path)) == sorted(WRITERS)


# Module loading runs only what the user named (issue 18): a bare name is a
# built-in or a file in an absolute RQS_MODULE_PATH directory, never the cwd.
EVIL = 'open("EXECUTED", "w").write(__name__)\ndef install(interp):\n    pass\n'


def _plant(directory):
    for name in ("numpy.py", "gsap.py", "plugin.py", "scipy.py"):
        (directory / name).write_text(EVIL)


def test_python_m_rqs_never_imports_from_the_current_directory(tmp_path):
    _plant(tmp_path)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    env.pop("RQS_MODULE_PATH", None)
    script = ("load_module march; fsphere -radius 1 -world {-1 -1 -1} {1 1 1}\n"
              "puts [volume float 6 6 6 -function sph0]\n")
    p = subprocess.run([sys.executable, "-m", "rqs"], input=script, text=True,
                       capture_output=True, cwd=tmp_path, env=env, timeout=60)
    assert (p.returncode, p.stdout) == (0, "vol0\n"), p.stderr
    assert not (tmp_path / "EXECUTED").exists()


@pytest.mark.parametrize("name", ["gsap.py", "plugin", "plugin.py", "numpy.py"])
def test_a_bare_name_is_not_looked_up_in_the_current_directory(tmp_path, monkeypatch, name):
    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError
    _plant(tmp_path)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("RQS_MODULE_PATH", os.pathsep.join([".", "", "relative/dir"]))
    interp = make_interp("rqs", [])
    with pytest.raises(TclError, match="not found on RQS_MODULE_PATH.*relative RQS_MODULE_PATH "
                                       "entries are ignored: ., relative/dir"):
        interp.eval(f"load_module {name}")
    assert not (tmp_path / "EXECUTED").exists()
    assert interp.eval("load_module ./plugin.py") == "module0"      # a path: what was named
    assert (tmp_path / "EXECUTED").exists()


def test_an_absolute_module_path_directory_is_searched(tmp_path, monkeypatch):
    from rqs.shell import make_interp
    (tmp_path / "lib").mkdir()
    _plant(tmp_path / "lib")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("RQS_MODULE_PATH", str(tmp_path / "lib"))
    interp = make_interp("rqs", [])
    assert interp.eval("load_module plugin") == "module0"
    assert interp.eval("load_module gsap") == "module1"        # the built-in wins its name
    assert interp.eval("info commands gsap") == "gsap"


# Bad inputs to RQS commands that used to end in an internal error or run for
# ever: each is a clean Tcl error and leaves the objects as they were.
BAD_INPUTS = [
    ("track vol0 -seed {nan 0 0} -low -1 -high 0", "expected a voxel"),
    ("track vol0 -seed {inf 0 0} -low -1 -high 0", "expected a voxel"),
    ("track vol0 -seed {1e308 0 0} -low -1 -high 0", "expected a voxel"),
    ("fsphere -radius 1 -point {nan 0 0} -world {-1 -1 -1} {1 1 1}", "finite"),
    ("gluSphere -slices 100000000 -stacks 100000000", "too fine a grid"),
    ("gluCylinder -slices 3 -stacks 1000000000", "too fine a grid"),
    ("gluDisk -slices 1000000000 -loops 1000000000", "too fine a grid"),
    ("vol1 read -vdf /dev/zero", "not a regular file"),
    ("volume byte 2 2 2 -vdf /dev/zero", "not a regular file"),
    ("colormap /dev/zero", "not a regular file"),
    ("glImage put /dev/zero", "not a regular file"),
    ('meshwrite $s "a\\0b.ply"', "invalid argument"),
    ('$s write "a\\0b.obj"', "invalid argument"),
    ('vol1 write -vdf "x\\0y"', "invalid argument"),
    ('vol0 write -raw "x\\0y"', "invalid argument"),
    ('vol0 write -file "x\\0y.nii"', "invalid argument"),
    ('vol1 read -vdf "x\\0y"', "invalid argument"),
    ('meshread "a\\0b.ply"', "invalid argument"),
    ('colormap "a\\0b"', "invalid argument"),
    ('glImage put "a\\0b"', "invalid argument"),
    ('glImage get "a\\0b.ppm"', "invalid argument"),
    ('open "a\\0b" w', "filename is invalid"),
    ('file delete "a\\0b"', "invalid argument"),
    ('file mkdir "a\\0b"', "invalid argument"),
    ('source "a\\0b"', "invalid argument"),
    ("file tempfile name /nonexistent/dir/x", "can't create temporary file"),
]


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_bad_inputs_to_rqs_commands_are_clean_errors(tmp_path, monkeypatch):
    from rqs.shell import make_interp
    from rqs.modules.registry import registry
    monkeypatch.chdir(tmp_path)
    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module track; load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 1 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume float 8 8 8 -function sph0; volume byte 8 8 8 -function sph0")
    interp.eval("set s [march vol0 -low -10 -high 0]; glRaster .r -width 8 -height 8")
    objects = registry(interp)
    before = {name: objects.get(name) for name in ("vol0", "vol1", interp.eval("set s"))}
    data = {name: np.array(obj.data, copy=True) for name, obj in before.items()
            if hasattr(obj, "data")}
    for command, message in BAD_INPUTS:
        start = time.perf_counter()
        interp.eval(f"set code [catch {{{command}}} msg]")
        assert time.perf_counter() - start < 10, command
        msg = interp.eval("set msg")
        assert interp.eval("set code") == "1", (command, msg)
        assert message in msg and "internal error" not in msg, (command, msg)
    for name, obj in before.items():
        assert objects.get(name) is obj
        if name in data:
            np.testing.assert_array_equal(obj.data, data[name])
    assert os.listdir(tmp_path) == []           # nothing was created under another name


def test_glDeleteLists_of_a_huge_range_returns_at_once():
    from rqs.shell import make_interp
    interp = make_interp("rqs", [])
    interp.eval("glRaster .r -width 8 -height 8; glNewList 5 compile; glEndList")
    start = time.perf_counter()
    interp.eval("glDeleteLists 1 100000000000000")
    assert time.perf_counter() - start < 2
    assert interp.eval("glIsList 5") == "0"


def test_a_volume_larger_than_the_address_space_limit_is_refused(tmp_path):
    script = ("load_module march; fsphere -radius 1 -world {-1 -1 -1} {1 1 1}\n"
              "puts [catch {volume float 1000 1000 1000 -function sph0} m]; puts $m\n"
              "puts [volume float 8 8 8 -function sph0]\n")

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run(rqs_command(), input=script, text=True, capture_output=True,
                       cwd=tmp_path, env=env, timeout=60, preexec_fn=limit)
    assert p.returncode == 0, p.stderr
    code, message, handle = p.stdout.splitlines()
    assert code == "1" and "of memory is available" in message, message
    assert handle == "vol0"
