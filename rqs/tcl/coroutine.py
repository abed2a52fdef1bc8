"""Coroutines: coroutine, yield, yieldto, info coroutine (cf. tclBasic.c's NRE
coroutines).

The interpreter is recursive Python, so a suspended coroutine needs a Python
stack of its own: each coroutine runs its command on a thread of its own.
Control passes between that thread and whoever resumed it through two
locks, one each way, so exactly one of them runs at any time and the
interpreter needs no locking.  (A generator design would have to turn every
command that can reach `yield` into a generator: all of them.)

The interpreter's execution context (`interp.frame`, `interp.depth`,
`interp.coroutine`) is swapped at each switch, by the thread that is about
to wait, so that a coroutine's frames run from level #0 up as in tclsh
(`info level`, `uplevel` see the coroutine's own stack, not its caller's).

Ctrl-C: only the main thread gets SIGINT; while it waits for a coroutine it
passes the KeyboardInterrupt on to the thread that runs, whose stack
unwinds as any interrupted script does, and the interrupt then goes on in
the resumer.  Deleting a suspended coroutine (`rename c {}`) resumes it with
an exception that unwinds its stack without running any Tcl script (as
tclsh, which runs no catch or finally clause of a deleted coroutine).

With `greenlet` importable (and USE_GREENLET true) a coroutine runs on a
greenlet instead: a stack of its own on the same thread, switched to and
from in a fraction of a thread hand-off's time.  A Ctrl-C then simply
interrupts whatever runs, as in plain code.  The thread design is kept for
where greenlet is missing.

Faster still, a coroutine of a simple generator proc runs as a Python
generator on its resumer's stack (rqs.tcl.coroutine_gen; `gen` below):
no switch at all.  Should its body need a stack of its own later on, the
generator goes on on a greenlet or thread as above (`body_gen`).
"""

import ctypes
import signal
import threading
import _thread

import rqs.tcl.coroutine_gen as coroutine_gen
from rqs.tcl.coroutine_gen import MIGRATE
from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError, TclReturn
from rqs.tcl.execute import Sig, log_error
from rqs.tcl.values import join_list, make_list, to_str

try:
    import greenlet
    from greenlet import getcurrent
except ImportError:     # the thread hand-off below stands in
    greenlet = getcurrent = None

# greenlets when there are (tests set it False to check the thread fallback)
USE_GREENLET = greenlet is not None

# the Python stack of a coroutine's thread: deep Tcl recursion inside a
# coroutine must fit as it does on the main thread
_STACK_SIZE = 256 * 1024 * 1024


class _Killed(BaseException):
    """Unwinds a deleted coroutine's stack (no Tcl code catches it)."""


class _CannotStart(Exception):
    """No memory for the coroutine's stack."""


