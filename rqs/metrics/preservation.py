"""The global metrics: gsap (Sec. 4.2.1) and vp (Sec. 4.2.2).

    gsap_signed = (Area_est − Area_ideal) / Area_ideal        (Eq. 4.2)
    gsap_abs    = |Area_est − Area_ideal| / Area_ideal        (Eq. 4.3)
    vp_signed   = (Volume_est − Volume_ideal) / Volume_ideal  (Eq. 4.4)
    vp_abs      = |Volume_est − Volume_ideal| / Volume_ideal  (Eq. 4.5)

Area_est is the reconstruction's area: Σ of its facets' areas for a mesh
(Sec. 4.3), or Eq. 4.1 with H = 1 for a parametric surface, by Gauss–Legendre
quadrature on each patch.  Volume_est is the volume a closed mesh encloses, by
the divergence theorem: Σ (v₀ · (v₁ × v₂)) / 6 over triangles facing out of
the band (the "pyramids" of Sec. 4.2.2); an open mesh encloses no volume
(design note 11).  The ideal quantities are those of the real surface 𝓘 and
of the band's region on its side, inside the world box of the surface's
volume (ideal.py): for a function reference 𝓘 is its own surface F = 0, or
F = τ with tau (band.measured_band); for a volume its isosurface at the band.

Design note 10: by default the result is the plain difference estimate −
exact; relative=True gives Eq. 4.2/4.4 and absolute=True Eq. 4.3/4.5 (which
is relative too, so absolute with or without relative is Eq. 4.3/4.5).
"""

from rqs.errors import InputError
from rqs.metrics import ideal
from rqs.metrics.band import measured_band, resolve_band, world_box
from rqs.metrics.coverage import check_mesh, check_not_empty, check_reference, check_surface
from rqs.metrics.results import GsapResult, VpResult
from rqs.metrics.sampling import cross_norm, is_parametric, patch_grid

QUADRATURE_NODES = 24  # Gauss–Legendre nodes per patch and direction
PATCHES_PER_BATCH = 256  # patches evaluated at once (256·576 points)


def surface_area(surface):
    """Area of a mesh (Σ facet areas, Sec. 4.3), or Eq. 4.1 with H = 1 for a parametric one.

    On a parametric surface each patch's ∫∫ |∂I/∂u × ∂I/∂v| du dv over [0, 1]² is done
    by tensor Gauss–Legendre quadrature: the integrand is the square root of a polynomial,
    smooth on a regular patch, so 24×24 nodes give close to machine precision.
    """
    import numpy as np

    if not is_parametric(surface):
        return surface.area()
    x, w = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    t, wt = 0.5 * (x + 1.0), 0.5 * w
    weight = np.outer(wt, wt).ravel()
    total = 0.0
    npatches = int(surface.npatches)
    for first in range(0, npatches, PATCHES_PER_BATCH):
        _, du, dv = patch_grid(surface, first, min(first + PATCHES_PER_BATCH, npatches), t, t)
        total += float((cross_norm(du, dv) @ weight).sum())
    return total


def enclosed_volume(surface):
    """Divergence-theorem volume of a closed mesh; InputError for an open or parametric one."""
    check_mesh(surface, "vp")
    open_edges = surface.boundary_edge_count()
    if open_edges:
        raise InputError(f"the surface is not closed: it has {open_edges} boundary "
                         f"edge{'s' if open_edges != 1 else ''}, so it encloses no volume")
    return surface.enclosed_volume()


def ideal_surface_area(reference, surface, band=None):
    """Area of the reference isosurface inside the surface's world box."""
    band = resolve_band(reference, surface) if band is None else band
    if reference.kind == "volume":
        return ideal.mesh_ideal_area(reference, band)
    return ideal.ideal_area(reference, band, world_box(reference, surface))


def ideal_enclosed_volume(reference, surface, band=None):
    """Volume of the band's region of the reference inside the surface's world box."""
    band = resolve_band(reference, surface) if band is None else band
    if reference.kind == "volume":
        return ideal.mesh_ideal_volume(reference, band)
    return ideal.ideal_volume(reference, band, world_box(reference, surface))


def compare(estimate, exact, relative, absolute, what):
    """(value, mode) by design note 10: difference, Eq. 4.2/4.4 (signed) or Eq. 4.3/4.5 (abs)."""
    if not (relative or absolute):
        return estimate - exact, "difference"
    if exact == 0.0:
        raise InputError(f"the ideal {what} is 0 inside the world box: "
                         "a relative error is undefined")
    ratio = (estimate - exact) / exact
    return (abs(ratio), "absolute") if absolute else (ratio, "relative")


def _global(name, result_type, estimate_fn, exact_fn, what, reference, surface, relative,
            absolute, tau):
    """The shared body of gsap and vp: measure, compare, check the value is finite."""
    import math

    check_reference(reference)
    check_not_empty(surface)
    estimate = estimate_fn(surface)
    check_surface(reference, surface)
    exact = exact_fn(reference, surface, measured_band(reference, surface, tau))
    value, mode = compare(estimate, exact, relative, absolute, what)
    if not math.isfinite(value):
        raise InputError(f"{name} is not finite ({value})")
    return result_type(float(value), float(estimate), float(exact), mode)


def gsap(reference, surface, *, relative=False, absolute=False, tau=None):
    """Global surface area preservation of a reconstruction (Sec. 4.2.1, Eq. 4.2-4.3).

    Parameters
    ----------
    reference : Function or Volume
        The reference field F (an analytic function of App. A.1, or a volume
        whose own marching-cubes isosurface is the ideal surface).
    surface : MeshSurface or SplineSurface
        The reconstruction; it remembers its band and its volume's world box.
    relative : bool
        (Area_est − Area_ideal) / Area_ideal (Eq. 4.2).
    absolute : bool
        |Area_est − Area_ideal| / Area_ideal (Eq. 4.3).
    tau : None, float or "band"
        What a function reference's ideal surface is: F = 0 (None, the
        function's own surface), F = tau, or the band's isosurface.

    Returns
    -------
    GsapResult
        value (world units² for the default difference, else unitless),
        estimate and exact areas (world units²), mode.

    Raises
    ------
    InputError
        An empty surface, an ideal area of 0 with relative/absolute.
    CoverageError
        The reference's world does not hold the surface.
    """
    return _global("gsap", GsapResult, surface_area, ideal_surface_area, "surface area",
                   reference, surface, relative, absolute, tau)


def vp(reference, surface, *, relative=False, absolute=False, tau=None):
    """Volume preservation of a closed mesh (Sec. 4.2.2, Eq. 4.4-4.5).

    Parameters
    ----------
    reference : Function or Volume
        The reference field F.
    surface : MeshSurface
        A closed mesh (no boundary edges).
    relative : bool
        (Volume_est − Volume_ideal) / Volume_ideal (Eq. 4.4).
    absolute : bool
        |Volume_est − Volume_ideal| / Volume_ideal (Eq. 4.5).
    tau : None, float or "band"
        As gsap's: the region on the band's side of F = 0, of F = tau, or the band's.

    Returns
    -------
    VpResult
        value (world units³ for the default difference, else unitless),
        estimate and exact volumes (world units³), mode.

    Raises
    ------
    InputError
        An empty, open or parametric surface.
    CoverageError
        The reference's world does not hold the surface.
    """
    return _global("vp", VpResult, enclosed_volume, ideal_enclosed_volume, "volume",
                   reference, surface, relative, absolute, tau)
