"""What `interp create -safe` takes away (Tcl_MakeSafe, tclInterp.c).

A safe interpreter keeps the language and loses what reaches the machine:
the commands below become hidden (a trusted parent may still call them with
`interp invokehidden`, as Tcl's safe base does for its checked aliases), the
`file` and `encoding` subcommands that touch the file system are hidden as
`tcl:file:NAME` / `tcl:encoding:NAME`, the process environment, the host's
identity in ::tcl_platform and the standard channels are gone.  The lists are
those of tclsh 8.6 (`interp hidden` of a safe interpreter); a command this
interpreter does not have is simply not there to hide.  The names of the
hidden subcommands (`file delete`, `::tcl::file::delete`) stay and refuse, as
in tclsh ("not allowed to invoke subcommand delete of file").
"""

from rqs.tcl.errors import TclError
from rqs.tcl.values import to_str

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

# the procs tclsh defines from its library (init.tcl, parray.tcl, word.tcl), which a
# safe interpreter does not load; auto_execok would probe the file system
LIBRARY_PROCS = ("auto_execok", "auto_import", "auto_load", "auto_qualify", "parray",
                 "tcl_endOfWord", "tcl_startOfNextWord", "tcl_startOfPreviousWord",
                 "tcl_wordBreakAfter", "tcl_wordBreakBefore")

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


def refusal(ensemble, sub):
    """What a hidden subcommand's visible name does in a safe interpreter."""

    def run(interp, argv):
        raise TclError(f"not allowed to invoke subcommand {sub} of {ensemble}",
                       "TCL SAFE SUBCOMMAND")
    return run


def guarded(func, ensemble, hidden, visible):
    """The ensemble command itself: its hidden subcommands (by name or unique
    prefix) are refused, the rest dispatched as before."""

    def run(interp, argv):
        if len(argv) > 1:
            word = to_str(argv[1])
            if word in hidden:
                raise refusal(ensemble, word)(interp, argv)
            hits = [n for n in list(hidden) + list(visible) if n.startswith(word)] \
                if word and word not in visible else []
            if len(hits) == 1 and hits[0] in hidden:
                raise refusal(ensemble, hits[0])(interp, argv)
        return func(interp, argv)
    return run


def make_safe(interp, hide, add_hidden):
    """Make `interp` safe.  hide(name) moves a global command into the hidden
    table; add_hidden(token, func) adds a hidden command."""
    for name, subs in HIDDEN_SUBCOMMANDS.items():
        cmd = interp.global_ns.commands.get(name)
        ns = interp.find_namespace(f"::tcl::{name}", interp.global_ns)
        for sub in subs:
            impl = ns.commands.get(sub) if ns is not None else None
            if impl is not None:
                # the ensemble's implementation command: hidden, its name refuses
                add_hidden(f"tcl:{name}:{sub}", impl.func)
                interp.add_command(f"::tcl::{name}::{sub}", refusal(name, sub))
            elif cmd is not None:
                add_hidden(f"tcl:{name}:{sub}", subcommand(cmd.func, name, sub))
        if cmd is not None:
            visible = [n for n in (ns.commands if ns is not None else ()) if n not in subs]
            interp.add_command(f"::{name}", guarded(cmd.func, name, subs, visible))
    for name in HIDDEN:
        if name in interp.global_ns.commands:
            hide(name)
    for name in LIBRARY_PROCS:
        cmd = interp.global_ns.commands.get(name)
        if cmd is not None:
            interp.delete_command(cmd)
    g = interp.global_ns.vars
    for name in UNSET_VARS:
        g.pop(name, None)
    plat = g.get("tcl_platform")
    if plat is not None and plat.arr is not None:
        plat.arr = {k: v for k, v in plat.arr.items() if k in PLATFORM_KEPT}
