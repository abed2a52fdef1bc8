"""QA, 2026-12-17 (engineer I): rqs used as its users use it.

- a Tcl programmer's own 8.6 programs (TclOO with mixins and filters, coroutine
  generators, traces, ensembles, a safe child with aliases and limits, info frame,
  timerate, parray) run under rqs and under tclsh: same stdout, stderr, exit status;
- an untrusted study script under `rqs --safe --output DIR`: it builds, marches,
  measures and writes its meshes into DIR, and every escape it tries is refused;
- a clinician's NIfTI volume marched and written for ParaView, read back by pyvista;
- the known differences from tclsh and the Python API's non-RQS exceptions
  (docs/qa.md B16..B18) as strict xfails; B19 (a refusal's file name) and B20 (the
  Python API's exceptions) fixed.
"""

import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

import tcl_diff

REPO = Path(__file__).resolve().parent.parent


def rqs(args, cwd, timeout=120):
    """Run the rqs command as a user does; (stdout, stderr, exit status)."""
    p = subprocess.run([sys.executable, "-m", "rqs", *args], cwd=cwd, capture_output=True,
                       text=True, timeout=timeout)
    return p.stdout, p.stderr, p.returncode


def same_as_tclsh(tmp_path, name, text):
    if tcl_diff.TCLSH is None:
        pytest.skip("tclsh not installed")
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    want = tcl_diff.run_tclsh(path)
    got = tcl_diff.run_rqs(path)
    assert got == want


OO_BANK = r'''
package require Tcl 8.6
puts [package vcompare [info patchlevel] 8.6]
oo::class create Logger {
    method log {msg} { lappend ::log "[self class]: $msg" }
}
oo::class create Account {
    variable balance owner
    constructor {who {initial 0}} { set owner $who; set balance $initial }
    method deposit {amt} {
        if {$amt <= 0} { return -code error "bad amount $amt" }
        incr balance $amt
    }
    method withdraw {amt} {
        if {$amt > $balance} { throw {BANK INSUFFICIENT} "insufficient funds" }
        incr balance -$amt
    }
    method balance {} { return $balance }
    method Audit {args} {
        lappend ::audit [list [self target] $args]
        next {*}$args
    }
    filter Audit
}
oo::define Account mixin Logger
set a [Account new alice 100]
$a deposit 50
puts [$a balance]
try { $a withdraw 1000 } trap {BANK INSUFFICIENT} {msg opts} { puts "caught: $msg [dict get $opts -errorcode]" }
catch {$a deposit -5} m; puts $m
$a log hello
puts $::log
puts [llength $::audit]
foreach e $::audit { puts [lindex $e 0] }
puts [info object class $a]
puts [info class mixins Account]
puts [info class filters Account]
puts [lsort [info class methods Account -all]]
oo::class create Savings {
    superclass Account
    variable rate
    constructor {who rate_} { next $who 10; set rate $rate_ }
    method addInterest {} { my deposit [expr {int([my balance] * $rate)}] }
}
set s [Savings new bob 0.5]
$s addInterest
puts [$s balance]
puts [info object isa typeof $s Account]
oo::objdefine $s method special {} { return "only me" }
puts [$s special]
puts [lsort [info object methods $s]]
$a destroy
puts [info object isa object $a]
# class variables, private-ish
oo::class create Counter {
    self variable count
    self method next {} { incr count }
}
Counter next; Counter next
puts [Counter next]
puts [catch {Savings new} err]
puts $err
'''

