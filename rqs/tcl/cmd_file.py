"""File system commands: file glob pwd cd.

Results and error messages follow tclsh 8.6 on Linux (POSIX error texts in
lower case, as Tcl_PosixError gives them).
"""

import os
import stat

from rqs.tcl.channels import open_file, posix_errorcode, posix_message
from rqs.tcl.cmd_io import channel_names
from rqs.tcl.cmdargs import get_index, make_ensemble, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.paths import (native_path, native_name, normalize_path, path_dirname,
                           path_extension, path_join, path_rootname, path_split, path_tail)
from rqs.tcl.strmatch import string_match
from rqs.tcl.values import make_list, str_list, to_int, to_str


def _native(path, doing):
    """native_path, its OSError (a NUL in the name) worded as `doing` ("error deleting")."""
    try:
        return native_path(path)
    except OSError as e:
        raise TclError(f'{doing} "{path}": {posix_message(e)}', posix_errorcode(e)) from None


def _stat(path, name, follow=True):
    try:
        return os.stat(native_path(path)) if follow else os.lstat(native_path(path))
    except OSError as e:
        raise TclError(f'could not read "{name}": {posix_message(e)}', posix_errorcode(e))


_FILE_TYPES = ((stat.S_ISREG, "file"), (stat.S_ISDIR, "directory"), (stat.S_ISLNK, "link"),
               (stat.S_ISCHR, "characterSpecial"), (stat.S_ISBLK, "blockSpecial"),
               (stat.S_ISFIFO, "fifo"))


def _file_type(mode):
    for is_type, name in _FILE_TYPES:
        if is_type(mode):
            return name
    return "socket"


def _delete(path, force):
    native = _native(path, "error deleting")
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


def _force_option(argv):
    """(-force given, the other words) for `file copy|rename|delete`."""
    args = [to_str(a) for a in argv[2:]]
    force = False
    while args and args[0].startswith("-"):
        opt = get_index(args[0], ["-force", "--"], exact=True)
        args = args[1:]
        if opt == "--":
            break
        force = True
    return force, args


def _copy_or_rename(argv, name):
    import shutil
    force, args = _force_option(argv)
    if len(args) < 2:
        raise wrong_args(f"file {name} ?-option value ...? source ?source ...? target")
    *sources, target = args
    verb = "copying" if name == "copy" else "renaming"
    target_native = _native(target, f"error {verb}")
    into_dir = os.path.isdir(target_native)
    if len(sources) > 1 and not into_dir:
        raise TclError(f'error {verb}: target "{target}" is not a directory')
    for src in sources:
        src_native = _native(src, f"error {verb}")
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
            raise wrong_args(usage)
        return fn(to_str(argv[2]))
    return sub


def _predicate(test):
    """A yes/no file test: a name the OS cannot take (a NUL in it) is just no."""
    def check(p):
        try:
            return 1 if test(native_path(p)) else 0
        except OSError:
            return 0
    return check


_exists = _predicate(os.path.exists)


def _file_mkdir(interp, argv):
    for a in argv[2:]:
        p = to_str(a)
        native = _native(p, "can't create directory")
        if os.path.exists(native) and not os.path.isdir(native):
            raise TclError(f'can\'t create directory "{p}": file already exists',
                           "POSIX EEXIST {file already exists}")
        # create each missing component, naming the one that fails as tclsh does
        parts = path_split(p)
        for k in range(1, len(parts) + 1):
            step = path_join(parts[:k])
            if os.path.isdir(native_path(step)):
                continue
            try:
                os.mkdir(native_path(step))
            except FileExistsError:
                if not os.path.isdir(native_path(step)):
                    raise TclError(f'can\'t create directory "{step}": file already exists',
                                   "POSIX EEXIST {file already exists}")
            except OSError as e:
                raise TclError(f'can\'t create directory "{step}": {posix_message(e)}',
                               posix_errorcode(e))
    return None


def _file_delete(interp, argv):
    force, args = _force_option(argv)
    for p in args:
        _delete(p, force)
    return None


def _file_time(which):
    def sub(interp, argv):
        if len(argv) not in (3, 4):
            raise wrong_args(f"file {which} name ?time?")
        p = to_str(argv[2])
        if len(argv) == 4:
            t = to_int(argv[3])
            st = _stat(p, p)
            times = (t, st.st_mtime) if which == "atime" else (st.st_atime, t)
            os.utime(native_path(p), times)
            return t
        st = _stat(p, p)
        return int(st.st_atime if which == "atime" else st.st_mtime)
    return sub


def _file_stat(follow):
    def sub(interp, argv):
        name = "stat" if follow else "lstat"
        if len(argv) != 4:
            raise wrong_args(f"file {name} name varName")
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
        raise wrong_args("file join name ?name ...?")
    return path_join([to_str(a) for a in argv[2:]])


def _file_pathtype(p):
    return "absolute" if p.startswith("/") or p.startswith("~") else "relative"


