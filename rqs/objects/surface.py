"""Surface objects (Appendix C.2.3): polygonal meshes and spline surfaces.

A surface remembers the volume and the threshold band it was reconstructed
from (design note 7), so the metrics can recover the isovalue τ.  The shell's
widget subcommands over these classes are in rqs.modules.widgets_surface.
"""

import numpy as np

from rqs.errors import InputError
from rqs.objects.base import RQSObject

# Eq. 3.11: the uniform cubic B-spline basis (around a contour, parameter u).
BSPLINE_BASIS = np.array(
    [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]], dtype=float
) / 6.0

# Eq. 3.10: the Catmull-Rom basis (between slices, parameter v).
CATMULL_ROM_BASIS = np.array(
    [[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]], dtype=float
) / 2.0


class SourceRecord:
    """A snapshot of a surface's source volume: dtype, world, scale, data range.

    `to_function_units` converts the surface's band levels exactly as the
    volume did when the surface was made (design note 6).
    """

    def __init__(self, volume):
        import warnings

        self.dtype = getattr(volume, "dtype", None)
        self.scale = getattr(volume, "scale", None)
        world = getattr(volume, "world", None)
        self.world = None if world is None else np.array(world, dtype=np.float64)
        self.data_range = None
        data = getattr(volume, "data", None)
        if data is not None and data.size:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN data
                lo, hi = float(np.nanmin(data)), float(np.nanmax(data))
            if not (np.isnan(lo) or np.isnan(hi)):
                self.data_range = (lo, hi)

    def to_function_units(self, level):
        if self.scale is None:
            return level
        fmin, fmax = self.scale
        return fmin + float(level) / 255.0 * (fmax - fmin)


