"""interp beyond what a differential script can show: limits stop runaway
children (in bounded time), shared channels, the Python side of aliases, the
safe set against tclsh's, and no cost for an interpreter without children."""

import shutil
import subprocess
import time

import pytest

from rqs.tcl.interp_record import ASSOC_KEY
from rqs.tcl.errors import TclError
from rqs.tcl.interp import Interp

TCLSH = shutil.which("tclsh")


def error_of(interp, script):
    with pytest.raises(TclError) as info:
        interp.eval(script)
    return info.value


def test_no_children_no_cost():
    interp = Interp()
    interp.eval("proc f {n} {expr {$n + 1}}; f 1")
    assert ASSOC_KEY not in interp.assoc
    interp.eval("interp create c; interp delete c")
    assert interp.eval("interp children") == ""


@pytest.mark.parametrize("body", ["while 1 {}", "while 1 {catch {while 1 {}}}",
                                  "proc p {} {p}; while 1 {catch p}",
                                  "coroutine co apply {{} {yield; while 1 {}}}; co"])
def test_time_limit_stops_a_runaway_child(body):
    interp = Interp()
    interp.eval("interp create c")
    interp.eval("c limit time -seconds [expr {[clock seconds] + 1}] -granularity 1")
    t0 = time.monotonic()
    e = error_of(interp, f"c eval {{{body}}}")
    assert time.monotonic() - t0 < 10
    assert (e.message, e.errorcode) == ("time limit exceeded", "TCL LIMIT TIME")
    # the parent is unaffected, the child refuses until the limit is lifted
    assert interp.eval("expr {1 + 1}") == "2"
    assert error_of(interp, "c eval {set x 1}").message == "time limit exceeded"
    interp.eval("c limit time -seconds {}")
    assert interp.eval("c eval {set x 1}") == "1"


def test_command_limit_and_its_handler():
    interp = Interp()
    interp.eval("interp create c; set calls 0")
    interp.eval("proc raise {} {incr ::calls; c limit commands -value [expr {"
                "[c limit commands -value] + 100000}]}")
    e = error_of(interp, "c limit commands -value 200; c eval {while 1 {pid}}")
    assert (e.message, e.errorcode) == ("command count limit exceeded", "TCL LIMIT COMMANDS")
    interp.eval("c limit commands -value {}")
    # a handler that raises the limit lets the script go on
    interp.eval("c limit commands -value 200 -command raise")
    assert interp.eval("c eval {set n 0; while {$n < 300} {incr n}; set n}") == "300"
    assert int(interp.eval("set calls")) >= 1


def test_shared_channel_survives_the_childs_close(tmp_path):
    interp = Interp()
    path = tmp_path / "log.txt"
    interp.eval(f"set f [open {path} w]; interp create c; interp share {{}} $f c")
    interp.eval('c eval [list puts $f "from child"]; c eval [list close $f]')
    interp.eval('puts $f "from parent"; close $f')
    assert path.read_text() == "from child\nfrom parent\n"
    interp.eval(f"set g [open {path}]; interp transfer {{}} $g c")
    assert error_of(interp, "gets $g").errorcode.startswith("TCL LOOKUP CHANNEL")
    assert interp.eval("c eval [list gets $g]") == "from child"
    interp.eval("interp delete c")          # closes the channel it owns


def test_alias_to_a_python_command():
    interp = Interp()
    seen = []

    def record_args(interp_, argv):
        seen.append(argv[1:])
        return len(argv) - 1
    interp.register("py_count", record_args)
    interp.eval("interp create -safe s; interp alias s count {} py_count fixed")
    assert interp.eval("s eval {count a b}") == "3"
    assert seen == [["fixed", "a", "b"]]
    # errors of the Python side reach the child as Tcl errors it can catch
    interp.register("py_fail", lambda i, argv: (_ for _ in ()).throw(TclError("nope")))
    interp.eval("interp alias s fail {} py_fail")
    assert interp.eval("s eval {list [catch fail m] $m}") == "1 nope"


def test_recursionlimit_is_the_nesting_limit():
    interp = Interp()
    interp.eval("interp create c; c recursionlimit 40")
    assert interp.eval("c eval {proc r {n} {r [incr n]}; catch {r 0} m; set m}") == \
        "too many nested evaluations (infinite loop?)"
    assert interp.eval("interp create {c d}; interp recursionlimit {c d}") == "40"


@pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")
def test_safe_hidden_set_is_tclshs():
    """`interp hidden` of a safe interpreter: tclsh's list, less the commands
    rqs does not have at all (load, unload, socket)."""
    script = "puts [lsort [[interp create -safe] hidden]]"
    theirs = subprocess.run([TCLSH], input=script, capture_output=True, text=True,
                            timeout=30).stdout.split()
    interp = Interp()
    have = set(interp.eval("info commands").split())
    expected = [c for c in theirs if c.startswith("tcl:") or c in have]
    assert interp.eval("lsort [[interp create -safe] hidden]").split() == expected
