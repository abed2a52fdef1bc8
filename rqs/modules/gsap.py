"""gsap — global surface area preservation (Sec. 4.2.1, App. C.4), over rqs.metrics.gsap.

    gsap functionName surfaceName ?-relative? ?-abs? ?-tau band|value? ?-status?

Design note 10: with no option the result is the plain difference
Area_est − Area_ideal; -relative gives Eq. 4.2 and -abs Eq. 4.3 (relative
too).  A function reference is measured against its own surface F = 0;
-tau band against the band's isosurface, -tau VALUE against F = VALUE.
-status reports both areas on stderr.  The result is `gsap VALUE`,
VALUE printed as C's %e.
"""

from rqs.modules.plugin import global_metric_command


def cmd_gsap(interp, argv):
    from rqs.metrics.preservation import gsap

    return global_metric_command(interp, argv, "gsap", gsap, "area")


def install(interp):
    interp.register("gsap", cmd_gsap)
