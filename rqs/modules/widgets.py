"""The object widget commands: `sph0 radius`, `vol0 world`, `surf0 stats` (Appendix C.2).

Each handle is a Tk-style widget command over a library object.  Its
subcommands are tables {subcommand: method(obj, handle, args) -> str}, one per
class, in widgets_function, widgets_volume and widgets_surface; this module
picks the table for an object and dispatches with Tcl's messages.
"""

from rqs.modules import widgets_function, widgets_surface, widgets_volume
from rqs.modules.registration import translated
from rqs.objects.functions import Function
from rqs.objects.surface import MeshSurface, SplineSurface, Surface
from rqs.objects.volume import Volume
from rqs.tcl.errors import TclError
from rqs.tcl.options import choice_list

# The most specific class first.
TABLES = (
    (Function, widgets_function.table),
    (Volume, lambda cls: widgets_volume.SUBCOMMANDS),
    (MeshSurface, lambda cls: widgets_surface.MESH),
    (SplineSurface, lambda cls: widgets_surface.SPLINE),
    (Surface, lambda cls: widgets_surface.SURFACE),
)


def subcommands(obj):
    """The subcommand table of an object."""
    for cls, table in TABLES:
        if isinstance(obj, cls):
            return table(type(obj))
    raise TypeError(f"no widget subcommands for {type(obj).__name__}")


def widget_command(obj):
    """The command `handle option ?arg ...?` for an object."""
    table = subcommands(obj)
    names = sorted(table)

    def command(interp, argv):
        handle = argv[0]
        if len(argv) < 2:
            raise TclError(f'wrong # args: should be "{handle} option ?arg ...?"')
        method = table.get(argv[1])
        if method is None:
            raise TclError(f'bad option "{argv[1]}": must be {choice_list(names)}')
        return method(obj, handle, argv[2:])
    return translated(command)
