"""Robustness of every RQS command against bad input (team rule, design note 14).

"Every bad input gets a clear Tcl error and leaves the shell and existing
objects intact: wrong argument counts, unknown options, malformed numbers,
missing or truncated files, absurd sizes."  Each case below checks that

* the failure is a TclError (never another Python exception),
* its message is non-empty, names the problem, is not an "internal error"
  (a Python exception the interpreter wrapped) and shows no Python repr,
* the interpreter still evaluates scripts afterwards, and
* the objects made before are unchanged (their queries give what they gave).

Volumes are tiny (10^3) so the file runs in seconds.
"""

import re
import struct

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rqs.shell import make_interp
from rqs.tcl.errors import TclError

MODULES = ("march", "track", "rawcon", "tricon", "splcon")

# Queries whose answers must not change when a bad command fails.
SNAPSHOT = (
    "sph0 configure",
    "cyl0 configure",
    "hyp0 configure",
    "vol0 range",
    "vol0 world",
    "vol0 width",
    "vol0 bad",
    "vol1 range",
    "vol1 depth",
    "mstats surf0",
    "sthreshold surf0",
    "sthreshold surf1",
    "spline surf1 npatches",
    "mstats surf2",
    "info commands sph0",
    "info commands vol0",
    "info commands vol1",
    "module_info",
)


def build():
    interp = make_interp("rqs", [])
    for name in MODULES:
        interp.eval(f"load_module {name}")
    interp.eval("load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 0.8 -world {-1 -1 -1} {1 1 1}")  # sph0
    interp.eval("fcylinder -radius 0.5")  # cyl0
    interp.eval("hyperboloid -radius 0.5 -height 1")  # hyp0
    interp.eval("volume float 10 10 10 -function sph0")  # vol0
    interp.eval("volume byte 10 10 10 -function sph0")  # vol1
    interp.eval("march vol0 -low -10 -high 0")  # surf0, a closed mesh
    interp.eval("splcon vol0 -low -10 -high 0")  # surf1, a spline
    interp.eval("rawcon vol0 -low -10 -high 0")  # surf2, contour loops only
    return interp


@pytest.fixture(scope="module")
def interp():
    return build()


def snapshot(interp):
    return {q: interp.eval(q) for q in SNAPSHOT}


@pytest.fixture(scope="module")
def before(interp):
    return snapshot(interp)


def assert_clean_error(interp, before, script, fragment=None, python_names=False):
    """script fails with a clear Tcl error and changes nothing.

    python_names: the message may name a Python exception (a user's plugin
    that raised one while loading).
    """
    with pytest.raises(TclError) as info:
        interp.eval(script)
    message = str(info.value)
    assert message.strip(), f"{script!r}: empty error message"
    assert "internal error" not in message, f"{script!r}: {message}"
    assert "Traceback" not in message, f"{script!r}: {message}"
    if not python_names:
        assert "Error:" not in message and "object at 0x" not in message, f"{script!r}: {message}"
    if fragment is not None:
        assert fragment.lower() in message.lower(), f"{script!r}: {message!r} lacks {fragment!r}"
    assert interp.eval("expr {6 * 7}") == "42"
    assert snapshot(interp) == before, f"{script!r} changed an existing object"
    return message


# ---------------------------------------------------------------------------
# bad files, made small in a temporary directory
# ---------------------------------------------------------------------------

