"""Mesh files: PLY (through the plyfile library), OBJ and STL (own code).

    PLY  binary little-endian.  vertex: x y z (double), nx ny nz (double) when
         the mesh has normals, `band` (char) when it knows vertex bands, and one
         property per 1-D per-vertex data array with the array's own type
         (the error image of pdpImage/ivpImage as `quality`, the per-vertex
         scalar MeshLab shows); 2-D arrays become NAME_0, NAME_1, ...
         face: vertex_indices (list uchar int).  Line loops (rawcon) are a
         `loop` element with vertex_indices.  The threshold band is kept in
         comments `rqs low V` / `rqs high V`.  Everything reads back.
    OBJ  text: v (shortest round-trip digits, so coordinates are exact),
         vn when there are normals, f (1-based), l for line loops (closed by
         repeating the first index).  Reading accepts v/vt/vn face forms and
         negative indices.
    STL  binary: triangles only (quads are split, loops dropped), float32
         coordinates (so about 7 significant digits survive).  Reading accepts
         binary and ASCII and merges exactly equal vertices.
    VTP, VTK  VTK PolyData for ParaView, XML or legacy, every per-vertex array
         (error, band, ...) as named point data, normals as Normals, loops as
         closed polylines (written by rqs.objects.formats).  Read through
         PyVista (the pyvista extra): polygons, triangle strips as triangles,
         polylines as loops, point data as vertex data (Slicer's and
         ParaView's models).

Errors name the file: FileAccessError (cannot open), FileFormatError
(malformed content), InputError (unknown format) from rqs.errors.
"""

import os
import struct

import numpy as np

from rqs.errors import FileFormatError, InputError, RQSError
from rqs.objects.fileio import file_name, system_errors
from rqs.objects.surface import MeshSurface

FORMATS = ("ply", "obj", "stl", "vtp", "vtk")
_PLY_NAMES = {"error": "quality"}     # MeshLab's name for a per-vertex scalar


def mesh_format(path, fmt=None):
    """The format named by `fmt`, or by the file's extension."""
    path = file_name(path, "mesh file")
    if fmt is None:
        fmt = os.path.splitext(path)[1].lstrip(".").lower()
    if fmt not in FORMATS:
        raise InputError(f'cannot tell the mesh format of "{path}": use a .ply, .obj, .stl, '
                         f'.vtp or .vtk name, or give the format (ply, obj, stl, vtp or vtk)')
    return fmt


def write_mesh(mesh, path, fmt=None, colors=None):
    """Write `mesh`; `colors` ((n, 3) uint8 per vertex) go into a PLY as red/green/blue."""
    fmt = mesh_format(path, fmt)
    if not (hasattr(mesh, "vertices") and hasattr(mesh, "faces")):
        kind = getattr(mesh, "kind", None) or type(mesh).__name__
        raise InputError(f"only a mesh surface can be written to a mesh file, not a "
                         f"{type(mesh).__name__} ({kind})")
    writer = {"ply": write_ply, "obj": write_obj, "stl": write_stl, "vtp": write_vtp,
              "vtk": write_vtk}[fmt]
    from rqs.objects.formats.atomic import atomic_path

    if fmt in ("vtp", "vtk"):       # formats.vtk writes atomically itself
        with system_errors("write mesh file", path):
            writer(mesh, path)
        return
    # Written beside the target and renamed over it: a failed write keeps the old file.
    with system_errors("write mesh file", path), atomic_path(path, "write mesh file") as tmp:
        if fmt == "ply":
            writer(mesh, tmp, colors)
        else:
            writer(mesh, tmp)


