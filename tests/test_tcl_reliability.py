"""Reliability of the Tcl language core (issue 18): inputs that used to crash
the process, hang it for minutes or escape `catch` as internal errors.

Each script runs in a subprocess (`python3 -P -m rqs FILE`) with a time
limit, so a crash (a signal), a hang (the limit) or a Python traceback shows
as a failure; its stdout and exit status must equal tclsh's, the truth.
The differential scripts tests/tcl_scripts/core/{expr,limits}_*.tcl cover
the same classes in more cases.
"""

import os
import resource
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

TCLSH = shutil.which("tclsh")
ROOT = Path(__file__).resolve().parent.parent
needs_tclsh = pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")


def _stack_limit(nbytes):
    def set_limit():
        soft, hard = resource.getrlimit(resource.RLIMIT_STACK)
        if hard != resource.RLIM_INFINITY:
            nbytes_ = min(nbytes, hard)
        else:
            nbytes_ = nbytes
        resource.setrlimit(resource.RLIMIT_STACK, (nbytes_, hard))
    return set_limit


def run(cmd, script, tmp_path, timeout, stack=None):
    path = tmp_path / "script.tcl"
    path.write_bytes(script if isinstance(script, bytes) else script.encode())
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    p = subprocess.run(cmd + [path.name], cwd=tmp_path, capture_output=True, timeout=timeout,
                       env=env, preexec_fn=_stack_limit(stack) if stack else None)
    return p.stdout, p.stderr, p.returncode


def rqs(script, tmp_path, timeout=120, stack=None):
    return run([sys.executable, "-P", "-m", "rqs"], script, tmp_path, timeout, stack)


def tclsh(script, tmp_path):
    return run([TCLSH], script, tmp_path, 60)


def same_as_tclsh(script, tmp_path, timeout=120, stack=None):
    """rqs gives tclsh's stdout and exit status, without a crash or a trace."""
    out, err, rc = rqs(script, tmp_path, timeout, stack)
    assert rc >= 0, f"rqs killed by signal {-rc}"
    assert b"Traceback" not in err and b"internal error" not in err + out, err.decode()
    t_out, _, t_rc = tclsh(script, tmp_path)
    assert (out.decode(), rc) == (t_out.decode(), t_rc)


@needs_tclsh
def test_operator_chain_of_30000_terms(tmp_path):
    # was SIGSEGV: the expression compiler recursed under a raised recursion limit
    same_as_tclsh("puts [expr [join [lrepeat 30000 1] +]]\n"
                  "puts [expr [join [lrepeat 3000 2] *] / [join [lrepeat 2999 2] *]]\n"
                  "puts [catch {expr [join [lrepeat 3000 2] **]} m]; puts $m\n",
                  tmp_path, timeout=60)


@needs_tclsh
def test_deep_parentheses_unary_and_ternary(tmp_path):
    same_as_tclsh(textwrap.dedent("""\
        puts [expr [string repeat ( 3000]1[string repeat ) 3000]]
        puts [expr [string repeat - 3001]1]
        puts [expr [string repeat ! 3001]1]
        puts [expr [string repeat {1?} 3000]1[string repeat {:1} 3000]]
        puts [expr [string repeat {abs(} 2000]-1[string repeat ) 2000]]
        """), tmp_path, timeout=60)


@needs_tclsh
def test_expression_compile_is_linear(tmp_path):
    # 2,000 terms compiled in 10.7 s (quadratic); 10,000 must take seconds
    same_as_tclsh("set e [join [lrepeat 10000 {$x*2}] +]\nset x 3\n"
                  "puts [expr $e]\nputs [expr {1 + [expr $e]}]\n", tmp_path, timeout=60)


@needs_tclsh
def test_nested_brackets_refused_quickly(tmp_path):
    # 2,000 nested brackets parsed for 16 s; Tcl refuses past 1250 levels
    same_as_tclsh(textwrap.dedent("""\
        foreach n {1300 2000} {
            set s "set x [string repeat {[list } $n]1[string repeat {]} $n]"
            puts [list [catch $s m] $m $::errorCode]
        }
        puts [list [catch {expr [string repeat {[} 3000]expr 1[string repeat {]} 3000]} m] $m]
        """), tmp_path, timeout=60)


# recursion through the constructs that cross Python's C stack; at Tcl's
# nesting limit (1000) each must give Tcl's error even on a 1 MB C stack
# (an 8th of the default): the recursion limit rqs raises is then safe
_RECURSIONS = [
    "proc f n {f [expr {$n+1}]}",
    "proc f n {uplevel 1 [list f [expr {$n+1}]]}",
    "proc f n {catch {f [expr {$n+1}]} m; error $m}",
    "proc f n {lsort -command [list c $n] {1 2}}; proc c {n a b} {f [expr {$n+1}]}",
    "proc f n {subst {[f [expr {$n+1}]]}}",
    "proc f n {expr {[f [expr {$n+1}]]}}",
    "proc f n {dict for {k v} {a 1} {f [expr {$n+1}]}}",
    "proc f n {try {f [expr {$n+1}]} finally {}}",
]


