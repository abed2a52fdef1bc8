"""The rqs command line: REPL, batch runner and one-shot scripts (design note 2).

    rqs                      interactive shell (prompt `rqs> `) on a terminal;
                             a script piped on stdin runs in batch
    rqs FILE ?arg ...?       run FILE with argv0, argv, argc set as tclsh sets them
    rqs -encoding NAME FILE ?arg ...?   the same, FILE read in encoding NAME
    rqs -c SCRIPT ?arg ...?  run one script
    rqs --safe ?--output DIR? ?--time-limit S? FILE ?arg ...?
                             run an untrusted FILE in a safe interpreter
                             (rqs.sandbox): it reads only FILE and the files
                             named by its args, and writes only under DIR
    rqs --version | --help

In batch an uncaught error prints ::errorInfo to stderr and exits 1, as
tclsh does; `exit N` exits N.  Start-up imports no numpy, scipy or moderngl:
the object and GL commands load their implementations on first use.
"""

import os
import sys

PROMPT = "rqs> "
CONTINUATION_PROMPT = "> "

USAGE = """\
usage: rqs [-encoding NAME] [FILE [arg ...]]
       rqs -c SCRIPT [arg ...]
       rqs --safe [--output DIR] [--time-limit S] FILE [arg ...]
       rqs --version | --help

Without FILE, rqs reads commands from a terminal with the prompt `rqs> `
(~/.rqsrc is sourced first), or runs a script piped on its standard input.
Modules: load_module march | track | rawcon | tricon | splcon | rqs.so ...
Plugins on RQS_MODULE_PATH (colon-separated directories) load by file name.
"""


def make_interp(argv0, args, interactive=False):
    """A Tcl interpreter with the RQS base commands (objects, GL, modules)."""
    import rqs.gl
    from rqs.modules import base_commands, help
    from rqs.tcl.interp import Interp
    from rqs.tcl.values import join_list

    interp = Interp()
    base_commands.install(interp)
    rqs.gl.install(interp)
    help.install(interp)
    interp.set_var("::argv0", argv0)
    interp.set_var("::argv", join_list(list(args)))
    interp.set_var("::argc", str(len(args)))
    interp.set_var("::tcl_interactive", "1" if interactive else "0")
    return interp


def _flush(stream):
    """Flush a standard stream that may be closed or missing (fd closed at start)."""
    try:
        if stream is not None:
            stream.flush()
    except (OSError, ValueError):
        pass


def _report_error(interp, error):
    info = error.errorinfo or error.message
    _flush(sys.stdout)
    if sys.stderr is not None:
        try:
            sys.stderr.write(info + "\n")
        except (OSError, ValueError):
            pass
    _flush(sys.stderr)


def _run(interp, action):
    """Run a batch action; return the process exit status."""
    from rqs.tcl.errors import TclError, TclExit

    try:
        action()
    except TclExit as done:
        return _finish(interp, done.code)
    except TclError as error:
        _report_error(interp, error)
        return _finish(interp, 1)
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        return _finish(interp, 130)
    return _finish(interp, 0)


def _finish(interp, code):
    flush = getattr(interp, "flush_channels", None)
    if flush is not None:
        flush()
    _flush(sys.stdout)
    return code


def run_file(path, args, encoding=None):
    interp = make_interp(path, args)
    # (its result is not printed: never build its string)
    return _run(interp, lambda: interp.eval_value_file(path, encoding))


def run_safe_file(path, args, output=None, time_limit=None):
    """`rqs --safe`: FILE in a safe interpreter that reads only FILE and the
    files its arguments name, and writes only under `output`."""
    from rqs.sandbox import SafeShell

    readable = [path] + [a for a in args if os.path.isfile(a) or os.path.isdir(a)]
    shell = SafeShell(readable, output, argv0=path, args=args, time_limit=time_limit)
    try:
        return _run(shell, lambda: shell.eval_file(path))
    finally:
        shell.close()


def _safe_main(argv):
    output = limit = None
    while argv and argv[0] in ("--output", "-output", "--time-limit", "-time-limit"):
        if len(argv) < 2:
            sys.stderr.write(f"rqs: {argv[0]} needs a value\n" + USAGE)
            return 2
        if argv[0].endswith("output"):
            output = argv[1]
        else:
            try:
                limit = float(argv[1])
            except ValueError:
                sys.stderr.write(f"rqs: --time-limit needs seconds, not \"{argv[1]}\"\n")
                return 2
        argv = argv[2:]
    if not argv:
        sys.stderr.write("rqs: --safe needs a script file\n" + USAGE)
        return 2
    if output is not None:      # made at the start, not found missing after the work
        try:
            os.makedirs(output, exist_ok=True)
        except OSError as exc:
            from rqs.tcl.channels import posix_message

            reason = ("it is a file, not a directory" if os.path.isfile(output)
                      else posix_message(exc))
            sys.stderr.write(f"rqs: cannot make the output directory \"{output}\": {reason}\n")
            return 2
    if argv[0].startswith("-") and argv[0] != "-":     # -c, a misspelt option: not a file
        sys.stderr.write(f"rqs: --safe takes --output DIR and --time-limit S, then a script "
                         f"file, not \"{argv[0]}\"\n" + USAGE)
        return 2
    return run_safe_file(argv[0], argv[1:], output, limit)


