"""rawcon: the contours of every data slice as unconnected line loops (App. C.3).

    rawcon volumeName ?-low value? ?-high value? ?-npts value? ?-status?

The command over rqs.algorithms.rawcon: a mesh of line loops, no faces
("this command does not create a surface").  -npts K > 0 resamples each loop
to K points uniform in arc length; 0 (the default) keeps the points as found.
"""

from rqs.algorithms.raw_contours import rawcon
from rqs.modules.plugin import contour_command

rawcon_command = contour_command(
    rawcon, 0, lambda surface: f"{len(surface.loops)} contours, {len(surface.vertices)} points")


def install(interp):
    interp.register("rawcon", rawcon_command)
