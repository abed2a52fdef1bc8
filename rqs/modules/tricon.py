"""tricon: contour triangulation of Ganapathy and Dennehy (Sec. 3.3, App. C.3).

    tricon volumeName ?-low value? ?-high value? ?-npts value? ?-status? ?-close?

The command over rqs.algorithms.tricon: contours on adjacent slices joined
by elementary tiles.  -npts 0 (the default) keeps the contours as found,
K >= 3 resamples each to K points; -close closes the surface with the box's
sides and end caps (design note 15).  The result is a new mesh surface.
"""

from rqs.algorithms.tiling import tricon
from rqs.modules.plugin import contour_command

tricon_command = contour_command(
    tricon, 0, lambda surface: f"{len(surface.faces)} triangles, {len(surface.vertices)} vertices",
    closable=True)


def install(interp):
    interp.register("tricon", tricon_command)
