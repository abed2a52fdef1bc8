"""`trace`: variable, command and execution traces (cf. tclTrace.c).

Variable traces are kept by rqs.tcl.trace.  Command traces (rename,
delete) and execution traces (enter, leave, enterstep, leavestep) hang on
the Command as a CommandTraces; execution traces wrap the command's
function, so an untraced command is called exactly as before.  A traced
command that the compiler inlines (`set`, `incr`, ...) is marked shadowed,
so compiled code calls it through its (wrapped) function.

Step traces (enterstep/leavestep) run for every command called, at any
depth, while the traced command runs: during that time every command is
called through a step wrapper (installed on all commands while any step
trace is running, and inlining is off).
"""

from rqs.tcl.cmdargs import choice_list, get_index, wrong_args
from rqs.tcl.errors import TclBreak, TclContinue, TclError, TclReturn
from rqs.tcl.execute import BREAK, CONTINUE, RETURN, Sig
import rqs.tcl.compile_vars as compile_vars
import rqs.tcl.trace as vtrace
from rqs.tcl.values import join_list, make_list, to_list, to_str

def _closures(func, *names):
    """The code objects of the closures `names` made inside `func`."""
    return {c for c in func.__code__.co_consts if getattr(c, "co_name", None) in names}


# the compiled append/lappend read a traced variable's value without a read
# trace of their own; the compiled incr fires it before it calls incr_value
vtrace.QUIET |= _closures(compile_vars.compile_append, "append")
vtrace.QUIET |= _closures(compile_vars.compile_lappend, "lappend")
vtrace.PRE_READ |= _closures(compile_vars.compile_incr, "incr", "incr_dyn", "incr_elem")

EXEC_OPS = ("enter", "leave", "enterstep", "leavestep")
_VAR_OPS = ("array", "read", "unset", "write")     # in the order errors list them
CMD_OPS = ("delete", "rename")


def _ops(word, names):
    """The set of operations in opList `word` (each a unique prefix of one
    of `names`); tclsh's errors, which list the names in their order here."""
    items = [to_str(x) for x in to_list(word)]
    if not items:
        raise TclError(f'bad operation list "": must be one or more of '
                       f'{choice_list(names)}', "TCL OPERATION TRACE NOOPS")
    return {get_index(it, names, "operation") for it in items}


# ---------------------------------------------------------------- commands
class CommandTraces:
    """The rename/delete and execution traces of one command."""

    def __init__(self, cmd):
        self.cmd = cmd
        self.traces = []            # [ops set, command prefix], most recent first
        self.orig = None            # the command's own function while wrapped
        self.active = False
        self.shadowed = None        # the compiler whose inlining of it was stopped

    def _run(self, interp, words, op):
        for t in [t for t in self.traces if op in t[0]]:
            if t not in self.traces:
                continue            # removed by an earlier trace
            script = t[1] + " " + to_str(make_list(words + [op]))
            interp.eval_unit(script, interp.frame)

    def renamed(self, interp, old, new):
        self._guarded(interp, [old, new], "rename")

    def deleted(self, interp, cmd):
        cmd.traces = None           # once: a trace that deletes it again finds none
        if any("delete" in t[0] for t in self.traces):
            self._guarded(interp, [cmd.fullname(), ""], "delete")

    def _guarded(self, interp, words, op):
        if self.active:
            return
        self.active = True
        try:
            self._run(interp, words, op)
        except TclError:
            pass                    # errors of command traces are ignored, as in Tcl
        finally:
            self.active = False

    # -- execution traces --
    def wrap(self, interp):
        cmd = self.cmd
        if self.orig is not None:
            return
        self.orig = cmd.func
        me = self

        def traced(interp, argv):
            return me.call(interp, argv)
        cmd.func = traced
        comp = interp.compiler
        if cmd.ns is interp.global_ns and cmd.name in comp.inline and \
                cmd.name not in comp.shadowed:
            comp.shadowed.add(cmd.name)
            comp.epoch[0] += 1
            self.shadowed = comp

    def unwrap(self):
        if self.orig is not None and not any(set(t[0]) & set(EXEC_OPS) for t in self.traces):
            self.cmd.func = self.orig
            self.orig = None
            comp = self.shadowed
            if comp is not None:
                # compiled inline again, as before the trace
                comp.shadowed.discard(self.cmd.name)
                comp.epoch[0] += 1
                self.shadowed = None

    def call(self, interp, argv):
        orig = self.orig
        if self.active or orig is None:
            return orig(interp, argv) if orig is not None else self.cmd.func(interp, argv)
        text = to_str(make_list(argv))
        enter = [t for t in self.traces if "enter" in t[0]]
        leave = [t for t in reversed(self.traces) if "leave" in t[0]]
        steps = [t for t in self.traces if {"enterstep", "leavestep"} & t[0]]
        for t in enter:
            self._exec_trace(interp, t, [text, "enter"], text, "enter")
        if self.cmd.deleted:
            # an enter trace deleted it: Tcl looks the command up again
            name = to_str(argv[0])
            raise TclError(f'invalid command name "{name}"',
                           join_list(["TCL", "LOOKUP", "COMMAND", name]))
        if steps:
            r, code, result, exc = _stepping(interp, steps, lambda: _call(orig, interp, argv))
        else:
            r, code, result, exc = _call(orig, interp, argv)
        for t in leave:
            self._exec_trace(interp, t, [text, str(code), to_str(result), "leave"], text, "leave")
        if exc is not None:
            raise exc
        return r

    def _exec_trace(self, interp, t, words, text, op):
        if t not in self.traces:
            return
        self.active = True
        try:
            interp.eval_unit(t[1] + " " + to_str(make_list(words)), interp.frame)
        except TclError as e:
            e.errorinfo = e.errorinfo + f'\n    ({op} trace on "{text}")'
            e.logged = True
            raise
        finally:
            self.active = False


