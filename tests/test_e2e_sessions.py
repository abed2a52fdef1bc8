"""End-to-end sessions as a user types them, checked against the specification.

Formats come from Appendix C (C.2.3 mstats, C.4 gsap/vp/pdp/ivp); values are
checked against independent computations: trimesh on the PLY file rqs
exports (areas, volumes, vertex counts, bounds), closed forms for the sphere
(area 4 pi r^2, volume 4/3 pi r^3, distance | |p| - r |), and dense
sampling of the exported mesh for the Monte Carlo metrics.
"""

import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from plyfile import PlyData

from rqs.shell import make_interp
from rqs.tcl.errors import TclError

ROOT = Path(__file__).resolve().parent.parent
NUM = r"-?\d\.\d{6}e[+-]\d{2,3}"          # C's %e, as C.4 prints it
GSAP = re.compile(rf"^gsap ({NUM})$")
VP = re.compile(rf"^vp ({NUM})$")
PDP = re.compile(rf"^pdp \{{(\d+) (\d+)\}} \{{({NUM}) ({NUM})\}}$")
IVP = re.compile(rf"^ivp \{{(\d+) (\d+)\}} \{{(\S+) (\S+)\}} \{{({NUM}) ({NUM})\}}$")
MSTATS = re.compile(r"^\{vertices (\d+)\} \{polygons (\d+)\} "
                    r"\{extents \{(\S+) (\S+) (\S+)\} \{(\S+) (\S+) (\S+)\}\}$")

RADIUS = 0.8


@pytest.fixture(scope="module")
def session():
    """The session of Sec. 5.2.3, with a float volume and every module loaded."""
    interp = make_interp("rqs", [])
    assert interp.eval("load_module march.so InstallMarch") == "module0"
    assert interp.eval("load_module rqs.so InstallRQS") == "module1"
    for name in ("track", "rawcon", "tricon", "splcon"):
        interp.eval(f"load_module {name}")
    assert interp.eval(f"fsphere -radius {RADIUS} -point {{0 0 0}} "
                       "-world {-1 -1 -1} {1 1 1}") == "sph0"
    assert interp.eval("volume float 16 16 16 -function sph0") == "vol0"
    return interp


def export(interp, surf, tmp_path):
    path = tmp_path / f"{surf}.ply"
    interp.eval(f"meshwrite {surf} {path}")
    return path, trimesh.load(path, process=False)


def test_result_formats_of_every_metric(session):
    # C.4: {gsap value}, {vp value}, {pdp {nsamples seed} {value error}},
    # {ivp {nsamples seed} {low high} {value error}}.
    surf = session.eval("march vol0 -low -1 -high 0")
    assert GSAP.match(session.eval(f"gsap sph0 {surf}"))
    assert GSAP.match(session.eval(f"gsap sph0 {surf} -relative"))
    assert VP.match(session.eval(f"vp sph0 {surf}"))
    pdp = PDP.match(session.eval(f"pdp sph0 {surf} -nsamples 500 -seed 42"))
    assert pdp and pdp.group(1) == "500" and pdp.group(2) == "42"
    ivp = IVP.match(session.eval(f"ivp sph0 {surf} -nsamples 300 -seed 9"))
    assert ivp and ivp.group(1) == "300" and ivp.group(2) == "9"
    # The band defaults to the one the surface was reconstructed with.
    assert [float(ivp.group(3)), float(ivp.group(4))] == [-1.0, 0.0]
    ivp = IVP.match(session.eval(f"ivp sph0 {surf} -nsamples 300 -seed 9 -low -0.5"))
    assert [float(ivp.group(3)), float(ivp.group(4))] == [-0.5, 0.0]


