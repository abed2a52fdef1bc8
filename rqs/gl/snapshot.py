"""snapshot: a lit picture of one or more surfaces, written to a file in one command.

    snapshot surfaceName ?surfaceName ...? fileName ?-error none|pdp|ivp?
             ?-reference name? ?-size WxH? ?-view {azimuth elevation}?
             ?-colormap name|colormap? ?-range {min max}? ?-labels list?
             ?-background colorSpec?

Each surface gets a panel, side by side and framed alike (the union of their
bounding boxes fills the panel, so sizes compare).  The picture is drawn
offscreen with the same emulated GL pipeline as glMesh into a private raster
(the active raster and its state are untouched): orthographic, the view
turned by the azimuth about the vertical axis and tilted by the elevation,
a key and a fill light, two-sided lighting.  A mesh without normals is shaded
with area-weighted vertex normals computed for the picture.

-error pdp|ivp colours every vertex by its error through the colormap and
adds a colour bar with the range and the metric's name: with -reference the
error is measured for the picture as pdpImage/ivpImage would (the surfaces
keep what they had); without it the error pdpImage/ivpImage stored on each
surface is shown.  -range fixes the bar's ends (default: the error's range
over all panels).  Spline surfaces are drawn as meshes of 12 x 12 quads per
patch.  The result is the range {min max} when an error is shown, else empty.
"""

import re

import numpy as np

from rqs.gl import matrices
from rqs.tcl.errors import TclError
from rqs.tcl.options import STR, choice, parse_options

SPEC = {"-error": choice("none", "pdp", "ivp"), "-reference": STR, "-size": STR, "-view": STR,
        "-colormap": STR, "-range": STR, "-labels": STR, "-background": STR}
PANEL = 360                      # default panel size in pixels
DEFAULT_VIEW = (30.0, 20.0)
BACKGROUND = (0.08, 0.08, 0.1, 1.0)
SURFACE_COLOR = (0.85, 0.7, 0.45, 1.0)
METRIC_LABELS = {"pdp": "pdp distance", "ivp": "ivp error"}
TITLE_ROOM = 24                  # pixels above each panel for its label
BAR_MARGIN = 14
SPLINE_STEPS = 12


# --- what is drawn ---------------------------------------------------------------------


def vertex_normals(vertices, triangles):
    """Area-weighted vertex normals: each triangle adds its (twice-area) cross product."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    face = np.cross(b - a, c - a)
    normals = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(normals, triangles[:, k], face)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return np.divide(normals, length, out=np.zeros_like(normals), where=length > 0)


def display_mesh(surface, handle):
    """A MeshSurface to draw: the surface itself when it has normals, else a copy with
    normals (a spline tessellated); the user's object is never changed."""
    from rqs.objects.surface import MeshSurface

    if not hasattr(surface, "faces"):
        if surface.npatches == 0:
            raise TclError(f'snapshot: surface "{handle}" has no patches to draw')
        parts = [surface.patch_mesh(p, SPLINE_STEPS, SPLINE_STEPS)
                 for p in range(surface.npatches)]
        offsets = np.cumsum([0] + [len(m.vertices) for m in parts[:-1]])
        return MeshSurface(np.concatenate([m.vertices for m in parts]),
                           np.concatenate([m.faces + o for m, o in zip(parts, offsets)]),
                           normals=np.concatenate([m.normals for m in parts]),
                           low=surface.low, high=surface.high, volume=surface.volume)
    if len(surface.faces) == 0:
        raise TclError(f'snapshot: surface "{handle}" has no polygons to draw')
    if surface.normals is not None and len(surface.normals) == len(surface.vertices):
        return surface
    return MeshSurface(surface.vertices, surface.faces,
                       normals=vertex_normals(surface.vertices, surface.triangles()),
                       vertex_data=surface.vertex_data, low=surface.low, high=surface.high,
                       volume=surface.volume)


def measured_error(metric, reference, mesh, handle):
    """Per-vertex error of `mesh` against `reference`, as pdpImage / ivpImage measure it."""
    from rqs.objects.surface import MeshSurface

    probe = MeshSurface(mesh.vertices, mesh.faces, low=mesh.low, high=mesh.high,
                        volume=mesh.volume)
    from rqs.metrics import ivp_image, pdp_image
    from rqs.modules.plugin import library_errors

    with library_errors(surface=handle):
        (pdp_image if metric == "pdp" else ivp_image)(reference, probe)
    return probe.vertex_data["error"]


