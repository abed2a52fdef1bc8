"""I/O and system commands: puts gets read open close flush eof seek tell
fconfigure file glob pwd cd exec chan fcopy pid encoding.

Channels are in rqs.tcl.channels.  Results and error messages follow tclsh
8.6 on Linux (POSIX error texts in lower case, as Tcl_PosixError gives them).
"""

import os
import stat

from .errors import TclError
from .values import to_str, to_list, to_int, to_bool, make_list
from .channels import (channel_table, get_channel, open_file, open_pipeline, posix_message,
                       posix_errorcode, python_encoding, _TRANSLATIONS)
from .cmd_string import string_match, match_prefix, choice_list


def _wrong(usage):
    return TclError(f'wrong # args: should be "{usage}"', "TCL WRONGARGS")


# ---------------------------------------------------------------- channels

def cmd_puts(interp, argv):
    """puts ?-nonewline? ?channelId? string"""
    n = len(argv)
    newline = True
    if n == 2:
        chan_name, text = "stdout", argv[1]
    elif n == 3:
        first = to_str(argv[1])
        if first == "-nonewline":
            newline = False
            chan_name, text = "stdout", argv[2]
        else:
            chan_name, text = first, argv[2]
    elif n == 4:
        first = to_str(argv[1])
        if first == "-nonewline":
            chan_name = to_str(argv[2])
        elif to_str(argv[3]) == "nonewline":
            chan_name = first
        else:
            raise _wrong("puts ?-nonewline? ?channelId? string")
        newline = False
        text = argv[3] if first == "-nonewline" else argv[2]
    else:
        raise _wrong("puts ?-nonewline? ?channelId? string")
    chan = get_channel(interp, chan_name)
    s = to_str(text)
    chan.write(s + "\n" if newline else s)
    return None


def cmd_gets(interp, argv):
    """gets channelId ?varName?"""
    if len(argv) not in (2, 3):
        raise _wrong("gets channelId ?varName?")
    chan = get_channel(interp, to_str(argv[1]))
    line = chan.gets()
    if len(argv) == 3:
        interp.set_value(to_str(argv[2]), "" if line is None else line)
        return -1 if line is None else len(line)
    return "" if line is None else line


def cmd_read(interp, argv):
    """read ?-nonewline? channelId | read channelId numChars"""
    usage = ('wrong # args: should be "read channelId ?numChars?" or '
             '"read ?-nonewline? channelId"')
    args = [to_str(a) for a in argv[1:]]
    nonewline = False
    if args and args[0] == "-nonewline":
        nonewline = True
        args = args[1:]
        if len(args) != 1:
            raise TclError(usage, "TCL WRONGARGS")
    if len(args) not in (1, 2):
        raise TclError(usage, "TCL WRONGARGS")
    chan = get_channel(interp, args[0])
    count = None
    if len(args) == 2:
        try:
            count = to_int(args[1])
        except TclError:
            count = -1
        if count < 0:
            raise TclError(f'expected non-negative integer but got "{args[1]}"',
                           "TCL VALUE NUMBER")
    data = chan.read(count)
    if nonewline and data.endswith("\n"):
        data = data[:-1]
    return data


def cmd_open(interp, argv):
    """open fileName ?access? ?permissions?"""
    if len(argv) not in (2, 3, 4):
        raise _wrong("open fileName ?access? ?permissions?")
    path = to_str(argv[1])
    access = to_str(argv[2]) if len(argv) > 2 else "r"
    perms = to_int(argv[3]) if len(argv) > 3 else 0o666
    if path.startswith("|"):
        return open_pipeline(interp, _str_list(path[1:]), access, _str_list)
    return open_file(interp, _native(path), access, perms, _str_list)


def _str_list(v):
    return [to_str(x) for x in to_list(v)]


def cmd_close(interp, argv):
    """close channelId ?direction?"""
    if len(argv) not in (2, 3):
        raise _wrong("close channelId ?direction?")
    name = to_str(argv[1])
    table = channel_table(interp)
    chan = table.get(name)
    if len(argv) == 3:
        side = match_prefix(to_str(argv[2]), ["read", "write"], "direction")
        attr = "readable" if side == "read" else "writable"
        if not (chan.readable and chan.writable):
            if getattr(chan, attr):
                pass            # closing the only side closes the channel
            else:
                raise TclError(f"Half-close of {side}-side not possible, side not "
                               "opened or already closed")
        else:
            if hasattr(chan, "close_side"):
                chan.close_side(side)
            else:
                if side == "write":
                    chan.flush()
                setattr(chan, attr, False)
            return None
    table.remove(name)
    try:
        chan.close()
    except OSError as e:
        raise TclError(f'error closing "{name}": {posix_message(e)}', posix_errorcode(e))
    return None


def cmd_flush(interp, argv):
    """flush channelId"""
    if len(argv) != 2:
        raise _wrong("flush channelId")
    chan = get_channel(interp, to_str(argv[1]))
    if not chan.writable:
        raise TclError(f'channel "{chan.name}" wasn\'t opened for writing')
    chan.flush()
    return None


def cmd_eof(interp, argv):
    """eof channelId"""
    if len(argv) != 2:
        raise _wrong("eof channelId")
    return 1 if get_channel(interp, to_str(argv[1])).eof() else 0


def cmd_seek(interp, argv):
    """seek channelId offset ?origin?"""
    if len(argv) not in (3, 4):
        raise _wrong("seek channelId offset ?origin?")
    chan = get_channel(interp, to_str(argv[1]))
    offset = to_int(argv[2])
    origin = "start"
    if len(argv) == 4:
        origin = match_prefix(to_str(argv[3]), ["start", "current", "end"], "origin")
    chan.seek(offset, origin)
    return None