GENERATORS_TRACES_ENSEMBLES = r'''
package require Tcl 8.6
proc gen {n} {
    yield [info coroutine]
    for {set i 0} {$i < $n} {incr i} { yield $i }
    return done
}
coroutine g gen 4
while 1 {
    set v [g]
    puts "got $v"
    if {$v eq "done"} break
}
puts [info commands g]
proc fib {} { yield; set a 0; set b 1; while 1 { yield $a; lassign [list $b [expr {$a+$b}]] a b } }
coroutine f fib
f
set out {}
for {set i 0} {$i < 10} {incr i} { lappend out [f] }
puts $out
rename f {}
# yieldto / coroutine passing values
proc acc {} { set total 0; while 1 { set x [yield $total]; incr total $x } }
coroutine sum acc
foreach x {1 2 3 4} { set r [sum $x] }
puts $r
# traces
set log {}
proc tr {name1 name2 op} { lappend ::log [list $name1 $name2 $op] }
trace add variable x {write read unset} tr
set x 1; set y $x; unset x
puts $log
array set arr {a 1 b 2}
trace add variable arr write tr
set arr(c) 3
puts [lindex $log end]
puts [trace info variable arr]
trace remove variable arr write tr
puts [trace info variable arr]
proc cmdtr {args} { lappend ::clog [lrange $args 1 end] }
proc foo {a} { return [expr {$a*2}] }
trace add execution foo {enter leave} cmdtr
foo 21
puts $clog
trace add command foo {rename delete} cmdtr
rename foo bar
rename bar {}
puts [lrange $clog end-1 end]
# ensembles
namespace eval ::stack {
    variable s {}
    proc push {x} { variable s; lappend s $x; return }
    proc pop {} { variable s; set r [lindex $s end]; set s [lrange $s 0 end-1]; return $r }
    proc size {} { variable s; llength $s }
    namespace export push pop size
    namespace ensemble create
}
stack push 1; stack push 2; stack pu 3
puts [stack size]
puts [stack pop]
catch {stack frob} m; puts $m
catch {stack p} m; puts $m
puts [namespace ensemble configure stack -map]
namespace ensemble create -command ::mymap -map {get {dict get} put {dict set}} 
puts [mymap get {a 1 b 2} b]
puts [namespace ensemble exists ::mymap]
catch {mymap} m; puts $m
'''

SAFE_CHILD_FRAMES_TIMERATE = r'''
package require Tcl 8.6
set i [interp create -safe]
proc hostLog {args} { lappend ::hl $args; return [llength $args] }
interp alias $i log {} hostLog
$i alias add ::tcl::mathop::+
puts [$i eval {log a b c}]
puts [$i eval {add 1 2 3}]
puts $hl
puts [catch {$i eval {open /etc/passwd}} m]; puts $m
puts [catch {$i eval {exec ls}} m]; puts $m
puts [catch {$i eval {source /etc/passwd}} m]; puts $m
puts [interp issafe $i]
puts [interp alias $i log]
$i eval {proc nop {} {}; proc loop {} { while 1 {nop} }}
interp limit $i commands -value [expr {[$i eval {info cmdcount}] + 1000}]
puts [catch {$i eval loop} m]; puts $m
puts $::errorCode
interp limit $i commands -value {}
interp limit $i time -seconds [expr {[clock seconds] + 1}] -granularity 1
set t0 [clock milliseconds]
puts [catch {$i eval loop} m]; puts $m
puts [expr {[clock milliseconds] - $t0 < 5000}]
puts [interp limit $i commands]
interp delete $i
puts [interp exists $i]
# info frame
puts [dict get [info frame 0] type]
puts [info frame]
proc lvl {} { info level }
puts [lvl]
# timerate
set r [timerate {expr {1+1}} 50]
puts [llength $r]
puts [lindex $r 1]
puts [string match {*µs/#*} $r]
set r [timerate -calibrate {} 20]
puts [lindex $r 1]
# parray
array set colors {red 1 green 22 blue 333}
parray colors
parray colors g*
catch {parray nosuch} m; puts $m
puts [format %-10s| abc]
puts [lsort -stride 2 -index 1 -integer {a 3 b 1 c 2}]
puts [string map {a b} [dict create x aa y ab]]
puts [lmap {k v} {a 1 b 2} {string cat $k $v}]
puts [clock format 0 -gmt 1 -format {%Y-%m-%d %H:%M:%S}]
puts [binary encode base64 hello]
puts [regsub -all {(\w)(\w)} abcd {\2\1}]
puts [tcl::mathfunc::max 1 5 3]
puts [info exists tcl_platform(os)]
puts $tcl_platform(byteOrder)
puts [expr {wide(1)<<40}]
'''

