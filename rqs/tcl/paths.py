"""File names as Tcl sees them (cf. tclFileName.c): splitting, joining,
`~` expansion and normalization, for `file`, `glob`, `open`, `exec`."""

import errno
import os

from rqs.tcl.errors import TclError


def path_components(path):
    """The non-empty /-separated parts of a path, as written."""
    return [c for c in path.split("/") if c]


def path_split(path):
    """`file split`: the path's elements ('/' first for absolute paths; a
    later element starting with ~ is written ./~ so it is not a user)."""
    parts = ["/"] if path.startswith("/") else []
    for part in path_components(path):
        if parts and part.startswith("~"):
            part = "./" + part
        parts.append(part)
    return parts


def path_join(elements):
    """`file join`: an absolute element (or one starting with ~) restarts the
    path; separators are collapsed and trailing ones dropped (but a lone
    ~user keeps its slash, as in tclsh); an element "./~x" joined after
    others loses its "./"."""
    absolute = False
    comps = []
    trailing = False
    for element in elements:
        parts = path_components(element)
        if comps and len(parts) > 1 and parts[0] == "." and parts[1].startswith("~"):
            parts = parts[1:]       # "./~x" joined after something is just ~x
        if element.startswith("/"):
            absolute, comps = True, parts
        elif element.startswith("~"):
            absolute, comps = False, parts
        else:
            comps = comps + parts
        if parts:
            trailing = element.endswith("/")
    text = "/".join(comps)
    if not absolute and len(comps) == 1 and comps[0].startswith("~") and trailing:
        text += "/"
    return "/" + text if absolute else text


def _home_of(component):
    """The home directory a ~ or ~user component names (tclsh's error if none)."""
    expanded = os.path.expanduser(component)
    if expanded == component:
        raise TclError(f'user "{component[1:]}" doesn\'t exist')
    return expanded


def path_dirname(path):
    comps = path_components(path)
    absolute = path.startswith("/")
    if len(comps) <= 1:
        if absolute:
            return "/"
        if comps and comps[0].startswith("~"):
            return os.path.dirname(_home_of(comps[0]).rstrip("/")) or "/"
        return "."
    return ("/" if absolute else "") + "/".join(comps[:-1])


def path_tail(path):
    comps = path_components(path)
    if not comps:
        return ""
    if len(comps) == 1 and comps[0].startswith("~") and not path.startswith("/"):
        return os.path.basename(_home_of(comps[0]).rstrip("/"))
    return path_split(path)[-1]


def path_extension(path):
    """The extension of the last element as written ("" after a trailing /)."""
    tail = path[path.rfind("/") + 1:]
    k = tail.rfind(".")
    return tail[k:] if k >= 0 else ""


def path_rootname(path):
    ext = path_extension(path)
    return path[:len(path) - len(ext)] if ext else path


def native_name(path):
    p = native_path(path)
    text = "/".join(path_components(p))
    return "/" + text if p.startswith("/") else text


def native_path(path):
    """The path the OS sees: a leading ~ expanded.  A NUL character is an
    OSError (EINVAL) for the caller to word, as tclsh refuses such a name
    (cutting it there, as a C string would, could open another file)."""
    if "\0" in path:
        raise OSError(errno.EINVAL, "invalid argument", path)
    if path.startswith("~"):
        first, sep, rest = path.partition("/")
        path = _home_of(first) + sep + rest
    try:
        path.encode("utf-8", "surrogateescape")
    except UnicodeEncodeError:
        # a lone surrogate (ED A0 80 in the script): the name is its 3 bytes, as tclsh's
        path = path.encode("utf-8", "surrogatepass").decode("utf-8", "surrogateescape")
    return path


def normalize_path(path):
    if "\0" in path:           # no such file: made absolute, nothing to resolve
        return os.path.abspath(path)
    p = os.path.abspath(native_path(path))
    head, tail = os.path.split(p)
    head = os.path.realpath(head)
    return os.path.join(head, tail) if tail else head
