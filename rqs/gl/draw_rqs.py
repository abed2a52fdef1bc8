"""The RQS drawing commands (C.5.4): glMesh, glMeshErrorImage, glContour, glVolumeSlice.

Surfaces are drawn from GPU buffers kept per surface object (a weak-keyed
cache): the first glMesh of a surface uploads its vertices, normals and
triangle indices, later ones only draw.  An entry is rebuilt when the
surface's arrays are replaced or change (array identity, shape, address and
a sampled checksum), and released when the surface is deleted.
"""

import weakref

import numpy as np

from rqs.gl import colormaps
from rqs.gl.pipeline import Buffers
from rqs.gl.session import context, pipeline, session
from rqs.modules.registry import get_surface, get_volume
from rqs.tcl.errors import TclError
from rqs.tcl.options import DOUBLE, FLAG, INT, choice, parse_options

_cache = weakref.WeakKeyDictionary()
_SAMPLES = 4096


def _checksum(a):
    if a is None:
        return None
    flat = a.reshape(-1)
    if len(flat) == 0:
        return (id(a), 0)
    step = max(1, len(flat) // _SAMPLES)
    return (id(a), a.shape, a.__array_interface__["data"][0], float(flat[::step].sum()),
            float(flat[-1]))


def fingerprint(surface):
    return (_checksum(surface.vertices), _checksum(surface.faces), _checksum(surface.normals),
            tuple(len(loop) for loop in surface.loops), getattr(surface, "version", None))


def gl_triangles(faces):
    """Triangles of (M, 3|4) faces; a quad (a, b, c, d) as GL draws it: (a, b, d), (b, c, d)."""
    if faces.shape[1] == 3:
        return faces
    a, b, c, d = faces.T
    return np.stack([np.stack([a, b, d], 1), np.stack([b, c, d], 1)], 1).reshape(-1, 3)


class MeshEntry:
    """GPU buffers of one surface."""

    def __init__(self, surface):
        ctx = context()
        self.key = fingerprint(surface)
        self.surface_ref = weakref.ref(surface)
        v = surface.vertices
        self.normals = None
        if surface.normals is not None and len(surface.normals) == len(v):
            self.normals = surface.normals
        elif len(surface.faces):
            self.normals = surface.vertex_normals()  # lit by its area-weighted face normals
        self.fill = None
        self.lines = None
        self.expanded = None
        self.error = None
        faces = surface.faces
        if len(faces) and len(v):
            tris = gl_triangles(faces)
            self.fill = Buffers(ctx, "triangles", v, normal=self.normals, index=tris.reshape(-1))
        if surface.loops and len(v):
            segs = [np.stack([loop, np.roll(loop, -1)], 1).reshape(-1) for loop in surface.loops
                    if len(loop) >= 2]
            if segs:
                self.lines = Buffers(ctx, "lines", v, normal=self.normals,
                                     index=np.concatenate(segs))

    def expanded_fill(self, surface):
        """Unindexed triangles with edge flags, for polygon modes point and line on quads."""
        if self.expanded is None:
            faces = surface.faces
            tris = gl_triangles(faces).reshape(-1)
            if faces.shape[1] == 4:
                edge = np.tile([1, 0, 1, 1, 1, 0], len(faces)).astype(np.float32)
            else:
                edge = np.ones(len(tris), np.float32)
            normal = None if self.normals is None else self.normals[tris]
            self.expanded = Buffers(context(), "triangles", surface.vertices[tris],
                                    normal=normal, edge=edge)
        return self.expanded

    def release(self):
        for b in (self.fill, self.lines, self.expanded):
            if b is not None:
                b.release()
        if self.error is not None:
            self.error[1].release()
        self.fill = self.lines = self.expanded = self.error = None


def mesh_entry(surface):
    entry = _cache.get(surface)
    if entry is not None and entry.key == fingerprint(surface):
        return entry
    new = MeshEntry(surface)  # built fully before replacing: an interrupt leaves the old one
    if entry is not None:
        entry.release()
    _cache[surface] = new
    weakref.finalize(surface, new.release)
    return new


def _needs_edges(layer, surface):
    st = layer.state
    return surface.faces.shape[1] == 4 and any(m != "fill" for m in st.polygon_mode.values())


def draw_mesh(layer, surface, error_colors=None):
    """Draw a mesh surface; error_colors (key, (N, 4) array) colours its vertices."""
    entry = mesh_entry(surface)
    pipe = pipeline()
    if entry.fill is not None:
        buffers = entry.fill
        if error_colors is not None:
            buffers = _error_buffers(entry, surface, error_colors)
        elif _needs_edges(layer, surface):
            buffers = entry.expanded_fill(surface)
        pipe.draw(layer, buffers)
    if entry.lines is not None:
        pipe.draw(layer, entry.lines)


def _error_buffers(entry, surface, error_colors):
    key, colors = error_colors
    if entry.error is None or entry.error[0] != key:
        tris = gl_triangles(surface.faces).reshape(-1)
        buffers = Buffers(context(), "triangles", surface.vertices, color=colors,
                          normal=entry.normals, index=tris)
        if entry.error is not None:
            entry.error[1].release()
        entry.error = (key, buffers)
    return entry.error[1]


# --- commands ---------------------------------------------------------------------------


def _mesh(interp, name):
    surface = get_surface(interp, name)
    if not hasattr(surface, "faces"):
        raise TclError(f'"{name}" is a {surface.name} surface; glMesh draws meshes '
                       f'(make one with "splmesh {name}")')
    return surface


def gl_mesh(interp, argv):
    if len(argv) != 2:
        raise TclError('wrong # args: should be "glMesh meshName"')
    surface = _mesh(interp, argv[1])
    S = session(interp)
    S.submit("glMesh", lambda layer: draw_mesh(layer, surface))


def gl_mesh_error_image(interp, argv):
    if len(argv) not in (4, 6):
        raise TclError('wrong # args: should be "glMeshErrorImage meshName minVal maxVal '
                       '?-colormap colormap?"')
    from rqs.gl import args as A

    surface = _mesh(interp, argv[1])
    vmin, vmax = A.double(argv[2]), A.double(argv[3])
    cmap = None
    if len(argv) == 6:
        if argv[4] != "-colormap":
            raise TclError(f'bad option "{argv[4]}": must be -colormap')
        cmap = colormaps.colormap_option(argv[5])   # a name (viridis, ...) or a colormap list
    error = surface.vertex_data.get("error")
    if error is None:
        raise TclError(f'surface "{argv[1]}" has no per-vertex error: run pdpImage or '
                       "ivpImage on it first")
    error = np.asarray(error, dtype=np.float64)
    if len(error) != len(surface.vertices):
        raise TclError(f'surface "{argv[1]}": its error data has {len(error)} values for '
                       f"{len(surface.vertices)} vertices")

    def op(layer):
        if layer.index_mode:
            if cmap is not None:
                raise TclError("glMeshErrorImage: -colormap is for RGBA buffers; a colour-index "
                               "buffer uses its own colormap (glAddColors)")
            idx = colormaps.scale_to_index(error, vmin, vmax, layer.index_size)
            colors = np.zeros((len(idx), 4))
            colors[:, 0] = idx
            colors[:, 3] = 1.0
            key = ("index", vmin, vmax, layer.index_size, fingerprint(surface))
        else:
            table = cmap if cmap is not None else colormaps.named("rqs")
            idx = colormaps.scale_to_index(error, vmin, vmax, len(table))
            colors = np.hstack([table[idx] / 255.0, np.ones((len(idx), 1))])
            key = ("rgba", vmin, vmax, table.tobytes(), fingerprint(surface))
        draw_mesh(layer, surface, (key, colors))
    session(interp).submit("glMeshErrorImage", op)


CONTOUR_HELP = """glContour volumeName ?options?
  -help            print this list
  -low value       low end of the threshold band (default 0.0)
  -high value      high end of the threshold band (default 255.0)
  -slice value     the z slice to contour (default 0, the first)
  -npts value      resample each contour to value points uniform in arc length
                   (default 0: keep the points as found)
  -display mode    polygon, spline (the fitted uniform cubic B-spline) or control
                   (its control polygon); default polygon"""


def gl_contour(interp, argv):
    if len(argv) < 2:
        raise TclError('wrong # args: should be "glContour volumeName ?options?"')
    if argv[1] == "-help":
        return CONTOUR_HELP
    volume = get_volume(interp, argv[1])
    opts = parse_options(argv, {"-help": FLAG, "-low": DOUBLE, "-high": DOUBLE, "-slice": INT,
                                "-npts": INT, "-display": choice("polygon", "spline", "control")}, 2)
    if opts.get("-help"):
        return CONTOUR_HELP
    if volume.data is None:
        raise TclError(f'volume "{argv[1]}" has no data')
    depth = volume.data.shape[0]
    z = opts.get("-slice", 0)
    if not 0 <= z < depth:
        raise TclError(f"glContour: -slice {z} is outside the volume's slices 0..{depth - 1}")
    npts = opts.get("-npts", 0)
    low, high = opts.get("-low", 0.0), opts.get("-high", 255.0)
    display = opts.get("-display", "polygon")
    from rqs.algorithms.contours import slice_contours
    from rqs.modules.plugin import check_band

    check_band("glContour", low, high, npts)  # the rules of rawcon, tricon and splcon
    curves = slice_contours(volume, z, low, high, npts=npts)
    loops = [_display_curve(c, display) for c in curves if len(c) >= 3]
    S = session(interp)
    S.submit("glContour", lambda layer: _draw_loops(layer, loops))


def _display_curve(points, display):
    if display == "polygon":
        return points
    from rqs.algorithms.bspline_fit import evaluate_closed_bspline, fit_closed_bspline

    control = fit_closed_bspline(points)
    if display == "control":
        return control
    return np.asarray(evaluate_closed_bspline(control, samples_per_segment=8))


def _draw_loops(layer, loops):
    if not loops:
        return
    segs = []
    for pts in loops:
        k = len(pts)
        order = np.stack([np.arange(k), (np.arange(k) + 1) % k], 1).reshape(-1)
        segs.append(pts[order])
    pos = np.concatenate(segs)
    st = layer.state
    n = len(pos)
    color = np.array([st.index, 0, 0, 1.0]) if st.index_mode else st.color
    pipeline().draw_arrays(layer, "lines", np.hstack([pos, np.ones((n, 1))]),
                           np.repeat(color[None], n, 0), np.repeat(st.normal[None], n, 0))


def gl_volume_slice(interp, argv):
    if len(argv) < 3:
        raise TclError('wrong # args: should be "glVolumeSlice volumeName slice ?-low value? '
                       '?-high value?"')
    from rqs.gl import args as A

    volume = get_volume(interp, argv[1])
    z = A.integer(argv[2])
    opts = parse_options(argv, {"-low": DOUBLE, "-high": DOUBLE}, 3)
    if volume.data is None:
        raise TclError(f'volume "{argv[1]}" has no data')
    data = volume.data
    if not 0 <= z < data.shape[0]:
        raise TclError(f"glVolumeSlice: slice {z} is outside the volume's slices "
                       f"0..{data.shape[0] - 1}")
    grey = slice_grey(data, z, opts.get("-low"), opts.get("-high"), volume.dtype == "byte")
    S = session(interp)

    def op(layer):
        from rqs.gl.image import draw_image

        if layer.index_mode:
            pixels = np.round(grey * (layer.index_size - 1) / 255.0)
        else:
            pixels = np.repeat((grey / 255.0)[..., None], 3, axis=2)
        draw_image(layer, pixels)   # slice row y = 0 is the bottom row
    S.submit("glVolumeSlice", op)


def slice_grey(data, z, low, high, is_byte):
    """A slice as grey levels 0..255 ([y, x], row 0 at the bottom).

    Without a band (low > high, C.5.4's default) byte values show as they
    are and float values scaled from the volume's range; with one, the
    inside of low <= v <= high is white and the rest black.
    """
    values = np.asarray(data[z], dtype=np.float64)
    if low is not None and high is not None and low <= high:
        return np.where((values >= low) & (values <= high), 255.0, 0.0)
    if low is not None and high is None or high is not None and low is None:
        lo = low if low is not None else -np.inf
        hi = high if high is not None else np.inf
        return np.where((values >= lo) & (values <= hi), 255.0, 0.0)
    if is_byte:
        return values
    finite = np.asarray(data, dtype=np.float64)
    finite = finite[np.isfinite(finite)]
    vmin, vmax = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
    if vmax == vmin:
        return np.zeros_like(values)
    return np.nan_to_num((values - vmin) / (vmax - vmin) * 255.0, nan=0.0)


COMMANDS = {"glMesh": gl_mesh, "glMeshErrorImage": gl_mesh_error_image,
            "glContour": gl_contour, "glVolumeSlice": gl_volume_slice}
