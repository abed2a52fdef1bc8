"""Widget subcommands of volume objects (Appendix C.2.2): `vol0 world`, `vol0 read -vdf FILE`, ..."""

import numpy as np

from rqs.modules import volume_files
from rqs.modules.datatypes import format_number, format_points, no_args, parse_point3
from rqs.objects import vdf
from rqs.objects.formats.raw import read_raw, write_raw
from rqs.objects.volume import Volume
from rqs.tcl.errors import TclError
from rqs.tcl.options import STR, choice, parse_options
from rqs.tcl.values import get_double, get_int, join_list

BYTEORDER = choice("big", "little")


def _name(vol, handle, args):
    no_args(handle, "name", args)
    return vol.name


def _query(sub, compute):
    """A subcommand without arguments that reports compute(vol)."""
    def method(vol, handle, args):
        no_args(handle, sub, args)
        return compute(vol)
    return method


def _numbers(values):
    return join_list([format_number(v) for v in values])


def _bad(vol, handle, args):
    if len(args) > 1:
        raise TclError(f'wrong # args: should be "{handle} bad ?value?"')
    if args:
        vol.bad = get_double(args[0])
    return format_number(vol.bad)


def _world(vol, handle, args):
    if len(args) not in (0, 2):
        raise TclError(f'wrong # args: should be "{handle} world ?point point?"')
    if args:
        vol.set_world([parse_point3(a) for a in args])
    return format_points(*vol.world)


def _value(vol, handle, args):
    if len(args) != 1:
        raise TclError(f'wrong # args: should be "{handle} value point"')
    return format_number(vol.value(np.array(parse_point3(args[0])))[0])


def _create(vol, handle, args):
    if len(args) != 3:
        raise TclError(f'wrong # args: should be "{handle} create width height depth"')
    vol.create(*[get_int(a) for a in args])
    return ""


def _action(sub, act):
    def method(vol, handle, args):
        no_args(handle, sub, args)
        act(vol)
        return ""
    return method


def file_options(handle, verb, args):
    """`-vdf FILE | -raw FILE ?-byteorder big|little?` of the write and read subcommands."""
    usage = f'wrong # args: should be "{handle} {verb} -vdf|-raw fileName ?-byteorder big|little?"'
    if len(args) < 2:
        raise TclError(usage)
    opts = parse_options(args, {"-vdf": STR, "-raw": STR, "-byteorder": BYTEORDER}, 0)
    if ("-vdf" in opts) == ("-raw" in opts):
        raise TclError(usage)
    return opts


def _write(vol, handle, args):
    if "-file" in args:                     # NIfTI or NRRD: volume_files
        volume_files.write_file(vol, parse_options(args, volume_files.WRITE_OPTIONS, 0))
        return ""
    opts = file_options(handle, "write", args)
    if "-vdf" in opts:
        vdf.write_vdf(vol, opts["-vdf"], opts.get("-byteorder", "big"))
    else:
        write_raw(vol, opts["-raw"], opts.get("-byteorder", "little"))
    return ""


def _read(vol, handle, args):
    """`vol0 read -vdf FILE` (takes the file's dimensions, world and scale) or
    `vol0 read -raw FILE ?-byteorder big|little?` (the volume's own dimensions).
    The volume changes only once the whole file has been read and checked."""
    if "-file" in args:                     # the file's dimensions and world: volume_files
        vol.replace(volume_files.read_file(parse_options(args, volume_files.FILE_OPTIONS, 0),
                                           vol.dtype, vol.bad))
        return ""
    opts = file_options(handle, "read", args)
    if "-vdf" in opts:
        fresh = Volume.read_vdf(opts["-vdf"], vol.dtype, vol.bad)
    else:
        width, height, depth = vol.shape
        data = read_raw(opts["-raw"], (depth, height, width), vol.dtype,
                        opts.get("-byteorder", "little")).data
        fresh = Volume(vol.dtype, width, height, depth, world=vol.world, bad=vol.bad, data=data)
        fresh.world_is_default = vol.world_is_default
    vol.replace(fresh)
    return ""


SUBCOMMANDS = {
    "name": _name, "read": _read, "write": _write,
    "width": _query("width", lambda v: str(v.shape[0])),
    "height": _query("height", lambda v: str(v.shape[1])),
    "depth": _query("depth", lambda v: str(v.shape[2])),
    "voxelWidth": _query("voxelWidth", lambda v: format_number(v.spacing[0])),
    "voxelHeight": _query("voxelHeight", lambda v: format_number(v.spacing[1])),
    "voxelDepth": _query("voxelDepth", lambda v: format_number(v.spacing[2])),
    "min": _query("min", lambda v: format_number(v.min())),
    "max": _query("max", lambda v: format_number(v.max())),
    "range": _query("range", lambda v: _numbers(v.range())),
    # {v0 v255}: the function values of byte levels 0 and 255 (v0 > v255 for RQS's
    # downward bytes, design note 6); empty if none.
    "scale": _query("scale", lambda v: "" if v.scale is None else _numbers(v.scale)),
    # a file's length unit and world frame (DICOM's LPS, NIfTI's RAS): worlds of two
    # frames are mirrored in x and y
    "units": _query("units", lambda v: v.units),
    "space": _query("space", lambda v: v.space),
    "bad": _bad, "world": _world, "value": _value, "create": _create,
    "clear": _action("clear", Volume.clear), "destroy": _action("destroy", Volume.destroy),
}
