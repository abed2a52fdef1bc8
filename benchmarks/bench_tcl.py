"""Benchmark the Tcl interpreter against tclsh (issue 3's benchmark set).

    python3 benchmarks/bench_tcl.py [--inprocess] [--repeat N]

Each benchmark is one Tcl script, run under `python3 -m rqs SCRIPT` and
under /usr/bin/tclsh; the script times its own work with `clock
microseconds` so interpreter start-up is excluded, and prints the elapsed
microseconds.  The best of --repeat runs counts.  Prints each time, the
ratio rqs/tclsh, and the geometric mean of the ratios (target: <= 5, none
above 10, issue 16).  A benchmark that needs a command the interpreter
lacks (oo::class, coroutine) is skipped with a note.  --inprocess runs rqs inside this Python process instead.

A second table, GENERAL, times the same kinds of work in shapes that rqs's
special paths (leaf procs and methods, generator coroutines, the counted
loop around one `if`) do not take, with its own geometric mean: what
ordinary code costs, beside what the benchmark shapes cost.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

TIMER = """
set __t0 [clock microseconds]
%s
puts [expr {[clock microseconds] - $__t0}]
"""

BENCHMARKS = {
    "for-loop in proc (1M)": """
proc run {} {
    set n 0
    for {set i 0} {$i < 1000000} {incr i} {
        if {$i % 3 == 0} { incr n }
    }
    return $n
}
run
""",
    "for-loop top level (1M)": """
set n 0
for {set i 0} {$i < 1000000} {incr i} {
    if {$i % 3 == 0} { incr n }
}
""",
    "proc calls (100k)": """
proc add {a b} { return [expr {$a + $b}] }
proc run {} {
    set s 0
    for {set i 0} {$i < 100000} {incr i} { set s [add $s $i] }
    return $s
}
run
""",
    "lappend + lsort -integer (100k)": """
proc run {} {
    set l {}
    for {set i 0} {$i < 100000} {incr i} { lappend l [expr {($i * 7919) % 100003}] }
    return [llength [lsort -integer $l]]
}
run
""",
    "string map/append/length (100k)": """
proc run {} {
    set s ""
    set n 0
    for {set i 0} {$i < 100000} {incr i} {
        set t [string map {a b c d} "abc$i"]
        append s $t
        incr n [string length $t]
    }
    return [list $n [string length $s]]
}
run
""",
    "fib 25 (recursive)": """
proc fib {n} {
    if {$n < 2} { return $n }
    return [expr {[fib [expr {$n - 1}]] + [fib [expr {$n - 2}]]}]
}
fib 25
""",
    "dict incr (200k)": """
proc run {} {
    set d [dict create]
    for {set i 0} {$i < 200000} {incr i} { dict incr d [expr {$i % 100}] }
    return [dict size $d]
}
run
""",
    "array incr (200k)": """
proc run {} {
    for {set i 0} {$i < 200000} {incr i} { incr a([expr {$i % 100}]) }
    return [array size a]
}
run
""",
    "TclOO method call (100k)": """
oo::class create Acc {
    variable n
    constructor {} { set n 0 }
    method add {k} { incr n $k }
}
proc run {} {
    set a [Acc new]
    for {set i 0} {$i < 100000} {incr i} { $a add $i }
    return [$a add 0]
}
run
""",
    "coroutine switch (20k)": """
proc gen {} { set i 0; while 1 { yield [incr i] } }
proc run {} {
    coroutine g gen
    set s 0
    for {set i 0} {$i < 20000} {incr i} { incr s [g] }
    return $s
}
run
""",
}

# The same work in shapes that rqs's special paths do not take: a leaf proc
# or method (rqs.tcl.proc_leaf, oo_leaf), a generator coroutine
# (coroutine_gen) and the counted loop around one `if` (loop_gen) are
# compiled specially, and four benchmarks above are such shapes.  These
# show what ordinary code of the same kind costs; their geometric mean is
# printed apart (issue 16's target is over the set above).
GENERAL = {
    "proc calls, two-command body (100k)": """
proc add {a b} { set c [expr {$a + $b}]; return $c }
proc run {} {
    set s 0
    for {set i 0} {$i < 100000} {incr i} { set s [add $s $i] }
    return $s
}
run
""",
    "for-loop in proc, if/else body (1M)": """