def cmd_tell(interp, argv):
    """tell channelId"""
    if len(argv) != 2:
        raise _wrong("tell channelId")
    return get_channel(interp, to_str(argv[1])).tell()


_FCONFIG_OPTIONS = ["-blocking", "-buffering", "-buffersize", "-encoding", "-eofchar",
                    "-translation"]


def _fconfigure_get(chan, opt):
    if opt == "-blocking":
        return 1 if chan.blocking else 0
    if opt == "-buffering":
        return chan.buffering
    if opt == "-buffersize":
        return chan.buffersize
    if opt == "-encoding":
        return chan.encoding
    if opt == "-eofchar":
        v = chan.eofchar_value()
        return make_list(v) if isinstance(v, list) else v
    v = chan.translation_value()
    return make_list(v) if isinstance(v, list) else v


def _fconfigure_set(chan, opt, value):
    s = to_str(value)
    if opt == "-blocking":
        chan.blocking = to_bool(value)
    elif opt == "-buffering":
        if s not in ("full", "line", "none"):
            raise TclError("bad value for -buffering: must be one of full, line, or none")
        chan.buffering = s
    elif opt == "-buffersize":
        size = to_int(value)
        if 1 <= size <= 1 << 20:
            chan.buffersize = size
    elif opt == "-encoding":
        if s == "":
            s = "binary"
        python_encoding(s)
        chan.encoding = s
        chan.decoder = None
    elif opt == "-eofchar":
        items = _str_list(value)
        chan.eofchar = items[0] if items else ""
    else:
        items = _str_list(value)
        if len(items) not in (1, 2):
            raise TclError("bad value for -translation: must be a one or two element list")
        for t in items:
            if t not in _TRANSLATIONS:
                raise TclError("bad value for -translation: must be one of auto, binary, "
                               "cr, lf, crlf, or platform")
        items = ["lf" if t == "platform" else t for t in items]
        tin, tout = items[0], items[-1]
        if tout == "auto":
            tout = "lf"
        if "binary" in items:
            chan.encoding = "binary"
        if chan.readable:
            chan.in_translation = tin
        if chan.writable:
            chan.out_translation = "lf" if tout == "binary" else tout
        if chan.readable and tin == "binary":
            chan.in_translation = "lf"
    return None


def cmd_fconfigure(interp, argv):
    """fconfigure channelId ?-option? ?-option value ...?"""
    if len(argv) < 2:
        raise _wrong("fconfigure channelId ?-option value ...?")
    chan = get_channel(interp, to_str(argv[1]))
    if len(argv) == 2:
        out = []
        for opt in _FCONFIG_OPTIONS:
            out += [opt, _fconfigure_get(chan, opt)]
        return make_list(out)
    if len(argv) == 3:
        return _fconfigure_get(chan, _fconfig_option(to_str(argv[2])))
    if len(argv) % 2:
        raise TclError(f'value for "{to_str(argv[-1])}" missing')
    for k in range(2, len(argv), 2):
        _fconfigure_set(chan, _fconfig_option(to_str(argv[k])), argv[k + 1])
    return None


def _fconfig_option(word):
    if word in _FCONFIG_OPTIONS:
        return word
    hits = [o for o in _FCONFIG_OPTIONS if o.startswith(word)] if len(word) > 1 else []
    if len(hits) == 1:
        return hits[0]
    raise TclError(f'bad option "{word}": should be one of -blocking, -buffering, '
                   "-buffersize, -encoding, -eofchar, or -translation")


# ---------------------------------------------------------------- paths

def _components(path):
    """The non-empty /-separated parts of a path, as written."""
    return [c for c in path.split("/") if c]


def path_split(path):
    """`file split`: the path's elements ('/' first for absolute paths; a
    later element starting with ~ is written ./~ so it is not a user)."""
    parts = ["/"] if path.startswith("/") else []
    for part in _components(path):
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
        parts = _components(element)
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
    comps = _components(path)
    absolute = path.startswith("/")
    if len(comps) <= 1:
        if absolute:
            return "/"
        if comps and comps[0].startswith("~"):
            return os.path.dirname(_home_of(comps[0]).rstrip("/")) or "/"
        return "."
    return ("/" if absolute else "") + "/".join(comps[:-1])


def path_tail(path):
    comps = _components(path)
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


def _nativename(path):
    p = _native(path)
    text = "/".join(_components(p))
    return "/" + text if p.startswith("/") else text


def _native(path):
    """The path the OS sees: a leading ~ expanded; like a C string, it ends
    at a NUL character."""
    if "\0" in path:
        path = path[:path.index("\0")]
    if path.startswith("~"):
        first, sep, rest = path.partition("/")
        return _home_of(first) + sep + rest
    return path


def _normalize(path):
    p = os.path.abspath(_native(path))
    head, tail = os.path.split(p)
    head = os.path.realpath(head)
    return os.path.join(head, tail) if tail else head


def _stat(path, name, follow=True):
    try:
        return os.stat(_native(path)) if follow else os.lstat(_native(path))
    except OSError as e:
        raise TclError(f'could not read "{name}": {posix_message(e)}', posix_errorcode(e))


def _file_type(mode):
    if stat.S_ISREG(mode):
        return "file"
    if stat.S_ISDIR(mode):
        return "directory"
    if stat.S_ISLNK(mode):
        return "link"
    if stat.S_ISCHR(mode):
        return "characterSpecial"
    if stat.S_ISBLK(mode):
        return "blockSpecial"
    if stat.S_ISFIFO(mode):
        return "fifo"
    return "socket"


