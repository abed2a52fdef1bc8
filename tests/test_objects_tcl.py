"""The C.1–C.2 commands through the Tcl interpreter: results, formats, errors, atomicity."""

import math
import struct
import subprocess
import sys

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.objects.surface import MeshSurface, SplineSurface
from rqs.tcl.errors import TclError


@pytest.fixture
def interp():
    try:
        from rqs.tcl.interp import Interp

        it = Interp()
    except ImportError as err:  # the interpreter is built in parallel with the objects
        pytest.skip(f"Tcl interpreter not available: {err}")
    from rqs.modules import base_commands

    base_commands.install(it)
    return it


def error_of(interp, script):
    with pytest.raises(TclError) as err:
        interp.eval(script)
    return err.value.message


def test_install_does_not_import_numpy():
    code = ("import sys, rqs.modules.base_commands\n"
            "class I:\n"
            "    def __init__(self): self.names = []\n"
            "    def register(self, name, func): self.names.append(name)\n"
            "i = I(); rqs.modules.base_commands.install(i)\n"
            "print(len(i.names), 'numpy' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    count, numpy_loaded = out.stdout.split()
    assert int(count) >= 20 and numpy_loaded == "False"


def test_sphere_widget(interp):
    assert interp.eval("fsphere -radius 1.0 -point { 0.0 0.0 0.0 } "
                       "-world { -1.5 -1.5 -1.5 } { 1.5 1.5 1.5 }") == "sph0"
    assert interp.eval("sph0 name") == "sphere"
    assert interp.eval("sph0 radius") == "1.0"
    assert interp.eval("sph0 point") == "0.0 0.0 0.0"
    assert interp.eval("sph0 world") == "{-1.5 -1.5 -1.5} {1.5 1.5 1.5}"
    assert interp.eval("sph0 min") == "-1.0"
    assert interp.eval("sph0 max") == "5.75"          # the corner: 3 · 1.5² − 1
    assert interp.eval("sph0 range") == "-1.0 5.75"
    assert interp.eval("sph0 area") == repr(4 * math.pi)
    assert interp.eval("sph0 value {1 1 1}") == "2.0"
    assert interp.eval("sph0 distance {0 3 4}") == "4.0"
    assert interp.eval("sph0 distance {0 3 4} 3") == "3.0"  # the τ = 3 sphere has radius 2
    assert interp.eval("sph0 configure") == \
        "{-radius 1.0} {-point {0.0 0.0 0.0}} {-world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}}"
    interp.eval("sph0 configure -radius 0.5")
    assert interp.eval("sph0 radius") == "0.5"
    assert interp.eval("sph0 configure -radius") == "-radius 0.5"
    assert interp.eval("sph0 configure -rad") == "-radius 0.5"
    assert interp.eval("sph0 configure -world") == "-world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}"
    assert error_of(interp, "sph0 configure -x") == \
        'bad option "-x": must be -point, -radius, or -world'
    assert interp.eval("fsphere") == "sph1"


def test_other_functions(interp):
    assert interp.eval("fcylinder -radius 0.5") == "cyl0"
    assert interp.eval("cyl0 area") == repr(2 * math.pi * 0.5 * 2.0)
    assert interp.eval("cyl0 name") == "cylinder"
    assert interp.eval("hyperboloid -radius 1 -height 2") == "hyp0"
    assert interp.eval("hyp0 height") == "2.0"
    assert interp.eval("hyp0 area") == repr(2 * math.pi * math.sqrt(5.0))
    assert interp.eval("hyp0 configure") == ("{-radius 1.0} {-point {0.0 0.0 0.0}} {-height 2.0} "
                                             "{-world {-1.0 -1.0 -1.0} {1.0 1.0 1.0}}")
    assert interp.eval("hyp0 range") == "-0.25 2.0"
    assert interp.eval("ftorus -radius 0.5 -tube 0.2") == "tor0"
    assert interp.eval("tor0 name") == "torus"
    assert interp.eval("tor0 distance {0.5 0 0}") == "0.2"
    assert interp.eval("fmarschnerlobb") == "ml0"
    assert interp.eval("ml0 name") == "marschner-lobb"
    assert interp.eval("ml0 range") == "0.0 1.0"
    assert "no closed-form" in error_of(interp, "ml0 area")


def test_bad_function_options_change_nothing(interp):
    interp.eval("fsphere -radius 2")
    before = interp.eval("sph0 configure")
    assert error_of(interp, "fsphere -radius abc") == 'expected floating-point number but got "abc"'
    assert "3-D point" in error_of(interp, "fsphere -point {1 2}")
    assert error_of(interp, "fsphere -colour red") == \
        'bad option "-colour": must be -point, -radius, or -world'
    assert error_of(interp, "fsphere -world {0 0 0}") == 'value for "-world" missing'
    assert error_of(interp, "hyperboloid -height 0").startswith("hyperboloid radius and height")
    assert "3-D point" in error_of(interp, "sph0 configure -radius 3 -point {1}")
    assert "min < max" in error_of(interp, "sph0 configure -world {0 0 0} {0 1 1}")
    assert interp.eval("sph0 configure") == before
    assert interp.eval("fsphere") == "sph1"        # failed calls used no handle
    assert error_of(interp, "sph0 volume").startswith('bad option "volume": must be area,')
    assert error_of(interp, "sph0") == 'wrong # args: should be "sph0 option ?arg ...?"'
    assert error_of(interp, "sph0 value") == 'wrong # args: should be "sph0 value point"'


def test_object_commands(interp):
    interp.eval("fsphere")
    interp.eval("volume float 2 2 2")
    assert interp.eval("objName sph0") == "sphere"
    assert interp.eval("objName vol0") == "volume"
    assert [interp.eval(f"objIsFunction {n}") for n in ("sph0", "vol0", "nothing")] == ["1", "0", "0"]
    assert [interp.eval(f"objIsVolume {n}") for n in ("sph0", "vol0")] == ["0", "1"]
    assert interp.eval("objIsSurface vol0") == "0"
    assert error_of(interp, "objDelete sph0 nothing") == 'object "nothing" does not exist'
    assert interp.eval("sph0 radius") == "1.0"     # nothing was deleted
    interp.eval("objDelete sph0 vol0")
    assert "sph0" in error_of(interp, "sph0 radius")
    assert error_of(interp, "objName vol0") == 'object "vol0" does not exist'
    assert interp.eval("fsphere") == "sph1"        # handles are never reused


def test_volume_from_function(interp):
    interp.eval("fsphere -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    assert interp.eval("volume byte 64 64 64 -function sph0") == "vol0"
    assert interp.eval("vol0 name") == "volume"
    assert [interp.eval(f"vol0 {s}") for s in ("width", "height", "depth")] == ["64"] * 3
    assert interp.eval("vol0 voxelWidth") == repr(3.0 / 63)
    assert interp.eval("vol0 world") == "{-1.5 -1.5 -1.5} {1.5 1.5 1.5}"
    assert interp.eval("vol0 range") == "0.0 255.0"
    # Bytes run down from sph0's own max (byte 0) to its min (byte 255), design note 6.
    assert interp.eval("vol0 scale") == "5.75 -1.0"
    assert interp.eval("vol0 value {1.5 1.5 1.5}") == "0.0"
    assert interp.eval("vol0 value {2 0 0}") == "0.0"     # outside: bad
    assert interp.eval("vol0 bad -1") == "-1.0"
    assert interp.eval("vol0 value {2 0 0}") == "-1.0"
    assert interp.eval("volume float 5 4 3") == "vol1"
    assert interp.eval("vol1 world") == "{0.0 0.0 0.0} {4.0 3.0 2.0}"
    assert interp.eval("vol1 scale") == ""
    interp.eval("vol1 world {0 0 0} {1 1 1}")
    assert interp.eval("vol1 voxelHeight") == repr(1 / 3)
    interp.eval("vol1 create 3 3 3")
    assert interp.eval("vol1 width") == "3"
    interp.eval("vol1 bad 2.5")
    interp.eval("vol1 clear")
    assert interp.eval("vol1 range") == "2.5 2.5"
    interp.eval("vol1 destroy")
    assert "destroyed" in error_of(interp, "vol1 min")
    assert interp.eval("volume float 9 9 9 -function vol0 -world {-1 -1 -1} {1 1 1}") == "vol2"
    assert interp.eval("vol2 value {0 0 0}") == interp.eval("vol0 value {0 0 0}")


def test_volume_errors_leave_nothing_behind(interp, tmp_path):
    interp.eval("volume byte 2 2 2")
    assert error_of(interp, "volume short 2 2 2") == 'bad volume type "short": must be byte or float'
    assert error_of(interp, "volume byte 0 2 2") == "volume width must be a positive integer, not 0"
    assert error_of(interp, "volume byte 2 x 2") == 'expected integer but got "x"'
    assert "memory" in error_of(interp, "volume float 100000 100000 100000")
    assert error_of(interp, "volume byte 2 2") == \
        'wrong # args: should be "volume type width height depth ?options?"'
    assert "only one of" in error_of(interp, "volume byte 2 2 2 -vdf a -raw b")
    assert error_of(interp, "volume byte 2 2 2 -function nothing") == \
        '"nothing" is not a function or volume object'
    assert 'bad option "-size"' in error_of(interp, "volume byte 2 2 2 -size 3")
    short = tmp_path / "s.vdf"
    short.write_bytes(b"\xfe\xed\xbe\xef" + bytes(60))
    assert str(short) in error_of(interp, f"volume byte 1 1 1 -vdf {short}")
    raw = tmp_path / "r.raw"
    raw.write_bytes(bytes(7))
    assert "8 bytes, found 7" in error_of(interp, f"volume byte 2 2 2 -raw {raw}")
    assert interp.eval("volume byte 2 2 2") == "vol1"  # no handle was used by the failures
    assert "min < max" in error_of(interp, "vol0 world {0 0 0} {1 0 1}")
    assert interp.eval("vol0 world") == "{0.0 0.0 0.0} {1.0 1.0 1.0}"


def test_volume_files_through_tcl(interp, tmp_path):
    interp.eval("fsphere -world {-1 -1 -1} {1 1 1}")
    interp.eval("volume byte 8 7 6 -function sph0")
    path = tmp_path / "s.vdf"
    interp.eval(f"vol0 write -vdf {path}")
    blob = path.read_bytes()
    assert blob[:4] == bytes.fromhex("FEEDBEEF") and struct.unpack(">3i", blob[84:96]) == (8, 7, 6)
    assert interp.eval(f"volume byte 1 1 1 -vdf {path}") == "vol1"
    assert interp.eval("vol1 width") == "8" and interp.eval("vol1 depth") == "6"
    assert interp.eval("vol1 world") == "{-1.0 -1.0 -1.0} {1.0 1.0 1.0}"
    assert interp.eval("vol1 scale") == interp.eval("vol0 scale")
    vol0 = registry(interp).get("vol0")
    vol1 = registry(interp).get("vol1")
    np.testing.assert_array_equal(vol0.data, vol1.data)
    interp.eval(f"vol1 write -vdf {tmp_path / 'l.vdf'} -byteorder little")
    assert (tmp_path / "l.vdf").read_bytes()[:4] == bytes.fromhex("EFBEEDFE")
    interp.eval("volume float 3 3 3 -function sph0")
    interp.eval(f"vol2 write -raw {tmp_path / 'f.raw'} -byteorder big")
    assert interp.eval(f"volume float 3 3 3 -raw {tmp_path / 'f.raw'} -byteorder big") == "vol3"
    np.testing.assert_array_equal(registry(interp).get("vol3").data,
                                  registry(interp).get("vol2").data)
    assert "write -raw" in error_of(interp, f"vol2 write -vdf {tmp_path / 'x.vdf'}")
    assert error_of(interp, "vol2 write").startswith("wrong # args")


def test_surface_commands(interp):
    cube = MeshSurface(np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                                 [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float),
                       np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4],
                                 [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]), low=0.0, high=212.0)
    name = registry(interp).add(cube, "surf")
    assert name == "surf0"
    assert interp.eval("stype surf0") == "mesh"
    assert interp.eval("stype sph9") == "sph9 is not a surface"
    assert interp.eval("objIsSurface surf0") == "1"
    assert interp.eval("objName surf0") == "mesh"
    assert interp.eval("mstats surf0") == \
        "{vertices 8} {polygons 6} {extents {0.0 0.0 0.0} {1.0 1.0 1.0}}"
    assert interp.eval("surf0 stats") == interp.eval("mstats surf0")
    assert interp.eval("slow surf0") == "0.0"
    assert interp.eval("shigh surf0") == "212.0"
    assert interp.eval("sthreshold surf0") == "0.0 212.0"
    assert interp.eval("slow surf0 10") == "10.0"
    assert interp.eval("sthreshold surf0") == "10.0 212.0"
    assert error_of(interp, "slow surf0 x") == 'expected floating-point number but got "x"'
    assert interp.eval("sthreshold surf0") == "10.0 212.0"
    interp.eval("fsphere")
    assert error_of(interp, "mstats sph0") == '"sph0" is not a surface'