def read_mesh(path, fmt=None):
    fmt = mesh_format(path, fmt)
    reader = {"ply": read_ply, "obj": read_obj, "stl": read_stl, "vtp": read_vtk_polydata,
              "vtk": read_vtk_polydata}[fmt]
    with system_errors("read mesh file", path):
        open(path, "rb").close()  # the system's reason for a missing file or a directory
        try:
            mesh = reader(path)
        except (RQSError, OSError):     # a malformed file, a missing extra: said already
            raise
        except Exception as err:  # a malformed file the parsers reject in their own way
            raise _malformed(path, f"is malformed: {err}", "mesh file") from None
    bad = ~np.isfinite(mesh.vertices).all(axis=1)
    if bad.any():
        raise _malformed(path, f"has a vertex that is not a finite point "
                               f"(vertex {int(np.argmax(bad))} of {len(bad)})", "mesh file")
    if mesh.normals is None and len(mesh.faces):
        mesh.normals = mesh.vertex_normals()  # a file without normals: area-weighted ones
    return mesh


def _malformed(path, problem, what):
    return FileFormatError(path, problem, what)


# ---------------------------------------------------------------- PLY

def write_ply(mesh, path, colors=None):
    """Through formats.write_ply: the error image keeps its own type as `quality`."""
    from rqs.objects.formats.ply import write_ply as write

    data = {_PLY_NAMES.get(name, name): values for name, values in _point_data(mesh).items()}
    comments = [f"rqs {field} {float(getattr(mesh, field))!r}" for field in ("low", "high")
                if getattr(mesh, field) is not None]
    write(path, mesh.vertices, mesh.faces, mesh.normals, data, colors=colors, lines=mesh.loops,
          comments=comments)


def _faces_from_lists(lists, nverts, path):
    """Polygons as an (M, k) array: k = 3 or 4 when all agree, else fans of triangles."""
    lists = [np.asarray(f, dtype=np.int64) for f in lists]
    if not lists:
        return np.zeros((0, 3), dtype=np.int64)
    sizes = {len(f) for f in lists}
    if min(sizes) < 3:
        raise _malformed(path, "has a face with fewer than 3 vertices", "mesh file")
    if len(sizes) == 1 and sizes <= {3, 4}:
        faces = np.stack(lists)
    else:
        faces = np.array([[f[0], f[i], f[i + 1]] for f in lists for i in range(1, len(f) - 1)],
                         dtype=np.int64)
    if faces.size and (faces.min() < 0 or faces.max() >= nverts):
        raise _malformed(path, f"has a face index outside its {nverts} vertices", "mesh file")
    return faces


def read_ply(path):
    from plyfile import PlyData

    try:
        ply = PlyData.read(path)
    except Exception as err:
        raise _malformed(path, f"is not a readable PLY file: {err}", "mesh file") from None
    names = [e.name for e in ply.elements]
    if "vertex" not in names:
        raise _malformed(path, "has no vertex element", "PLY file")
    vert = ply["vertex"].data
    props = list(vert.dtype.names)
    for c in ("x", "y", "z"):
        if c not in props:
            raise _malformed(path, f'lacks the vertex property "{c}"', "PLY file")
    vertices = np.stack([vert[c].astype(np.float64) for c in ("x", "y", "z")], axis=1)
    normals = None
    if all(c in props for c in ("nx", "ny", "nz")):
        normals = np.stack([vert[c].astype(np.float64) for c in ("nx", "ny", "nz")], axis=1)
    band = vert["band"].astype(np.int8) if "band" in props else None
    skip = {"x", "y", "z", "nx", "ny", "nz", "band"}
    from_ply = {v: k for k, v in _PLY_NAMES.items()}
    data = {from_ply.get(p, p): np.array(vert[p]) for p in props if p not in skip}
    faces = np.zeros((0, 3), dtype=np.int64)
    if "face" in names:
        face = ply["face"].data
        key = "vertex_indices" if "vertex_indices" in face.dtype.names else face.dtype.names[0]
        faces = _faces_from_lists(list(face[key]), len(vertices), path)
    loops = []
    if "loop" in names:
        loops = [np.asarray(l, dtype=np.int64) for l in ply["loop"].data["vertex_indices"]]
    low = high = None
    for comment in ply.comments:
        words = comment.split()
        if len(words) == 3 and words[0] == "rqs" and words[1] in ("low", "high"):
            try:
                value = float(words[2])
            except ValueError:
                continue
            if words[1] == "low":
                low = value
            else:
                high = value
    return MeshSurface(vertices, faces, loops=loops, normals=normals, vertex_data=data,
                       vertex_band=band, low=low, high=high)