def _call(func, interp, argv):
    """(value, code, result, exception to re-raise) of one command call."""
    try:
        r = func(interp, argv)
    except TclError as e:
        return None, 1, e.message, e
    except TclReturn as e:
        return None, 2, e.value, e
    except TclBreak as e:
        return None, 3, "", e
    except TclContinue as e:
        return None, 4, "", e
    if r.__class__ is Sig:
        code = 2 if r is RETURN else 3 if r is BREAK else 4
        return r, code, interp.ret[0] if r is RETURN and interp.ret else "", None
    return r, 0, "" if r is None else r, None


# ---------------------------------------------------------------- steps
def _stepping(interp, steps, run):
    """Run `run` with every command call reported to the step traces."""
    st = interp.assoc.setdefault("trace.steps", {"stack": [], "saved": None})
    st["stack"].append(steps)
    if st["saved"] is None:
        _wrap_all(interp, st)
    try:
        return run()
    finally:
        st["stack"].pop()
        if not st["stack"]:
            _unwrap_all(interp, st)


def _all_commands(ns):
    yield from ns.commands.values()
    for ch in ns.children.values():
        yield from _all_commands(ch)


def _wrap_all(interp, st):
    saved = {}
    comp = interp.compiler
    st["shadowed"] = set(comp.shadowed)
    comp.shadowed.update(comp.inline)
    comp.epoch[0] += 1
    for cmd in _all_commands(interp.global_ns):
        saved[cmd] = cmd.func
        cmd.func = _step_wrapper(interp, st, cmd.func)
    st["saved"] = saved


def _unwrap_all(interp, st):
    for cmd, func in st["saved"].items():
        cmd.func = func
    st["saved"] = None
    comp = interp.compiler
    comp.shadowed -= set(comp.inline) - st["shadowed"]
    comp.epoch[0] += 1


def _step_wrapper(interp, st, func):
    def stepped(interp, argv):
        stack = st["stack"]
        if not stack or st.get("busy"):
            return func(interp, argv)
        steps = stack[-1]
        text = to_str(make_list(argv))
        _step_traces(interp, st, [t for t in steps if "enterstep" in t[0]],
                     [text, "enterstep"])
        r, code, result, exc = _call(func, interp, argv)
        _step_traces(interp, st, [t for t in reversed(steps) if "leavestep" in t[0]],
                     [text, str(code), to_str(result), "leavestep"])
        if exc is not None:
            raise exc
        return r
    return stepped


def _step_traces(interp, st, traces, words):
    for t in traces:
        st["busy"] = True
        try:
            interp.eval_unit(t[1] + " " + to_str(make_list(words)), interp.frame)
        finally:
            st["busy"] = False