def test_spline_commands(interp):
    m, n = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    net = np.stack([m, n, np.zeros_like(m)], axis=-1)
    surf = SplineSurface(np.stack([net, net + [0, 0, 1]]), low=1.0, high=2.0)
    registry(interp).add(surf, "surf")
    assert interp.eval("stype surf0") == "spline"
    assert interp.eval("spline surf0 npatches") == "2"
    assert interp.eval("surf0 npatches") == "2"
    assert interp.eval("splmesh surf0 1 -ucurves 3 -vcurves 2") == "surf1"
    stats = interp.eval("mstats surf1")
    assert stats.startswith("{vertices 12} {polygons 6} {extents {")
    # The patch spans the B-spline/Catmull-Rom segment between control rows 1 and 2.
    lo, hi = (np.array(p.split(), float) for p in stats.split("{extents {")[1].rstrip("}").split("} {"))
    np.testing.assert_allclose(lo, [1, 1, 1], atol=1e-12)
    np.testing.assert_allclose(hi, [2, 2, 1], atol=1e-12)
    assert interp.eval("sthreshold surf1") == "1.0 2.0"
    assert interp.eval("splmesh surf0 0") == "surf2"
    assert interp.eval("mstats surf2").startswith("{vertices 121} {polygons 100}")
    assert interp.eval("splcontrol surf0 0") == "surf3"
    assert interp.eval("mstats surf3") == \
        "{vertices 16} {polygons 9} {extents {0.0 0.0 0.0} {3.0 3.0 0.0}}"
    assert "patch 2 does not exist" in error_of(interp, "splmesh surf0 2")
    assert "-ucurves must be" in error_of(interp, "splmesh surf0 0 -ucurves 0")
    assert error_of(interp, "spline surf3 npatches") == '"surf3" is not a spline surface'
    assert error_of(interp, "mstats surf0") == '"surf0" is not a mesh surface'
    assert error_of(interp, "spline surf0 size") == 'bad command "size": must be npatches'


