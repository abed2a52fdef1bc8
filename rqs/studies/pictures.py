"""Pictures of reconstructions side by side, for the figures Chapter 6 shows as images
(Fig. 6.4's open-ended spheres, Fig. 6.14's one-sheeted hyperboloid, Fig. 6.21's
artefacts).  matplotlib's 3-D axes on the Agg canvas, flat-shaded by a headlight,
outsides blue and insides orange, so no GL context (and no display) is needed.
"""

from rqs.errors import MissingExtraError
from rqs.studies.plot import save_figure

SPLINE_STEPS = 3  # quads per patch side when a spline surface is drawn


def _polygons(surface):
    """(polygons (n, k, 3), their normals) of a mesh or a spline surface."""
    import numpy as np

    if hasattr(surface, "patches"):
        steps = np.linspace(0.0, 1.0, SPLINE_STEPS + 1)
        u0, v0 = np.meshgrid(steps[:-1], steps[:-1], indexing="ij")
        h = 1.0 / SPLINE_STEPS
        corners = [(0, 0), (h, 0), (h, h), (0, h)]
        npatch = len(surface.patches)
        patch = np.repeat(np.arange(npatch), u0.size)
        uu, vv = np.tile(u0.ravel(), npatch), np.tile(v0.ravel(), npatch)
        points = [surface.evaluate(patch, uu + du, vv + dv)[0] for du, dv in corners]
        polygons = np.stack(points, axis=1)
    else:
        vertices = np.asarray(surface.vertices)
        polygons = vertices[np.asarray(surface.faces)]
    if len(polygons) == 0:
        return polygons, np.zeros((0, 3))
    normals = np.cross(polygons[:, 1] - polygons[:, 0], polygons[:, 2] - polygons[:, 0])
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return polygons, np.divide(normals, length, out=np.zeros_like(normals), where=length > 0)


def surface_pictures(panels, output, *, columns=2, elevation=20, azimuth=-60):
    """Draw each (title, surface) of ``panels`` in its own 3-D panel; write ``output`` (PNG).

    Returns the matplotlib Figure.
    """
    try:
        from matplotlib.figure import Figure
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    except ImportError:
        raise MissingExtraError("matplotlib", "plot", "drawing surfaces") from None
    import numpy as np

    rows = -(-len(panels) // columns)
    figure = Figure(figsize=(3.2 * columns, 3.2 * rows))
    for index, (title, surface) in enumerate(panels):
        axes = figure.add_subplot(rows, columns, index + 1, projection="3d")
        axes.view_init(elev=elevation, azim=azimuth)
        polygons, normals = _polygons(surface)
        if len(polygons):
            el, az = np.radians(elevation), np.radians(azimuth)
            light = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
            facing = normals @ light
            shade = 0.25 + 0.75 * np.abs(facing)
            # Outside blue, inside orange: a hole in a surface shows its orange inside.
            colours = np.where(facing[:, None] >= 0, [0.55, 0.7, 0.95], [0.95, 0.6, 0.3])
            colours = colours * shade[:, None]
            axes.add_collection3d(Poly3DCollection(polygons, facecolors=colours,
                                                   edgecolors="none"))
            lo, hi = polygons.reshape(-1, 3).min(axis=0), polygons.reshape(-1, 3).max(axis=0)
            centre, half = (lo + hi) / 2, (hi - lo).max() / 2
            for axis, c in zip("xyz", centre):
                getattr(axes, f"set_{axis}lim")(c - half, c + half)
        axes.set_box_aspect((1, 1, 1))
        axes.set_axis_off()
        axes.set_title(title, fontsize="small")
    figure.tight_layout()
    save_figure(figure, output, dpi=110)
    return figure
