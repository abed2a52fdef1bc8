"""ivp and ivpImage — isovalue preservation (Sec. 4.2.4, App. C.4): commands over rqs.metrics.ivp.

    ivp functionName surfaceName ?-nsamples N? ?-seed S? ?-low v? ?-high v?
        ?-normalize tau|range|none? ?-status?
    ivpImage functionName surfaceName ?-low v? ?-high v? ?-normalize tau|range|none?

ivp's result is `ivp {nsamples seed} {low high} {value error}`; low and high
are the band as reconstructed (or as given with -low/-high), in the
surface's units (byte levels as integers), value and error as %e.
ivpImage stores H at every vertex of a mesh and returns `{min max}`.
"""

from rqs.modules.plugin import (
    SAMPLING,
    fmt,
    format_level,
    metric_args,
    metric_call,
    sampling_options,
)
from rqs.tcl.options import DOUBLE, choice, parse_options

NORMALIZE = ("tau", "range", "none")  # as rqs.metrics.isovalue.NORMALIZE
USAGE = ("functionName surfaceName ?-nsamples N? ?-seed S? ?-low v? ?-high v? "
         "?-normalize tau|range|none? ?-status?")
IMAGE_SPEC = {"-low": DOUBLE, "-high": DOUBLE, "-normalize": choice(*NORMALIZE)}
SPEC = {**SAMPLING, **IMAGE_SPEC}


def _band_options(opts):
    return {"low": opts.get("-low"), "high": opts.get("-high"),
            "normalize": opts.get("-normalize")}


def cmd_ivp(interp, argv):
    from rqs.metrics.isovalue import ivp

    reference, surface = metric_args(interp, argv, USAGE)
    opts, kwargs = sampling_options(interp, argv, "ivp", SPEC)
    result = metric_call(argv, ivp, reference, surface, **kwargs, **_band_options(opts))
    band = (f"{format_level(result.low, result.byte_levels)} "
            f"{format_level(result.high, result.byte_levels)}")
    return (f"ivp {{{result.nsamples} {result.seed}}} {{{band}}} "
            f"{{{fmt(result.value)} {fmt(result.error)}}}")


def cmd_ivp_image(interp, argv):
    from rqs.metrics.isovalue import ivp_image

    reference, surface = metric_args(interp, argv, "functionName surfaceName ?-low v? ?-high v?")
    opts = parse_options(argv, IMAGE_SPEC, start=3)
    result = metric_call(argv, ivp_image, reference, surface, **_band_options(opts))
    return f"{fmt(result.min)} {fmt(result.max)}"


def install(interp):
    interp.register("ivp", cmd_ivp)
    interp.register("ivpImage", cmd_ivp_image)