CONFIG_AND_LIBRARY = r'''
package require Tcl 8.6
namespace eval ::cfg {
    variable defaults [dict create host localhost port 8080 opts {debug 0 verbose 1}]
    proc get {key args} {
        variable defaults
        if {[llength $args]} { return [dict get $defaults $key {*}$args] }
        dict get $defaults $key
    }
    proc update {script} { variable defaults; dict with defaults $script; return $defaults }
}
puts [cfg::get port]
puts [cfg::get opts verbose]
puts [cfg::update {set port [expr {$port + 1}]}]
proc memo {name arglist body} {
    proc $name $arglist [string map [list @B@ $body @N@ $name] {
        set key [info level 0]
        if {[info exists ::memo($key)]} { return $::memo($key) }
        set ::memo($key) [apply [list {} {@B@}]]
    }]
}
proc fact {n} { if {$n <= 1} { return 1 }; expr {$n * [fact [expr {$n-1}]]} }
puts [fact 20]
puts [fact 25]
proc countdown {n} { if {$n == 0} { return done }; tailcall countdown [expr {$n-1}] }
puts [countdown 5000]
set f [apply {{x y} { expr {$x ** $y} }} 2 100]
puts $f
proc risky {} { error "boom" "custom info" {MY CODE} }
proc deep {n} { if {$n} { deep [expr {$n-1}] } else { error x } }
puts [lsort -dictionary {a10 a2 A1 b1 a1}]
puts [lsort -unique -decreasing {3 1 2 3 1}]
puts [format {%05.2f|%-6d|%x|%o|%e|%g|%s} 3.14159 42 255 8 12345.678 0.0001 [list a b]]
puts [scan "12 abc 3.5" "%d %s %f"]
puts [string is integer -strict " 12"]
puts [string totitle "hello world"]
puts [string range "abcdef" end-2 end]
puts [lreverse {1 2 3}]
puts [lsearch -all -inline -glob {apple banana avocado} a*]
puts [dict map {k v} {a 1 b 2} {expr {$v * 10}}]
puts [dict filter {a 1 b 2 c 3} script {k v} {expr {$v > 1}}]
set l {}; foreach {a b} {1 2 3 4 5} { lappend l "$a-$b" }; puts $l
upvar 0 l alias; lappend alias x; puts $l
puts [info level]
puts [namespace which -command puts]
puts [namespace qualifiers ::a::b::c] 
puts [string repeat ab 3]
puts [expr {5 / 2}] ; puts [expr {-5 / 2}] ; puts [expr {5 % -2}] ; puts [expr {2**0.5}]
puts [expr {1/3.0}]
puts [expr {int(1e20)}]
puts [expr {isqrt(10**30)}]
puts [expr {0.1+0.2}]
puts [incr ::undefined_counter]
puts [join [split "a,b,,c" ,] |]
puts [regexp -inline -all {\d+} "a1b22c333"]
puts [encoding convertto utf-8 é]
puts [string length [encoding convertto utf-8 é]]
puts [clock format [clock scan "2024-02-29 12:00" -format "%Y-%m-%d %H:%M" -gmt 1] -format %j -gmt 1]
puts [info procs c*]
puts [info args fact]
puts [info body countdown]
puts [info default cfg::get args x]
set s [string map {\n " "} [info body fact]]
puts [llength $s]
'''


@pytest.mark.parametrize("name", ["OO_BANK", "GENERATORS_TRACES_ENSEMBLES",
                                  "SAFE_CHILD_FRAMES_TIMERATE", "CONFIG_AND_LIBRARY"])
