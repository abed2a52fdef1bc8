"""Coroutines beyond what a differential script shows (tests/tcl_scripts/core/coro_*.tcl
compare the language with tclsh): Ctrl-C inside a coroutine, no thread left
behind, the interpreter's frame stack restored after errors.  Each runs with
both designs of rqs.tcl.coroutine: greenlets, and the thread fallback used
where greenlet is not installed."""

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

import rqs.tcl.coroutine as coroutine
from rqs.tcl import Interp, TclError

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
from tcl_diff import check_script, scripts  # noqa: E402

DESIGNS = ["greenlet", "thread"]


@pytest.fixture(params=DESIGNS)
def design(request, monkeypatch):
    """Which design coroutines use: greenlet (when installed) or threads."""
    if request.param == "greenlet" and coroutine.greenlet is None:
        pytest.skip("greenlet not installed")
    monkeypatch.setattr(coroutine, "USE_GREENLET", request.param == "greenlet")
    return request.param


# `python3 -m rqs SCRIPT` with the design chosen
_RUN_RQS = ("import runpy, sys, rqs.tcl.coroutine as c; c.USE_GREENLET = sys.argv[1] == 'greenlet'; "
            "del sys.argv[1]; runpy.run_module('rqs', run_name='__main__', alter_sys=True)")


def _interrupted(script, tmp_path, design):
    """Run script under rqs, Ctrl-C it once it printed 'ready'; (rc, stderr)."""
    path = tmp_path / "s.tcl"
    path.write_text(script)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.Popen([sys.executable, "-c", _RUN_RQS, design, str(path)],
                         stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.2)
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("Ctrl-C did not stop the coroutine")
    return p.returncode, err


def test_ctrl_c_in_a_coroutine_stops_it_as_in_plain_code(tmp_path, design):
    plain = _interrupted("puts ready; flush stdout; while 1 {}\n", tmp_path, design)
    coro = _interrupted("coroutine c apply {{} {puts ready; flush stdout; while 1 {}}}\n",
                        tmp_path, design)
    nested = _interrupted("coroutine a apply {{} {coroutine b apply {{} "
                          "{puts ready; flush stdout; while 1 {}}}}}\n", tmp_path, design)
    # a generator proc's coroutine runs on its resumer's stack (coroutine_gen)
    gen = _interrupted("proc spin {} { yield; while 1 {} }\n"
                       "coroutine c spin; puts ready; flush stdout; c\n", tmp_path, design)
    assert plain[0] == 130
    assert coro == plain and nested == plain and gen == plain


# a generator proc (its coroutine runs on the resumer's stack, coroutine_gen)
# and one that is not
@pytest.mark.parametrize("body", ["yield; while 1 {}", "yield; while 1 { list [info level] }"])
def test_interrupt_leaves_the_interpreter_usable(design, body):
    interp = Interp()
    interp.eval(f"proc spin {{}} {{ {body} }}; coroutine c spin")

    def interrupt():
        time.sleep(0.3)
        # what SIGINT leads to: the main thread's handler passes it on to the
        # running coroutine's thread (Coroutine._wait), or it stays there
        target = interp.coroutine
        tid = threading.main_thread().ident if target is None else target.tid
        import ctypes
        ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(tid),
                                                   ctypes.py_object(KeyboardInterrupt))
    t = threading.Thread(target=interrupt)
    t.start()
    with pytest.raises(KeyboardInterrupt):
        interp.eval("c")
    t.join()
    assert interp.frame is interp.global_frame and interp.coroutine is None
    assert interp.eval("info commands c") == ""
    assert interp.eval("coroutine d apply {{} {yield [info level]}}") == "1"


def test_no_thread_is_left_behind(design):
    before = threading.active_count()
    interp = Interp()
    interp.eval("""
        proc gen {} { yield 1; yield 2; return 3 }
        for {set i 0} {$i < 20} {incr i} {
            coroutine done$i gen; done$i; done$i
            coroutine held$i gen
        }
        for {set i 0} {$i < 20} {incr i} { rename held$i {} }
        coroutine last gen
        namespace eval ns { coroutine inns ::gen }
        namespace delete ns
        rename last {}
    """)
    deadline = time.time() + 10
    while threading.active_count() > before and time.time() < deadline:
        time.sleep(0.05)
    assert threading.active_count() == before


