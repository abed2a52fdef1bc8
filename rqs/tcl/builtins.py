"""Register the built-in commands of a new interpreter.

The core commands (rqs.tcl.cmd_core), the math functions and operators
(rqs.tcl.mathfunc), then every library module `rqs.tcl.cmd_*` that exists:
each exposes `COMMANDS = {name: func}` with func(interp, argv_values).
A library module that is not there yet is skipped; an error *inside* one
is not hidden.
"""

import importlib

LIBRARY_MODULES = ("cmd_string", "cmd_list", "cmd_dict", "cmd_io", "cmd_clock")


def _load(name):
    full = "rqs.tcl." + name
    try:
        return importlib.import_module(full)
    except ModuleNotFoundError as e:
        if e.name == full:
            return None
        raise


def install(interp):
    from rqs.tcl import cmd_core, mathfunc
    for name, func in cmd_core.COMMANDS.items():
        interp.add_command("::" + name, func)
    mathfunc.install(interp)
    for modname in LIBRARY_MODULES:
        mod = _load(modname)
        if mod is None:
            continue
        for name, func in mod.COMMANDS.items():
            interp.add_command(name if name.startswith("::") else "::" + name, func)