def stored_error(mesh, handle, metric):
    error = mesh.vertex_data.get("error")
    if error is None:
        raise TclError(f'snapshot: surface "{handle}" has no per-vertex error: give '
                       f"-reference, or run {metric}Image on it first")
    error = np.asarray(error, dtype=np.float64)
    if len(error) != len(mesh.vertices):
        raise TclError(f'snapshot: surface "{handle}": its error data has {len(error)} '
                       f"values for {len(mesh.vertices)} vertices")
    return error


# --- options ---------------------------------------------------------------------------


def parse_size(word):
    m = re.fullmatch(r"\s*(\d+)\s*[x ]\s*(\d+)\s*", word)
    if not m:
        raise TclError(f'bad size "{word}": must be WIDTHxHEIGHT, e.g. 640x480')
    return int(m.group(1)), int(m.group(2))


def parse_pair(word, what):
    from rqs.gl import args as A

    return A.numbers([word], 2, what)


def view_rotation(azimuth, elevation):
    """Model to eye rotation: turn by the azimuth about y, then tilt by the elevation."""
    return matrices.rotate(elevation, 1, 0, 0) @ matrices.rotate(-azimuth, 0, 1, 0)


def framing(meshes, rotation, aspect):
    """(modelview, projection) that fit every mesh's vertices, turned, into the panel."""
    pts = np.concatenate([m.vertices for m in meshes]) @ rotation[:3, :3].T
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo) / 2
    radius = max(half.max(), 1e-12)
    hx, hy = max(half[0], 1e-12), max(half[1], 1e-12)
    hx, hy = max(hx, hy * aspect), max(hy, hx / aspect)
    hx, hy = 1.08 * hx, 1.08 * hy
    depth = max(half[2], 1e-3 * radius) * 1.1
    modelview = matrices.translate(*(-centre)) @ rotation
    return modelview, matrices.ortho(-hx, hx, -hy, hy, -depth, depth)


# --- drawing ---------------------------------------------------------------------------


def _light(state, error_coloured):
    st = state
    st.enabled |= {"depth_test", "lighting", "light0", "light1", "normalize"}
    key, fill = st.lights[0], st.lights[1]
    key.position = np.array([-0.4, 0.55, 1.0, 0.0])      # eye coordinates: upper left front
    key.diffuse = np.array([0.75, 0.75, 0.75, 1.0])
    key.specular = np.array([0.35, 0.35, 0.35, 1.0])
    fill.position = np.array([0.7, -0.4, 0.5, 0.0])
    fill.diffuse = np.array([0.22, 0.24, 0.3, 1.0])
    st.model_ambient = np.array([0.3, 0.3, 0.3, 1.0])
    st.two_side = True                                   # open surfaces show their inside
    for material in st.materials.values():
        material.ambient = np.array(SURFACE_COLOR)
        material.diffuse = np.array(SURFACE_COLOR)
        material.specular = np.array([0.25, 0.25, 0.25, 1.0])
        material.shininess = 30.0
    if error_coloured:                                   # vertex colours are the material
        st.enabled.add("color_material")
        st.color_material_face = "front_and_back"
        st.color_material_mode = "ambient_and_diffuse"


