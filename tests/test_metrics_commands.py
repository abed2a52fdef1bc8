"""The metric commands from Tcl: result formats, the Sec. 5.2.3 example, every bad input."""

import math
import os
import re
import sys

import numpy as np
import pytest
from scipy import integrate

from rqs.tcl.errors import TclError

E = r"-?\d\.\d{6}e[+-]\d\d"


@pytest.fixture
def interp():
    from rqs.shell import make_interp

    it = make_interp("rqs", [])
    it.eval("load_module march; load_module rqs.so InstallRQS")
    it.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")  # sph0
    it.eval("volume float 32 32 32 -function sph0")  # vol0
    it.eval("march vol0 -low -10 -high 0")  # surf0: closed sphere, τ = 0
    return it


def registry_object(interp, handle):
    from rqs.modules.registry import registry

    return registry(interp).get(handle)


def test_result_formats(interp):
    g = interp.eval("gsap sph0 surf0 -relative")
    assert re.fullmatch(r"gsap " + E, g)
    assert re.fullmatch(r"vp " + E, interp.eval("vp sph0 surf0 -abs"))
    p = interp.eval("pdp sph0 surf0 -nsamples 5000 -seed 42")
    assert re.fullmatch(r"pdp \{5000 42\} \{%s %s\}" % (E, E), p)
    i = interp.eval("ivp sph0 surf0 -nsamples 5000 -seed 42 -normalize range")
    assert re.fullmatch(r"ivp \{5000 42\} \{-10.0 0.0\} \{%s %s\}" % (E, E), i)
    # A float band prints as sthreshold prints it.
    assert interp.eval(f"lindex {{{i}}} 2") == interp.eval("sthreshold surf0")
    # A Tcl list of three elements whose parts index as C.4 describes.
    assert interp.eval(f"llength {{{p}}}") == "3"
    assert interp.eval(f"lindex {{{p}}} 1 0") == "5000"


def test_gsap_value_matches_trimesh(interp):
    import trimesh

    surf = registry_object(interp, "surf0")
    area = trimesh.Trimesh(surf.vertices, surf.triangles(), process=False).area
    expected = (area - 4 * math.pi) / (4 * math.pi)
    printed = float(interp.eval("gsap sph0 surf0 -relative").split()[1])
    assert printed == pytest.approx(expected, rel=1e-6)
    assert float(interp.eval("gsap sph0 surf0").split()[1]) == pytest.approx(area - 4 * math.pi, rel=1e-6)


def test_fresh_seed_is_reported_and_repeats(interp):
    first = interp.eval("pdp sph0 surf0 -nsamples 2000")
    seed = interp.eval(f"lindex {{{first}}} 1 1")
    again = interp.eval(f"pdp sph0 surf0 -nsamples 2000 -seed {seed}")
    assert again == first
    assert interp.eval("ivp sph0 surf0 -nsamples 2000 -seed 9 -normalize none") == \
        interp.eval("ivp sph0 surf0 -nsamples 2000 -seed 9 -normalize none")


def test_ivp_default_normalisation_at_tau_zero_uses_range(interp):
    a = interp.eval("ivp sph0 surf0 -nsamples 3000 -seed 5")
    b = interp.eval("ivp sph0 surf0 -nsamples 3000 -seed 5 -normalize range")
    assert a == b
    none = interp.eval("ivp sph0 surf0 -nsamples 3000 -seed 5 -normalize none")
    lo, hi = (float(x) for x in interp.eval("sph0 range").split())
    v_range = float(interp.eval(f"lindex {{{b}}} 3 0"))
    v_none = float(interp.eval(f"lindex {{{none}}} 3 0"))
    assert v_range == pytest.approx(v_none / (hi - lo) ** 2, rel=1e-9)


