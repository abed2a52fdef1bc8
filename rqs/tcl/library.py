"""The commands tclsh's script library gives every interpreter (init.tcl,
parray.tcl, word.tcl), written here in Python: parray, auto_execok,
auto_qualify, auto_load, auto_import, auto_reset, tclLog and the word-boundary helpers
tcl_wordBreakAfter, tcl_wordBreakBefore, tcl_endOfWord,
tcl_startOfNextWord, tcl_startOfPreviousWord.  `install` also sets
::tcl_library (this package's directory: rqs has no script library of
its own) and ::auto_path.

The word helpers read the regular expressions ::tcl_wordchars and
::tcl_nonwordchars (default \\w and \\W), as tclsh's do.
"""

import os
import re

import rqs.tcl.tcl_tm as tcl_tm
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.state import Var
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import make_list, to_index, to_list, to_str

LIBRARY_DIR = os.path.dirname(os.path.abspath(__file__))


def _global(interp, name):
    """The string value of global scalar `name`, or None."""
    c = interp.global_ns.vars.get(name)
    return None if c is None or c.value is None else to_str(c.value)


# ---------------------------------------------------------------- parray

def cmd_parray(interp, argv):
    if len(argv) not in (2, 3):
        raise wrong_args("parray a ?pattern?")
    name = to_str(argv[1])
    cell = interp.find_var(interp.frame, name, False)
    if cell is None or cell.arr is None:
        raise TclError(f'"{name}" isn\'t an array')
    pattern = to_str(argv[2]) if len(argv) == 3 else "*"
    keys = sorted(k for k in cell.arr if string_match(pattern, k))
    width = max((len(k) for k in keys), default=0) + len(name) + 2
    for k in keys:
        interp.call_command(["puts", "stdout",
                             f"{name}({k})".ljust(width) + " = " + to_str(cell.arr[k])])
    return ""


# ---------------------------------------------------------------- auto_*

def _executable(path):
    return os.path.isfile(path) and os.access(path, os.X_OK)


def cmd_auto_execok(interp, argv):
    """The command line that runs program `name` (its path found on PATH), or ""."""
    if len(argv) != 2:
        raise wrong_args("auto_execok name")
    name = to_str(argv[1])
    if not name:
        return ""
    # found paths are remembered in ::auto_execs, as tclsh does
    cache = interp.global_ns.vars.get("auto_execs")
    if cache is None or cache.value is not None:
        cache = interp.global_ns.vars["auto_execs"] = Var()
        cache.ns = interp.global_ns
    if cache.arr is None:
        cache.arr = {}
    if name in cache.arr:
        return cache.arr[name]
    found = ""
    if "/" in name:
        found = make_list([name]) if _executable(name) else ""
    else:
        for d in os.environ.get("PATH", "").split(os.pathsep):
            path = os.path.join(d or ".", name)
            if _executable(path):
                found = make_list([path])
                break
    cache.arr[name] = found
    return found


def qualify(cmd, ns):
    """auto_qualify: the names command `cmd` may have when called from
    namespace `ns`, most specific first."""
    if cmd.startswith("::"):
        tail = cmd.lstrip(":")
        return ["::" + tail] if "::" in tail else [tail]
    ns = "::" + ns.strip(":") if ns.strip(":") else "::"
    if "::" in cmd:
        return ["::" + cmd] if ns == "::" else [f"{ns}::{cmd}", "::" + cmd]
    return [cmd] if ns == "::" else [f"{ns}::{cmd}", cmd]


def cmd_auto_qualify(interp, argv):
    if len(argv) != 3:
        raise wrong_args("auto_qualify cmd namespace")
    return make_list(qualify(to_str(argv[1]), to_str(argv[2])))


def _auto_index(interp):
    c = interp.global_ns.vars.get("auto_index")
    return {} if c is None or c.arr is None else c.arr


def cmd_auto_load(interp, argv):
    """Define command `cmd` from the script ::auto_index holds for it; 1 if
    the command exists then, else 0."""
    if len(argv) not in (2, 3):
        raise wrong_args("auto_load cmd ?namespace?")
    cmd = to_str(argv[1])
    ns = to_str(argv[2]) if len(argv) == 3 else interp.frame.ns.name
    index = _auto_index(interp)
    for name in qualify(cmd, ns):
        script = index.get(name)
        if script is None:
            continue
        interp.eval_in(to_str(script), interp.global_frame)
        if interp.lookup_command("::" + name.lstrip(":")) is not None:
            return 1
    return 0