def _delete(path, force):
    native = _native(path)
    try:
        st = os.lstat(native)
    except FileNotFoundError:
        return
    except OSError as e:
        raise TclError(f'error deleting "{path}": {posix_message(e)}', posix_errorcode(e))
    try:
        if stat.S_ISDIR(st.st_mode):
            if force:
                import shutil
                shutil.rmtree(native)
            else:
                os.rmdir(native)
        else:
            os.unlink(native)
    except OSError as e:
        raise TclError(f'error deleting "{path}": {posix_message(e)}', posix_errorcode(e))


def _copy_or_rename(argv, name):
    import shutil
    args = [to_str(a) for a in argv[2:]]
    force = False
    while args and args[0].startswith("-"):
        if args[0] == "-force":
            force = True
        elif args[0] == "--":
            args = args[1:]
            break
        else:
            raise TclError(f'bad option "{args[0]}": must be -force or --',
                           f"TCL LOOKUP INDEX option {args[0]}")
        args = args[1:]
    if len(args) < 2:
        raise _wrong(f"file {name} ?-option value ...? source ?source ...? target")
    *sources, target = args
    verb = "copying" if name == "copy" else "renaming"
    target_native = _native(target)
    into_dir = os.path.isdir(target_native)
    if len(sources) > 1 and not into_dir:
        raise TclError(f'error {verb}: target "{target}" is not a directory')
    for src in sources:
        src_native = _native(src)
        dest = os.path.join(target_native, os.path.basename(src_native.rstrip("/"))) \
            if into_dir else target_native
        shown = path_join([target, path_tail(src)]) if into_dir else target
        if not os.path.lexists(src_native):
            raise TclError(f'error {verb} "{src}": no such file or directory',
                           "POSIX ENOENT {no such file or directory}")
        if os.path.lexists(dest) and not force:
            raise TclError(f'error {verb} "{src}" to "{shown}": file already exists',
                           "POSIX EEXIST {file already exists}")
        try:
            if os.path.lexists(dest) and force and os.path.isdir(dest) and \
                    not os.path.isdir(src_native):
                raise IsADirectoryError(21, "is a directory")
            if name == "rename":
                os.replace(src_native, dest)
            elif os.path.isdir(src_native):
                shutil.copytree(src_native, dest, symlinks=True, dirs_exist_ok=force)
            else:
                shutil.copy2(src_native, dest, follow_symlinks=False)
        except OSError as e:
            raise TclError(f'error {verb} "{src}" to "{shown}": {posix_message(e)}',
                           posix_errorcode(e))
    return None


def _file_one(usage, fn):
    def sub(interp, argv):
        if len(argv) != 3:
            raise _wrong(usage)
        return fn(to_str(argv[2]))
    return sub


def _exists(p):
    return 1 if os.path.exists(_native(p)) else 0


def _file_mkdir(interp, argv):
    for a in argv[2:]:
        p = to_str(a)
        native = _native(p)
        if os.path.exists(native) and not os.path.isdir(native):
            raise TclError(f'can\'t create directory "{p}": file already exists',
                           "POSIX EEXIST {file already exists}")
        # create each missing component, naming the one that fails as tclsh does
        parts = path_split(p)
        for k in range(1, len(parts) + 1):
            step = path_join(parts[:k])
            if os.path.isdir(_native(step)):
                continue
            try:
                os.mkdir(_native(step))
            except FileExistsError:
                if not os.path.isdir(_native(step)):
                    raise TclError(f'can\'t create directory "{step}": file already exists',
                                   "POSIX EEXIST {file already exists}")
            except OSError as e:
                raise TclError(f'can\'t create directory "{step}": {posix_message(e)}',
                               posix_errorcode(e))
    return None


def _file_delete(interp, argv):
    args = [to_str(a) for a in argv[2:]]
    force = False
    while args and args[0].startswith("-"):
        if args[0] == "-force":
            force = True
        elif args[0] == "--":
            args = args[1:]
            break
        else:
            raise TclError(f'bad option "{args[0]}": must be -force or --',
                           f"TCL LOOKUP INDEX option {args[0]}")
        args = args[1:]
    for p in args:
        _delete(p, force)
    return None


def _file_time(which):
    def sub(interp, argv):
        if len(argv) not in (3, 4):
            raise _wrong(f"file {which} name ?time?")
        p = to_str(argv[2])
        if len(argv) == 4:
            t = to_int(argv[3])
            st = _stat(p, p)
            times = (t, st.st_mtime) if which == "atime" else (st.st_atime, t)
            os.utime(_native(p), times)
            return t
        st = _stat(p, p)
        return int(st.st_atime if which == "atime" else st.st_mtime)
    return sub


def _file_stat(follow):
    def sub(interp, argv):
        name = "stat" if follow else "lstat"
        if len(argv) != 4:
            raise _wrong(f"file {name} name varName")
        p = to_str(argv[2])
        st = _stat(p, p, follow)
        var = to_str(argv[3])
        fields = {"atime": int(st.st_atime), "blksize": st.st_blksize,
                  "blocks": st.st_blocks, "ctime": int(st.st_ctime), "dev": st.st_dev,
                  "gid": st.st_gid, "ino": st.st_ino, "mode": st.st_mode,
                  "mtime": int(st.st_mtime), "nlink": st.st_nlink, "size": st.st_size,
                  "type": _file_type(st.st_mode), "uid": st.st_uid}
        for key, value in fields.items():
            interp.set_value(f"{var}({key})", value)
        return None
    return sub


def _file_type_cmd(p):
    return _file_type(_stat(p, p, follow=False).st_mode)


