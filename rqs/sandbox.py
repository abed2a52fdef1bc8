"""`rqs --safe`: an untrusted .rqs script in a safe interpreter.

The script runs in a child made by `interp create -safe` (rqs.tcl.cmd_interp:
no exec, open, file, socket, cd, exit, glob, pwd, source, load, encoding, env)
that has the RQS commands, and a few checked aliases into the trusted parent,
as Tcl's safe base gives a safe interpreter:

  open     reads only the files named on the command line, the files directly
           in a directory named there (a DICOM series) and what is under the
           output directory; writes only under the output directory
  source   only those files
  file     the path arithmetic (join split tail dirname extension rootname
           nativename separator pathtype), the queries (exists isfile
           isdirectory size readable writable mtime type) on readable paths,
           and mkdir under the output directory
  puts     to stdout and stderr (shared into the child)

`load_module` loads built-in modules only (rqs.modules.loader asks
`is_safe`).  `--time-limit SECONDS` (time_limit=) stops a runaway script with
Tcl's `time limit exceeded` (an `interp limit time` on the child).  The RQS commands themselves open files in Python; a Python audit
hook (active only while a safe script runs) refuses their
opens, renames and deletions outside those paths (Python's and the installed
packages' files stay readable; the libraries' temporary files go to a private
directory), and every subprocess (but ldconfig, which ctypes asks for the GL
drivers), socket, chdir and signal.
"""

import os
import shutil
import sys
import tempfile
import time

from rqs.tcl.cmd_interp import create_child
from rqs.tcl.interp_alias import create_alias
from rqs.tcl.interp_eval import child_eval, invoke_hidden
from rqs.tcl.interp_limits import Limits
from rqs.tcl.interp_record import record
from rqs.tcl.channels import channel_table
from rqs.tcl.errors import TclError
from rqs.tcl.safe import HIDDEN_SUBCOMMANDS
from rqs.tcl.values import join_list, to_str

SAFE_KEY = "rqs.safe"
DENIED = "RQS SAFE DENIED"

PURE_FILE = ("join", "split", "tail", "dirname", "extension", "rootname", "nativename",
             "separator", "pathtype")
QUERY_FILE = ("exists", "isfile", "isdirectory", "size", "readable", "writable", "mtime",
              "type")


def _real(path):
    return os.path.realpath(os.path.abspath(os.path.expanduser(path)))


def _inside(path, directory):
    return path == directory or path.startswith(directory.rstrip(os.sep) + os.sep)


class Policy:
    """Which paths a safe script may read and write."""

    def __init__(self, readable=(), output=None):
        self.readable = {_real(p) for p in readable}
        # a directory named (a DICOM series): the files directly in it
        self.folders = {_real(p) for p in readable if os.path.isdir(p)}
        self.output = _real(output) if output else None
        self.system = _system_dirs()
        self.scratch = None         # the libraries' private temporary directory

    def may_read(self, path):
        real = _real(path)
        return real in self.readable or os.path.dirname(real) in self.folders or \
            self.may_write(path)

    def may_write(self, path):
        return self.output is not None and _inside(_real(path), self.output)

    def may_write_scratch(self, path):
        return self.scratch is not None and _inside(_real(path), self.scratch)

    def may_read_library(self, path):
        """Python's own files, the installed packages' data, devices libraries read."""
        real = _real(path)
        return any(_inside(real, d) for d in self.system)

    def check_read(self, path):
        if not self.may_read(path):
            raise TclError(f'permission denied: "{path}" is not a file named on the command '
                           "line (rqs --safe)", DENIED)

    def check_write(self, path):
        if not self.may_write(path):
            where = (f'the output directory "{self.output}"' if self.output
                     else "an output directory (none given: --output DIR)")
            raise TclError(f'permission denied: "{path}" is not under {where} (rqs --safe)',
                           DENIED)