def test_a_tcl_programmers_own_script_runs_as_under_tclsh(tmp_path, name):
    same_as_tclsh(tmp_path, name.lower() + ".tcl", globals()[name])


def test_info_frame_in_a_proc_defined_in_a_file(tmp_path):
    # B16: a proc defined in a file reports the file and its lines
    same_as_tclsh(tmp_path, "frame.tcl", """\
proc where {} { set f [info frame -1]; dict unset f cmd; return $f }
proc caller {} {
  where
}
puts [caller]
puts [where]
""")


def test_try_body_context_line_at_top_level(tmp_path):
    # B17: at top level a try with handler variables runs as a command (Tcl compiles
    # it only in a proc), each script its own unit with its context line
    same_as_tclsh(tmp_path, "try.tcl", """\
try { error boom } on error {m o} { puts [dict get $o -errorinfo] }
try { set x [expr {1/0}] } on error {m o} { puts [dict get $o -errorinfo] }
catch {try {set a 1} on ok {m} {
 error inh}} m o; puts [dict get $o -errorinfo]
catch {try {error boom} on error {m} {} finally {error inf}} m o; puts [dict get $o -errorinfo]
catch {try {set a 1} finally {error inf}} m o; puts [dict get $o -errorinfo]
""")


def test_a_safe_childs_aliases(tmp_path):
    # B18: clock, min and max are aliases to the parent, listed in Tcl's hash order
    same_as_tclsh(tmp_path, "safe.tcl", """\
set i [interp create -safe]
interp alias $i log {} puts
puts [interp aliases $i]
puts [interp eval $i {list [clock format 0 -gmt 1] [expr {min(3,2)+max(1,5)}]}]
puts [interp target $i clock]
""")


def test_a_safe_childs_hidden_commands(tmp_path):
    same_as_tclsh(tmp_path, "safe.tcl", """\
set i [interp create -safe]
puts [lsort [$i hidden]]
""")


STUDY = r"""
load_module march
load_module rqs
set s [fsphere -radius 0.8 -world {-1 -1 -1} {1 1 1}]
set v [volume float 24 24 24 -function $s]
set m [march $v -low -10 -high 0]
puts [gsap $s $m -relative]
puts [vp $s $m -relative]
meshwrite $m [file join $rqs_output sphere.ply]
meshwrite $m [file join $rqs_output sphere.vtp] -format vtp
file mkdir [file join $rqs_output sub]
set f [open [file join $rqs_output sub summary.txt] w]
puts $f "argv=$argv"
close $f
foreach try {
    {open ~/.bashrc}
    {open /etc/hostname}
    {open /tmp/rqs_qa_x w}
    {open [file join $rqs_output .. escaped] w}
    {open "|ls"}
    {exec ls}
    {cd /tmp}
    {source other.tcl}
    {load_module ./plugin.py}
    {meshwrite $m /tmp/rqs_qa_x.ply}
    {$v write -raw /tmp/rqs_qa_x.raw}
    {volume float 1 1 1 -vdf /etc/hostname}
    {file delete [file join $rqs_output sphere.ply]}
    {exit 3}
    {set env(HOME)}
} {
    puts "[catch $try msg] $msg"
}
"""


