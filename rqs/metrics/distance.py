"""pdp and pdp_image — point distance preservation (Sec. 4.2.3).

    pdp(I) = ∫∫ H(u, v) |∂I/∂u × ∂I/∂v| du dv,   H = dist(I(u, v))   (Eq. 4.6)

the area-weighted mean distance from the reconstruction to the ideal surface,
estimated by Monte Carlo as Appendix B describes (sampling.py,
montecarlo.py): N points by area on a mesh or uniform in (patch, u, v) with
the weight |∂I/∂u × ∂I/∂v| on a parametric surface; the value is the weighted
mean of H and the error the 95% half-width t(0.975, N−1)·s/√N (design note 12).

dist is the distance to the reference isosurface F = τ (App. A.1 distance
functions, Function.distance(p, τ)); with a band whose two ends both make a
sheet, the distance to the nearer sheet.  Against a volume reference it is the
exact distance to that volume's isosurface mesh (meshdistance.py).

The error images (pdp_image here, ivp_image in isovalue.py) store the error
of every vertex of a mesh in surface.vertex_data["error"] and an 8-bit
colormap index in vertex_data["error_index"].
"""

import numpy as np

from rqs.errors import InputError
from rqs.metrics.band import measured_band
from rqs.metrics.coverage import (
    check_covers,
    check_mesh,
    check_not_empty,
    check_reference,
    check_surface,
    clamp_to_world,
)
from rqs.metrics.montecarlo import (
    DEFAULT_SAMPLES,
    check_sampling,
    estimate,
    finite_errors,
)
from rqs.metrics.results import ErrorRange


class DistanceToReference:
    """dist(p) to the reference isosurface on a band (reference units)."""

    def __init__(self, reference, band):
        self.reference = reference
        self.taus = band.candidate_taus()
        self.mesh = None
        if reference.kind == "volume":
            from rqs.metrics.ideal import reference_mesh
            from rqs.metrics.meshdistance import MeshDistance

            mesh = reference_mesh(reference, band)
            if len(mesh.faces) == 0:
                raise InputError("the reference volume has no isosurface on this band: "
                                 "there is nothing to measure distance to")
            self.mesh = MeshDistance(mesh.vertices, mesh.triangles())

    def __call__(self, points):
        if self.mesh is not None:
            return self.mesh.distance(clamp_to_world(self.reference, points))
        d = self.reference.distance(points, self.taus[0])
        for tau in self.taus[1:]:
            d = np.minimum(d, self.reference.distance(points, tau))
        return np.asarray(d, dtype=np.float64)


def pdp(reference, surface, *, nsamples=DEFAULT_SAMPLES, seed=None, tau=None, progress=None):
    """Point distance preservation: the mean distance to the ideal surface (Sec. 4.2.3, Eq. 4.6).

    pdp = ∫∫ dist(I(u, v)) |∂I/∂u × ∂I/∂v| du dv / Area, estimated from
    `nsamples` points drawn uniformly by area (App. B).

    Parameters
    ----------
    reference : Function or Volume
        The reference field F; dist is the distance to its own surface F = 0
        (App. A's distance functions), or to a volume's isosurface mesh.
    surface : MeshSurface or SplineSurface
        The reconstruction, with the band it was made with.
    nsamples : int
        N, 2 <= N <= 10⁹.
    seed : int, optional
        PCG64 seed (>= 0); a fresh one is drawn and reported when None.
    tau : None, float or "band"
        For a function reference: distance to F = 0 (None), to F = tau, or to
        the band's isosurface (the nearer sheet of a two-ended band).
    progress : callable, optional
        ``progress(done_samples, nsamples)`` (rqs.progress).

    Returns
    -------
    MonteCarloResult
        value (world units) ± error (95% half-width), seed, nsamples and the band.

    Raises
    ------
    ParameterError
        nsamples or seed out of range.
    InputError, CoverageError
        An empty surface, a reference without an isosurface, or not covering the surface.
    """
    check_sampling(nsamples, seed)
    check_surface(reference, surface)
    band = measured_band(reference, surface, tau)
    return estimate(reference, surface, DistanceToReference(reference, band), band, nsamples, seed,
                    progress)


def error_index(values):
    """8-bit colormap indices: the raw range [min, max] mapped linearly onto 0..255."""
    lo, hi = float(values.min()), float(values.max())
    if not hi > lo:
        return np.zeros(len(values), dtype=np.uint8)
    return np.clip(np.rint((values - lo) / (hi - lo) * 255.0), 0, 255).astype(np.uint8)


def image_vertices(reference, surface):
    """The vertices of a mesh an error image is made on, checked to lie in the reference's world."""
    check_reference(reference)
    check_not_empty(surface)
    check_mesh(surface, "an error image")
    verts = surface.vertices
    check_covers(reference, surface, verts.min(axis=0), verts.max(axis=0))
    return verts


def store_error_image(surface, values):
    """Keep the raw per-vertex error and its 8-bit index on the mesh; return their ErrorRange."""
    values = finite_errors(values)
    surface.vertex_data["error"] = values
    surface.vertex_data["error_index"] = error_index(values)
    return ErrorRange(float(values.min()), float(values.max()))


def pdp_image(reference, surface):
    """The distance of every vertex of a mesh to the ideal surface, stored on the mesh.

    Parameters
    ----------
    reference : Function or Volume
        The reference field F.
    surface : MeshSurface
        The mesh; gets vertex_data["error"] (distances, world units) and
        vertex_data["error_index"] (0..255 over their range).

    Returns
    -------
    ErrorRange
        min and max of the distances (world units).
    """
    verts = image_vertices(reference, surface)
    dist = DistanceToReference(reference, measured_band(reference, surface))
    return store_error_image(surface, dist(verts))
