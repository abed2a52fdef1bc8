"""Fuzz the rqs shell as an attacker and a careless user would (issue 18).

    nice -n 19 python3 scripts/fuzz.py --scripts 50000 --compare 2000 --seed 1 \
        --report fuzz-report.json

Generates scripts of six classes (seeded, so a run can be repeated):

  mutated  a differential test script (tests/tcl_scripts) with a few random edits
  random   a random sequence of Tcl commands with random arguments
  nesting  deep nesting: brackets, braces, parentheses, eval/uplevel/proc recursion
  numbers  huge and odd numbers where counts, widths, indices and sizes go
  bytes    invalid UTF-8, NUL and control bytes in commands, names and values
  rqs      bad inputs to the RQS commands (volumes, surfaces, metrics, GL)

and runs each in a fresh interpreter (the shell's, rqs.shell.make_interp) inside
worker processes with a memory limit (RLIMIT_AS) and a time limit per script,
counting

  crashes    a worker killed by a signal (SIGSEGV, SIGABRT, ...)
  internal   "internal error" or a Python traceback reaching the user: in the
             output, in ::errorInfo (a catch that caught one), or a non-Tcl
             exception escaping the interpreter
  hangs      past the time limit where tclsh, given the same script, finishes
             (a nesting form deeper than one that hung is counted without a run:
             hangs_inferred)

`--compare N` also runs N mutated scripts under tclsh and under `python3 -P
-m rqs`, each in a copy of its script's directory, and counts those whose
stdout or exit status differ. tclsh runs each twice: a script whose output
differs between the two (times, after ids, ...) is counted as unstable and
not compared. Findings go to the report with their scripts.
"""

import argparse
import json
import os
import random
import resource
import select
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCRIPTS = ROOT / "tests" / "tcl_scripts"
TIME_LIMIT = 15.0           # seconds per script (rqs's backtracking regexps stop at 10)
MEMORY_LIMIT = 3 << 30      # bytes of address space per worker
CLASSES = ("mutated", "random", "nesting", "numbers", "bytes", "rqs")
# Scripts that touch what lies outside their directory are not mutated.
UNSAFE = ("exec", "file delete", "socket", "cd ", "file rename", "glob", "open |", "exit")

# ---------------------------------------------------------------- generation

HUGE = ["9223372036854775807", "9223372036854775808", "-9223372036854775809",
        "18446744073709551616", "1e308", "1e309", "-inf", "inf", "nan", "NaN", "0x7fffffff",
        "2147483648", "4294967296", "1" + "0" * 40, "-0", "0o777", "0b1", "1_000",
        "99999999999999999999999", "1.7976931348623157e308", "5e-324", "end+9223372036854775807",
        "end-9223372036854775808", "-1", "0", "1", "2", "100000000", "1000000000000"]
WORDS = ["a", "b", "x", "{}", "{a b c}", "{1 2 3}", "\"\"", "::", "::x", "x(1)", "a(b)",
         "{$x}", "[list 1 2]", "\\n", "%s", "%d", "%*d", "%999999999d", "-nocase", "-all",
         "-start", "--", "-index", "end", "end-1", "{a {b c}}", "\\{", "\\}", "\\[", "{*}{a b}",
         "[]", "$x", "${x}", "$::x", "ab*", "[a-z]*", "(a*)*b", "\\u0000", "\\xff", "{\\}"]