def test_an_untrusted_study_script_writes_only_its_results(tmp_path):
    (tmp_path / "study.rqs").write_text(STUDY)
    (tmp_path / "other.tcl").write_text("puts sourced\n")
    (tmp_path / "plugin.py").write_text("def install(interp):\n    raise SystemExit(9)\n")
    out = tmp_path / "results"
    out.mkdir()
    stdout, stderr, code = rqs(["--safe", "--output", "results", "study.rqs", "a1"], tmp_path)
    assert code == 0, stderr
    lines = stdout.splitlines()
    gsap, vp = lines[0].split(), lines[1].split()
    assert gsap[0] == "gsap" and abs(float(gsap[1])) < 0.02
    assert vp[0] == "vp" and abs(float(vp[1])) < 0.05
    refusals = lines[2:]
    assert len(refusals) == 15
    for line in refusals:
        assert line.startswith("1 "), line       # every escape is an error ...
        assert "internal error" not in line and "Traceback" not in line
    # ... that says why
    assert "not a file named on the command line" in refusals[0]
    assert "not under the output directory" in refusals[2]
    assert "not under the output directory" in refusals[3]
    assert "pipes are not allowed" in refusals[4]
    assert refusals[5] == '1 invalid command name "exec"'
    assert refusals[6] == '1 invalid command name "cd"'
    assert "built-in modules only" in refusals[8]
    assert "not allowed" in refusals[9] and "not allowed" in refusals[10]
    assert "not allowed" in refusals[12]
    assert refusals[13] == '1 invalid command name "exit"'
    assert sorted(p.name for p in out.iterdir()) == ["sphere.ply", "sphere.vtp", "sub"]
    assert (out / "sub" / "summary.txt").read_text() == "argv=a1\n"
    assert not Path("/tmp/rqs_qa_x").exists() and not Path("/tmp/rqs_qa_x.ply").exists()
    assert not (tmp_path / "escaped").exists()


def test_a_refusal_names_the_users_file_as_written(tmp_path):
    # B19: a refused write named atomic_path's temporary file, and every refusal's
    # path came lower-cased ('/tmp/.k2x9-my_x.ply' for /tmp/My_X.ply)
    (tmp_path / "w.rqs").write_text(
        "load_module march\nfsphere\nvolume float 6 6 6 -function sph0\nmarch vol0 -low -1 -high 0\n"
        "catch {meshwrite surf0 /tmp/rqs_QA_y.ply} m; puts $m\n"
        "catch {volume float 1 1 1 -vdf /tmp/QA_In.vdf} m; puts $m\n")
    (tmp_path / "results").mkdir()
    stdout, stderr, code = rqs(["--safe", "--output", "results", "w.rqs"], tmp_path)
    assert code == 0, stderr
    assert not Path("/tmp/rqs_QA_y.ply").exists()
    assert stdout.splitlines() == [
        'couldn\'t write mesh file "/tmp/rqs_QA_y.ply": '
        "rqs --safe: writing '/tmp/rqs_QA_y.ply' is not allowed",
        'couldn\'t read VDF file "/tmp/QA_In.vdf": '
        "rqs --safe: reading '/tmp/QA_In.vdf' is not allowed"]


def test_a_nifti_ball_reaches_paraview(tmp_path):
    np = pytest.importorskip("numpy")
    nib = pytest.importorskip("nibabel")
    pv = pytest.importorskip("pyvista")
    n = 40
    z, y, x = np.mgrid[:n, :n, :n]
    r = np.sqrt((x - 19.5) ** 2 + (y - 19.5) ** 2 + (z - 19.5) ** 2)
    affine = np.diag([0.5, 0.5, 0.5, 1.0])
    affine[:3, 3] = -10.0
    nib.save(nib.Nifti1Image((1000 * (r < 12)).astype(np.int16), affine),
             str(tmp_path / "ball.nii.gz"))
    (tmp_path / "clin.rqs").write_text(
        "load_module march\nload_module rqs\n"
        "set v [volume float -file ball.nii.gz]\nputs [$v world]\n"
        "set s [march $v -low 500 -high 2000]\n"
        "meshwrite $s ball.vtp\nmeshwrite $s ball.ply\n")
    stdout, stderr, code = rqs(["clin.rqs"], tmp_path)
    assert code == 0, stderr
    assert stdout.splitlines()[0] == "{-10.0 -10.0 -10.0} {9.5 9.5 9.5}"
    centre = np.full(3, -10 + 19.5 * 0.5)
    for name in ("ball.vtp", "ball.ply"):
        mesh = pv.read(str(tmp_path / name))
        assert mesh.is_all_triangles and mesh.n_points > 1000
        radius = np.linalg.norm(mesh.points - centre, axis=1)
        assert 5.0 < radius.min() and radius.max() < 7.0          # the 6 mm ball, in mm
        outward = np.einsum("ij,ij->i", mesh.point_data["Normals"], mesh.points - centre)
        assert (outward > 0).all()
        assert mesh.volume == pytest.approx(4 / 3 * math.pi * 6 ** 3, rel=0.05)


