"""The root of the RQS object hierarchy (Appendix C.2).

Every function, volume and surface is an RQSObject.  In the shell each object
is also a widget-style command (as in Tk): `sph0 radius` calls
`obj.widget(interp, ["sph0", "radius"])`.
"""

from rqs.tcl.errors import TclError
from rqs.tcl.options import choice_list


class RQSObject:
    """Base class: `kind` is function/volume/surface, `name` what objName returns."""

    kind = "object"
    name = "object"

    # Widget subcommands: {subcommand: method(interp, handle, args) -> value}.
    # Subclasses fill this in; `widget` dispatches with Tcl's error messages.
    subcommands: dict = {}

    def widget(self, interp, argv):
        handle = argv[0]
        names = sorted(self.subcommands)
        if len(argv) < 2:
            raise TclError(f'wrong # args: should be "{handle} option ?arg ...?"')
        method = self.subcommands.get(argv[1])
        if method is None:
            raise TclError(f'bad option "{argv[1]}": must be {choice_list(names)}')
        return method(self, interp, handle, argv[2:])