def _system_dirs():
    import site
    import sysconfig

    dirs = {sys.prefix, sys.base_prefix, sys.exec_prefix,
            os.path.dirname(os.path.abspath(__file__)),
            # the shared libraries ctypes inspects (the GL drivers)
            "/usr/lib", "/usr/lib64", "/usr/local/lib", "/lib", "/lib64",
            "/proc/self", "/sys/devices/system/cpu", "/dev/null", "/dev/urandom", "/dev/dri",
            "/etc/localtime"}
    for key in ("stdlib", "platstdlib", "purelib", "platlib"):
        path = sysconfig.get_paths().get(key)
        if path:
            dirs.add(path)
    try:
        dirs.update(site.getsitepackages())
    except AttributeError:
        pass
    return {_real(d) for d in dirs if d}


# ================================================================ Python-level guard
class _Active:
    """The policy of the safe script running now (process-wide: a coroutine of
    the script runs on a thread of its own)."""
    policy = None


_active = _Active()
_hook_installed = False

_ALWAYS_DENIED = ("subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn",
                  "os.fork", "os.forkpty", "pty.spawn", "os.kill", "os.killpg",
                  "socket.connect", "socket.bind", "socket.sendto", "socket.getaddrinfo",
                  "os.chdir", "os.chroot", "webbrowser.open")
_LIBRARY_TOOLS = ("ldconfig", "ldconfig.real", "ld", "gcc", "cc", "objdump")
_WRITES = ("os.remove", "os.rmdir", "os.mkdir", "os.symlink", "os.link", "os.chmod",
           "os.chown", "os.truncate", "os.utime", "shutil.rmtree", "shutil.copyfile",
           "shutil.move", "os.rename")
_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_APPEND | os.O_CREAT | os.O_TRUNC


def _audit(event, args):
    policy = getattr(_active, "policy", None)
    if policy is None:
        return
    if event == "open":
        path, mode, flags = (list(args) + [None, None, None])[:3]
        if not isinstance(path, (str, bytes, os.PathLike)):
            return              # a file descriptor already open
        path = os.fsdecode(path)
        writing = (mode is not None and any(c in str(mode) for c in "wax+")) or \
            (mode is None and flags is not None and flags & _WRITE_FLAGS)
        if policy.may_write_scratch(path):
            return
        if writing:
            if not policy.may_write(path):
                raise PermissionError(f"rqs --safe: writing {path!r} is not allowed")
        elif not (policy.may_read(path) or policy.may_read_library(path)):
            raise PermissionError(f"rqs --safe: reading {path!r} is not allowed")
        return
    if event == "subprocess.Popen" and os.path.basename(os.fsdecode(args[0])) in _LIBRARY_TOOLS:
        return                  # ctypes.util.find_library (the GL drivers) asks ldconfig
    if event in _ALWAYS_DENIED or event.startswith("os.exec") or event.startswith("os.spawn"):
        raise PermissionError(f"rqs --safe: {event} is not allowed")
    if event in _WRITES:
        for path in args[:2]:
            if isinstance(path, (str, bytes, os.PathLike)) and \
                    not policy.may_write(os.fsdecode(path)) and \
                    not policy.may_write_scratch(os.fsdecode(path)):
                raise PermissionError(f"rqs --safe: {event} of {os.fsdecode(path)!r} "
                                      "is not allowed")


def _install_hook():
    global _hook_installed
    if not _hook_installed:
        sys.addaudithook(_audit)    # (audit hooks stay for the process; inactive outside)
        _hook_installed = True


# ================================================================ the safe shell
def is_safe(interp):
    """Whether `interp` runs an untrusted script (load_module asks)."""
    return interp.assoc.get(SAFE_KEY) is not None


