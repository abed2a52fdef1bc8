"""Monte Carlo estimation of surface averages with a 95% confidence interval.

Appendix B of the dissertation estimates an integral by the mean of N random
evaluations and bounds it with Student's t: with sample mean m and sample
standard deviation s the true mean lies in m ± t*·s/√N with 95% confidence,
t* = Student_idf(N − 1, 0.975) (B.3; design note 12 keeps the exact t* rather
than B.4's approximation t* ≈ 2).

The metrics of Eq. 4.6 and 4.7 are area-weighted means of an error H over a
surface.  Samples drawn uniformly by area (meshes) all carry weight 1; samples
drawn uniformly in (patch, u, v) carry the weight w = |∂I/∂u × ∂I/∂v| of
Eq. 4.1.  Both cases use the ratio estimator

    m = Σ wᵢHᵢ / Σ wᵢ,

whose standard error (delta method) is s/√N with

    s² = Var(wH − m·w) / (mean w)²
       = [Var(wH) − 2m·Cov(wH, w) + m²·Var(w)] / (mean w)²;

with w ≡ 1 this is the ordinary sample variance of H.

Samples arrive in chunks.  Each chunk's means and centred co-moments are
computed in two passes over the chunk (stable), and chunks are merged with the
exact pairwise update of Chan, Golub and LeVeque — the one-pass alternative to
B.4's sum-of-squares formula that avoids its round-off, like Welford's method.

`surface_mean` drives it for every local metric: it draws the samples
(sampling.py), evaluates the metric's error function H on them and returns
the estimate with its 95% half-width; `estimate` wraps that up as the
metric's MonteCarloResult.
"""

import numbers

import numpy as np

from rqs.errors import InputError, ParameterError


class WeightedMoments:
    """Running count, means and co-moments of the pair (wH, w) over chunks."""

    def __init__(self):
        self.n = 0
        self.mean = np.zeros(2)
        self.comoment = np.zeros((2, 2))  # Σ (xᵢ − x̄)(xᵢ − x̄)ᵀ

    def add(self, h, w=None):
        """Add a chunk of errors h (n,) with weights w (n,) (None: all 1)."""
        h = np.asarray(h, dtype=np.float64).ravel()
        if w is None:
            w = np.ones_like(h)
        else:
            w = np.asarray(w, dtype=np.float64).ravel()
        n_b = h.size
        if n_b == 0:
            return
        x = np.stack([w * h, w])
        mean_b = x.mean(axis=1)
        centred = x - mean_b[:, None]
        m2_b = centred @ centred.T
        n_a = self.n
        n = n_a + n_b
        delta = mean_b - self.mean
        self.mean = self.mean + delta * (n_b / n)
        self.comoment = self.comoment + m2_b + np.outer(delta, delta) * (n_a * n_b / n)
        self.n = n

    def merge(self, other):
        """Combine with another accumulator (the same exact update)."""
        if other.n == 0:
            return
        n_a, n_b = self.n, other.n
        n = n_a + n_b
        delta = other.mean - self.mean
        self.mean = self.mean + delta * (n_b / n)
        self.comoment = self.comoment + other.comoment + np.outer(delta, delta) * (n_a * n_b / n)
        self.n = n

    def estimate(self):
        """The weighted mean m of H."""
        mean_wh, mean_w = self.mean
        return float(mean_wh / mean_w)

    def std(self):
        """s of the module docstring (sample form, divisor N − 1)."""
        if self.n < 2:
            return float("nan")
        cov = self.comoment / (self.n - 1)
        m = self.estimate()
        var = cov[0, 0] - 2.0 * m * cov[0, 1] + m * m * cov[1, 1]
        return float(np.sqrt(max(var, 0.0)) / self.mean[1])

    def half_width(self, confidence=0.95):
        """t(1 − α/2, N − 1)·s/√N, the half-width of the confidence interval."""
        if self.n < 2:
            return float("inf")
        return float(critical_value(self.n, confidence) * self.std() / np.sqrt(self.n))


def critical_value(n, confidence=0.95):
    """Student_idf(N − 1, 1 − α/2) of Appendix B.3 (scipy.stats.t.ppf's own kernel:
    scipy.special imports in a fraction of scipy.stats' time, which every new
    worker process of a study pays)."""
    from scipy.special import stdtrit

    return float(stdtrit(n - 1, 0.5 + confidence / 2.0))