class Coroutine:
    """One coroutine: its thread, the two locks and what passes through them."""

    def __init__(self, interp, cmd, argv):
        self.interp = interp
        self.cmd = cmd              # its Command
        self.argv = argv            # the command it runs
        self.target = None          # that command, if resolved in the creator's namespace
        self.to_coro = _thread.allocate_lock()      # released: the coroutine may run
        self.to_caller = _thread.allocate_lock()    # released: the coroutine yielded or ended
        self.to_coro.acquire()
        self.to_caller.acquire()
        self.inbox = None           # ("value", v) or ("kill",): what resumes it
        self.outbox = None          # ("yield", v), ("yieldto", argv), ("done", v), ("raise", exc)
        self.running = False
        self.finished = False
        self.deleted = False
        self.by_yieldto = False     # suspended by yieldto: takes any number of arguments
        self.thread = None          # the thread design's
        self.glet = None            # the greenlet design's, until it ends
        self.resumer = None         # the greenlet that resumed it
        self.tid = None
        if USE_GREENLET:
            self.glet = greenlet.greenlet(self._glet_main)
            self.tid = threading.get_ident()
        self.frame = interp.global_frame
        self.depth = interp.depth
        self.gen = None             # the generator while it runs on its resumer's stack
        self.body_gen = None        # the generator once it runs on a stack of its own
        self.sig_argv = None        # how the generator's signals are reported (proc_signal)
        self.calls = False          # whether the generator calls procs (their levels count)

    def fullname(self):
        return self.cmd.fullname()

    # -- the resumer's side --------------------------------------------------
    def resume(self, message):
        """Run the coroutine until it yields or ends; returns what it gives."""
        if self.gen is not None:
            if message[0] == "kill":
                return self.resume_gen(None, True)
            return self.resume_gen(message[1])
        interp = self.interp
        frame, depth, current = interp.frame, interp.depth, interp.coroutine
        interp.frame = self.frame
        interp.depth = self.depth
        interp.coroutine = self
        self.inbox = message
        self.running = True
        glet = self.glet
        try:
            if glet:                # a started greenlet (_run, inline)
                self.resumer = getcurrent()
                glet.switch()
            else:
                self._run()
        except _CannotStart as e:
            interp.frame, interp.depth, interp.coroutine = frame, depth, current
            self.running = False
            self._end()
            raise TclError(f"couldn't start coroutine: {e}") from None
        except BaseException:
            # a Ctrl-C (or no memory) in the hand-off itself, in the resumer:
            # the context is the resumer's again, an ended coroutine goes
            interp.frame, interp.depth, interp.coroutine = frame, depth, current
            self.running = False
            if self.outbox is not None and self.outbox[0] in ("done", "raise"):
                self._end()
            raise
        self.running = False
        self.frame = interp.frame
        self.depth = interp.depth
        interp.frame = frame
        interp.depth = depth
        interp.coroutine = current
        kind, payload = self.outbox
        self.outbox = None
        if kind == "yield" or kind == "yieldto":
            if self.deleted:
                # it deleted its own command while it ran: it ends at this yield
                self.resume(("kill",))
            if kind == "yield":
                return payload
            return interp.call_command(payload)
        self._end()
        if kind == "done":
            return payload
        raise payload

    def resume_gen(self, value, kill=False):
        """resume() of a coroutine that runs as a generator here (value None
        to start it); resume_command inlines the common case.  Only the
        frame is switched: interp.depth and interp.coroutine are read by
        commands its body does not call (yield, info coroutine), and a
        Ctrl-C meanwhile goes to the thread that runs it, its resumer's
        (Coroutine._wait); interp.depth counts one level more while it
        runs, its proc's, on top of the resumer's (as Tcl counts a
        coroutine's levels), when it calls procs.  A migration switches
        them all."""
        interp = self.interp
        saved = interp.frame
        interp.frame = self.frame
        calls = self.calls
        if calls:
            interp.depth += 1       # its proc's level, for the procs it calls
        try:
            if kill:
                self.gen.close()
            else:
                r = self.gen.send(value)
        except BaseException as e:
            if calls:
                interp.depth -= 1
            return self.gen_stopped(saved, e)
        if calls:
            interp.depth -= 1
        if kill:
            return self.gen_stopped(saved, None)
        interp.frame = saved
        if r is MIGRATE:
            return self.migrate()
        return r

    def migrate(self):
        """The generator asked for a stack of its own: from now on it runs
        on one, driven by _drive."""
        self.body_gen, self.gen = self.gen, None
        return self.resume(("value", None))

    def gen_stopped(self, saved, exc):
        """The generator ended with exc (StopIteration: its result) or was
        closed (None): the coroutine ends as when _body ends."""
        interp = self.interp
        r = ""
        if exc.__class__ is StopIteration:
            try:
                r = coroutine_gen.result(interp, exc.value, self.sig_argv)
                exc = None
            except BaseException as e:
                exc = e
        interp.frame = saved
        if exc is not None and isinstance(exc, TclError):
            if not exc.logged:
                log_error(exc, join_list([to_str(a) for a in self.argv]), 1)
            exc.logged = False        # the resumer's command adds its own line
        self._end()
        if exc is not None:
            raise exc
        return r

    def _run(self):
        """Start or continue the coroutine; return once it gives control back."""
        if self.glet is not None:
            self.resumer = greenlet.getcurrent()
            if self.glet:       # started
                self.glet.switch()
                return
            try:
                self.glet.switch()
            except MemoryError as e:    # _glet_main lets nothing out: it did not start
                raise _CannotStart(e) from None
            return
        if self.thread is None:
            try:
                self._start()
            except RuntimeError as e:   # no memory for its stack (a memory limit)
                raise _CannotStart(e) from None
        else:
            self.to_coro.release()
        self._wait()

    def _start(self):
        old = threading.stack_size()
        threading.stack_size(_STACK_SIZE)
        try:
            self.thread = threading.Thread(target=self._main, daemon=True,
                                           name="rqs coroutine " + self.fullname())
            self.thread.start()
        finally:
            threading.stack_size(old)

    def _wait(self):
        """Wait for the coroutine to give control back; a Ctrl-C meanwhile
        (it reaches the main thread only) is passed to the running one."""
        while True:
            try:
                self.to_caller.acquire()
                return
            except KeyboardInterrupt:
                target = self.interp.coroutine or self
                if target.tid is not None:
                    ctypes.pythonapi.PyThreadState_SetAsyncExc(
                        ctypes.c_ulong(target.tid), ctypes.py_object(KeyboardInterrupt))

    def _end(self):
        """The coroutine has ended: its command goes (unless that is what
        ended it)."""
        self.finished = True
        if not self.deleted:
            self.deleted = True
            self.cmd.ondelete = None
            self.interp.delete_command(self.cmd)

    # -- the coroutine's side ------------------------------------------------
    def _main(self):
        self.tid = threading.get_ident()
        # SIGINT must reach the main thread (only it runs Python's handlers)
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        self._body()
        self.to_caller.release()

    def _glet_main(self):
        self._body()
        # back to the resumer for good; the greenlet is dropped there (a
        # GreenletExit that then ends this call goes to whoever drops it)
        self.glet = None
        self.resumer.switch()

    def _body(self):
        """Run the command; its outcome goes to the outbox."""
        interp = self.interp
        try:
            if self.body_gen is not None:
                r = self._drive()
            elif self.target is None:
                r = interp.call_command(self.argv)
            else:
                r = interp.invoke(self.target, self.argv)
                if r.__class__ is Sig:
                    interp.signal_to_exception(r)
            self.outbox = ("done", "" if r is None else r)
        except TclError as e:
            if not e.logged:
                log_error(e, join_list([to_str(a) for a in self.argv]), 1)
            e.logged = False        # the resumer's command adds its own line
            self.outbox = ("raise", e)
        except _Killed:
            self.outbox = ("done", "")
        except TclReturn as e:
            if e.return_code == 0 and e.level <= 1:
                self.outbox = ("done", e.value)     # a `return` ends it normally
            else:
                self.outbox = ("raise", e)
        except BaseException as e:  # break/continue/return codes, exit, Ctrl-C
            if greenlet is not None and isinstance(e, greenlet.GreenletExit):
                raise   # collected while suspended: it just ends, nobody resumed it
            self.outbox = ("raise", e)

    def _drive(self):
        """Run the rest of the generator (which asked for a stack of its
        own, MIGRATE); a `yield` it still makes itself
        suspends as the yield command does."""
        gen = self.body_gen
        value = None
        while True:
            try:
                request = gen.send(value)
            except StopIteration as s:
                return coroutine_gen.result(self.interp, s.value, self.sig_argv)
            if request is MIGRATE:
                value = None
                continue
            try:
                value = self.suspend("yield", request)
            except BaseException:
                gen.close()     # a deletion: its stack unwinds
                raise

    def suspend(self, kind, payload):
        """yield / yieldto: give control back, wait to be resumed; returns
        the resume value."""
        self.by_yieldto = kind == "yieldto"
        self.outbox = (kind, payload)
        if self.glet is not None:
            self.resumer.switch()
        else:
            self.to_caller.release()
            self.to_coro.acquire()
        message = self.inbox
        self.inbox = None
        if message[0] == "kill":
            raise _Killed()
        return message[1]

    # -- deletion ------------------------------------------------------------
    def on_delete(self):
        """Its command is being deleted: a suspended coroutine is unwound now,
        a running one when it next yields."""
        self.deleted = True
        if not self.running and not self.finished:
            self.resume(("kill",))


