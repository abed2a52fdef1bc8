"""vp — volume preservation (Sec. 4.2.2; App. C.4 omits it), over rqs.metrics.vp.

    vp functionName surfaceName ?-relative? ?-abs? ?-tau band|value? ?-status?

Options and output as gsap: no option gives Volume_est − Volume_ideal,
-relative Eq. 4.4, -abs Eq. 4.5; -status reports both volumes on stderr; the
result is `vp VALUE` with VALUE as %e.  The surface must be a closed mesh.
"""

from rqs.modules.plugin import global_metric_command


def cmd_vp(interp, argv):
    from rqs.metrics.preservation import vp

    return global_metric_command(interp, argv, "vp", vp, "volume")


def install(interp):
    interp.register("vp", cmd_vp)