# ---------------------------------------------------------------------------
# The driver: sample a surface, evaluate an error, accumulate


DEFAULT_SAMPLES = 125_000
MAX_SAMPLES = 1_000_000_000  # about ten minutes of sampling: refuse absurd counts up front


def _is_integer(value):
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def check_sampling(nsamples, seed):
    """ParameterError unless 2 <= nsamples <= MAX_SAMPLES and seed is None or >= 0 (integers)."""
    if not _is_integer(nsamples):
        raise ParameterError(f'nsamples must be a positive integer but got "{nsamples}"',
                             "nsamples")
    if seed is not None and not _is_integer(seed):
        raise ParameterError(f'seed must be a non-negative integer but got "{seed}"', "seed")
    if nsamples <= 0:
        raise ParameterError(f'nsamples must be a positive integer but got "{nsamples}"',
                             "nsamples")
    if nsamples < 2:
        raise ParameterError("nsamples must be at least 2: the 95% interval needs two samples",
                             "nsamples")
    if nsamples > MAX_SAMPLES:
        raise ParameterError(f"nsamples {nsamples} is too many: at most {MAX_SAMPLES}",
                             "nsamples")
    if seed is not None and seed < 0:
        raise ParameterError(f'seed must be a non-negative integer but got "{seed}"', "seed")


def finite_errors(values):
    """The errors as float64, or an InputError where the reference has no value (NaN samples)."""
    values = np.asarray(values, dtype=np.float64)
    bad = ~np.isfinite(values)
    if bad.any():
        raise InputError(f"the reference has no finite value at {int(bad.sum())} of "
                         f"{values.size} points on the surface (NaN samples?)")
    return values


MIN_ROWS_PER_THREAD = 8192  # below this a thread costs more than it saves


def on_all_cores(error_fn, points):
    """error_fn(points) evaluated over blocks of rows on every core, joined in order.

    The error functions work row by row (F(p), dist(p)) in numpy loops that release
    the GIL, so threads over row blocks return exactly the values of one call; the
    moments are then accumulated in the same order as on one core.  The threads are
    RQS_THREADS, else the cores (rqs.algorithms.native.threads, as march).
    """
    from rqs.algorithms.native import threads

    count = min(threads(), len(points) // MIN_ROWS_PER_THREAD)
    if count < 2:
        return error_fn(points)
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(count) as pool:
        parts = list(pool.map(error_fn, np.array_split(points, count)))
    return np.concatenate([np.asarray(part, dtype=np.float64) for part in parts])


def surface_mean(reference, surface, error_fn, nsamples, seed, progress=None):
    """(value, half-width) of the area-weighted mean of error_fn(points) over the surface.

    Points come from rqs.metrics.sampling in chunks; on a parametric surface
    each chunk is checked to lie inside the reference's world (a patch may
    bulge beyond its grid points).  `progress(done, nsamples)` after each chunk.
    """
    from rqs.metrics.coverage import check_points_covered, surface_extent
    from rqs.metrics.sampling import is_parametric, sample_chunks

    parametric = is_parametric(surface)
    extent = surface_extent(surface) if parametric else None
    acc = WeightedMoments()
    for points, weights in sample_chunks(surface, nsamples, seed, progress=progress):
        if parametric:
            check_points_covered(reference, surface, points, extent)
        acc.add(finite_errors(on_all_cores(error_fn, points)), weights)
    if not acc.mean[1] > 0.0:
        raise InputError("the surface has zero area: |∂I/∂u × ∂I/∂v| vanished at every "
                         "sample")
    return acc.estimate(), acc.half_width()


def estimate(reference, surface, error_fn, band, nsamples, seed, progress=None):
    """The MonteCarloResult of a local metric (pdp, ivp); a fresh seed is drawn if seed is None."""
    from rqs.metrics.results import MonteCarloResult
    from rqs.metrics.sampling import fresh_seed

    seed = fresh_seed() if seed is None else int(seed)
    value, error = surface_mean(reference, surface, error_fn, nsamples, seed, progress)
    return MonteCarloResult(value, error, seed, int(nsamples), band.low, band.high,
                            band.tau_low, band.tau_high, band.byte)