# ---------------------------------------------------------------- VTK PolyData

def _point_data(mesh):
    """The per-vertex arrays a VTK file carries: the mesh's data and its band ends."""
    n = len(mesh.vertices)
    data = {k: np.asarray(v) for k, v in mesh.vertex_data.items() if np.shape(v)[:1] == (n,)}
    if mesh.vertex_band is not None:
        data["band"] = mesh.vertex_band
    return data


def read_vtk_polydata(path):
    """A .vtp or legacy .vtk PolyData file through PyVista (VTK's own readers)."""
    from rqs.objects.formats.extras import require
    from rqs.objects.formats.meshlibs import from_pyvista

    pyvista = require("pyvista", "reading VTK meshes")
    import vtk

    # VTK's readers print their complaints (its warning window and its logger): the
    # error below says what is wrong
    warnings = vtk.vtkObject.GetGlobalWarningDisplay()
    verbosity = vtk.vtkLogger.GetCurrentVerbosityCutoff()
    vtk.vtkObject.GlobalWarningDisplayOff()
    vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)
    try:
        poly = pyvista.read(path)
    finally:
        vtk.vtkObject.SetGlobalWarningDisplay(warnings)
        vtk.vtkLogger.SetStderrVerbosity(verbosity)
    if not isinstance(poly, pyvista.PolyData):
        raise _malformed(path, f"holds a VTK {type(poly).__name__}, not PolyData (a surface)",
                         "mesh file")
    if poly.n_points == 0:
        raise _malformed(path, "holds no points (not a readable VTK PolyData file?)", "mesh file")
    if poly.n_strips:
        poly = poly.triangulate()
    mesh = from_pyvista(poly)
    data = dict(mesh.point_data)
    band = data.pop("band").astype(np.int8) if "band" in data else None
    loops = [line[:-1] if len(line) > 2 and line[0] == line[-1] else line
             for line in mesh.lines]
    faces = _faces_from_lists(mesh.polygons, len(mesh.vertices), path)
    return MeshSurface(mesh.vertices, faces, loops=loops, normals=mesh.normals,
                       vertex_data=data, vertex_band=band)


def write_vtp(mesh, path):
    from rqs.objects.formats import write_vtp as write

    write(path, mesh.vertices, mesh.faces, mesh.normals, _point_data(mesh), _closed(mesh.loops))


def write_vtk(mesh, path):
    from rqs.objects.formats import write_vtk as write

    write(path, mesh.vertices, mesh.faces, mesh.normals, _point_data(mesh), _closed(mesh.loops))


def _closed(loops):
    return [np.append(loop, loop[0]) for loop in loops]


# ---------------------------------------------------------------- OBJ

