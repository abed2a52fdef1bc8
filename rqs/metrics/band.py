"""What every metric command shares: arguments, thresholds, coverage, output.

Every metric has the form `command functionObject surfaceObject ?options?`
(Sec. 5.2.2): the reference is an analytic function or a volume (trilinear
values, Sec. 6.3), the surface a reconstruction.

Threshold band and τ.  A surface remembers the band [low, high] it was
reconstructed with and the volume it came from (design note 7); the metrics
compare in the reference's units.  When that volume is a byte volume quantized
from a function it keeps its (min, max) scale, and a byte level converts back
to function units (design note 6):  τ = min + level·(max − min)/255
(Volume.to_function_units).  A byte reference volume converts the other way.

Which band ends make a surface: marching cubes puts a sheet at the low end
only where some grid value lies below it, and at the high end only where some
value lies above it.  The same rule decides which ends the ideal surface of
gsap, the distance of pdp and the τ of ivp use: "active" ends.  A band with
low = high is a single threshold τ.
"""

import numpy as np

from rqs.modules.sampling import is_parametric  # noqa: F401  (used by every metric)
from rqs.tcl.errors import TclError


def fmt(x):
    """A number as C's %e (Python's '%e' is the same conversion)."""
    return "%e" % x


def format_level(x, integer=False):
    """A band end as Tcl prints a double (as sthreshold does); byte levels as integers."""
    from rqs.tcl.values import format_double

    x = float(x)
    if integer and x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return format_double(x)


# ---------------------------------------------------------------------------
# Arguments


def get_args(interp, argv, usage):
    """(reference, surface) from argv[1], argv[2], with the command's usage message."""
    from rqs.modules.registry import get_reference, get_surface

    if len(argv) < 3:
        raise TclError(f'wrong # args: should be "{argv[0]} {usage}"')
    reference = get_reference(interp, argv[1])
    surface = get_surface(interp, argv[2])
    if reference.kind == "volume":
        data = _volume_data(reference)
        if not (data.dtype.kind != "f" or np.isfinite(data).any()):
            raise TclError(f'reference volume "{argv[1]}" has no finite sample')
    check_not_empty(surface, argv[2])
    return reference, surface


def check_not_empty(surface, handle="surface"):
    if is_parametric(surface):
        if int(surface.npatches) == 0:
            raise TclError(f'surface "{handle}" is empty: it has no patches')
        return
    if len(surface.faces) == 0:
        if getattr(surface, "loops", None):
            raise TclError(f'surface "{handle}" has only contour loops and no polygons: '
                           "the metrics need a surface with area")
        raise TclError(f'surface "{handle}" is empty: it has no polygons')


def positive_int(value, option):
    if value <= 0:
        raise TclError(f'{option} must be a positive integer but got "{value}"')
    return value


def check_seed(value):
    if value < 0:
        raise TclError(f'-seed must be a non-negative integer but got "{value}"')
    return value


# ---------------------------------------------------------------------------
# The reference: values, range, coverage


def reference_range(reference):
    """(min, max) of the reference's values over its world."""
    if reference.kind == "volume":
        data = _volume_data(reference)
        return float(np.nanmin(data)), float(np.nanmax(data))
    return float(reference.min()), float(reference.max())


def _volume_data(volume):
    data = getattr(volume, "data", None)
    if data is None:
        raise TclError(f'volume "{getattr(volume, "handle", "volume")}" has no data '
                       "(it was destroyed)")
    return data


def coverage_slack(reference, surface):
    """How far a surface may reach beyond the reference's world.

    A volume reference has values only inside its grid (outside it answers
    `bad`), so it must cover the surface exactly.  An analytic function is
    defined everywhere; its world is where the data were sampled, and a
    reconstruction may overshoot the grid by less than a voxel (a spline lofted
    through contours on the box's faces does), so one voxel of the surface's
    volume is allowed.
    """
    if reference.kind == "volume":
        return 0.0
    volume = getattr(surface, "volume", None)
    spacing = getattr(volume, "spacing", None) if volume is not None else None
    return float(np.max(spacing)) if spacing is not None else 0.0


def check_covers(reference, lo, hi, surface_handle="surface", slack=0.0):
    """A reference whose world does not cover the surface is an error (issue 6)."""
    world = np.asarray(reference.world, dtype=np.float64)
    tol = slack + 1e-9 * max(1.0, float(np.max(world[1] - world[0])))
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    if np.any(lo < world[0] - tol) or np.any(hi > world[1] + tol):
        ref = getattr(reference, "handle", reference.name)
        beyond = f" (by more than {slack:g}, a voxel)" if slack else ""
        raise TclError(
            f'reference "{ref}" does not cover surface "{surface_handle}": its world is '
            f"{_box_text(world[0], world[1])} but the surface reaches {_box_text(lo, hi)}"
            f"{beyond}"
        )


def _box_text(lo, hi):
    return "{%s} {%s}" % (" ".join("%g" % v for v in lo), " ".join("%g" % v for v in hi))


EXTENT_GRID = 9  # points per patch and direction for a parametric surface's extent