def test_mesh_files_through_tcl(interp, tmp_path):
    import trimesh

    ico = trimesh.creation.icosphere(subdivisions=1)
    registry(interp).add(MeshSurface(ico.vertices, ico.faces, low=0.0, high=1.0), "surf")
    for ext in ("ply", "obj", "stl"):
        path = tmp_path / f"m.{ext}"
        interp.eval(f"surf0 write {path}")
        assert trimesh.load(str(path)).area == pytest.approx(ico.area, rel=1e-6)
    interp.eval(f"meshwrite surf0 {tmp_path / 'n.dat'} -format ply")
    assert interp.eval(f"meshread {tmp_path / 'n.dat'} -format ply") == "surf1"
    assert interp.eval("mstats surf1") == interp.eval("mstats surf0")
    assert interp.eval("sthreshold surf1") == "0.0 1.0"
    assert "cannot tell the mesh format" in error_of(interp, f"surf0 write {tmp_path / 'x.off'}")


def test_colormap_command(interp, tmp_path):
    path = tmp_path / "c.ppm"
    path.write_bytes(b"P6 3 1 255\n" + bytes([0, 0, 0, 10, 20, 30, 255, 255, 255]))
    assert interp.eval(f"colormap {path}") == "3 {0 0 0} {10 20 30} {255 255 255}"
    assert "couldn't read colormap" in error_of(interp, f"colormap {tmp_path}/missing.ppm")
    assert error_of(interp, "colormap") == 'wrong # args: should be "colormap fileName"'


