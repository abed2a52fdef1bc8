"""rawcon: the contours of every data slice as unconnected line loops (App. C.3).

    rawcon volumeName ?-low value? ?-high value? ?-npts value? ?-status?

Each slice's closed isocurves of the band low <= v <= high (marching
squares, rqs.objects.contours) become line loops of a mesh surface; no
faces join them ("this command does not create a surface").  -npts K > 0
resamples each loop to K points uniform in arc length; 0 (the default)
keeps the points as found.
"""

import numpy as np

from rqs.objects.contours import DEFAULT_HIGH, DEFAULT_LOW, volume_contours


def rawcon(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, npts=0, spacing=None, origin=None,
           status=None):
    """MeshSurface whose `loops` are the slice contours of volume (a Volume or data[z, y, x]).

    Loops are listed slice by slice (increasing z), each counter-clockwise
    around the inside; no faces.  vertex_band records the band end (0 low,
    1 high) each point was interpolated to.  A volume without contours gives an empty mesh.
    """
    from rqs.objects.surface import MeshSurface

    per_slice, per_slice_bands = volume_contours(volume, low, high, npts, spacing, origin,
                                                 status, bands=True)
    curves = [c for slice_curves in per_slice for c in slice_curves]
    if curves:
        vertices = np.concatenate(curves)
        band = np.concatenate([b for slice_bands in per_slice_bands for b in slice_bands])
        starts = np.cumsum([0] + [len(c) for c in curves[:-1]])
        loops = [np.arange(s, s + len(c)) for s, c in zip(starts, curves)]
    else:
        vertices, band, loops = np.zeros((0, 3)), np.zeros(0, dtype=np.int8), []
    owner = None if isinstance(volume, np.ndarray) else volume
    return MeshSurface(vertices, loops=loops, vertex_band=band, low=low, high=high, volume=owner)


def rawcon_command(interp, argv):
    from rqs.objects.contours import parse_band_command
    from rqs.modules.registry import registry

    volume, low, high, npts, status = parse_band_command(interp, argv, default_npts=0)
    surface = rawcon(volume, low, high, npts, status=status)
    if status:
        status(f"{len(surface.loops)} contours, {len(surface.vertices)} points")
    return registry(interp).add(surface, "surf")


def install(interp):
    interp.register("rawcon", rawcon_command)
