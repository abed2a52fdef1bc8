"""Procedures: proc apply tailcall rename, source expr exit (cf. tclProc.c,
tclBasic.c).  eval, uplevel and subst are in rqs.tcl.cmd_eval.
"""


import codecs
import errno

import rqs.tcl.frame_site as frame_site
from rqs.tcl.channels import posix_errorcode, posix_message, python_codec, system_encoding
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.compile import Unit
from rqs.tcl.errors import TclControl, TclError, TclExit
from rqs.tcl.errorstack import note_call
from rqs.tcl.execute import BREAK, RETURN, Sig, complete_return
from rqs.tcl.proc_leaf import leaf_frame
from rqs.tcl.state import Frame, Var, new_var
from rqs.tcl.values import TclList, join_list, quote_element, to_c_int, to_list, to_str

_new = object.__new__


def source_file(interp, path, encoding=None, main=False):
    """Read and evaluate a script file; like tclsh, in the system encoding by
    default.  `main`: the main script, whose `return` its caller completes
    (Interp._top_return) as tclsh completes one at the top level."""

    codec = python_codec(encoding or system_encoding())
    try:

        codecs.lookup(codec)
    except LookupError:
        raise TclError(f'unknown encoding "{encoding}"', f"TCL LOOKUP ENCODING {encoding}")
    try:
        with open(path, encoding=codec, errors="rqs-tcl", newline="") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise TclError(f'couldn\'t read file "{path}": no such file or directory',
                       "POSIX ENOENT {no such file or directory}")
    except IsADirectoryError:
        raise TclError(f'couldn\'t read file "{path}": illegal operation on a directory',
                       "POSIX EISDIR {illegal operation on a directory}")
    except PermissionError:
        raise TclError(f'couldn\'t read file "{path}": permission denied',
                       "POSIX EACCES {permission denied}")
    except (OSError, ValueError) as e:  # ValueError: a NUL in the name
        if not isinstance(e, OSError):
            e = OSError(errno.EINVAL, "invalid argument")
        raise TclError(f'couldn\'t read file "{path}": {posix_message(e)}',
                       posix_errorcode(e)) from None
    k = text.find("\x1a")
    if k >= 0:
        text = text[:k]
    # read with -translation auto, as Tcl's source: CRLF and a lone CR end lines
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    old = interp.script_file
    interp.script_file = path
    try:
        r = interp.eval_in(text, interp.frame, f'file "{path}"', direct=True)
    finally:
        interp.script_file = old
    if r.__class__ is Sig and r is RETURN and not main:
        value, code, level, opts = interp.ret
        if level <= 1:
            try:
                return complete_return(interp, value, code, opts)
            except TclError as e:
                e.logged = False        # the source command logs it, as a proc's caller does
                raise
        interp.ret = (value, code, level - 1, opts)
    return r


def cmd_source(interp, argv):
    args = [to_str(a) for a in argv[1:]]
    enc = None
    if len(args) == 3 and args[0] == "-encoding":
        enc = args[1]
        args = args[2:]
    if len(args) != 1:
        raise wrong_args("source ?-encoding name? fileName")
    return source_file(interp, args[0], enc)


def cmd_exit(interp, argv):
    if len(argv) > 2:
        raise wrong_args("exit ?returnCode?")
    code = to_c_int(argv[1]) if len(argv) == 2 else 0     # (TclGetIntFromObj)
    raise TclExit(code)


def cmd_expr(interp, argv):
    if len(argv) < 2:
        raise wrong_args("expr arg ?arg ...?")
    src = to_str(argv[1]) if len(argv) == 2 else " ".join(to_str(a) for a in argv[1:])
    try:
        return interp.compiler.expr(src)(interp.frame)
    except TclError as e:
        e.logged = False        # the expression was its own evaluation unit
        raise


