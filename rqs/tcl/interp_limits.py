"""`interp limit`: command and time limits of a child (tclInterp.c).

Limits are checked by a Python profile function installed only while a
limited child evaluates (see `Limits`): a runaway script, even `while 1 {}`,
gets Tcl's own `command count limit exceeded` or `time limit exceeded`
error.  The command count is approximate: it counts evaluation steps, at
least one per command, so a limit stops a script no later than Tcl would.
Nothing here runs on the evaluation path of an interpreter without limits.
"""

import sys
import threading
import time

import rqs.tcl.loop_gen as loop_gen
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.interp_record import _get_int, record
from rqs.tcl.values import make_dict, to_str

class Limits:
    """The command and time limits of one interpreter.

    While the interpreter evaluates with a limit set, a profile function
    counts the calls of the compiled code and the command functions (an
    inline `while 1 {}` makes such calls too) and checks the limits.  A
    profile function that raises is switched off by Python; a one-shot
    trace function switches it back on at the next call, so a `catch` in
    the child cannot outrun an exceeded limit."""

    def __init__(self, interp):
        self.interp = interp
        self.cmd_value = None
        self.cmd_granularity = 1
        self.cmd_handlers = {}      # owner interp -> script
        self.time_limit = None      # seconds since the epoch (float)
        self.time_granularity = 10
        self.time_handlers = {}
        self.count = 0
        self.ticks = 0
        self.exceeded = False
        self.depth = 0              # evals of this interpreter under way

    def active(self):
        return self.cmd_value is not None or self.time_limit is not None

    def run(self, func):
        old_profile = sys.getprofile()
        old_trace = sys.gettrace()
        if not self.depth:
            # an exceeded limit holds to the end of the eval that exceeded it
            self.exceeded = False
        # Tcl checks before each command the limits whose granularity its ticker
        # meets: one of granularity 1 at once, others further on (so an expired
        # time limit of the default granularity, 10, lets a one-command eval through)
        self.check(self.cmd_granularity == 1, self.time_granularity == 1)
        hook = self._hook

        def rearm(frame, event, arg):
            sys.settrace(old_trace)
            sys.setprofile(hook)
        self.rearm = rearm
        # a coroutine started meanwhile (its own thread, rqs.tcl.coroutine) is
        # this interpreter's code too: its thread starts with the hook
        old_thread_profile = threading.getprofile()
        threading.setprofile(hook)
        sys.setprofile(hook)
        loop_gen.POLL[0] += 1       # generated loops call a counted tick() per command
        self.depth += 1
        try:
            return func()
        finally:
            self.depth -= 1
            loop_gen.POLL[0] -= 1
            sys.setprofile(old_profile)
            sys.settrace(old_trace)
            threading.setprofile(old_thread_profile)

    def _hook(self, frame, event, arg):
        if event != "call":
            return
        if not _counts(frame.f_code):
            return
        self.count += 1
        self.ticks += 1
        if self.ticks >= 64 or self.exceeded or \
                (self.cmd_value is not None and self.count > self.cmd_value):
            # once exceeded, every step fails until the limit is raised
            self.ticks = 0
            try:
                sys.setprofile(None)
                self.check()
            except TclError:
                self.exceeded = True
                sys.settrace(self.rearm)
                raise
            self.exceeded = False
            sys.setprofile(self._hook)

    def check(self, commands=True, time_limit=True):
        """Raise Tcl's limit error when a limit is exceeded (after its
        handlers had their chance to raise it)."""
        if commands and self.cmd_value is not None and self.count > self.cmd_value:
            self._call_handlers(self.cmd_handlers)
            if self.cmd_value is not None and self.count > self.cmd_value:
                raise TclError("command count limit exceeded", "TCL LIMIT COMMANDS")
        if time_limit and self.time_limit is not None and time.time() >= self.time_limit:
            self._call_handlers(self.time_handlers)
            if self.time_limit is not None and time.time() >= self.time_limit:
                raise TclError("time limit exceeded", "TCL LIMIT TIME")

    def _call_handlers(self, handlers):
        for owner, script in list(handlers.items()):
            if record(owner).deleted:
                continue
            try:
                owner.eval_unit(script, owner.global_frame)
            except TclError:
                pass            # a failing handler leaves the limit as it is


