"""Mesh export with per-vertex data, read back by the viewers' own readers: VTK's
XML and legacy PolyData readers (ParaView's), plyfile, VTK's PLY reader and, where
installed, MeshLab itself (pymeshlab); and the trimesh / PyVista conversions."""

import numpy as np
import pytest

from rqs.errors import InputError
from rqs.objects.formats import (from_pyvista, from_trimesh, to_pyvista, to_trimesh, write_ply,
                                 write_vtk, write_vtp)

vtk = pytest.importorskip('vtk')
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

RNG = np.random.default_rng(19)


@pytest.fixture(scope='module')
def sphere():
    """A marching-cubes sphere (scikit-image) with an error image and band ends."""
    measure = pytest.importorskip('skimage.measure')
    z, y, x = np.mgrid[-1:1:24j, -1:1:24j, -1:1:24j]
    vertices, faces, normals, _ = measure.marching_cubes(x * x + y * y + z * z, 0.5)
    error = np.linalg.norm(vertices - vertices.mean(0), axis=1)
    point_data = {'error': error, 'band': RNG.integers(0, 2, len(vertices)).astype(np.uint8),
                  'uv coords%': RNG.random((len(vertices), 2)).astype(np.float32),
                  'id': np.arange(len(vertices), dtype=np.int64)}
    return vertices.astype(np.float64), faces, normals.astype(np.float64), point_data


def _read(reader, path):
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def _check_polydata(poly, vertices, faces, normals, point_data, lines=None):
    np.testing.assert_array_equal(vtk_to_numpy(poly.GetPoints().GetData()), vertices)
    polys = poly.GetPolys()
    np.testing.assert_array_equal(vtk_to_numpy(polys.GetConnectivityArray()),
                                  np.concatenate([np.ravel(f) for f in faces]))
    np.testing.assert_array_equal(np.diff(vtk_to_numpy(polys.GetOffsetsArray())),
                                  [len(f) for f in faces])
    data = poly.GetPointData()
    np.testing.assert_array_equal(vtk_to_numpy(data.GetNormals()), normals)
    assert data.GetNormals().GetName() == 'Normals'
    for name, values in point_data.items():
        array = data.GetArray(name)
        assert array is not None, name
        back = vtk_to_numpy(array)
        assert back.dtype == values.dtype
        np.testing.assert_array_equal(back.reshape(values.shape), values)
    if lines is not None:
        np.testing.assert_array_equal(vtk_to_numpy(poly.GetLines().GetConnectivityArray()),
                                      np.concatenate(lines))


@pytest.mark.parametrize('writer, reader, name', [
    (write_vtp, 'vtkXMLPolyDataReader', 'm.vtp'), (write_vtk, 'vtkPolyDataReader', 'm.vtk')])
def test_vtk_readers_see_every_array_with_its_values(tmp_path, sphere, writer, reader, name):
    vertices, faces, normals, point_data = sphere
    writer(tmp_path / name, vertices, faces, normals, point_data)
    _check_polydata(_read(getattr(vtk, reader)(), tmp_path / name), vertices, faces, normals,
                    point_data)


@pytest.mark.parametrize('writer, reader, name', [
    (write_vtp, 'vtkXMLPolyDataReader', 'p.vtp'), (write_vtk, 'vtkPolyDataReader', 'p.vtk')])
def test_mixed_polygons_and_loops(tmp_path, writer, reader, name):
    vertices = RNG.random((7, 3))
    faces = [[0, 1, 2, 3], [3, 4, 5], [0, 5, 6, 1, 2]]
    lines = [[0, 1, 2, 0], [4, 5, 6]]
    data = {'v': RNG.random(7)}
    writer(tmp_path / name, vertices, faces, vertices, data, lines)
    _check_polydata(_read(getattr(vtk, reader)(), tmp_path / name), vertices, faces, vertices,
                    data, lines)


