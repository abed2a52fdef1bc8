"""What `interp create -safe` takes away (Tcl_MakeSafe, tclInterp.c).

A safe interpreter keeps the language and loses what reaches the machine:
the commands below become hidden (a trusted parent may still call them with
`interp invokehidden`, as Tcl's safe base does for its checked aliases), the
`file` and `encoding` subcommands that touch the file system are hidden as
`tcl:file:NAME` / `tcl:encoding:NAME`, the process environment, the host's
identity in ::tcl_platform and the standard channels are gone.  The lists are
those of tclsh 8.6 (`interp hidden` of a safe interpreter); a command this
interpreter does not have is simply not there to hide.
"""

HIDDEN = ("cd", "encoding", "exec", "exit", "fconfigure", "file", "glob", "load", "open",
          "pwd", "socket", "source", "unload")

# the subcommands tclsh hides one by one (its `file` ensemble keeps the rest)
HIDDEN_SUBCOMMANDS = {
    "file": ("atime", "attributes", "copy", "delete", "dirname", "executable", "exists",
             "extension", "isdirectory", "isfile", "link", "lstat", "mkdir", "mtime",
             "nativename", "normalize", "owned", "readable", "readlink", "rename",
             "rootname", "size", "stat", "tail", "tempfile", "type", "volumes", "writable"),
    "encoding": ("dirs",),
}

# ::tcl_platform keeps these; the rest names the host
PLATFORM_KEPT = ("byteOrder", "engine", "pathSeparator", "platform", "pointerSize",
                 "threaded", "wordSize")

# global variables a safe interpreter does not have
UNSET_VARS = ("env", "errorInfo", "errorCode", "tcl_library", "tcl_pkgPath", "auto_path")


def subcommand(func, ensemble, sub):
    """A hidden `tcl:ENSEMBLE:SUB` command: the ensemble's own SUB."""

    def run(interp, argv):
        return func(interp, [ensemble, sub] + list(argv[1:]))
    return run


def make_safe(interp, hide, add_hidden):
    """Make `interp` safe.  hide(name) moves a global command into the hidden
    table; add_hidden(token, func) adds a hidden command."""
    for name in HIDDEN_SUBCOMMANDS:
        cmd = interp.global_ns.commands.get(name)
        if cmd is not None:
            for sub in HIDDEN_SUBCOMMANDS[name]:
                add_hidden(f"tcl:{name}:{sub}", subcommand(cmd.func, name, sub))
    for name in HIDDEN:
        if name in interp.global_ns.commands:
            hide(name)
    g = interp.global_ns.vars
    for name in UNSET_VARS:
        g.pop(name, None)
    plat = g.get("tcl_platform")
    if plat is not None and plat.arr is not None:
        plat.arr = {k: v for k, v in plat.arr.items() if k in PLATFORM_KEPT}