def vdf_header(width, height, depth, magic=0xFEEDBEEF):
    # App. A.3: int magic, 80 chars, 3 ints, 6 floats, 2 ints = 128 bytes.
    return struct.pack(">I80s3i6f2i", magic, b"qa", width, height, depth, 0, 0, 0, 1, 1, 1, 0, 0)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad")
    (d / "trunc.vdf").write_bytes(vdf_header(4, 4, 4) + bytes(10))
    (d / "short.vdf").write_bytes(vdf_header(4, 4, 4)[:50])
    (d / "empty.vdf").write_bytes(b"")
    (d / "magic.vdf").write_bytes(vdf_header(4, 4, 4, magic=0x12345678) + bytes(64))
    (d / "neg.vdf").write_bytes(vdf_header(-4, 4, 4))
    (d / "huge.vdf").write_bytes(vdf_header(100000, 100000, 100000))
    (d / "short.raw").write_bytes(bytes(7))
    (d / "long.raw").write_bytes(bytes(100))
    (d / "long.vdf").write_bytes(vdf_header(4, 4, 4) + bytes(74))
    (d / "empty.ply").write_bytes(b"")
    (d / "garbage.ply").write_bytes(bytes(range(256)))
    (d / "trunc.ply").write_bytes(
        b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n")
    (d / "bad.obj").write_text("v 1 2\nf 1 2 9\n")
    (d / "nan.obj").write_text("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n")
    (d / "trunc.ppm").write_bytes(b"P6\n4 1\n255\n\x00\x01")
    (d / "square.ppm").write_bytes(b"P3\n2 2\n255\n0 0 0 1 1 1 2 2 2 3 3 3\n")
    (d / "letters.ppm").write_bytes(b"P3\n2 1\n255\n0 0 x 1 1 1\n")
    (d / "maxval0.ppm").write_bytes(b"P3\n2 1\n0\n0 0 0 1 1 1\n")
    (d / "notppm.ppm").write_text("hello\n")
    (d / "trunc.stl").write_text("solid qa\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")
    (d / "short_vertex.stl").write_text(
        "solid qa\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nvertex 1 0 0\n"
        "vertex 0 1 0\nendloop\nendfacet\nendsolid qa\n")
    return d


FILE_CASES = [
    ("volume byte 4 4 4 -vdf {d}/nonexistent.vdf", "no such file"),
    ("volume byte 4 4 4 -vdf {d}", "directory"),
    ("volume byte 4 4 4 -vdf {d}/trunc.vdf", "short"),
    ("volume byte 4 4 4 -vdf {d}/short.vdf", "header"),
    ("volume byte 4 4 4 -vdf {d}/empty.vdf", "header"),
    ("volume byte 4 4 4 -vdf {d}/magic.vdf", "magic"),
    ("volume byte 4 4 4 -vdf {d}/neg.vdf", "dimensions"),
    ("volume byte 4 4 4 -vdf {d}/huge.vdf", "short"),
    ("volume byte 4 4 4 -raw {d}/nonexistent.raw", "no such file"),
    ("volume byte 4 4 4 -raw {d}/short.raw", "short"),
    ("volume float 2 2 2 -raw {d}/short.raw", "short"),
    ("volume byte 4 4 4 -raw {d}/long.raw", "too long: 4x4x4 uint8 samples need 64 bytes, found 100"),
    ("volume float 2 2 2 -raw {d}/long.raw", "2x2x2 float32 samples need 32 bytes, found 100"),
    ("volume byte 4 4 4 -vdf {d}/long.vdf", "too long"),
    ("vol0 read -vdf {d}/trunc.vdf", "short"),
    ("vol1 read -raw {d}/short.raw", "short"),
    ("vol0 read -vdf {d}/nonexistent.vdf", "no such file"),
    ("meshread {d}/nonexistent.ply", "no such file"),
    ("meshread {d}/empty.ply", "ply"),
    ("meshread {d}/garbage.ply", "ply"),
    ("meshread {d}/trunc.ply", "ply"),
    ("meshread {d}/bad.obj", "line 1"),
    ("meshread {d}/bad.obj -format foo", "foo"),
    ("meshread {d}/nan.obj", "not a finite point (vertex 1 of 3)"),
    ("meshread {d}/trunc.stl", "truncated"),
    ("meshread {d}/short_vertex.stl", "malformed vertex"),
    ("meshread {d} -format ply", "directory"),
    ("meshread {d}/file.xyz", "format"),
    ("meshwrite surf0 {d}/no/such/dir/x.ply", "no such file"),
    ("meshwrite surf0 {d}/x.xyz", "format"),
    ("meshwrite vol0 {d}/x.ply", "not a surface"),
    ("meshwrite surf1 {d}/x.ply", "not a mesh"),
    ("colormap {d}/nonexistent.ppm", "no such file"),
    ("colormap {d}", "directory"),
    ("colormap {d}/trunc.ppm", "pixel data"),
    ("colormap {d}/square.ppm", "2×2"),
    ("colormap {d}/letters.ppm", "integers"),
    ("colormap {d}/maxval0.ppm", "maxval"),
    ("colormap {d}/notppm.ppm", "not a PPM"),
    ("vol1 write -vdf {d}/no/such/dir/x.vdf", "no such file"),
    ("vol0 write -vdf {d}/x.vdf", "float"),
    ("source {d}/nonexistent.rqs", "no such file"),
    ("load_module {d}/nonexistent.py", "nonexistent"),
    ("load_module {d}/trunc.vdf", "not a Python file"),
]


@pytest.mark.parametrize("template,fragment", FILE_CASES)
def test_bad_files(interp, before, files, template, fragment):
    assert_clean_error(interp, before, template.format(d=files), fragment)


def test_file_errors_use_tcl_wording(interp, before, files):
    # Tcl_PosixError's lower-case texts, as tclsh's `source` gives them.
    missing, folder = files / "missing.vdf", files
    cases = {
        f"volume byte 4 4 4 -vdf {missing}": f'couldn\'t read VDF file "{missing}": no such file or directory',
        f"volume byte 4 4 4 -raw {folder}": f'couldn\'t read raw file "{folder}": illegal operation on a directory',
        f"meshread {missing}.ply": f'couldn\'t read mesh file "{missing}.ply": no such file or directory',
        f"meshread {folder} -format ply": f'couldn\'t read mesh file "{folder}": illegal operation on a directory',
        f"colormap {missing}.ppm": f'couldn\'t read colormap "{missing}.ppm": no such file or directory',
        f"source {missing}": f'couldn\'t read file "{missing}": no such file or directory',
    }
    for script, message in cases.items():
        assert assert_clean_error(interp, before, script) == message

def test_a_vdf_description_with_a_bogus_scale_is_a_plain_vdf(interp, before, tmp_path):
    # rqs writes "rqs scale=V0,V255" into the 80-character string (two finite values, V0 > V255
    # for downward bytes); anything else there is someone's text, not a quantization scale.
    for text in (b"rqs scale=nan,nan", b"rqs scale=abc,def", b"rqs scale=1,inf", b"rqs scale=1e400,2"):
        path = tmp_path / "bogus.vdf"
        header = struct.pack(">I80s3i6f2i", 0xFEEDBEEF, text, 2, 2, 2, 0, 0, 0, 1, 1, 1, 0, 0)
        path.write_bytes(header + bytes(range(8)))
        vol = interp.eval(f"volume byte 1 1 1 -vdf {path}")
        assert interp.eval(f"{vol} scale") == "", text
        assert interp.eval(f"{vol} range") == "0.0 7.0"

# ---------------------------------------------------------------------------
# bad arguments, command by command
# ---------------------------------------------------------------------------

ARG_CASES = [
    # functions (C.2.1)
    ("fsphere -radius", 'value for "-radius" missing'),
    ("fsphere -radius abc", 'expected floating-point number but got "abc"'),
    ("fsphere -radius 1.2.3", 'but got "1.2.3"'),
    ('fsphere -radius ""', 'but got ""'),
    ("fsphere -radius nan", "radius"),
    ("fsphere -radius -1", "radius"),
    ("fsphere -radius 1e400", "radius"),
    ("fsphere -foo 1", 'bad option "-foo"'),
    ("fsphere extra", 'bad option "extra"'),
    ("fsphere -point {1 2}", "point"),
    ("fsphere -point {a b c}", '"a" is not a number'),
    ("fsphere -point {1 2 3 4 5}", "point"),
    ("fsphere -point {1 2 3 0}", "w must not be 0"),
    ("fsphere -world {0 0 0}", 'value for "-world" missing'),
    ("fsphere -world {0 0 0} {0 0 0}", "min < max"),
    ("fsphere -world {1 1 1} {-1 -1 -1}", "min < max"),
    ("fcylinder -height 2", 'bad option "-height"'),
    ("fcylinder -world {1 1 1} {0 0 0}", "min < max"),
    ("hyperboloid -height 0", "height"),
    ("hyperboloid -height abc", "floating-point"),
    ("hyperboloid -radius -1", "not radius -1.0"),
    ("hyperboloid -radius 0", "not radius 0.0"),
    ("hyperboloid -height -1", "not height -1.0"),
    ("fmarschnerlobb -alpha -1", "alpha must be a finite number > -1, not -1.0"),
    ("fmarschnerlobb -fm inf", "fm must be a finite number, not Inf"),
    ("ftorus -bogus", 'bad option "-bogus"'),
    ("ftorus -tube -1", "tube"),
    ("fmarschnerlobb -alpha abc", "floating-point"),
    ("fmarschnerlobb -bogus 1", 'bad option "-bogus"'),
    # function widgets
    ("sph0", "wrong # args"),
    ("sph0 foo", 'bad option "foo"'),
    ("sph0 radius 1", "wrong # args"),
    ("sph0 value", "wrong # args"),
    ("sph0 value {1 2}", "point"),
    ("sph0 value {a b c}", '"a" is not a number'),
    ("sph0 distance {}", "point"),
    ("sph0 configure -radius abc", "floating-point"),
    ("sph0 configure -radius -1", "radius"),
    ("sph0 configure -bogus 1", 'bad option "-bogus"'),
    ("sph0 configure -world {1 1 1} {-1 -1 -1}", "min < max"),
    ("sph0 configure -radius 2 -world {1 1 1}", "missing"),
    ("cyl0 configure -height 1", 'bad option "-height"'),
    ("hyp0 configure -height -1", "height"),
    ("hyp0 height 1", "wrong # args"),
    # volumes (C.2.2)
    ("volume", "wrong # args"),
    ("volume byte 4 4", "wrong # args"),
    ("volume short 4 4 4", 'bad volume type "short"'),
    ("volume byte 0 4 4", "positive"),
    ("volume byte 4 -5 4", "positive"),
    ("volume byte abc 4 4", 'expected integer but got "abc"'),
    ("volume byte 4.5 4 4", 'expected integer but got "4.5"'),
    ("volume byte 100000 100000 100000", "memory"),
    ("volume float 100000 100000 100000", "memory"),
    ("volume byte 99999999999999999999 1 1", "memory"),
    ("volume byte 4 4 4 -function", 'value for "-function" missing'),
    ("volume byte 4 4 4 -function nosuch", '"nosuch"'),
    ("volume byte 4 4 4 -function surf0", '"surf0"'),
    ("volume byte 4 4 4 -bad", "missing"),
    ("volume byte 4 4 4 -bad abc", "floating-point"),
    ("volume byte 4 4 4 -world {0 0} {1 1}", "point"),
    ("volume byte 4 4 4 -world {1 1 1} {0 0 0}", "min < max"),
    ("volume byte 4 4 4 -world {0 0 0} {1 1 nan}", "min < max"),
    ("volume byte 4 4 4 -function sph0 -raw x.raw", "only one of"),
    ("volume byte 4 4 4 -bogus", 'bad option "-bogus"'),
    ("vol0", "wrong # args"),
    ("vol0 foo", 'bad option "foo"'),
    ("vol0 width 1", "wrong # args"),
    ("vol0 value", "wrong # args"),
    ("vol0 value {a b c}", '"a" is not a number'),
    ("vol0 value {0 0 0 0}", "w must not be 0"),
    ("vol0 bad abc", "floating-point"),
    ("vol0 world {0 0 0}", "wrong # args"),
    ("vol0 world {1 1 1} {0 0 0}", "min < max"),
    ("vol0 create 0 0 0", "positive"),
    ("vol0 create a b c", "expected integer"),
    ("vol0 create 100000 100000 100000", "memory"),
    ("vol0 create 4 4", "wrong # args"),
    ("vol0 read", "wrong # args"),
    ("vol0 read -foo x", 'bad option "-foo"'),
    ("vol0 write", "wrong # args"),
    ("vol0 write -raw x.raw -byteorder middle", "middle"),
    # surfaces (C.2.3)
    ("stype", "wrong # args"),
    ("stype a b", "wrong # args"),
    ("slow", "wrong # args"),
    ("slow surf0 abc", "floating-point"),
    ("slow surf0 1 2", "wrong # args"),
    ("slow vol0", "not a surface"),
    ("shigh surf0 1.2.3", "floating-point"),
    ("slow surf0 nan", "nan"),
    ("shigh surf0 NaN", "nan"),
    ("sthreshold", "wrong # args"),
    ("sthreshold vol0", "not a surface"),
    ("mstats", "wrong # args"),
    ("mstats vol0", "not a surface"),
    ("mstats sph0", "not a surface"),
    ("mstats surf1", "not a mesh"),
    ("mstats nosuch", '"nosuch"'),
    ("spline", "wrong # args"),
    ("spline surf0 npatches", "not a spline"),
    ("spline surf1 foo", 'bad command "foo"'),
    ("splmesh surf1 -1", "does not exist"),
    ("splmesh surf1 100000", "does not exist"),
    ("splmesh surf1 abc", "expected integer"),
    ("splmesh surf1 0 -ucurves 0", "-ucurves"),
    ("splmesh surf1 0 -vcurves -3", "-vcurves"),
    ("splmesh surf1 0 -ucurves 100000000", "-ucurves"),
    ("splmesh surf1 0 -ucurves", "missing"),
    ("splmesh surf1 0 -bogus 3", 'bad option "-bogus"'),
    ("splcontrol surf1 99999", "does not exist"),
    ("splcontrol surf1 0 extra", "wrong # args"),
    ("splcontrol surf0 0", "not a spline"),
    # generic object commands
    ("objDelete", "wrong # args"),
    ("objDelete nosuch", '"nosuch" does not exist'),
    ("objDelete vol0 nosuch", '"nosuch" does not exist'),  # vol0 must survive
    ("objName", "wrong # args"),
    ("objName nosuch", '"nosuch" does not exist'),
    ("objIsVolume", "wrong # args"),
    ("objIsFunction a b", "wrong # args"),
    # reconstruction (C.3)
    ("march", "wrong # args"),
    ("march vol0 -low", 'value for "-low" missing'),
    ("march vol0 -low abc", "floating-point"),
    ("march vol0 -high 1.2.3", "floating-point"),
    ("march vol0 -low nan", "nan"),
    ("march vol0 -bogus", 'bad option "-bogus"'),
    ("march sph0", "not a volume"),
    ("march surf0", "not a volume"),
    ("march nosuch", '"nosuch"'),
    ("track", "wrong # args"),
    ("track vol0 -normals 1", 'bad option "1"'),
    ("track vol0 -seed abc", "abc"),
    ("track vol0 -seed {1 2}", "1 2"),
    ("track vol0 -seed {100 100 100}", "outside the grid"),
    ("track vol0 -high nan", "nan"),
    ("rawcon", "wrong # args"),
    ("rawcon vol0 -low 10 -high 0", "empty"),
    ("rawcon vol0 -npts 1.5", "expected integer"),
    ("rawcon vol0 -npts 100000000", "too large"),
    ("tricon vol0 -npts -1", "-npts"),
    ("tricon vol0 -npts abc", "expected integer"),
    ("tricon vol0 -low 10 -high 0", "empty"),
    ("tricon vol0 -high nan", "nan"),
    ("tricon sph0", "not a volume"),
    ("splcon vol0 -npts 2", "too small"),
    ("splcon vol0 -npts 100001", "too large"),
    ("splcon vol0 -low 10 -high 0", "empty"),
    # metrics (C.4)
    ("gsap", "wrong # args"),
    ("gsap sph0", "wrong # args"),
    ("gsap sph0 vol0", "not a surface"),
    ("gsap surf0 sph0", '"surf0"'),
    ("gsap nosuch surf0", '"nosuch"'),
    ("gsap sph0 surf0 -bogus", 'bad option "-bogus"'),
    ("gsap sph0 surf2", "contour loops"),
    ("vp sph0 vol0", "not a surface"),
    ("vp sph0 surf0 -bogus", 'bad option "-bogus"'),
    ("pdp sph0 surf0 -nsamples 0", "-nsamples"),
    ("pdp sph0 surf0 -nsamples -5", "-nsamples"),
    ("pdp sph0 surf0 -nsamples 1", "-nsamples"),
    ("pdp sph0 surf0 -nsamples abc", "expected integer"),
    ("pdp sph0 surf0 -nsamples 1e12", "expected integer"),
    ("pdp sph0 surf0 -nsamples", "missing"),
    ("pdp sph0 surf0 -seed abc", "expected integer"),
    ("pdp sph0 surf0 -seed -1", "-seed"),
    ("pdp sph0 surf2 -nsamples 10", "contour loops"),
    ("ivp sph0 surf0 -low abc", "floating-point"),
    ("ivp sph0 surf0 -nsamples 10 -low 5 -high -5", "empty"),
    ("ivp sph0 surf0 -normalize foo", 'bad value "foo"'),
    ("ivp sph0 surf0 -nsamples 10 -seed 1 -high nan", "nan"),
    ("ivpImage sph0 surf0 -low nan", "nan"),
    ("ivp sph0 vol1", "not a surface"),
    ("pdpImage sph0 surf0 extra", "wrong # args"),
    ("pdpImage sph0 surf1", "parametric"),
    ("ivpImage sph0 surf0 -low abc", "floating-point"),
    ("ivpImage vol0", "wrong # args"),
    # modules
    ("load_module", "wrong # args"),
    ("load_module nosuch", 'couldn\'t load module "nosuch"'),
    ("unload_module", "wrong # args"),
    ("unload_module module99", 'unknown module "module99"'),
    ("unload_module nosuch", 'unknown module "nosuch"'),
]


@pytest.mark.parametrize("script,fragment", ARG_CASES)
def test_bad_arguments(interp, before, script, fragment):
    assert_clean_error(interp, before, script, fragment)


def test_an_error_names_the_valid_options(interp, before):
    # Unknown options list the valid ones, Tcl style.
    message = assert_clean_error(interp, before, "march vol0 -lo 1 -bogus")
    assert message == 'bad option "-bogus": must be -close, -high, -low, or -status'
    message = assert_clean_error(interp, before, "fsphere -colour red")
    assert message == 'bad option "-colour": must be -point, -radius, or -world'


# ---------------------------------------------------------------------------
# deleted objects and destroyed volumes
# ---------------------------------------------------------------------------

def test_deleted_handles_are_gone_everywhere(interp, before):
    interp.eval("fsphere -radius 0.5")
    sph = interp.eval("lindex [lsort [info commands sph*]] end")
    vol = interp.eval(f"volume float 8 8 8 -function {sph}")
    surf = interp.eval(f"march {vol} -low -10 -high 0")
    interp.eval(f"objDelete {sph} {vol} {surf}")
    assert interp.eval(f"info commands {sph}") == ""
    assert_clean_error(interp, before, f"{sph} radius", f'invalid command name "{sph}"')
    assert_clean_error(interp, before, f"{vol} range", f'invalid command name "{vol}"')
    assert_clean_error(interp, before, f"march {vol}", f'"{vol}"')
    assert_clean_error(interp, before, f"volume byte 4 4 4 -function {sph}", f'"{sph}"')
    assert_clean_error(interp, before, f"gsap {sph} surf0", f'"{sph}"')
    assert_clean_error(interp, before, f"gsap sph0 {surf}", f'"{surf}"')
    assert_clean_error(interp, before, f"mstats {surf}", f'"{surf}"')
    assert_clean_error(interp, before, f"objDelete {surf}", "does not exist")
    assert interp.eval(f"objIsSurface {surf}") == "0"
    # Handles are never reused (design note 4).
    assert interp.eval("fsphere") != sph


def test_a_destroyed_volume_refuses_work_until_recreated(interp, before):
    vol = interp.eval("volume float 6 6 6 -function sph0")
    interp.eval(f"{vol} destroy")
    for script in (f"{vol} range", f"{vol} min", f"{vol} value {{0 0 0}}", f"{vol} clear",
                   f"march {vol}", f"track {vol}", f"rawcon {vol}", f"tricon {vol}",
                   f"splcon {vol}", f"volume byte 4 4 4 -function {vol}"):
        assert_clean_error(interp, before, script, "destroyed")
    # Its shape is still known, and create brings it back (all "bad", here 0).
    assert interp.eval(f"{vol} width") == "6"
    interp.eval(f"{vol} create 3 3 3")
    assert interp.eval(f"{vol} range") == "0.0 0.0"


def test_empty_surfaces_are_refused_by_the_metrics(interp, before):
    # Every grid point is outside the band: march gives an empty mesh (design),
    # and each metric says why it cannot measure it.
    empty = interp.eval("march vol0 -low 100 -high 200")
    assert interp.eval(f"mstats {empty}") == \
        "{vertices 0} {polygons 0} {extents {0.0 0.0 0.0} {0.0 0.0 0.0}}"
    for metric in ("gsap", "vp", "pdp", "ivp", "pdpImage", "ivpImage"):
        assert_clean_error(interp, before, f"{metric} sph0 {empty}", "empty")


def test_relative_error_against_a_zero_area_reference(interp, before):
    point = interp.eval("fsphere -radius 0")
    for flag in ("-relative", "-abs"):
        assert_clean_error(interp, before, f"gsap {point} surf0 {flag}", "area is 0")


def test_modules_that_fail_to_load_leave_nothing_behind(interp, before, tmp_path):
    (tmp_path / "boom.py").write_text('raise RuntimeError("boom")\n')
    (tmp_path / "half.py").write_text(
        "def install(interp):\n"
        "    interp.register('qa_half_cmd', lambda i, a: 'x')\n"
        "    raise ValueError('half way')\n")
    (tmp_path / "noinit.py").write_text("x = 1\n")
    assert_clean_error(interp, before, f"load_module {tmp_path}/boom.py", "boom", True)
    assert_clean_error(interp, before, f"load_module {tmp_path}/half.py", "half way", True)
    assert interp.eval("info commands qa_half_cmd") == ""
    assert_clean_error(interp, before, f"load_module {tmp_path}/noinit.py", '"install"')
    assert_clean_error(interp, before, f"load_module {tmp_path}/noinit.py Foo", '"Foo"')


def test_internal_failures_keep_the_python_traceback_in_errorinfo(interp, before, tmp_path):
    # Design note 14: an unexpected failure is still a Tcl error, traceback in ::errorInfo.
    (tmp_path / "crash.py").write_text(
        "def install(interp):\n    interp.register('qa_crash', lambda i, a: 1 // 0)\n")
    handle = interp.eval(f"load_module {tmp_path}/crash.py")
    with pytest.raises(TclError) as info:
        interp.eval("qa_crash")
    assert "ZeroDivisionError" in str(info.value)
    assert "Traceback" in interp.eval("set ::errorInfo")
    interp.eval(f"unload_module {handle}")
    assert interp.eval("info commands qa_crash") == ""
    assert snapshot(interp) == before


# ---------------------------------------------------------------------------
# sweeps: every command, every widget subcommand
# ---------------------------------------------------------------------------

def rqs_commands(interp):
    """The commands RQS adds to plain Tcl (base commands and loaded modules)."""
    from rqs.tcl import Interp

    plain = set(Interp().command_names())
    handle = re.compile(r"(sph|cyl|hyp|tor|ml|vol|surf)[0-9]+$")
    return sorted(c for c in set(interp.eval("info commands").split()) - plain
                  if not handle.match(c))


def test_every_rqs_command_refuses_a_pile_of_junk_arguments(interp, before):
    commands = rqs_commands(interp)
    assert {"march", "gsap", "volume", "mstats", "objDelete", "glRaster"} <= set(commands)
    junk = " ".join(["x"] * 12)
    for name in commands:
        assert_clean_error(interp, before, f"{name} {junk}")


# destroy is Tk's: "destroy" with no window names does nothing.
ZERO_ARG_OK = {"destroy", "fsphere", "fcylinder", "hyperboloid", "ftorus", "fmarschnerlobb", "module_info",
               "help"}


def test_rqs_commands_with_required_arguments_refuse_none(interp, before):
    for name in rqs_commands(interp):
        if name in ZERO_ARG_OK or name.startswith("gl"):
            continue
        assert_clean_error(interp, before, name, "wrong # args")


def subcommands(interp, handle):
    with pytest.raises(TclError) as info:
        interp.eval(f"{handle} qa-no-such-subcommand")
    message = str(info.value)
    assert message.startswith('bad option "qa-no-such-subcommand": must be ')
    names = message.split("must be ", 1)[1].replace(", or ", ", ").replace(" or ", ", ")
    return [n.strip() for n in names.split(",")]


def test_widget_subcommand_lists_match_the_spec(interp):
    # C.2.1 and C.2.2 name these; rqs may add more (read, write, scale).
    spec_function = {"name", "radius", "point", "world", "min", "max", "range", "area",
                     "value", "distance", "configure"}
    assert spec_function <= set(subcommands(interp, "sph0"))
    assert spec_function <= set(subcommands(interp, "cyl0"))
    assert spec_function | {"height"} <= set(subcommands(interp, "hyp0"))
    assert {"name", "width", "height", "depth", "voxelWidth", "voxelHeight", "voxelDepth",
            "bad", "world", "clear", "value", "min", "max", "range", "create",
            "destroy"} <= set(subcommands(interp, "vol0"))


# (Not "1e99999": Tcl reads it as Inf, a valid "bad" value.)
BAD_WIDGET_ARGS = [["abc"], ["1.2.3"], [""], ["{1 2}"], ["abc", "abc"], ["-bogus"], ["x"] * 7]


@pytest.mark.parametrize("handle", ["sph0", "cyl0", "hyp0", "vol0", "vol1", "surf0", "surf1", "surf2"])
def test_widget_subcommands_with_malformed_arguments(interp, before, handle):
    for sub in subcommands(interp, handle):
        for args in BAD_WIDGET_ARGS:
            script = " ".join([handle, sub] + ["{" + a + "}" for a in args])
            assert_clean_error(interp, before, script)


# ---------------------------------------------------------------------------
# random argument lists (hypothesis)
# ---------------------------------------------------------------------------

TOKENS = ["-low", "-high", "-npts", "-status", "-normals", "-seed", "-nsamples", "-relative",
          "-abs", "-radius", "-point", "-world", "-bad", "-function", "-vdf", "-raw",
          "-normalize", "-ucurves", "abc", "1.2.3", "", "nan", "-1", "0", "3", "7", "250",
          "{1 2}", "{0 0 0}", "{1 1 1}", "{a b c}", "{", "vol0", "vol1", "sph0", "surf0",
          "surf1", "surf2", "nosuch", "1e400", "tau", "0x10"]
COMMANDS = ["march", "track", "rawcon", "tricon", "splcon", "gsap", "vp", "pdp", "ivp",
            "fsphere", "fcylinder", "hyperboloid", "volume byte", "volume float", "mstats",
            "stype", "sthreshold", "objName", "objIsSurface", "splmesh", "splcontrol",
            "spline", "colormap", "meshread"]


def quote(token):
    return "{" + token + "}" if token not in ("{",) else "\\{"


@settings(max_examples=150, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(command=st.sampled_from(COMMANDS),
       args=st.lists(st.sampled_from(TOKENS), max_size=6))
def test_random_arguments_give_a_result_or_a_clean_error(interp, before, command, args):
    # Sampling counts from the pool stay small, so any successful call is quick.
    script = " ".join([command] + [quote(a) for a in args])
    try:
        interp.eval(script)
    except TclError as exc:
        message = str(exc)
        assert message.strip() and "internal error" not in message, f"{script!r}: {message}"
    assert interp.eval("expr {6 * 7}") == "42"
    assert snapshot(interp) == before, f"{script!r} changed an existing object"




def test_a_flat_world_cannot_grow_nodes_along_its_flat_axis(interp, before):
    # A one-node axis may have min = max; more nodes there would divide by 0.
    flat = interp.eval("volume float 4 4 1 -world {0 0 0} {1 1 0}")
    assert_clean_error(interp, before, f"{flat} create 4 4 4", "no extent along z")
    assert interp.eval(f"{flat} depth") == "1"  # unchanged
    assert_clean_error(interp, before, f"volume float 4 4 4 -function {flat}", "-world")
    grown = interp.eval(f"volume float 4 4 4 -function {flat} -world {{0 0 0}} {{1 1 1}}")
    assert interp.eval(f"{grown} voxelDepth") == "0.3333333333333333"
    interp.eval(f"{flat} world {{0 0 0}} {{1 1 1}}")
    interp.eval(f"{flat} create 4 4 4")
    assert interp.eval(f"{flat} depth") == "4"


def test_an_empty_spline_says_it_has_no_patches(interp, before):
    empty = interp.eval("splcon vol0 -low 100 -high 200")
    assert interp.eval(f"spline {empty} npatches") == "0"
    for script in (f"splmesh {empty} 0", f"splcontrol {empty} 0"):
        message = assert_clean_error(interp, before, script)
        assert message == "patch 0 does not exist: the spline has no patches"


def test_ivp_measures_a_surface_whose_band_is_open_below(interp, before):
    # Design note 12: tau is the band end nearer to F(p), for {-Inf 0} always 0,
    # so the result equals that of any band whose low end is far enough away.
    surf = interp.eval("march vol0 -low -inf -high 0")
    open_band = interp.eval(f"ivp sph0 {surf} -nsamples 200 -seed 5")
    wide_band = interp.eval(f"ivp sph0 {surf} -nsamples 200 -seed 5 -low -1e300")
    assert open_band.split()[-2:] == wide_band.split()[-2:]
    # The band is printed as sthreshold prints it.
    assert interp.eval(f"lindex [ivp sph0 {surf} -nsamples 10 -seed 1] 2") == \
        interp.eval(f"sthreshold {surf}")


# A reference volume whose every sample is NaN (docs/qa.md B9, fixed upstream).
@pytest.fixture(scope="module")
def all_nan_volume(interp):
    vol = interp.eval("volume float 6 6 6 -function sph0")
    interp.eval(f"{vol} bad nan; {vol} clear")
    assert interp.eval(f"{vol} range") == "NaN NaN"
    return vol


@pytest.mark.parametrize("metric", ["gsap", "vp", "pdp", "pdpImage", "ivp", "ivpImage"])
def test_a_reference_volume_with_no_finite_value_is_refused_clearly(
        interp, before, all_nan_volume, metric):
    message = assert_clean_error(interp, before, f"{metric} {all_nan_volume} surf0")
    assert message == f'reference volume "{all_nan_volume}" has no finite sample'


def test_a_surface_is_measured_the_same_after_its_volume_changes(interp, before):
    # docs/qa.md B10 (fixed upstream): a surface carries what the metrics need from
    # its source volume, so clearing, destroying or deleting the volume later does
    # not change its measures (byte levels keep their function units).
    import warnings

    vol = interp.eval("volume byte 8 8 8 -function sph0")
    surf = interp.eval(f"march {vol} -low 0 -high 40")
    first = interp.eval(f"pdp sph0 {surf} -nsamples 50 -seed 3")
    first_ivp = interp.eval(f"ivp sph0 {surf} -nsamples 50 -seed 3")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for change in (f"{vol} bad 7", f"{vol} clear", f"{vol} destroy", f"objDelete {vol}"):
            interp.eval(change)
            assert interp.eval(f"pdp sph0 {surf} -nsamples 50 -seed 3") == first, change
            assert interp.eval(f"ivp sph0 {surf} -nsamples 50 -seed 3") == first_ivp, change
