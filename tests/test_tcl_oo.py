"""TclOO beyond the differential scripts (tests/tcl_scripts/core/oo_*.tcl):
the listing order of method tables against tclsh for random names, the
interpreter staying intact after bad definitions, the Python API's view of
objects, the nesting limit through methods, and the cost of a method call
relative to a proc call."""

import random
import shutil
import subprocess
import time

import pytest

from rqs import Interp
from rqs.tcl import TclError

TCLSH = shutil.which("tclsh")


def _tclsh(script):
    p = subprocess.run([TCLSH], input=script, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return p.stdout


@pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")
def test_method_listing_order_matches_tclsh():
    # `info class methods` lists a Tcl hash table unsorted: its order
    # depends on the names, the table's growth and deletions
    rng = random.Random(16)
    lines = []
    for case in range(12):
        cls = f"C{case}"
        lines.append(f"oo::class create {cls}")
        names = set()
        for _ in range(rng.randrange(1, 60)):
            n = "".join(rng.choice("abcdefgxyzAB_") for _ in range(rng.randrange(1, 9)))
            names.add(n)
            lines.append(f"oo::define {cls} method {n} {{}} {{}}")
        for n in rng.sample(sorted(names), len(names) // 3):
            lines.append(f"oo::define {cls} deletemethod {n}")
        lines.append(f"puts [info class methods {cls} -private]")
        lines.append(f"oo::objdefine {cls} method {rng.choice(sorted(names))} {{}} {{}}")
        lines.append(f"puts [info object methods {cls} -private]")
    script = "\n".join(lines) + "\n"
    interp = Interp()
    out = []
    interp.register("puts", lambda i, argv: out.append(argv[1]))
    interp.eval(script)
    assert "\n".join(out) + "\n" == _tclsh(script)


@pytest.mark.parametrize("bad", [
    "oo::define C method",
    "oo::define C superclass C",
    "oo::define C superclass nosuch",
    "oo::define C mixin C",
    "oo::define C {method m {} {}; error halfway}",
    "oo::define C constructor {a b c",
    "oo::objdefine c class nosuch",
    "C create c",
    "oo::copy nosuch",
    "c nosuch",
    "info object class nosuch",
])
def test_bad_definitions_leave_objects_intact(bad):
    interp = Interp()
    interp.eval("oo::class create C { variable v; constructor {} { set v 1 }; "
                "method get {} { return $v } }; C create c")
    with pytest.raises(TclError):
        interp.eval(bad)
    assert interp.eval("c get") == "1"
    assert interp.eval("info object class c") == "::C"
    assert interp.eval("info class superclasses C") == "::oo::object"
    assert interp.eval("[C new] get") == "1"


def test_python_api_sees_objects():
    interp = Interp()
    interp.eval("oo::class create C { destructor { set ::gone [self] } }; C create obj")
    assert interp.has_command("obj")
    assert "obj" in interp.command_names()
    # removing the command from Python destroys the object, destructor included
    interp.unregister("obj")
    assert interp.get_var("gone") == "::obj"
    assert interp.eval("info class instances C") == ""


def test_nesting_limit_through_methods():
    interp = Interp()
    interp.eval("oo::class create R { method down {n} { my down [incr n] } }")
    with pytest.raises(TclError) as e:
        interp.eval("[R new] down 0")
    assert "too many nested evaluations" in e.value.message
    assert interp.eval("expr {1 + 1}") == "2"


def test_method_call_costs_about_a_proc_call():
    # the two loops are timed in the same process, best of three, so the
    # ratio holds under load; tclsh's own ratio is about 1.5-2
    interp = Interp()
    interp.eval("""
        oo::class create C { method m {} {} }
        C create o
        proc p {} {}
        proc viaMethod {n} { for {set i 0} {$i < $n} {incr i} { o m } }
        proc viaProc {n} { for {set i 0} {$i < $n} {incr i} { p } }
    """)

    def best(cmd):
        times = []
        for _ in range(3):
            t = time.perf_counter()
            interp.eval(cmd)
            times.append(time.perf_counter() - t)
        return min(times)

    ratio = best("viaMethod 20000") / best("viaProc 20000")
    assert ratio < 2.5, ratio