# ---------------------------------------------------------------- the command
def _command(interp, name):
    cmd = interp.lookup_command(name)
    if cmd is None:
        raise TclError(f'unknown command "{name}"', join_list(["TCL", "LOOKUP", "COMMAND", name]))
    return cmd


def _add(interp, argv):
    kind = _kind(argv, "add")
    name, ops, prefix = to_str(argv[3]), argv[4], to_str(argv[5])
    if kind == "variable":
        vtrace.add_trace(interp, name, _ops(ops, _VAR_OPS), prefix)
        return ""
    names = EXEC_OPS if kind == "execution" else CMD_OPS
    opset = _ops(ops, names)
    cmd = _command(interp, name)
    if cmd.traces is None:
        cmd.traces = CommandTraces(cmd)
    cmd.traces.traces.insert(0, [frozenset(opset), prefix])
    if kind == "execution":
        cmd.traces.wrap(interp)
    return ""


def _remove(interp, argv):
    kind = _kind(argv, "remove")
    name, ops, prefix = to_str(argv[3]), argv[4], to_str(argv[5])
    if kind == "variable":
        vtrace.remove_trace(interp, name, _ops(ops, _VAR_OPS), prefix)
        return ""
    opset = frozenset(_ops(ops, EXEC_OPS if kind == "execution" else CMD_OPS))
    cmd = _command(interp, name)
    tr = cmd.traces
    if tr is not None:
        for t in tr.traces:
            if t[0] == opset and t[1] == prefix:
                tr.traces.remove(t)
                break
        tr.unwrap()
    return ""


def _info(interp, argv):
    if len(argv) < 3:
        raise wrong_args("trace info type name")
    kind = get_index(to_str(argv[2]), ["execution", "command", "variable"], "option")
    if len(argv) != 4:
        raise wrong_args(f"trace info {kind} name")
    name = to_str(argv[3])
    if kind == "variable":
        return make_list([make_list([make_list(t.ops_list()), t.command])
                          for t in vtrace.traces_of(interp, name)])
    cmd = _command(interp, name)
    names = EXEC_OPS if kind == "execution" else ("rename", "delete")
    out = []
    for ops, prefix in (cmd.traces.traces if cmd.traces is not None else []):
        mine = [op for op in names if op in ops]
        if mine:
            out.append(make_list([make_list(mine), prefix]))
    return make_list(out)


def _kind(argv, sub):
    if len(argv) < 3:
        raise wrong_args(f"trace {sub} type ?arg ...?")
    kind = get_index(to_str(argv[2]), ["execution", "command", "variable"], "option")
    if len(argv) != 6:
        raise wrong_args(f"trace {sub} {kind} name opList command")
    return kind


def _legacy_ops(word):
    s = to_str(word)
    if not s or any(ch not in "rwua" for ch in s):
        raise TclError(f'bad operations "{s}": should be one or more of rwua',
                       "TCL OPERATION TRACE BADOPS")
    return {vtrace.LEGACY_LETTERS[ch] for ch in s}


def _variable(interp, argv):
    if len(argv) != 5:
        raise wrong_args("trace variable name ops command")
    vtrace.add_trace(interp, to_str(argv[2]), _legacy_ops(argv[3]), to_str(argv[4]),
                     legacy=True)
    return ""


def _vdelete(interp, argv):
    if len(argv) != 5:
        raise wrong_args("trace vdelete name ops command")
    vtrace.remove_trace(interp, to_str(argv[2]), _legacy_ops(argv[3]), to_str(argv[4]))
    return ""


def _vinfo(interp, argv):
    if len(argv) != 3:
        raise wrong_args("trace vinfo name")
    out = []
    for t in vtrace.traces_of(interp, to_str(argv[2])):
        letters = "".join(ch for ch in "rwua" if vtrace.LEGACY_LETTERS[ch] in t.ops)
        out.append(make_list([letters, t.command]))
    return make_list(out)


_SUBS = {"add": _add, "info": _info, "remove": _remove, "variable": _variable,
         "vdelete": _vdelete, "vinfo": _vinfo}


def cmd_trace(interp, argv):
    if len(argv) < 2:
        raise wrong_args("trace option ?arg ...?")
    sub = get_index(to_str(argv[1]), list(_SUBS), "option")
    return _SUBS[sub](interp, argv)


COMMANDS = {"trace": cmd_trace}