def area_weighted_normals(vertices, faces):
    """Unit vertex normals: the sum of the cross products of the faces around each vertex.

    A face's cross product is twice its area times its unit normal, so the
    sum weights each face by its area; polygons are fanned into triangles.  A
    vertex in no face (or only in degenerate ones) gets (0, 0, 0).
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    out = np.zeros_like(vertices)
    for k in range(1, faces.shape[1] - 1 if faces.size else 1):
        tri = faces[:, [0, k, k + 1]]
        v = vertices[tri]
        cross = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
        for corner in range(3):
            np.add.at(out, tri[:, corner], cross)
    length = np.linalg.norm(out, axis=1)
    length[length == 0] = 1.0
    return out / length[:, None]


class Surface(RQSObject):
    kind = "surface"
    name = "surface"

    def __init__(self, low=None, high=None, volume=None):
        self.low = low
        self.high = high
        self.volume = volume
        # What the metrics need of the volume, as it was when the surface was
        # made: clearing or re-creating the volume later must not change them.
        self.source = SourceRecord(volume) if volume is not None else None


class MeshSurface(Surface):
    """A polygonal mesh: triangles or quadrilaterals, or closed line loops.

    vertices  (N, 3) float64 world coordinates
    faces     (M, k) int64 vertex indices, k = 3 or 4, counter-clockwise seen
              from outside the band (the surface normal points out)
    loops     list of int arrays, closed polylines (rawcon's contours)
    normals   (N, 3) unit vertex normals, or None
    vertex_data  per-vertex arrays by name (e.g. the error of pdpImage)
    vertex_band  (N,) int8: 0 if the vertex was interpolated to the low end
              of the band, 1 if to the high end; None if not known
    """

    name = "mesh"

    def __init__(self, vertices, faces=None, loops=None, normals=None,
                 vertex_data=None, vertex_band=None, low=None, high=None, volume=None):
        super().__init__(low, high, volume)
        self.vertices = np.ascontiguousarray(vertices, dtype=np.float64).reshape(-1, 3)
        if faces is None:
            faces = np.zeros((0, 3), dtype=np.int64)
        faces = np.asarray(faces, dtype=np.int64)
        self.faces = faces.reshape(-1, faces.shape[1] if faces.ndim == 2 else 3)
        self.loops = [np.asarray(loop, dtype=np.int64) for loop in (loops or [])]
        self.normals = None if normals is None else np.asarray(normals, dtype=np.float64)
        self.vertex_data = dict(vertex_data or {})
        self.vertex_band = None if vertex_band is None else np.asarray(vertex_band, dtype=np.int8)

    def vertex_normals(self):
        """The mesh's normals, or area-weighted face normals where it has none (issue 12)."""
        if self.normals is not None and self.normals.shape == self.vertices.shape:
            return self.normals
        return area_weighted_normals(self.vertices, self.faces)

    @property
    def polygon_count(self):
        return len(self.faces) + len(self.loops)

    def triangles(self):
        """(T, 3) triangles; each quad (a, b, c, d) splits into (a, b, c), (a, c, d)."""
        if self.faces.shape[1] == 3:
            return self.faces
        quads = self.faces
        return np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]]).reshape(-1, 3)

    def triangle_areas(self):
        tri = self.triangles()
        v = self.vertices
        cross = np.cross(v[tri[:, 1]] - v[tri[:, 0]], v[tri[:, 2]] - v[tri[:, 0]])
        return 0.5 * np.linalg.norm(cross, axis=1)

    def area(self):
        return float(self.triangle_areas().sum())

    def enclosed_volume(self):
        """Signed volume by the divergence theorem: Σ (v0 · (v1 × v2)) / 6."""
        tri = self.triangles()
        v = self.vertices
        return float(np.einsum("ij,ij->i", v[tri[:, 0]], np.cross(v[tri[:, 1]], v[tri[:, 2]])).sum() / 6.0)

    def boundary_edge_count(self):
        """Edges used by exactly one polygon (0 for a closed surface)."""
        faces = self.faces
        if len(faces) == 0:
            return 0
        edges = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2)
        edges.sort(axis=1)
        # Each edge as one integer, sorted: runs of equal keys are the edge's uses
        # (np.unique on rows compares them as bytes, several times slower).
        keys = edges[:, 0] * (int(edges[:, 1].max()) + 1) + edges[:, 1]
        keys.sort()
        runs = np.diff(np.flatnonzero(np.r_[True, keys[1:] != keys[:-1], True]))
        return int((runs == 1).sum())

    def bounds(self):
        """(min xyz, max xyz) of the vertices; zeros for an empty mesh."""
        if len(self.vertices) == 0:
            return np.zeros(3), np.zeros(3)
        return self.vertices.min(axis=0), self.vertices.max(axis=0)

    def __repr__(self):
        loops = f", {len(self.loops)} loops" if self.loops else ""   # rawcon's contours
        return f"<MeshSurface {len(self.vertices)} vertices, {len(self.faces)} polygons{loops}>"


