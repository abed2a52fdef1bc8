"""march: marching cubes (Lorensen and Cline; Sec. 3.1, App. C.3).

    march volumeName ?-low value? ?-high value? ?-status?

A grid node is inside when low <= v <= high (design note 7; NaN is
outside).  Each cell is classified by the bitcode of its inside corners
(Sec. 3.1.1, table in rqs.modules.mc_tables) and triangulated; each crossed
edge Va-Vb gets one vertex by Eq. 3.1,

    P = (1 - t) Va + t Vb,    t = (τ - F(Va)) / (F(Vb) - F(Va)),

with τ the band end the edge crosses (high where the outside end is above
the band, low where it is below), shared by every triangle that uses that
edge.  Triangles face outward, from inside the band to outside; each vertex
records which band end it was interpolated to (vertex_band), and its normal
is the grey-level gradient (central differences at the nodes, interpolated
with the same t) pointing outward.

Thresholds are in the volume's own units: byte levels 0..255 for a byte
volume (also one quantized from a function, as `march vol0 -low 0 -high 212`
in Sec. 5.2.3), values for a float volume.  The surface keeps the band as
given.  A band that no node satisfies, or that every node satisfies, gives
an empty surface.  The kernel (rqs.modules._mc_kernel) works on whole slabs
with numpy.
"""

import numpy as np

DEFAULT_LOW = 0.0
DEFAULT_HIGH = 255.0
# Interactive sessions show progress without -status from this many voxels (256³).
LARGE_VOLUME = 1 << 24


def march_array(data, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), low=DEFAULT_LOW,
                high=DEFAULT_HIGH, normals=True, status=None, volume=None):
    """Marching cubes on a plain array data[z, y, x]; returns a MeshSurface.

    spacing is (dx, dy, dz) and origin the world position of node [0, 0, 0].
    status, if given, is called with one progress line at a time.
    """
    from rqs.modules._mc_kernel import marching_cubes
    from rqs.objects.surface import MeshSurface

    progress = None
    if status is not None:
        progress = _reporter(status, "classifying and triangulating")
    vertices, faces, nrm, band = marching_cubes(
        np.asarray(data), low, high, spacing, origin, normals=normals, progress=progress)
    if status is not None:
        status(f"{len(vertices)} vertices, {len(faces)} triangles")
    return MeshSurface(vertices, faces, normals=nrm, vertex_band=band,
                       low=low, high=high, volume=volume)


def march_volume(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, status=False, normals=True):
    """Marching cubes on a Volume (its grid and world); returns a MeshSurface.

    status=True writes progress to sys.stderr; a callable receives the lines instead.
    """
    import sys

    if status is True:
        def status(line):
            sys.stderr.write(f"march: {line}\n")
            sys.stderr.flush()
    data = volume.require_data() if hasattr(volume, "require_data") else volume.data
    return march_array(data, volume.spacing, volume.origin, low, high,
                       normals=normals, status=status or None, volume=volume)


def _reporter(status, what):
    """A progress callback that reports about every tenth of the volume."""
    state = {"next": 0.0}

    def progress(done, total, ntriangles):
        fraction = done / total
        if fraction >= state["next"] or done == total:
            status(f"{what}: layer {done}/{total} ({100 * fraction:.0f}%), "
                   f"{ntriangles} triangles so far")
            state["next"] = fraction + 0.1

    return progress


def parse_band(interp, argv, extra=None):
    """`cmd volumeName ?-low v? ?-high v? ...` -> (volume, low, high, options, status).

    Shared by march and track.  Every check happens before any work, so a
    bad call creates nothing and changes nothing.
    """
    import sys

    from rqs.objects.contours import check_band
    from rqs.modules.registry import get_volume
    from rqs.tcl.errors import TclError
    from rqs.tcl.options import DOUBLE, FLAG, parse_options

    name = argv[0]
    spec = {"-low": DOUBLE, "-high": DOUBLE, "-status": FLAG}
    spec.update(extra or {})
    if len(argv) < 2:
        usage = " ".join(f"?{opt}{'' if kind is FLAG else ' value'}?" for opt, kind in spec.items())
        raise TclError(f'wrong # args: should be "{name} volumeName {usage}"')
    volume = get_volume(interp, argv[1])
    opts = parse_options(argv, spec, start=2)
    low = opts.get("-low", DEFAULT_LOW)
    high = opts.get("-high", DEFAULT_HIGH)
    # NaN and inverted bands (a typing slip, not a band the data miss) are
    # refused in the same words by every reconstruction command.
    check_band(name, low, high)
    if getattr(volume, "data", None) is None:
        raise TclError(f'{name}: volume "{argv[1]}" has no data (it was destroyed; '
                       f'use "{argv[1]} create" to reallocate it)')
    status = None
    if opts.get("-status") or (_interactive(interp) and np.prod(volume.shape) >= LARGE_VOLUME):
        stream = getattr(interp, "stderr", None) or sys.stderr

        def status(line):
            stream.write(f"{name}: {line}\n")
            stream.flush()

    return volume, low, high, opts, status


def _interactive(interp):
    return interp.var_exists("::tcl_interactive") and interp.get_var("::tcl_interactive") == "1"


def march_command(interp, argv):
    from rqs.modules.registry import registry

    volume, low, high, _, status = parse_band(interp, argv)
    if status:
        w, h, d = volume.shape
        status(f"volume {argv[1]} ({w}x{h}x{d} {volume.dtype}), band {low} <= v <= {high}")
    surface = march_volume(volume, low, high, status=status)
    return registry(interp).add(surface, "surf")


def install(interp):
    interp.register("march", march_command)
