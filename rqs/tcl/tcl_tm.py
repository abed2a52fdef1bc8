"""Tcl modules (tclsh's library/tm.tcl): `::tcl::tm::path add|remove|list`
(also `::tcl::tm::add`, `remove`, `list`), `::tcl::tm::roots`, and
`::tcl::tm::UnknownHandler`, the first half of tclsh's default `package
unknown` handler: it registers each NAME-VERSION.tm file under the module
paths (a package `a::b` in the subdirectory a/) and passes what it cannot
satisfy on to the next handler (::tclPkgUnknown).

rqs has no installed module tree, so the paths start with the directories
of $env(TCL8_0_TM_PATH) ... $env(TCL8_6_TM_PATH) (and TCL8.x_TM_PATH) only.
"""

import os
import re

from rqs.tcl.cmdargs import unknown_subcommand, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import join_list, make_list, to_list, to_str

_PATTERN = re.compile(r"([^\W\d][:\w]*)-(\d.*)\.tm\Z")   # tm.tcl's pkgpattern
_MAJOR, _MINOR = 8, 6


def _paths(interp):
    paths = interp.assoc.get("rqs.tcl.tm")
    if paths is None:
        paths = interp.assoc["rqs.tcl.tm"] = []
        for minor in range(_MINOR, -1, -1):     # Defaults: newest last added, so first
            for sep in ("_", "."):
                value = os.environ.get(f"TCL{_MAJOR}{sep}{minor}_TM_PATH")
                if value:
                    try:
                        _add(paths, [to_str(p) for p in to_list(value)])
                    except TclError:
                        pass
    return paths


def _add(paths, new):
    """tm::add: each path goes first unless listed; none nests in another."""
    work = list(paths)
    for p in new:
        if p in work:
            continue
        for other in work:
            if string_match(p + "/*", other):
                raise TclError(f"{p} is ancestor of existing module path {other}.")
        for other in work:
            if string_match(other + "/*", p):
                raise TclError(f"{p} is subdirectory of existing module path {other}.")
        work.insert(0, p)
    paths[:] = work


def cmd_add(interp, argv):
    _add(_paths(interp), [to_str(a) for a in argv[1:]])
    return ""


def cmd_remove(interp, argv):
    paths = _paths(interp)
    for a in argv[1:]:
        if to_str(a) in paths:
            paths.remove(to_str(a))
    return ""


def cmd_list(interp, argv):
    if len(argv) != 1:
        raise wrong_args(to_str(argv[0]))
    return make_list(list(_paths(interp)))


def cmd_roots(interp, argv):
    """roots ?path ...?: each root's tcl8/site-tcl and tcl8/8.0 ... 8.6."""
    if len(argv) != 2:
        raise wrong_args("::tcl::tm::roots paths")
    for root in map(to_str, to_list(argv[1])):
        base = os.path.join(root, f"tcl{_MAJOR}")
        new = [os.path.join(base, "site-tcl")] + \
            [os.path.join(base, f"{_MAJOR}.{m}") for m in range(_MINOR + 1)]
        _add(_paths(interp), new)
    return ""


def _issafe(interp):
    return to_str(interp.call_command(["interp", "issafe"])) == "1"


def cmd_unknown_handler(interp, argv):
    """UnknownHandler original name ?requirement ...?"""
    if len(argv) < 3:
        raise wrong_args("::tcl::tm::UnknownHandler original name ?arg ...?")
    original, name, reqs = argv[1], to_str(argv[2]), [to_str(a) for a in argv[3:]]
    paths = list(_paths(interp))
    safe = _issafe(interp)
    satisfied = False
    root = os.path.dirname(name.replace("::", "/"))
    for path in paths:
        where = os.path.join(path, root) if root else path
        if not safe and not os.path.exists(where):
            continue
        strip = len([p for p in path.split("/") if p]) + path.startswith("/")
        try:
            files = [os.path.join(where, f) for f in os.listdir(where) if f.endswith(".tm")]
        except OSError:
            continue
        for f in files:
            parts = ([os.sep] if f.startswith("/") else []) + [p for p in f.split("/") if p]
            m = _PATTERN.match("::".join(parts[strip:]))
            if m is None:
                continue
            pkg, version = m.group(1), m.group(2)
            try:
                interp.call_command(["package", "vcompare", version, "0"])
            except TclError:
                continue
            if to_str(interp.call_command(["package", "ifneeded", pkg, version])) and not safe:
                continue
            script = (join_list(["package", "provide", pkg, version]) + ";" +
                      join_list(["source", "-encoding", "utf-8", f]))
            interp.call_command(["package", "ifneeded", pkg, version, script])
            if pkg == name and to_str(interp.call_command(
                    ["package", "vsatisfies", version, *reqs])) == "1":
                satisfied = True
    if satisfied:
        return ""
    words = list(to_list(original))
    if words:
        interp.eval_in(join_list(words + [name] + reqs), interp.frame)
    return ""


_PATH = {"add": cmd_add, "list": cmd_list, "remove": cmd_remove}


def cmd_path(interp, argv):
    """tcl::tm::path add|list|remove ?path ...?"""
    if len(argv) < 2:
        raise wrong_args("tcl::tm::path subcommand ?arg ...?")
    word = to_str(argv[1])
    hits = [w for w in _PATH if w.startswith(word)] if word else []
    if len(hits) != 1:
        raise unknown_subcommand(word, sorted(_PATH))
    return _PATH[hits[0]](interp, argv[1:])


COMMANDS = {"::tcl::tm::add": cmd_add, "::tcl::tm::remove": cmd_remove,
            "::tcl::tm::list": cmd_list, "::tcl::tm::roots": cmd_roots,
            "::tcl::tm::path": cmd_path, "::tcl::tm::UnknownHandler": cmd_unknown_handler}