def test_ply_quality_and_colours(tmp_path, sphere):
    from plyfile import PlyData

    vertices, faces, normals, point_data = sphere
    colors = RNG.integers(0, 256, (len(vertices), 3)).astype(np.uint8)
    write_ply(tmp_path / 'e.ply', vertices, faces, normals, point_data, quality='error',
              colors=colors)
    vertex = PlyData.read(str(tmp_path / 'e.ply'))['vertex'].data
    np.testing.assert_array_equal(vertex['quality'], point_data['error'].astype(np.float32))
    np.testing.assert_array_equal(np.stack([vertex['red'], vertex['green'], vertex['blue']], 1),
                                  colors)
    np.testing.assert_array_equal(vertex['band'], point_data['band'])
    np.testing.assert_array_equal(vertex['uv_coords%_1'], point_data['uv coords%'][:, 1])
    assert 'error' not in vertex.dtype.names            # it is the quality
    poly = _read(vtk.vtkPLYReader(), tmp_path / 'e.ply')   # VTK keeps colours and normals
    np.testing.assert_array_equal(vtk_to_numpy(poly.GetPointData().GetArray('RGB')), colors)
    np.testing.assert_allclose(vtk_to_numpy(poly.GetPointData().GetNormals()), normals,
                               rtol=1e-6)
    assert poly.GetNumberOfPolys() == len(faces)


def test_meshlab_reads_quality_and_colours(tmp_path, sphere):
    pymeshlab = pytest.importorskip('pymeshlab')
    vertices, faces, normals, point_data = sphere
    colors = RNG.integers(0, 256, (len(vertices), 3)).astype(np.uint8)
    write_ply(tmp_path / 'e.ply', vertices, faces, normals, point_data, quality='error',
              colors=colors)
    meshes = pymeshlab.MeshSet()
    meshes.load_new_mesh(str(tmp_path / 'e.ply'))
    mesh = meshes.current_mesh()
    assert (mesh.vertex_number(), mesh.face_number()) == (len(vertices), len(faces))
    assert mesh.has_vertex_scalar()
    np.testing.assert_allclose(mesh.vertex_scalar_array(), point_data['error'], rtol=1e-6)
    np.testing.assert_allclose(mesh.vertex_color_matrix()[:, :3] * 255, colors, atol=1e-3)


def test_ply_loops_comments_and_meshwrite_types(tmp_path):
    # plyfile reads what rqs's one PLY writer gives the shell's meshwrite: each array with its
    # own type (the error as a double `quality`), band as char, loops, the band ends as comments
    from plyfile import PlyData

    from rqs.objects import meshio
    from rqs.objects.surface import MeshSurface

    vertices, faces = RNG.random((5, 3)), np.array([[0, 1, 2], [1, 2, 3]])
    error, band = RNG.random(5), np.array([0, 1, 2, 1, 0], np.int8)
    mesh = MeshSurface(vertices, faces, loops=[np.array([0, 1, 4])], vertex_data={'error': error},
                       vertex_band=band, low=-1.0, high=0.5)
    meshio.write_mesh(mesh, str(tmp_path / 'm.ply'))
    ply = PlyData.read(str(tmp_path / 'm.ply'))
    vertex = ply['vertex'].data
    assert vertex.dtype['quality'] == np.dtype('<f8') and vertex.dtype['band'] == np.dtype('i1')
    np.testing.assert_array_equal(vertex['quality'], error)
    np.testing.assert_array_equal(vertex['band'], band)
    np.testing.assert_array_equal(np.stack(list(ply['face'].data['vertex_indices'])), faces)
    assert [list(loop) for loop in ply['loop'].data['vertex_indices']] == [[0, 1, 4]]
    assert ply.comments == ['written by rqs', 'rqs low -1.0', 'rqs high 0.5']
    assert ply.byte_order == '<'


def test_ply_quality_may_be_an_array_and_a_bad_one_is_refused(tmp_path):
    vertices, faces = RNG.random((4, 3)), [[0, 1, 2], [0, 2, 3]]
    write_ply(tmp_path / 'q.ply', vertices, faces, quality=np.arange(4.0))
    with pytest.raises(InputError, match='quality "nope" is not one of the point data'):
        write_ply(tmp_path / 'q.ply', vertices, faces, quality='nope')
    with pytest.raises(InputError, match=r'colors must be \(4, 3\) or \(4, 4\) uint8'):
        write_ply(tmp_path / 'q.ply', vertices, faces, colors=np.zeros((4, 3)))


