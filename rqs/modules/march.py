"""march: marching cubes (Sec. 3.1, App. C.3) — the command over rqs.algorithms.march.

    march volumeName ?-low value? ?-high value? ?-status? ?-close?

Thresholds are in the volume's own units (byte levels 0..255 for a byte
volume, as `march vol0 -low 0 -high 212` in Sec. 5.2.3); the defaults are
0 and 255.  The surface ends at the box; -close closes it with the box's
faces (design note 15).  The result is the handle of a new mesh surface.
"""

from rqs.algorithms.marching_cubes import march
from rqs.modules.plugin import reconstruct
from rqs.tcl.options import FLAG


def _header(handle, volume, low, high):
    w, h, d = volume.shape
    return f"volume {handle} ({w}x{h}x{d} {volume.dtype}), band {low} <= v <= {high}"


def march_command(interp, argv):
    return reconstruct(
        interp, argv,
        lambda volume, low, high, opts, progress: march(volume, low, high,
                                                        close=bool(opts.get("-close")),
                                                        progress=progress),
        lambda surface: f"{len(surface.vertices)} vertices, {len(surface.faces)} triangles",
        extra={"-close": FLAG}, auto_status=True, unit="classifying and triangulating: layer",
        header=_header)


def install(interp):
    interp.register("march", march_command)
