"""The runners of compiled scripts (rqs.tcl.compile): the closure that
runs a unit's command closures in order, returns early on a control signal,
and logs the failing command once per unit ("while executing").

A runner of one, two or n commands; a runner other than the empty one or a
syntax error's carries `parts` = (commands, texts, lines), so a loop that
generates its own source (rqs.tcl.loop_gen) can run the commands itself.
"""

from rqs.tcl.errors import TclError
from rqs.tcl.execute import BREAK, CONTINUE, RETURN, Sig, command_exception, log_error
from rqs.tcl.values import make_list

def _empty_runner(f):
    return ""


_empty_runner.parts = ((), (), ())


# code objects of the closures that run a unit's commands (info frame reads
# their locals t0/l0 or texts/lines/i off the Python stack, rqs.tcl.info_frame)
RUNNER_CODES = set()


def _runner(fn):
    RUNNER_CODES.add(fn.__code__)
    return fn


def too_deep(f):
    # a script nested too deep compiles to this error, raised when it runs
    raise TclError("too many nested compilations (infinite loop?)", "TCL LIMIT STACK")


def make_runner(cmds, texts, lines, interp, direct=False, tail=False):
    """The runner for a list of command closures.  With `direct` (Tcl_EvalEx,
    used for a file's top level) each command is a unit of its own, so every
    level of command substitution logs its command."""
    n = len(cmds)
    if n == 0:
        return _empty_runner
    if n == 1 and not direct and not hasattr(cmds[0], "syntax"):
        # the body of most loops and ifs: a loop may call the one command
        # directly (run1.single) and save a Python call per iteration
        c0 = cmds[0]
        t0 = texts[0]
        l0 = lines[0]
        tail = getattr(c0, "tail_expr", None)
        if tail is not None:
            return _tail_expr_runner(c0, t0, l0, tail, interp)

        def run1(f):
            try:
                r = c0(f)
                if r is BREAK or r is CONTINUE:
                    interp.sig_cmd = (t0, l0)
                return r
            except TclError as e:
                if not e.logged:
                    log_error(e, t0, l0)
                raise
            except Exception as exc:
                # raised inside an inline-compiled command
                return inline_exception(interp, exc, t0, l0)
        run1.single = (c0, t0, l0)
        run1.parts = ((c0,), (t0,), (l0,))
        return _runner(run1)
    if n == 2 and not direct and not any(hasattr(c, "syntax") for c in cmds):
        run2 = _two_runner(cmds, texts, lines, interp, tail)
        if not tail:
            run2.parts = (tuple(cmds), tuple(texts), tuple(lines))
        return _runner(run2)
    cmds = tuple(cmds)

    def run(f):
        i = 0
        try:
            r = ""
            for c in cmds:
                r = None
                r = c(f)
                if r.__class__ is Sig:
                    # (a file's top level: the main script's top level treats a
                    # return as the command's result, Interp._top_return)
                    if r is not RETURN or direct:
                        interp.sig_cmd = (texts[i], lines[i])
                    return r
                i += 1
            return r
        except TclError as e:
            if not e.logged:
                log_error(e, texts[i], lines[i])
                if e.syntax:
                    # Tcl compiles a syntax error into the bytecode of the command
                    # around it, which logs it again as the command it is in
                    e.syntax = False
                    e.logged = False
                    # its options as compiled in (INST_SYNTAX's, -errorstack
                    # then after them), and its INNER: syntax msg options
                    e.return_opts = {"-code": 1, "-level": 0, "-errorcode": e.errorcode,
                                     "-errorinfo": e.errorinfo, "-errorline": lines[i]}
                    e.inner = make_list(["syntax", e.message, make_list(
                        [x for kv in e.return_opts.items() for x in kv])])
            if direct:
                e.line = lines[i]
                e.logged = False
            raise
        except Exception as exc:
            # raised inside an inline-compiled command
            return inline_exception(interp, exc, texts[i], lines[i])
    if not direct and not any(hasattr(c, "syntax") for c in cmds):
        run.parts = (cmds, tuple(texts), tuple(lines))
    return _runner(run)


def _two_runner(cmds, texts, lines, interp, tail):
    """The runner of two commands (the commonest proc body), unrolled: the
    generic loop's work less its bookkeeping.  `i` (with texts, lines) names
    the running command for info frame, as in the generic runner.  In a proc
    body (tail), a first command `if {c} {return $v}` whose clause is taken
    yields the value itself, as the proc would (no return signal), and a
    final `return [expr {...}]` is evaluated here (a Python call less)."""
    c0, c1 = cmds
    guard = getattr(c0, "guard_return", None) if tail else None
    if guard is not None:
        cond, name, g, bt, bl, EPOCH, ep = guard
        read_var = interp.read_var
    te = getattr(c1, "tail_expr", None)
    if te is not None:
        e1, t1, l1, EPOCH1, ep1 = te

    def run2(f):
        i = 0
        try:
            if guard is not None and EPOCH[0] == ep:
                if cond(f):
                    try:
                        if name is not None:
                            c = f.vars.get(name)
                            if c is not None:
                                v = c.value
                                if v is not None:
                                    return v
                            return read_var(f, name)
                        return g(f)
                    except TclError as e:
                        if not e.logged:
                            log_error(e, bt, bl)    # as the return command
                        raise
            else:
                r = c0(f)
                if r.__class__ is Sig:
                    if r is not RETURN:
                        interp.sig_cmd = (texts[0], lines[0])
                    return r
            i = 1
            if te is not None and EPOCH1[0] == ep1:
                try:
                    return e1(f)
                except TclError as e:
                    if not e.logged:
                        log_error(e, t1, l1)        # as the [expr] command
                    raise
            r = c1(f)
            if r.__class__ is Sig and r is not RETURN:
                interp.sig_cmd = (texts[1], lines[1])
            return r
        except TclError as e:
            if not e.logged:
                log_error(e, texts[i], lines[i])
            raise
        except Exception as exc:
            # raised inside an inline-compiled command
            return inline_exception(interp, exc, texts[i], lines[i])
    return run2


def _tail_expr_runner(c0, t0, l0, tail, interp):
    """The runner of a body that is one `return [expr {...}]` (c0, made by
    Compiler._tail_return): run1 and c0 in one closure, a Python call less
    per proc call; c0 itself once `return` or `expr` is redefined."""
    e, ti, li, EPOCH, ep = tail

    def run1_expr(f):
        try:
            if EPOCH[0] == ep:
                try:
                    return e(f)
                except TclError as err:
                    if not err.logged:
                        log_error(err, ti, li)      # as the [expr] command
                    raise
            r = c0(f)
            if r is BREAK or r is CONTINUE:
                interp.sig_cmd = (t0, l0)
            return r
        except TclError as err:
            if not err.logged:
                log_error(err, t0, l0)
            raise
        except Exception as exc:
            return inline_exception(interp, exc, t0, l0)
    run1_expr.single = (c0, t0, l0)
    return _runner(run1_expr)


def inline_exception(interp, exc, text, line):
    """What a Python exception out of an inline-compiled command means: the
    same as out of any command (execute.command_exception), so `catch` and
    `try` see an internal error as a Tcl error; logged as that command."""
    try:
        return command_exception(interp, exc, text.split(None, 1)[:1] or ["?"])
    except TclError as e:
        if not e.logged:
            log_error(e, text, line)
        raise
