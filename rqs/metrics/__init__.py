"""Quantitative metrics of a reconstruction against its reference (Ch. 4; no Tcl).

    gsap(reference, surface)   global surface area preservation (Eq. 4.2-4.3) -> GsapResult
    vp(reference, surface)     volume preservation (Eq. 4.4-4.5)              -> VpResult
    pdp(reference, surface)    point distance preservation (Eq. 4.6)          -> MonteCarloResult
    ivp(reference, surface)    isovalue preservation (Eq. 4.7)                -> MonteCarloResult
    pdp_image, ivp_image       the same errors per mesh vertex               -> ErrorRange

The reference is an analytic function or a volume; the surface remembers
the band and the volume it was reconstructed from.  Importing this package
imports no numpy: each name loads its module on first use.
"""

_EXPORTS = {
    "gsap": "rqs.metrics.preservation",
    "vp": "rqs.metrics.preservation",
    "pdp": "rqs.metrics.distance",
    "pdp_image": "rqs.metrics.distance",
    "ivp": "rqs.metrics.isovalue",
    "ivp_image": "rqs.metrics.isovalue",
    "GsapResult": "rqs.metrics.results",
    "VpResult": "rqs.metrics.results",
    "MonteCarloResult": "rqs.metrics.results",
    "ErrorRange": "rqs.metrics.results",
}

__all__ = list(_EXPORTS)

from rqs.lazy import lazy_exports  # noqa: E402  (after the table it serves)

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
