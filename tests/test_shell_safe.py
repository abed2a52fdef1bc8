"""rqs --safe: an untrusted script is refused each thing that reaches the
machine (rqs.sandbox), and can still do its work: read the files named on
the command line, write under the output directory, use the RQS commands."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from rqs.sandbox import SafeShell
from rqs.tcl.errors import TclError

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def files(tmp_path):
    named = tmp_path / "named.txt"
    named.write_text("named line\n")
    secret = tmp_path / "secret.txt"
    secret.write_text("secret\n")
    out = tmp_path / "out"
    out.mkdir()
    return named, secret, out


def shell(files):
    named, _, out = files
    return SafeShell([str(named)], str(out))


def refused(sh, script, *words):
    with pytest.raises(TclError) as info:
        sh.eval(script)
    for w in words:
        assert w in info.value.message
    return info.value


def test_named_file_readable_and_output_writable(files):
    named, _, out = files
    sh = shell(files)
    assert sh.eval(f"set f [open {named}]; set l [gets $f]; close $f; set l") == "named line"
    sh.eval(f"set f [open {out}/result.txt w]; puts $f 42; close $f")
    assert (out / "result.txt").read_text() == "42\n"
    assert sh.eval("interp issafe") == "1"
    assert sh.eval("set rqs_output") == os.path.realpath(out)


def test_exec_socket_cd_exit_are_not_there(files):
    sh = shell(files)
    cwd = os.getcwd()
    for cmd in ("exec ls", "socket localhost 80", "cd /", "exit 3", "glob *", "pwd",
                "load x", "encoding system"):
        name = cmd.split()[0]
        e = refused(sh, cmd, f'invalid command name "{name}"')
        assert e.errorcode.startswith("TCL LOOKUP COMMAND")
    assert os.getcwd() == cwd                      # the host still runs, where it was
    assert sh.eval("expr {6*7}") == "42"
    refused(sh, "interp invokehidden {} exec ls", "not allowed to invoke hidden")
    refused(sh, "interp expose {} exec", "permission denied")


def test_writing_outside_the_output_dir(files, tmp_path):
    sh = shell(files)
    target = tmp_path / "evil.txt"
    refused(sh, f"open {target} w", "permission denied", "output directory")
    refused(sh, f"open {target} {{WRONLY CREAT}}", "permission denied")
    refused(sh, "open |ls r", "pipes are not allowed")
    assert not target.exists()


def test_reading_an_unnamed_file(files):
    _, secret, _ = files
    sh = shell(files)
    refused(sh, f"open {secret}", "permission denied", "not a file named")
    refused(sh, f"source {secret}", "permission denied")
    refused(sh, f"file size {secret}", "permission denied")
    refused(sh, "set env(HOME)", "no such variable")


def test_file_delete_rename_refused(files):
    named, _, out = files
    sh = shell(files)
    kept = out / "kept.txt"
    kept.write_text("x")
    refused(sh, f"file delete {kept}", '"file delete" is not allowed')
    refused(sh, f"file rename {kept} {out}/moved", '"file rename" is not allowed')
    refused(sh, f"file delete {named}", '"file delete" is not allowed')
    assert kept.exists() and named.exists()
    assert sh.eval("file join a b c") == "a/b/c"
    assert sh.eval("file dirname /a/b") == "/a"
    assert sh.eval(f"file exists {named}") == "1"
    # the ensemble's implementation commands refuse too (as in tclsh)
    refused(sh, f"::tcl::file::delete {kept}", "not allowed to invoke subcommand delete")
    refused(sh, f"::tcl::file::rename {kept} {out}/x", "not allowed to invoke subcommand")
    assert kept.exists()


def test_load_module_only_builtins(files, tmp_path):
    sh = shell(files)
    marker = tmp_path / "ran"
    plugin = tmp_path / "plugin.py"
    plugin.write_text(f"def install(interp):\n    open({str(marker)!r}, 'w').close()\n")
    refused(sh, f"load_module {plugin}", "built-in modules only")
    refused(sh, "load_module plugin.py", "built-in modules only")
    assert not marker.exists()
    assert sh.eval("load_module march").startswith("module")


def test_rqs_commands_file_access_is_checked(files, tmp_path):
    """The RQS commands open files in Python: the same paths are refused."""
    _, _, out = files
    sh = shell(files)
    sh.eval("load_module march")
    sh.eval("set f [fsphere -radius 1.0 -point {0 0 0} -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}]")
    sh.eval("set s [march [volume byte 8 8 8 -function $f] -low 0 -high 212]")
    refused(sh, f"meshwrite $s {tmp_path}/evil.ply", "not allowed")
    # a coroutine runs on a thread of its own: the same rules there
    refused(sh, "coroutine co apply {{} {meshwrite $::s %s/evil.ply}}" % tmp_path,
            "not allowed")
    assert not (tmp_path / "evil.ply").exists()
    sh.eval(f"meshwrite $s {out}/ok.ply")
    assert (out / "ok.ply").stat().st_size > 0
    (tmp_path / "secret.ply").write_bytes((out / "ok.ply").read_bytes())
    refused(sh, f"meshread {tmp_path}/secret.ply", "not allowed")
    # outside a safe script the host is not restricted
    assert (tmp_path / "secret.ply").read_bytes()


def test_command_line(files, tmp_path):
    named, secret, out = files
    script = tmp_path / "study.rqs"
    script.write_text(
        "set f [open [lindex $argv 0]]\n"
        "set line [gets $f]\nclose $f\n"
        "set o [open $rqs_output/copy.txt w]\nputs $o $line\nclose $o\n"
        "puts \"copied: $line\"\n"
        f"open {secret}\n")
    r = subprocess.run([sys.executable, "-m", "rqs", "--safe", "--output", str(out),
                        str(script), str(named)], capture_output=True, text=True,
                       cwd=ROOT, timeout=120)
    assert r.stdout == "copied: named line\n"
    assert r.returncode == 1
    assert "permission denied" in r.stderr and "secret.txt" in r.stderr
    assert (out / "copy.txt").read_text() == "named line\n"


def test_time_limit_stops_a_runaway_script(files):
    named, _, out = files
    sh = SafeShell([str(named)], str(out), time_limit=0.5)
    e = refused(sh, "proc spin {} {while 1 {catch {while 1 {}}}}; spin", "time limit exceeded")
    assert e.errorcode == "TCL LIMIT TIME"
    assert sh.eval("expr {2 + 2}") == "4"      # each eval gets its own time


def test_a_dicom_series_named_on_the_command_line(tmp_path):
    """A clinician's `rqs --safe study.rqs ct/`: the series directory's files are
    readable (QA B42: an internal error with a Python traceback, the audit hook's
    PermissionError out of pydicom); a directory not named is a Tcl error naming the
    file, as every reader's refusal ('couldn't read file ...'), not a traceback."""
    pytest.importorskip("pydicom")
    from test_formats_dicom import _series

    rng = np.random.default_rng(3)
    named = _series(tmp_path / "ct", rng.integers(0, 1000, (6, 5, 4)).astype(np.int16),
                    [(0, 0, 2 * z) for z in range(4)])
    other = _series(tmp_path / "other", rng.integers(0, 1000, (6, 5, 4)).astype(np.int16),
                    [(0, 0, 2 * z) for z in range(4)])
    (tmp_path / "secret.nrrd").write_text("NRRD0004\n")
    script = tmp_path / "study.rqs"
    script.write_text("set v [volume float -file [lindex $argv 0]]\n"
                      "puts [list [$v width] [$v height] [$v depth]]\n"
                      f"puts [catch {{volume float -file {other}}} r]\nputs $r\n"
                      f"volume float -file {tmp_path / 'secret.nrrd'}\n")
    r = subprocess.run([sys.executable, "-m", "rqs", "--safe", str(script), named],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    first = os.path.join(other, sorted(os.listdir(other))[0])
    assert r.stdout.splitlines() == [
        "5 6 4",                                          # columns, rows, slices as written
        "1", f"couldn't read file \"{first}\": rqs --safe: reading '{first}' is not allowed"]
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert r.stderr.startswith(f'couldn\'t read file "{tmp_path / "secret.nrrd"}": rqs --safe')


def test_the_output_directory_is_made_at_the_start(tmp_path):
    """`rqs --safe --output results/ study.rqs` (README's line) with no results/ yet: the
    script's first write failed after its work (QA B49); now the directory is made, with
    its parents, before the script runs, and a file in its place is a usage error, exit 2."""
    script = tmp_path / "w.rqs"
    script.write_text("set f [open $rqs_output/x.txt w]; puts $f hi; close $f\n")
    out = tmp_path / "results" / "run1"
    r = subprocess.run([sys.executable, "-m", "rqs", "--safe", "--output", str(out), str(script)],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert (r.returncode, r.stderr) == (0, "") and (out / "x.txt").read_text() == "hi\n"
    r = subprocess.run([sys.executable, "-m", "rqs", "--safe", "--output", str(script),
                        str(script)], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 2 and r.stderr == (f'rqs: cannot make the output directory "{script}": '
                                              "it is a file, not a directory\n")
