"""Surfaces: mstats format, spline patches as meshes, and PLY/OBJ/STL files read by trimesh."""

import numpy as np
import pytest
import trimesh

from rqs.errors import FileAccessError, FileFormatError, InputError
from rqs.modules.widgets_surface import mesh_stats
from rqs.objects import meshio
from rqs.objects.surface import MeshSurface, SplineSurface

RNG = np.random.default_rng(11)

CUBE_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                   [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=float)
CUBE_Q = np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4],
                   [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]])


def test_mstats_format():
    cube = MeshSurface(CUBE_V, CUBE_Q)
    assert mesh_stats(cube) == "{vertices 8} {polygons 6} {extents {0.0 0.0 0.0} {1.0 1.0 1.0}}"
    loops = MeshSurface(CUBE_V[:4] * 0.5 - 0.25, loops=[np.arange(4)])
    assert mesh_stats(loops) == ("{vertices 4} {polygons 1} "
                                 "{extents {-0.25 -0.25 -0.25} {0.25 0.25 -0.25}}")
    assert mesh_stats(MeshSurface(np.zeros((0, 3)))) == \
        "{vertices 0} {polygons 0} {extents {0.0 0.0 0.0} {0.0 0.0 0.0}}"


def bspline(u):
    return np.array([(1 - u) ** 3, 3 * u ** 3 - 6 * u ** 2 + 4, -3 * u ** 3 + 3 * u ** 2 + 3 * u + 1,
                     u ** 3]) / 6


def catmull_rom(t):
    return np.array([-t ** 3 + 2 * t ** 2 - t, 3 * t ** 3 - 5 * t ** 2 + 2,
                     -3 * t ** 3 + 4 * t ** 2 + t, t ** 3 - t ** 2]) / 2


def test_splmesh_vertices_are_patch_points():
    patches = RNG.standard_normal((3, 4, 4, 3))
    surf = SplineSurface(patches, low=0.0, high=10.0)
    mesh = surf.patch_mesh(1, ucurves=4, vcurves=3)
    assert len(mesh.vertices) == 5 * 4 and mesh.faces.shape == (12, 4)
    for index in (0, 7, 19):
        i, j = index % 5, index // 5     # u varies fastest
        u, v = i / 4, j / 3
        expected = np.einsum("m,n,mnc->c", bspline(u), catmull_rom(v), patches[1])
        np.testing.assert_allclose(mesh.vertices[index], expected, atol=1e-13)
    assert (mesh.low, mesh.high) == (0.0, 10.0)


def test_splmesh_orientation_follows_du_cross_dv():
    m, n = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    net = np.stack([m, n, 0.1 * np.sin(m + 2 * n)], axis=-1)   # a gently curved sheet over xy
    mesh = SplineSurface(net[None]).patch_mesh(0, ucurves=6, vcurves=5)
    assert len(mesh.vertices) == 7 * 6 and len(mesh.faces) == 30
    v = mesh.vertices
    q = mesh.faces
    geo = np.cross(v[q[:, 1]] - v[q[:, 0]], v[q[:, 3]] - v[q[:, 0]])
    assert np.all(np.einsum("ij,ij->i", geo, mesh.normals[q[:, 0]]) > 0)


def test_splcontrol_is_the_control_net():
    patches = RNG.standard_normal((2, 4, 4, 3))
    mesh = SplineSurface(patches).control_mesh(1)
    assert len(mesh.vertices) == 16 and len(mesh.faces) == 9
    np.testing.assert_array_equal(mesh.vertices, patches[1].reshape(16, 3))
    assert mesh.boundary_edge_count() == 12


def sample_mesh():
    sphere = trimesh.creation.icosphere(subdivisions=2)
    v = np.asarray(sphere.vertices)
    mesh = MeshSurface(v, np.asarray(sphere.faces), normals=v / np.linalg.norm(v, axis=1)[:, None],
                       vertex_data={"pdp": RNG.uniform(0, 1, len(v)),
                                    "pdp_index": RNG.integers(0, 256, len(v)).astype(np.uint8)},
                       vertex_band=RNG.integers(0, 2, len(v)).astype(np.int8), low=0.0, high=212.0)
    return mesh, sphere