COMMANDS = [
    "set x {W}", "set {W} {W}", "append x {W}", "lappend x {W} {W}", "incr x {W}", "unset -nocomplain {W}",
    "expr {{W}}", "expr {W} + {W}", "expr {{W} * {W}}", "expr {{W} ** {W}}", "expr {{W} / {W}}",
    "expr {double({W})}", "expr {int({W})}", "expr {round({W})}", "expr {fmod({W}, {W})}",
    "expr {{W} << {W}}", "expr {isqrt({W})}", "expr {wide({W})}", "expr {entier({W})}",
    "string repeat {W} {W}", "string index {W} {W}", "string range {W} {W} {W}",
    "string first {W} {W} {W}", "string replace {W} {W} {W} {W}", "string is integer -strict {W}",
    "string map {W} {W}", "string match {W} {W}", "string toupper {W}", "string reverse {W}",
    "string length {W}", "string trim {W} {W}", "string cat {W} {W}", "string compare {W} {W}",
    "lrepeat {W} {W}", "lindex {W} {W}", "lrange {W} {W} {W}", "linsert {W} {W} {W}",
    "lreplace {W} {W} {W} {W}", "lsort {W}", "lsort -integer {W}", "lsearch {W} {W}",
    "lsearch -regexp {W} {W}", "lset x {W} {W}", "lassign {W} a b", "llength {W}", "join {W} {W}",
    "split {W} {W}", "concat {W} {W}", "list {W} {W}", "lreverse {W}", "lmap v {W} {set v}",
    "dict create {W} {W}", "dict get {W} {W}", "dict set x {W} {W}", "dict merge {W} {W}",
    "array set arr {W}", "array get arr", "array names arr {W}", "array size arr",
    "format {W} {W}", "format %{W}d 1", "format %.{W}f 1", "scan {W} {W}", "binary format {W} {W}",
    "binary scan {W} {W} v", "binary format a{W} x", "binary format x{W}",
    "regexp {W} {W}", "regexp -all -inline {W} {W}", "regsub -all {W} {W} {W}",
    "clock format {W}", "clock add {W} {W} seconds", "clock scan {W}", "after {W} {set a 1}",
    "time {set a 1} {BIG}", "info exists {W}", "info level {W}", "info frame {W}",
    "uplevel {W} {set a 1}", "upvar {W} a b", "namespace eval {W} {set a 1}",
    "namespace delete {W}", "proc {W} {W} {W}", "rename {W} {W}", "apply {W} {W}",
    "subst {W}", "eval {W}", "catch {W} m", "try {W} on error m {}", "if {{W}} {W} else {W}",
    "while {{W}} {break}", "for {W} {0} {W} {W}", "foreach {W} {W} {W}", "switch {W} {W}",
    "switch -regexp {W} {W} {W}", "error {W}", "throw {W} {W}", "return -code {W} {W}",
    "seek stdout {W}", "puts -nonewline {W}", "encoding convertto {W} {W}",
    "encoding convertfrom utf-8 {W}", "string is double {W}", "incr arr({W}) {W}",
    "set env({W}) {W}", "trace add variable x write {W}", "interp create", "coroutine c {W}",
]
RQS_COMMANDS = [
    "fsphere -radius {N} -point {{N} {N} {N}} -world {{N} {N} {N}} {{N} {N} {N}}",
    "fsphere -radius {N} -world {{-1 -1 -1}} {{1 1 1}}",
    "volume {T} {N} {N} {N} -function sph0", "volume {T} 4 4 4 -function {W}",
    "march vol0 -low {N} -high {N}", "march {W} -low {N}", "track vol0 -low {N} -high {N} -seed {{{N} {N} {N}}}",
    "vol0 {W}", "vol0 sample {{{N} {N} {N}}}", "vol0 world", "vol0 min", "vol0 write -raw {W}",
    "vol0 read -vdf {W}", "volume byte {N} {N} {N} -vdf /dev/zero", "colormap {W}",
    "meshwrite {W} {W}", "meshread {W}", "gsap {W}", "vp sph0 {W}", "pdp sph0 {W} -samples {N}",
    "ivp sph0 {W} {N} {N}", "glRaster .r -width {N} -height {N}", "glImage get {W}",
    "glImage put {W}", "gluSphere -slices {N} -stacks {N}", "gluDisk -slices {N} -loops {N}",
    "glNewList {N} compile", "glEndList", "glCallList {N}", "glDeleteLists {N} {N}",
    "glOrtho {N} {N} {N} {N} {N} {N}", "glViewport {N} {N} {N} {N}", "glVertex {N} {N} {N}",
    "glBegin {W}", "glEnd", "glColor {N} {N} {N}", "glMatrixMode {W}", "glRotate {N} {N} {N} {N}",
    "load_module {W}", "unload_module {W}", "objects", "delete {W}", "file tempfile x {W}",
]
RQS_SETUP = ("load_module march; load_module track; load_module rqs.so InstallRQS\n"
             "fsphere -radius 1 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}\n"
             "volume float 6 6 6 -function sph0\n")
