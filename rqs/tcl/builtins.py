"""The built-in commands of a new interpreter, gathered from the command
families (one module each), and the inline compilers of the core commands.

Each family module exposes `COMMANDS = {name: func}` with func(interp,
argv_values); rqs.tcl.interp calls `install` for every new interpreter and
hands INLINE to its compiler.  Command modules never import the
interpreter: it is passed to every command.
"""

import rqs.tcl.cmd_binary as cmd_binary
import rqs.tcl.cmd_clock as cmd_clock
import rqs.tcl.cmd_control as cmd_control
import rqs.tcl.cmd_dict as cmd_dict
import rqs.tcl.cmd_eval as cmd_eval
import rqs.tcl.cmd_exec as cmd_exec
import rqs.tcl.cmd_file as cmd_file
import rqs.tcl.cmd_format as cmd_format
import rqs.tcl.cmd_info as cmd_info
import rqs.tcl.cmd_interp as cmd_interp
import rqs.tcl.cmd_io as cmd_io
import rqs.tcl.cmd_list as cmd_list
import rqs.tcl.cmd_load as cmd_load
import rqs.tcl.cmd_namespace as cmd_namespace
import rqs.tcl.cmd_package as cmd_package
import rqs.tcl.cmd_prefix as cmd_prefix
import rqs.tcl.cmd_proc as cmd_proc
import rqs.tcl.cmd_regexp as cmd_regexp
import rqs.tcl.cmd_string as cmd_string
import rqs.tcl.cmd_timerate as cmd_timerate
import rqs.tcl.cmd_trace as cmd_trace
import rqs.tcl.chan_events as chan_events
import rqs.tcl.cmd_socket as cmd_socket
import rqs.tcl.cmd_var as cmd_var
import rqs.tcl.cmd_zlib as cmd_zlib
import rqs.tcl.compile_control as compile_control
import rqs.tcl.compile_ensemble as compile_ensemble
import rqs.tcl.compile_vars as compile_vars
import rqs.tcl.coroutine as coroutine
import rqs.tcl.ensemble as ensemble
import rqs.tcl.library as library
import rqs.tcl.mathfunc as mathfunc
import rqs.tcl.oo_define as oo_define

FAMILIES = (cmd_var, cmd_control, cmd_proc, cmd_eval, cmd_info, cmd_namespace,
            cmd_string, cmd_format, cmd_binary, cmd_regexp, cmd_list, cmd_dict, cmd_io, cmd_file,
            cmd_exec, cmd_clock, coroutine, cmd_trace, cmd_timerate, cmd_interp, cmd_prefix,
            cmd_package, library, cmd_zlib, chan_events, cmd_socket, cmd_load)

# commands the compiler may compile inline (rqs.tcl.compile)
INLINE = {name[len("compile_"):]: func
          for module in (compile_vars, compile_control, compile_ensemble, cmd_regexp)
          for name, func in vars(module).items() if name.startswith("compile_")}


def install(interp):
    for module in FAMILIES:
        for name, func in module.COMMANDS.items():
            interp.add_command(name if name.startswith("::") else "::" + name, func)
    mathfunc.install(interp)
    ensemble.install(interp)
    library.install(interp)
    oo_define.install(interp)   # TclOO: ::oo::object, ::oo::class, oo::define
