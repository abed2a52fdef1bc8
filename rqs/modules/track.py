"""track: surface tracking (Sec. 3.2, App. C.3) — the command over rqs.algorithms.track.

    track volumeName ?-low value? ?-high value? ?-status? ?-normals? ?-seed {x y z}? ?-all?
          ?-close?

By default the largest connected piece; -seed names a 1-voxel {x y z} in
node indices whose boundary face starts the tracking; -all keeps every
piece.  Faces on the voxel box are dropped unless -close.  Every mesh has
outward vertex normals (App. C.3's -normals is accepted and changes
nothing).  The result is the handle of a new mesh surface of quadrilaterals.
"""

from rqs.algorithms.tracking import track
from rqs.modules.datatypes import VOXEL
from rqs.modules.plugin import reconstruct
from rqs.tcl.errors import TclError
from rqs.tcl.options import FLAG

EXTRA = {"-normals": FLAG, "-seed": VOXEL, "-all": FLAG, "-close": FLAG}


def _build(volume, low, high, opts, progress):
    if "-seed" in opts and opts.get("-all"):
        raise TclError("track: -seed and -all cannot be given together")
    return track(volume, low, high, seed=opts.get("-seed"), every=bool(opts.get("-all")),
                 close=bool(opts.get("-close")), progress=progress)


def track_command(interp, argv):
    return reconstruct(interp, argv, _build,
                       lambda surface: f"{surface.polygon_count} faces kept",
                       extra=EXTRA, auto_status=True, unit="stage")


def install(interp):
    interp.register("track", track_command)