def test_without_a_seed_the_reported_seed_repeats_the_run(session):
    surf = session.eval("march vol0 -low -1 -high 0")
    first = session.eval(f"pdp sph0 {surf} -nsamples 400")
    seed = PDP.match(first).group(2)
    assert session.eval(f"pdp sph0 {surf} -nsamples 400 -seed {seed}") == first
    first = session.eval(f"ivp sph0 {surf} -nsamples 400")
    seed = IVP.match(first).group(2)
    assert session.eval(f"ivp sph0 {surf} -nsamples 400 -seed {seed}") == first


def test_default_sample_count_is_125000(session):
    surf = session.eval("march vol0 -low -1 -high 0")
    assert PDP.match(session.eval(f"pdp sph0 {surf} -seed 1")).group(1) == "125000"


def test_march_surface_against_trimesh_and_closed_forms(session, tmp_path):
    surf = session.eval("march vol0 -low -1 -high 0")
    path, mesh = export(session, surf, tmp_path)
    # mstats (C.2.3) counts and bounds what the file holds.
    stats = MSTATS.match(session.eval(f"mstats {surf}"))
    assert stats, session.eval(f"mstats {surf}")
    assert int(stats.group(1)) == len(mesh.vertices)
    assert int(stats.group(2)) == len(mesh.faces)
    np.testing.assert_allclose([float(g) for g in stats.groups()[2:]],
                               mesh.bounds.ravel(), rtol=1e-12)
    assert mesh.is_watertight
    # gsap and vp without options: estimate minus ideal (design notes 10, 11).
    area, volume = 4 * math.pi * RADIUS ** 2, 4 / 3 * math.pi * RADIUS ** 3
    gsap = float(GSAP.match(session.eval(f"gsap sph0 {surf}")).group(1))
    assert gsap == pytest.approx(mesh.area - area, rel=1e-5)
    relative = float(GSAP.match(session.eval(f"gsap sph0 {surf} -relative")).group(1))
    assert relative == pytest.approx((mesh.area - area) / area, rel=1e-5)
    absolute = float(GSAP.match(session.eval(f"gsap sph0 {surf} -abs")).group(1))
    assert absolute == pytest.approx(abs(mesh.area - area) / area, rel=1e-5)
    vp = float(VP.match(session.eval(f"vp sph0 {surf}")).group(1))
    assert vp == pytest.approx(mesh.volume - volume, rel=1e-5)
    # Every vertex lies within a voxel of the sphere.
    spacing = float(session.eval("vol0 voxelWidth"))
    assert spacing == pytest.approx(2 / 15)
    assert np.abs(np.linalg.norm(mesh.vertices, axis=1) - RADIUS).max() < spacing


def test_monte_carlo_metrics_agree_with_dense_sampling(session, tmp_path):
    surf = session.eval("march vol0 -low -1 -high 0")
    _, mesh = export(session, surf, tmp_path)
    points, _ = trimesh.sample.sample_surface(mesh, 400_000, seed=5)
    r = np.linalg.norm(points, axis=1)
    truth_pdp = np.abs(r - RADIUS).mean()
    # ivp at tau = 0 divides by the reference's range (design note 12).
    fmin, fmax = map(float, session.eval("sph0 range").split())
    assert (fmin, fmax) == pytest.approx((-RADIUS ** 2, 3 - RADIUS ** 2))
    truth_ivp = (((r ** 2 - RADIUS ** 2) / (fmax - fmin)) ** 2).mean()
    pdp = PDP.match(session.eval(f"pdp sph0 {surf} -nsamples 20000 -seed 3"))
    value, error = float(pdp.group(3)), float(pdp.group(4))
    assert abs(value - truth_pdp) < 4 * error + 1e-3 * truth_pdp
    ivp = IVP.match(session.eval(f"ivp sph0 {surf} -nsamples 20000 -seed 3"))
    value, error = float(ivp.group(5)), float(ivp.group(6))
    assert abs(value - truth_ivp) < 4 * error + 1e-3 * truth_ivp