proc run {} {
    set n 0
    set m 0
    for {set i 0} {$i < 1000000} {incr i} {
        if {$i % 3 == 0} { incr n } else { incr m }
    }
    return $n
}
run
""",
    "TclOO method with an if (100k)": """
oo::class create Acc {
    variable n
    constructor {} { set n 0 }
    method add {k} { if {$k >= 0} { incr n $k } }
}
proc run {} {
    set a [Acc new]
    for {set i 0} {$i < 100000} {incr i} { $a add $i }
    return [$a add 0]
}
run
""",
    "coroutine switch, body calls a proc (20k)": """
proc step {i} { return [incr i] }
proc gen {} { set i 0; while 1 { set i [step $i]; yield $i } }
proc run {} {
    coroutine g gen
    set s 0
    for {set i 0} {$i < 20000} {incr i} { incr s [g] }
    return $s
}
run
""",
}

# a benchmark whose commands an interpreter lacks is skipped, not failed
REQUIRES = {"TclOO method call (100k)": "oo::class", "coroutine switch (20k)": "coroutine",
            "TclOO method with an if (100k)": "oo::class",
            "coroutine switch, body calls a proc (20k)": "coroutine"}
SKIP = "skipped"
GUARD = 'if {[info commands %s] eq ""} { puts %s; exit }\n'


def script_text(name, text):
    """The benchmark script for `name`, guarded by the command it needs."""
    need = REQUIRES.get(name)
    return (GUARD % (need, SKIP) if need else "") + TIMER % text


def elapsed(output):
    """Seconds from a benchmark's output, None if it was skipped."""
    last = output.split()[-1]
    return None if last == SKIP else int(last) / 1e6


def run_script(cmd, text):
    with tempfile.NamedTemporaryFile("w", suffix=".tcl", delete=False) as fh:
        fh.write(text)
        path = fh.name
    try:
        out = subprocess.run(cmd + [path], capture_output=True, text=True, timeout=900)
        if out.returncode != 0:
            raise RuntimeError(f"{cmd[0]} failed: {out.stderr}")
        return elapsed(out.stdout)
    finally:
        os.unlink(path)


def run_inprocess(text):
    import io
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
    from rqs.tcl import Interp, TclExit
    interp = Interp()
    interp.stdout = io.StringIO()
    try:
        interp.eval(text)
    except TclExit:
        pass
    return elapsed(interp.stdout.getvalue())


def best(times):
    """The best of repeated times (None: skipped)."""
    return None if None in times else min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--inprocess", action="store_true")
    ap.add_argument("--only", default=None, help="substring of a benchmark name")
    args = ap.parse_args()
    tclsh = shutil.which("tclsh") or "/usr/bin/tclsh"
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    env_cmd = [sys.executable, "-m", "rqs"]
    os.environ["PYTHONPATH"] = root + os.pathsep + os.environ.get("PYTHONPATH", "")
    print(f"{'benchmark':42s} {'tclsh s':>9s} {'rqs s':>9s} {'ratio':>7s}")
    for title, table in (("", BENCHMARKS), ("general shapes (see GENERAL)", GENERAL)):
        if title:
            print(title)
        ratios = []
        for name, text in table.items():
            if args.only and args.only not in name:
                continue
            r = compare(name, text, tclsh, env_cmd, args)
            if r is not None:
                ratios.append(r)
        if ratios:
            gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
            print(f"{'geometric mean':42s} {'':9s} {'':9s} {gm:7.1f}")
            print(f"max ratio {max(ratios):.1f}")


def compare(name, text, tclsh, env_cmd, args):
    """Time one benchmark under tclsh and rqs; print and return the ratio
    (None: skipped)."""
    text = script_text(name, text)
    t_tcl = best([run_script([tclsh], text) for _ in range(args.repeat)])
    if args.inprocess:
        t_rqs = best([run_inprocess(text) for _ in range(args.repeat)])
    else:
        t_rqs = best([run_script(env_cmd, text) for _ in range(args.repeat)])
    if t_rqs is None or t_tcl is None:
        print(f"{name:42s} skipped: {REQUIRES[name]} is missing", flush=True)
        return None
    r = t_rqs / t_tcl
    print(f"{name:42s} {t_tcl:9.3f} {t_rqs:9.3f} {r:7.1f}", flush=True)
    return r

if __name__ == "__main__":
    main()
