"""VTK PolyData for ParaView: XML .vtp and legacy .vtk, written here (no VTK needed).

    write_vtp(path, vertices, faces, normals=None, point_data=None, lines=None)
    write_vtk(path, vertices, faces, normals=None, point_data=None, lines=None)

Both keep every per-vertex array under its own name as point data (an error
image, band ends, ...), with its own type; normals are the point data's Normals.
.vtp is VTK's XML format with the arrays appended raw (little-endian, UInt64 block
headers), so values are bit-exact; legacy .vtk is version 3.0 BINARY (big-endian),
the arrays in a FIELD block, which every VTK since 4 and ParaView read.
"""

import numpy as np
from xml.sax.saxutils import quoteattr

from rqs.objects.formats.atomic import atomic_write
from rqs.objects.formats.meshdata import flat_cells, mesh_data

_XML_TYPES = {'float64': 'Float64', 'float32': 'Float32', 'int8': 'Int8', 'uint8': 'UInt8',
              'int16': 'Int16', 'uint16': 'UInt16', 'int32': 'Int32', 'uint32': 'UInt32',
              'int64': 'Int64', 'uint64': 'UInt64', 'bool': 'UInt8'}
_LEGACY_TYPES = {'float64': 'double', 'float32': 'float', 'int8': 'char',
                 'uint8': 'unsigned_char', 'int16': 'short', 'uint16': 'unsigned_short',
                 'int32': 'int', 'uint32': 'unsigned_int', 'int64': 'vtktypeint64',
                 'uint64': 'vtktypeuint64', 'bool': 'unsigned_char'}


def _arrays(mesh):
    """(name, values (n, c)) of the point data (booleans as bytes)."""
    arrays = [(name, values.astype(np.uint8) if values.dtype == bool else values)
              for name, values in mesh.point_data.items()]
    return [(name, values if values.ndim == 2 else values[:, None]) for name, values in arrays]


def write_vtp(path, vertices, faces=None, normals=None, point_data=None, lines=None):
    """Write VTK XML PolyData (.vtp) with every per-vertex array as named point data."""
    mesh = mesh_data(vertices, faces, normals, point_data, lines)
    blocks, offset = [], 0

    def array(values, attributes):
        nonlocal offset
        values = np.ascontiguousarray(values)
        data = values.astype(values.dtype.newbyteorder('<'), copy=False).tobytes()
        kind = _XML_TYPES[values.dtype.name]
        components = values.shape[1] if values.ndim == 2 else 1
        tag = (f'<DataArray type="{kind}"{attributes} NumberOfComponents="{components}" '
               f'format="appended" offset="{offset}"/>')
        blocks.append(np.uint64(len(data)).astype('<u8').tobytes() + data)
        offset += 8 + len(data)
        return tag

    point_arrays = _arrays(mesh)
    if mesh.normals is not None:
        point_arrays.insert(0, ('Normals', mesh.normals))
    normals_attr = ' Normals="Normals"' if mesh.normals is not None else ''
    lines_xml = [f'<PointData{normals_attr}>']
    lines_xml += [array(values, f' Name={quoteattr(name)}') for name, values in point_arrays]
    lines_xml += ['</PointData>', '<Points>', array(mesh.vertices, ''), '</Points>']
    for tag, connectivity, offsets in (('Lines', mesh.line_connectivity, mesh.line_offsets),
                                       ('Polys', mesh.connectivity, mesh.offsets)):
        lines_xml += [f'<{tag}>', array(connectivity, ' Name="connectivity"'),
                      array(offsets, ' Name="offsets"'), f'</{tag}>']
    head = ('<?xml version="1.0"?>\n'
            '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n<PolyData>\n'
            f'<Piece NumberOfPoints="{len(mesh.vertices)}" NumberOfVerts="0" '
            f'NumberOfLines="{len(mesh.line_offsets)}" NumberOfStrips="0" '
            f'NumberOfPolys="{len(mesh.offsets)}">\n' + '\n'.join(lines_xml) +
            '\n</Piece>\n</PolyData>\n<AppendedData encoding="raw">\n_')
    with atomic_write(path) as f:
        f.write(head.encode('utf-8'))
        for block in blocks:
            f.write(block)
        f.write(b'\n</AppendedData>\n</VTKFile>\n')


def write_vtk(path, vertices, faces=None, normals=None, point_data=None, lines=None):
    """Write legacy VTK PolyData (.vtk, binary) with every per-vertex array as point data."""
    mesh = mesh_data(vertices, faces, normals, point_data, lines)
    n = len(mesh.vertices)
    with atomic_write(path) as f:
        f.write(b'# vtk DataFile Version 3.0\nwritten by rqs\nBINARY\nDATASET POLYDATA\n')
        f.write(f'POINTS {n} double\n'.encode() + _big(mesh.vertices) + b'\n')
        for keyword, connectivity, offsets in (('LINES', mesh.line_connectivity, mesh.line_offsets),
                                               ('POLYGONS', mesh.connectivity, mesh.offsets)):
            if len(offsets):
                f.write(f'{keyword} {len(offsets)} {len(offsets) + len(connectivity)}\n'.encode()
                        + _big(flat_cells(connectivity, offsets).astype(np.int32)) + b'\n')
        arrays = _arrays(mesh)
        if mesh.normals is not None or arrays:
            f.write(f'POINT_DATA {n}\n'.encode())
        if mesh.normals is not None:       # the NORMALS section makes them the active normals
            f.write(b'NORMALS Normals double\n' + _big(mesh.normals) + b'\n')
        if arrays:
            f.write(f'FIELD FieldData {len(arrays)}\n'.encode())
            for name, values in arrays:
                f.write(f'{_encode(name)} {values.shape[1]} {n} '
                        f'{_LEGACY_TYPES[values.dtype.name]}\n'.encode() + _big(values) + b'\n')


def _big(values):
    values = np.ascontiguousarray(values)
    return values.astype(values.dtype.newbyteorder('>'), copy=False).tobytes()


def _encode(name):
    """A legacy array name: bytes outside '!'..'~' and '%' as %XX, as VTK's writer does."""
    return ''.join(c if 33 <= ord(c) <= 126 and c != '%' else
                   ''.join(f'%{b:02X}' for b in c.encode('utf-8')) for c in name)
