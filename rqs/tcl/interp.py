"""The Tcl interpreter: the command table, evaluation (variable access is
rqs.tcl.interp_vars, a mixin of Interp).

Scripts are parsed once and compiled to closures (rqs.tcl.compile); compiled
scripts are cached by their source string, so a proc body or loop body is
never re-parsed.  A command is a `Command` (rqs.tcl.state) whose
`func(interp, argv)` takes a list of values (rqs.tcl.values) and returns a
value, None, or a control signal (BREAK, CONTINUE, RETURN from
rqs.tcl.execute).  The command families (rqs.tcl.cmd_*) get the interpreter
passed in and use the methods docs/tcl.md lists under "Writing a command";
the embedding API (eval, get_var, register, ...) follows docs/internals.md.
"""

import numbers
import os
import sys

import rqs.tcl.builtins as builtins
from rqs.tcl.cmd_proc import source_file
from rqs.tcl.compile import Compiler, InlineBody
import rqs.tcl.errorstack as errorstack
from rqs.tcl.errors import TCL_ERROR, TclBreak, TclContinue, TclError
from rqs.tcl.execute import (BREAK, CONTINUE, RETURN, Sig, command_exception, log_error,
                             signal_exception)
from rqs.tcl.interp_vars import VarAccess
from rqs.tcl.state import EnvArray, Frame, Namespace, Command, Var
from rqs.tcl.trace import namespace_deleted
from rqs.tcl.values import TclDict, TclList, join_list, to_list, to_str, make_list

MAX_NESTING = 1000


# Each Tcl nesting level costs several Python frames; 1000 Tcl levels must fit.
if sys.getrecursionlimit() < 60000:
    sys.setrecursionlimit(60000)


