"""The Tcl commands of Appendix C.1–C.2: object commands, functions, volumes, surfaces.

Each command is `func(interp, argv) -> str` (docs/internals.md).  They parse
and check every argument before creating or changing an object, so a bad
call leaves existing objects as they were.
"""

import numpy as np

from rqs.modules.datatypes import (WORLD, format_colormap, format_number, format_points,
                                   read_ppm_colormap)
from rqs.objects.functions import Cylinder, Hyperboloid, MarschnerLobb, Sphere, Torus
from rqs.modules.registry import get_reference, get_surface, registry
from rqs.objects.surface import MeshSurface, SplineSurface
from rqs.objects.volume import DTYPES, Volume, check_dimensions
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, INT, STR, choice, match_choice, parse_options
from rqs.tcl.values import get_double, get_int, join_list


def _usage(argv, rest):
    return TclError(f'wrong # args: should be "{argv[0]} {rest}"')


# ---------------------------------------------------------------- C.2 generic

def cmd_objDelete(interp, argv):
    if len(argv) < 2:
        raise _usage(argv, "objectName ?objectName ...?")
    reg = registry(interp)
    for name in argv[1:]:
        reg.get(name)  # all must exist before any is deleted
    for name in dict.fromkeys(argv[1:]):
        reg.delete(name)
    return ""


def cmd_objName(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "objectName")
    return registry(interp).get(argv[1]).name


def _is_kind(kind):
    def command(interp, argv):
        if len(argv) != 2:
            raise _usage(argv, "objectName")
        obj = registry(interp).objects.get(argv[1])
        return "1" if obj is not None and obj.kind == kind else "0"
    return command


cmd_objIsFunction = _is_kind("function")
cmd_objIsVolume = _is_kind("volume")
cmd_objIsSurface = _is_kind("surface")


# ---------------------------------------------------------------- C.2.1 functions

def _function_command(cls):
    def command(interp, argv):
        obj = cls(**cls.parse(argv, 1))
        return registry(interp).add(obj, cls.prefix)
    command.__doc__ = f"{cls.__name__}: `{{argv0}} ?options?` creates a {cls.name} function."
    return command


cmd_fsphere = _function_command(Sphere)
cmd_fcylinder = _function_command(Cylinder)
cmd_hyperboloid = _function_command(Hyperboloid)
cmd_ftorus = _function_command(Torus)
cmd_fmarschnerlobb = _function_command(MarschnerLobb)


# ---------------------------------------------------------------- C.2.2 volumes

VOLUME_OPTIONS = {"-bad": DOUBLE, "-world": WORLD, "-raw": STR, "-vdf": STR,
                  "-function": STR, "-byteorder": choice("big", "little")}


def cmd_volume(interp, argv):
    """volume type width height depth ?-bad v? ?-world p p? ?-raw f | -vdf f | -function F?

    -byteorder big|little (an addition) gives the byte order of a float -raw file
    (default little); VDF files carry their own.
    """
    if len(argv) < 5:
        raise _usage(argv, "type width height depth ?options?")
    dtype = match_choice(argv[1], list(DTYPES), "volume type")
    dims = [get_int(a) for a in argv[2:5]]
    opts = parse_options(argv, VOLUME_OPTIONS, 5)
    sources = [o for o in ("-raw", "-vdf", "-function") if o in opts]
    if len(sources) > 1:
        raise TclError(f"only one of -raw, -vdf and -function may be given, not {' and '.join(sources)}")
    world = opts.get("-world")
    bad = opts.get("-bad", 0.0)
    source = sources[0] if sources else None
    from rqs.objects import vdf

    if source == "-vdf":
        contents = vdf.read_vdf(opts["-vdf"])
        data = contents["data"]
        depth, height, width = data.shape
        check_dimensions(dtype, width, height, depth)
        vol = Volume(dtype, width, height, depth, world=contents["world"], bad=bad, data=data)
        vol.scale = contents["scale"]
    elif source == "-function":
        reference = get_reference(interp, opts["-function"])
        # Byte volumes are sampled into float64 and quantized through one float64 temporary.
        check_dimensions(dtype, *dims, extra_bytes_per_voxel=16 if dtype == "byte" else 0)
        vol = Volume.from_function(reference, dtype, *dims,
                                   world=None if world is None else world, bad=bad)
    else:
        check_dimensions(dtype, *dims)
        data = None
        if source == "-raw":
            data = vdf.read_raw(opts["-raw"], dtype, *dims, opts.get("-byteorder", "little"))
        vol = Volume(dtype, *dims, bad=bad, data=data)
    if world is not None:
        vol.set_world(world)
    return registry(interp).add(vol, vol.prefix)


# ---------------------------------------------------------------- C.2.3 surfaces

def cmd_stype(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "surfaceName")
    obj = registry(interp).objects.get(argv[1])
    if obj is None or obj.kind != "surface":
        return f"{argv[1]} is not a surface"
    return obj.name


def _threshold_field(field):
    def command(interp, argv):
        if len(argv) not in (2, 3):
            raise _usage(argv, "surfaceName ?value?")
        surf = get_surface(interp, argv[1])
        if len(argv) == 3:
            value = get_double(argv[2])
            if value != value:  # NaN: no grid value compares with it (as march -low/-high)
                raise TclError(f"{argv[0]}: the threshold must be a number, not NaN")
            setattr(surf, field, value)
        value = getattr(surf, field)
        return "" if value is None else format_number(value)
    return command


cmd_slow = _threshold_field("low")
cmd_shigh = _threshold_field("high")


def cmd_sthreshold(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "surfaceName")
    surf = get_surface(interp, argv[1])
    return join_list(["" if v is None else format_number(v) for v in (surf.low, surf.high)])


