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


def _random_hierarchy(rng, case):
    """A script of random classes (superclasses, mixins, filters, unexported
    methods) and objects, printing call chains and results."""
    p = f"T{case}_"
    out = []
    ncls = rng.randrange(2, 7)
    for k in range(ncls):
        name = f"{p}K{k}"
        body = []
        supers = rng.sample(range(k), rng.randrange(0, min(k, 2) + 1)) if k else []
        if supers:
            body.append("superclass " + " ".join(f"{p}K{s}" for s in supers))
        if rng.random() < 0.7:
            body.append(f'method m {{}} {{ if {{[self next] eq ""}} {{ return K{k} }}; '
                        f'return "K{k}([next])" }}')
        if rng.random() < 0.2:
            body.append("unexport m")
        if rng.random() < 0.3:
            body.append(f'method F{k} args {{ return "F{k}<[next {{*}}$args]>" }}')
            body.append(f"filter F{k}")
        out.append(f"catch {{oo::class create {name} {{{'; '.join(body)}}}}} r; puts $r")
        if k and rng.random() < 0.3:
            mx = rng.randrange(k)
            out.append(f"catch {{oo::define {name} mixin {p}K{mx}}} r; puts $r")
    for j in range(3):
        obj = f"{p}o{j}"
        out.append(f"catch {{{p}K{rng.randrange(ncls)} create {obj}}} r; puts $r")
        if rng.random() < 0.4:
            out.append(f"catch {{oo::objdefine {obj} mixin {p}K{rng.randrange(ncls)}}} r; "
                       f"puts $r")
        if rng.random() < 0.3:
            out.append(f'catch {{oo::objdefine {obj} method m {{}} {{ return "obj([next])" }}}}')
        for cmd in (f"{obj} m", f"info object call {obj} m", f"{obj} nosuch",
                    f"lsort [info object methods {obj} -all -private]"):
            out.append(f"puts [list [catch {{{cmd}}} r] $r]")
    return "\n".join(out)


@pytest.mark.skipif(TCLSH is None, reason="tclsh not installed")
def test_random_hierarchies_call_chains_match_tclsh():
    rng = random.Random(8)
    script = "\n".join(_random_hierarchy(rng, case) for case in range(40)) + "\n"
    interp = Interp()
    out = []
    interp.register("puts", lambda i, argv: out.append(argv[1]))
    interp.eval(script)
    expected = _tclsh(script).split("\n")[:-1]
    for got, want, in zip(out, expected):
        assert got == want
    assert len(out) == len(expected)


_BODIES = ["{return [self]}", "{next}", "{my m}", "{self class}", "{self next}", "{nextto C}",
           "{my destroy}", "{return [self call]}", "{self caller}", "{oo::define C superclass D}",
           "{oo::objdefine [self] mixin E}", "{my variable v; incr v}", "{error boom}",
           "{self filter}", "{self target}", "{next {*}$args}", "{uplevel 1 {self}}",
           "{[self] destroy; return x}", "{D destroy}", "{return -code break}",
           "{tailcall my n}", "{oo::copy [self]}", "{info object call [self] m}"]
_NAMES = ["m", "n", "Priv", "f", "unknown", "destroy", "<cloned>", "eval", "create", "new"]
_CLASSES = ["C", "D", "E", "M", "oo::object", "oo::class"]
_OBJECTS = ["o", "p", "q", "C", "D", "M"]


def _random_command(rng):
    c, o, n, b = (rng.choice(_CLASSES), rng.choice(_OBJECTS), rng.choice(_NAMES),
                  rng.choice(_BODIES))
    some = " ".join(rng.sample(_CLASSES + _NAMES, rng.randrange(0, 3)))
    return rng.choice([
        f"oo::define {c} method {n} {rng.choice(['{}', '{args}', '{x}'])} {b}",
        f"oo::objdefine {o} method {n} {{args}} {b}",
        f"oo::define {c} {rng.choice(['superclass', 'mixin', 'filter', 'variable'])} "
        f"{rng.choice(['-append', '-set', '-clear', ''])} {some}",
        f"oo::objdefine {o} {rng.choice(['mixin', 'filter', 'variable', 'class'])} {some}",
        f"{o} {n} {rng.choice(['', '1', '1 2'])}",
        f"{c} {rng.choice(['create', 'new'])} {rng.choice(['o', 'p', 'q', 'r'])}",
        f"info object {rng.choice(['call', 'class', 'methods', 'mixins', 'vars', 'definition'])}"
        f" {o} {rng.choice(_NAMES + ['-all', ''])}",
        f"info class {rng.choice(['call', 'superclasses', 'instances', 'methods', 'mixins'])}"
        f" {c} {rng.choice(_NAMES + ['-all', ''])}",
        f"oo::define {c} {rng.choice(['constructor {} ', 'destructor '])}{b}",
        f"{o} destroy", f"oo::copy {o}", f"rename {o} {{}}",
        f"oo::define {c} {rng.choice(['export', 'unexport', 'deletemethod'])} {n}",
        f"oo::define {c} renamemethod {n} {rng.choice(_NAMES)}",
        f"namespace delete [info object namespace {o}]",
    ])


def test_random_definitions_never_fail_inside_python():
    # any sequence of definitions, calls and destructions gives Tcl results
    # or Tcl errors, never a Python exception (an "internal error")
    rng = random.Random(16)
    for _ in range(25):
        interp = Interp()
        interp.eval("oo::class create C { method m {} { return m } }; "
                    "oo::class create D { superclass C }; oo::class create E; "
                    "oo::class create M { superclass oo::class }; C create o; D create p; "
                    "E create q")
        for _ in range(40):
            cmd = _random_command(rng)
            try:
                interp.eval(cmd)
            except TclError as e:
                assert "RQS INTERNAL" not in str(e.errorcode), (cmd, e.errorinfo)
        assert interp.eval("expr {1 + 2}") == "3"