class Proc:
    """A procedure: parameters, body source, compiled body (cached)."""

    def __init__(self, interp, name, params, body, ns):
        self.name = name
        self.body = body
        self.ns = ns
        self.params = params          # list of (name, default or None)
        self.has_args = bool(params) and params[-1][0] == "args"
        self.fixed = params[:-1] if self.has_args else params
        self.nreq = 0
        for i, (nm, d) in enumerate(self.fixed):
            if d is None:
                self.nreq = i + 1
        self.code = None
        self.compiler = interp.compiler
        self.epoch = interp.compiler.epoch
        # (a name given twice binds its first argument, as Tcl's: bind does it)
        simple = not self.has_args and all(d is None for _, d in params) and \
            len({nm for nm, _ in params}) == len(params)
        self.simple_names = tuple(nm for nm, _ in params) if simple else None
        # len(argv) of a call that binds by position alone (-1: never)
        self.argc = len(params) + 1 if simple else -1
        self.leaf = None            # the reused frame of a leaf body (rqs.tcl.proc_leaf)

    def usage(self, argv0):
        # each word quoted as a list's first element (Tcl_WrongNumArgs: {#})
        parts = [quote_element(argv0, True)]
        for nm, d in self.fixed:
            parts.append(quote_element(nm if d is None else f"?{nm}?", True))
        if self.has_args:
            parts.append("?arg ...?")
        return " ".join(parts)

    def compile(self):
        """The body's Unit for the current epoch (and whether it is a leaf)."""
        comp = self.compiler
        ep = comp.epoch[0]
        code = self.code = Unit(comp.compile_script(self.body, 0, True, tail=True), ep)
        self.leaf = leaf_frame(self, code)
        return code

    def call(self, interp, argv):
        """Invoke the procedure (the command function; a bound method is the
        quickest callable CPython has for this).  Frame and Var objects are
        built inline (no class call: CPython 3.11 does not specialize one)."""
        caller = interp.frame
        n = len(argv)
        code = self.code
        if code is None or code.epoch != self.epoch[0]:
            code = self.compile()
        if n == self.argc:
            # the common case: no defaults, no args, right count
            frame = self.leaf
            if frame is not None and frame.up is None and frame.code is code:
                if n > 3 or interp.depth >= interp.max_nesting:
                    return self.call_leaf(interp, argv, frame, caller)
                # call_leaf, inline for up to two arguments
                if n == 3:
                    a, b = frame.cells
                    a.value = argv[1]
                    b.value = argv[2]
                elif n == 2:
                    a = b = frame.cells[0]
                    a.value = argv[1]
                else:
                    a = b = None
                frame.ns = self.ns
                frame.level = caller.level + 1
                frame.up = caller
                frame.argv = argv
                interp.frame = frame
                try:
                    r = code.run(frame)
                except TclError as e:
                    self.error_trace(e, argv)
                    raise
                finally:
                    interp.frame = caller
                    frame.up = frame.argv = None
                    if a is not None:
                        a.value = b.value = None    # (the arguments are not kept alive)
                if r.__class__ is Sig:
                    return proc_signal(interp, r, argv)
                return r
            names = self.simple_names
            if n == 2:
                a = _new(Var)
                a.value = argv[1]
                a.arr = a.ns = None
                a.links = 0
                vars_ = {names[0]: a}
            elif n == 3:
                a = _new(Var)
                a.value = argv[1]
                a.arr = a.ns = None
                a.links = 0
                b = _new(Var)
                b.value = argv[2]
                b.arr = b.ns = None
                b.links = 0
                vars_ = {names[0]: a, names[1]: b}
            elif n == 1:
                vars_ = {}
            else:
                vars_ = {}
                i = 1
                for nm in names:
                    a = vars_[nm] = _new(Var)   # (new_var, inline)
                    a.value = argv[i]
                    a.arr = a.ns = None
                    a.links = 0
                    i += 1
        else:
            vars_ = self.bind(argv)
        frame = _new(Frame)
        frame.vars = vars_
        frame.ns = self.ns
        frame.level = caller.level + 1
        frame.up = caller
        frame.is_proc = True
        frame.argv = argv
        frame.proc = self
        frame.lam = None
        frame.links = False
        depth = interp.depth = interp.depth + 1
        if depth > interp.max_nesting:
            interp.depth -= 1
            raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
        interp.frame = frame
        try:
            r = code.run(frame)
        except TclError as e:
            self.error_trace(e, argv)
            raise
        except TclControl as e:
            r = interp.control_signal(e)
        finally:
            interp.frame = caller
            interp.depth -= 1
            if frame.links:
                frame.drop_links()
        if r.__class__ is Sig:
            if r is RETURN:
                ret = interp.ret
                if ret[1] == 0 and ret[2] == 1:
                    return ret[0]
            return proc_signal(interp, r, argv)
        return r

    __call__ = call

    def call_leaf(self, interp, argv, frame, caller):
        """A call of a leaf body (rqs.tcl.proc_leaf): it runs no command, so
        nothing can see or keep its frame, and one frame and its variables
        serve every call; `frame.up` is None while it is free."""
        if interp.depth >= interp.max_nesting:
            raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
        cells = frame.cells
        for i, c in enumerate(cells, 1):
            c.value = argv[i]
        frame.ns = self.ns
        frame.level = caller.level + 1
        frame.up = caller
        frame.argv = argv
        interp.frame = frame
        try:
            r = self.code.run(frame)
        except TclError as e:
            self.error_trace(e, argv)
            raise
        finally:
            interp.frame = caller
            frame.up = frame.argv = None
            for c in cells:
                c.value = None          # (the arguments are not kept alive)
        if r.__class__ is Sig:
            return proc_signal(interp, r, argv)
        return r

    def error_trace(self, e, argv):
        """Error `e` leaves a call: the trace line naming the procedure."""
        proc_error(e, argv)

    def bind(self, argv, skip=1, usage=None):
        """Local variables for a call whose arguments are argv[skip:]
        (defaults, args, arity errors: `usage(proc)` is the message's usage,
        by default the proc's own): the one binding every caller shares
        (Proc.call inlines the plain case, as TclOO's method call does)."""
        vars_ = {}
        end = len(argv)
        n = end - skip
        fixed = self.fixed
        nf = len(fixed)
        if n < self.nreq or (n > nf and not self.has_args):
            raise wrong_args(usage(self) if usage is not None else self.usage(to_str(argv[0])))
        i = skip
        for nm, d in fixed:
            if nm in vars_:
                i += 1                      # a name again: its first binding stands
                continue
            c = vars_[nm] = _new(Var)       # (new_var, inline)
            c.value = argv[i] if i < end else d
            c.arr = c.ns = None
            c.links = 0
            i += 1
        if self.has_args:
            vars_["args"] = new_var(TclList(list(argv[nf + skip:])) if n > nf else "")
        return vars_


