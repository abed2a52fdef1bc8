"""gsap — global surface area preservation (Sec. 4.2.1, App. C.4).

    gsap_signed = (Area_est − Area_ideal) / Area_ideal        (Eq. 4.2)
    gsap_abs    = |Area_est − Area_ideal| / Area_ideal        (Eq. 4.3)

Area_est is the reconstruction's area: Σ of its facets' areas for a mesh
(Sec. 4.3), or Eq. 4.1 with H = 1 for a parametric surface, by Gauss–Legendre
quadrature on each patch.  Area_ideal is the area of the
reference isosurface F = τ inside the world box of the surface's volume
(ideal.py).  Design note 10: with no option the result is the plain difference
Area_est − Area_ideal; `-relative` gives Eq. 4.2 and `-abs` Eq. 4.3 (which is
relative too, so `-abs` with or without `-relative` is Eq. 4.3).  `-status`
reports both areas on stderr.  The result is `gsap VALUE`, VALUE printed as
C's %e.
"""

import math

from rqs.modules import metric_common as common
from rqs.tcl.errors import TclError
from rqs.tcl.options import FLAG, parse_options

USAGE = "functionName surfaceName ?-relative? ?-abs? ?-status?"
SPEC = {"-relative": FLAG, "-abs": FLAG, "-status": FLAG}

QUADRATURE_NODES = 24  # Gauss–Legendre nodes per patch and direction
PATCHES_PER_BATCH = 256  # patches evaluated at once (256·576 points)


def surface_area(surface):
    """Area of a mesh (Σ facet areas, Sec. 4.3), or Eq. 4.1 with H = 1 for a parametric one.

    On a parametric surface each patch's ∫∫ |∂I/∂u × ∂I/∂v| du dv over [0, 1]² is done by
    tensor Gauss–Legendre quadrature: the integrand is the square root of a polynomial, smooth
    on a regular patch, so 24×24 nodes give close to machine precision.
    """
    import numpy as np

    if not common.is_parametric(surface):
        return surface.area()
    x, w = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    t, wt = 0.5 * (x + 1.0), 0.5 * w
    u, v = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
    weight = np.outer(wt, wt).ravel()
    total = 0.0
    npatches = int(surface.npatches)
    for first in range(0, npatches, PATCHES_PER_BATCH):
        ids = np.repeat(np.arange(first, min(first + PATCHES_PER_BATCH, npatches)), u.size)
        reps = len(ids) // u.size
        _, du, dv = surface.evaluate(ids, np.tile(u, reps), np.tile(v, reps))
        total += float(np.tile(weight, reps) @ np.linalg.norm(np.cross(du, dv), axis=1))
    return total


def ideal_surface_area(reference, surface, band=None):
    """Area of the reference isosurface inside the surface's world box."""
    from rqs.modules import ideal

    band = common.resolve_band(reference, surface) if band is None else band
    if reference.kind == "volume":
        return ideal.mesh_ideal_area(reference, band)
    return ideal.ideal_area(reference, band, common.world_box(reference, surface))


def relative_error(estimate, exact, relative, absolute, what):
    """Design note 10: difference, Eq. 4.2/4.4 (signed) or Eq. 4.3/4.5 (abs)."""
    if not (relative or absolute):
        return estimate - exact
    if exact == 0.0:
        raise TclError(f"the ideal {what} is 0 inside the world box: "
                       "a relative error is undefined")
    ratio = (estimate - exact) / exact
    return abs(ratio) if absolute else ratio


def gsap(reference, surface, relative=False, absolute=False, handle="surface", report=None):
    """The gsap metric of a surface against a reference (a float).

    `report(line)`, when given, receives the two areas (the -status output).
    """
    common.check_not_empty(surface, handle)
    common.check_surface_covered(reference, surface, handle)
    estimate = surface_area(surface)
    exact = ideal_surface_area(reference, surface)
    if report is not None:
        report(f"gsap: area of {handle} {estimate:.9g}, ideal area {exact:.9g}")
    return relative_error(estimate, exact, relative, absolute, "surface area")


def cmd_gsap(interp, argv):
    reference, surface = common.get_args(interp, argv, USAGE)
    opts = parse_options(argv, SPEC, start=3)
    report = common.status_writer(interp) if opts.get("-status") else None
    value = gsap(reference, surface, opts.get("-relative", False), opts.get("-abs", False),
                 handle=argv[2], report=report)
    if not math.isfinite(value):
        raise TclError(f"gsap is not finite ({value})")
    return f"gsap {common.fmt(value)}"


def install(interp):
    interp.register("gsap", cmd_gsap)