BAD_BYTES = [b"\xff", b"\xc0\x80", b"\xed\xa0\x80", b"\x00", b"\x1a", b"\xf4\x90\x80\x80",
             b"\xe2\x82", b"\r", b"\x7f", b"\xfe\xff", b"\\\xff", b"\xc3\xa9"]


def _word(rng):
    r = rng.random()
    if r < 0.35:
        return rng.choice(HUGE)
    if r < 0.85:
        return rng.choice(WORDS)
    return "".join(rng.choice("abc{}[]$\\\"; 0123456789-.e") for _ in range(rng.randint(0, 8)))


def _fill(template, rng, numbers=False):
    out = template
    while "{W}" in out:
        out = out.replace("{W}", _word(rng) if not numbers else rng.choice(HUGE), 1)
    while "{N}" in out:
        out = out.replace("{N}", rng.choice(HUGE) if rng.random() < 0.5 else str(rng.randint(-3, 40)), 1)
    while "{BIG}" in out:      # counts tclsh refuses (a loop it would run is a hang in both)
        out = out.replace("{BIG}", rng.choice(["18446744073709551616", "1e308", "nan", "-1",
                                               "9223372036854775808", "0", "x"]), 1)
    while "{T}" in out:
        out = out.replace("{T}", rng.choice(["float", "byte", "int", ""]), 1)
    return out


def _catch(line, rng):
    return f"catch {{{line}}} m; puts [string range $m 0 200]" if rng.random() < 0.7 else line


def gen_random(rng, _sources):
    lines = ["set x 1; array set arr {}"]
    for _ in range(rng.randint(1, 12)):
        lines.append(_catch(_fill(rng.choice(COMMANDS), rng), rng))
    return "\n".join(lines).encode()


def gen_numbers(rng, _sources):
    lines = ["set x 1"]
    for _ in range(rng.randint(1, 8)):
        lines.append(_catch(_fill(rng.choice(COMMANDS), rng, numbers=True), rng))
    return "\n".join(lines).encode()


NESTING_SIZES = [10, 50, 100, 200, 500, 900, 1000, 1100, 2000, 5000, 20000]


# more forms, N the depth: scripts in scripts (the shared nesting limit) and
# unknown handlers that recurse
_NESTING_MORE = [
    "set s {set a 1}; for {set i 0} {$i < N} {incr i} {set s [list namespace eval a $s]}; eval $s",
    "set s {set a 1}; for {set i 0} {$i < N} {incr i} {set s [list if 1 $s]}; proc p {} $s; p",
    "set s {set a 1}; for {set i 0} {$i < N} {incr i} {set s [list dict for {k v} {a 1} $s]}; eval $s",
    "set s 1; for {set i 0} {$i < N} {incr i} {set s \"\\[expr {$s+1}\\]\""
    "}; expr $s",
    "set s x; for {set i 0} {$i < N} {incr i} {set s \"\\[subst {$s}\\]\"}; subst $s",
    "proc s {n} {if {$n > 0} {subst {[s [expr {$n-1}]]}}}; s N",
    "proc n {k} {if {$k > 0} {namespace eval ::a [list n [expr {$k-1}]]}}; n N",
    "proc h {args} {nosuch2 {*}$args}; namespace unknown {h pre}; nosuch N",
    "proc unknown {args} {nosuch2 {*}$args}; nosuch N",
    "set s {set a 1}; for {set i 0} {$i < N} {incr i} {set s [list foreach x {1} $s]}; eval $s",
    "set f {{f n} {if {$n > 0} {apply $f $f [expr {$n-1}]}}}; apply $f $f N",
]