@pytest.mark.parametrize('writer', [write_vtp, write_vtk, write_ply])
@pytest.mark.parametrize('arguments, message', [
    ((np.zeros((4, 2)), [[0, 1, 2]]), r'vertices must be an \(n, 3\) array'),
    ((np.zeros((4, 3)), [[0, 1, 4]]), r'faces refer to vertex 4, but there are 4 vertices'),
    ((np.zeros((4, 3)), [[0, 1]]), r'faces needs at least 3 vertices'),
    ((np.zeros((4, 3)), [[0, 1, 2]], np.zeros((3, 3))), r'normals must be \(4, 3\)'),
    ((np.zeros((4, 3)), [[0, 1, 2]], None, {'e': np.zeros(5)}), 'point data "e" must have one')])
def test_bad_meshes_are_refused_and_the_old_file_kept(tmp_path, writer, arguments, message):
    (tmp_path / 'old').write_bytes(b'old')
    with pytest.raises(InputError, match=message):
        writer(tmp_path / 'old', *arguments)
    assert (tmp_path / 'old').read_bytes() == b'old'


def test_trimesh_round_trip(sphere):
    trimesh = pytest.importorskip('trimesh')
    vertices, faces, normals, point_data = sphere
    mesh = to_trimesh(vertices, faces, normals, point_data)
    assert isinstance(mesh, trimesh.Trimesh)
    np.testing.assert_array_equal(mesh.faces, faces)
    np.testing.assert_array_equal(mesh.vertex_normals, normals)
    np.testing.assert_array_equal(mesh.vertex_attributes['error'], point_data['error'])
    back = from_trimesh(mesh)
    np.testing.assert_array_equal(back.vertices, vertices)
    np.testing.assert_array_equal(np.reshape(back.connectivity, (-1, 3)), faces)
    np.testing.assert_array_equal(back.point_data['band'], point_data['band'])


def test_trimesh_fans_polygons_keeping_the_area():
    pytest.importorskip('trimesh')
    square = np.array([[0, 0, 0], [2, 0, 0], [2, 3, 0], [0, 3, 0], [1, 4, 0]], float)
    mesh = to_trimesh(square, [[0, 1, 2, 3], [3, 2, 4]])
    assert len(mesh.faces) == 3 and mesh.area == pytest.approx(6 + 1)


def test_pyvista_round_trip(sphere):
    pyvista = pytest.importorskip('pyvista')
    vertices, faces, normals, point_data = sphere
    lines = [[0, 1, 2, 0]]
    poly = to_pyvista(vertices, faces, normals, point_data, lines)
    assert isinstance(poly, pyvista.PolyData)
    assert poly.n_points == len(vertices) and poly.n_lines == 1
    np.testing.assert_array_equal(poly.point_data['error'], point_data['error'])
    np.testing.assert_array_equal(poly.point_normals, normals)
    back = from_pyvista(poly)
    np.testing.assert_array_equal(np.reshape(back.connectivity, (-1, 3)), faces)
    np.testing.assert_array_equal(back.normals, normals)
    np.testing.assert_array_equal(back.point_data['uv coords%'], point_data['uv coords%'])
    assert 'Normals' not in back.point_data and [list(line) for line in back.lines] == lines


@pytest.mark.parametrize('writer, reader, name', [
    (write_vtp, 'vtkXMLPolyDataReader', 'z.vtp'), (write_vtk, 'vtkPolyDataReader', 'z.vtk')])
def test_an_empty_mesh_is_an_empty_polydata(tmp_path, writer, reader, name):
    writer(tmp_path / name, np.zeros((0, 3)), [], None, {'error': np.zeros(0)})
    poly = _read(getattr(vtk, reader)(), tmp_path / name)
    assert poly.GetNumberOfPoints() == 0 and poly.GetNumberOfPolys() == 0