def test_error_images_are_stored_and_exported(session, tmp_path):
    surf = session.eval("march vol0 -low -1 -high 0")
    low, high = map(float, session.eval(f"pdpImage sph0 {surf}").split())
    path, mesh = export(session, surf, tmp_path)
    per_vertex = np.abs(np.linalg.norm(mesh.vertices, axis=1) - RADIUS)
    assert (low, high) == pytest.approx((per_vertex.min(), per_vertex.max()), rel=1e-6)
    vertex = PlyData.read(path)["vertex"].data
    np.testing.assert_allclose(vertex["quality"], per_vertex, rtol=1e-6, atol=1e-12)  # MeshLab's name
    # ivpImage replaces it; its range covers the per-vertex ivp integrand.
    low, high = map(float, session.eval(f"ivpImage sph0 {surf}").split())
    fmin, fmax = map(float, session.eval("sph0 range").split())
    h = ((np.linalg.norm(mesh.vertices, axis=1) ** 2 - RADIUS ** 2) / (fmax - fmin)) ** 2
    assert (low, high) == pytest.approx((h.min(), h.max()), rel=1e-5, abs=1e-15)
    assert session.eval(f"mstats {surf}").startswith(f"{{vertices {len(mesh.vertices)}}}")


def test_track_writes_quads_that_read_back(session, tmp_path):
    surf = session.eval("track vol0 -low -1 -high 0")
    path = tmp_path / "track.ply"
    session.eval(f"meshwrite {surf} {path}")
    faces = PlyData.read(path)["face"].data["vertex_indices"]
    assert {len(f) for f in faces} == {4}
    stats = MSTATS.match(session.eval(f"mstats {surf}"))
    assert int(stats.group(2)) == len(faces)
    # The faces are voxel faces: every coordinate is a node +- half a voxel.
    vertices = trimesh.load(path, process=False).vertices
    half = np.round((vertices + 1) / (2 / 15) - 0.5, 9)
    assert np.all(half == np.round(half))
    # A read-back copy is a new surface with the same statistics.
    copy = session.eval(f"meshread {path}")
    assert session.eval(f"mstats {copy}") == session.eval(f"mstats {surf}")
    assert session.eval(f"gsap sph0 {copy}") == session.eval(f"gsap sph0 {surf}")


@pytest.mark.parametrize("algorithm", ["march", "track", "tricon", "rawcon", "splcon"])
def test_each_algorithm_makes_the_surface_the_spec_names(session, algorithm):
    surf = session.eval(f"{algorithm} vol0 -low -1 -high 0")
    assert re.fullmatch(r"surf\d+", surf)
    assert session.eval(f"objIsSurface {surf}") == "1"
    assert session.eval(f"objIsVolume {surf}") == "0"
    assert session.eval(f"sthreshold {surf}") == "-1.0 0.0"
    assert session.eval(f"slow {surf}") == "-1.0"
    kind = "spline" if algorithm == "splcon" else "mesh"
    assert session.eval(f"stype {surf}") == kind
    assert session.eval(f"objName {surf}") == kind
    if kind == "spline":
        patches = int(session.eval(f"spline {surf} npatches"))
        assert patches > 0
        mesh = session.eval(f"splmesh {surf} {patches - 1} -ucurves 3 -vcurves 4")
        assert MSTATS.match(session.eval(f"mstats {mesh}")).group(1, 2) == ("20", "12")
        control = session.eval(f"splcontrol {surf} 0")
        assert MSTATS.match(session.eval(f"mstats {control}")).group(1, 2) == ("16", "9")
        assert GSAP.match(session.eval(f"gsap sph0 {surf} -relative"))
    else:
        assert MSTATS.match(session.eval(f"mstats {surf}"))
    if algorithm != "rawcon":
        value = float(PDP.match(session.eval(
            f"pdp sph0 {surf} -nsamples 2000 -seed 1")).group(3))
        assert 0 < value < 2 / 15  # within a voxel of the sphere on average


