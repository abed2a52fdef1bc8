"""The four algorithms at the world box's walls (issue 12, design note 15).

By default no reconstruction puts surface on the box's faces unless the
isosurface itself lies there: a vertex on a face must lie on the isosurface
(to the interpolation error), and no polygon (no spline patch) may lie in a
face's plane.  With `-close` each result is watertight.

Shapes: a sphere the box cuts at x = 1, and a one-sheet hyperboloid leaving
through the z faces, both float volumes so the values are F itself.

Interpolation bound: along a grid edge of length h, F restricted to the edge
is a quadratic with second derivative F''; the linear interpolant's root
p lies where |F(p) − τ| ≤ |F''|·h²/8.  For the sphere F'' = 2 along every
axis, for the hyperboloid F'' is 2 along x and y and −2(r/h_z)² = −0.5 along z,
so |F(p) − τ| ≤ h²/4 for both.

Watertight.  A mesh is watertight when trimesh (a peer library) reads it back
from PLY, merges coincident vertices and finds every edge shared by exactly
two faces with consistent winding and positive volume; vp (which needs a
closed mesh) then answers within its own ideal's accuracy.  A spline surface
has no shared vertices, so for splcon watertight means: tessellate every
patch on a uniform (u, v) grid (splmesh), weld points that coincide to 1e-7 of
the box, and the welded mesh is watertight in the same sense — every patch
boundary curve is met by another patch's boundary, so the surface bounds a
solid.
"""

import numpy as np
import pytest

from rqs.shell import make_interp

trimesh = pytest.importorskip("trimesh")

N = 25
SHAPES = {
    # name: (function command, band, F as numpy, world)
    "clipped sphere": ("fsphere -radius 0.9 -point {0.4 0 0} -world {-1 -1 -1} {1 1 1}",
                       (-100.0, 0.0),
                       lambda p: (p[:, 0] - 0.4) ** 2 + p[:, 1] ** 2 + p[:, 2] ** 2 - 0.81,
                       (-1.0, 1.0)),
    "one-sheet hyperboloid": ("hyperboloid -radius 0.5 -height 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}",
                              (-100.0, 0.25),
                              lambda p: p[:, 0] ** 2 + p[:, 1] ** 2 - (0.5 * p[:, 2]) ** 2,
                              (-1.5, 1.5)),
}
ALGORITHMS = ("march", "track", "tricon", "splcon")


def setup(shape):
    command, band, f, (lo, hi) = SHAPES[shape]
    interp = make_interp("rqs", [])
    for module in ALGORITHMS + ("vp", "gsap"):
        interp.eval(f"load_module {module}")
    function = interp.eval(command)
    interp.eval(f"volume float {N} {N} {N} -function {function}")
    return interp, function, band, f, lo, hi, (hi - lo) / (N - 1)


def mesh_of(interp, surface, tmp_path, spline):
    """The surface as trimesh reads it back (splcon: every patch tessellated, welded)."""
    if spline:
        parts = []
        for patch in range(int(interp.eval(f"{surface} npatches"))):
            piece = interp.eval(f"splmesh {surface} {patch} -ucurves 4 -vcurves 4")
            interp.eval(f"meshwrite {piece} {tmp_path / 'patch.ply'}")
            parts.append(trimesh.load(tmp_path / "patch.ply", process=False))
            interp.eval(f"objDelete {piece}")
        mesh = trimesh.util.concatenate(parts)
    else:
        interp.eval(f"meshwrite {surface} {tmp_path / 'mesh.ply'}")
        mesh = trimesh.load(tmp_path / "mesh.ply", process=False)
    # Positions and faces only: trimesh would not merge vertices whose normals differ.
    return trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)


def on_face(points, lo, hi, tol):
    """(N, 6) bool: point lies in the plane x=lo, x=hi, y=lo, ..."""
    return np.concatenate([np.abs(points - lo) <= tol, np.abs(points - hi) <= tol], axis=1)


def reconstruct(shape, algorithm, tmp_path, options=""):
    """(interp, function handle, high, F, lo, hi, h, surface handle, trimesh) of one run."""
    interp, function, (low, high), f, lo, hi, h = setup(shape)
    surface = interp.eval(f"{algorithm} vol0 -low {low} -high {high} {options}")
    mesh = mesh_of(interp, surface, tmp_path, algorithm == "splcon")
    return interp, function, high, f, lo, hi, h, surface, mesh


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_no_surface_on_the_box_faces_by_default(shape, algorithm, tmp_path):
    _, _, high, f, lo, hi, h, _, mesh = reconstruct(shape, algorithm, tmp_path)
    assert len(mesh.faces) > 0
    if algorithm in ("march", "tricon"):
        # Their vertices on a face must be isosurface points (no wall runs).
        touching = on_face(mesh.vertices, lo, hi, 1e-9).any(axis=1)
        error = np.abs(f(mesh.vertices[touching]) - high)
        assert touching.any() and error.max() <= h * h / 4 + 1e-12
    else:
        # Track's walls would be faces on the voxel box (nodes ± h/2), splcon's
        # patches lofted along the grid's edge: none may lie in a face's plane.
        a, b = (lo - h / 2, hi + h / 2) if algorithm == "track" else (lo, hi)
        flags = on_face(mesh.vertices, a, b, 1e-9 if algorithm == "track" else 1e-3 * h)
        in_plane = flags[mesh.faces].all(axis=1).any(axis=1)
        if algorithm == "splcon":  # a patch is 16 quads of splmesh: all of it in the plane
            in_plane = in_plane.reshape(-1, 32).all(axis=1)
        assert not in_plane.any(), f"{int(in_plane.sum())} faces on the box"


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_close_gives_a_watertight_surface(shape, algorithm, tmp_path):
    interp, function, high, f, lo, hi, h, surface, mesh = reconstruct(shape, algorithm, tmp_path,
                                                                      "-close")
    mesh.merge_vertices(digits_vertex=7)
    mesh.update_faces(mesh.nondegenerate_faces())
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume > 0
    if algorithm == "track":
        # The node-centred voxels of the band's nodes, each h³ (the walls are
        # half a voxel outside the box).
        z, y, x = np.meshgrid(*[np.linspace(lo, hi, N)] * 3, indexing="ij")
        inside = f(np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)) <= high
        assert mesh.volume == pytest.approx(inside.sum() * h ** 3, rel=1e-9)
    elif algorithm != "splcon":
        # vp needs a closed mesh; it encloses the band's region in the box to
        # second order (vertices and chords inside by at most h²/2ρ, ρ >= 0.5
        # here: a few percent of these small shapes), and tricon's flat caps over
        # its last slices miss at most a slice's height of the poles.
        vp = float(interp.eval(f"lindex [vp {function} {surface} -relative -tau band] 1"))
        assert abs(vp) < 0.05


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_close_is_a_flag_and_the_default_stays_open(algorithm):
    interp, _, (low, high), _, _, _, _ = setup("clipped sphere")
    with pytest.raises(Exception, match="-close"):
        interp.eval(f"{algorithm} vol0 -closed")
    if algorithm != "splcon":
        open_surface = interp.eval(f"{algorithm} vol0 -low {low} -high {high}")
        with pytest.raises(Exception, match="not closed"):
            interp.eval(f"vp sph0 {open_surface}")
