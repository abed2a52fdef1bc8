"""What the metrics return: small frozen records that pickle (worker processes return them)."""

from dataclasses import dataclass


@dataclass(frozen=True)
class GlobalResult:
    """A global metric: the reconstruction's quantity against the ideal one.

    value     the metric: estimate − exact ("difference"), (estimate − exact)/exact
              ("relative", Eq. 4.2/4.4) or its absolute value ("absolute", Eq. 4.3/4.5)
    estimate  the reconstruction's area (gsap) or enclosed volume (vp), world units
    exact     the ideal surface's area or the band region's volume inside the world box
    mode      "difference", "relative" or "absolute"
    """

    value: float
    estimate: float
    exact: float
    mode: str


class GsapResult(GlobalResult):
    """gsap (Sec. 4.2.1): areas in world units²."""


class VpResult(GlobalResult):
    """vp (Sec. 4.2.2): volumes in world units³."""


@dataclass(frozen=True)
class MonteCarloResult:
    """A local metric estimated by Monte Carlo (App. B): the mean of H over the surface by area.

    value     the area-weighted mean of the error H (pdp: world units; ivp: squared
              relative isovalue error, unitless unless normalize="none")
    error     the 95% confidence half-width t(0.975, N−1)·s/√N
    seed      the PCG64 seed the samples were drawn with (repeat a run with it)
    nsamples  N, the number of samples
    low, high the band in the surface's units (as reconstructed, or as given)
    tau_low, tau_high  the same band ends in the reference's units
    byte_levels  the band is in byte levels (0..255) of a byte volume
    """

    value: float
    error: float
    seed: int
    nsamples: int
    low: float
    high: float
    tau_low: float
    tau_high: float
    byte_levels: bool = False


@dataclass(frozen=True)
class ErrorRange:
    """pdp_image / ivp_image: the range of the raw per-vertex errors they store on the
    mesh (vertex_data["error"], with the 8-bit colormap index in vertex_data["error_index"])."""

    min: float
    max: float
