"""pdp and pdpImage — point distance preservation (Sec. 4.2.3, App. C.4).

    pdp(I) = ∫∫ H(u, v) |∂I/∂u × ∂I/∂v| du dv,   H = dist(I(u, v))   (Eq. 4.6)

the area-weighted mean distance from the reconstruction to the ideal surface,
estimated by Monte Carlo as Appendix B describes (sampling.py,
montecarlo.py): N points by area on a mesh or uniform in (patch, u, v) with
the weight |∂I/∂u × ∂I/∂v| on a parametric surface; VALUE is the weighted
mean of H and ERROR the 95% half-width t(0.975, N−1)·s/√N (design note 12).

dist is the distance to the reference isosurface F = τ (App. A.1 distance
functions, Function.distance(p, τ)); with a band whose two ends both make a
sheet, the distance to the nearer sheet.  Against a volume reference it is the
exact distance to that volume's isosurface mesh (meshdistance.py).

Result: `pdp {nsamples seed} {value error}`, numbers as %e.
`pdpImage FUNCTION SURFACE` stores the distance of every vertex of a mesh in
surface.vertex_data["error"] (and an 8-bit colormap index in
vertex_data["error_index"]) and returns `{min max}` of the raw distances.
"""

import numpy as np

from rqs.modules import metric_common as common
from rqs.tcl.errors import TclError
from rqs.tcl.options import FLAG, INT, parse_options

DEFAULT_SAMPLES = 125_000
MAX_SAMPLES = 1_000_000_000  # about ten minutes of sampling: refuse absurd counts up front
USAGE = "functionName surfaceName ?-nsamples N? ?-seed S? ?-status?"
SPEC = {"-nsamples": INT, "-seed": INT, "-status": FLAG}


class DistanceToReference:
    """dist(p) to the reference isosurface on a band (reference units)."""

    def __init__(self, reference, band):
        self.reference = reference
        self.taus = band.candidate_taus()
        self.mesh = None
        if reference.kind == "volume":
            from rqs.modules.ideal import reference_mesh
            from rqs.modules.meshdistance import MeshDistance

            mesh = reference_mesh(reference, band)
            if len(mesh.faces) == 0:
                raise TclError("the reference volume has no isosurface on this band: "
                               "there is nothing to measure distance to")
            self.mesh = MeshDistance(mesh.vertices, mesh.triangles())

    def __call__(self, points):
        if self.mesh is not None:
            return self.mesh.distance(points)
        d = self.reference.distance(points, self.taus[0])
        for tau in self.taus[1:]:
            d = np.minimum(d, self.reference.distance(points, tau))
        return np.asarray(d, dtype=np.float64)


def monte_carlo(reference, surface, error_fn, nsamples, seed, handle="surface", progress=None):
    """(value, half-width) of the area-weighted mean of error_fn over the surface."""
    from rqs.modules.montecarlo import WeightedMoments
    from rqs.modules.sampling import sample_chunks

    parametric = common.is_parametric(surface)
    extent = common.surface_extent(surface) if parametric else None
    acc = WeightedMoments()
    for points, weights in sample_chunks(surface, nsamples, seed, progress=progress):
        if parametric:
            common.check_points_covered(reference, surface, points, handle, extent)
        acc.add(finite_errors(error_fn(points)), weights)
    if not acc.mean[1] > 0.0:
        raise TclError(f'surface "{handle}" has zero area: |∂I/∂u × ∂I/∂v| vanished at '
                       "every sample")
    return acc.estimate(), acc.half_width()


def finite_errors(values):
    """The errors, or a TclError where the reference has no value (NaN samples)."""
    values = np.asarray(values, dtype=np.float64)
    bad = ~np.isfinite(values)
    if bad.any():
        raise TclError(f"the reference has no finite value at {int(bad.sum())} of "
                       f"{values.size} points on the surface (NaN samples?)")
    return values


def pdp(reference, surface, nsamples=DEFAULT_SAMPLES, seed=None, handle="surface",
        progress=None):
    """(value, error, seed) of pdp; a fresh seed is drawn when none is given."""
    from rqs.modules.sampling import fresh_seed

    common.check_not_empty(surface, handle)
    common.check_surface_covered(reference, surface, handle)
    seed = fresh_seed() if seed is None else seed
    dist = DistanceToReference(reference, common.resolve_band(reference, surface))
    value, error = monte_carlo(reference, surface, dist, nsamples, seed, handle, progress)
    return value, error, seed


def parse_sampling(argv, spec, start=3):
    """The -nsamples/-seed/-status options shared by pdp and ivp."""
    opts = parse_options(argv, spec, start)
    nsamples = common.positive_int(opts.get("-nsamples", DEFAULT_SAMPLES), "-nsamples")
    if nsamples < 2:
        raise TclError("-nsamples must be at least 2: the 95% interval needs two samples")
    if nsamples > MAX_SAMPLES:
        raise TclError(f"-nsamples {nsamples} is too many: at most {MAX_SAMPLES}")
    seed = opts.get("-seed")
    if seed is not None:
        common.check_seed(seed)
    return opts, nsamples, seed


def cmd_pdp(interp, argv):
    reference, surface = common.get_args(interp, argv, USAGE)
    opts, nsamples, seed = parse_sampling(argv, SPEC)
    progress = common.Progress(interp, "pdp", opts.get("-status"), nsamples)
    value, error, seed = pdp(reference, surface, nsamples, seed, argv[2], progress)
    return f"pdp {{{nsamples} {seed}}} {{{common.fmt(value)} {common.fmt(error)}}}"


# ---------------------------------------------------------------------------
# Error images


def error_index(values):
    """8-bit colormap indices: the raw range [min, max] mapped linearly onto 0..255."""
    lo, hi = float(values.min()), float(values.max())
    if not hi > lo:
        return np.zeros(len(values), dtype=np.uint8)
    return np.clip(np.rint((values - lo) / (hi - lo) * 255.0), 0, 255).astype(np.uint8)


def store_error_image(surface, values):
    """Keep the raw per-vertex error and its 8-bit index on the mesh; return (min, max)."""
    values = finite_errors(values)
    index = error_index(values)
    surface.vertex_data["error"] = values
    surface.vertex_data["error_index"] = index
    return float(values.min()), float(values.max())


def image_mesh(surface, handle):
    common.check_not_empty(surface, handle)
    if common.is_parametric(surface):
        raise TclError(f'"{handle}" is a parametric surface: error images need a mesh '
                       "with vertices")


def pdp_image(reference, surface, handle="surface"):
    """Per-vertex distances to the reference isosurface, stored on the mesh."""
    image_mesh(surface, handle)
    verts = surface.vertices
    common.check_covers(reference, verts.min(axis=0), verts.max(axis=0), handle,
                        common.coverage_slack(reference, surface))
    dist = DistanceToReference(reference, common.resolve_band(reference, surface))
    values = dist(verts)
    return store_error_image(surface, values)


def cmd_pdp_image(interp, argv):
    reference, surface = common.get_args(interp, argv, "functionName surfaceName")
    if len(argv) > 3:
        raise TclError(f'wrong # args: should be "{argv[0]} functionName surfaceName"')
    lo, hi = pdp_image(reference, surface, argv[2])
    return f"{common.fmt(lo)} {common.fmt(hi)}"


def install(interp):
    interp.register("pdp", cmd_pdp)
    interp.register("pdpImage", cmd_pdp_image)