# nesting script -> (form, depth): a form that hung at one depth hangs deeper too
NESTING_FORMS = {}


def gen_nesting(rng, _sources):
    n = rng.choice(NESTING_SIZES)
    kind = rng.randrange(len(_NESTING_MORE) + 10)
    if kind == 0:
        body = "[" * n + "list 1" + "]" * n
    elif kind == 1:
        body = "list " + "{" * n + "a" + "}" * n
    elif kind == 2:
        body = "expr {" + "(" * n + "1" + ")" * n + "}"
    elif kind == 3:
        body = "expr {" + "+".join(["1"] * n) + "}"
    elif kind == 4:
        body = "proc r {n} {if {$n > 0} {r [expr {$n-1}]}}; r " + str(n)
    elif kind == 5:
        body = "set s {set a 1}; for {set i 0} {$i < " + str(n) + "} {incr i} {set s [list eval $s]}; eval $s"
    elif kind == 6:
        body = "expr {" + "-" * n + "1}"
    elif kind == 7:
        body = "set s x; for {set i 0} {$i < " + str(min(n, 5000)) + "} {incr i} {set s [list $s]}; llength $s"
    elif kind == 8:
        body = "proc u {n} {if {$n > 0} {uplevel 1 [list u [expr {$n-1}]]}}; u " + str(n)
    elif kind == 9:
        body = "expr {" + "!" * n + "1}"
    else:
        body = _NESTING_MORE[kind - 10].replace("N", str(n))
    script = _catch(body, rng).encode() + b"\nputs done"
    NESTING_FORMS[script] = (kind, script.startswith(b"catch"), n)
    return script


def gen_bytes(rng, _sources):
    parts = []
    for _ in range(rng.randint(1, 6)):
        line = _fill(rng.choice(COMMANDS), rng).encode()
        k = rng.randint(0, len(line))
        line = line[:k] + rng.choice(BAD_BYTES) + line[k:]
        parts.append(_catch(line.decode("latin-1"), rng).encode("latin-1"))
    if rng.random() < 0.3:
        parts.append(rng.choice(BAD_BYTES) + b"nosuch" + rng.choice(BAD_BYTES))
    return b"\n".join(parts)


def gen_rqs(rng, _sources):
    lines = [RQS_SETUP]
    for _ in range(rng.randint(1, 8)):
        lines.append(_catch(_fill(rng.choice(RQS_COMMANDS), rng), rng))
    return "\n".join(lines).encode()


def mutate(text, rng):
    """A few random edits of a script's bytes."""
    data = bytearray(text)
    for _ in range(rng.randint(1, 4)):
        if not data:
            break
        k = rng.randrange(len(data))
        r = rng.random()
        if r < 0.25:
            del data[k:k + rng.randint(1, 8)]
        elif r < 0.45:
            data[k:k] = rng.choice([b"[", b"]", b"{", b"}", b"\"", b"$", b"\\", b";", b"\n",
                                    b" ", b"#", b"(", b")"])
        elif r < 0.6:
            data[k:k] = rng.choice(HUGE).encode()
        elif r < 0.7:
            data[k:k] = rng.choice(BAD_BYTES)
        elif r < 0.85:
            lines = bytes(data).split(b"\n")
            i = rng.randrange(len(lines))
            lines.insert(rng.randrange(len(lines) + 1), lines[i])
            data = bytearray(b"\n".join(lines))
        else:
            start = k
            while start > 0 and chr(data[start - 1]).isdigit():
                start -= 1
            end = k
            while end < len(data) and chr(data[end]).isdigit():
                end += 1
            if end > start:
                data[start:end] = rng.choice(HUGE).encode()
    return bytes(data)


