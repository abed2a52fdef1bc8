"""vp — volume preservation (Sec. 4.2.2), the metric App. C.4 omits.

    vp_signed = (Volume_est − Volume_ideal) / Volume_ideal    (Eq. 4.4)
    vp_abs    = |Volume_est − Volume_ideal| / Volume_ideal    (Eq. 4.5)

Volume_est is the volume the reconstruction encloses, by the divergence
theorem over its closed mesh: Σ (v₀ · (v₁ × v₂)) / 6 over triangles facing
out of the band (the "pyramids" of Sec. 4.2.2).  An open mesh encloses no
volume: it is an error that says how many boundary edges it has (design
note 11).  Volume_ideal is the volume of the band's region
{τ_low ≤ F ≤ τ_high} inside the world box (ideal.py).  Options and output as
gsap: no option gives the difference, `-relative` Eq. 4.4, `-abs` Eq. 4.5
(relative too); `-status` reports both volumes on stderr; the result is
`vp VALUE` with VALUE as %e.
"""

import math

from rqs.modules import metric_common as common
from rqs.modules.gsap import relative_error
from rqs.tcl.errors import TclError
from rqs.tcl.options import FLAG, parse_options

USAGE = "functionName surfaceName ?-relative? ?-abs? ?-status?"
SPEC = {"-relative": FLAG, "-abs": FLAG, "-status": FLAG}


def enclosed_volume(surface, handle="surface"):
    """Divergence-theorem volume of a closed mesh; TclError for open or parametric ones."""
    if common.is_parametric(surface):
        raise TclError(f'vp needs a closed polygonal mesh, but "{handle}" is a parametric '
                       "surface")
    open_edges = surface.boundary_edge_count()
    if open_edges:
        raise TclError(f'surface "{handle}" is not closed: it has {open_edges} boundary '
                       f"edge{'s' if open_edges != 1 else ''}, so it encloses no volume")
    return surface.enclosed_volume()


def ideal_enclosed_volume(reference, surface, band=None):
    from rqs.modules import ideal

    band = common.resolve_band(reference, surface) if band is None else band
    if reference.kind == "volume":
        return ideal.mesh_ideal_volume(reference, band)
    return ideal.ideal_volume(reference, band, common.world_box(reference, surface))


def vp(reference, surface, relative=False, absolute=False, handle="surface", report=None):
    """The vp metric of a closed mesh against a reference (a float)."""
    common.check_not_empty(surface, handle)
    estimate = enclosed_volume(surface, handle)
    common.check_surface_covered(reference, surface, handle)
    exact = ideal_enclosed_volume(reference, surface)
    if report is not None:
        report(f"vp: volume of {handle} {estimate:.9g}, ideal volume {exact:.9g}")
    return relative_error(estimate, exact, relative, absolute, "volume")


def cmd_vp(interp, argv):
    reference, surface = common.get_args(interp, argv, USAGE)
    opts = parse_options(argv, SPEC, start=3)
    report = common.status_writer(interp) if opts.get("-status") else None
    value = vp(reference, surface, opts.get("-relative", False), opts.get("-abs", False),
               handle=argv[2], report=report)
    if not math.isfinite(value):
        raise TclError(f"vp is not finite ({value})")
    return f"vp {common.fmt(value)}"


def install(interp):
    interp.register("vp", cmd_vp)