def test_bad_widget_arguments_leave_the_volume_unchanged(interp, tmp_path):
    interp.eval("fsphere")
    interp.eval("volume byte 5 5 5 -function sph0 -bad 3")
    vol = registry(interp).get("vol0")
    data = vol.data.copy()
    for script in ("vol0 bad x", "vol0 create 0 5 5", "vol0 create 5 5", "vol0 world {0 0 0}",
                   "vol0 world {0 0 0} {1 x 1}", "vol0 value {1 2 3 0}", "vol0 write -vdf",
                   f"vol0 write -vdf {tmp_path}/a.vdf -byteorder middle", "vol0 width 3"):
        error_of(interp, script)
    np.testing.assert_array_equal(vol.data, data)
    assert interp.eval("vol0 bad") == "3.0"
    assert interp.eval("vol0 world") == "{-1.0 -1.0 -1.0} {1.0 1.0 1.0}"
    assert interp.eval("vol0 width") == "5"


def test_float_volume_from_vdf_holds_the_bytes(interp, tmp_path):
    interp.eval("fsphere")
    interp.eval("volume byte 4 4 4 -function sph0")
    interp.eval(f"vol0 write -vdf {tmp_path}/b.vdf")
    interp.eval(f"volume float 1 1 1 -vdf {tmp_path}/b.vdf -world {{0 0 0}} {{3 3 3}}")
    vol0, vol1 = registry(interp).get("vol0"), registry(interp).get("vol1")
    assert vol1.data.dtype == np.float32
    np.testing.assert_array_equal(vol1.data, vol0.data.astype(np.float32))
    assert interp.eval("vol1 world") == "{0.0 0.0 0.0} {3.0 3.0 3.0}"  # -world wins over the file's