def test_rawcon_contours_lie_on_the_sphere_slices(session):
    surf = session.eval("rawcon vol0 -low -1 -high 0")
    from rqs.modules.registry import registry

    mesh = registry(session).get(surf)
    assert len(mesh.faces) == 0 and len(mesh.loops) > 0
    stats = MSTATS.match(session.eval(f"mstats {surf}"))
    assert int(stats.group(2)) == len(mesh.loops)
    z_nodes = -1 + np.arange(16) * 2 / 15
    assert np.abs(mesh.vertices[:, 2][:, None] - z_nodes).min(axis=1).max() < 1e-12


def test_resampled_volume_measured_against_the_original(session):
    # Chapter 6's second class: reconstruct from a coarser resampling and use
    # the original volume as the reference function.
    coarse = session.eval("volume float 8 8 8 -function vol0")
    assert session.eval(f"{coarse} world") == session.eval("vol0 world")
    surf = session.eval(f"march {coarse} -low -1 -high 0")
    assert PDP.match(session.eval(f"pdp vol0 {surf} -nsamples 1000 -seed 2"))
    assert IVP.match(session.eval(f"ivp vol0 {surf} -nsamples 1000 -seed 2"))
    assert GSAP.match(session.eval(f"gsap vol0 {surf} -relative"))


def test_obj_delete_removes_the_handle_command(session):
    sph = session.eval("fsphere -radius 0.5")
    vol = session.eval(f"volume byte 8 8 8 -function {sph}")
    surf = session.eval(f"march {vol} -low 0 -high 40")
    assert session.eval(f"objName {sph}") == "sphere"
    session.eval(f"objDelete {surf} {vol}")
    assert session.eval(f"info commands {surf}") == ""
    assert session.eval(f"info commands {vol}") == ""
    assert session.eval(f"objIsVolume {vol}") == "0"
    with pytest.raises(TclError, match=f'invalid command name "{vol}"'):
        session.eval(f"{vol} range")
    assert session.eval(f"{sph} radius") == "0.5"
    session.eval(f"objDelete {sph}")
    assert session.eval(f"info commands {sph}") == ""


def test_unload_module_removes_its_commands_but_not_its_objects():
    interp = make_interp("rqs", [])
    interp.eval("fsphere -radius 0.8; volume float 8 8 8 -function sph0")
    handle = interp.eval("load_module track")
    surf = interp.eval("track vol0 -low -1 -high 0")
    stats = interp.eval(f"mstats {surf}")
    interp.eval(f"unload_module {handle}")
    assert interp.eval("info commands track") == ""
    with pytest.raises(TclError, match='invalid command name "track"'):
        interp.eval("track vol0")
    assert interp.eval(f"mstats {surf}") == stats
    with pytest.raises(TclError, match="unknown module"):
        interp.eval(f"unload_module {handle}")
    again = interp.eval("load_module track")
    assert again != handle and interp.eval("info commands track") == "track"
    # Loading it a second time gives back the same handle (design note 3).
    assert interp.eval("load_module track.so InstallTrack") == again


# ---------------------------------------------------------------------------
# the shell and the scripts shipped in scripts/
# ---------------------------------------------------------------------------

def rqs(*args, stdin=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "rqs", *args], input=stdin, cwd=cwd or ROOT,
                          capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def test_worked_example_script_prints_the_session():
    run = rqs("scripts/worked_example.rqs")
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[:5] == ["module0", "module1", "sph0", "vol0", "surf0"]
    assert GSAP.match(lines[5]) and len(lines) == 6
    # What the script's comment says it prints: the dissertation's line.
    assert lines[5] == "gsap 1.591412e-01"