_COUNTED = set()


def _counts(code):
    """Whether a call of `code` is a step of Tcl evaluation (compiled code or
    a command function)."""
    return code.co_filename in _COUNTED or code.co_name.startswith("cmd_")


def _counted_files():
    import rqs.tcl.compile as compile_mod
    import rqs.tcl.compile_control as compile_control
    import rqs.tcl.compile_runners as compile_runners
    import rqs.tcl.compile_vars as compile_vars
    for module in (compile_mod, compile_control, compile_runners, compile_vars, loop_gen):
        _COUNTED.add(module.__file__)


_counted_files()


_LIMIT_USAGE = "interp limit path limitType ?-option value ...?"


def _limit(interp, child, args, usage_head):
    if not args:
        raise wrong_args(f"{usage_head} limitType ?-option value ...?")
    kind = get_index(to_str(args[0]), ["commands", "time"], "limit type")
    if child is interp:
        raise TclError("limits on current interpreter inaccessible",
                       "TCL OPERATION INTERP SELF")
    rec = record(child)
    if rec.limits is None:
        rec.limits = Limits(child)
    lim = rec.limits
    if kind == "commands":
        names = ["-command", "-granularity", "-value"]
    else:
        names = ["-command", "-granularity", "-milliseconds", "-seconds"]
    opts = args[1:]

    def value_of(name):
        if name == "-command":
            handlers = lim.cmd_handlers if kind == "commands" else lim.time_handlers
            return handlers.get(interp, "")
        if name == "-granularity":
            return lim.cmd_granularity if kind == "commands" else lim.time_granularity
        if name == "-value":
            return "" if lim.cmd_value is None else lim.cmd_value
        if lim.time_limit is None:
            return ""
        ms = int(round(lim.time_limit * 1000))
        return ms // 1000 if name == "-seconds" else ms % 1000

    if not opts:
        return make_dict({n: value_of(n) for n in names})
    if len(opts) == 1:
        return value_of(get_index(to_str(opts[0]), names, "option"))
    if len(opts) % 2:
        raise wrong_args(f"{usage_head} {to_str(args[0])} ?-option value ...?")
    pending = {}
    for k in range(0, len(opts), 2):
        name = get_index(to_str(opts[k]), names, "option")
        word = opts[k + 1]
        s = to_str(word)
        if name == "-command":
            pending[name] = s
            continue
        if s == "" and name != "-granularity":
            pending[name] = None
            continue
        n = _get_int(word)
        if name == "-granularity" and n < 1:
            raise TclError("granularity must be at least 1", "TCL OPERATION INTERP BADVALUE")
        if name == "-value" and n < 0:
            raise TclError("command limit value must be at least 0",
                           "TCL OPERATION INTERP BADVALUE")
        if name == "-seconds" and n < 0:
            raise TclError("seconds must be at least 0", "TCL OPERATION INTERP BADVALUE")
        if name == "-milliseconds" and n < 0:
            raise TclError("milliseconds must be at least 0", "TCL OPERATION INTERP BADVALUE")
        pending[name] = n
    for name, value in pending.items():
        if name == "-command":
            handlers = lim.cmd_handlers if kind == "commands" else lim.time_handlers
            if value:
                handlers[interp] = value
            else:
                handlers.pop(interp, None)
        elif name == "-granularity":
            if kind == "commands":
                lim.cmd_granularity = value
            else:
                lim.time_granularity = value
        elif name == "-value":
            lim.cmd_value = value
    if kind == "time" and ("-seconds" in pending or "-milliseconds" in pending):
        secs = pending["-seconds"] if "-seconds" in pending else value_of("-seconds")
        millis = pending["-milliseconds"] if "-milliseconds" in pending \
            else value_of("-milliseconds")
        if secs is None or (secs == "" and millis in (None, "")):
            lim.time_limit = None       # `-seconds {}` lifts the time limit
        else:
            lim.time_limit = (secs or 0) + (millis or 0) / 1000.0
    return ""
