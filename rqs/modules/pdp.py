"""pdp and pdpImage — point distance preservation (Sec. 4.2.3, App. C.4), over rqs.metrics.pdp.

    pdp functionName surfaceName ?-nsamples N? ?-seed S? ?-tau band|value? ?-status?
    pdpImage functionName surfaceName

pdp's result is `pdp {nsamples seed} {value error}`, numbers as %e: the
area-weighted mean distance to the ideal surface (a function's own F = 0,
or F = τ with -tau) and its 95% half-width.
pdpImage stores every vertex's distance on the mesh (vertex_data "error"
and "error_index") and returns `{min max}` of the raw distances.
"""

from rqs.modules.plugin import (
    SAMPLING,
    fmt,
    metric_args,
    metric_call,
    sampling_options,
    tau_option,
)
from rqs.tcl.errors import TclError
from rqs.tcl.options import STR

USAGE = "functionName surfaceName ?-nsamples N? ?-seed S? ?-tau band|value? ?-status?"


def cmd_pdp(interp, argv):
    from rqs.metrics.distance import pdp

    reference, surface = metric_args(interp, argv, USAGE)
    opts, kwargs = sampling_options(interp, argv, "pdp", dict(SAMPLING, **{"-tau": STR}))
    result = metric_call(argv, pdp, reference, surface, tau=tau_option(opts), **kwargs)
    return f"pdp {{{result.nsamples} {result.seed}}} {{{fmt(result.value)} {fmt(result.error)}}}"


def cmd_pdp_image(interp, argv):
    from rqs.metrics.distance import pdp_image

    reference, surface = metric_args(interp, argv, "functionName surfaceName")
    if len(argv) > 3:
        raise TclError(f'wrong # args: should be "{argv[0]} functionName surfaceName"')
    result = metric_call(argv, pdp_image, reference, surface)
    return f"{fmt(result.min)} {fmt(result.max)}"


def install(interp):
    interp.register("pdp", cmd_pdp)
    interp.register("pdpImage", cmd_pdp_image)
