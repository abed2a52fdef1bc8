"""tricon: contour triangulation of Ganapathy and Dennehy (Sec. 3.3, App. C.3).

    tricon volumeName ?-low value? ?-high value? ?-npts value? ?-status?

The command over rqs.algorithms.tricon: contours on adjacent slices joined
by elementary tiles.  -npts 0 (the default) keeps the contours as found,
K >= 3 resamples each to K points.  The result is a new mesh surface.
"""

from rqs.algorithms.tiling import tricon
from rqs.modules.plugin import contour_command

tricon_command = contour_command(
    tricon, 0, lambda surface: f"{len(surface.faces)} triangles, {len(surface.vertices)} vertices")


def install(interp):
    interp.register("tricon", tricon_command)