def cmd_auto_import(interp, argv):
    """Load the ::auto_index commands that `namespace import PATTERN` would see."""
    if len(argv) != 2:
        raise wrong_args("auto_import pattern")
    pattern = to_str(argv[1])
    pattern = "::" + pattern.lstrip(":")
    for name, script in list(_auto_index(interp).items()):
        full = "::" + name.lstrip(":")
        if string_match(pattern, full) and interp.lookup_command(full) is None:
            interp.eval_in(to_str(script), interp.global_frame)
    return ""


def cmd_auto_reset(interp, argv):
    """Forget what the auto_* commands learnt: the ::auto_index commands
    defined so far, ::auto_execs and ::auto_index."""
    if len(argv) != 1:
        raise wrong_args("auto_reset")
    g = interp.global_ns.vars
    for name in list(_auto_index(interp)):
        cmd = interp.lookup_command("::" + name.lstrip(":"))
        if cmd is not None:
            interp.delete_command(cmd)
    g.pop("auto_execs", None)
    g.pop("auto_index", None)
    return ""


def cmd_tclLog(interp, argv):
    """tclLog string: a message on stderr (errors writing it are ignored)."""
    if len(argv) != 2:
        raise wrong_args("tclLog string")
    try:
        interp.call_command(["puts", "stderr", argv[1]])
    except TclError:
        pass
    return ""


# ---------------------------------------------------------------- tclPkgUnknown

# Each pkgIndex.tcl is sourced with $dir its directory, as in tclPkgUnknown's frame.
_SOURCE_INDEX = "{dir file} {source $file}"


def _auto_path(interp):
    c = interp.global_ns.vars.get("auto_path")
    if c is None or c.value is None:
        return None
    return [to_str(d) for d in to_list(c.value)]


def _source_index(interp, directory, path):
    """Source one pkgIndex.tcl; True when it ran (its directory is then done).
    Unreadable files and version conflicts are passed over silently, other
    errors logged with tclLog: the rules of package.tcl's tclPkgUnknown."""
    try:
        interp.call_command(["apply", _SOURCE_INDEX, directory, path])
    except TclError as e:
        if to_str(e.errorcode).startswith("POSIX EACCES"):
            return False
        msg = str(e)
        if "version conflict for package" not in msg:
            interp.call_command(["tclLog", f"error reading package index file {path}: {msg}"])
        return False
    return True


def cmd_tclPkgUnknown(interp, argv):
    """tclPkgUnknown name ?args?: the default `package unknown` handler.  It
    sources the pkgIndex.tcl of each ::auto_path directory (last first) and of
    its subdirectories, once each, and then of the directories the index
    scripts add to ::auto_path (Tcl's library/package.tcl)."""
    if len(argv) < 2:
        raise wrong_args("tclPkgUnknown name ?arg ...?")
    old_path = _auto_path(interp)
    if old_path is None:
        return ""
    use_path = list(old_path)
    seen, done = set(), set()
    safe = to_str(interp.call_command(["interp", "issafe"])) == "1"
    while use_path:
        d = use_path[-1]
        if d in seen:
            use_path.pop()
            continue
        seen.add(d)
        try:
            found = to_list(interp.call_command(
                ["glob", "-directory", d, "-join", "-nocomplain", "*", "pkgIndex.tcl"]))
        except TclError:
            found = []
        for f in map(to_str, found):
            sub = os.path.dirname(f)
            if sub not in done and _source_index(interp, sub, f):
                done.add(sub)
        if d not in done:
            f = os.path.join(d, "pkgIndex.tcl")
            if (safe or os.path.exists(f)) and _source_index(interp, d, f):
                done.add(d)
        use_path.pop()
        # directories the index scripts put on ::auto_path are searched too
        auto_path = _auto_path(interp) or []
        index = 0
        if len(old_path) == len(auto_path):
            for new, old in zip(auto_path, old_path):
                if new != old:
                    break
                index += 1
        for new in auto_path[index:]:
            if new not in seen and new not in use_path:
                use_path.append(new)
        old_path = auto_path
    return ""