@needs_tclsh
@pytest.mark.parametrize("proc", _RECURSIONS, ids=range(len(_RECURSIONS)))
def test_nesting_limit_on_small_c_stack(tmp_path, proc):
    same_as_tclsh(proc + "\nputs [list [catch {f 0} m] $m $::errorCode]\n", tmp_path,
                  timeout=120, stack=1 << 20)


def test_raised_tcl_limit_still_no_crash(tmp_path):
    # with the Tcl limit out of the way Python's own limit stops the
    # recursion: a Tcl error, never a signal
    out, err, rc = rqs("interp recursionlimit {} 1000000\n"
                       "proc f n {lsort -command [list c $n] {1 2}}\n"
                       "proc c {n a b} {f [expr {$n+1}]}\n"
                       "puts [list [catch {f 0} m] $m]\n", tmp_path, timeout=300)
    assert rc == 0, err.decode()
    assert out.decode() == "1 {too many nested evaluations (infinite loop?)}\n"


@needs_tclsh
def test_catch_sees_errors_of_inline_compiled_commands(tmp_path):
    # internal errors used to end the script through `catch`
    same_as_tclsh(textwrap.dedent("""\
        set a [expr {2**2000}]
        puts [list [catch {expr {$a*1.5}} m] $m]
        puts [list [catch {expr {fmod(inf,1)}} m] $m]
        puts [list [catch {set env() 1} m] $m]
        proc p {} {
            set a [expr {2**2000}]
            list [catch {expr {$a*1.5}} m] $m [catch {expr {fmod(inf,1)}} m] $m \\
                [catch {expr {(2**100000)/3.0}} m] $m
        }
        puts [p]
        puts [list [catch {try {expr {fmod(inf,1)}} on error {m} {set m}} m] $m]
        """), tmp_path)


@needs_tclsh
def test_huge_counts(tmp_path):
    same_as_tclsh(textwrap.dedent("""\
        foreach s {
            {time {set x 1} 18446744073709551616}
            {lrepeat 99999999999 x} {lrepeat 2147483648 x}
            {string repeat x 99999999999} {string repeat x 2147483648}
            {format %999999999999d 1} {format %.2147483648f 1}
            {after 99999999999999999999} {after 9223372036854775808}
            {clock add 0 99999999999999999999 seconds}
        } {
            puts [list $s [catch $s m] $m $::errorCode]
        }
        """), tmp_path, timeout=60)


def test_binary_format_huge_count_is_refused(tmp_path):
    # tclsh reads the count into a C int and allocates or misbehaves; rqs
    # refuses before allocating, with Tcl's message for an oversized value
    out, err, rc = rqs("foreach f {a99999999999 x99999999999 @99999999999} {\n"
                       "  puts [list [catch {binary format $f x} m] $m $::errorCode]\n}\n",
                       tmp_path, timeout=60)
    assert rc == 0, err.decode()
    assert out.decode().splitlines() == [
        "1 {max size for a Tcl value exceeded} {TCL MEMORY}"] * 3


@needs_tclsh
def test_invalid_utf8_in_script(tmp_path):
    # was a UnicodeEncodeError hiding the real error
    script = b"puts [string length \"\xff\xfe\"]\nputs \"\xe2\x82\"\nnosuch \xff\n"
    out, err, rc = rqs(script, tmp_path)
    t_out, t_err, t_rc = tclsh(script, tmp_path)
    assert (out, err, rc) == (t_out, t_err, t_rc)


@needs_tclsh
def test_error_variables_appear_with_the_first_error(tmp_path):
    same_as_tclsh("puts [info exists ::errorInfo][info exists ::errorCode]\n"
                  "catch {error x}\nputs [info exists ::errorInfo][info exists ::errorCode]\n",
                  tmp_path)


# The hang classes of the long fuzz run (docs/qa.md "Fuzzing"): each once took
# minutes (or seconds where tclsh takes none); now tclsh's outcome: stdout,
# exit status and the first line of stderr, in a catch the message,
# errorCode and errorInfo's first line.
_SHOW = "puts [list $r $m $::errorCode [lindex [split $::errorInfo \\n] 0]]\n"


def _nested(n, left, mid, right):
    return left * n + mid + right * n


