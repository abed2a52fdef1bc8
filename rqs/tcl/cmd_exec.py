"""Processes: exec and pid (tclsh 8.6 on Linux: pipelines, redirections,
background jobs, CHILDSTATUS errors)."""

import os

from rqs.tcl.channels import get_channel, posix_errorcode, posix_message
from rqs.tcl.cmdargs import get_index, wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.paths import native_path
from rqs.tcl.values import make_list, to_str


def _redirect_file(interp, word, mode):
    try:
        return open(native_path(word), mode)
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
        opt = get_index(args.pop(0), ["-ignorestderr", "-keepnewline", "--"], exact=True)
        if opt == "--":
            break
        if opt == "-ignorestderr":
            ignorestderr = True
        else:
            keepnewline = True
    if not args:
        raise wrong_args("exec ?-option ...? arg ?arg ...?")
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

            def redirect(prefix, mode):
                # the file opened for a redirection, closed when exec ends
                f = _redirect_file(interp, operand(prefix), mode)
                opened.append(f)
                return f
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
                stdin_file = redirect("<", "rb")
            elif w == "2>@1":
                stderr_to_stdout = True
            elif w.startswith("2>>"):
                stderr_file = redirect("2>>", "ab")
            elif w.startswith("2>@"):
                target = operand("2>@")
                get_channel(interp, target)
                if target != "stderr":
                    raise TclError("rqs exec: 2>@ supports only stderr and 1")
                ignorestderr = True
            elif w.startswith("2>"):
                stderr_file = redirect("2>", "wb")
            elif w.startswith(">>&"):
                stdout_file = redirect(">>&", "ab")
                stderr_to_stdout = True
            elif w.startswith(">&"):
                stdout_file = redirect(">&", "wb")
                stderr_to_stdout = True
            elif w.startswith(">>"):
                stdout_file = redirect(">>", "ab")
            elif w.startswith(">@"):
                chan_name = operand(">@")
                stdout_file = ("chan", get_channel(interp, chan_name))
            elif w.startswith(">"):
                stdout_file = redirect(">", "wb")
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
            # arguments are C strings: a NUL ends one, as in tclsh
            words = [w.split("\0", 1)[0] for w in words]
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


def cmd_pid(interp, argv):
    """pid ?channelId?"""
    if len(argv) > 2:
        raise wrong_args("pid ?channelId?")
    if len(argv) == 1:
        return os.getpid()
    chan = get_channel(interp, to_str(argv[1]))
    procs = getattr(chan, "procs", [])
    return make_list([p.pid for p in procs])


COMMANDS = {"exec": cmd_exec, "pid": cmd_pid}
