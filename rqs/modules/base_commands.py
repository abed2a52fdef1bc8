"""The commands every shell has: load_module and its friends, and Appendix C.1–C.2's.

`install(interp)` registers them without importing numpy: the object
commands (obj_commands.py) load on their first call, and each object handle
they create is then a widget command (widgets.py).
"""

from rqs.modules import loader
from rqs.modules.registration import register_lazily

# The object commands, by the module that defines them in its COMMANDS table.
BASE_COMMANDS = {
    "obj_commands": (
        "objDelete", "objName", "objIsFunction", "objIsVolume", "objIsSurface",
        "fsphere", "fcylinder", "hyperboloid", "ftorus", "fmarschnerlobb",
        "volume", "stype", "slow", "shigh", "sthreshold", "mstats",
        "spline", "splmesh", "splcontrol", "colormap",
        # Additions: mesh files (PLY, OBJ, STL).
        "meshread", "meshwrite",
    ),
}


def install(interp):
    """Register load_module, unload_module, module_info and the C.1–C.2 commands."""
    loader.install(interp)
    register_lazily(interp, "rqs.modules", BASE_COMMANDS)