_HANGS = {
    "brackets 900 deep in catch": "set r [catch {" + _nested(900, "[", "list 1", "]") + "} m]\n" + _SHOW,
    "brackets 1,000 deep at top level": _nested(1000, "[", "list 1", "]") + "\nputs no\n",
    "brackets past the compile limit": "".join(
        f"set r [catch {{{_nested(n, '[', 'list 1', ']')}}} m]\n" + _SHOW for n in (1253, 1254)),
    "brackets past it in a proc": "".join(
        f"proc p{n} {{}} {{{_nested(n, '[', 'list 1', ']')}}}\nset r [catch p{n} m]\n" + _SHOW
        for n in (1251, 1252)),
    "eval nested 2,000 deep": "set s {set a 1}\nfor {set i 0} {$i < 2000} {incr i} "
                              "{set s [list eval $s]}\nset r [catch {eval $s} m]\n" + _SHOW,
    "unknown handler calling unknown commands": "proc h {args} {nosuch2 {*}$args}\n"
        "namespace unknown {h pre}\nset r [catch {nosuch 4} m]\n" + _SHOW,
    "proc unknown calling unknown commands": "proc unknown {args} {nosuch2 {*}$args}\n"
        "set r [catch {nosuch 4} m]\n" + _SHOW,
    "lrepeat 100000000": "set l [lrepeat 100000000 0o777]\nputs [string range $l 0 20]\n"
                         "lrepeat 10000000 x\nputs done\n",
    "expr in expr 2,000 deep": "set s 1\nfor {set i 0} {$i < 2000} {incr i} "
        "{set s \"\\[expr {$s+1}\\]\"}\nset r [catch {expr $s} m]\n" + _SHOW,
    "if bodies past the compile limit": "".join(
        f"proc p{n} {{}} {{{_nested(n, 'if 1 {', 'set a 1', '}')}}}\nset r [catch p{n} m]\n" + _SHOW
        for n in (1251, 1252)),
}


@needs_tclsh
@pytest.mark.parametrize("script", list(_HANGS.values()), ids=list(_HANGS))
def test_former_hang(tmp_path, script):
    out, err, rc = rqs(script, tmp_path, timeout=240)
    assert rc >= 0, f"rqs killed by signal {-rc}"
    assert b"Traceback" not in err and b"internal error" not in err + out, err.decode()[-2000:]
    t_out, t_err, t_rc = tclsh(script, tmp_path)
    assert (out.decode(), rc, err.decode().split("\n")[0]) == \
        (t_out.decode(), t_rc, t_err.decode().split("\n")[0])


@needs_tclsh
def test_former_hang_dict_for_nested(tmp_path):
    """dict for nested 2,000 deep, eval'd (once 94 s): the nesting limit at
    once.  (tclsh counts the dict ensemble's dispatch as a level too and
    stops at half rqs's depth, with an unrelated message.)"""
    script = ("set s {set a 1}\nfor {set i 0} {$i < 2000} {incr i} "
              "{set s [list dict for {k v} {a 1} $s]}\nset r [catch {eval $s} m]\n" + _SHOW)
    out, err, rc = rqs(script, tmp_path, timeout=240)
    assert (out.decode(), rc) == ("1 {too many nested evaluations (infinite loop?)} "
                                  "{TCL LIMIT STACK} {too many nested evaluations "
                                  "(infinite loop?)}\n", 0), err.decode()[-2000:]


@needs_tclsh
def test_long_braced_word_with_a_lone_surrogate(tmp_path):
    """Found by the long fuzz run: a braced word of many brace runs holding
    ED A0 80 (decoded as a lone surrogate) made the block scan's encoding
    fail, an internal error."""
    body = b"{a} \xed\xa0\x80 " * 60
    script = b"proc p {} {" + body + b"}\nputs [string length [info body p]]\n" \
        b"puts [string length [list x {" + body + b"}]]\n"
    same_as_tclsh(script, tmp_path)


@needs_tclsh
def test_file_name_with_a_lone_surrogate(tmp_path):
    """Found by the long fuzz run: open of a name holding ED A0 80 was an
    internal error (Python cannot encode the lone surrogate); tclsh uses
    the bytes."""
    script = (b'catch {open "x\xed\xa0\x80y"} m; puts $m\nset f [open "z\xed\xa0\x80" w]\n'
              b'puts $f hi; close $f; puts [file exists "z\xed\xa0\x80"]\n')
    out, err, rc = rqs(script, tmp_path)
    assert b"Traceback" not in err and b"internal error" not in err + out, err.decode()
    t_out, _, t_rc = tclsh(script, tmp_path)
    assert (out, rc) == (t_out, t_rc)       # (bytes: the name's bytes are not UTF-8)


@needs_tclsh
def test_alias_name_with_a_lone_surrogate(tmp_path):
    """Found by the long fuzz run: interp aliases with an alias named by
    ED A0 80 was an internal error (its hash order encoded the name)."""
    script = (b'interp create c\nc alias "\xed\xa0\x80" set\nc alias b set\n'
              b'puts [llength [c aliases]]\nputs [llength [interp aliases c]]\n')
    same_as_tclsh(script, tmp_path)
