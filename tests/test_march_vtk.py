"""march against VTK's vtkMarchingCubes: the same triangle sets for a single threshold.

VTK is the oracle only: a node is inside when its value is >= the threshold
in VTK, which is the band [threshold, +inf) here.
"""

import numpy as np
import pytest

from rqs.algorithms import march_array
from rqs.algorithms.mc_tables import EDGES, TRIANGLES, VERTICES, polygons

vtk = pytest.importorskip("vtk")
from vtk.util import numpy_support  # noqa: E402


def vtk_triangles(data, level, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0)):
    nz, ny, nx = data.shape
    image = vtk.vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    image.GetPointData().SetScalars(
        numpy_support.numpy_to_vtk(np.ascontiguousarray(data).ravel(), deep=1))
    mc = vtk.vtkMarchingCubes()
    mc.SetInputData(image)
    mc.SetValue(0, level)
    mc.ComputeNormalsOff()
    mc.Update()
    out = mc.GetOutput()
    if out.GetNumberOfPolys() == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    points = numpy_support.vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    faces = numpy_support.vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return points, faces


def assert_same_as_vtk(data, level, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0)):
    """Same triangles as VTK, vertex for vertex.

    Each of our vertices is matched to VTK's nearest point (VTK stores
    float32, so positions agree to rounding only); triangles are then
    compared as sets of VTK point ids.  Where a node value equals the
    threshold, VTK merges the coincident vertices and drops the triangles
    that collapse; ours are kept, so degenerate triangles are left out of
    the comparison.
    """
    from scipy.spatial import cKDTree

    surface = march_array(data, spacing, origin, low=level, high=np.inf, normals=False)
    points, faces = vtk_triangles(data, level, spacing, origin)
    if len(faces) == 0:
        assert len(surface.faces) == 0
        return surface
    assert len(surface.vertices) >= len(points)
    distance, match = cKDTree(points).query(surface.vertices)
    assert distance.max() < 1e-5 * max(1.0, np.abs(points).max())
    ours = match[surface.faces]
    kept = (ours[:, 0] != ours[:, 1]) & (ours[:, 1] != ours[:, 2]) & (ours[:, 0] != ours[:, 2])
    ours_set = {frozenset(t) for t in ours[kept]}
    assert len(ours_set) == kept.sum() == len(faces)
    assert ours_set == {frozenset(t) for t in faces}
    return surface


def test_all_256_single_cube_cases():
    for case in range(256):
        cube = np.zeros((2, 2, 2), dtype=np.float32)
        for i, (dx, dy, dz) in enumerate(VERTICES):
            if case >> i & 1:
                cube[dz, dy, dx] = 1.0
        # Uneven values so every edge has its own interpolation parameter.
        cube += np.arange(8, dtype=np.float32).reshape(2, 2, 2) * 0.01
        assert_same_as_vtk(cube, 0.5)


def test_sphere():
    g = np.linspace(-1.5, 1.5, 29)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    h = g[1] - g[0]
    # VTK's inside is value >= level, so sample 1 - r² to put the ball inside.
    surface = assert_same_as_vtk((1.0 - (x * x + y * y + z * z)).astype(np.float32), 0.0,
                                 (h, h, h), (-1.5, -1.5, -1.5))
    assert surface.boundary_edge_count() == 0


def test_vertices_are_shared_like_vtk():
    """Without nodes on the threshold, one vertex per crossed edge, as VTK's merged points."""
    rng = np.random.default_rng(11)
    data = rng.random((9, 10, 11)).astype(np.float32)
    surface = march_array(data, low=0.5, high=np.inf, normals=False)
    points, _ = vtk_triangles(data, 0.5)
    inside = data >= 0.5
    crossed = sum(int((np.diff(inside, axis=a) != 0).sum()) for a in range(3))
    assert len(surface.vertices) == len(points) == crossed


def test_cylinder_cut_by_the_grid():
    g = np.linspace(-1.2, 1.2, 25)
    _, y, x = np.meshgrid(np.linspace(-1, 1, 17), g, g, indexing="ij")
    data = (0.81 - ((x - 0.1) ** 2 + y * y)).astype(np.float32)
    assert_same_as_vtk(data, 0.0, (g[1] - g[0], g[1] - g[0], 0.125), (-1.2, -1.2, -1.0))


def test_random_field_with_every_ambiguous_case():
    rng = np.random.default_rng(5)
    data = rng.random((14, 15, 16)).astype(np.float32)
    assert_same_as_vtk(data, 0.5)


def test_table_triangulates_the_face_rule_polygons():
    """Each case's triangles tile the polygons of the face rule, consistently oriented outward."""
    corner = np.array(VERTICES, dtype=float)
    middle = np.array([(corner[a] + corner[b]) / 2 for a, b in EDGES])
    for case in range(256):
        loops = polygons(case)
        triangles = TRIANGLES[case]
        assert len(triangles) == sum(len(loop) - 2 for loop in loops)
        crossed = {e for e, (a, b) in enumerate(EDGES) if (case >> a & 1) != (case >> b & 1)}
        assert {e for loop in loops for e in loop} == crossed
        directed = set()
        for tri in triangles:
            assert any(set(tri) <= set(loop) for loop in loops)
            p = middle[list(tri)]
            normal = np.cross(p[1] - p[0], p[2] - p[0])
            # Outward: on the whole along the crossed edges, from inside end to outside end.
            outward = sum(corner[EDGES[e][1]] - corner[EDGES[e][0]] if case >> EDGES[e][0] & 1
                          else corner[EDGES[e][0]] - corner[EDGES[e][1]] for e in tri)
            assert normal @ outward > 0
            for k in range(3):
                directed.add((tri[k], tri[(k + 1) % 3]))
        # A diagonal shared by two triangles is run in opposite directions (one orientation).
        for a, b in directed:
            shared = sum(1 for tri in triangles if a in tri and b in tri)
            assert shared == 1 or (b, a) in directed
        # The boundary left after cancelling diagonals runs once round each polygon.
        boundary = {(a, b) for a, b in directed if (b, a) not in directed}
        assert len(boundary) == sum(len(loop) for loop in loops)


@pytest.mark.parametrize("shape", [(2, 3, 63), (3, 2, 64), (2, 5, 65), (4, 64, 3), (3, 3, 129)])
def test_rows_across_word_boundaries(shape):
    """x rows are packed 64 nodes to a word: widths around 64 and 128 change nothing."""
    data = np.random.default_rng(sum(shape)).random(shape).astype(np.float32)
    assert_same_as_vtk(data, 0.5)