def cmd_coroutine(interp, argv):
    if len(argv) < 3:
        raise wrong_args("coroutine name cmd ?arg ...?")
    name = to_str(argv[1])
    # the coroutine runs at level #0 in the global namespace, but its command is
    # resolved here, in the caller's (namespace eval ns {coroutine c gen}, `my` in a method)
    target = interp.lookup_command(to_str(argv[2]))
    cmd = interp.add_command(name, None)
    coro = Coroutine(interp, cmd, list(argv[2:]))
    coro.target = target

    def resume_command(interp, argv):
        gen = coro.gen
        n = len(argv)
        if gen is not None and n < 3:
            # coro.resume_gen: a generator's body runs no command that could
            # resume it again (it is never running here)
            saved = interp.frame
            interp.frame = coro.frame
            try:
                r = gen.send(argv[1] if n == 2 else "")
            except BaseException as e:
                return coro.gen_stopped(saved, e)
            interp.frame = saved
            if r is MIGRATE:
                return coro.migrate()
            return r
        if coro.running:
            raise TclError(f'coroutine "{to_str(argv[0])}" is already running',
                           "TCL COROUTINE BUSY")
        if coro.by_yieldto:
            value = make_list(list(argv[1:]))
        elif len(argv) > 2:
            raise wrong_args(f"{to_str(argv[0])} ?arg?")
        else:
            value = argv[1] if len(argv) == 2 else ""
        return coro.resume(("value", value))

    def resume_calling(interp, argv):
        """resume_command of a generator that calls procs: its proc's level
        counts while it runs (see resume_gen)."""
        gen = coro.gen
        n = len(argv)
        if gen is not None and n < 3:
            saved = interp.frame
            interp.frame = coro.frame
            interp.depth += 1
            try:
                r = gen.send(argv[1] if n == 2 else "")
            except BaseException as e:
                interp.depth -= 1
                return coro.gen_stopped(saved, e)
            interp.depth -= 1
            interp.frame = saved
            if r is MIGRATE:
                return coro.migrate()
            return r
        return resume_command(interp, argv)

    cmd.func = resume_command
    cmd.ondelete = coro.on_delete
    if target is not None and coro.depth < interp.max_nesting:
        started = coroutine_gen.start(interp, target, coro.argv, cmd_yield)
        if started is not None:
            coro.gen, coro.frame, coro.sig_argv, coro.calls = started
            coro.depth += 1         # its proc's level, as Proc.call counts it
            if coro.calls:
                cmd.func = resume_calling
            return coro.resume_gen(None)
    return coro.resume(("value", ""))