def test_error_images(interp, tmp_path):
    surf = registry_object(interp, "surf0")
    result = interp.eval("pdpImage sph0 surf0")
    lo, hi = (float(x) for x in result.split())
    dist = np.abs(np.linalg.norm(surf.vertices, axis=1) - 1.0)
    assert lo == pytest.approx(dist.min(), rel=1e-6, abs=1e-12)
    assert hi == pytest.approx(dist.max(), rel=1e-6)
    np.testing.assert_allclose(surf.vertex_data["error"], dist, rtol=1e-12, atol=1e-15)
    index = surf.vertex_data["error_index"]
    assert index.dtype == np.uint8 and index.min() == 0 and index.max() == 255
    assert interp.eval("surf0 data error") != ""
    result = interp.eval("ivpImage sph0 surf0 -low -10 -high 0.5")
    f = (surf.vertices ** 2).sum(axis=1) - 1.0
    h = ((f - 0.5) / 0.5) ** 2
    lo, hi = (float(x) for x in result.split())
    assert lo == pytest.approx(h.min(), rel=1e-6) and hi == pytest.approx(h.max(), rel=1e-6)
    plyfile = pytest.importorskip("plyfile")
    path = tmp_path / "err.ply"
    interp.eval(f"surf0 write {path}")
    vertex = plyfile.PlyData.read(str(path))["vertex"]
    np.testing.assert_allclose(vertex["quality"], h, rtol=1e-6)   # the error as MeshLab's quality


BAD = [
    ("gsap sph0", "wrong # args"),
    ("gsap surf0 surf0", "is not a function or volume object"),
    ("gsap sph0 sph0", "is not a surface"),
    ("gsap nothing surf0", "nothing"),
    ("gsap sph0 surf0 -bogus", 'bad option "-bogus"'),
    ("pdp sph0 surf0 -nsamples 0", "-nsamples must be a positive integer"),
    ("pdp sph0 surf0 -nsamples -3", "-nsamples must be a positive integer"),
    ("pdp sph0 surf0 -nsamples abc", 'expected integer but got "abc"'),
    ("pdp sph0 surf0 -nsamples 1.5", 'expected integer but got "1.5"'),
    ("pdp sph0 surf0 -nsamples", 'value for "-nsamples" missing'),
    ("pdp sph0 surf0 -nsamples 10000000000000", "is too many: at most 1000000000"),
    ("pdp sph0 surf0 -seed xyz", 'expected integer but got "xyz"'),
    ("pdp sph0 surf0 -seed -1", "-seed must be a non-negative integer"),
    ("ivp sph0 surf0 -seed 1.0", 'expected integer but got "1.0"'),
    ("ivp sph0 surf0 -normalize sometimes", '"sometimes"'),
    ("ivp sph0 surf0 -normalize tau", "τ = 0"),
    ("ivp sph0 surf0 -low 1 -high 0", "threshold band is empty"),
    ("ivpImage sph0 surf0 -normalize tau", "τ = 0"),
    ("ivp sph0 surf0 -nsamples 10 -high nan", "-high must be a number, not NaN"),
    ("ivpImage sph0 surf0 -low NaN", "-low must be a number, not NaN"),
    ("pdpImage sph0 surf0 extra", "wrong # args"),
]


@pytest.mark.parametrize("script,message", BAD)
def test_bad_input_is_a_clear_error(interp, script, message):
    before = interp.eval("mstats surf0")
    with pytest.raises(TclError) as info:
        interp.eval(script)
    assert message in info.value.message
    assert interp.eval("mstats surf0") == before
    assert "error" not in registry_object(interp, "surf0").vertex_data


def test_empty_open_and_uncovered_surfaces(interp):
    interp.eval("march vol0 -low 100 -high 200")  # surf1: no node in the band
    for cmd in ("gsap", "vp", "pdp", "ivp", "pdpImage", "ivpImage"):
        with pytest.raises(TclError, match="empty"):
            interp.eval(f"{cmd} sph0 surf1")
    interp.eval("march vol0 -low -10 -high 1.5")  # surf2: F = 1.5 leaves the box: open
    with pytest.raises(TclError, match=r"not closed: it has \d+ boundary edges"):
        interp.eval("vp sph0 surf2")
    interp.eval("fsphere -radius 1.0 -world {-0.5 -0.5 -0.5} {0.5 0.5 0.5}")  # sph1
    for cmd in ("gsap", "pdp", "ivp", "pdpImage", "ivpImage"):
        with pytest.raises(TclError, match="does not cover"):
            interp.eval(f"{cmd} sph1 surf0")


def test_spline_overshooting_the_box_by_less_than_a_voxel_is_measured(interp):
    # splcon's spline lofted along the grid's faces (-close) bulges past them; an analytic
    # reference is defined there, so a voxel's overshoot is accepted.
    interp.eval("load_module splcon")
    interp.eval("volume byte 32 32 32 -function sph0")  # vol1
    interp.eval("splcon vol1 -low 0 -high 212 -close")  # surf1
    from rqs.metrics.coverage import surface_extent

    lo, hi = surface_extent(registry_object(interp, "surf1"))
    assert lo.min() < -1.5 or hi.max() > 1.5
    assert re.fullmatch(r"gsap " + E, interp.eval("gsap sph0 surf1 -relative"))
    assert interp.eval("lindex [pdp sph0 surf1 -nsamples 2000 -seed 1] 0") == "pdp"
    # Within half a voxel of its box a volume reference measures at the box's nearest point.
    assert max(-1.5 - lo.min(), hi.max() - 1.5) < 3.0 / 31 / 2
    assert interp.eval("lindex [pdp vol1 surf1 -nsamples 2000 -seed 1] 0") == "pdp"


