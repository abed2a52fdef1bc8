"""track: surface tracking (Sec. 3.2, App. C.3) — the command over rqs.algorithms.track.

    track volumeName ?-low value? ?-high value? ?-status? ?-normals? ?-seed {x y z}?

-seed names a 1-voxel {x y z} in node indices whose boundary face starts the
tracking; -normals adds outward vertex normals.  The result is the handle of
a new mesh surface of quadrilaterals.
"""

from rqs.algorithms.tracking import track
from rqs.modules.datatypes import VOXEL
from rqs.modules.plugin import reconstruct
from rqs.tcl.options import FLAG

EXTRA = {"-normals": FLAG, "-seed": VOXEL}


def _build(volume, low, high, opts, progress):
    return track(volume, low, high, normals=bool(opts.get("-normals")), seed=opts.get("-seed"),
                 progress=progress)


def track_command(interp, argv):
    return reconstruct(interp, argv, _build,
                       lambda surface: f"{surface.polygon_count} faces on the seed's surface",
                       extra=EXTRA, auto_status=True, unit="stage")


def install(interp):
    interp.register("track", track_command)