def proc_error(e, argv):
    """Error `e` leaves a proc body called with argv: the trace line naming
    the procedure (tclsh cuts the name at 60 characters) and its error
    stack (rqs.tcl.errorstack), for every caller that runs a proc body."""
    name = to_str(argv[0])
    if len(name) > 60:
        name = name[:60] + "..."
    e.errorinfo += f'\n    (procedure "{name}" line {e.line})'
    e.logged = False
    note_call(e, argv)


def proc_signal(interp, r, argv):
    """What a proc (or apply) returns when its body ends with signal r."""
    if r is RETURN:
        value, code, level, opts = interp.ret
        if code == 0 and level == 1:
            return value                # a plain `return V`
        if code == "tailcall":
            return interp.call_command(value)
        level -= 1
        if level > 0:
            interp.ret = (value, code, level, opts)
            return RETURN
        if code == 1:
            e = interp.return_error(value, opts or {})
            e.logged = False
            raise e
        return complete_return(interp, value, code, opts)
    word = "break" if r is BREAK else "continue"
    e = TclError(f'invoked "{word}" outside of a loop', "TCL RESULT UNEXPECTED")
    name = to_str(argv[0])
    e.errorinfo = f'{e.message}\n    (procedure "{name}" line 1)'
    e.logged = False
    raise e


