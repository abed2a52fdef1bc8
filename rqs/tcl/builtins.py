"""The built-in commands of a new interpreter, gathered from the command
families (one module each), and the inline compilers of the core commands.

Each family module exposes `COMMANDS = {name: func}` with func(interp,
argv_values); rqs.tcl.interp calls `install` for every new interpreter and
hands INLINE to its compiler.  Command modules never import the
interpreter: it is passed to every command.
"""

from rqs.tcl import (cmd_binary, cmd_clock, cmd_control, cmd_dict, cmd_exec, cmd_file,
                     cmd_format, cmd_info, cmd_io, cmd_list, cmd_namespace, cmd_proc,
                     cmd_regexp, cmd_string, cmd_var, compile_control, compile_vars,
                     mathfunc)

FAMILIES = (cmd_var, cmd_control, cmd_proc, cmd_info, cmd_namespace, cmd_string,
            cmd_format, cmd_binary, cmd_regexp, cmd_list, cmd_dict, cmd_io, cmd_file,
            cmd_exec, cmd_clock)

# commands the compiler may compile inline (rqs.tcl.compile)
INLINE = {name[len("compile_"):]: func
          for module in (compile_vars, compile_control)
          for name, func in vars(module).items() if name.startswith("compile_")}


def install(interp):
    for module in FAMILIES:
        for name, func in module.COMMANDS.items():
            interp.add_command(name if name.startswith("::") else "::" + name, func)
    mathfunc.install(interp)
