"""The Tcl commands of Appendix C.1–C.2: object commands, functions, volumes, surfaces.

Each command is `func(interp, argv) -> str` (docs/internals.md), registered
lazily by rqs.modules.install.  They parse and check every argument before
creating or changing an object, so a bad call leaves existing objects as
they were; the objects themselves are rqs.objects' library classes.
"""

from rqs.modules import volume_files, widgets_function
from rqs.modules.datatypes import WORLD, format_colormap, format_number, read_ppm_colormap
from rqs.modules.registry import get_reference, get_surface, registry
from rqs.modules.widgets_surface import mesh_format, mesh_stats, threshold
from rqs.objects import meshio
from rqs.objects.formats.raw import read_raw
from rqs.objects.functions import Cylinder, Hyperboloid, MarschnerLobb, Sphere, Torus
from rqs.objects.surface import MeshSurface, SplineSurface
from rqs.objects.volume import DTYPES, Volume, check_dimensions
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, FLAG, INT, STR, choice, match_choice, parse_options
from rqs.tcl.values import get_double, get_int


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
        obj = registry(interp).find(argv[1])
        return "1" if obj is not None and obj.kind == kind else "0"
    return command


cmd_objIsFunction = _is_kind("function")
cmd_objIsVolume = _is_kind("volume")
cmd_objIsSurface = _is_kind("surface")


# ---------------------------------------------------------------- C.2.1 functions

def _function_command(cls, prefix):
    """The creation command of a function class; its handles are prefix# (design note 4)."""
    def command(interp, argv):
        obj = cls(**widgets_function.parse(cls, argv, 1))
        return registry(interp).add(obj, prefix)
    command.__doc__ = f"{cls.__name__}: `{{argv0}} ?options?` creates a {cls.name} function."
    return command


cmd_fsphere = _function_command(Sphere, "sph")
cmd_fcylinder = _function_command(Cylinder, "cyl")
cmd_hyperboloid = _function_command(Hyperboloid, "hyp")
cmd_ftorus = _function_command(Torus, "tor")
cmd_fmarschnerlobb = _function_command(MarschnerLobb, "ml")


# ---------------------------------------------------------------- C.2.2 volumes

VOLUME_OPTIONS = {"-bad": DOUBLE, "-world": WORLD, "-raw": STR, "-vdf": STR,
                  "-function": STR, "-byteorder": choice("big", "little"), "-status": FLAG,
                  "-quantize": STR, **volume_files.RAW_OPTIONS}


def _volume_usage(argv):
    """The usage of the form begun: -file among the words is the file form (the type
    forgotten, QA B31), dimensions the grid form, no words at all both."""
    grid, file = "type width height depth ?options?", "type -file fileName ?options?"
    if "-file" in argv[1:]:
        return _usage(argv, file)
    if len(argv) == 1:
        return TclError(f'wrong # args: should be "{argv[0]} {grid}" or "{argv[0]} {file}"')
    return _usage(argv, grid)


def cmd_volume(interp, argv):
    """volume type width height depth ?-bad v? ?-world p p? ?-raw f | -vdf f | -function F?

    -byteorder big|little (an addition) gives the byte order of a float -raw file
    (default little); VDF files carry their own.  -quantize down|up says how
    -function makes bytes: down (the default) is RQS's scale from the
    function's own min and max (design note 6), up Sec. 2.2's formula as printed.
    """
    if len(argv) >= 2 and volume_files.is_file_form(argv):   # volume TYPE -file FILE ...
        dtype = match_choice(argv[1], list(DTYPES), "volume type")
        return registry(interp).add(volume_files.volume_from_file([argv[0], dtype, *argv[2:]]),
                                    "vol")
    if len(argv) < 5 or argv[1].startswith("-"):   # too few words, or the type forgotten
        raise _volume_usage(argv)
    dtype = match_choice(argv[1], list(DTYPES), "volume type")
    dims = [get_int(a) for a in argv[2:5]]
    opts = parse_options(argv, VOLUME_OPTIONS, 5)
    sources = [o for o in ("-raw", "-vdf", "-function") if o in opts]
    if len(sources) > 1:
        raise TclError(f"only one of -raw, -vdf and -function may be given, not {' and '.join(sources)}")
    world = opts.get("-world")
    bad = opts.get("-bad", 0.0)
    source = sources[0] if sources else None
    quantize = opts.get("-quantize", "down")
    if quantize not in ("down", "up"):
        raise TclError(f'bad -quantize "{quantize}": must be down or up')
    if "-quantize" in opts and (dtype != "byte" or source != "-function"):
        raise TclError("-quantize applies to a byte volume sampled with -function")
    if volume_files.wants_raw_options(opts):
        check_dimensions(dtype, *dims)
        vol = volume_files.raw_volume(opts, dtype, dims, bad)
    elif source == "-vdf":
        vol = Volume.read_vdf(opts["-vdf"], dtype, bad)
    elif source == "-function":
        reference = get_reference(interp, opts["-function"])
        # Byte volumes are sampled into float64 and quantized through one float64 temporary.
        check_dimensions(dtype, *dims, extra_bytes_per_voxel=16 if dtype == "byte" else 0)
        vol = Volume.from_function(reference, dims[::-1], dtype, world=world, bad=bad,
                                   progress=_sampling_progress(interp, opts, dims),
                                   quantize=quantize)
    else:
        check_dimensions(dtype, *dims)
        data = None
        if source == "-raw":
            data = read_raw(opts["-raw"], dims[::-1], dtype, opts.get("-byteorder", "little")).data
        vol = Volume(dtype, *dims, bad=bad, data=data)
    if world is not None:
        vol.set_world(world)
    return registry(interp).add(vol, "vol")