class SafeShell:
    """A trusted parent and the safe child an untrusted script runs in.

    readable: the files (and directories of files) the script may read (the
    command line's); output: the
    directory it may write under (None: it writes nothing)."""

    def __init__(self, readable=(), output=None, argv0="rqs", args=(), time_limit=None):
        from rqs.tcl.interp import Interp

        self.policy = Policy(readable, output)
        self.time_limit = time_limit    # seconds each eval may run (interp limit time)
        self.parent = Interp()
        self.child = create_child(self.parent, "script", safe=True)
        self.child.assoc[SAFE_KEY] = self.policy
        _install_rqs_commands(self.child)
        mine = channel_table(self.child).channels
        theirs = channel_table(self.parent).channels
        for std in ("stdout", "stderr"):
            mine[std] = theirs[std]
        for name, func in (("open", self._open), ("source", self._source),
                           ("file", self._file)):
            self.parent.add_command(f"::rqs_safe::{name}", func)
            create_alias(self.child, name, self.parent, [f"::rqs_safe::{name}"])
        set_var = self.child.set_var
        set_var("::argv0", argv0)
        set_var("::argv", join_list(list(args)))
        set_var("::argc", str(len(args)))
        set_var("::tcl_interactive", "0")
        set_var("::rqs_output", self.policy.output or "")
        # the libraries' own temporary files (the GL drivers make some) go to a
        # private directory the script cannot name
        self.tempdir = tempfile.mkdtemp(prefix="rqs-safe-")
        self.policy.scratch = _real(self.tempdir)
        _install_hook()

    # -- evaluation (the Python API) --
    def eval(self, script):
        """Evaluate script in the safe child; returns its result string."""
        return to_str(self._run(lambda: child_eval(self.parent, self.child, script)))

    def eval_file(self, path):
        """Evaluate a script file in the safe child, as tclsh runs a file."""
        self.policy.readable.add(_real(path))
        self.child.set_var("::argv0", path)

        def run():
            return invoke_hidden(self.parent, self.child, ["source", path])
        return to_str(self._run(run))

    def _run(self, run):
        old = getattr(_active, "policy", None)
        old_tempdir = tempfile.tempdir
        tempfile.tempdir = self.tempdir
        _active.policy = self.policy
        if self.time_limit is not None:
            limits = record(self.child).limits or Limits(self.child)
            record(self.child).limits = limits
            limits.time_limit = time.time() + self.time_limit
        try:
            return run()
        finally:
            _active.policy = old
            tempfile.tempdir = old_tempdir

    def close(self):
        """Remove the private temporary directory."""
        shutil.rmtree(self.tempdir, ignore_errors=True)

    def flush_channels(self):
        flush = getattr(self.parent, "flush_channels", None)
        if flush is not None:
            flush()

    # -- the aliases (run in the trusted parent) --
    def _open(self, interp, argv):
        if len(argv) < 2 or len(argv) > 4:
            raise TclError('wrong # args: should be "open fileName ?access? ?permissions?"',
                           "TCL WRONGARGS")
        path = to_str(argv[1])
        access = to_str(argv[2]) if len(argv) > 2 else "r"
        if access.startswith("|") or path.startswith("|"):
            raise TclError("permission denied: pipes are not allowed (rqs --safe)", DENIED)
        if _writes(access):
            self.policy.check_write(path)
        else:
            self.policy.check_read(path)
        return invoke_hidden(interp, self.child, ["open"] + list(argv[1:]))

    def _source(self, interp, argv):
        words = [to_str(w) for w in argv[1:]]
        if not words:
            raise TclError('wrong # args: should be "source ?-encoding name? fileName"',
                           "TCL WRONGARGS")
        self.policy.check_read(words[-1])
        return invoke_hidden(interp, self.child, ["source"] + words)

    def _file(self, interp, argv):
        if len(argv) < 2:
            raise TclError('wrong # args: should be "file subcommand ?arg ...?"',
                           "TCL WRONGARGS")
        sub = to_str(argv[1])
        if sub in PURE_FILE:
            pass
        elif sub in QUERY_FILE and len(argv) == 3:
            self.policy.check_read(to_str(argv[2]))
        elif sub == "mkdir":
            for path in argv[2:]:
                self.policy.check_write(to_str(path))
        else:
            raise TclError(f'permission denied: "file {sub}" is not allowed (rqs --safe)',
                           DENIED)
        if sub in HIDDEN_SUBCOMMANDS["file"]:
            # the safe interpreter's own `file` refuses these: call the hidden one
            return invoke_hidden(interp, self.child, [f"tcl:file:{sub}"] + list(argv[2:]))
        return invoke_hidden(interp, self.child, ["file"] + list(argv[1:]))


def _writes(access):
    if any(c in access for c in "wa+"):
        return True
    return any(flag in access for flag in ("WRONLY", "RDWR", "CREAT", "APPEND", "TRUNC"))


def _install_rqs_commands(interp):
    import rqs.gl
    from rqs.modules import base_commands, help

    base_commands.install(interp)
    rqs.gl.install(interp)
    help.install(interp)