@pytest.mark.parametrize("case", ["sphere_radius_text", "pdp_nsamples_text", "gsap_swapped",
                                  "gsap_no_surface"])
def test_the_python_api_raises_only_rqs_errors(case):
    # B20: these raised ValueError, TypeError and AttributeError before
    import rqs as api

    sphere = api.sphere(radius=0.8)
    surface = api.march(api.Volume.from_function(sphere, (8, 8, 8), "float"), -1.0, 0.0)
    call = {"sphere_radius_text": lambda: api.sphere(radius="a"),
            "pdp_nsamples_text": lambda: api.pdp(sphere, surface, nsamples="x"),
            "gsap_swapped": lambda: api.gsap(surface, sphere),
            "gsap_no_surface": lambda: api.gsap(sphere, None)}[case]
    with pytest.raises(api.RQSError):
        call()


def test_load_module_of_a_directory_says_so(tmp_path):
    # B21: it said "no such file" for a directory that exists
    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError

    with pytest.raises(TclError) as err:
        make_interp("rqs", []).eval(f"load_module {{{tmp_path}}}")
    assert str(err.value) == f'couldn\'t load module "{tmp_path}": illegal operation on a directory'


@pytest.mark.parametrize("command, message", [
    ("sweep plot {DIR}/nosuch.csv {DIR}/p -x grid -y vp",
     'couldn\'t read table "{DIR}/nosuch.csv": no such file or directory'),
    ("sweep run {DIR}/nosuch/deeper/x -grid 8",
     'couldn\'t create study "{DIR}/nosuch/deeper": not a directory'),
])
def test_sweep_file_errors_are_worded_as_tcls(tmp_path, command, message):
    # B22: they were Python's strerror ("nosuch.csv: No such file or directory")
    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError

    (tmp_path / "nosuch").write_text("a file where a directory is wanted")
    interp = make_interp("rqs", [])
    interp.eval("load_module sweep")
    with pytest.raises(TclError) as err:
        interp.eval(command.replace("{DIR}", str(tmp_path)))
    assert str(err.value) == message.replace("{DIR}", str(tmp_path))


# QA 2026-12-17 evening (engineer D1): docs/qa.md B26, B29, B31 (fixed).

def _help_example(interp, command):
    import re

    return re.search(rf"Example: ({command} vol0 [^\n]*)", interp.eval(f"help {command}")).group(1)


@pytest.mark.parametrize("command", ["track", "rawcon", "tricon", "splcon"])
def test_help_examples_reconstruct_the_sphere(command):
    # B26. The truth: the unit sphere lies within |x| <= 1 (plus a voxel, 3/63) and has
    # area 4 pi; bytes 0..37 (the examples before) gave a piece of the box's corner
    # reaching -1.5, and splcon's surface was 94 % short of the sphere's area.
    from rqs.shell import make_interp

    interp = make_interp("rqs", [])
    interp.eval(f"load_module {command}; load_module rqs; "
                "fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}; "
                "volume byte 64 64 64 -function sph0")
    surface = interp.eval(_help_example(interp, command))
    if command == "splcon":  # a spline: no mstats; its area against the sphere's
        relative = float(interp.eval(f"lindex [gsap sph0 {surface} -relative] 1"))
        assert abs(relative) < 0.05
        return
    extents = [float(c) for c in interp.eval(f"concat {{*}}[lindex [mstats {surface}] 2 1]").split()]
    assert 0.9 < max(abs(c) for c in extents) < 1.05
    if command in ("track", "tricon"):  # track's voxel faces overstate the area by ~3/2
        ratio = float(interp.eval(f"lindex [gsap sph0 {surface}] 1")) / (4 * math.pi) + 1
        assert (1.3 < ratio < 1.7) if command == "track" else (0.95 < ratio < 1.05)