def test_sweep_grid_with_argv():
    run = rqs("scripts/sweep_grid.rqs", "8 16", "2000", "4")
    assert run.returncode == 0, run.stderr
    header, *rows = run.stdout.splitlines()
    assert header.split() == ["grid", "method", "polygons", "gsap_abs", "vp", "pdp", "ivp"]
    table = [row.split() for row in rows]
    assert [(r[0], r[1]) for r in table] == [(n, m) for n in ("8", "16")
                                               for m in ("march", "track", "tricon")]
    by = {(r[0], r[1]): r for r in table}
    for method in ("march", "track", "tricon"):
        # pdp and ivp fall as the grid gets denser (as the comment says).
        assert float(by["16", method][5]) < float(by["8", method][5])
        assert float(by["16", method][6]) < float(by["8", method][6])
    assert by["8", "tricon"][4] == "open"
    assert float(by["16", "march"][3]) < float(by["8", "march"][3])
    assert 0.3 < float(by["16", "track"][3]) < 0.7   # the staircase: about 1/2


def test_sweep_threshold_with_argv():
    run = rqs("scripts/sweep_threshold.rqs", "20 40 60", "16", "2000")
    assert run.returncode == 0, run.stderr
    header, *rows = run.stdout.splitlines()
    assert header.split()[:4] == ["level", "tau", "radius", "polygons"]
    table = [[float(x) for x in row.split()] for row in rows]
    assert [r[0] for r in table] == [20, 40, 60]
    for level, tau, radius, *_ in table:
        # Byte level -> function units through the volume's sampled range.
        assert radius == pytest.approx(math.sqrt(1 + tau), abs=1e-4)
    assert table[0][1] < table[1][1] < table[2][1]
    # The default ivp peaks where tau is nearest 0 (level 40), as the comment says.
    assert table[1][6] > table[0][6] and table[1][6] > table[2][6]


def test_piped_session_and_batch_errors(tmp_path):
    run = rqs(stdin="load_module march\nfsphere -radius 0.5\n"
                    "puts [objName [march [volume byte 8 8 8 -function sph0] -low 0 -high 30]]\n")
    assert run.returncode == 0 and run.stdout == "mesh\n", run.stderr
    script = tmp_path / "bad.rqs"
    script.write_text("puts start\nvolume byte 0 4 4\nputs never\n")
    run = rqs(str(script))
    assert run.returncode == 1 and run.stdout == "start\n"
    assert run.stderr.startswith("volume width must be a positive integer, not 0\n"
                                 "    while executing\n\"volume byte 0 4 4\"")
    assert "Traceback" not in run.stderr
    run = rqs("-c", "puts [llength $argv]; puts [lindex $argv 0]", "a b", "c")
    assert run.returncode == 0 and run.stdout == "2\na b\n"


def test_session_with_argv(tmp_path):
    script = tmp_path / "args.rqs"
    script.write_text('puts "$argc [lindex $argv 0] [file tail $argv0]"\n'
                      "fsphere -radius [lindex $argv 0]\nputs [sph0 area]\n")
    run = rqs(str(script), "0.5", "extra")
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0] == "2 0.5 args.rqs"
    assert float(lines[1]) == pytest.approx(4 * math.pi * 0.25)


def test_no_python_warning_reaches_the_user():
    # A Marschner-Lobb band at the function's maximum: the ideal area's
    # quadrature does not converge; the user gets a Tcl error, not scipy's warning.
    run = rqs("-c", "load_module march; load_module rqs.so InstallRQS; fmarschnerlobb\n"
                    "volume float 14 14 14 -function ml0; set m [vol0 max]\n"
                    "catch {gsap ml0 [march vol0 -low $m -high $m] -relative -tau band} msg\n"
                    "puts $msg")
    assert run.returncode == 0
    assert "did not converge" in run.stdout
    assert "Warning" not in run.stderr and ".py" not in run.stderr, run.stderr


