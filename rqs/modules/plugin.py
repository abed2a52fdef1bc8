"""What every plugin command shares: RQS's argument conventions over the library.

Reconstruction commands (App. C.3) read

    cmd volumeName ?-low value? ?-high value? [?-npts value?] ?-status? [extra]

and metric commands (App. C.4) read `cmd functionName surfaceName ?options?`.
The library (rqs.algorithms, rqs.metrics) checks every value; `library_errors`
turns its exceptions into Tcl errors in the shell's words: a ParameterError's
parameter names become option names (`nsamples` -> `-nsamples`), and "the
reference" / "the surface" become the objects' handles.  Progress reaches
the interpreter's stderr through `step_progress` and `sample_progress`,
callables of the one rqs.progress protocol progress(done, total).
"""

import contextlib
import re
import sys

from rqs.algorithms.threshold import DEFAULT_HIGH, DEFAULT_LOW
from rqs.errors import ParameterError, RQSError
from rqs.modules.registration import tcl_error
from rqs.modules.registry import get_reference, get_surface, get_volume, registry
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, FLAG, INT, STR, parse_options
from rqs.tcl.values import format_double

# Interactive sessions show march/track progress without -status from this many voxels (256³).
LARGE_VOLUME = 1 << 24
# Metric samples from which an interactive session shows progress without -status.
INTERACTIVE_SAMPLES = 1_000_000


# ---------------------------------------------------------------------------
# Library errors -> Tcl errors


@contextlib.contextmanager
def library_errors(prefix="", reference=None, surface=None):
    """Run library code; its RQSError becomes a TclError worded for the shell.

    prefix      put before the message ("march: ")
    reference   handle put in place of "the reference"
    surface     handle put in place of "the surface"
    """
    try:
        yield
    except RQSError as exc:
        message = str(tcl_error(exc))   # the one base wording (files named as Tcl names them)
        if isinstance(exc, ParameterError):
            for name in exc.parameters:
                message = re.sub(rf"(?<![-\w]){re.escape(name)}\b", f"-{name}", message)
        if reference is not None:
            message = message.replace("the reference", f'reference "{reference}"')
        if surface is not None:
            message = message.replace("the surface", f'surface "{surface}"')
        raise TclError(prefix + message) from None


# ---------------------------------------------------------------------------
# Progress on the interpreter's stderr


def _stderr(interp):
    return getattr(interp, "stderr", None) or sys.stderr


def status_writer(interp, prefix=""):
    """A function writing one line (after `prefix`) to the interpreter's stderr."""

    def write(line):
        stream = _stderr(interp)
        stream.write(f"{prefix}{line}\n")
        stream.flush()

    return write


def interactive(interp):
    try:
        return interp.get_var("::tcl_interactive") == "1"
    except Exception:  # no such variable: not an interactive shell
        return False


def step_progress(write, unit):
    """progress(done, total) writing `unit done/total (p%)` about every tenth of the work."""
    state = {"next": 0.0}

    def progress(done, total):
        fraction = done / total if total else 1.0
        if fraction >= state["next"] or done == total:
            write(f"{unit} {done}/{total} ({100 * fraction:.0f}%)")
            state["next"] = fraction + 0.1

    return progress


def sample_progress(interp, label, status, nsamples):
    """progress(done, total) for a metric's samples: with -status, or at the prompt for large N."""
    if not (status or (nsamples >= INTERACTIVE_SAMPLES and interactive(interp))):
        return None

    def progress(done, total):
        stream = _stderr(interp)
        end = "\n" if done >= total else "\r"
        stream.write(f"{label}: {done}/{total} samples ({100.0 * done / total:.0f}%){end}")
        stream.flush()

    return progress


# ---------------------------------------------------------------------------
# Reconstruction commands (App. C.3)


def check_band(name, low, high, npts=0):
    """TclError `name: ...` for a NaN or inverted band or a bad npts (glContour's rules too)."""
    from rqs.algorithms.contours import check_npts
    from rqs.algorithms.threshold import check_band as check

    with library_errors(f"{name}: "):
        check(low, high)
        check_npts(npts)


def reconstruction_args(interp, argv, extra=None, npts=None, auto_status=False):
    """`cmd volumeName ?-low v? ?-high v? ...` -> (volume, low, high, opts, write).

    npts, when not None, adds -npts with that default (opts["-npts"] is set).
    extra adds the command's own options.  write is None or a function
    writing one `cmd: ...` line to stderr: with -status, or (auto_status) in
    an interactive session on a volume of LARGE_VOLUME voxels or more.
    The band and -npts are checked before any work, so a bad call creates
    nothing and changes nothing.
    """
    name = argv[0]
    spec = {"-low": DOUBLE, "-high": DOUBLE}
    if npts is not None:
        spec["-npts"] = INT
    spec["-status"] = FLAG
    spec.update(extra or {})
    if len(argv) < 2:
        usage = " ".join(f"?{opt}{'' if kind is FLAG else ' value'}?" for opt, kind in spec.items())
        raise TclError(f'wrong # args: should be "{name} volumeName {usage}"')
    volume = get_volume(interp, argv[1])
    opts = parse_options(argv, spec, start=2)
    low = opts.get("-low", DEFAULT_LOW)
    high = opts.get("-high", DEFAULT_HIGH)
    if npts is not None:
        opts["-npts"] = opts.get("-npts", npts)
    check_band(name, low, high, opts.get("-npts", 0))
    if getattr(volume, "data", None) is None:
        raise TclError(f'{name}: volume "{argv[1]}" has no data (it was destroyed; '
                       f'use "{argv[1]} create" to reallocate it)')
    write = None
    if opts.get("-status") or (auto_status and interactive(interp)
                               and volume.data.size >= LARGE_VOLUME):
        write = status_writer(interp, f"{name}: ")
    return volume, low, high, opts, write