def test_hyperboloid_distance_through_tcl(interp):
    interp.eval("hyperboloid -radius 1 -height 1")
    # Cone x = |z|: from (1, 0, 0) the distance is sin 45° = √2/2.
    assert float(interp.eval("hyp0 distance {1 0 0}")) == pytest.approx(math.sqrt(0.5), abs=1e-15)
    # One sheet ρ = √(1 + z²): from (3, 0, 0) the closest points are off the waist
    # (z = 0 is a local maximum of the distance there), at z² = 5/4 by calculus:
    # d² = (√(1 + z²) − 3)² + z², minimal where 2z(1 − 3/√(1 + z²)) + 2z = 0 → √(1 + z²) = 3/2.
    assert float(interp.eval("hyp0 distance {3 0 0} 1")) == \
        pytest.approx(math.sqrt((1.5 - 3) ** 2 + 1.25), abs=1e-12)
    # Two sheets z² = ρ² + 1: from the origin d² = 2ρ² + 1, least at the vertex: d = 1.
    assert float(interp.eval("hyp0 distance {0 0 0} -1")) == pytest.approx(1.0, abs=1e-12)


def test_read_into_an_existing_volume(interp, tmp_path):
    interp.eval("fsphere")
    interp.eval("volume byte 6 5 4 -function sph0")
    interp.eval(f"vol0 write -vdf {tmp_path}/a.vdf")
    interp.eval(f"vol0 write -raw {tmp_path}/a.raw")
    interp.eval("volume byte 2 2 2 -bad 7")
    interp.eval(f"vol1 read -vdf {tmp_path}/a.vdf")
    assert [interp.eval(f"vol1 {s}") for s in ("width", "height", "depth", "bad")] == \
        ["6", "5", "4", "7.0"]
    assert interp.eval("vol1 world") == interp.eval("vol0 world")
    assert interp.eval("vol1 scale") == interp.eval("vol0 scale")
    np.testing.assert_array_equal(registry(interp).get("vol1").data, registry(interp).get("vol0").data)
    interp.eval("volume byte 6 5 4")
    interp.eval(f"vol2 read -raw {tmp_path}/a.raw")
    np.testing.assert_array_equal(registry(interp).get("vol2").data, registry(interp).get("vol0").data)
    # Failed reads leave the volume exactly as it was.
    (tmp_path / "bad.vdf").write_bytes(b"\xfe\xed\xbe\xef" + bytes(200))
    (tmp_path / "short.raw").write_bytes(bytes(119))
    before = registry(interp).get("vol1").data.copy()
    for script in (f"vol1 read -vdf {tmp_path}/bad.vdf", f"vol1 read -raw {tmp_path}/short.raw",
                   f"vol1 read -vdf {tmp_path}/none.vdf", "vol1 read -vdf"):
        error_of(interp, script)
    np.testing.assert_array_equal(registry(interp).get("vol1").data, before)
    assert interp.eval("vol1 width") == "6"


def test_lazy_tables_name_exactly_the_commands_their_modules_define():
    import importlib

    import rqs.gl
    from rqs.modules.base_commands import BASE_COMMANDS

    for package, table in (("rqs.modules", BASE_COMMANDS), ("rqs.gl", rqs.gl.COMMAND_MODULES)):
        for module, names in table.items():
            defined = importlib.import_module(f"{package}.{module}").COMMANDS
            assert sorted(names) == sorted(defined), f"{package}.{module}"


