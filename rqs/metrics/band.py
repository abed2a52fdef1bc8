"""The threshold band of a surface in the reference's units (design notes 6, 7).

A surface remembers the band [low, high] it was reconstructed with and the
volume it came from; the metrics compare in the reference's units.  When that
volume is a byte volume quantized from a function it keeps its scale
(v0, v255), the function values of byte levels 0 and 255, and a byte level
converts back to function units (design note 6): τ = v0 + level·(v255 − v0)/255
(Volume.to_function_units).  A byte reference volume converts the other way.
Bytes quantized downward (v0 > v255, RQS's scale) reverse the band's ends.

What gsap, vp and pdp measure against (design note 10, `measured_band`): with
a function reference, its own surface F = 0 by default, or F = τ for a given τ,
or the band's isosurface ("band"); with a volume reference, its isosurface at
the band.  ivp compares with the band's τ (Eq. 4.7).

Which band ends make a surface: marching cubes puts a sheet at the low end
only where some grid value lies below it, and at the high end only where some
value lies above it.  The same rule decides which ends the ideal surface of
gsap, the distance of pdp and the τ of ivp use: "active" ends.  A band with
low = high is a single threshold τ.
"""

from dataclasses import dataclass, replace

import numpy as np

from rqs.algorithms.threshold import band_ends, check_band, real
from rqs.errors import InputError, ParameterError


def volume_data(volume):
    """A reference volume's samples; InputError when it was destroyed."""
    data = getattr(volume, "data", None)
    if data is None:
        raise InputError("the reference has no data (it was destroyed)")
    return data


def reference_range(reference):
    """(min, max) of the reference's values over its world."""
    if reference.kind == "volume":
        data = volume_data(reference)
        return float(np.nanmin(data)), float(np.nanmax(data))
    return float(reference.min()), float(reference.max())


def to_reference_units(level, source, reference):
    """A band level of the source volume in the reference's units (design note 6)."""
    if reference is source:
        return float(level)
    value = float(level)
    if source is not None and getattr(source, "scale", None) is not None:
        value = float(source.to_function_units(value))
    if reference.kind == "volume" and getattr(reference, "scale", None) is not None:
        value = float(reference.from_function_units(value))
    return value


@dataclass(frozen=True)
class Band:
    """A threshold band in the surface's units and in the reference's units.

    low, high          the band as reconstructed (or as given)
    tau_low, tau_high  the same ends in the reference's units
    active_low/high    whether the data cross that end (see the module docstring)
    byte               the levels are a byte volume's (0..255)
    """

    low: float
    high: float
    tau_low: float
    tau_high: float
    active_low: bool
    active_high: bool
    byte: bool = False

    @property
    def single(self):
        return self.tau_low == self.tau_high

    def active_taus(self):
        """The thresholds whose level sets form the ideal surface."""
        if self.single:
            return [self.tau_low]
        taus = []
        if self.active_low:
            taus.append(self.tau_low)
        if self.active_high:
            taus.append(self.tau_high)
        return taus

    def candidate_taus(self):
        """τ values a sample may be compared with: the active ends, else both."""
        return self.active_taus() or [self.tau_low, self.tau_high]

    def region(self):
        """(lower, upper) bounds of the band's region in reference units; None: unbounded."""
        if self.single:
            return None, self.tau_high
        return (self.tau_low if self.active_low else None,
                self.tau_high if self.active_high else None)

    def at(self, tau):
        """The band measured against F = tau: the ends the data cross move to tau.

        With one crossed end the region keeps its side of tau; a band whose
        two ends both make a sheet (a shell), or none, becomes the single level tau.
        """
        if self.single or self.active_low == self.active_high:
            return replace(self, tau_low=tau, tau_high=tau, active_low=True, active_high=True)
        if self.active_low:
            return replace(self, tau_low=tau, tau_high=max(self.tau_high, tau))
        return replace(self, tau_low=min(self.tau_low, tau), tau_high=tau)


class NoBandError(ParameterError):
    """The surface has no threshold band (read from OBJ or STL) and none was given.

    `parameters` names those ("low", "high") that must be given.
    """

    def __init__(self, *missing):
        super().__init__(f'the surface has no threshold band: give {" and ".join(missing)}',
                         *missing)

    def __reduce__(self):
        return type(self), self.parameters


def require_band(surface, low=None, high=None):
    """NoBandError unless the surface has a band of its own or low/high make up for it
    (App. C.4: ivp's -low/-high default to the reconstruction's band)."""
    ends = (("low", low, surface.low), ("high", high, surface.high))
    missing = [name for name, given, own in ends if given is None and own is None]
    if missing:
        raise NoBandError(*missing)


def resolve_band(reference, surface, low=None, high=None):
    """The Band of a surface (its own band, or low/high where given) against a reference.

    An end that is neither given nor the surface's own (a mesh read from OBJ
    or STL) is 0.
    """
    low = surface.low if low is None else low
    high = surface.high if high is None else high
    low, high = band_ends(0.0 if low is None else low, 0.0 if high is None else high)
    check_band(low, high)  # ±Inf is a band open at that end, as march accepts
    # The source volume as it was when the surface was made (QA B10): a later
    # clear, create or destroy of that volume does not change the metrics.
    source = getattr(surface, "source", None)
    if reference is surface.volume and reference is not None:
        source = reference
    tau_low = to_reference_units(low, source, reference)
    tau_high = to_reference_units(high, source, reference)
    # A byte scale running downward (design note 6) reverses the ends.
    reverse = tau_low > tau_high
    if reverse:
        tau_low, tau_high = tau_high, tau_low
    data_range = _source_range(source)
    if data_range is not None:
        data_min, data_max = data_range
        active_low, active_high = data_min < low, data_max > high
        if reverse:
            active_low, active_high = active_high, active_low
    else:
        ref_min, ref_max = reference_range(reference)
        active_low, active_high = ref_min < tau_low, ref_max > tau_high
    byte = source is not None and getattr(source, "dtype", None) == "byte"
    return Band(low, high, tau_low, tau_high, bool(active_low), bool(active_high), byte)


def measured_band(reference, surface, tau=None):
    """The Band that gsap, vp and pdp measure against (design note 10).

    tau None: a function reference's own surface F = 0 (its `area`, App. A's
    distances); a number: F = tau; "band": the band's isosurface.  A volume
    reference is always measured at its isosurface on the band.
    """
    band = resolve_band(reference, surface)
    if reference.kind == "volume" or (isinstance(tau, str) and tau == "band"):
        return band
    if tau is None:
        return band.at(0.0)
    try:
        tau = real("tau", tau)
    except ParameterError:
        raise ParameterError(f'bad tau "{tau}": must be band or a number', "tau") from None
    if tau != tau:
        raise ParameterError("tau must be a number, not NaN", "tau")
    return band.at(tau)


def _source_range(source):
    """(min, max) of the source's finite samples, or None when there are none."""
    if source is None:
        return None
    if hasattr(source, "data_range"):
        return source.data_range
    if getattr(source, "data", None) is None:
        return None
    data = volume_data(source)
    finite = data[np.isfinite(data)] if data.dtype.kind == "f" else data
    if finite.size == 0:
        return None
    return float(finite.min()), float(finite.max())


def world_box(reference, surface):
    """The box the ideal surface is clipped to: the world of the surface's volume."""
    source = getattr(surface, "source", None)
    if source is not None and source.world is not None:
        return np.asarray(source.world, dtype=np.float64)
    return np.asarray(reference.world, dtype=np.float64)
