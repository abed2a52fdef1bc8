"""rawcon: the contours of every data slice as unconnected line loops (App. C.3).

    rawcon volumeName ?-low value? ?-high value? ?-npts value? ?-status?

The command over rqs.algorithms.rawcon: a mesh of line loops, no faces
("this command does not create a surface").  -npts K > 0 resamples each loop
to K points uniform in arc length; 0 (the default) keeps the points as found.
"""

from rqs.algorithms.raw_contours import rawcon
from rqs.modules.plugin import reconstruct


def rawcon_command(interp, argv):
    return reconstruct(
        interp, argv,
        lambda volume, low, high, opts, progress: rawcon(volume, low, high, npts=opts["-npts"],
                                                         progress=progress),
        lambda surface: f"{len(surface.loops)} contours, {len(surface.vertices)} points",
        npts=0)


def install(interp):
    interp.register("rawcon", rawcon_command)