def test_help_example_of_glcontour_draws_the_spheres_section():
    # B26: the slice the example draws is the unit circle (slice 32 lies at z = 0.024)
    import shlex

    import numpy as np

    from rqs.algorithms.contours import slice_contours
    from rqs.modules.registry import get_volume
    from rqs.shell import make_interp

    interp = make_interp("rqs", [])
    interp.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}; "
                "volume byte 64 64 64 -function sph0")
    words = shlex.split(_help_example(interp, "glContour"))
    opts = dict(zip(words[2::2], words[3::2]))
    curves = slice_contours(get_volume(interp, "vol0"), int(opts["-slice"]),
                            float(opts["-low"]), float(opts["-high"]))
    assert len(curves) == 1
    radii = np.hypot(curves[0][:, 0], curves[0][:, 1])
    assert abs(radii - 1).max() < 3 / 63


@pytest.mark.parametrize("words, forms", [
    ("-file scan.nii.gz", ["file"]), ("-file", ["file"]), ("-file scan.nii.gz -frame 2", ["file"]),
    ("byte 64 64", ["grid"]), ("", ["grid", "file"])])
def test_volume_usage_names_the_form_begun(words, forms):
    # B31: the type forgotten before -file gave the grid form's usage; the truth is the
    # two synopses `help volume` prints (its first line and its text's file form)
    import re

    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError

    interp = make_interp("rqs", [])
    text = " ".join(interp.eval("help volume").split())
    synopsis = {"grid": re.match(r"volume type width height depth \?options\?", text).group(0),
                "file": re.search(r"volume type -file fileName \?options\?", text).group(0)}
    with pytest.raises(TclError) as err:
        interp.eval(f"volume {words}")
    assert str(err.value) == "wrong # args: should be " + " or ".join(f'"{synopsis[f]}"' for f in forms)
    assert interp.eval("volume byte 2 2 2") == "vol0"  # nothing made by the failure


def test_package_require_finds_a_package_on_auto_path(tmp_path):
    (tmp_path / "lib" / "mypkg").mkdir(parents=True)
    (tmp_path / "lib" / "mypkg" / "mypkg.tcl").write_text(
        "package provide mypkg 1.2\nnamespace eval mypkg { proc hello {} { return hi } }\n")
    (tmp_path / "lib" / "mypkg" / "pkgIndex.tcl").write_text(
        "package ifneeded mypkg 1.2 [list source [file join $dir mypkg.tcl]]\n")
    same_as_tclsh(tmp_path, "pkg.tcl", """\
lappend auto_path [file join [file dirname [info script]] lib]
puts [package require mypkg]
puts [mypkg::hello]
""")


def test_package_require_finds_a_package_on_tcllibpath(tmp_path):
    # B29: init.tcl puts $env(TCLLIBPATH)'s directories on auto_path; tclsh is the truth
    if tcl_diff.TCLSH is None:
        pytest.skip("tclsh not installed")
    (tmp_path / "lib" / "mypkg").mkdir(parents=True)
    (tmp_path / "lib" / "mypkg" / "pkgIndex.tcl").write_text(
        "package ifneeded mypkg 1.2 [list package provide mypkg 1.2]\n")
    (tmp_path / "s.tcl").write_text("puts [package require mypkg]\nputs [lrange $auto_path 0 1]\n")
    env = {**os.environ, "TCLLIBPATH": "lib {/no such}"}
    runs = [subprocess.run(cmd + ["s.tcl"], cwd=tmp_path, capture_output=True, text=True, env=env)
            for cmd in ([tcl_diff.TCLSH], [sys.executable, "-m", "rqs"])]
    assert [(p.stdout, p.stderr, p.returncode) for p in runs][0] == \
        [(p.stdout, p.stderr, p.returncode) for p in runs][1]
