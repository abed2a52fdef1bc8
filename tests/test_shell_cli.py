"""The rqs command line: batch runs compared with tclsh, -c, stdin, start-up weight."""

import shutil
import subprocess
import sys

import pytest

TCLSH = shutil.which("tclsh")
needs_tclsh = pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")


def run(args, stdin=None, cwd=None, env=None):
    return subprocess.run(args, input=stdin, capture_output=True, text=True,
                          cwd=cwd, env=env, timeout=60)


def rqs(*args, stdin=None, cwd=None, env=None):
    return run([sys.executable, "-m", "rqs", *args], stdin=stdin, cwd=cwd, env=env)


def same_as_tclsh(tmp_path, script, *args):
    path = tmp_path / "script.tcl"
    path.write_text(script)
    ours = rqs("script.tcl", *args, cwd=tmp_path)
    theirs = run([TCLSH, "script.tcl", *args], cwd=tmp_path)
    assert (ours.stdout, ours.stderr, ours.returncode) == \
        (theirs.stdout, theirs.stderr, theirs.returncode)
    return ours


@needs_tclsh
def test_argv_like_tclsh(tmp_path):
    same_as_tclsh(tmp_path, "puts $argv0\nputs $argv\nputs $argc\n", "a b", "c")


@needs_tclsh
def test_uncaught_error_prints_errorinfo_and_exits_1(tmp_path):
    result = same_as_tclsh(tmp_path, "proc p {x} {\n  error \"bad $x\"\n}\nputs before\np 1\nputs after\n")
    assert result.returncode == 1 and "(procedure \"p\" line 2)" in result.stderr


# a return at the main script's top level ends it as tclsh's level 0 does: its
# code becomes the command's (QA B46); from a sourced file, the source command's
TOP_LEVEL_RETURNS = [
    "return", "return -code ok -level 0 x", "return -code error -errorcode {A B} boom",
    "if 1 {\n  return -code error boom\n}", "return -code error -errorinfo custom boom",
    "return -code break", "return -code continue", "return -code return x",
    "return -code 5 x", "return -level 2 -code error zz"]


@needs_tclsh
@pytest.mark.parametrize("command", TOP_LEVEL_RETURNS)
def test_top_level_return_like_tclsh(tmp_path, command):
    same_as_tclsh(tmp_path, f"puts a\n{command}\nputs b\n")
    (tmp_path / "inner.tcl").write_text(command + "\n")
    same_as_tclsh(tmp_path, "puts a\nsource inner.tcl\nputs b\n")


@needs_tclsh
def test_exit_status(tmp_path):
    assert same_as_tclsh(tmp_path, "puts -nonewline bye\nexit 3\n").returncode == 3


@needs_tclsh
def test_missing_script_file(tmp_path):
    ours = rqs("nonexistent.tcl", cwd=tmp_path)
    theirs = run([TCLSH, "nonexistent.tcl"], cwd=tmp_path)
    assert (ours.stderr, ours.returncode) == (theirs.stderr, theirs.returncode)


@needs_tclsh
@pytest.mark.parametrize("encoding", ["iso8859-1", "utf-8", "bogus"])
def test_encoding_option_like_tclsh(tmp_path, encoding):
    """`tclsh -encoding NAME FILE ?arg ...?` reads FILE in NAME (QA B35)."""
    path = tmp_path / "latin.tcl"
    path.write_bytes('puts [string length "\u00e9t\u00e9"]\nputs "$argv0 $argv"\n'
                     'error "\u00e9"\n'.encode("latin-1"))
    ours = rqs("-encoding", encoding, "latin.tcl", "x", cwd=tmp_path)
    theirs = run([TCLSH, "-encoding", encoding, "latin.tcl", "x"], cwd=tmp_path)
    assert (ours.stdout, ours.stderr, ours.returncode) == \
        (theirs.stdout, theirs.stderr, theirs.returncode)


def test_dash_c_and_stdin():
    assert rqs("-c", "puts [expr {6 * 7}]").stdout == "42\n"
    piped = rqs(stdin="set x 5\nputs [incr x]\n")
    assert (piped.stdout, piped.returncode) == ("6\n", 0)
    failed = rqs(stdin="puts one\nerror two\nputs three\n")
    assert failed.stdout == "one\n" and failed.returncode == 1
    assert failed.stderr.startswith("two\n    while executing")


def test_version_and_help():
    assert rqs("--version").stdout.startswith("rqs ")
    assert "usage: rqs" in rqs("--help").stdout


def test_startup_imports_no_numerics():
    code = (
        "import sys; from rqs.shell import main; main(['-c', 'puts ok']); "
        "print(sorted(m for m in ('numpy', 'scipy', 'moderngl') if m in sys.modules))"
    )
    result = run([sys.executable, "-c", code])
    assert result.stdout == "ok\n[]\n", result.stderr


@pytest.mark.parametrize("word", ["-c", "--outptu"])
def test_safe_refuses_an_option_it_does_not_take_as_a_usage_error(tmp_path, word):
    """`rqs --safe -c SCRIPT` said couldn't read file "-c" (QA B43): a usage error,
    exit 2, as `rqs -c` without a script."""
    result = rqs("--safe", word, "puts hi", cwd=tmp_path)
    assert result.returncode == rqs("-c", cwd=tmp_path).returncode == 2
    assert result.stderr.startswith(f'rqs: --safe takes --output DIR and --time-limit S, '
                                    f'then a script file, not "{word}"\nusage: rqs')
