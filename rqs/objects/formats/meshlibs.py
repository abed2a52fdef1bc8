"""Hand meshes to trimesh and PyVista and take them back, per-vertex data included.

    to_trimesh(vertices, faces, normals=None, point_data=None)  -> trimesh.Trimesh
    from_trimesh(mesh)                                          -> MeshData
    to_pyvista(vertices, faces, normals=None, point_data=None, lines=None) -> pyvista.PolyData
    from_pyvista(polydata)                                      -> MeshData

trimesh holds triangles only: polygons are fanned from their first vertex. Point
data travel as trimesh's vertex_attributes and PyVista's point_data; normals as
trimesh's vertex_normals and PyVista's active point normals ("Normals").
"""

import numpy as np

from rqs.objects.formats.extras import require
from rqs.objects.formats.meshdata import flat_cells, mesh_data


def to_trimesh(vertices, faces, normals=None, point_data=None):
    trimesh = require('trimesh', 'to_trimesh')
    mesh = mesh_data(vertices, faces, normals, point_data)
    return trimesh.Trimesh(vertices=mesh.vertices.copy(), faces=mesh.triangles(),
                           vertex_normals=mesh.normals, process=False,
                           vertex_attributes={k: v.copy() for k, v in mesh.point_data.items()})


def from_trimesh(mesh):
    """MeshData of a trimesh.Trimesh (its vertex normals as trimesh defines them)."""
    return mesh_data(np.asarray(mesh.vertices), np.asarray(mesh.faces),
                     np.asarray(mesh.vertex_normals),
                     {k: np.asarray(v) for k, v in mesh.vertex_attributes.items()})


def to_pyvista(vertices, faces, normals=None, point_data=None, lines=None):
    pyvista = require('pyvista', 'to_pyvista')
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