class Interp(VarAccess):
    """A Tcl 8.6 interpreter (pure Python)."""

    def __init__(self):
        self.global_ns = Namespace("::", None)
        self.global_frame = Frame(self.global_ns.vars, self.global_ns, 0, None, False)
        self.frame = self.global_frame
        self.depth = 0
        self.coroutine = None           # the running rqs.tcl.coroutine.Coroutine
        self.sig_value = ""             # the result of the last break/continue
        self.max_nesting = MAX_NESTING
        self.stdout = sys.stdout
        self.stderr = sys.stderr
        self.assoc = {}
        self.ret = None                 # (value, options dict) with RETURN signal
        self.script_file = ""
        self.rand_seed = None
        self.sig_cmd = None             # (text, line) of the last break/continue
        self.lambdas = {}               # apply's parsed lambdas by text (cmd_proc)
        self.compiler = Compiler(self, builtins.INLINE)
        self._installing = True
        builtins.install(self)
        self._installing = False
        self._init_vars()

    def _init_vars(self):
        g = self.global_ns.vars
        # ::errorInfo and ::errorCode appear with the first error, as in tclsh
        for name, value in (("tcl_version", "8.6"), ("tcl_patchLevel", "8.6.13")):
            g.setdefault(name, Var(value)).ns = self.global_ns
        plat = Var()
        host = os.uname()
        plat.arr = {"platform": "unix", "os": host.sysname, "osVersion": host.release,
                    "machine": host.machine, "user": _user_name(),
                    "byteOrder": "littleEndian" if sys.byteorder == "little" else "bigEndian",
                    "wordSize": "8", "pointerSize": "8", "engine": "Tcl",
                    "pathSeparator": ":", "threaded": "1"}
        g["tcl_platform"] = plat
        env = Var()
        env.arr = EnvArray(os.environ)
        g["env"] = env

    # ================================================================ namespaces
    def find_namespace(self, name, ns=None, create=False):
        """Namespace `name` relative to ns (current by default), or None."""
        if ns is None:
            ns = self.frame.ns
        if name.startswith("::"):
            ns = self.global_ns
            name = name.lstrip(":")
        if not name:
            return ns
        for part in [p for p in name.split("::") if p != ""]:
            if part.startswith(":"):
                part = part.lstrip(":")
                if not part:        # "a:::" and ":::a" name ::a (extra colons are separators)
                    continue
            child = ns.children.get(part)
            if child is None:
                if not create:
                    return None
                child = Namespace(ns.qualify(part), ns)
                ns.children[part] = child
            ns = child
        return ns

    @staticmethod
    def split_qualified(name):
        """'a::b::c' -> ('a::b', 'c'); '::c' -> ('::', 'c'); 'c' -> (None, 'c')."""
        k = name.rfind("::")
        if k < 0:
            return None, name
        head = name[:k].rstrip(":")
        if name.startswith("::") and not head:
            head = "::"
        elif name.startswith("::") or head == "":
            head = head if head else "::"
        return head, name[k + 2:]

    def delete_namespace(self, ns):
        """Delete namespace `ns` with its children, commands and variables
        (deleting one already being deleted, from a delete trace, does nothing)."""
        if ns.deleted:
            return
        ns.deleted = True
        hook = ns.ondelete
        if hook is not None:
            ns.ondelete = None
            hook()
        for cmd in list(ns.commands.values()):
            self.delete_command(cmd)
        if ns.parent is not None and ns.parent.children.get(ns.tail()) is ns:
            # then, as Tcl's TclTeardownNamespace: the children's delete traces
            # cannot find it by name
            del ns.parent.children[ns.tail()]
        for child in list(ns.children.values()):
            self.delete_namespace(child)
        namespace_deleted(self, ns)     # unset traces of its variables (rqs.tcl.trace)
        ns.vars.clear()
        ns.deleted = True

    # ================================================================ commands
    def lookup_command(self, name, ns=None):
        """The Command `name` resolves to from namespace ns, or None."""
        if ns is None:
            ns = self.frame.ns
        if "::" in name:
            head, tail = self.split_qualified(name)
            if head is None:
                head = ""
            if name.startswith("::"):
                target = self.find_namespace(head)
                return target.commands.get(tail) if target is not None else None
            target = self.find_namespace(head, ns)
            if target is not None:
                c = target.commands.get(tail)
                if c is not None:
                    return c
            for p in ns.path:       # a relative qualified name is looked up along the path too
                target = None if p.deleted else self.find_namespace(head, p)
                if target is not None:
                    c = target.commands.get(tail)
                    if c is not None:
                        return c
            if ns is not self.global_ns:
                target = self.find_namespace(head, self.global_ns)
                if target is not None:
                    return target.commands.get(tail)
            return None
        c = ns.commands.get(name)
        if c is not None:
            return c
        for p in ns.path:
            if not p.deleted:
                c = p.commands.get(name)
                if c is not None:
                    return c
        if ns is not self.global_ns:
            return self.global_ns.commands.get(name)
        return None

    def commands_changed(self):
        """Make every call site look its command up again (a command table
        or a namespace path changed)."""
        self.compiler.cmd_epoch[0] += 1

    def _bump(self, tail):
        comp = self.compiler
        self.commands_changed()
        if tail in comp.inline and not self._installing:
            comp.shadowed.add(tail)
            comp.epoch[0] += 1

    def add_command(self, fullname, func, proc=None, strargs=False):
        """Create or replace command `fullname` (qualified relative to the
        current namespace); returns the Command."""
        head, tail = self.split_qualified(fullname)
        if head is None:
            ns = self.frame.ns
        else:
            ns = self.find_namespace(head, None, create=True)
        old = ns.commands.get(tail)
        imports = []
        if old is not None:
            # a redefined command keeps the imports of the old one (as Tcl)
            imports, old.imports = old.imports, []
            self.delete_command(old)
            if ns.deleted:
                # its delete trace deleted the namespace: made again, as
                # Tcl_CreateObjCommand's TclEnsureNamespace
                ns = self.find_namespace(ns.name, None, create=True)
        if strargs:
            # the public API's commands take strings; compiled code passes values
            user = func

            def func(interp, argv, user=user):
                return _call_strargs(interp, user, argv)
            func.user_func = user
        cmd = Command(tail, func, ns, proc)
        cmd.strargs = strargs
        ns.commands[tail] = cmd
        for imp in imports:
            if not imp.deleted:
                imp.origin = cmd
                imp.proc = proc
                cmd.imports.append(imp)
        self._bump(tail)
        return cmd

    def delete_command(self, cmd):
        """Remove Command `cmd` (and the commands imported from it)."""
        if cmd.traces is not None:
            cmd.traces.deleted(self, cmd)       # its delete traces (rqs.tcl.cmd_trace)
        hook = cmd.ondelete
        if hook is not None:
            cmd.ondelete = None
            hook()
        if cmd.ns.commands.get(cmd.name) is cmd:
            del cmd.ns.commands[cmd.name]
        cmd.deleted = True
        for imp in list(cmd.imports):
            self.delete_command(imp)
        self._bump(cmd.name)

    def rename_command(self, old, new):
        """`rename old new` (new "" deletes), with tclsh's errors."""
        cmd = self.lookup_command(old)
        if cmd is None:
            what = "delete" if new == "" else "rename"
            raise TclError(f"can't {what} \"{old}\": command doesn't exist",
                           join_list(["TCL", "LOOKUP", "COMMAND", old]))
        if new == "":
            self.delete_command(cmd)
            return
        head, tail = self.split_qualified(new)
        # (the target's namespaces are made, as TclRenameCommand asks
        # TCL_CREATE_NS_IF_UNKNOWN)
        ns = self.frame.ns if head is None else self.find_namespace(head, create=True)
        if ns is None:
            raise TclError(f"can't rename to \"{new}\": bad command name", "TCL VALUE COMMAND")
        if tail in ns.commands:
            raise TclError(f"can't rename to \"{new}\": command already exists",
                           "TCL OPERATION RENAME TARGET_EXISTS")
        oldfull = cmd.fullname()
        del cmd.ns.commands[cmd.name]
        self._bump(cmd.name)
        cmd.name = tail
        cmd.ns = ns
        ns.commands[tail] = cmd
        if cmd.proc is not None:
            cmd.proc.ns_cmd = cmd
        self._bump(tail)
        renamed = getattr(cmd.func, "renamed", None)
        if renamed is not None:
            renamed(self, cmd, oldfull)     # an alias refuses a rename into a loop
        if cmd.traces is not None:
            cmd.traces.renamed(self, oldfull, cmd.fullname())   # rename traces

    # -- public API (docs/internals.md) --
    def register(self, name, func):
        """Register a Python command taking argv as list[str]; an unqualified name
        is global, whatever namespace is current, as Tcl_CreateObjCommand."""
        self.add_command(_global_name(name), func, strargs=True)

    def register_value_command(self, name, func):
        """Register a command taking argv as a list of values (global as register)."""
        self.add_command(_global_name(name), func)

    def unregister(self, name):
        """Remove command `name` if it exists."""
        cmd = self.lookup_command(name)
        if cmd is not None:
            self.delete_command(cmd)

    def has_command(self, name):
        """Whether `name` resolves to a command from the current namespace."""
        return self.lookup_command(name) is not None

    def command_names(self):
        """Every command's name, qualified except in the global namespace."""
        out = []

        def walk(ns):
            for n in ns.commands:
                q = ns.qualify(n)
                out.append(q[2:] if ns is self.global_ns else q)
            for ch in ns.children.values():
                walk(ch)

        walk(self.global_ns)
        return out

    # ================================================================ invoking
    def invoke(self, cmd, argv):
        """Call Command `cmd` with argv (values); returns its value (None
        for "") or a signal.  Compiled code calls commands the same way
        (rqs.tcl.compile) with the same translation of Python exceptions
        (execute.command_exception)."""
        try:
            return cmd.func(self, argv)
        except TclError:
            raise
        except Exception as e:
            return command_exception(self, e, argv)

    def control_signal(self, e):
        """The signal for a TclBreak/TclContinue/TclReturn exception (a
        return's value and options are kept in self.ret)."""
        if isinstance(e, TclBreak) or isinstance(e, TclContinue):
            self.sig_value = e.args[0] if e.args else ""
            return BREAK if isinstance(e, TclBreak) else CONTINUE
        opts = dict(e.options) if e.options else {}
        self.ret = (e.value, e.return_code, e.level, opts)
        return RETURN

    def call_command(self, argv):
        """Invoke the command named argv[0] with argv (values); for lsort
        -command and similar.  Returns the result value; raises TclError,
        or TclBreak/TclContinue/TclReturn for the other codes."""
        cmd = self.lookup_command(to_str(argv[0]))
        if cmd is None:
            r = self.unknown(argv)
        else:
            r = self.invoke(cmd, argv)
        if r.__class__ is Sig:
            self.signal_to_exception(r)
        return "" if r is None else r

    def unknown(self, argv):
        """No command argv[0]: call the namespace's `namespace unknown`
        handler, else `::unknown` if the user defined one.  As in tclsh the
        command not found is a nesting level of its own, below the handler's."""
        self.depth += 1
        try:
            if self.depth > self.max_nesting:
                raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
            return self._unknown(argv)
        finally:
            self.depth -= 1

    def _unknown(self, argv):
        handler = getattr(self.frame.ns, "unknown", None) or \
            getattr(self.global_ns, "unknown", None)
        name = to_str(argv[0])
        if handler:         # (a list of words; rqs.tcl.cmd_namespace)
            cmd = self.lookup_command(to_str(handler[0]), self.global_ns)
            if cmd is not None:
                return self.invoke(cmd, list(handler) + list(argv))
            raise TclError(f'invalid command name "{name}"',     # (a missing handler)
                           join_list(["TCL", "LOOKUP", "COMMAND", name]))
        cmd = self.lookup_command("::unknown")
        if cmd is not None:
            return self.invoke(cmd, ["::unknown"] + list(argv))    # as tclsh names it
        code = join_list(["TCL", "LOOKUP", "COMMAND", name])
        e = TclError(f'invalid command name "{name}"', code)
        # Tcl's library unknown raises it with `return -code error -errorcode ..`
        e.return_opts = {"-errorcode": code}
        raise e

    def signal_to_exception(self, sig):
        """Raise the exception that carries signal `sig` through Python code."""
        raise signal_exception(self, sig)

    # ================================================================ evaluation
    def eval(self, script):
        """Evaluate script at the current level; returns the result string.

        Raises TclError (with .errorinfo, .errorcode) for errors, TclExit
        for `exit`.  break/continue/return at this level behave as tclsh's
        top level does: return gives its value, break/continue are errors.
        """
        return to_str(self.eval_value(script))

    def eval_value(self, script, frame=None):
        """eval returning the result value (not its string)."""
        frame = frame or self.frame
        return self._top_level(lambda: self.eval_unit(to_str(script), frame), [script])

    def _top_level(self, run, argv, context=None):
        """Run a top-level evaluation (eval_value, eval_value_file) as tclsh's
        top level does: `return` gives its value, break/continue are errors,
        and every error is recorded in ::errorInfo/::errorCode."""
        try:
            try:
                r = run()
            except TclError:
                raise
            except Exception as e:
                r = command_exception(self, e, argv)
            if r.__class__ is Sig:
                r = self._top_signal(r, context)
            return r
        except TclError as e:
            self.record_error(e)
            raise

    def _top_signal(self, sig, context=None):
        if sig is BREAK or sig is CONTINUE:
            word = "break" if sig is BREAK else "continue"
            e = TclError(f'invoked "{word}" outside of a loop', "TCL RESULT UNEXPECTED")
            text, line = self.sig_cmd or (word, 1)
            log_error(e, text, line)
            if context:
                e.errorinfo += f"\n    ({context} line {line})"
            raise e
        if context:
            return self._top_return(context)
        value, code, level, opts = self.ret
        if code == TCL_ERROR and level <= 1:
            raise self.return_error(value, opts)
        return value

    def _top_return(self, context):
        """A `return` at the main script's top level: as tclsh (TEOV_Exception
        at level 0) the return's code becomes the result of the command that
        returned, and any code but ok and error is an error of that command,
        logged with its text and line."""
        value, code, level, opts = self.ret
        if level > 1:
            code = 2                    # still a return: TCL_RETURN
        if code == 0:
            return value                # the script ends, as with a plain return
        text, line = self.sig_cmd or ("return", 1)
        if code == TCL_ERROR:
            e = self.return_error(value, opts)
            if e.logged:                # -errorinfo given: nothing more is logged
                line = e.line
        elif code == 3 or code == 4:
            word = "break" if code == 3 else "continue"
            e = TclError(f'invoked "{word}" outside of a loop', "TCL RESULT UNEXPECTED")
        else:
            e = TclError(f"command returned bad code: {code}",
                         f"TCL UNEXPECTED_RESULT_CODE {code}")
        if not e.logged:
            log_error(e, text, line)
        e.errorinfo += f"\n    ({context} line {line})"
        raise e

    def eval_unit(self, script, frame, direct=False):
        """Evaluate `script` as its own evaluation unit in `frame` (direct:
        command by command, as a file's top level); returns its value or
        signal.  Counts toward the nesting limit; adds no trace line."""
        unit = self.compiler.unit(script, direct)
        old = self.frame
        self.frame = frame
        self.depth += 1
        if self.depth > self.max_nesting:
            self.depth -= 1
            self.frame = old
            e = TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
            e.at_entry = True       # raised before the script ran: no line of it
            raise e
        try:
            return unit(frame)
        finally:
            self.depth -= 1
            self.frame = old

    def eval_in(self, script, frame, context=None, direct=False, unit_end=True):
        """Evaluate a script as a new unit in frame; returns value or signal.
        On error appends "\\n    (CONTEXT line N)" when context is given.
        unit_end: the unit's end ends an already-logged error's unlogged
        frame (rqs.tcl.errorstack; uplevel does that itself)."""
        try:
            return self.eval_unit(script, frame, direct)
        except TclError as e:
            if unit_end:
                errorstack.left_unit(self, e, frame)
            if getattr(e, "at_entry", False):
                e.at_entry = False  # the command that called eval_in is where it failed
            elif context is not None:
                e.errorinfo += f"\n    ({context} line {e.line})"
            e.logged = False
            raise

    def run_body(self, script, context=None):
        """Evaluate a body (a loop body of a library command) at the current
        level; returns its value or signal (execute.loop_exit says what a
        loop does with one).  `context` (for example '"dict for" body')
        names it in ::errorInfo.

        Pass the body word as received (not to_str of it): inside a proc the
        compiler hands `dict for/map/with/update` a compile.InlineBody (a
        str subclass) that runs as part of the proc, as Tcl 8.6 compiles
        those bodies; a caller should then add no trace line of its own."""
        if script.__class__ is InlineBody:
            # compiled as part of the calling proc's unit: no trace line of its own
            return script.runner(self.frame)
        return self.eval_in(to_str(script), self.frame, context)

    def eval_body(self, script, context=None):
        """run_body for Python code: returns the body's value; raises
        TclBreak / TclContinue / TclReturn for those codes and TclError
        for errors."""
        r = self.run_body(script, context)
        if r.__class__ is Sig:
            self.signal_to_exception(r)
        return r

    def eval_file(self, path, encoding=None):
        """Evaluate a script file as tclsh does (its top level evaluated
        command by command, `(file "path" line N)` in ::errorInfo)."""
        return to_str(self.eval_value_file(path, encoding))

    def eval_value_file(self, path, encoding=None):
        """eval_file returning the result value."""
        return self._top_level(lambda: source_file(self, path, encoding, main=True),
                               ["source", path],
                               f'file "{path}"')

    def record_error(self, e):
        """Set ::errorInfo and ::errorCode from TclError `e`."""
        if e.errorinfo is None:
            e.errorinfo = e.message
        self.set_global("errorInfo", e.errorinfo)
        errorstack.final(self, e)       # for info errorstack
        self.set_global("errorCode", e.errorcode)

    def set_global(self, name, value):
        """Set global scalar `name` (left alone if it is an array)."""
        c = self.global_ns.vars.get(name)
        if c is None:
            c = self.global_ns.vars[name] = Var()
            c.ns = self.global_ns
        if c.arr is None:
            c.value = value

    def return_error(self, value, opts):
        """The TclError a `return -code error` becomes."""
        e = TclError(to_str(value), to_str(opts.get("-errorcode", "NONE")))
        # catch's options start with return's own, in their order (iPtr->returnOpts)
        e.return_opts = {k: v for k, v in opts.items() if k != "-code" and k != "-level"}
        if "-errorstack" in opts:
            errorstack.given(e, to_list(opts["-errorstack"]))
        if "-errorinfo" in opts:
            e.errorinfo = to_str(opts["-errorinfo"])
            e.logged = True
            try:        # kept, as nothing logs it (TclProcessReturn)
                e.line = int(to_str(opts.get("-errorline", e.line)))
            except ValueError:
                pass
        return e

def _user_name():
    """The effective user's login name, as tclsh reads it (getpwuid), or ""."""
    try:
        import pwd
        return pwd.getpwuid(os.geteuid()).pw_name
    except (ImportError, KeyError):
        return ""


def _call_strargs(interp, func, argv):
    try:
        r = func(interp, [to_str(a) for a in argv])
    except TclError:
        raise
    except Exception as e:
        return command_exception(interp, e, argv)
    return result_value(r)


def result_value(r):
    """The Tcl value for what a Python command returned (internals.md):
    None is "", numbers as Tcl formats them (numpy scalars included, by
    the number protocols), Python lists and tuples as Tcl lists."""
    if r is None:
        return ""
    t = type(r)
    if t is str or t is int or t is float or t is TclList or t is TclDict:
        return r
    if t is bool:
        return int(r)
    if isinstance(r, (list, tuple)):
        return make_list([result_value(x) for x in r])
    if isinstance(r, str):
        return str(r)
    if isinstance(r, numbers.Integral):
        return int(r)
    if isinstance(r, numbers.Real):
        return float(r)
    return str(r)


def _global_name(name):
    """`name` qualified from the global namespace unless it names a namespace itself."""
    return name if "::" in name else "::" + name