def test_a_surface_goes_to_trimesh_and_pyvista_whole(tmp_path):
    """to_trimesh(surface) / to_pyvista(surface), as a notebook user writes them (QA B41:
    both wanted vertices and faces, a TypeError): the same mesh and arrays VTK reads from
    the .vtp that write_mesh writes, and the same area and volume by trimesh."""
    pv = pytest.importorskip("pyvista")
    trimesh = pytest.importorskip("trimesh")
    import rqs
    from rqs.objects.formats import to_pyvista, to_trimesh

    sphere = rqs.sphere(radius=0.8)
    surface = rqs.march(rqs.Volume.from_function(sphere, (20, 20, 20), "float"), -1.0, 0.0)
    rqs.pdp_image(sphere, surface)
    rqs.write_mesh(surface, tmp_path / "s.vtp")
    written, ours = pv.read(tmp_path / "s.vtp"), to_pyvista(surface)
    assert np.array_equal(ours.points, written.points)
    assert np.array_equal(ours.faces, written.faces)
    assert set(ours.point_data.keys()) == set(written.point_data.keys())
    for name in written.point_data.keys():
        assert np.allclose(ours.point_data[name], written.point_data[name])
    tm = to_trimesh(surface)
    rqs.write_mesh(surface, tmp_path / "s.stl")
    peer = trimesh.load(tmp_path / "s.stl")
    assert tm.is_watertight and np.isclose(tm.area, peer.area) and np.isclose(tm.volume, peer.volume)
    loops = rqs.rawcon(rqs.Volume.from_function(sphere, (20, 20, 20), "float"), -1.0, 0.0)
    assert to_pyvista(loops).n_lines == len(loops.loops)
    with pytest.raises(rqs.InputError, match="takes a mesh surface"):
        to_trimesh(surface.vertices)


@pytest.mark.parametrize('name', ['s.vtp', 's.vtk'])
def test_vtk_meshes_read_back(tmp_path, name, capfd):
    """meshread of a .vtp/.vtk (a model from Slicer or ParaView; QA B48: 'rqs writes .vtp
    files but reads only PLY, OBJ and STL'): rqs's own file gives back its vertices,
    faces, normals, error and band; a triangle-strip sphere made by PyVista has the area
    PyVista gives it; a file VTK cannot read is a FileFormatError, not VTK's stderr."""
    pv = pytest.importorskip('pyvista')
    import rqs

    sphere = rqs.sphere(radius=0.8)
    volume = rqs.Volume.from_function(sphere, (16, 16, 16), 'float')
    surface = rqs.march(volume, -1.0, 0.0)
    rqs.pdp_image(sphere, surface)
    rqs.write_mesh(surface, tmp_path / name)
    back = rqs.read_mesh(tmp_path / name)
    assert np.allclose(back.vertices, surface.vertices) and np.array_equal(back.faces, surface.faces)
    assert np.allclose(back.normals, surface.normals)
    assert np.allclose(back.vertex_data['error'], surface.vertex_data['error'])
    assert np.array_equal(back.vertex_band, surface.vertex_band)
    loops = rqs.rawcon(volume, -1.0, 0.0)
    rqs.write_mesh(loops, tmp_path / ('l' + name))
    assert [len(l) for l in rqs.read_mesh(tmp_path / ('l' + name)).loops] == \
        [len(l) for l in loops.loops]
    strips = pv.Sphere(radius=2.0).strip()
    assert strips.n_strips > 0
    strips.save(tmp_path / ('t' + name))
    assert np.isclose(rqs.read_mesh(tmp_path / ('t' + name)).area(), strips.triangulate().area)
    (tmp_path / ('bad' + name)).write_text('<VTKFile garbage')
    capfd.readouterr()
    with pytest.raises(rqs.FileFormatError, match=r'bad.*(holds no points|is malformed)'):
        rqs.read_mesh(tmp_path / ('bad' + name))
    assert capfd.readouterr().err == ''