def reconstruct(interp, argv, build, summary, *, npts=None, extra=None, auto_status=False,
                unit="slice", header=None):
    """The body of every reconstruction command; returns the new surface's handle.

    build(volume, low, high, opts, progress) calls the library; with -status
    `header(handle, volume, low, high)` (if given) is written first, progress as
    `unit done/total`, then `summary(surface)`.
    """
    volume, low, high, opts, write = reconstruction_args(interp, argv, extra, npts, auto_status)
    progress = None
    if write:
        if header is not None:
            write(header(argv[1], volume, low, high))
        progress = step_progress(write, unit)
    with library_errors(f"{argv[0]}: "):
        surface = build(volume, low, high, opts, progress)
    if write:
        write(summary(surface))
    return registry(interp).add(surface, "surf")


def contour_command(algorithm, default_npts, summary, closable=False):
    """The command of a contour reconstruction (rawcon, tricon, splcon): -npts goes to npts,
    and where closable, -close to close (design note 15)."""

    def build(volume, low, high, opts, progress):
        close = {"close": bool(opts.get("-close"))} if closable else {}
        return algorithm(volume, low, high, npts=opts["-npts"], progress=progress, **close)

    def command(interp, argv):
        return reconstruct(interp, argv, build, summary, npts=default_npts,
                           extra={"-close": FLAG} if closable else None)

    return command


# ---------------------------------------------------------------------------
# Metric commands (App. C.4)


def metric_args(interp, argv, usage):
    """(reference, surface) from argv[1], argv[2], with the command's usage message.

    A surface with nothing to measure is refused here, before the options
    are read, as the library would refuse it.
    """
    from rqs.metrics.coverage import check_not_empty

    if len(argv) < 3:
        raise TclError(f'wrong # args: should be "{argv[0]} {usage}"')
    reference = get_reference(interp, argv[1])
    surface = get_surface(interp, argv[2])
    if reference.kind == "volume":
        import numpy as np

        data = reference.data
        if data is None:
            raise TclError(f'volume "{argv[1]}" has no data (it was destroyed)')
        if not (data.dtype.kind != "f" or np.isfinite(data).any()):
            raise TclError(f'reference volume "{argv[1]}" has no finite sample')
    with library_errors(surface=argv[2]):
        check_not_empty(surface)
    return reference, surface


def fmt(x):
    """A number as C's %e (Python's '%e' is the same conversion)."""
    return "%e" % x


def format_level(x, integer=False):
    """A band end as Tcl prints a double (as sthreshold does); byte levels as integers."""
    x = float(x)
    if integer and x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return format_double(x)


def metric_call(argv, function, *args, **kwargs):
    """function(*args, **kwargs) with its errors naming argv[1] and argv[2]."""
    with library_errors(reference=argv[1], surface=argv[2]):
        return function(*args, **kwargs)


SAMPLING = {"-nsamples": INT, "-seed": INT, "-status": FLAG}  # pdp's and ivp's sampling options


def sampling_options(interp, argv, name, spec):
    """(opts, keyword arguments nsamples/seed/progress) of pdp and ivp.

    -nsamples and -seed are only converted to integers here; their range is
    the library's to check (rqs.metrics.montecarlo.check_sampling).
    """
    from rqs.metrics.montecarlo import DEFAULT_SAMPLES

    opts = parse_options(argv, spec, start=3)
    nsamples = opts.get("-nsamples", DEFAULT_SAMPLES)
    progress = sample_progress(interp, name, opts.get("-status"), nsamples)
    return opts, {"nsamples": nsamples, "seed": opts.get("-seed"), "progress": progress}


def tau_option(opts):
    """-tau band|VALUE of gsap, vp and pdp (design note 10): None when not given."""
    from rqs.tcl.values import get_double

    word = opts.get("-tau")
    if word is None or word == "band":
        return word
    try:
        return get_double(word)
    except TclError:
        raise TclError(f'bad -tau "{word}": must be band or a number') from None


GLOBAL_SPEC = {"-relative": FLAG, "-abs": FLAG, "-tau": STR, "-status": FLAG}


def global_metric_command(interp, argv, name, metric, what):
    """gsap and vp: `name functionName surfaceName ?-relative? ?-abs? ?-tau band|value? ?-status?`."""
    reference, surface = metric_args(interp, argv, "functionName surfaceName ?-relative? ?-abs? "
                                                   "?-tau band|value? ?-status?")
    opts = parse_options(argv, GLOBAL_SPEC, start=3)
    result = metric_call(argv, metric, reference, surface, relative=opts.get("-relative", False),
                         absolute=opts.get("-abs", False), tau=tau_option(opts))
    if opts.get("-status"):
        status_writer(interp)(f"{name}: {what} of {argv[2]} {result.estimate:.9g}, "
                              f"ideal {what} {result.exact:.9g}")
    return f"{name} {fmt(result.value)}"