def _file_size(p):
    return _stat(p, p).st_size


def _file_join(interp, argv):
    if len(argv) < 3:
        raise _wrong("file join name ?name ...?")
    return path_join([to_str(a) for a in argv[2:]])


def _file_pathtype(p):
    return "absolute" if p.startswith("/") or p.startswith("~") else "relative"


def _file_readlink(p):
    try:
        return os.readlink(_native(p))
    except OSError as e:
        raise TclError(f'could not read link "{p}": {posix_message(e)}', posix_errorcode(e))


def _file_link(interp, argv):
    args = [to_str(a) for a in argv[2:]]
    kind = None
    if args and args[0] in ("-symbolic", "-hard"):
        kind = args.pop(0)
    if len(args) == 1:
        return _file_readlink(args[0])
    if len(args) != 2:
        raise _wrong("file link ?-linktype? linkname ?target?")
    link, target = args
    try:
        if kind == "-hard":
            os.link(_native(target), _native(link))
        else:
            os.symlink(target, _native(link))
    except OSError as e:
        raise TclError(f'could not create new link "{link}" pointing to "{target}": '
                       f"{posix_message(e)}", posix_errorcode(e))
    return target


def _file_attributes(interp, argv):
    if len(argv) < 3:
        raise _wrong("file attributes name ?-option? ?value? ?-option value ...?")
    p = to_str(argv[2])
    st = _stat(p, p)
    import grp
    import pwd
    try:
        group = grp.getgrgid(st.st_gid).gr_name
    except KeyError:
        group = str(st.st_gid)
    try:
        owner = pwd.getpwuid(st.st_uid).pw_name
    except KeyError:
        owner = str(st.st_uid)
    attrs = {"-group": group, "-owner": owner,
             "-permissions": "%05o" % stat.S_IMODE(st.st_mode)}
    if len(argv) == 3:
        return make_list([x for kv in attrs.items() for x in kv])
    if len(argv) == 4:
        opt = match_prefix(to_str(argv[3]), list(attrs), "option")
        return attrs[opt]
    for k in range(3, len(argv) - 1, 2):
        opt = match_prefix(to_str(argv[k]), list(attrs), "option")
        value = to_str(argv[k + 1])
        if opt == "-permissions":
            os.chmod(_native(p), int(value, 8) if value.isdigit() else to_int(value))
        else:
            raise TclError(f"setting {opt} is not supported by rqs")
    return None


def _file_tempfile(interp, argv):
    if len(argv) > 4:
        raise _wrong("file tempfile ?varName? ?template?")
    import tempfile
    fd, path = tempfile.mkstemp(prefix="tcl_")
    os.close(fd)
    name = open_file(interp, path, "w+", 0o600, _str_list)
    if len(argv) >= 3:
        interp.set_value(to_str(argv[2]), path)
    return name


def _file_channels(interp, argv):
    if len(argv) > 3:
        raise _wrong("file channels ?pattern?")
    names = list(channel_table(interp).channels)
    if len(argv) == 3:
        pat = to_str(argv[2])
        names = [n for n in names if string_match(pat, n)]
    return make_list(names)


def _file_access(mode):
    return lambda p: 1 if os.access(_native(p), mode) else 0


def _file_owned(p):
    try:
        return 1 if os.stat(_native(p)).st_uid == os.geteuid() else 0
    except OSError:
        return 0


_FILE_SUBCOMMANDS = {
    "atime": _file_time("atime"),
    "attributes": _file_attributes,
    "channels": _file_channels,
    "copy": lambda interp, argv: _copy_or_rename(argv, "copy"),
    "delete": _file_delete,
    "dirname": _file_one("file dirname name", path_dirname),
    "executable": _file_one("file executable name", _file_access(os.X_OK)),
    "exists": _file_one("file exists name", _exists),
    "extension": _file_one("file extension name", path_extension),
    "isdirectory": _file_one("file isdirectory name",
                             lambda p: 1 if os.path.isdir(_native(p)) else 0),
    "isfile": _file_one("file isfile name", lambda p: 1 if os.path.isfile(_native(p)) else 0),
    "join": _file_join,
    "link": _file_link,
    "lstat": _file_stat(False),
    "mkdir": _file_mkdir,
    "mtime": _file_time("mtime"),
    "nativename": _file_one("file nativename name", _nativename),
    "normalize": _file_one("file normalize name", _normalize),
    "owned": _file_one("file owned name", _file_owned),
    "pathtype": _file_one("file pathtype name", _file_pathtype),
    "readable": _file_one("file readable name", _file_access(os.R_OK)),
    "readlink": _file_one("file readlink name", _file_readlink),
    "rename": lambda interp, argv: _copy_or_rename(argv, "rename"),
    "rootname": _file_one("file rootname name", path_rootname),
    "separator": lambda interp, argv: "/",
    "size": _file_one("file size name", _file_size),
    "split": _file_one("file split name", lambda p: make_list(path_split(p))),
    "stat": _file_stat(True),
    "system": lambda interp, argv: make_list(["native"]),
    "tail": _file_one("file tail name", path_tail),
    "tempfile": _file_tempfile,
    "type": _file_one("file type name", _file_type_cmd),
    "volumes": lambda interp, argv: "/",
    "writable": _file_one("file writable name", _file_access(os.W_OK)),
}
_FILE_NAMES = sorted(_FILE_SUBCOMMANDS)