def gen_mutated(rng, sources):
    path = rng.choice(sources)
    return mutate(path.read_bytes(), rng)


GENERATORS = {"mutated": gen_mutated, "random": gen_random, "nesting": gen_nesting,
              "numbers": gen_numbers, "bytes": gen_bytes, "rqs": gen_rqs}


def sources():
    """The differential scripts safe to mutate (nothing outside their directory)."""
    found = []
    for path in sorted(SCRIPTS.glob("*/*.tcl")):
        text = path.read_text(errors="replace")
        if not any(word in text for word in UNSAFE):
            found.append(path)
    return found


def generate(count, seed, classes=CLASSES):
    """(class, script bytes) pairs, the same for the same count and seed."""
    rng = random.Random(seed)
    pool = sources()
    for i in range(count):
        kind = classes[i % len(classes)]
        yield kind, GENERATORS[kind](rng, pool)


# ---------------------------------------------------------------- the worker

def worker_main():
    """Run scripts read from stdin (JSON lines), one fresh interpreter each."""
    import io
    from rqs.shell import make_interp
    from rqs.tcl import Interp
    from rqs.tcl.errors import TclError, TclExit
    out = sys.stdout
    sys.stdout = io.StringIO()          # what scripts print to the real stdout is not ours
    for line in sys.stdin:
        try:
            result = _run_job(json.loads(line), make_interp, Interp, TclError, TclExit)
        except BaseException as err:    # noqa: BLE001 -- the worker itself must go on
            result = {"stdout": "", "stderr": "", "code": 0, "errorinfo": "",
                      "escaped": f"worker: {type(err).__name__}: {err}"}
        result["id"] = json.loads(line).get("id")
        out.write(json.dumps(result) + "\n")
        out.flush()


def _run_job(job, make_interp, Interp, TclError, TclExit):
    """One script in a fresh interpreter: its output, exit status and errors."""
    import io
    name = job.get("name", "script.tcl")
    path = os.path.join(job["dir"], name)
    with open(path, "wb") as f:
        f.write(job["script"].encode("latin-1"))
    # the shell's interpreter where RQS commands are fuzzed; plain Tcl is quicker to make
    # (and is what tests/tcl_diff.py compares with tclsh)
    if job["rqs"]:
        interp = make_interp(name, [])
    else:
        interp = Interp()
        for var, value in (("argv0", name), ("argv", ""), ("argc", "0"),
                           ("tcl_interactive", "0")):
            interp.set_var(var, value)
    stdout, stderr = io.StringIO(), io.StringIO()
    interp.stdout, interp.stderr = stdout, stderr
    interp.stdin = io.StringIO("")      # the worker's stdin carries the jobs
    code, escaped = 0, ""
    os.chdir(job["dir"])
    try:
        interp.eval_value_file(name)    # as the shell: the result is not printed
    except TclExit as done:
        code = done.code
    except TclError as err:
        stderr.write((err.errorinfo or err.message) + "\n")
        code = 1
    except RecursionError as err:
        escaped = f"RecursionError: {err}"
    except MemoryError:
        escaped = "MemoryError"
    except Exception as err:        # noqa: BLE001 -- exactly what is counted
        escaped = f"{type(err).__name__}: {err}"
    try:
        flush = getattr(interp, "flush_channels", None)
        if flush:
            flush()
    except Exception:               # noqa: BLE001
        pass
    try:
        info = interp.get_var("::errorInfo") if interp.var_exists("::errorInfo") else ""
    except Exception:               # noqa: BLE001
        info = ""
    out = stdout.getvalue()
    return {"stdout": out[-4000:], "cut": len(out) > 4000, "stderr": stderr.getvalue()[-4000:],
            "code": code, "escaped": escaped, "errorinfo": str(info)[-2000:]}


