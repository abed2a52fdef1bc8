"""ivp and ivpImage — isovalue preservation (Sec. 4.2.4, App. C.4).

    ivp_mse(τ, I) = ∫∫ H(u, v) |∂I/∂u × ∂I/∂v| du dv,
    H = ((F(I(u, v)) − τ) / τ)²,  τ ≠ 0                         (Eq. 4.7)

the area-weighted mean squared relative isovalue error, by Monte Carlo as pdp
(Appendix B; design note 12).  F is the reference: an analytic function, or a
volume with trilinear values (Sec. 6.3).  τ for a sample is the end of the
threshold band nearer to F(p) (among the ends the data cross), in the
reference's units (design note 6).

Normalisation (design note 12), `-normalize tau|range|none`:
  tau    divide by τ (Eq. 4.7); an error where τ = 0;
  range  divide by the reference's value range max − min over its world;
  none   H = (F(p) − τ)², no division;
  default: tau, except range where τ = 0.

Result: `ivp {nsamples seed} {low high} {value error}`; low and high are the
band as reconstructed (or as given with -low/-high), in the surface's units,
value and error as %e.  `ivpImage FUNCTION SURFACE ?-low v? ?-high v?` stores
H at every vertex of a mesh and returns `{min max}`.
"""

import numpy as np

from rqs.modules import metric_common as common
from rqs.modules.pdp import (DEFAULT_SAMPLES, image_mesh, monte_carlo, parse_sampling,
                             store_error_image)
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, FLAG, INT, choice, parse_options

NORMALIZE = ("tau", "range", "none")
USAGE = ("functionName surfaceName ?-nsamples N? ?-seed S? ?-low v? ?-high v? "
         "?-normalize tau|range|none? ?-status?")
SPEC = {"-nsamples": INT, "-seed": INT, "-low": DOUBLE, "-high": DOUBLE,
        "-normalize": choice(*NORMALIZE), "-status": FLAG}
IMAGE_SPEC = {"-low": DOUBLE, "-high": DOUBLE, "-normalize": choice(*NORMALIZE)}


class IsovalueError:
    """H(p) = ((F(p) − τ)/d)², τ the nearer band end, d by the normalisation rule."""

    def __init__(self, reference, band, normalize=None):
        if normalize is not None and normalize not in NORMALIZE:
            raise TclError(f'bad normalization "{normalize}": must be tau, range, or none')
        self.reference = reference
        self.taus = np.array(band.candidate_taus(), dtype=np.float64)
        self.normalize = normalize
        if normalize == "tau" and np.any(self.taus == 0.0):
            raise TclError("-normalize tau divides by the threshold, but τ = 0 here; "
                           "use -normalize range or none")
        self.range = None
        if normalize == "range" or (normalize is None and np.any(self.taus == 0.0)):
            lo, hi = common.reference_range(reference)
            self.range = hi - lo
            if not self.range > 0:
                raise TclError("the reference is constant (its value range is 0): "
                               "ivp cannot normalise by it")
        # The divisor for each candidate τ under the normalisation rule.
        if normalize == "none":
            self.divisors = np.ones_like(self.taus)
        elif normalize == "range":
            self.divisors = np.full_like(self.taus, self.range)
        elif normalize == "tau":
            self.divisors = self.taus.copy()
        else:
            self.divisors = np.where(self.taus != 0.0, self.taus, self.range or 1.0)

    def __call__(self, points):
        f = np.asarray(self.reference.value(points), dtype=np.float64)
        if len(self.taus) == 1:
            scaled = (f - self.taus[0]) * (1.0 / self.divisors[0])
        else:
            low_nearer = np.abs(f - self.taus[0]) <= np.abs(f - self.taus[1])
            scaled = np.where(low_nearer, (f - self.taus[0]) / self.divisors[0],
                              (f - self.taus[1]) / self.divisors[1])
        return scaled * scaled


def _check_has_band(surface, low, high, handle):
    """C.4: -low/-high default to the reconstruction's band; a surface read from
    a file without one (OBJ, STL) must be given them (QA I20)."""
    missing = [name for name, given, own in (("-low", low, surface.low), ("-high", high, surface.high))
               if given is None and own is None]
    if missing:
        raise TclError(f'surface "{handle}" has no threshold band: give {" and ".join(missing)}')


def ivp(reference, surface, nsamples=DEFAULT_SAMPLES, seed=None, low=None, high=None,
        normalize=None, handle="surface", progress=None):
    """(band, value, error, seed) of ivp; a fresh seed is drawn when none is given."""
    from rqs.modules.sampling import fresh_seed

    common.check_not_empty(surface, handle)
    common.check_surface_covered(reference, surface, handle)
    _check_has_band(surface, low, high, handle)
    band = common.resolve_band(reference, surface, low, high)
    error_fn = IsovalueError(reference, band, normalize)
    seed = fresh_seed() if seed is None else seed
    value, error = monte_carlo(reference, surface, error_fn, nsamples, seed, handle, progress)
    return band, value, error, seed


def cmd_ivp(interp, argv):
    reference, surface = common.get_args(interp, argv, USAGE)
    opts, nsamples, seed = parse_sampling(argv, SPEC)
    progress = common.Progress(interp, "ivp", opts.get("-status"), nsamples)
    band, value, error, seed = ivp(reference, surface, nsamples, seed, opts.get("-low"),
                                   opts.get("-high"), opts.get("-normalize"), argv[2],
                                   progress)
    return (f"ivp {{{nsamples} {seed}}} {{{band.text()}}} "
            f"{{{common.fmt(value)} {common.fmt(error)}}}")


def ivp_image(reference, surface, low=None, high=None, normalize=None, handle="surface"):
    """Per-vertex H stored on the mesh; returns (min, max)."""
    image_mesh(surface, handle)
    verts = surface.vertices
    common.check_covers(reference, verts.min(axis=0), verts.max(axis=0), handle,
                        common.coverage_slack(reference, surface))
    _check_has_band(surface, low, high, handle)
    band = common.resolve_band(reference, surface, low, high)
    values = IsovalueError(reference, band, normalize)(verts)
    return store_error_image(surface, values)


def cmd_ivp_image(interp, argv):
    reference, surface = common.get_args(interp, argv,
                                         "functionName surfaceName ?-low v? ?-high v?")
    opts = parse_options(argv, IMAGE_SPEC, start=3)
    lo, hi = ivp_image(reference, surface, opts.get("-low"), opts.get("-high"),
                       opts.get("-normalize"), argv[2])
    return f"{common.fmt(lo)} {common.fmt(hi)}"


def install(interp):
    interp.register("ivp", cmd_ivp)
    interp.register("ivpImage", cmd_ivp_image)