class SplineSurface(Surface):
    """Bicubic patches of 4×4 control points (Eq. 3.9–3.11).

    patches  (P, 4, 4, 3): patches[p, m, n] is control point P_{i+m-1, j+n-1},
             m along u (around the contour, B-spline basis Ψ),
             n along v (between slices, Catmull-Rom basis Φ).
    """

    name = "spline"

    def __init__(self, patches, basis_u=BSPLINE_BASIS, basis_v=CATMULL_ROM_BASIS,
                 low=None, high=None, volume=None):
        super().__init__(low, high, volume)
        self.patches = np.asarray(patches, dtype=np.float64).reshape(-1, 4, 4, 3)
        self.basis_u = np.asarray(basis_u, dtype=np.float64)
        self.basis_v = np.asarray(basis_v, dtype=np.float64)

    @property
    def npatches(self):
        return len(self.patches)

    def __repr__(self):
        return f"<SplineSurface {self.npatches} patches>"

    @staticmethod
    def _weights(basis, t):
        """Basis weights [t³ t² t 1]·M and their derivative [3t² 2t 1 0]·M, each (N, 4)."""
        t = np.asarray(t, dtype=np.float64)
        one, zero = np.ones_like(t), np.zeros_like(t)
        powers = np.stack([t**3, t**2, t, one], axis=1)
        dpowers = np.stack([3 * t**2, 2 * t, one, zero], axis=1)
        return powers @ basis, dpowers @ basis

    def evaluate(self, patch, u, v):
        """Points I(u, v) and partials ∂I/∂u, ∂I/∂v on the given patches, each (N, 3)."""
        patch = np.asarray(patch, dtype=np.int64)
        wu, dwu = self._weights(self.basis_u, u)
        wv, dwv = self._weights(self.basis_v, v)
        ctrl = self.patches.reshape(-1, 4, 12)[patch]  # (N, 4 along u, 4·3)
        # Σ over m once for Ψ and Ψ' (one batched product), then over n for Φ and Φ'.
        along_u = np.matmul(np.stack([wu, dwu], axis=1), ctrl).reshape(-1, 2, 4, 3)
        points = np.einsum("nk,nkc->nc", wv, along_u[:, 0])
        du = np.einsum("nk,nkc->nc", wv, along_u[:, 1])
        dv = np.einsum("nk,nkc->nc", dwv, along_u[:, 0])
        return points, du, dv

    def evaluate_grid(self, first, last, u, v):
        """Points and partials of patches first..last-1 at every (u[a], v[b]), each
        (P, len(u)·len(v), 3), row a·len(v) + b: the tensor form of `evaluate` for the
        quadrature and extent grids, two small matrix products per patch."""
        wu, dwu = self._weights(self.basis_u, u)  # (A, 4)
        wv, dwv = self._weights(self.basis_v, v)  # (B, 4)
        ctrl = self.patches[first:last]  # (P, 4 along u, 4 along v, 3)
        count, nu, nv = len(ctrl), len(wu), len(wv)
        along_v = np.matmul(wv, ctrl).reshape(count, 4, nv * 3)  # Σ over n, for Φ
        along_dv = np.matmul(dwv, ctrl).reshape(count, 4, nv * 3)  # and Φ'
        shape = (count, nu * nv, 3)
        return (np.matmul(wu, along_v).reshape(shape), np.matmul(dwu, along_v).reshape(shape),
                np.matmul(wu, along_dv).reshape(shape))

    def check_patch(self, patch):
        """The patch index as an int; an index outside 0..npatches-1 is an error."""
        if not 0 <= patch < self.npatches:
            if self.npatches == 0:
                raise InputError(f"patch {patch} does not exist: the spline has no patches")
            patches = "1 patch (0)" if self.npatches == 1 else \
                f"{self.npatches} patches (0..{self.npatches - 1})"
            raise InputError(f"patch {patch} does not exist: the spline has {patches}")
        return int(patch)

    def patch_mesh(self, patch, ucurves=10, vcurves=10):
        """A (ucurves × vcurves)-quad mesh of one patch: vertices I(u, v) on the uniform
        (ucurves+1) × (vcurves+1) parameter grid, normals ∂I/∂u × ∂I/∂v normalised."""
        patch = self.check_patch(patch)
        u = np.linspace(0.0, 1.0, ucurves + 1)
        v = np.linspace(0.0, 1.0, vcurves + 1)
        vv, uu = np.meshgrid(v, u, indexing="ij")  # row = v step, column = u step
        uu, vv = uu.ravel(), vv.ravel()
        points, du, dv = self.evaluate(np.full(len(uu), patch), uu, vv)
        normals = np.cross(du, dv)
        length = np.linalg.norm(normals, axis=1)
        normals = np.divide(normals, length[:, None], out=np.zeros_like(normals),
                            where=length[:, None] > 0)
        cols = ucurves + 1
        j, i = np.meshgrid(np.arange(vcurves), np.arange(ucurves), indexing="ij")
        a = (j * cols + i).ravel()
        # Counter-clockwise in (u, v), so the face normal is ∂I/∂u × ∂I/∂v.
        faces = np.stack([a, a + 1, a + 1 + cols, a + cols], axis=1)
        return MeshSurface(points, faces, normals=normals, low=self.low, high=self.high,
                           volume=self.volume)

    def control_mesh(self, patch):
        """The 4×4 control polygon of one patch as a mesh of 16 vertices and 9 quads."""
        ctrl = self.patches[self.check_patch(patch)].reshape(16, 3)  # index m*4 + n
        m, n = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
        a = (m * 4 + n).ravel()
        faces = np.stack([a, a + 4, a + 5, a + 1], axis=1)
        return MeshSurface(ctrl, faces, normals=area_weighted_normals(ctrl, faces), low=self.low,
                           high=self.high, volume=self.volume)