def cmd_file(interp, argv):
    """file subcommand ?arg ...?"""
    if len(argv) < 2:
        raise _wrong("file subcommand ?arg ...?")
    name = to_str(argv[1])
    func = _FILE_SUBCOMMANDS.get(name)
    if func is None:
        hits = [n for n in _FILE_NAMES if n.startswith(name)] if name else []
        if len(hits) != 1:
            raise TclError(f'unknown or ambiguous subcommand "{name}": must be '
                           f"{choice_list(_FILE_NAMES)}",
                           f"TCL LOOKUP SUBCOMMAND {name}")
        func = _FILE_SUBCOMMANDS[hits[0]]
    return func(interp, argv)


# ---------------------------------------------------------------- glob

def _expand_braces(pattern):
    """Expand the first {a,b} group of a glob pattern, recursively."""
    depth = 0
    start = -1
    i = 0
    while i < len(pattern):
        c = pattern[i]
        if c == "\\":
            i += 2
            continue
        if c == "{":
            if depth == 0:
                start = i
            depth += 1
        elif c == "}" and depth:
            depth -= 1
            if depth == 0:
                body = pattern[start + 1:i]
                alts, d, last = [], 0, 0
                for k, ch in enumerate(body):
                    if ch == "{":
                        d += 1
                    elif ch == "}":
                        d -= 1
                    elif ch == "," and d == 0:
                        alts.append(body[last:k])
                        last = k + 1
                alts.append(body[last:])
                out = []
                for alt in alts:
                    out += _expand_braces(pattern[:start] + alt + pattern[i + 1:])
                return out
        i += 1
    if depth:
        raise TclError("unmatched open-brace in file name")
    return [pattern]


_GLOB_SPECIAL = set("*?[\\")


def _glob_unescape(s):
    out = []
    i = 0
    while i < len(s):
        if s[i] == "\\" and i + 1 < len(s):
            i += 1
        out.append(s[i])
        i += 1
    return "".join(out)


def _type_ok(path, types):
    if not types:
        return True
    try:
        st = os.lstat(path)
    except OSError:
        return False
    mode = st.st_mode
    if stat.S_ISLNK(mode):
        # other types apply to what the link points to
        try:
            mode = os.stat(path).st_mode
        except OSError:
            pass
    kinds = {"f": stat.S_ISREG, "d": stat.S_ISDIR, "l": lambda m: stat.S_ISLNK(st.st_mode),
             "p": stat.S_ISFIFO, "s": stat.S_ISSOCK, "b": stat.S_ISBLK, "c": stat.S_ISCHR}
    type_kinds = [t for t in types if t in kinds]
    perms = [t for t in types if t in ("r", "w", "x")]
    if type_kinds and not any(kinds[t](mode) for t in type_kinds):
        return False
    for p in perms:
        if not os.access(path, {"r": os.R_OK, "w": os.W_OK, "x": os.X_OK}[p]):
            return False
    if "hidden" in types and not os.path.basename(path).startswith("."):
        return False
    return True


def _glob_one(base, pattern, types):
    """Matches of one brace-free pattern, relative to directory `base`
    ('' for the current directory); results keep the pattern's form
    (a trailing "/" asks for directories and is kept, as in tclsh)."""
    if pattern == "":
        return ["."] if not base else []
    if pattern.endswith("/") and pattern.strip("/"):
        stripped = pattern.rstrip("/")
        found = _glob_one(base, stripped, types)
        if not any(c in _GLOB_SPECIAL for c in stripped.rsplit("/", 1)[-1]):
            return [f + "/" for f in found]     # a literal name is only checked to exist
        return [f + "/" for f in found
                if os.path.isdir(os.path.join(base, f) if base and not f.startswith("/") else f)]
    absolute = pattern.startswith("/")
    parts = [p for p in pattern.split("/") if p]
    prefix = "/" if absolute else ""
    results = [prefix]
    for k, part in enumerate(parts):
        last = k == len(parts) - 1
        next_results = []
        for cur in results:
            cur_native = os.path.join(base, cur) if base and not absolute else cur
            if not any(c in _GLOB_SPECIAL for c in part):
                cand = cur + part if (cur == "" or cur.endswith("/")) else cur + "/" + part
                cand_native = os.path.join(base, cand) if base and not absolute else cand
                if last or os.path.isdir(_native(cand_native) or "."):
                    if not last or os.path.lexists(_native(cand_native)):
                        next_results.append(cand)
                continue
            try:
                names = os.listdir(_native(cur_native) or ".")
            except OSError:
                continue
            if part.startswith("."):
                names += [".", ".."]
            hidden_ok = part.startswith(".") or (last and "hidden" in types)
            for name in names:
                if name.startswith(".") and not hidden_ok:
                    continue
                if not string_match(part, name):
                    continue
                cand = cur + name if (cur == "" or cur.endswith("/")) else cur + "/" + name
                cand_native = os.path.join(base, cand) if base and not absolute else cand
                if not last and not os.path.isdir(cand_native):
                    continue
                next_results.append(cand)
        results = next_results
    if not parts:
        results = [prefix] if prefix else []
    out = []
    for r in results:
        native = os.path.join(base, r) if base and not absolute else r
        if _type_ok(_native(native) or ".", types):
            out.append(r)
    return out


_GLOB_OPTIONS = ["-directory", "-join", "-nocomplain", "-path", "-tails", "-types", "--"]