def run_script(script, args, argv0="rqs"):
    interp = make_interp(argv0, args)
    return _run(interp, lambda: interp.eval(script))


def is_complete(script):
    from rqs.tcl.parser import is_complete as complete

    return complete(script)


def _history_path():
    return os.environ.get("RQS_HISTORY") or os.path.join(os.path.expanduser("~"), ".rqs_history")


def _setup_readline(interp):
    try:
        import readline
    except ImportError:  # no line editing on this Python; the REPL still works
        return None
    path = _history_path()
    try:
        readline.read_history_file(path)
    except OSError:
        pass
    readline.set_history_length(2000)
    from rqs.completion import Completer

    completer = Completer(interp)
    readline.set_completer(completer.complete)
    readline.set_completer_delims(" \t\n;[]{}\"")
    readline.parse_and_bind("tab: complete")
    return readline


def _save_history(readline):
    if readline is None:
        return
    try:
        readline.write_history_file(_history_path())
    except OSError as exc:
        sys.stderr.write(f"rqs: could not save history: {exc}\n")


def _source_rqsrc(interp):
    from rqs.tcl.errors import TclError

    path = os.path.join(os.path.expanduser("~"), ".rqsrc")
    if os.path.isfile(path):
        try:
            interp.eval_file(path)
        except TclError as error:
            sys.stderr.write(f"error in {path}: {error.message}\n")


def repl():
    """The interactive loop: read until `info complete`, eval, print."""
    from rqs.tcl.errors import TclError, TclExit

    import signal

    # Ctrl-C interrupts a command at the prompt even when the shell was started with
    # SIGINT ignored (a parent that ignores it passes that on through exec).
    signal.signal(signal.SIGINT, signal.default_int_handler)
    interp = make_interp("rqs", [], interactive=True)
    readline = _setup_readline(interp)
    try:
        _source_rqsrc(interp)
    except TclExit as done:
        return done.code
    buffer = ""
    code = 0
    while True:
        try:
            line = input(CONTINUATION_PROMPT if buffer else PROMPT)
        except EOFError:
            sys.stdout.write("\n")
            break
        except KeyboardInterrupt:  # Ctrl-C at the prompt drops the partial command
            sys.stdout.write("\n")
            buffer = ""
            continue
        buffer += line + "\n"
        if not is_complete(buffer):
            continue
        script, buffer = buffer, ""
        try:
            result = interp.eval(script)
        except TclExit as done:
            code = done.code
            break
        except TclError as error:
            sys.stdout.flush()
            sys.stderr.write(error.message + "\n")
            sys.stderr.flush()
            continue
        except KeyboardInterrupt:
            sys.stdout.flush()
            sys.stderr.write("interrupted\n")
            recover = getattr(interp, "reset_after_interrupt", None)
            if recover is not None:
                recover()
            continue
        if result != "":
            sys.stdout.write(result + "\n")
        sys.stdout.flush()
    _save_history(readline)
    return _finish(interp, code)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] in ("--version", "-version"):
        from rqs.version import version_text

        print(version_text())
        return 0
    if argv and argv[0] in ("--help", "-h", "-help"):
        sys.stdout.write(USAGE)
        return 0
    if argv and argv[0] in ("--safe", "-safe"):
        return _safe_main(argv[1:])
    if argv and argv[0] == "-c":
        if len(argv) < 2:
            sys.stderr.write("rqs: -c needs a script\n" + USAGE)
            return 2
        return run_script(argv[1], argv[2:])
    if len(argv) > 2 and argv[0] == "-encoding" and not argv[2].startswith("-"):
        return run_file(argv[2], argv[3:], encoding=argv[1])    # tclsh's -encoding name fileName
    if argv:
        return run_file(argv[0], argv[1:])
    if sys.stdin.isatty():
        return repl()
    script = sys.stdin.read()
    return run_script(script, [], argv0="rqs")


if __name__ == "__main__":
    raise SystemExit(main())
