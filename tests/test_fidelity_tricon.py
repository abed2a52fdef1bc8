"""tricon on slices that hold several contours (issue 12, Sec. 3.3).

Three analytic shapes, sampled as float volumes F (band F <= 0) on a 49³ grid
over [-1.5, 1.5]³ (h = 1/16), each against its ideal area and against march
on the same grid:

- two separate spheres, r = 0.5 at x = ±0.7: two circles on every slice;
- a torus lying across the slices (axis y, R = 0.8, r = 0.3): two contours on
  the slices |z| < R − r, one above, so the contours split and merge;
- two spheres r = 0.6 at x = ±0.4 that merge between slices: two circles
  near the poles, one peanut in the middle.

Bounds (derivation).  Let h be the spacing, A the ideal area.
1. Ends.  tricon does not cap the first and last contour of a piece (Fig.
   6.4), so the surface beyond them is missing.  The last slice lies less than
   h from an elliptic end point of the surface, where the missing cap has area
   2π·√(ρ₁ρ₂)·h to first order (ρ₁, ρ₂ the principal radii): 2πrh for a
   sphere, 2π√(r(R + r))·h at the torus's top and bottom.  C = Σ over the ends.
2. Vertices.  A contour point is the linear interpolation of F along a grid
   edge; F is quadratic along it with F'' = 2 for the spheres, so the point is
   inside the true surface by at most h²/(8ρ) (ρ the smallest radius of
   curvature: r, or the torus's tube r).  The area of a parallel surface
   shrinks by a relative 2·h²/(8ρ²) = h²/(4ρ²) at most.
3. Chords.  A flat triangle with circumradius at most h under a surface of
   radius ρ has a relative area deficit of at most h²/(4ρ²) (the spherical cap
   over a disc of radius h is πh²(1 + h²/(4ρ²))).
So A − C − 2δA ≤ area, δ = h²/(4ρ²).  Above: a correct tiling between
neighbouring slices never exceeds the surface it spans by more than the same
second-order terms, area ≤ A(1 + 2δ); for the two separate (convex) spheres,
whose tiled surface is inscribed, area ≤ A.  march meets the surface to
second order (its own error here is below 0.7%), so the same bounds hold
against march with its error added: area − march ≤ 2δA + |march − A|, and
march − area ≤ C + 2δA + |march − A|.

Before the fix, a contour that splits was tiled whole against one of its
branches (the other left open) and the tiles followed normalised arc length
only: the torus came out 6.8% over its area and the merging spheres 8.9%,
both above the bound.
"""

import math

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.shell import make_interp

N = 49
H = 3.0 / (N - 1)


def grid():
    x = np.linspace(-1.5, 1.5, N)
    return np.meshgrid(x, x, x, indexing="ij")  # z, y, x


def sphere(cx, r):
    z, y, x = grid()
    return (x - cx) ** 2 + y ** 2 + z ** 2 - r * r


def torus_across():
    z, y, x = grid()
    return (np.sqrt(x ** 2 + z ** 2) - 0.8) ** 2 + y ** 2 - 0.3 ** 2


# name: (F, ideal area, C (missing ends), smallest radius ρ, convex pieces)
SHAPES = {
    "two separate spheres": (lambda: np.minimum(sphere(-0.7, 0.5), sphere(0.7, 0.5)),
                             2 * 4 * math.pi * 0.5 ** 2, 4 * 2 * math.pi * 0.5 * H, 0.5, True),
    "torus across the slices": (torus_across, 4 * math.pi ** 2 * 0.8 * 0.3,
                                2 * 2 * math.pi * math.sqrt(0.3 * 1.1) * H, 0.3, False),
    # The union loses a cap of height r − d/2 = 0.2 from each sphere.
    "two spheres that merge": (lambda: np.minimum(sphere(-0.4, 0.6), sphere(0.4, 0.6)),
                               2 * (4 * math.pi * 0.36 - 2 * math.pi * 0.6 * 0.2),
                               4 * 2 * math.pi * 0.6 * H, 0.6, False),
}


def load(tmp_path, values, *modules):
    """An interpreter holding vol0, the raw float volume of values, and the modules."""
    path = tmp_path / "shape.raw"
    path.write_bytes(values.astype("<f4").tobytes())
    interp = make_interp("rqs", [])
    for module in modules:
        interp.eval(f"load_module {module}")
    interp.eval(f"volume float {N} {N} {N} -raw {path} -world {{-1.5 -1.5 -1.5}} {{1.5 1.5 1.5}}")
    return interp


def surface(interp, command):
    return registry(interp).get(interp.eval(command))


@pytest.mark.parametrize("shape", SHAPES)
def test_tricon_area_within_the_derived_bounds(shape, tmp_path):
    make, ideal, ends, rho, convex = SHAPES[shape]
    interp = load(tmp_path, make(), "tricon", "march")
    tricon = surface(interp, "tricon vol0 -low -100 -high 0").area()
    march = surface(interp, "march vol0 -low -100 -high 0").area()
    delta = H * H / (4 * rho * rho)
    assert abs(march - ideal) <= 0.007 * ideal
    upper = ideal if convex else ideal * (1 + 2 * delta)
    assert ideal - ends - 2 * delta * ideal <= tricon <= upper
    march_error = abs(march - ideal)
    assert tricon - march <= 2 * delta * ideal + march_error
    assert march - tricon <= ends + 2 * delta * ideal + march_error


def test_every_contour_is_tiled_when_two_become_one(tmp_path):
    """At the merge each circle below is joined to its part of the peanut above: no contour is left open."""
    interp = load(tmp_path, SHAPES["two spheres that merge"][0](), "tricon", "rawcon")
    tiled = surface(interp, "tricon vol0 -low -100 -high 0")
    contours = surface(interp, "rawcon vol0 -low -100 -high 0")
    # rawcon and tricon share the contours: every contour point is a vertex of a tile.
    found = {tuple(p) for p in np.round(contours.vertices, 9)}
    used = {tuple(p) for p in np.round(tiled.vertices, 9)}
    assert found == used
    # The surface is open only at its ends, the two poles up and the two down.
    z = contours.vertices[:, 2]
    ends = [loop for loop in contours.loops if z[loop[0]] in (z.min(), z.max())]
    assert len(ends) == 4
    assert tiled.boundary_edge_count() == sum(len(loop) for loop in ends)