def cmd_glob(interp, argv):
    """glob ?switches? ?pattern ...?"""
    args = list(argv[1:])
    directory = path_prefix = None
    nocomplain = tails = join = False
    types = []
    while args:
        word = to_str(args[0])
        if not word.startswith("-"):
            break
        opt = match_prefix(word, _GLOB_OPTIONS, "option")
        args.pop(0)
        if opt == "--":
            break
        if opt in ("-directory", "-path", "-types"):
            if not args:
                raise TclError(f'missing argument to "{opt}"')
            value = args.pop(0)
            if opt == "-directory":
                directory = to_str(value)
            elif opt == "-path":
                path_prefix = to_str(value)
            else:
                types = _str_list(value)
        elif opt == "-nocomplain":
            nocomplain = True
        elif opt == "-tails":
            tails = True
        else:
            join = True
    if tails and directory is None and path_prefix is None:
        raise TclError('"-tails" must be used with either "-directory" or "-path"',
                       "TCL OPERATION GLOB BADOPTIONCOMBINATION")
    patterns = [to_str(a) for a in args]
    if join:
        # -join puts a separator after each non-empty part, as tclsh joins
        joined = ""
        for part in patterns:
            if joined and not joined.endswith("/"):
                joined += "/"
            joined += part
        patterns = [joined] if patterns else []
    results = []
    for pattern in patterns:
        for expanded in _expand_braces(pattern):
            if path_prefix is not None:
                head = path_dirname(path_prefix)
                base_dir = "" if head == "." and not path_prefix.startswith(".") else head
                tail_pat = _glob_escape(path_tail(path_prefix)) + expanded
                found = _glob_one(_native(base_dir), tail_pat, types)
                for f in found:
                    results.append(f if tails else path_join([base_dir, f]) if base_dir else f)
            elif directory is not None:
                found = _glob_one(_native(directory), expanded, types)
                for f in found:
                    results.append(f if tails else path_join([directory, f]))
            else:
                expanded = _native(expanded) if expanded.startswith("~") else expanded
                results += _glob_one("", expanded, types)
    if not results and not nocomplain:
        if len(patterns) == 1:
            raise TclError(f'no files matched glob pattern "{patterns[0]}"',
                           "TCL OPERATION GLOB NOMATCH")
        raise TclError(f'no files matched glob patterns "{" ".join(patterns)}"',
                       "TCL OPERATION GLOB NOMATCH")
    return make_list(results)


def _glob_escape(s):
    return "".join("\\" + c if c in "*?[]{}\\" else c for c in s)


# ---------------------------------------------------------------- directories

def cmd_pwd(interp, argv):
    """pwd"""
    if len(argv) != 1:
        raise _wrong("pwd")
    try:
        return os.getcwd()
    except OSError as e:
        raise TclError(f"error getting working directory name: {posix_message(e)}",
                       posix_errorcode(e))


def cmd_cd(interp, argv):
    """cd ?dirName?"""
    if len(argv) > 2:
        raise _wrong("cd ?dirName?")
    target = to_str(argv[1]) if len(argv) == 2 else os.path.expanduser("~")
    try:
        os.chdir(_native(target))
    except OSError as e:
        raise TclError(f'couldn\'t change working directory to "{target}": '
                       f"{posix_message(e)}", posix_errorcode(e))
    return None


# ---------------------------------------------------------------- exec

def _redirect_file(interp, word, mode):
    try:
        return open(_native(word), mode)
    except OSError as e:
        raise TclError(f'couldn\'t {"read" if "r" in mode else "write"} file "{word}": '
                       f"{posix_message(e)}", posix_errorcode(e))


def cmd_exec(interp, argv):
    """exec ?-ignorestderr? ?-keepnewline? ?--? arg ?arg ...?

    Supports pipelines (|, |&), input redirection (< file, << value, <@ chan),
    output redirection (> >> 2> 2>> >& >>& 2>@1 >@ chan) and a trailing &.
    """
    args = [to_str(a) for a in argv[1:]]
    ignorestderr = keepnewline = False
    while args and args[0].startswith("-"):
        if args[0] == "-ignorestderr":
            ignorestderr = True
        elif args[0] == "-keepnewline":
            keepnewline = True
        elif args[0] == "--":
            args.pop(0)
            break
        else:
            raise TclError(f'bad option "{args[0]}": must be -ignorestderr, -keepnewline, or --')
        args.pop(0)
    if not args:
        raise _wrong("exec ?-option ...? arg ?arg ...?")
    background = False
    if args[-1] == "&":
        background = True
        args.pop()
    commands = [[]]
    stdin_data = None
    stdin_file = stdout_file = stderr_file = None
    stderr_to_stdout = False
    pipe_stderr = []
    opened = []
    i = 0
    try:
        while i < len(args):
            w = args[i]

            def operand(prefix):
                nonlocal i
                rest = w[len(prefix):]
                if rest:
                    return rest
                i += 1
                if i >= len(args):
                    raise TclError(f'can\'t specify "{prefix}" as last word in command')
                return args[i]
            if w in ("|", "|&"):
                if not commands[-1]:
                    raise TclError("illegal use of | or |& in command")
                pipe_stderr.append(w == "|&")
                commands.append([])
            elif w.startswith("<<"):
                stdin_data = operand("<<").encode()
            elif w.startswith("<@"):
                chan = get_channel(interp, operand("<@"))
                stdin_data = chan.read().encode()
            elif w.startswith("<"):
                stdin_file = _redirect_file(interp, operand("<"), "rb")
                opened.append(stdin_file)
            elif w == "2>@1":
                stderr_to_stdout = True
            elif w.startswith("2>>"):
                stderr_file = _redirect_file(interp, operand("2>>"), "ab")
                opened.append(stderr_file)
            elif w.startswith("2>@"):
                target = operand("2>@")
                get_channel(interp, target)
                if target != "stderr":
                    raise TclError("rqs exec: 2>@ supports only stderr and 1")
                ignorestderr = True
            elif w.startswith("2>"):
                stderr_file = _redirect_file(interp, operand("2>"), "wb")
                opened.append(stderr_file)
            elif w.startswith(">>&"):
                stdout_file = _redirect_file(interp, operand(">>&"), "ab")
                opened.append(stdout_file)
                stderr_to_stdout = True
            elif w.startswith(">&"):
                stdout_file = _redirect_file(interp, operand(">&"), "wb")
                opened.append(stdout_file)
                stderr_to_stdout = True
            elif w.startswith(">>"):
                stdout_file = _redirect_file(interp, operand(">>"), "ab")
                opened.append(stdout_file)
            elif w.startswith(">@"):
                chan_name = operand(">@")
                stdout_file = ("chan", get_channel(interp, chan_name))
            elif w.startswith(">"):
                stdout_file = _redirect_file(interp, operand(">"), "wb")
                opened.append(stdout_file)
            else:
                commands[-1].append(w)
            i += 1
        if not commands[-1]:
            raise TclError("illegal use of | or |& in command")
        return _run_pipeline(interp, commands, pipe_stderr, stdin_data, stdin_file,
                             stdout_file, stderr_file, stderr_to_stdout, background,
                             ignorestderr, keepnewline)
    finally:
        for f in opened:
            f.close()


