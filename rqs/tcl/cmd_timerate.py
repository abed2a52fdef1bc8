"""`timerate`: how fast a script runs (Tcl 8.6's, cf. tclCmdMZ.c).

    timerate ?-direct? ?-calibrate? ?-overhead double? script ?time ?max-count??

Runs the script repeatedly for `time` milliseconds (1000 by default; at
least once) or `max-count` times, and returns
`US µs/# COUNT # RATE #/sec NET net-ms`.  The overhead per iteration
(`-overhead`, or the one `-calibrate` measured last) is taken off the times.
`break` ends the measurement, `continue` goes on, `return` and errors leave
timerate with the script's result.
"""

import time

from rqs.tcl.cmdargs import wrong_args
from rqs.tcl.errors import TclError
from rqs.tcl.execute import BREAK, CONTINUE, Sig
from rqs.tcl.values import number_text, parse_int, parse_number, to_str

USAGE = "timerate ?-direct? ?-calibrate? ?-overhead double? command ?time ?max-count??"


def _digits(x, steps):
    """Decimal places for x: steps[i] below 10**(i+1), the last one beyond."""
    for i, d in enumerate(steps[:-1]):
        if x < 10 ** (i + 1):
            return d
    return steps[-1]


def _fmt(x, steps):
    return f"{x:.{_digits(x, steps)}f}"


def _int_arg(v):
    n = parse_int(to_str(v))
    if n is None:
        raise TclError(f'expected integer but got "{number_text(to_str(v))}"', "TCL VALUE NUMBER")
    return n


def _parse(argv):
    """(calibrate, overhead or None, script, time ms, max count or None)."""
    calibrate = False
    overhead = None
    i = 1
    n = len(argv)
    while i < n - 1:
        opt = to_str(argv[i])
        if opt == "-direct":
            i += 1
        elif opt == "-calibrate":
            calibrate = True
            i += 1
        elif opt == "-overhead":
            x = parse_number(to_str(argv[i + 1]))
            if x is None or isinstance(x, bool):
                raise TclError(f'expected floating-point number but got "{to_str(argv[i + 1])}"',
                               "TCL VALUE NUMBER")
            overhead = float(x)
            i += 2
        else:
            break
    rest = argv[i:]
    if not 1 <= len(rest) <= 3:
        raise wrong_args(USAGE)
    ms = _int_arg(rest[1]) if len(rest) > 1 else 1000
    count = _int_arg(rest[2]) if len(rest) > 2 else None
    return calibrate, overhead, rest[0], ms, count


def _measure(interp, script, ms, max_count):
    """(iterations, elapsed seconds, signal or None) of running the script."""
    frame = interp.frame
    src = to_str(script)
    clock = time.perf_counter
    start = clock()
    deadline = start + ms / 1000.0
    count = 0
    while max_count is None or count < max_count:
        r = interp.eval_in(src, frame)
        count += 1
        if r.__class__ is Sig:
            if r is BREAK:
                break
            if r is not CONTINUE:
                return count, clock() - start, r
        if clock() >= deadline:
            break
    return count, clock() - start, None


def cmd_timerate(interp, argv):
    calibrate, overhead, script, ms, max_count = _parse(argv)
    if calibrate:
        # the overhead of the loop itself: the given (usually empty) script's cost
        count, secs, _ = _measure(interp, script, ms, max_count)
        us = secs * 1e6 / count if count else 0.0
        interp.assoc["timerate.overhead"] = us
        rate = count / secs if secs > 0 else 0.0
        return (f"{us!r} µs/#-overhead {_fmt(us, (6, 4, 3, 2, 1, 0))} µs/# {count} # "
                f"{_fmt(rate, (4, 3, 2, 1, 0))} #/sec")
    if overhead is None:
        overhead = interp.assoc.get("timerate.overhead", 0.0)
    count, secs, sig = _measure(interp, script, ms, max_count)
    if sig is not None:
        return sig
    if count == 0:
        return "0 µs/# 0 # 0 #/sec 0 net-ms"
    net_us = max(secs * 1e6 - overhead * count, 0.0)
    per = net_us / count
    rate = count * 1e6 / net_us if net_us > 0 else 1e6
    return (f"{_fmt(per, (6, 4, 3, 2, 1, 0))} µs/# {count} # "
            f"{_fmt(rate, (4, 3, 2, 1, 0))} #/sec {net_us / 1000:.3f} net-ms")


COMMANDS = {"timerate": cmd_timerate}