def write_obj(mesh, path):
    lines = ["# written by rqs"]
    lines += [f"v {x!r} {y!r} {z!r}" for x, y, z in mesh.vertices.tolist()]
    if mesh.normals is not None:
        lines += [f"vn {x!r} {y!r} {z!r}" for x, y, z in mesh.normals.tolist()]
        lines += ["f " + " ".join(f"{i + 1}//{i + 1}" for i in face) for face in mesh.faces.tolist()]
    else:
        lines += ["f " + " ".join(str(i + 1) for i in face) for face in mesh.faces.tolist()]
    for loop in mesh.loops:
        idx = [str(i + 1) for i in loop.tolist()]
        lines.append("l " + " ".join(idx + idx[:1]))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_obj(path):
    vertices, normals, faces, loops = [], [], [], []
    with open(path, "r", errors="replace") as f:
        for number, line in enumerate(f, 1):
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            try:
                if words[0] == "v":
                    vertices.append([float(w) for w in words[1:4]])
                    if len(vertices[-1]) != 3:
                        raise ValueError("a vertex needs 3 coordinates")
                elif words[0] == "vn":
                    normals.append([float(w) for w in words[1:4]])
                elif words[0] in ("f", "l"):
                    idx = []
                    for w in words[1:]:
                        i = int(w.split("/")[0])
                        idx.append(i - 1 if i > 0 else len(vertices) + i)
                    if words[0] == "f":
                        faces.append(idx)
                    else:
                        if len(idx) > 1 and idx[0] == idx[-1]:
                            idx = idx[:-1]
                        loops.append(np.array(idx, dtype=np.int64))
            except ValueError as err:
                raise _malformed(path, f"line {number}: {err}", "OBJ file") from None
    n = len(vertices)
    faces = _faces_from_lists(faces, n, path)
    for loop in loops:
        if loop.size and (loop.min() < 0 or loop.max() >= n):
            raise _malformed(path, f"has a line index outside its {n} vertices", "OBJ file")
    vn = np.array(normals, dtype=np.float64) if normals and len(normals) == n else None
    return MeshSurface(np.array(vertices, dtype=np.float64).reshape(-1, 3), faces,
                       loops=loops, normals=vn)


# ---------------------------------------------------------------- STL

STL_RECORD = np.dtype([("normal", "<f4", (3,)), ("v", "<f4", (3, 3)), ("attr", "<u2")])


def write_stl(mesh, path):
    tri = mesh.triangles()
    v = mesh.vertices[tri]  # (T, 3, 3)
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    length = np.linalg.norm(n, axis=1)
    n = np.divide(n, length[:, None], out=np.zeros_like(n), where=length[:, None] > 0)
    records = np.zeros(len(tri), dtype=STL_RECORD)
    records["normal"] = n
    records["v"] = v
    with open(path, "wb") as f:
        f.write(b"binary STL written by rqs".ljust(80, b" "))
        f.write(struct.pack("<I", len(tri)))
        f.write(records.tobytes())


def read_stl(path):
    with open(path, "rb") as f:
        blob = f.read()
    if len(blob) >= 84:
        count = struct.unpack("<I", blob[80:84])[0]
        if len(blob) == 84 + 50 * count:
            records = np.frombuffer(blob, dtype=STL_RECORD, count=count, offset=84)
            return _merged(records["v"].astype(np.float64).reshape(-1, 3))
    text = blob.decode("ascii", errors="replace")
    if not text.lstrip().startswith("solid"):
        raise _malformed(path, "is neither binary STL (size 84 + 50·count) nor ASCII STL", "STL file")
    coords = []
    for line in text.splitlines():
        words = line.split()
        if words and words[0] == "vertex":
            try:
                if len(words) != 4:
                    raise ValueError
                coords.append([float(w) for w in words[1:4]])
            except ValueError:
                raise _malformed(path, f"has a malformed vertex line: {line.strip()}",
                                 "STL file") from None
    lines = text.split()
    if "endsolid" not in lines:
        raise _malformed(path, 'is truncated: it has no "endsolid" line', "STL file")
    if len(coords) % 3:
        raise _malformed(path, f"has {len(coords)} vertices, not a multiple of 3", "STL file")
    return _merged(np.array(coords, dtype=np.float64).reshape(-1, 3))


def _merged(corners):
    """Triangles (3 corners each) with exactly equal corners merged into shared vertices."""
    if len(corners) == 0:
        return MeshSurface(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))
    vertices, inverse = np.unique(corners, axis=0, return_inverse=True)
    return MeshSurface(vertices, inverse.reshape(-1, 3).astype(np.int64))
