"""splcon: contour spline lofting of Sunguroff and Greenberg (Sec. 3.4, App. C.3).

    splcon volumeName ?-low value? ?-high value? ?-npts value? ?-status? ?-close?

The command over rqs.algorithms.splcon: the slice contours resampled to
K = -npts points (default 25; 0 keeps each chain's largest count), fitted
by closed B-splines and lofted into bicubic patches; -close closes it with
the box's sides and end caps (design note 15).  The result is a new spline
surface.
"""

from rqs.algorithms.lofting import DEFAULT_NPTS, splcon
from rqs.modules.plugin import contour_command

splcon_command = contour_command(
    splcon, DEFAULT_NPTS, lambda surface: f"{surface.npatches} patches", closable=True)


def install(interp):
    interp.register("splcon", splcon_command)