def test_library_errors_reach_the_shell_as_tcl_errors(interp, tmp_path):
    # The library raises rqs.errors (a ValueError/OSError); the shell shows their
    # message, never "internal error", and file errors in Tcl's words.
    assert error_of(interp, "fsphere -radius -1") == \
        "sphere radius must be a finite number >= 0, not -1.0"
    assert error_of(interp, "fmarschnerlobb; ml0 area") == \
        "the marschner-lobb function has no closed-form surface area"
    assert error_of(interp, f"volume byte 2 2 2 -vdf {tmp_path}") == \
        f'couldn\'t read VDF file "{tmp_path}": illegal operation on a directory'
    (tmp_path / "short.vdf").write_bytes(b"\0" * 10)
    assert error_of(interp, f"volume byte 2 2 2 -vdf {tmp_path}/short.vdf") == \
        (f'VDF file "{tmp_path}/short.vdf" is too short for its header: '
         f'10 bytes, expected at least 128')


@pytest.mark.skipif(__import__("shutil").which("tclsh") is None, reason="tclsh not installed")
def test_object_commands_are_global_and_go_with_their_objects(interp):
    """An object made in a namespace is a global command, as tclsh's C-made commands
    (`interp create` there gives ::kid); deleting the command deletes the object, as
    `rename kid {}` deletes the interpreter (QA B39: it was ::geo::sph0, unreachable
    as sph0, and `rename vol0 {}` left the volume in the registry)."""
    tcl = ("namespace eval geo {set h [interp create kid]}\n"
           "puts [namespace which -command $geo::h]\nputs [info commands ::geo::*]\n"
           "rename $geo::h {}\nputs [interp exists $geo::h]\n")
    theirs = subprocess.run(["tclsh"], input=tcl, capture_output=True, text=True).stdout
    assert theirs == "::kid\n\n0\n"
    interp.eval("namespace eval geo {set h [fsphere -radius 0.8]}")
    handle = interp.eval("set geo::h")
    assert interp.eval(f"namespace which -command {handle}") == "::" + handle
    assert interp.eval("info commands ::geo::*") == ""
    assert interp.eval(f"{handle} radius") == "0.8"
    interp.eval(f"proc mk {{}} {{volume float 8 8 8 -function {handle}}}")
    vol = interp.eval("namespace eval geo {mk}")
    assert interp.eval(f"namespace which -command {vol}") == "::" + vol
    interp.eval(f"rename {vol} {{}}")
    assert vol not in registry(interp).objects
    with pytest.raises(TclError, match=f'object "{vol}" does not exist'):
        interp.eval(f"objName {vol}")
    interp.eval(f"rename {handle} ::geo::ball")       # moved into a namespace, then deleted with it
    interp.eval("namespace delete geo")
    assert handle not in registry(interp).objects
    interp.eval("set s [fsphere]; objDelete $s")        # objDelete still removes both
    assert interp.eval("info commands $s") == ""


@pytest.mark.skipif(__import__("shutil").which("tclsh") is None, reason="tclsh not installed")
def test_a_renamed_object_command_is_the_object(interp):
    """After `rename sph0 ball`, `ball` is the object to the object commands too, as a
    renamed TclOO object is to `info object` and `destroy` in tclsh (QA B47: objName,
    objDelete and -function said 'object "ball" does not exist')."""
    tcl = ("oo::object create o\nrename o p\nputs [info object isa object p]\n"
           "p destroy\nputs [llength [info commands p]]\n")
    assert subprocess.run(["tclsh"], input=tcl, capture_output=True, text=True).stdout == "1\n0\n"
    handle = interp.eval("fsphere -radius 0.8")
    interp.eval(f"rename {handle} ball")
    assert interp.eval("objIsFunction ball") == "1" and interp.eval("objName ball") == "sphere"
    vol = interp.eval("volume float 8 8 8 -function ball")
    assert registry(interp).get(vol).data.shape == (8, 8, 8)
    interp.eval("objDelete ball")
    assert interp.eval("info commands ball") == "" and handle not in registry(interp).objects
    assert interp.eval("objIsFunction nothing") == "0"
