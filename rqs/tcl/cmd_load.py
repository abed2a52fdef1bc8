"""`load` and `unload` (tclLoad.c): rqs has no C extensions of Tcl to load.

rqs runs no Tcl C code, so no file can be loaded and no package is linked
statically; the commands check their arguments and report each case with
tclsh's message and error code (a missing file and a file that is no shared
library with the dynamic loader's words).  A shared library that does load
under tclsh is refused with a message that says why.  They exist so that
scripts see Tcl's errors, and so that a safe interpreter hides them as
tclsh's does (rqs.tcl.safe.HIDDEN)."""

import re

from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.interp_record import get_interp
from rqs.tcl.values import join_list, to_str

_ELF = b"\x7fELF"


def _split_switches(args, names):
    """The switches before the words (each a unique prefix of `names`, `--`
    ending them) and the words."""
    given = set()
    i = 0
    while i < len(args):
        word = to_str(args[i])
        if not word.startswith("-"):
            break
        opt = get_index(word, names, "option")
        i += 1
        if opt == "--":
            break
        given.add(opt)
    return given, [to_str(a) for a in args[i:]]


def _dl_error(path):
    """What the dynamic loader says of a file it cannot load (dlerror)."""
    try:
        with open(path, "rb") as f:
            head = f.read(64)
    except FileNotFoundError:
        return f"{path}: cannot open shared object file: No such file or directory"
    except IsADirectoryError:
        return f"{path}: cannot read file data: Is a directory"
    except OSError as e:
        return f"{path}: cannot open shared object file: {e.strerror}"
    if len(head) < 52:
        return f"{path}: file too short"
    if not head.startswith(_ELF):
        return f"{path}: invalid ELF header"
    return f"{path}: a C extension of Tcl, which rqs cannot run"


def _guess_package(name):
    """The package name Tcl reads from a file name: the tail's leading
    letters and underscores, after a "lib" prefix."""
    tail = [p for p in name.split("/") if p][-1:] or [""]
    guess = tail[0][3:] if tail[0].startswith("lib") else tail[0]
    return re.match(r"[A-Za-z_]*", guess).group(0)


def _arguments(interp, argv, switches, usage):
    """The switches given, the file name and the package name of a load or
    unload call, its word count and its interp (when named) checked."""
    given, words = _split_switches(argv[1:], switches)
    if not 1 <= len(words) <= 3:
        raise wrong_args(usage)
    if len(words) == 3:
        get_interp(interp, words[2])
    return given, words[0], words[1] if len(words) > 1 else ""


def cmd_load(interp, argv):
    _, name, package = _arguments(interp, argv, ["-global", "-lazy", "--"],
                                  "load ?-global? ?-lazy? ?--? fileName ?packageName? ?interp?")
    if not name and not package:
        raise TclError("must specify either file name or package name",
                       "TCL OPERATION LOAD NOLIBRARY")
    if not name:
        raise TclError(f'package "{package}" isn\'t loaded statically',
                       join_list(["TCL", "OPERATION", "LOAD", "NOTSTATIC"]))
    if not package and not _guess_package(name):
        raise TclError(f"couldn't figure out package name for {name}",
                       "TCL OPERATION LOAD WHATPACKAGE")
    raise TclError(f'couldn\'t load file "{name}": {_dl_error(name)}')


def cmd_unload(interp, argv):
    given, name, package = _arguments(interp, argv, ["-nocomplain", "-keeplibrary", "--"],
                                      "unload ?-switch ...? fileName ?packageName? ?interp?")
    if "-nocomplain" in given:
        return ""
    if not name and not package:
        raise TclError("must specify either file name or package name",
                       "TCL OPERATION UNLOAD NOLIBRARY")
    if not name:
        raise TclError(f'package "{package}" is loaded statically and cannot be unloaded',
                       "TCL OPERATION UNLOAD STATIC")
    raise TclError(f'file "{name}" has never been loaded',
                   "TCL OPERATION UNLOAD NEVERLOADED")


COMMANDS = {"load": cmd_load, "unload": cmd_unload}