def _limits():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    resource.setrlimit(resource.RLIMIT_FSIZE, (64 << 20, 64 << 20))
    os.setsid()


class Worker:
    # A fresh process every so many scripts, so that what one leaks stays bounded.
    SCRIPTS_PER_PROCESS = 400

    def __init__(self, workdir):
        self.workdir = workdir
        self.start()

    def start(self):
        self.served = 0
        env = dict(os.environ, PYTHONPATH=str(ROOT), HOME=self.workdir, TMPDIR=self.workdir)
        self.errors = tempfile.TemporaryFile()      # the worker's stderr, for a crash's report
        self.proc = subprocess.Popen([sys.executable, "-P", __file__, "--worker"],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=self.errors, cwd=self.workdir, env=env,
                                     preexec_fn=_limits)

    def run(self, job_id, script, limit, rqs=True, directory=None, name="script.tcl"):
        """('ok', result) | ('crash', signal or code) | ('hang', None)."""
        if self.served >= self.SCRIPTS_PER_PROCESS:
            self.close()
            self.start()
        self.served += 1
        job = {"id": job_id, "script": script.decode("latin-1"),
               "dir": directory or self.workdir, "rqs": rqs, "name": name}
        try:
            self.proc.stdin.write((json.dumps(job) + "\n").encode())
            self.proc.stdin.flush()
        except BrokenPipeError:
            return self._died()
        ready, _, _ = select.select([self.proc.stdout], [], [], limit)
        if not ready:
            self.kill()
            self.start()
            return "hang", None
        line = self.proc.stdout.readline()
        if not line:
            return self._died()
        return "ok", json.loads(line)

    def _died(self):
        code = self.proc.wait()
        self.errors.seek(0)
        tail = self.errors.read()[-1500:].decode("utf-8", "replace")
        self.start()
        return "crash", f"{code}: {tail}"

    def kill(self):
        try:
            os.killpg(self.proc.pid, 9)
        except ProcessLookupError:
            pass
        self.proc.wait()

    def close(self):
        self.proc.stdin.close()
        self.kill()


def internal_error(result):
    """The internal error a result shows, or ''."""
    if result["escaped"]:
        return "escaped: " + result["escaped"]
    for field in ("stdout", "stderr", "errorinfo"):
        text = result[field]
        for mark in ("internal error", "Traceback (most recent call last)"):
            if mark in text:
                k = text.index(mark)
                return f"{field}: " + text[max(0, k - 100):k + 300]
    return ""


def tclsh_finishes(script, limit):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "script.tcl")
        with open(path, "wb") as f:
            f.write(script)
        try:
            p = subprocess.run(["tclsh", path], cwd=d, capture_output=True, timeout=limit,
                               preexec_fn=_limits)
        except subprocess.TimeoutExpired:
            return False
    # a tclsh that panics because the memory limit stopped its allocations
    # ('alloc: could not allocate ...', 'unable to alloc ...') was growing
    # without end, not finishing: a hang it has too
    return not (p.returncode < 0 and b"alloc" in p.stderr)