def render(interp, meshes, path, size, view, labels, background, errors=None, table=None,
           value_range=None, metric_label=""):
    """Draw the panels (and the colour bar when `errors` is given) and write `path`."""
    from rqs.gl.colorbar import FONT_SIZE, draw_colorbar, draw_text, label_room
    from rqs.gl.colormaps import scale_to_index
    from rqs.gl.draw_rqs import draw_mesh, fingerprint
    from rqs.gl.image import _is_png, _save
    from rqs.gl.raster import Raster, check_raster_size
    from rqs.gl.session import session

    png = _is_png(path)
    width, height = size
    check_raster_size(width, height)
    bar = 0 if errors is None else label_room(*value_range) + 2 * BAR_MARGIN
    panel_w = (width - bar) // len(meshes)
    title = TITLE_ROOM if any(labels) else 0
    if panel_w < 16 or height - title < 16:
        raise TclError(f"snapshot: {width}x{height} is too small for {len(meshes)} "
                       "panel(s)" + (" and a colour bar" if bar else ""))
    raster = Raster(session(interp), ".snapshot", {"-width": width, "-height": height})
    try:
        layer = raster.layer
        layer.fbo.clear(*background, depth=1.0)
        modelview, projection = framing(meshes, view_rotation(*view), panel_w / (height - title))
        for i, mesh in enumerate(meshes):
            st = layer.state
            st.viewport = (i * panel_w, 0, panel_w, height - title)
            st.stacks["modelview"].load(modelview)
            st.stacks["projection"].load(projection)
            _light(st, errors is not None)
            colors = None
            if errors is not None:
                idx = scale_to_index(errors[i], value_range[0], value_range[1], len(table))
                rgba = np.hstack([table[idx] / 255.0, np.ones((len(idx), 1))])
                colors = (("snapshot", value_range, table.tobytes(), fingerprint(mesh)), rgba)
            draw_mesh(layer, mesh, colors)
            if labels[i]:
                draw_text(layer, labels[i], i * panel_w + panel_w / 2, height - title + 5,
                          align="center")
        if errors is not None:
            bar_h = int(0.62 * (height - title))
            draw_colorbar(layer, table, value_range[0], value_range[1], metric_label,
                          width - bar + BAR_MARGIN, (height - title - bar_h) / 2 - FONT_SIZE / 2,
                          height=bar_h)
        _save(path, layer.read()[::-1][..., :3], png)
    finally:
        raster.destroy()


# --- the command -----------------------------------------------------------------------


def snapshot(interp, argv):
    from rqs.modules.registry import get_reference, get_surface

    first_option = next((i for i, w in enumerate(argv) if i > 0 and w.startswith("-")),
                        len(argv))
    names = argv[1:first_option]
    if len(names) < 2:
        from rqs.modules.help import usage

        raise TclError(usage("snapshot"))
    *handles, path = names
    opts = parse_options(argv, SPEC, first_option)
    surfaces = [get_surface(interp, h) for h in handles]
    metric = opts.get("-error", "none")
    reference = get_reference(interp, opts["-reference"]) if "-reference" in opts else None
    if reference is not None and metric == "none":
        raise TclError("snapshot: -reference needs -error pdp or -error ivp")
    view = parse_pair(opts["-view"], "a view {azimuth elevation}") if "-view" in opts \
        else DEFAULT_VIEW
    labels = list(handles)
    if "-labels" in opts:
        from rqs.tcl.values import split_list

        labels = split_list(opts["-labels"])
        if len(labels) != len(handles):
            raise TclError(f"snapshot: -labels gives {len(labels)} labels for "
                           f"{len(handles)} surfaces")
    background = BACKGROUND
    if "-background" in opts:
        from rqs.gl import args as A

        background = tuple(A.rgba(opts["-background"]))
    from rqs.gl.colormaps import colormap_option

    table = colormap_option(opts.get("-colormap"))
    meshes = [display_mesh(s, h) for s, h in zip(surfaces, handles)]
    errors = value_range = None
    if metric != "none":
        if reference is not None:
            errors = [measured_error(metric, reference, m, h) for m, h in zip(meshes, handles)]
        else:
            errors = [stored_error(m, h, metric) for m, h in zip(meshes, handles)]
        if "-range" in opts:
            value_range = tuple(parse_pair(opts["-range"], "a range {min max}"))
        else:
            finite = np.concatenate([e[np.isfinite(e)] for e in errors])
            value_range = (float(finite.min()), float(finite.max())) if finite.size else (0, 1)
    bar = 0 if errors is None else 130
    size = parse_size(opts["-size"]) if "-size" in opts \
        else (PANEL * len(meshes) + bar, PANEL)
    render(interp, meshes, path, size, view, labels, background, errors, table, value_range,
           METRIC_LABELS.get(metric, ""))
    if value_range is None:
        return None
    return f"{value_range[0]:e} {value_range[1]:e}"   # as pdpImage prints its range


COMMANDS = {"snapshot": snapshot}
