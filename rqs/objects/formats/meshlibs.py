"""Hand meshes to trimesh and PyVista and take them back, per-vertex data included.

    to_trimesh(vertices, faces, normals=None, point_data=None)  -> trimesh.Trimesh
    from_trimesh(mesh)                                          -> MeshData
    to_pyvista(vertices, faces, normals=None, point_data=None, lines=None) -> pyvista.PolyData
    from_pyvista(polydata)                                      -> MeshData

`to_trimesh(surface)` and `to_pyvista(surface)` take a MeshSurface (rqs.march's
result) whole: its normals and per-vertex data (error, band) as a .vtp would
carry them, and for PyVista its contour loops as closed lines.

trimesh holds triangles only: polygons are fanned from their first vertex. Point
data travel as trimesh's vertex_attributes and PyVista's point_data; normals as
trimesh's vertex_normals and PyVista's active point normals ("Normals").
"""

import numpy as np

from rqs.errors import InputError
from rqs.objects.formats.extras import require
from rqs.objects.formats.meshdata import flat_cells, mesh_data


def _surface_arrays(surface):
    """A MeshSurface's (vertices, faces, normals, point data, closed loops), as the
    VTK writers take them (rqs.objects.meshio; duck-typed: formats imports no surface)."""
    n = len(surface.vertices)
    data = {k: np.asarray(v) for k, v in surface.vertex_data.items() if np.shape(v)[:1] == (n,)}
    if surface.vertex_band is not None:
        data['band'] = surface.vertex_band
    loops = [np.append(loop, loop[0]) for loop in surface.loops]
    return surface.vertices, surface.faces, surface.normals, data, loops


def _whole(vertices, faces, what):
    if faces is not None:
        return None
    if not hasattr(vertices, 'faces') or not hasattr(vertices, 'vertex_data'):
        raise InputError(f'{what} takes a mesh surface, or vertices and faces, '
                         f'not {type(vertices).__name__} alone')
    return _surface_arrays(vertices)


def to_trimesh(vertices, faces=None, normals=None, point_data=None):
    trimesh = require('trimesh', 'to_trimesh')
    whole = _whole(vertices, faces, 'to_trimesh')
    if whole is not None:
        vertices, faces, normals, point_data, _ = whole
    mesh = mesh_data(vertices, faces, normals, point_data)
    return trimesh.Trimesh(vertices=mesh.vertices.copy(), faces=mesh.triangles(),
                           vertex_normals=mesh.normals, process=False,
                           vertex_attributes={k: v.copy() for k, v in mesh.point_data.items()})


def from_trimesh(mesh):
    """MeshData of a trimesh.Trimesh (its vertex normals as trimesh defines them)."""
    return mesh_data(np.asarray(mesh.vertices), np.asarray(mesh.faces),
                     np.asarray(mesh.vertex_normals),
                     {k: np.asarray(v) for k, v in mesh.vertex_attributes.items()})


def to_pyvista(vertices, faces=None, normals=None, point_data=None, lines=None):
    pyvista = require('pyvista', 'to_pyvista')
    whole = _whole(vertices, faces, 'to_pyvista')
    if whole is not None:
        vertices, faces, normals, point_data, lines = whole
    mesh = mesh_data(vertices, faces, normals, point_data, lines)
    faces = flat_cells(mesh.connectivity, mesh.offsets) if len(mesh.offsets) else None
    lines = (flat_cells(mesh.line_connectivity, mesh.line_offsets) if len(mesh.line_offsets)
             else None)
    poly = pyvista.PolyData(mesh.vertices.copy(), faces=faces, lines=lines)
    for name, values in mesh.point_data.items():
        poly.point_data[name] = values
    if mesh.normals is not None:
        poly.point_data['Normals'] = mesh.normals
        poly.point_data.active_normals_name = 'Normals'
    return poly


def from_pyvista(poly):
    """MeshData of a pyvista.PolyData; its active normals become the normals."""
    normals_name = poly.point_data.active_normals_name
    arrays = {name: np.asarray(poly.point_data[name]) for name in poly.point_data.keys()
              if name != normals_name}
    normals = np.asarray(poly.point_data[normals_name]) if normals_name else None
    return mesh_data(np.asarray(poly.points), _cells(poly.GetPolys()), normals, arrays,
                     _cells(poly.GetLines()))


def _cells(cell_array):
    from vtk.util.numpy_support import vtk_to_numpy

    connectivity = vtk_to_numpy(cell_array.GetConnectivityArray())
    offsets = vtk_to_numpy(cell_array.GetOffsetsArray())
    return np.split(connectivity, offsets[1:-1]) if len(offsets) > 1 else None
