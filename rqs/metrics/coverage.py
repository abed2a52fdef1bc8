"""What every metric checks before it measures: a surface with area, a reference covering it.

Messages call the two inputs "the reference" and "the surface"; the shell's
commands put the objects' handles in their place.
"""

import numpy as np

from rqs.errors import CoverageError, InputError
from rqs.metrics.sampling import is_parametric, patch_grid

EXTENT_GRID = 9  # points per patch and direction for a parametric surface's extent


def _kind_text(value):
    return "None" if value is None else f"a {type(value).__name__}"


def check_reference(reference):
    """InputError unless `reference` is a Function or a Volume (not a surface, not None)."""
    if getattr(reference, "kind", None) not in ("function", "volume"):
        raise InputError(f"the reference must be a function or a volume, not {_kind_text(reference)}")


def check_not_empty(surface):
    """InputError for what is not a surface, a surface with no patches, no polygons, or only
    contour loops."""
    # a surface is a mesh (vertices, faces) or anything with the parametric protocol
    if not (is_parametric(surface) or (hasattr(surface, "faces") and hasattr(surface, "vertices"))):
        raise InputError(f"the surface must be a mesh or spline surface, not {_kind_text(surface)}")
    if is_parametric(surface):
        if int(surface.npatches) == 0:
            raise InputError("the surface is empty: it has no patches")
        return
    if len(surface.faces) == 0:
        if getattr(surface, "loops", None):
            raise InputError("the surface has only contour loops and no polygons: "
                             "the metrics need a surface with area")
        raise InputError("the surface is empty: it has no polygons")


def check_mesh(surface, what):
    """InputError unless the surface is a polygonal mesh (`what` needs one)."""
    if is_parametric(surface):
        raise InputError(f"the surface is parametric: {what} needs a polygonal mesh")


def coverage_slack(reference, surface):
    """How far a surface may reach beyond the reference's world.

    An analytic function is defined everywhere; its world is where the data
    were sampled, and a reconstruction may overshoot the grid by less than a
    voxel (a spline lofted along the box's faces does), so one voxel of the
    surface's volume is allowed.  A volume reference has values only inside
    its grid, but track's voxel faces reach half a voxel past the outermost
    nodes, so half a voxel is allowed there and such points are measured at
    the nearest point of the box (clamp_to_world; issue 12).
    """
    volume = getattr(surface, "volume", None)
    spacing = getattr(volume, "spacing", None) if volume is not None else None
    voxel = float(np.max(spacing)) if spacing is not None else 0.0
    return 0.5 * voxel if reference.kind == "volume" else voxel


def clamp_to_world(reference, points):
    """Points moved to the nearest point of a volume reference's world (a function: unchanged)."""
    if reference.kind != "volume":
        return points
    world = np.asarray(reference.world, dtype=np.float64)
    return np.clip(points, world[0], world[1])


def check_covers(reference, surface, lo, hi):
    """CoverageError unless the reference's world holds the box [lo, hi] (issue 6)."""
    slack = coverage_slack(reference, surface)
    world = np.asarray(reference.world, dtype=np.float64)
    tol = slack + 1e-9 * max(1.0, float(np.max(world[1] - world[0])))
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    if np.any(lo < world[0] - tol) or np.any(hi > world[1] + tol):
        allowed = "half a voxel" if reference.kind == "volume" else "a voxel"
        beyond = f" (by more than {slack:g}, {allowed})" if slack else ""
        raise CoverageError(
            f"the reference does not cover the surface: its world is "
            f"{_box_text(world[0], world[1])} but the surface reaches {_box_text(lo, hi)}"
            f"{beyond}"
        )


def _box_text(lo, hi):
    return "{%s} {%s}" % (" ".join("%g" % v for v in lo), " ".join("%g" % v for v in hi))


def surface_extent(surface):
    """Bounding box of a mesh's used vertices, or of a parametric surface (9×9 points a patch)."""
    if is_parametric(surface):
        t = np.linspace(0.0, 1.0, EXTENT_GRID)
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        npatches = int(surface.npatches)
        for first in range(0, npatches, 4096):
            points, _, _ = patch_grid(surface, first, min(first + 4096, npatches), t, t)
            points = points.reshape(-1, 3)
            lo, hi = np.minimum(lo, points.min(axis=0)), np.maximum(hi, points.max(axis=0))
        return lo, hi
    used = np.zeros(len(surface.vertices), dtype=bool)
    used[surface.faces.ravel()] = True
    verts = surface.vertices if used.all() else surface.vertices[used]
    return verts.min(axis=0), verts.max(axis=0)


def check_surface(reference, surface):
    """The checks every metric makes before it measures anything; returns the surface's extent."""
    check_reference(reference)
    check_not_empty(surface)
    lo, hi = surface_extent(surface)
    check_covers(reference, surface, lo, hi)
    return lo, hi


def check_points_covered(reference, surface, points, extent):
    """Coverage of sampled points (parametric surfaces may bulge between grid points)."""
    lo = np.minimum(extent[0], points.min(axis=0))
    hi = np.maximum(extent[1], points.max(axis=0))
    check_covers(reference, surface, lo, hi)