def _file_readlink(p):
    try:
        return os.readlink(native_path(p))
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
        raise wrong_args("file link ?-linktype? linkname ?target?")
    link, target = args
    try:
        if kind == "-hard":
            os.link(native_path(target), native_path(link))
        else:
            os.symlink(target, native_path(link))
    except OSError as e:
        raise TclError(f'could not create new link "{link}" pointing to "{target}": '
                       f"{posix_message(e)}", posix_errorcode(e))
    return target


def _file_attributes(interp, argv):
    if len(argv) < 3:
        raise wrong_args("file attributes name ?-option? ?value? ?-option value ...?")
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
        opt = get_index(to_str(argv[3]), list(attrs), "option")
        return attrs[opt]
    for k in range(3, len(argv) - 1, 2):
        opt = get_index(to_str(argv[k]), list(attrs), "option")
        value = to_str(argv[k + 1])
        if opt == "-permissions":
            os.chmod(native_path(p), int(value, 8) if value.isdigit() else to_int(value))
        else:
            raise TclError(f"setting {opt} is not supported by rqs")
    return None


def _file_tempfile(interp, argv):
    if len(argv) > 4:
        raise wrong_args("file tempfile ?varName? ?template?")
    import tempfile
    directory, prefix = None, "tcl_"
    try:
        if len(argv) == 4:      # the template: a directory and/or a name prefix
            template = native_path(to_str(argv[3]))
            directory = os.path.dirname(template) or None
            prefix = os.path.basename(template) or prefix
        fd, path = tempfile.mkstemp(prefix=prefix, dir=directory)
    except OSError as e:        # no writable temporary directory, a bad template
        raise TclError(f"can't create temporary file: {posix_message(e)}",
                       posix_errorcode(e)) from None
    os.close(fd)
    name = open_file(interp, path, "w+", 0o600, str_list)
    if len(argv) >= 3:
        interp.set_value(to_str(argv[2]), path)
    return name


def _file_access(mode):
    return _predicate(lambda native: os.access(native, mode))


def _file_owned(p):
    try:
        return 1 if os.stat(native_path(p)).st_uid == os.geteuid() else 0
    except OSError:
        return 0


_FILE_SUBCOMMANDS = {
    "atime": _file_time("atime"),
    "attributes": _file_attributes,
    "channels": channel_names("file channels ?pattern?"),
    "copy": lambda interp, argv: _copy_or_rename(argv, "copy"),
    "delete": _file_delete,
    "dirname": _file_one("file dirname name", path_dirname),
    "executable": _file_one("file executable name", _file_access(os.X_OK)),
    "exists": _file_one("file exists name", _exists),
    "extension": _file_one("file extension name", path_extension),
    "isdirectory": _file_one("file isdirectory name", _predicate(os.path.isdir)),
    "isfile": _file_one("file isfile name", _predicate(os.path.isfile)),
    "join": _file_join,
    "link": _file_link,
    "lstat": _file_stat(False),
    "mkdir": _file_mkdir,
    "mtime": _file_time("mtime"),
    "nativename": _file_one("file nativename name", native_name),
    "normalize": _file_one("file normalize name", normalize_path),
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


cmd_file = make_ensemble("file", _FILE_SUBCOMMANDS)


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
                if last or os.path.isdir(native_path(cand_native) or "."):
                    if not last or os.path.lexists(native_path(cand_native)):
                        next_results.append(cand)
                continue
            try:
                names = os.listdir(native_path(cur_native) or ".")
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
        if _type_ok(native_path(native) or ".", types):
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
        opt = get_index(word, _GLOB_OPTIONS, "option")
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
                types = str_list(value)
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
            if "\0" in expanded + (path_prefix or "") + (directory or ""):
                continue        # no file has such a name (tclsh: no match)
            if path_prefix is not None:
                head = path_dirname(path_prefix)
                base_dir = "" if head == "." and not path_prefix.startswith(".") else head
                tail_pat = _glob_escape(path_tail(path_prefix)) + expanded
                found = _glob_one(native_path(base_dir), tail_pat, types)
                for f in found:
                    results.append(f if tails else path_join([base_dir, f]) if base_dir else f)
            elif directory is not None:
                found = _glob_one(native_path(directory), expanded, types)
                for f in found:
                    results.append(f if tails else path_join([directory, f]))
            else:
                expanded = native_path(expanded) if expanded.startswith("~") else expanded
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


def cmd_pwd(interp, argv):
    """pwd"""
    if len(argv) != 1:
        raise wrong_args("pwd")
    try:
        return os.getcwd()
    except OSError as e:
        raise TclError(f"error getting working directory name: {posix_message(e)}",
                       posix_errorcode(e))


def cmd_cd(interp, argv):
    """cd ?dirName?"""
    if len(argv) > 2:
        raise wrong_args("cd ?dirName?")
    target = to_str(argv[1]) if len(argv) == 2 else os.path.expanduser("~")
    try:
        os.chdir(native_path(target))
    except OSError as e:
        raise TclError(f'couldn\'t change working directory to "{target}": '
                       f"{posix_message(e)}", posix_errorcode(e))
    return None


COMMANDS = {"file": cmd_file, "glob": cmd_glob, "pwd": cmd_pwd, "cd": cmd_cd}