def run_body(interp, proc, frame, argv, where):
    """Run proc's body in `frame`, a new call frame its caller has made and
    bound (a TclOO method's, rqs.tcl.oo_call).  `where(frame)` names the
    body in an error trace, e.g. '(class "C" method "m"'; the line number
    is added to it."""
    code = proc.code
    compiler = proc.compiler
    if code is None or code.epoch != compiler.epoch[0]:
        ep = compiler.epoch[0]
        code = proc.code = Unit(compiler.compile_script(proc.body, 0, True, tail=True), ep)
    return run_frame(interp, code.run, frame, argv, where, argv)


def run_frame(interp, run, frame, argv, where, sig_argv):
    """Run a body's runner `run` in its new bound call frame: the protocol
    Proc.call follows after binding, which Proc.call keeps inline (the
    hottest path there is).  `where(frame)` starts the error trace's line;
    sig_argv names the body in the error of a stray break/continue."""
    depth = interp.depth = interp.depth + 1
    if depth > interp.max_nesting:
        interp.depth -= 1
        raise TclError("too many nested evaluations (infinite loop?)", "TCL LIMIT STACK")
    interp.frame = frame
    try:
        r = run(frame)
    except TclError as e:
        e.errorinfo += f"\n    {where(frame)} line {e.line})"
        e.logged = False
        note_call(e, argv)              # its error stack (rqs.tcl.errorstack)
        raise
    except TclControl as e:
        r = interp.control_signal(e)
    finally:
        interp.frame = frame.up
        interp.depth -= 1
        if frame.links:
            frame.drop_links()
    if r.__class__ is Sig:
        return proc_signal(interp, r, sig_argv)
    return r


