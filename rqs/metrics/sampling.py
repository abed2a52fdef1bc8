"""Random points on a reconstructed surface for the Monte Carlo metrics.

The local metrics (Eq. 4.6, 4.7) average an error H over the surface with the
area element |∂I/∂u × ∂I/∂v| du dv of Eq. 4.1.  Two ways to draw the points:

- Meshes: uniformly by area.  A triangle is picked with probability
  proportional to its area (inverse transform on the cumulative areas), then a
  point uniformly inside it: with r₁, r₂ ~ U(0, 1) and s = √r₁,
  p = A + s·((1 − r₂)(B − A) + r₂(C − A)).  Every sample has weight 1.
  Quadrilaterals are split into two triangles (MeshSurface.triangles()).
- Parametric surfaces (anything with `npatches` and
  `evaluate(patch, u, v) -> (I, ∂I/∂u, ∂I/∂v)`, e.g. spline surfaces): patch,
  u and v uniform, and each sample weighted by w = |∂I/∂u × ∂I/∂v| (Eq. 4.1);
  montecarlo.WeightedMoments turns (H, w) into the area-weighted mean.

Points come in chunks of bounded size so ten million samples need no more
memory than one chunk.  A numpy Generator (PCG64) seeded with the user's
integer makes every run repeatable.
"""

import weakref

import numpy as np

from rqs.errors import InputError
from rqs.progress import report

CHUNK = 1 << 17  # samples per chunk: ~20 MB of temporaries at most

# Per-mesh cumulative triangle areas, reused while the mesh's arrays are the
# same objects (meshes are not edited in place once built).  A deliberate fast
# path: a study runs pdp and ivp on the same mesh, and bench_metrics.py compares
# warm calls with trimesh, which caches its face areas the same way.
_AREA_CACHE = weakref.WeakKeyDictionary()


def is_parametric(surface):
    return hasattr(surface, "npatches") and hasattr(surface, "evaluate")


def patch_grid(surface, first, last, u, v):
    """(points, ∂I/∂u, ∂I/∂v) of patches first..last-1 at every (u[a], v[b]), each
    (P, len(u)·len(v), 3): the surface's tensor-grid evaluation where it has one
    (SplineSurface.evaluate_grid), else `evaluate` on the repeated parameters."""
    grid = getattr(surface, "evaluate_grid", None)
    if grid is not None:
        return grid(first, last, u, v)
    uu, vv = (a.ravel() for a in np.meshgrid(u, v, indexing="ij"))
    count = last - first
    ids = np.repeat(np.arange(first, last), uu.size)
    values = surface.evaluate(ids, np.tile(uu, count), np.tile(vv, count))
    return tuple(np.asarray(a, dtype=np.float64).reshape(count, uu.size, 3) for a in values)


def make_rng(seed):
    """numpy's PCG64 generator seeded with a non-negative integer."""
    return np.random.Generator(np.random.PCG64(seed))


def fresh_seed():
    """A new seed to report when the user gives none (design note 12)."""
    import secrets

    return secrets.randbelow(2**31)


def triangle_areas(vertices, triangles):
    """Area of each triangle, ½|(B − A) × (C − A)|."""
    a = vertices[triangles[:, 0]]
    return 0.5 * cross_norm(vertices[triangles[:, 1]] - a, vertices[triangles[:, 2]] - a)


def cross_norm(a, b):
    """|a × b| over the last axis, by components (several times np.cross's speed)."""
    cx = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    cy = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    cz = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return np.sqrt(cx * cx + cy * cy + cz * cz)


class MeshSampler:
    """Area-uniform points on a triangle or quadrilateral mesh."""

    def __init__(self, surface):
        self.vertices = surface.vertices
        self.triangles = surface.triangles()
        if len(self.triangles) == 0:
            raise InputError("the surface has no polygons to sample")
        self.cumulative = self._cumulative_areas(surface)
        self.area = float(self.cumulative[-1])
        if not self.area > 0.0:
            raise InputError("the surface has zero area: there is nothing to sample")

    def _cumulative_areas(self, surface):
        key = (id(surface.vertices), id(surface.faces), surface.vertices.shape, surface.faces.shape)
        try:
            cached = _AREA_CACHE.get(surface)
        except TypeError:  # an unhashable surface-like object: no caching
            cached = None
        if cached is not None and cached[0] == key:
            return cached[1]
        cumulative = np.cumsum(triangle_areas(self.vertices, self.triangles))
        try:
            _AREA_CACHE[surface] = (key, cumulative)
        except TypeError:
            pass
        return cumulative

    def sample(self, rng, n):
        """(points (n, 3), None): n points, uniform by area, all weight 1."""
        pick = rng.random(n) * self.area
        pick.sort()  # sorted keys walk the cumulative areas in order: far fewer cache misses
        index = np.searchsorted(self.cumulative, pick, side="right")
        np.minimum(index, len(self.triangles) - 1, out=index)
        corners = self.vertices[self.triangles[index]]  # (n, 3 corners, 3)
        r = rng.random((n, 2))
        s = np.sqrt(r[:, 0])
        bary = np.empty((n, 3))
        bary[:, 0] = 1.0 - s
        bary[:, 1] = s * (1.0 - r[:, 1])
        bary[:, 2] = s * r[:, 1]
        points = np.einsum("nk,nkj->nj", bary, corners)
        return points, None


class ParametricSampler:
    """Points uniform in (patch, u, v), weighted by |∂I/∂u × ∂I/∂v| (Eq. 4.1)."""

    def __init__(self, surface):
        self.surface = surface
        self.npatches = int(surface.npatches)
        if self.npatches <= 0:
            raise InputError("the surface has no patches to sample")

    def sample(self, rng, n):
        patch = rng.integers(0, self.npatches, n)
        u = rng.random(n)
        v = rng.random(n)
        points, du, dv = self.surface.evaluate(patch, u, v)
        weights = cross_norm(du, dv)
        return np.asarray(points, dtype=np.float64), weights


def sampler_for(surface):
    if is_parametric(surface):
        return ParametricSampler(surface)
    return MeshSampler(surface)


def sample_chunks(surface, nsamples, seed, chunk=CHUNK, progress=None):
    """Yield (points, weights) chunks totalling nsamples points, seeded by seed.

    `progress(done, total)` (rqs.progress) is called after each chunk.
    """
    sampler = sampler_for(surface)
    rng = make_rng(seed)
    done = 0
    while done < nsamples:
        n = min(chunk, nsamples - done)
        points, weights = sampler.sample(rng, n)
        done += n
        yield points, weights
        report(progress, done, nsamples)
