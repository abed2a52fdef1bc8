"""RQS objects: functions, volumes, surfaces, datatypes and the handle registry.

`install(interp)` registers the base commands of Appendix C.1–C.2.  It must
not import numpy (start-up stays light, docs/internals.md), so each command
is a small trampoline that imports rqs.objects.commands on its first call.
"""

BASE_COMMANDS = (
    "objDelete", "objName", "objIsFunction", "objIsVolume", "objIsSurface",
    "fsphere", "fcylinder", "hyperboloid", "ftorus", "fmarschnerlobb",
    "volume", "stype", "slow", "shigh", "sthreshold", "mstats",
    "spline", "splmesh", "splcontrol", "colormap",
    # Additions: mesh files (PLY, OBJ, STL).
    "meshread", "meshwrite",
)


def _trampoline(name):
    def command(interp, argv):
        from rqs.objects.commands import COMMANDS

        return COMMANDS[name](interp, argv)

    command.__name__ = name
    return command


def install(interp):
    """Register the C.1–C.2 commands in `interp` (numpy is imported on first use)."""
    for name in BASE_COMMANDS:
        interp.register(name, _trampoline(name))