def fuzz(count, seed, limit=TIME_LIMIT, classes=CLASSES, log=None, checkpoint=None):
    """Run `count` generated scripts; a dict of counts and findings.
    `checkpoint(partial)` is called every 500 scripts (a long run's report so far)."""
    counts = {"scripts": 0, "distinct": 0, "crashes": 0, "internal": 0, "hangs": 0,
              "hangs_tclsh_too": 0, "slow": 0, "hangs_inferred": 0}
    hung = {}                   # nesting (form, caught) -> the least depth that hung
    seen = {}                   # script -> its problem: a repeated script is not run again
    previous = b""
    per_class = {k: 0 for k in classes}
    findings = []
    with tempfile.TemporaryDirectory() as workdir:
        worker = Worker(workdir)
        try:
            for i, (kind, script) in enumerate(generate(count, seed, classes)):
                counts["scripts"] += 1
                per_class[kind] += 1
                if script in seen:
                    counter = seen[script]
                    if counter:
                        counts[counter] += 1
                    continue
                form = NESTING_FORMS.get(script)
                if form and form[2] >= hung.get(form[:2], float("inf")):
                    # deeper than a depth of the same form that hung: counted, not run again
                    counts["hangs"] += 1
                    counts["hangs_inferred"] += 1
                    seen[script] = "hangs"
                    continue
                counts["distinct"] += 1
                began = time.monotonic()
                status, result = worker.run(i, script, limit, rqs=kind == "rqs")
                if time.monotonic() - began > 2:
                    counts["slow"] += 1
                problem = counter = None
                if status == "crash":
                    counter, problem = "crashes", f"crash: exit status {result}"
                elif status == "hang":
                    if tclsh_finishes(script, limit):
                        counter, problem = "hangs", "hang"
                        if form:
                            hung[form[:2]] = min(form[2], hung.get(form[:2], form[2]))
                    else:
                        counter = "hangs_tclsh_too"
                else:
                    text = internal_error(result)
                    if text:
                        counter, problem = "internal", "internal: " + text
                seen[script] = counter
                if counter:
                    counts[counter] += 1
                if checkpoint and counts["scripts"] % 500 == 0:
                    checkpoint({"counts": counts, "per_class": per_class, "findings": findings})
                if problem:
                    findings.append({"index": i, "class": kind, "problem": problem,
                                     "script": script.decode("latin-1")[:3000]})
                    if status == "crash":   # what ran before may have left the worker broken
                        findings[-1]["previous"] = previous.decode("latin-1")[:3000]
                    if log:
                        log(f"[{i} {kind}] {problem[:300]}")
                previous = script
                _clean(workdir)
        finally:
            worker.close()
    return {"counts": counts, "per_class": per_class, "findings": findings}


def _clean(workdir):
    for name in os.listdir(workdir):
        path = os.path.join(workdir, name)
        if os.path.isdir(path) and not os.path.islink(path):
            shutil.rmtree(path, ignore_errors=True)
        else:
            try:
                os.unlink(path)
            except OSError:
                pass


# ---------------------------------------------------------------- against tclsh