def test_spec_defaults_and_widget_answers():
    # C.2.1: radius 1.0, point {0 0 0}, world {-1 -1 -1} {1 1 1}, height 1.0.
    interp = make_interp("rqs", [])
    assert interp.eval("fsphere") == "sph0"
    assert interp.eval("fcylinder") == "cyl0"
    assert interp.eval("hyperboloid") == "hyp0"
    world = "{-world {-1.0 -1.0 -1.0} {1.0 1.0 1.0}}"
    assert interp.eval("sph0 configure") == f"{{-radius 1.0}} {{-point {{0.0 0.0 0.0}}}} {world}"
    assert interp.eval("hyp0 configure") == \
        f"{{-radius 1.0}} {{-point {{0.0 0.0 0.0}}}} {{-height 1.0}} {world}"
    assert [interp.eval(f"{h} name") for h in ("sph0", "cyl0", "hyp0")] == \
        ["sphere", "cylinder", "hyperboloid"]
    # F = x^2 + y^2 + z^2 - r^2 over the world box: min at the centre, max at a corner.
    assert interp.eval("sph0 range") == "-1.0 2.0"
    assert float(interp.eval("sph0 value {0.5 0.5 0.5}")) == pytest.approx(-0.25)
    assert float(interp.eval("sph0 distance {2 0 0}")) == pytest.approx(1.0)
    assert float(interp.eval("sph0 area")) == pytest.approx(4 * math.pi)
    # A homogeneous point {x y z w} is (x/w, y/w, z/w) (C.1).
    assert interp.eval("sph0 value {1 1 1 2}") == interp.eval("sph0 value {0.5 0.5 0.5}")
    # C.2.2: voxel sizes are (max - min) / (n - 1).
    assert interp.eval("volume byte 5 9 3 -world {0 0 0} {4 2 1}") == "vol0"
    assert [interp.eval(f"vol0 {q}") for q in
            ("name", "width", "height", "depth", "voxelWidth", "voxelHeight", "voxelDepth")] == \
        ["volume", "5", "9", "3", "1.0", "0.25", "0.5"]
    # Without -world or -function the world is {0 0 0}..{w-1 h-1 d-1} (design note 5).
    interp.eval("volume float 4 5 6")
    assert interp.eval("vol1 world") == "{0.0 0.0 0.0} {3.0 4.0 5.0}"
    # With -function and no -world the volume takes the function's world.
    interp.eval("fsphere -world {-2 -2 -2} {3 3 3}")
    interp.eval("volume float 4 4 4 -function sph1")
    assert interp.eval("vol2 world") == "{-2.0 -2.0 -2.0} {3.0 3.0 3.0}"
    assert [interp.eval(f"objIs{k} sph0") for k in ("Function", "Volume", "Surface")] == \
        ["1", "0", "0"]
    assert interp.eval("stype sph0") == "sph0 is not a surface"  # C.2.3's wording


@pytest.mark.parametrize("algorithm", ["march", "track", "tricon"])
def test_gsap_and_vp_of_each_mesh_against_trimesh(session, tmp_path, algorithm):
    surf = session.eval(f"{algorithm} vol0 -low -1 -high 0")
    _, mesh = export(session, surf, tmp_path)   # trimesh splits track's quads
    area, volume = 4 * math.pi * RADIUS ** 2, 4 / 3 * math.pi * RADIUS ** 3
    gsap = float(GSAP.match(session.eval(f"gsap sph0 {surf}")).group(1))
    assert gsap == pytest.approx(mesh.area - area, rel=1e-5)
    if mesh.is_watertight:
        vp = float(VP.match(session.eval(f"vp sph0 {surf}")).group(1))
        assert vp == pytest.approx(mesh.volume - volume, rel=1e-5)
    else:
        # tricon tiles between slices only: no caps, no enclosed volume.
        assert algorithm == "tricon"
        with pytest.raises(TclError, match="not closed"):
            session.eval(f"vp sph0 {surf}")