def test_a_band_open_below_is_measured(interp):
    # -low -Inf: no grid value lies below, so only the high end (τ = 0) makes the surface.
    interp.eval("march vol0 -low -Inf -high 0")  # surf1
    out = interp.eval("ivp sph0 surf1 -nsamples 3000 -seed 2")
    assert interp.eval(f"lindex {{{out}}} 2") == "-Inf 0.0"
    same = interp.eval("ivp sph0 surf0 -nsamples 3000 -seed 2")
    assert interp.eval(f"lindex {{{out}}} 3") == interp.eval(f"lindex {{{same}}} 3")
    assert interp.eval("gsap sph0 surf1") == interp.eval("gsap sph0 surf0")
    assert interp.eval("vp sph0 surf1") == interp.eval("vp sph0 surf0")


def test_byte_volume_band_is_reported_in_byte_levels(interp):
    interp.eval("volume byte 32 32 32 -function sph0")  # vol1
    interp.eval("march vol1 -low 0 -high 40")  # surf1
    out = interp.eval("ivp sph0 surf1 -nsamples 2000 -seed 3")
    assert interp.eval(f"lindex {{{out}}} 2") == "0 40"
    out = interp.eval("ivp sph0 surf1 -nsamples 2000 -seed 3 -high 41")
    assert interp.eval(f"lindex {{{out}}} 2") == "0 41"


def corner_area(R, half):
    """Area of the sphere of radius R (half·√2 < R < half·√3) inside the cube [−half, half]³.

    Per octant: the octant's eighth of the sphere, less three quarter-caps beyond the faces,
    plus the three regions beyond two faces at once (Archimedes: dA = R dθ dz).
    """
    octant = 4 * math.pi * R * R / 8
    quarter_cap = math.pi * R * (R - half) / 2

    def arc(z):
        rho = math.sqrt(R * R - z * z)
        return max(0.0, math.acos(half / rho) - math.asin(half / rho))

    zmax = math.sqrt(R * R - 2 * half * half)
    double, _ = integrate.quad(arc, 0.0, zmax, epsabs=1e-14, epsrel=1e-12)
    return 8 * (octant - 3 * quarter_cap + 3 * R * double)


EXAMPLE = """\
load_module march.so InstallMarch
load_module rqs.so InstallRQS
fsphere -radius 1.0 -point { 0.0 0.0 0.0 } \\
-world { -1.5 -1.5 -1.5 } { 1.5 1.5 1.5 }
volume byte 64 64 64 -function sph0
march vol0 -low 0 -high 212
gsap sph0 surf0 -relative
"""


def test_worked_example_of_section_5_2_3(tmp_path):
    """The example runs verbatim at the rqs> prompt and prints a gsap line."""
    pexpect = pytest.importorskip("pexpect")
    import trimesh

    from rqs.shell import make_interp

    env = dict(os.environ, HOME=str(tmp_path), TERM="dumb")
    child = pexpect.spawn(sys.executable, ["-m", "rqs"], env=env, encoding="utf-8",
                          timeout=180, dimensions=(24, 200))
    child.expect_exact("rqs> ")
    transcript = ""
    for line in EXAMPLE.splitlines():
        child.sendline(line)
        child.expect(r"(rqs> |> )")
        transcript += child.before + child.after
    child.sendline("exit")
    child.expect(pexpect.EOF)
    match = re.search(r"gsap (" + E + ")", transcript)
    assert match, transcript
    assert match.group(1) == "1.591412e-01"  # as the dissertation prints it
    # Independent truth: the same surface, area by trimesh, against the unit sphere's own
    # area 4π (design note 10: the reference's surface F = 0).
    it = make_interp("rqs", [])
    it.eval(EXAMPLE)
    surf = registry_object(it, "surf0")
    est = trimesh.Trimesh(surf.vertices, surf.triangles(), process=False).area
    assert float(match.group(1)) == pytest.approx((est - 4 * math.pi) / (4 * math.pi), rel=1e-5)
    # One option away, the other reading: Sec. 2.2's upward bytes from the sampled extremes,
    # against the band's own isosurface F = τ, τ = min + 212·(max − min)/255, the sphere of
    # radius √(1 + τ) inside the cube (corner caps only).
    old = make_interp("rqs", [])
    answer = old.eval(EXAMPLE.replace("-function sph0", "-function sph0 -quantize up")
                      .replace("-relative", "-relative -tau band"))
    fmin, fmax = registry_object(old, "vol0").scale
    ideal_area = corner_area(math.sqrt(1 + fmin + 212 * (fmax - fmin) / 255), 1.5)
    surf = registry_object(old, "surf0")
    est = trimesh.Trimesh(surf.vertices, surf.triangles(), process=False).area
    assert float(answer.split()[1]) == pytest.approx((est - ideal_area) / ideal_area, rel=1e-5)
    assert answer == "gsap -2.955375e-02"