def surface_extent(surface):
    """Bounding box of a mesh's used vertices, or of a parametric surface on a 9×9 grid per patch."""
    if is_parametric(surface):
        t = np.linspace(0.0, 1.0, EXTENT_GRID)
        u, v = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        npatches = int(surface.npatches)
        for first in range(0, npatches, 4096):
            ids = np.arange(first, min(first + 4096, npatches))
            points, _, _ = surface.evaluate(np.repeat(ids, u.size), np.tile(u, len(ids)),
                                            np.tile(v, len(ids)))
            lo, hi = np.minimum(lo, points.min(axis=0)), np.maximum(hi, points.max(axis=0))
        return lo, hi
    used = np.zeros(len(surface.vertices), dtype=bool)
    used[surface.faces.ravel()] = True
    verts = surface.vertices if used.all() else surface.vertices[used]
    return verts.min(axis=0), verts.max(axis=0)


def check_surface_covered(reference, surface, handle):
    """The coverage check every metric makes before it measures anything."""
    lo, hi = surface_extent(surface)
    check_covers(reference, lo, hi, handle, coverage_slack(reference, surface))
    return lo, hi


def check_points_covered(reference, surface, points, handle, extent):
    """Coverage of sampled points (parametric surfaces may bulge between grid points)."""
    lo = np.minimum(extent[0], points.min(axis=0))
    hi = np.maximum(extent[1], points.max(axis=0))
    check_covers(reference, lo, hi, handle, coverage_slack(reference, surface))


# ---------------------------------------------------------------------------
# Threshold band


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


class Band:
    """A threshold band in the surface's units and in the reference's units.

    low, high        the band as reconstructed (or as given with -low/-high)
    tau_low, tau_high  the same ends in the reference's units
    active_low/high  whether the data cross that end (see the module docstring)
    """

    def __init__(self, low, high, tau_low, tau_high, active_low, active_high, byte=False):
        self.low, self.high = low, high
        self.byte = byte  # levels of a byte volume: printed as integers
        self.tau_low, self.tau_high = tau_low, tau_high
        self.active_low, self.active_high = active_low, active_high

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

    def text(self):
        """`low high` for ivp's result: Tcl doubles (as sthreshold), integers for byte levels."""
        return f"{format_level(self.low, self.byte)} {format_level(self.high, self.byte)}"


def resolve_band(reference, surface, low=None, high=None):
    """The Band of a surface (optionally overridden) against a reference."""
    low = surface.low if low is None else low
    high = surface.high if high is None else high
    low = 0.0 if low is None else float(low)
    high = 0.0 if high is None else float(high)
    for name, value in (("low", low), ("high", high)):
        if np.isnan(value):  # ±Inf is a band open at that end, as march accepts
            raise TclError(f"-{name} must be a number, not NaN")
    if low > high:
        raise TclError(f"threshold band is empty: low {format_level(low)} is above "
                       f"high {format_level(high)}")
    # The source volume as it was when the surface was made (QA B10): a later
    # clear, create or destroy of that volume does not change the metrics.
    source = getattr(surface, "source", None)
    if reference is surface.volume and reference is not None:
        source = reference
    tau_low = to_reference_units(low, source, reference)
    tau_high = to_reference_units(high, source, reference)
    data_range = _source_range(source)
    if data_range is not None:
        data_min, data_max = data_range
        active_low, active_high = data_min < low, data_max > high
    else:
        ref_min, ref_max = reference_range(reference)
        active_low, active_high = ref_min < tau_low, ref_max > tau_high
    byte = source is not None and getattr(source, "dtype", None) == "byte"
    return Band(low, high, tau_low, tau_high, active_low, active_high, byte)


def _source_range(source):
    """(min, max) of the source's finite samples, or None when there are none."""
    if source is None:
        return None
    if hasattr(source, "data_range"):
        return source.data_range
    if getattr(source, "data", None) is None:
        return None
    data = _volume_data(source)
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


# ---------------------------------------------------------------------------
# Progress


INTERACTIVE_PROGRESS = 1_000_000  # samples from which an interactive session shows progress


class Progress:
    """Progress on stderr after each chunk: with `-status`, or at the prompt for large N."""

    def __init__(self, interp, label, status, nsamples):
        self.interp, self.label = interp, label
        self.enabled = bool(status) or (nsamples >= INTERACTIVE_PROGRESS and _interactive(interp))

    def __call__(self, done, total):
        if not self.enabled:
            return
        import sys

        stream = getattr(self.interp, "stderr", None) or sys.stderr
        end = "\n" if done >= total else "\r"
        stream.write(f"{self.label}: {done}/{total} samples ({100.0 * done / total:.0f}%){end}")
        stream.flush()


def status_writer(interp):
    """A function writing one line to the interpreter's stderr (gsap/vp -status)."""
    import sys

    def write(line):
        stream = getattr(interp, "stderr", None) or sys.stderr
        stream.write(line + "\n")
        stream.flush()

    return write


def _interactive(interp):
    try:
        return interp.get_var("::tcl_interactive") == "1"
    except Exception:  # no such variable: not an interactive shell
        return False