def _run_pipeline(interp, commands, pipe_stderr, stdin_data, stdin_file, stdout_file,
                  stderr_file, stderr_to_stdout, background, ignorestderr, keepnewline):
    import subprocess
    procs = []
    prev = stdin_file if stdin_file is not None else (
        subprocess.PIPE if stdin_data is not None else None)
    chan_out = None
    if isinstance(stdout_file, tuple):
        chan_out = stdout_file[1]
        stdout_file = None
    for k, words in enumerate(commands):
        last = k == len(commands) - 1
        if last:
            out = stdout_file if stdout_file is not None else subprocess.PIPE
            err = subprocess.STDOUT if stderr_to_stdout else (
                stderr_file if stderr_file is not None else subprocess.PIPE)
        else:
            out = subprocess.PIPE
            err = subprocess.STDOUT if pipe_stderr[k] else subprocess.PIPE
        if background and last and stdout_file is None:
            out = None
        try:
            p = subprocess.Popen(words, stdin=prev, stdout=out, stderr=err)
        except OSError as e:
            for q in procs:
                q.kill()
            raise TclError(f'couldn\'t execute "{words[0]}": {posix_message(e)}',
                           posix_errorcode(e))
        if procs and procs[-1].stdout is not None:
            procs[-1].stdout.close()
        procs.append(p)
        prev = p.stdout
    last = procs[-1]
    feed = None
    if stdin_data is not None and procs[0].stdin is not None:
        if len(procs) == 1 and not background:
            feed = stdin_data
        else:
            try:
                procs[0].stdin.write(stdin_data)
                procs[0].stdin.close()
            except BrokenPipeError:
                pass
    if background:
        return make_list([p.pid for p in procs])
    out_bytes, err_bytes = last.communicate(feed)
    err_text = ""
    for p in procs[:-1]:
        if p.stderr is not None:
            err_text += p.stderr.read().decode("utf-8", "rqs-tcl")
            p.stderr.close()
        p.wait()
    if err_bytes:
        err_text += err_bytes.decode("utf-8", "rqs-tcl")
    if ignorestderr and err_text:
        get_channel(interp, "stderr").write(err_text)
        err_text = ""
    output = out_bytes.decode("utf-8", "rqs-tcl") if out_bytes else ""
    if chan_out is not None:
        chan_out.write(output)
        output = ""
    if not keepnewline and output.endswith("\n"):
        output = output[:-1]
    failed = None
    for p in procs:
        code = p.returncode
        if code < 0:
            import signal
            try:
                sig = signal.Signals(-code).name
            except ValueError:
                sig = str(-code)
            desc = signal.strsignal(-code).lower() if hasattr(signal, "strsignal") else sig
            failed = (f"child killed: {desc}", f"CHILDKILLED {p.pid} {sig} {{{desc}}}")
        elif code > 0:
            failed = ("child process exited abnormally", f"CHILDSTATUS {p.pid} {code}")
    if err_text.endswith("\n"):
        err_text = err_text[:-1]
    if failed is not None:
        message = output
        if err_text:
            message = (message + "\n" if message else "") + err_text
        else:
            message = (message + "\n" if message else "") + failed[0]
        raise TclError(message, failed[1])
    if err_text:
        raise TclError((output + "\n" if output else "") + err_text, "NONE")
    return output


# ---------------------------------------------------------------- chan, fcopy, pid, encoding

def cmd_fcopy(interp, argv):
    """fcopy input output ?-size size? ?-command callback?

    The copy is done at once; with -command the callback is queued as an
    idle event with the byte count, as the event loop would report it."""
    usage = "fcopy input output ?-size size? ?-command callback?"
    if len(argv) < 3 or len(argv) % 2 == 0:
        raise _wrong(usage)
    src = get_channel(interp, to_str(argv[1]))
    dst = get_channel(interp, to_str(argv[2]))
    size = None
    callback = None
    for k in range(3, len(argv), 2):
        opt = match_prefix(to_str(argv[k]), ["-command", "-size"], "option")
        if opt == "-size":
            size = to_int(argv[k + 1])
            if size < 0:
                size = None
        else:
            callback = to_str(argv[k + 1])
    if not src.readable:
        raise TclError(f'channel "{src.name}" wasn\'t opened for reading')
    if not dst.writable:
        raise TclError(f'channel "{dst.name}" wasn\'t opened for writing')
    data = src.read(size)
    dst.write(data)
    count = len(data.encode(python_encoding(dst.encoding), "rqs-tcl")) \
        if dst.encoding != "binary" else len(data)
    if callback is not None:
        from .cmd_clock import queue_idle
        queue_idle(interp, join_words([callback, str(count)]))
        return None
    return count