def test_status_reports_progress_on_stderr(interp):
    import io

    saved = interp.stderr
    interp.stderr = io.StringIO()
    try:
        quiet = interp.eval("ivp sph0 surf0 -nsamples 300000 -seed 1")
        assert interp.stderr.getvalue() == ""
        loud = interp.eval("ivp sph0 surf0 -nsamples 300000 -seed 1 -status")
        text = interp.stderr.getvalue()
    finally:
        interp.stderr = saved
    assert loud == quiet
    assert "ivp: 131072/300000 samples" in text
    assert text.endswith("ivp: 300000/300000 samples (100%)\n")


def test_contour_loops_only_surface_is_refused():
    from rqs.errors import InputError
    from rqs.metrics import gsap
    from rqs.objects.functions import Sphere
    from rqs.objects.surface import MeshSurface

    loops = MeshSurface(np.eye(3), loops=[[0, 1, 2]], low=-1.0, high=0.0)
    with pytest.raises(InputError, match="the surface has only contour loops"):
        gsap(Sphere(radius=1.0), loops)


def test_gsap_and_vp_status_report_both_quantities(interp):
    import io

    surf = registry_object(interp, "surf0")
    saved = interp.stderr
    interp.stderr = io.StringIO()
    try:
        interp.eval("gsap sph0 surf0 -relative -status")
        interp.eval("vp sph0 surf0 -status")
        text = interp.stderr.getvalue()
    finally:
        interp.stderr = saved
    area_line, volume_line = text.splitlines()
    assert float(area_line.split()[4].rstrip(",")) == pytest.approx(surf.area(), rel=1e-8)
    assert float(area_line.split()[-1]) == pytest.approx(4 * math.pi, rel=1e-8)
    assert float(volume_line.split()[-1]) == pytest.approx(4 / 3 * math.pi, rel=1e-8)


def test_metrics_use_the_source_volume_as_it_was_when_the_surface_was_made():
    # QA B10: clearing or deleting the source volume later must not change a
    # byte surface's band in function units (design note 6).
    from rqs.shell import make_interp

    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 0.6; volume byte 8 8 8 -function sph0")
    interp.eval("set b [march vol0 -low 0 -high 40]")
    before = interp.eval("pdp sph0 $b -nsamples 50 -seed 3")
    interp.eval("vol0 clear")
    assert interp.eval("pdp sph0 $b -nsamples 50 -seed 3") == before
    interp.eval("objDelete vol0")
    assert interp.eval("pdp sph0 $b -nsamples 50 -seed 3") == before


def test_ivp_of_a_surface_without_a_band_asks_for_one(tmp_path):
    # QA I20: C.4's -low/-high default to the reconstruction's band; a mesh read
    # from OBJ has none, so ivp must be told it rather than assume tau = 0.
    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError

    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so InstallRQS")
    interp.eval("fsphere; volume float 10 10 10 -function sph0")
    interp.eval(f"set s [march vol0 -low -1 -high 0]; meshwrite $s {tmp_path / 'm.obj'}")
    interp.eval(f"set r [meshread {tmp_path / 'm.obj'}]")
    for command in ("ivp sph0 $r -nsamples 100 -seed 1", "ivpImage sph0 $r"):
        with pytest.raises(TclError, match="has no threshold band: give -low and -high"):
            interp.eval(command)
    given = interp.eval("ivp sph0 $r -nsamples 100 -seed 1 -low -1 -high 0")
    assert given == interp.eval("ivp sph0 $s -nsamples 100 -seed 1")