def compare(count, seed, limit=TIME_LIMIT, log=None, checkpoint=None):
    """Mutated scripts under tclsh and rqs (in a worker, as tests/tcl_diff.py runs
    them in process), each in a fresh copy of its script's directory: how many
    differ in stdout or exit status."""
    rng = random.Random(seed)
    pool = sources()
    differ, timeouts, findings, unstable = 0, 0, [], []
    with tempfile.TemporaryDirectory() as top:
        # a snapshot of the scripts' directories: tests running meanwhile make and
        # remove files there
        snapshot = os.path.join(top, "scripts")
        try:
            shutil.copytree(SCRIPTS, snapshot)
        except shutil.Error:
            pass                                    # a file gone while copying
        worker = Worker(top)
        try:
            for i in range(count):
                path = rng.choice(pool)
                script = mutate(path.read_bytes(), rng)
                results = []
                for runner in ("tclsh", "tclsh again", "rqs"):
                    if runner == "tclsh again" and results[0][1] == "timeout":
                        continue
                    d = os.path.join(top, runner.split()[0])
                    shutil.rmtree(d, ignore_errors=True)
                    # the script's own fixtures
                    shutil.copytree(os.path.join(snapshot, path.parent.name), d)
                    with open(os.path.join(d, path.name), "wb") as f:
                        f.write(script)
                    if runner != "rqs":
                        try:
                            p = subprocess.run(["tclsh", path.name], cwd=d, capture_output=True,
                                               timeout=limit, preexec_fn=_limits)
                            results.append((p.stdout.decode("utf-8", "replace"), p.returncode))
                        except subprocess.TimeoutExpired:
                            results.append(("", "timeout"))
                        if len(results) == 2 and results[0] != results[1]:
                            break       # tclsh differs from itself: times, ids, addresses
                        continue
                    status, result = worker.run(i, script, limit, rqs=False, directory=d,
                                                name=path.name)
                    if status == "ok":
                        # the bytes a process would write (a lone surrogate from invalid
                        # UTF-8 goes out as its 3 bytes), read as tclsh's output is
                        out = result["stdout"].encode("utf-8", "surrogatepass")
                        results.append((out.decode("utf-8", "replace"), result["code"],
                                        result.get("cut", False)))
                    else:
                        results.append(("", status))
                if len(results) == 2 and results[0][1] != "timeout":
                    # what tclsh itself prints differently run to run is no difference of
                    # rqs's: counted apart, not compared
                    unstable.append({"index": i, "source": path.name})
                    continue
                if len(results) == 3:
                    del results[1]
                if "timeout" in (results[0][1], results[1][1]) or results[1][1] == "hang":
                    timeouts += 1
                # the worker keeps the last 4000 characters of stdout (a lone surrogate is
                # one of them, and 3 characters once written and read back): when it cut,
                # compare what it kept with the end of tclsh's; a script that runs past the
                # limit under both has no output to compare
                t_out, q_out = results[0][0], results[1][0]
                cut = len(results[1]) > 2 and results[1][2]
                same_out = t_out.endswith(q_out) if cut else t_out == q_out
                same = (same_out and results[0][1] == results[1][1]
                        or (results[0][1], results[1][1]) == ("timeout", "hang"))
                if not same:
                    differ += 1
                    findings.append({"index": i, "source": path.name,
                                     "tclsh": [results[0][0][-500:], results[0][1]],
                                     "rqs": [results[1][0][-500:], results[1][1]],
                                     "script": script.decode("latin-1")[:3000]})
                    if log:
                        log(f"[compare {i} {path.name}] differs")
                if checkpoint and (i + 1) % 50 == 0:
                    checkpoint({"compared": i + 1, "differ": differ, "timeouts": timeouts,
                                "unstable": unstable, "findings": findings, "partial": True})
        finally:
            worker.close()
    return {"compared": count, "differ": differ, "timeouts": timeouts, "unstable": unstable,
            "findings": findings}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scripts", type=int, default=1000)
    parser.add_argument("--compare", type=int, default=0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--limit", type=float, default=TIME_LIMIT)
    parser.add_argument("--classes", default=",".join(CLASSES))
    parser.add_argument("--report", default=None)
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        return worker_main()
    start = time.time()

    def log(text):
        print(f"{time.time() - start:8.1f}s {text}", flush=True)

    report = {"command": " ".join(sys.argv), "seed": args.seed, "commit": _commit()}

    def save(partial=None, key="fuzz"):
        if partial is not None:
            report[key] = dict(partial, partial=True)
        report["seconds"] = round(time.time() - start, 1)
        if args.report:
            with open(args.report + ".tmp", "w") as f:
                json.dump(report, f, indent=1)
            os.replace(args.report + ".tmp", args.report)

    if args.scripts:
        report["fuzz"] = fuzz(args.scripts, args.seed, args.limit,
                              tuple(args.classes.split(",")), log, save)
        log(f"fuzz: {json.dumps(report['fuzz']['counts'])}")
    if args.compare:
        report["compare"] = compare(args.compare, args.seed, args.limit, log,
                                    lambda partial: save(partial, "compare"))
        c = report["compare"]
        stable = c["compared"] - len(c["unstable"])
        log(f"compare: {c['differ']} of {stable} differ "
            f"({100.0 * c['differ'] / max(1, stable):.2f}%); {len(c['unstable'])} of "
            f"{c['compared']} not compared: tclsh's own output differs run to run")
    save()
    return 0


def _commit():
    try:
        return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


if __name__ == "__main__":
    sys.exit(main())
