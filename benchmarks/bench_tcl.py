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
ordinary code costs, beside what the benchmark shapes cost.  A third,
PROGRAMS, times six small programs as people write them (word counts,
recursion over lists, a class, regexp parsing, an array sieve, a
serializer), with nothing in rqs made for their shapes.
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

# Small programs as people write them (issue 16): nothing in them was
# written for, or has a path compiled for, its shape; the honest measure of
# what ordinary Tcl code costs under rqs.  Printed as a third table with its
# own geometric mean.
PROGRAMS = {
    "word frequency (40k words, dict)": r"""
proc words {n} {
    set syl {ka lo mi ne ru so ta vi}
    set out {}
    set x 7
    for {set i 0} {$i < $n} {incr i} {
        set x [expr {($x * 1103515245 + 12345) % 2147483648}]
        set w [lindex $syl [expr {$x % 8}]][lindex $syl [expr {($x >> 3) % 8}]]
        lappend out $w
    }
    return $out
}
proc freq {text} {
    set d [dict create]
    foreach w $text { dict incr d $w }
    set pairs {}
    dict for {w c} $d { lappend pairs [list $w $c] }
    return [lrange [lsort -integer -decreasing -index 1 $pairs] 0 4]
}
freq [words 40000]
""",
    "n-queens 7 (recursion, lists)": r"""
proc safe {qs col} {
    set row [llength $qs]
    set r 0
    foreach c $qs {
        if {$c == $col || abs($c - $col) == $row - $r} { return 0 }
        incr r
    }
    return 1
}
proc queens {n qs} {
    if {[llength $qs] == $n} { return 1 }
    set count 0
    for {set c 0} {$c < $n} {incr c} {
        if {[safe $qs $c]} {
            incr count [queens $n [concat $qs $c]]
        }
    }
    return $count
}
queens 7 {}
""",
    "RPN over a Stack class (36k tokens)": r"""
oo::class create Stack {
    variable items
    constructor {} { set items {} }
    method push {x} { lappend items $x; return [llength $items] }
    method pop {} {
        set x [lindex $items end]
        set items [lrange $items 0 end-1]
        return $x
    }
    method size {} { llength $items }
}
proc rpn {tokens} {
    set s [Stack new]
    foreach tok $tokens {
        switch -- $tok {
            + { $s push [expr {[$s pop] + [$s pop]}] }
            * { $s push [expr {[$s pop] * [$s pop]}] }
            default { $s push $tok }
        }
    }
    set r [$s pop]
    $s destroy
    return $r
}
set toks {}
for {set i 0} {$i < 3000} {incr i} { lappend toks $i [expr {$i % 5}] * + }
set toks [linsert $toks 0 0]
for {set k 0} {$k < 3} {incr k} { rpn $toks }
""",
    "parse key=value lines (20k, regexp)": r"""
proc parse {text} {
    set d {}
    foreach line [split $text \n] {
        if {[regexp {^\s*(\w+)\s*=\s*(.*)$} $line -> k v]} {
            dict lappend d $k [string trim $v]
        }
    }
    set out {}
    foreach k [lsort [dict keys $d]] { append out [format "%-8s %d\n" $k [llength [dict get $d $k]]] }
    return $out
}
set lines {}
for {set i 0} {$i < 20000} {incr i} { lappend lines "key[expr {$i % 37}] = value $i" }
set text [join $lines \n]
parse $text
""",
    "sieve 60k (while, array)": r"""
proc sieve {n} {
    set i 2
    while {$i * $i <= $n} {
        if {![info exists composite($i)]} {
            set j [expr {$i * $i}]
            while {$j <= $n} { set composite($j) 1; incr j $i }
        }
        incr i
    }
    set count 0
    for {set i 2} {$i <= $n} {incr i} { if {![info exists composite($i)]} { incr count } }
    return $count
}
sieve 60000
""",
    "recursive serializer (lists, strings)": r"""
proc tojson {v depth} {
    if {$depth == 0} { return "\"[string map {\" \\\"} $v]\"" }
    set parts {}
    foreach e $v { lappend parts [tojson $e [expr {$depth - 1}]] }
    return "\[[join $parts ,]\]"
}
set data {}
for {set i 0} {$i < 30} {incr i} { set row {}; for {set j 0} {$j < 30} {incr j} { lappend row [list a$i b$j {c"d}] }; lappend data $row }
for {set k 0} {$k < 3} {incr k} { tojson $data 3 }
""",
}

# a benchmark whose commands an interpreter lacks is skipped, not failed
REQUIRES = {"TclOO method call (100k)": "oo::class", "coroutine switch (20k)": "coroutine",
            "TclOO method with an if (100k)": "oo::class",
            "coroutine switch, body calls a proc (20k)": "coroutine",
            "RPN over a Stack class (36k tokens)": "oo::class"}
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
    for title, table in (("", BENCHMARKS), ("general shapes (see GENERAL)", GENERAL),
                         ("small programs (see PROGRAMS)", PROGRAMS)):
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
