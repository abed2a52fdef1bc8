"""Widget subcommands of surfaces (Appendix C.2.3): `surf0 stats`, `surf0 write FILE`, ...

Also the formats shared with the C.2.3 commands: the mstats list and the
one `-format ply|obj|stl` option of meshread, meshwrite and `surf0 write`.
"""

import numpy as np

from rqs.modules.datatypes import format_number, format_points, no_args
from rqs.objects import meshio
from rqs.tcl.errors import TclError
from rqs.tcl.options import choice, parse_options
from rqs.tcl.values import join_list

MESH_FORMAT = {"-format": choice(*meshio.FORMATS)}


def mesh_format(args, start):
    """The `?-format ply|obj|stl|vtp|vtk?` after position `start`, or None (the file's extension)."""
    return parse_options(args, MESH_FORMAT, start).get("-format")


def mesh_stats(mesh):
    """The C.2.3 mstats list: {vertices N} {polygons M} {extents {min xyz} {max xyz}}."""
    lo, hi = mesh.bounds()
    return join_list([
        join_list(["vertices", str(len(mesh.vertices))]),
        join_list(["polygons", str(mesh.polygon_count)]),
        "extents " + format_points(lo, hi),
    ])


def threshold(surface):
    """{low high} of a surface's band; an end it lacks is empty."""
    return join_list(["" if v is None else format_number(v) for v in (surface.low, surface.high)])


def _name(surface, handle, args):
    no_args(handle, "name", args)
    return surface.name


def _threshold(surface, handle, args):
    no_args(handle, "threshold", args)
    return threshold(surface)


def _stats(mesh, handle, args):
    no_args(handle, "stats", args)
    return mesh_stats(mesh)


def _write(mesh, handle, args):
    """`surf0 write FILE ?-format ply|obj|stl|vtp|vtk?` (format from the extension by default)."""
    if not args:
        raise TclError(f'wrong # args: should be "{handle} write fileName ?-format ply|obj|stl|vtp|vtk?"')
    meshio.write_mesh(mesh, args[0], mesh_format(args, 1))
    return ""


def _data(mesh, handle, args):
    """`surf0 data`: names of the per-vertex arrays; `surf0 data NAME`: their {min max}."""
    if not args:
        return join_list(sorted(mesh.vertex_data))
    if len(args) != 1:
        raise TclError(f'wrong # args: should be "{handle} data ?name?"')
    if args[0] not in mesh.vertex_data:
        raise TclError(f'"{handle}" has no vertex data "{args[0]}"')
    values = np.asarray(mesh.vertex_data[args[0]], dtype=np.float64)
    if values.size == 0:
        return ""
    return join_list([format_number(np.nanmin(values)), format_number(np.nanmax(values))])


def _npatches(spline, handle, args):
    no_args(handle, "npatches", args)
    return str(spline.npatches)


SURFACE = {"name": _name, "threshold": _threshold}
MESH = dict(SURFACE, stats=_stats, write=_write, data=_data)
SPLINE = dict(SURFACE, npatches=_npatches)