def join_words(words):
    from .values import join_list
    return join_list(words)


def cmd_pid(interp, argv):
    """pid ?channelId?"""
    if len(argv) > 2:
        raise _wrong("pid ?channelId?")
    if len(argv) == 1:
        return os.getpid()
    chan = get_channel(interp, to_str(argv[1]))
    procs = getattr(chan, "procs", [])
    return make_list([p.pid for p in procs])


_CHAN_SUBCOMMANDS = ["blocked", "close", "configure", "copy", "create", "eof", "event",
                     "flush", "gets", "names", "pending", "pipe", "pop", "postevent",
                     "push", "puts", "read", "seek", "tell", "truncate"]


def cmd_chan(interp, argv):
    """chan subcommand ?arg ...? (the subcommands that need no event loop
    or reflected channels)."""
    if len(argv) < 2:
        raise _wrong("chan subcommand ?arg ...?")
    word = to_str(argv[1])
    hits = [n for n in _CHAN_SUBCOMMANDS if n.startswith(word)] if word else []
    if word not in _CHAN_SUBCOMMANDS and len(hits) != 1:
        raise TclError(f'unknown or ambiguous subcommand "{word}": must be '
                       f"{choice_list(_CHAN_SUBCOMMANDS)}", f"TCL LOOKUP SUBCOMMAND {word}")
    sub = word if word in _CHAN_SUBCOMMANDS else hits[0]
    rest = list(argv[2:])
    plain = {"close": cmd_close, "configure": cmd_fconfigure, "copy": cmd_fcopy,
             "eof": cmd_eof, "flush": cmd_flush, "gets": cmd_gets, "puts": cmd_puts,
             "read": cmd_read, "seek": cmd_seek, "tell": cmd_tell}
    if sub in plain:
        return plain[sub](interp, [sub] + rest)
    if sub == "names":
        if len(rest) > 1:
            raise _wrong("chan names ?pattern?")
        names = list(channel_table(interp).channels)
        if rest:
            pat = to_str(rest[0])
            names = [n for n in names if string_match(pat, n)]
        return make_list(names)
    if sub == "blocked":
        if len(rest) != 1:
            raise _wrong("chan blocked channelId")
        get_channel(interp, to_str(rest[0]))
        return 0
    if sub == "pending":
        if len(rest) != 2:
            raise _wrong("chan pending mode channelId")
        mode = match_prefix(to_str(rest[0]), ["input", "output"], "mode")
        chan = get_channel(interp, to_str(rest[1]))
        if mode == "input":
            return len(chan.text) if chan.readable else -1
        return len(getattr(chan, "wbuf", b"")) if chan.writable else -1
    if sub == "truncate":
        if len(rest) not in (1, 2):
            raise _wrong("chan truncate channelId ?length?")
        chan = get_channel(interp, to_str(rest[0]))
        raw = getattr(chan, "raw", None)
        if raw is None or not hasattr(raw, "truncate") or not chan.writable:
            raise TclError(f'error during truncate on "{chan.name}": invalid argument',
                           "POSIX EINVAL {invalid argument}")
        chan.flush()
        length = to_int(rest[1]) if len(rest) == 2 else chan.tell()
        raw.truncate(length)
        return None
    raise TclError(f'chan {sub} is not supported by rqs (it needs the event loop or '
                   "reflected channels)")


_TCL_ENCODINGS = ["ascii", "binary", "cp1252", "cp437", "identity", "iso8859-1",
                  "iso8859-15", "iso8859-2", "unicode", "utf-16", "utf-16be", "utf-16le",
                  "utf-8"]


def cmd_encoding(interp, argv):
    """encoding convertto|convertfrom ?encoding? data | names | system ?encoding?

    Binary strings are represented as Tcl does: one character per byte."""
    if len(argv) < 2:
        raise _wrong("encoding subcommand ?arg ...?")
    sub = match_prefix(to_str(argv[1]), ["convertfrom", "convertto", "dirs", "names",
                                          "system"], "option")
    if sub in ("convertto", "convertfrom"):
        if len(argv) not in (3, 4):
            raise _wrong(f"encoding {sub} ?encoding? data")
        from .channels import system_encoding
        name = to_str(argv[2]) if len(argv) == 4 else system_encoding()
        codec = python_encoding(name)
        data = to_str(argv[-1])
        if name in ("binary", "identity"):
            return data
        if sub == "convertto":
            return data.encode(codec, "rqs-tcl").decode("latin-1")
        raw = data.encode("latin-1", "replace")
        return raw.decode(codec, "rqs-tcl")
    if sub == "names":
        return make_list(list(_TCL_ENCODINGS))
    if sub == "system":
        if len(argv) == 3:
            python_encoding(to_str(argv[2]))
            return None
        from .channels import system_encoding
        return system_encoding()
    return make_list([])


COMMANDS = {
    "chan": cmd_chan,
    "fcopy": cmd_fcopy,
    "pid": cmd_pid,
    "encoding": cmd_encoding,
    "puts": cmd_puts,
    "gets": cmd_gets,
    "read": cmd_read,
    "open": cmd_open,
    "close": cmd_close,
    "flush": cmd_flush,
    "eof": cmd_eof,
    "seek": cmd_seek,
    "tell": cmd_tell,
    "fconfigure": cmd_fconfigure,
    "file": cmd_file,
    "glob": cmd_glob,
    "pwd": cmd_pwd,
    "cd": cmd_cd,
    "exec": cmd_exec,
}