def test_errors_restore_the_frame_stack(design):
    interp = Interp()
    interp.eval("proc p {} { yield [info level]; error bad }; "
                "proc q {} { coroutine c p; return [list [info level] [c]] }")
    with pytest.raises(TclError) as e:
        interp.eval("q")
    assert e.value.message == "bad"
    assert interp.frame is interp.global_frame and interp.depth == 0
    assert interp.eval("info level") == "0"


@pytest.mark.parametrize("path", [p for p in scripts("core") if p.name.startswith("coro_")],
                         ids=lambda p: p.name)
def test_differential_scripts_with_each_design(path, design):
    check_script(path)


def test_greenlets_start_no_thread():
    if coroutine.greenlet is None:
        pytest.skip("greenlet not installed")
    assert coroutine.USE_GREENLET
    before = threading.active_count()
    interp = Interp()
    interp.eval("proc gen {} { yield 1; yield 2 }; coroutine g gen")
    assert threading.active_count() == before
    assert interp.eval("list [g] [g]") == "2 {}"


def test_generator_procs_run_as_python_generators():
    """Which bodies coroutine_gen takes (the others run on a stack of their
    own); what they do, and what a redefinition while one is suspended does,
    is compared with tclsh by tcl_scripts/core/coro_generator.tcl."""
    import rqs.tcl.coroutine_gen as coroutine_gen
    interp = Interp()
    interp.eval("""
        proc gen {} { set i 0; while 1 { yield [incr i] } }
        proc acc {n} { for {set i 0} {$i < $n} {incr i} { set x [yield $i]; lappend l $x } }
        proc calls {} { while 1 { yield [list a [llength {b c}]] } }
        proc prints {} { while 1 { puts x; yield } }
        proc funcs {} { while 1 { yield [expr {abs(-1)}] } }
        proc glob {} { while 1 { yield [incr ::n] } }
    """)
    argv = {"gen": ["gen"], "acc": ["acc", "2"], "calls": ["calls"], "prints": ["prints"],
            "funcs": ["funcs"], "glob": ["glob"]}
    taken = {name: coroutine_gen.start(interp, interp.lookup_command(name), args,
                                       coroutine.cmd_yield) is not None
             for name, args in argv.items()}
    assert taken == {"gen": True, "acc": True, "calls": True, "prints": False, "funcs": False,
                     "glob": False}


def test_generator_bodies_may_call_procs_that_cannot_yield():
    """A body calling a proc is a generator when that proc (and whatever it
    calls) cannot reach a yield or other Tcl code, and a foreach of one
    variable may hold a yield; tcl_scripts/core/coro_gen_calls.tcl and
    coro_gen_foreach.tcl compare what such coroutines do with tclsh."""
    import rqs.tcl.coroutine_gen as coroutine_gen
    interp = Interp()
    interp.eval("""
        proc step {i} { return [incr i] }
        proc fact {n} { if {$n < 2} { return 1 }; set m [fact [expr {$n-1}]]; return [expr {$n * $m}] }
        proc outer {i} { return [list [step $i] [fact 3]] }
        proc yields {i} { yield $i; return $i }
        proc viayield {i} { return [yields $i] }
        proc prints {i} { puts $i; return $i }
        proc calls {} { set i 0; while 1 { set i [step $i]; yield [outer $i] } }
        proc deep {} { while 1 { yield [viayield 1] } }
        proc out {} { while 1 { yield [prints 1] } }
        proc unknown_cmd {} { while 1 { yield [nosuch 1] } }
        proc each {} { foreach x [list 1 2] { foreach y {a b} { yield $x$y } } }
        proc sums {} { foreach x {1 2} { yield [total $x 3] } }
        proc total {args} { set s 0; foreach a $args { incr s $a }; return $s }
        proc twovars {} { foreach {x y} {1 2} { yield $x } }
    """)
    names = ("calls", "deep", "out", "unknown_cmd", "each", "sums", "twovars")
    taken = {name: coroutine_gen.start(interp, interp.lookup_command(name), [name],
                                       coroutine.cmd_yield) is not None for name in names}
    assert taken == {"calls": True, "deep": False, "out": False, "unknown_cmd": False,
                     "each": True, "sums": True, "twovars": False}