def _parse_params(spec):
    params = []
    for p in to_list(spec):
        parts = to_list(p)
        if not parts or not to_str(parts[0]):
            raise TclError('argument with no name', "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        if len(parts) > 2:
            raise TclError(f'too many fields in argument specifier "{to_str(p)}"',
                           "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        pname = to_str(parts[0])
        if "::" in pname:
            raise TclError(f'formal parameter "{pname}" is not a simple name',
                           "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        if pname.endswith(")") and "(" in pname:
            raise TclError(f'formal parameter "{pname}" is an array element',
                           "TCL OPERATION PROC FORMALARGUMENTFORMAT")
        params.append((pname, parts[1] if len(parts) == 2 else None))
    return params


def cmd_proc(interp, argv):
    if len(argv) != 4:
        raise wrong_args("proc name args body")
    name = to_str(argv[1])
    head, tail = interp.split_qualified(name)
    if head is None:
        ns = interp.frame.ns
    else:
        ns = interp.find_namespace(head, None)
        if ns is None:
            raise TclError(f"can't create procedure \"{name}\": unknown namespace",
                           "TCL LOOKUP NAMESPACE " + head)
    try:
        params = _parse_params(argv[2])
    except TclError as e:             # Tcl_ProcObjCmd's note on TclCreateProc's errors
        e.errorinfo = f'{e.message}\n    (creating proc "{tail}")'
        e.logged = False
        raise
    proc = Proc(interp, tail, params, to_str(argv[3]), ns)
    if interp.script_file:
        # where the body is in its file, for info frame (B16)
        proc.site = frame_site.definition_site(interp, proc.body)
    target = ns.qualify(tail)
    interp.add_command(target, proc.call, proc=proc)
    return ""


def cmd_tailcall(interp, argv):
    f = interp.frame
    if not f.is_proc:
        raise TclError("tailcall can only be called from a proc, lambda or method",
                       "TCL TAILCALL ILLEGAL")
    if len(argv) < 2:
        raise wrong_args("tailcall command ?arg ...?")
    # resolve the command now, in the proc's namespace
    cmdname = to_str(argv[1])
    cmd = interp.lookup_command(cmdname)
    target = list(argv[1:])
    if cmd is not None:
        target[0] = cmd.fullname()
    interp.ret = (target, "tailcall", 1, None)
    return RETURN


def cmd_apply(interp, argv):
    if len(argv) < 2:
        raise wrong_args("apply lambdaExpr ?arg ...?")
    lam = argv[1]
    # a lambda's Proc is kept by its text (as Tcl keeps it in the value's
    # internal representation): parsed once, its namespace looked up anew
    key = to_str(lam)
    hit = interp.lambdas.get(key)
    if hit is None:
        hit = _parse_lambda(lam)
    proc, nsname = hit[0], hit[1]
    ns = interp.global_ns
    if nsname is not None:
        ns = interp.find_namespace(nsname, interp.global_ns)
        if ns is None:
            raise TclError(f'namespace "{nsname}" not found',
                           join_list(["TCL", "LOOKUP", "NAMESPACE", nsname]))
    if proc is None or proc.ns is not ns:
        proc = Proc(interp, "lambda", hit[2], hit[3], ns)
        if len(interp.lambdas) > 1000:
            interp.lambdas.clear()
        interp.lambdas[key] = (proc, nsname, hit[2], hit[3])
    return _apply_call(interp, proc, argv, lam)


def _parse_lambda(lam):
    """(None, namespace name or None, params, body) of a lambda term."""
    try:
        parts = to_list(lam)
    except TclError:
        parts = ()                      # not a list: SetLambdaFromAny's own message
    if len(parts) not in (2, 3):
        raise TclError(f"can't interpret \"{to_str(lam)}\" as a lambda expression",
                       "TCL VALUE LAMBDA")
    try:
        params = _parse_params(parts[0])
    except TclError as e:
        e.errorinfo = f'{e.message}\n    (parsing lambda expression "{to_str(lam)}")'
        e.logged = False
        raise
    nsname = None
    if len(parts) == 3:
        nsname = to_str(parts[2])
        if not nsname.startswith("::"):
            nsname = "::" + nsname
    return None, nsname, params, to_str(parts[1])


def _apply_call(interp, proc, argv, lam):
    """Call a lambda: bound as a proc (Proc.bind), run as one (run_frame)
    with its body compiled once per body text."""
    vars_ = proc.bind(argv, 2, _lambda_usage)
    frame = Frame(vars_, proc.ns, interp.frame.level + 1, interp.frame, True, argv, proc)
    frame.lam = lam
    return run_frame(interp, interp.compiler.proc_body(proc.body), frame, argv,
                     _lambda_where, ["apply"])


def _lambda_usage(proc):
    return proc.usage("lambdaExpr").replace("lambdaExpr", "apply lambdaExpr", 1)


def _lambda_where(frame):
    return f'(lambda term "{_lambda_text(frame.lam)}"'


def _lambda_text(lam):
    """The lambda as MakeLambdaError quotes it: 60 bytes of Tcl's UTF-8 (NUL
    is C0 80 there), whole characters, then '...'."""
    t = to_str(lam)
    b = t.encode("utf-8", "surrogatepass").replace(b"\0", b"\xc0\x80")
    if len(b) <= 60:
        return t
    k = 60
    while k > 0 and b[k] & 0xC0 == 0x80:      # a character cut in two is left out
        k -= 1
    return b[:k].replace(b"\xc0\x80", b"\0").decode("utf-8", "surrogatepass") + "..."


def cmd_rename(interp, argv):
    if len(argv) != 3:
        raise wrong_args("rename oldName newName")
    new = to_str(argv[2])
    interp.rename_command(to_str(argv[1]), new)
    if new:
        cmd = interp.lookup_command(new)
        if cmd is not None and cmd.proc is not None and hasattr(cmd.proc, "ns"):
            cmd.proc.ns = cmd.ns        # a proc runs in the namespace it was renamed into
    return ""


COMMANDS = {
    "source": cmd_source, "exit": cmd_exit, "expr": cmd_expr, "proc": cmd_proc, "tailcall": cmd_tailcall,
    "apply": cmd_apply, "rename": cmd_rename,
}


# info frame finds proc bodies and sourced files on the Python stack by these
frame_site.mark_units((Proc.call, _apply_call), source_file)