def _mesh(interp, name):
    surf = get_surface(interp, name)
    if not isinstance(surf, MeshSurface):
        raise TclError(f'"{name}" is not a mesh surface')
    return surf


def _spline(interp, name):
    surf = get_surface(interp, name)
    if not isinstance(surf, SplineSurface):
        raise TclError(f'"{name}" is not a spline surface')
    return surf


def mesh_stats(mesh):
    """The C.2.3 mstats list: {vertices N} {polygons M} {extents {min xyz} {max xyz}}."""
    lo, hi = mesh.bounds()
    return join_list([
        join_list(["vertices", str(len(mesh.vertices))]),
        join_list(["polygons", str(mesh.polygon_count)]),
        "extents " + format_points(lo, hi),
    ])


def cmd_mstats(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "meshName")
    return mesh_stats(_mesh(interp, argv[1]))


def cmd_spline(interp, argv):
    if len(argv) != 3:
        raise _usage(argv, "splineName command")
    surf = _spline(interp, argv[1])
    match_choice(argv[2], ["npatches"], "command")
    return str(surf.npatches)


def _patch_index(surf, word):
    index = get_int(word)
    if surf.npatches == 0:
        raise TclError(f"patch {index} does not exist: the spline has no patches")
    if not 0 <= index < surf.npatches:
        patches = "1 patch (0)" if surf.npatches == 1 else \
            f"{surf.npatches} patches (0..{surf.npatches - 1})"
        raise TclError(f"patch {index} does not exist: the spline has {patches}")
    return index


def spline_patch_mesh(surf, patch, ucurves=10, vcurves=10):
    """A (ucurves × vcurves)-quad mesh of one patch: vertices I(u, v) on the uniform
    (ucurves+1) × (vcurves+1) parameter grid, normals ∂I/∂u × ∂I/∂v normalised."""
    u = np.linspace(0.0, 1.0, ucurves + 1)
    v = np.linspace(0.0, 1.0, vcurves + 1)
    vv, uu = np.meshgrid(v, u, indexing="ij")  # row = v step, column = u step
    uu, vv = uu.ravel(), vv.ravel()
    points, du, dv = surf.evaluate(np.full(len(uu), patch), uu, vv)
    normals = np.cross(du, dv)
    length = np.linalg.norm(normals, axis=1)
    normals = np.divide(normals, length[:, None], out=np.zeros_like(normals),
                        where=length[:, None] > 0)
    cols = ucurves + 1
    j, i = np.meshgrid(np.arange(vcurves), np.arange(ucurves), indexing="ij")
    a = (j * cols + i).ravel()
    # Counter-clockwise in (u, v), so the face normal is ∂I/∂u × ∂I/∂v.
    faces = np.stack([a, a + 1, a + 1 + cols, a + cols], axis=1)
    return MeshSurface(points, faces, normals=normals, low=surf.low, high=surf.high,
                       volume=surf.volume)


def cmd_splmesh(interp, argv):
    if len(argv) < 3:
        raise _usage(argv, "splineName patch# ?-ucurves n? ?-vcurves n?")
    surf = _spline(interp, argv[1])
    patch = _patch_index(surf, argv[2])
    opts = parse_options(argv, {"-ucurves": INT, "-vcurves": INT}, 3)
    steps = []
    for name in ("-ucurves", "-vcurves"):
        n = opts.get(name, 10)
        if n < 1 or n > 10000:
            raise TclError(f'{name} must be an integer from 1 to 10000, not {n}')
        steps.append(n)
    if (steps[0] + 1) * (steps[1] + 1) > 10_000_000:
        raise TclError("-ucurves and -vcurves together ask for more than 10,000,000 vertices")
    mesh = spline_patch_mesh(surf, patch, *steps)
    return registry(interp).add(mesh, "surf")


def spline_control_mesh(surf, patch):
    """The 4×4 control polygon of one patch as a mesh of 16 vertices and 9 quads."""
    ctrl = surf.patches[patch].reshape(16, 3)  # index m*4 + n
    m, n = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    a = (m * 4 + n).ravel()
    faces = np.stack([a, a + 4, a + 5, a + 1], axis=1)
    return MeshSurface(ctrl, faces, low=surf.low, high=surf.high, volume=surf.volume)


def cmd_splcontrol(interp, argv):
    if len(argv) != 3:
        raise _usage(argv, "splineName patch#")
    surf = _spline(interp, argv[1])
    mesh = spline_control_mesh(surf, _patch_index(surf, argv[2]))
    return registry(interp).add(mesh, "surf")


def cmd_meshread(interp, argv):
    """meshread fileName ?-format ply|obj|stl?: a new mesh surface from a file."""
    if len(argv) < 2:
        raise _usage(argv, "fileName ?-format ply|obj|stl?")
    from rqs.objects import meshio

    opts = parse_options(argv, {"-format": choice(*meshio.FORMATS)}, 2)
    mesh = meshio.read_mesh(argv[1], opts.get("-format"))
    return registry(interp).add(mesh, "surf")


def cmd_meshwrite(interp, argv):
    """meshwrite meshName fileName ?-format ply|obj|stl?"""
    if len(argv) < 3:
        raise _usage(argv, "meshName fileName ?-format ply|obj|stl?")
    mesh = _mesh(interp, argv[1])
    from rqs.objects import meshio

    opts = parse_options(argv, {"-format": choice(*meshio.FORMATS)}, 3)
    meshio.write_mesh(mesh, argv[2], opts.get("-format"))
    return ""


# ---------------------------------------------------------------- C.1 colormap

def cmd_colormap(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "fileName")
    return format_colormap(read_ppm_colormap(argv[1]))


COMMANDS = {name[4:]: func for name, func in list(globals().items())
            if name.startswith("cmd_") and callable(func)}
