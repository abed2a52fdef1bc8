"""ivp and ivp_image — isovalue preservation (Sec. 4.2.4).

    ivp_mse(τ, I) = ∫∫ H(u, v) |∂I/∂u × ∂I/∂v| du dv,
    H = ((F(I(u, v)) − τ) / τ)²,  τ ≠ 0                         (Eq. 4.7)

the area-weighted mean squared relative isovalue error, by Monte Carlo as pdp
(Appendix B; design note 12).  F is the reference: an analytic function, or a
volume with trilinear values (Sec. 6.3).  τ for a sample is the end of the
threshold band nearer to F(p) (among the ends the data cross), in the
reference's units (design note 6).

Normalisation (design note 12), normalize = "tau" | "range" | "none":
  tau    divide by τ (Eq. 4.7); an error where τ = 0;
  range  divide by the reference's value range max − min over its world;
  none   H = (F(p) − τ)², no division;
  None (default): tau, except range where τ = 0.
"""

import numpy as np

from rqs.errors import InputError, ParameterError
from rqs.metrics.band import reference_range, require_band, resolve_band
from rqs.metrics.coverage import check_surface, clamp_to_world
from rqs.metrics.distance import image_vertices, store_error_image
from rqs.metrics.montecarlo import DEFAULT_SAMPLES, check_sampling, estimate

NORMALIZE = ("tau", "range", "none")


class IsovalueError:
    """H(p) = ((F(p) − τ)/d)², τ the nearer band end, d by the normalisation rule."""

    def __init__(self, reference, band, normalize=None):
        if normalize is not None and normalize not in NORMALIZE:
            raise ParameterError(f'bad normalize "{normalize}": must be tau, range, or none',
                                 "normalize")
        self.reference = reference
        self.taus = np.array(band.candidate_taus(), dtype=np.float64)
        self.normalize = normalize
        if normalize == "tau" and np.any(self.taus == 0.0):
            raise ParameterError("normalize tau divides by the threshold, but τ = 0 here; "
                                 "use normalize range or none", "normalize")
        self.range = None
        if normalize == "range" or (normalize is None and np.any(self.taus == 0.0)):
            lo, hi = reference_range(reference)
            self.range = hi - lo
            if not self.range > 0:
                raise InputError("the reference is constant (its value range is 0): "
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
        f = np.asarray(self.reference.value(clamp_to_world(self.reference, points)),
                       dtype=np.float64)
        if len(self.taus) == 1:
            # The common single-τ case without the where/compare passes: one
            # subtract and one multiply per sample (bench_metrics.py times ivp).
            scaled = (f - self.taus[0]) * (1.0 / self.divisors[0])
        else:
            low_nearer = np.abs(f - self.taus[0]) <= np.abs(f - self.taus[1])
            scaled = np.where(low_nearer, (f - self.taus[0]) / self.divisors[0],
                              (f - self.taus[1]) / self.divisors[1])
        return scaled * scaled


def ivp(reference, surface, *, nsamples=DEFAULT_SAMPLES, seed=None, low=None, high=None,
        normalize=None, progress=None):
    """Isovalue preservation: the mean squared relative error of F on the surface (Eq. 4.7).

    ivp = ∫∫ ((F(I(u, v)) − τ)/τ)² |∂I/∂u × ∂I/∂v| du dv / Area, τ the band
    end nearer to F(p), estimated from `nsamples` points (App. B).

    Parameters
    ----------
    reference : Function or Volume
        The reference field F (a volume gives trilinear values).
    surface : MeshSurface or SplineSurface
        The reconstruction.
    nsamples : int
        N, 2 <= N <= 10⁹.
    seed : int, optional
        PCG64 seed (>= 0); a fresh one is drawn and reported when None.
    low, high : float, optional
        The band in the surface's units; default the reconstruction's own
        (required for a mesh read from a file without one).
    normalize : {"tau", "range", "none"}, optional
        The divisor of F − τ (module docstring); default τ, or the
        reference's range where τ = 0.
    progress : callable, optional
        ``progress(done_samples, nsamples)`` (rqs.progress).

    Returns
    -------
    MonteCarloResult
        value (unitless; reference units² with normalize="none") ± error,
        seed, nsamples, the band and its τ ends in the reference's units.

    Raises
    ------
    ParameterError
        nsamples, seed, normalize or the band out of range.
    NoBandError
        The surface has no band and low/high are not given.
    InputError, CoverageError
        An empty surface, or a reference not covering it.
    """
    check_sampling(nsamples, seed)
    check_surface(reference, surface)
    require_band(surface, low, high)
    band = resolve_band(reference, surface, low, high)
    return estimate(reference, surface, IsovalueError(reference, band, normalize), band,
                    nsamples, seed, progress)


def ivp_image(reference, surface, *, low=None, high=None, normalize=None):
    """H of Eq. 4.7 at every vertex of a mesh, stored on the mesh (vertex_data["error"]).

    Parameters as ivp.  Returns the ErrorRange (min, max) of H.
    """
    verts = image_vertices(reference, surface)
    require_band(surface, low, high)
    band = resolve_band(reference, surface, low, high)
    return store_error_image(surface, IsovalueError(reference, band, normalize)(verts))