# ---------------------------------------------------------------- words

def _word_class(interp):
    """A function telling whether a character is a word character."""
    word = _global(interp, "tcl_wordchars") or r"\w"
    try:
        rx = re.compile(word)
    except re.error:
        rx = re.compile(r"\w")
    return lambda ch: rx.fullmatch(ch) is not None


def _word_args(interp, argv, name):
    if len(argv) != 3:
        raise wrong_args(f"{name} str start")
    s = to_str(argv[1])
    # `end` is the string's length here, as for regexp -start
    return s, to_index(argv[2], len(s) + 1), _word_class(interp)


def _changes(s, is_word, want=None):
    """Positions p where the class of s[p-1] and s[p] differ; with `want`,
    only those where s[p] is (True) or is not (False) a word character."""
    out = []
    prev = None
    for p, ch in enumerate(s):
        w = is_word(ch)
        if p and w != prev and (want is None or w == want):
            out.append(p)
        prev = w
    return out


def _first_after(points, i):
    return next((p for p in points if p > i), -1)


def cmd_tcl_wordBreakAfter(interp, argv):
    s, i, is_word = _word_args(interp, argv, "tcl_wordBreakAfter")
    return _first_after(_changes(s, is_word), i)


def cmd_tcl_wordBreakBefore(interp, argv):
    s, i, is_word = _word_args(interp, argv, "tcl_wordBreakBefore")
    return max((p for p in _changes(s, is_word) if p <= i), default=-1)


def cmd_tcl_endOfWord(interp, argv):
    s, i, is_word = _word_args(interp, argv, "tcl_endOfWord")
    return _first_after(_changes(s, is_word, False), i)


def cmd_tcl_startOfNextWord(interp, argv):
    s, i, is_word = _word_args(interp, argv, "tcl_startOfNextWord")
    return _first_after(_changes(s, is_word, True), i)


def cmd_tcl_startOfPreviousWord(interp, argv):
    s, i, is_word = _word_args(interp, argv, "tcl_startOfPreviousWord")
    starts = _changes(s, is_word, True)
    if s and is_word(s[0]):
        starts.insert(0, 0)
    return max((p for p in starts if p < i), default=-1)


COMMANDS = {
    "parray": cmd_parray, "auto_execok": cmd_auto_execok, "auto_qualify": cmd_auto_qualify,
    "auto_load": cmd_auto_load, "auto_import": cmd_auto_import, "auto_reset": cmd_auto_reset,
    "tclLog": cmd_tclLog, "tclPkgUnknown": cmd_tclPkgUnknown,
    "tcl_wordBreakAfter": cmd_tcl_wordBreakAfter, "tcl_wordBreakBefore": cmd_tcl_wordBreakBefore,
    "tcl_endOfWord": cmd_tcl_endOfWord, "tcl_startOfNextWord": cmd_tcl_startOfNextWord,
    "tcl_startOfPreviousWord": cmd_tcl_startOfPreviousWord,
    **tcl_tm.COMMANDS,      # Tcl modules: tm.tcl's commands
}


def install(interp):
    """The library's variables as tclsh has them at start: ::tcl_library,
    ::auto_path, ::tcl_pkgPath, ::auto_index (the commands come through
    COMMANDS)."""
    g = interp.global_ns.vars
    # init.tcl's: the directories of $env(TCLLIBPATH) (a Tcl list), then the library's
    try:
        lib_path = [to_str(d) for d in to_list(os.environ.get("TCLLIBPATH", ""))]
    except TclError:
        lib_path = []
    auto_path = make_list(lib_path + [LIBRARY_DIR])
    for name, value in (("tcl_library", LIBRARY_DIR), ("auto_path", auto_path),
                        ("tcl_pkgPath", ""), ("auto_index", None)):
        if name not in g:
            cell = g[name] = Var(value)
            cell.ns = interp.global_ns
            if value is None:
                cell.arr = {}       # auto_index is an (empty) array


def info_library(interp, a):
    """`info library`: the value of ::tcl_library (argv after `info library`)."""
    if a:
        raise wrong_args("info library")
    value = _global(interp, "tcl_library")
    if value is None:
        raise TclError("no library has been specified for Tcl",
                       "TCL LOOKUP VARIABLE tcl_library")
    return value