def _current(interp, what):
    coro = interp.coroutine
    if coro is None:
        raise TclError(f"{what} can only be called in a coroutine",
                       "TCL COROUTINE ILLEGAL_YIELD")
    return coro


def cmd_yield(interp, argv):
    n = len(argv)
    if n > 2:
        raise wrong_args("yield ?returnValue?")
    coro = interp.coroutine
    if coro is None:
        coro = _current(interp, "yield")        # (its error)
    return coro.suspend("yield", argv[1] if n == 2 else "")


def cmd_yieldto(interp, argv):
    if len(argv) < 2:
        raise wrong_args("yieldto command ?arg ...?")
    coro = _current(interp, "yieldto")
    # the command is resolved here, in the coroutine's namespace
    target = list(argv[1:])
    found = interp.lookup_command(to_str(target[0]))
    if found is None:
        raise TclError(f'invalid command name "{to_str(target[0])}"',
                       join_list(["TCL", "LOOKUP", "COMMAND", to_str(target[0])]))
    target[0] = found.fullname()
    return coro.suspend("yieldto", target)


def info_coroutine(interp, args):
    """`info coroutine` (args: the words after it)."""
    if args:
        raise wrong_args("info coroutine")
    coro = interp.coroutine
    return "" if coro is None else coro.fullname()


COMMANDS = {"coroutine": cmd_coroutine, "yield": cmd_yield, "yieldto": cmd_yieldto}