def test_ply_read_by_trimesh_and_back(tmp_path):
    mesh, sphere = sample_mesh()
    path = str(tmp_path / "m.ply")
    meshio.write_mesh(mesh, path)
    other = trimesh.load(path, process=False)
    np.testing.assert_array_equal(other.vertices, mesh.vertices)
    np.testing.assert_array_equal(other.faces, mesh.faces)
    assert other.area == pytest.approx(sphere.area, rel=1e-12)
    back = meshio.read_mesh(path)
    np.testing.assert_array_equal(back.vertices, mesh.vertices)
    np.testing.assert_array_equal(back.faces, mesh.faces)
    np.testing.assert_array_equal(back.normals, mesh.normals)
    np.testing.assert_array_equal(back.vertex_band, mesh.vertex_band)
    for name in ("pdp", "pdp_index"):
        np.testing.assert_array_equal(back.vertex_data[name], mesh.vertex_data[name])
        assert back.vertex_data[name].dtype == mesh.vertex_data[name].dtype
    assert (back.low, back.high) == (0.0, 212.0)


def test_obj_read_by_trimesh_and_back(tmp_path):
    mesh, sphere = sample_mesh()
    path = str(tmp_path / "m.obj")
    meshio.write_mesh(mesh, path)
    other = trimesh.load(path, process=False)
    np.testing.assert_allclose(other.vertices, mesh.vertices, rtol=0, atol=0)
    np.testing.assert_array_equal(other.faces, mesh.faces)
    back = meshio.read_mesh(path)
    np.testing.assert_array_equal(back.vertices, mesh.vertices)
    np.testing.assert_array_equal(back.faces, mesh.faces)
    np.testing.assert_array_equal(back.normals, mesh.normals)


def test_stl_read_by_trimesh_and_back(tmp_path):
    mesh, sphere = sample_mesh()
    path = str(tmp_path / "m.stl")
    meshio.write_mesh(mesh, path)
    other = trimesh.load(path)
    assert len(other.faces) == len(mesh.faces)
    assert other.area == pytest.approx(sphere.area, rel=1e-6)  # float32 coordinates
    back = meshio.read_mesh(path)
    assert len(back.vertices) == len(mesh.vertices) and len(back.faces) == len(mesh.faces)
    assert back.area() == pytest.approx(mesh.area(), rel=1e-6)
    assert back.boundary_edge_count() == 0


def test_quads_and_loops_round_trip(tmp_path):
    cube = MeshSurface(CUBE_V, CUBE_Q)
    for ext in ("ply", "obj"):
        path = str(tmp_path / f"c.{ext}")
        meshio.write_mesh(cube, path)
        back = meshio.read_mesh(path)
        np.testing.assert_array_equal(back.faces, CUBE_Q)
    path = str(tmp_path / "c.stl")
    meshio.write_mesh(cube, path)
    assert trimesh.load(path).volume == pytest.approx(1.0, rel=1e-6)  # quads split, oriented
    ring = MeshSurface(CUBE_V[:4], loops=[np.array([0, 1, 2, 3])])
    for ext in ("ply", "obj"):
        path = str(tmp_path / f"r.{ext}")
        meshio.write_mesh(ring, path)
        back = meshio.read_mesh(path)
        assert len(back.loops) == 1
        np.testing.assert_array_equal(back.loops[0], [0, 1, 2, 3])


def test_mesh_file_errors(tmp_path):
    with pytest.raises(InputError, match="cannot tell the mesh format"):
        meshio.write_mesh(MeshSurface(CUBE_V, CUBE_Q), str(tmp_path / "x.off"))
    with pytest.raises(FileAccessError, match="no such file"):
        meshio.read_mesh(str(tmp_path / "none.ply"))
    bad = tmp_path / "bad.ply"
    bad.write_bytes(b"not a ply file")
    with pytest.raises(FileFormatError, match="bad.ply"):
        meshio.read_mesh(str(bad))
    obj = tmp_path / "bad.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n")
    with pytest.raises(FileFormatError, match="face index outside its 2 vertices"):
        meshio.read_mesh(str(obj))
    obj.write_text("v 0 zero 0\n")
    with pytest.raises(FileFormatError, match="line 1"):
        meshio.read_mesh(str(obj))
    stl = tmp_path / "bad.stl"
    stl.write_bytes(b"\0" * 90)
    with pytest.raises(FileFormatError, match="neither binary STL"):
        meshio.read_mesh(str(stl))