def first_stderr_line_when_stdout_closes(command, script):
    """Run a script whose reader stops after one line; return stderr's first line."""
    proc = subprocess.Popen([*command, str(script)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, cwd=ROOT,
                            env={**os.environ, "PYTHONPATH": str(ROOT)})
    proc.stdout.readline()
    proc.stdout.close()
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err.decode().splitlines()[0]


def test_a_closed_stdout_pipe_is_a_tcl_error(tmp_path):
    script = tmp_path / "many.tcl"
    script.write_text('for {set i 0} {$i < 200000} {incr i} { puts "line $i" }\n')
    expected = (1, 'error writing "stdout": broken pipe')   # tclsh 8.6's answer
    assert first_stderr_line_when_stdout_closes([sys.executable, "-m", "rqs"], script) == expected


def test_a_full_disk_on_stdout_is_a_tcl_error(tmp_path):
    script = tmp_path / "hello.tcl"
    script.write_text("puts hello\n")
    with open("/dev/full", "w") as full:
        run = subprocess.run([sys.executable, "-m", "rqs", str(script)], stdout=full,
                             stderr=subprocess.PIPE, text=True, cwd=ROOT, timeout=120,
                             env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert run.returncode == 1
    assert run.stderr.splitlines()[0] == 'error writing "stdout": no space left on device'


def test_a_closed_stdout_gives_no_python_traceback():
    run = subprocess.run(["bash", "-c", f"{sys.executable} -m rqs -c 'puts hi' >&-"],
                         capture_output=True, text=True, cwd=ROOT, timeout=120,
                         env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert "Traceback" not in run.stderr, run.stderr


def test_render_the_error_image_to_a_file(tmp_path):
    # The rendering session of the README: march, pdpImage, glMeshErrorImage, glImage get.
    out = tmp_path / "error.ppm"
    run = rqs("-c", f"""
        load_module march; load_module rqs.so InstallRQS
        fsphere -radius 1.0 -world {{-1.5 -1.5 -1.5}} {{1.5 1.5 1.5}}
        volume float 16 16 16 -function sph0
        set s [march vol0 -low -10 -high 0]
        glRaster .r -width 64 -height 64
        glClearColor -color {{0 0 0 1}}
        glEnable depth_test
        glMatrixMode projection; glLoadIdentity; glOrtho -1.2 1.2 -1.2 1.2 -5 5
        glMatrixMode modelview; glLoadIdentity
        set range [pdpImage sph0 $s]
        glMeshErrorImage $s {{*}}$range
        glImage get {out}
        puts $range""")
    assert run.returncode == 0, run.stderr
    low, high = map(float, run.stdout.split())
    assert 0 <= low < high < 2 * 3 / 15          # within two voxels of the sphere
    header = out.read_bytes()[:15].split()
    assert header[:4] == [b"P6", b"64", b"64", b"255"]
    pixels = np.frombuffer(out.read_bytes()[-64 * 64 * 3:], np.uint8).reshape(64, 64, 3)
    assert pixels[0, 0].tolist() == [0, 0, 0]                # background at a corner
    disc = pixels[16:48, 16:48].reshape(-1, 3)
    assert (disc.sum(axis=1) > 0).all()                       # the sphere covers the centre
    assert len({tuple(p) for p in disc}) > 10                 # coloured by error, not flat


def test_byte_volume_metrics_compare_in_function_units(tmp_path):
    # Sec. 2.2's bytes (-quantize up): v' = floor((v - min)/(max - min) 255), min and
    # max of the samples; a byte level L stands for F = min + L/255 (max - min), and
    # pdp -tau band and ivp measure against the isosurface F = tau of the sphere function.
    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume byte 24 24 24 -function sph0 -quantize up")
    nodes = np.linspace(-1.5, 1.5, 24)
    x, y, z = np.meshgrid(nodes, nodes, nodes, indexing="ij")
    samples = x ** 2 + y ** 2 + z ** 2 - 1.0
    fmin, fmax = samples.min(), samples.max()
    assert [float(v) for v in interp.eval("vol0 scale").split()] == pytest.approx([fmin, fmax])
    level = 80
    tau = fmin + level / 255 * (fmax - fmin)
    surf = interp.eval(f"march vol0 -low 0 -high {level}")
    _, mesh = export(interp, surf, tmp_path)
    points, _ = trimesh.sample.sample_surface(mesh, 400_000, seed=11)
    r = np.linalg.norm(points, axis=1)
    truth_pdp = np.abs(r - math.sqrt(1 + tau)).mean()       # distance to F = tau
    truth_ivp = (((r ** 2 - 1 - tau) / tau) ** 2).mean()     # H of design note 12
    pdp = PDP.match(interp.eval(f"pdp sph0 {surf} -nsamples 20000 -seed 4 -tau band"))
    assert abs(float(pdp.group(3)) - truth_pdp) < 4 * float(pdp.group(4)) + 1e-3 * truth_pdp
    ivp = IVP.match(interp.eval(f"ivp sph0 {surf} -nsamples 20000 -seed 4"))
    assert abs(float(ivp.group(5)) - truth_ivp) < 4 * float(ivp.group(6)) + 1e-3 * truth_ivp
    # The band ivp reports is the surface's, in byte levels.
    assert [float(ivp.group(3)), float(ivp.group(4))] == [0.0, 80.0]
    assert [float(v) for v in interp.eval(f"sthreshold {surf}").split()] == [0.0, 80.0]


def test_info_complete_sees_a_trailing_backslash_newline():
    interp = make_interp("rqs", [])
    # tclsh 8.6: info complete "puts a \\\n" -> 0 (the newline is escaped)
    assert interp.eval('info complete "puts a \\\\\\n"') == "0"


def test_the_worked_example_typed_at_the_prompt(tmp_path):
    pexpect = pytest.importorskip("pexpect")
    env = dict(os.environ, HOME=str(tmp_path), TERM="dumb", PYTHONPATH=str(ROOT))
    child = pexpect.spawn(sys.executable, ["-m", "rqs"], env=env, cwd=str(tmp_path),
                          encoding="utf-8", timeout=60)
    child.expect_exact("rqs> ")
    child.send("fsphere -radius 1.0 -point { 0.0 0.0 0.0 } \\\r")
    child.send("-world { -1.5 -1.5 -1.5 } { 1.5 1.5 1.5 }\r")
    child.expect_exact("sph0")
    child.expect_exact("rqs> ")
    child.send("sph0 world\r")
    child.expect_exact("rqs> ")
    output = child.before
    child.sendline("exit")
    child.expect(pexpect.EOF)
    assert "{-1.5 -1.5 -1.5} {1.5 1.5 1.5}" in output, output


def test_resampling_a_volume_on_a_coarser_grid(tmp_path):
    # Sec. 6.1.3: trilinear resampling. On a grid whose nodes are every other node of
    # the original, the resampled values are the original samples themselves; between
    # nodes they are the trilinear blend (here checked against scipy's interpolator).
    from scipy.interpolate import RegularGridInterpolator

    interp = make_interp("rqs", [])
    interp.eval("hyperboloid -radius 0.5 -height 1 -world {-1 -1 -1} {1 1 1}")
    interp.eval("volume float 17 17 17 -function hyp0")
    interp.eval("volume float 9 9 9 -function vol0")
    for script in ("vol0 write -raw {0}/fine.raw", "vol1 write -raw {0}/coarse.raw"):
        interp.eval(script.format(tmp_path))
    fine = np.fromfile(tmp_path / "fine.raw", "<f4").reshape(17, 17, 17)
    coarse = np.fromfile(tmp_path / "coarse.raw", "<f4").reshape(9, 9, 9)
    np.testing.assert_array_equal(coarse, fine[::2, ::2, ::2])
    nodes = np.linspace(-1, 1, 17)
    trilinear = RegularGridInterpolator((nodes, nodes, nodes), fine.astype(np.float64))
    rng = np.random.default_rng(3)
    for x, y, z in rng.uniform(-1, 1, (20, 3)).tolist():
        expected = trilinear([[z, y, x]])[0]                  # data is [z][y][x]
        assert float(interp.eval(f"vol0 value {{{x!r} {y!r} {z!r}}}")) == \
            pytest.approx(expected, rel=1e-6, abs=1e-6)