def _sampling_progress(interp, opts, dims):
    """`volume: slice k/n (p%)` lines on stderr while sampling: with -status, or in an
    interactive session from LARGE_VOLUME nodes (256^3), as march and track do."""
    from rqs.modules import plugin

    nodes = dims[0] * dims[1] * dims[2]
    if opts.get("-status") or (plugin.interactive(interp) and nodes >= plugin.LARGE_VOLUME):
        return plugin.step_progress(plugin.status_writer(interp, "volume: "), "slice")
    return None


# ---------------------------------------------------------------- C.2.3 surfaces

def cmd_stype(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "surfaceName")
    obj = registry(interp).find(argv[1])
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
    return threshold(get_surface(interp, argv[1]))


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


def cmd_splmesh(interp, argv):
    if len(argv) < 3:
        raise _usage(argv, "splineName patch# ?-ucurves n? ?-vcurves n?")
    surf = _spline(interp, argv[1])
    patch = surf.check_patch(get_int(argv[2]))
    opts = parse_options(argv, {"-ucurves": INT, "-vcurves": INT}, 3)
    steps = []
    for name in ("-ucurves", "-vcurves"):
        n = opts.get(name, 10)
        if n < 1 or n > 10000:
            raise TclError(f'{name} must be an integer from 1 to 10000, not {n}')
        steps.append(n)
    if (steps[0] + 1) * (steps[1] + 1) > 10_000_000:
        raise TclError("-ucurves and -vcurves together ask for more than 10,000,000 vertices")
    mesh = surf.patch_mesh(patch, *steps)
    return registry(interp).add(mesh, "surf")


def cmd_splcontrol(interp, argv):
    if len(argv) != 3:
        raise _usage(argv, "splineName patch#")
    surf = _spline(interp, argv[1])
    mesh = surf.control_mesh(get_int(argv[2]))
    return registry(interp).add(mesh, "surf")


def cmd_meshread(interp, argv):
    """meshread fileName ?-format ply|obj|stl|vtp|vtk?: a new mesh surface from a file."""
    if len(argv) < 2:
        raise _usage(argv, "fileName ?-format ply|obj|stl|vtp|vtk?")
    mesh = meshio.read_mesh(argv[1], mesh_format(argv, 2))
    return registry(interp).add(mesh, "surf")


MESHWRITE = {"-format": choice(*meshio.FORMATS), "-colormap": STR}


def cmd_meshwrite(interp, argv):
    """meshwrite meshName fileName ?-format ply|obj|stl|vtp|vtk? ?-colormap NAME?"""
    if len(argv) < 3:
        raise _usage(argv, "meshName fileName ?-format ply|obj|stl|vtp|vtk? ?-colormap NAME?")
    mesh = _mesh(interp, argv[1])
    opts = parse_options(argv, MESHWRITE, 3)
    colors = None
    if meshio.mesh_format(argv[2], opts.get("-format")) == "ply" and "error" in mesh.vertex_data:
        colors = _error_colors(mesh.vertex_data["error"], opts.get("-colormap"))
    meshio.write_mesh(mesh, argv[2], opts.get("-format"), colors)
    return ""


def _error_colors(error, colormap):
    """The error image through a colormap (glMeshErrorImage's default unless named), from
    its finite min to its max: MeshLab shows these as the vertex colours."""
    import numpy as np

    from rqs.gl.colormaps import colormap_option, scale_to_index

    table = colormap_option(colormap)
    error = np.asarray(error, dtype=np.float64)
    finite = error[np.isfinite(error)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 0.0)
    return table[scale_to_index(error, lo, hi, len(table))]


# ---------------------------------------------------------------- C.1 colormap

def cmd_colormap(interp, argv):
    if len(argv) != 2:
        raise _usage(argv, "fileName")
    return format_colormap(read_ppm_colormap(argv[1]))


COMMANDS = {name[4:]: func for name, func in list(globals().items())
            if name.startswith("cmd_") and callable(func)}
