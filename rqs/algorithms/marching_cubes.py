"""Marching cubes (Lorensen and Cline; Sec. 3.1).

A grid node is inside when low <= v <= high (design note 7; NaN is
outside).  Each cell is classified by the bitcode of its inside corners
(Sec. 3.1.1, table in rqs.algorithms.mc_tables) and triangulated; each
crossed edge Va-Vb gets one vertex by Eq. 3.1,

    P = (1 - t) Va + t Vb,    t = (τ - F(Va)) / (F(Vb) - F(Va)),

with τ the band end the edge crosses (high where the outside end is above
the band, low where it is below), shared by every triangle that uses that
edge.  Triangles face outward, from inside the band to outside; each vertex
records which band end it was interpolated to (vertex_band), and its normal
is the grey-level gradient (central differences at the nodes, interpolated
with the same t) pointing outward.

A band that no node satisfies, or that every node satisfies, gives an empty
surface.  The kernel (rqs.algorithms._mc_kernel) works on whole slabs with
numpy.
"""

from rqs.algorithms.threshold import (
    DEFAULT_HIGH,
    DEFAULT_LOW,
    band_ends,
    check_band,
    check_progress,
    grid_arrays,
    owner,
    volume_arrays,
)


def march_array(data, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), low=DEFAULT_LOW,
                high=DEFAULT_HIGH, *, normals=True, progress=None, volume=None):
    """Marching cubes on a plain array data[z, y, x].

    Parameters
    ----------
    data : (nz, ny, nx) ndarray
        Grey levels, indexed [z, y, x] (x fastest).
    spacing : (3,) float
        (dx, dy, dz): world distance between nodes along x, y, z.  Note the
        order: x first, unlike scikit-image's array-axis order.
    origin : (3,) float
        World position (x, y, z) of node [0, 0, 0].
    low, high : float
        The band low <= v <= high, in the array's units; an inverted band
        (low > high) is empty, as is one no node satisfies (march refuses it).
    normals : bool
        Compute outward unit normals from the grey-level gradient.
    progress : callable, optional
        ``progress(done_layers, total_layers)`` after each slab (rqs.progress).
    volume : Volume, optional
        Recorded on the surface as its source (metrics convert its units).

    Returns
    -------
    MeshSurface
        Triangles in world units, band [low, high] as given.
    """
    import numpy as np

    from rqs.algorithms.native.march import marching_cubes  # C where built, else numpy
    from rqs.objects.surface import MeshSurface

    low, high = band_ends(low, high)
    check_progress(progress)
    data, spacing, origin = grid_arrays(data, spacing, origin)
    vertices, faces, nrm, band = marching_cubes(
        data, low, high, spacing, origin, normals=normals, progress=progress)
    return MeshSurface(vertices, faces, normals=nrm, vertex_band=band,
                       low=low, high=high, volume=volume)


def close_with_box(data, spacing, origin, low, high, *, normals=True, progress=None,
                   volume=None):
    """Marching cubes closed by the box's faces (march -close, design note 15).

    The grid is padded with a layer of NaN nodes (outside every band), so the
    surface closes half a cell outside the box; each vertex on an edge to the
    padding is then moved along that edge onto the box, which puts it on the
    border node itself.  The closing triangles lie in the box's faces, cover
    exactly the band's region there (the marching squares of the face's
    nodes) and share their rim vertices with the surface: the mesh is closed.
    Normals are the data's own gradient at the moved vertices.
    """
    import numpy as np

    from rqs.algorithms.normals import index_coordinates, outward_normals
    from rqs.objects.surface import area_weighted_normals

    data = np.asarray(data)
    spacing = np.asarray(spacing, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    work = np.float64 if data.dtype == np.float64 else np.float32
    padded = np.pad(data.astype(work), 1, constant_values=np.nan)
    surface = march_array(padded, spacing, origin - spacing, low, high, normals=False,
                          progress=progress, volume=volume)
    top = origin + (np.array(data.shape[::-1]) - 1) * spacing
    surface.vertices = np.clip(surface.vertices, origin, top)
    if normals:
        index = index_coordinates(surface.vertices, spacing, origin)
        surface.normals = outward_normals(data, index, spacing, surface.vertex_band,
                                          lambda: area_weighted_normals(surface.vertices,
                                                                        surface.faces))
    return surface


def march(volume, low=DEFAULT_LOW, high=DEFAULT_HIGH, *, normals=True, close=False,
          progress=None):
    """Marching-cubes isosurface of the band low <= F <= high (Sec. 3.1, Eq. 3.1).

    Each grid edge from an inside node Va to an outside node Vb gets one
    vertex P = (1 - t) Va + t Vb, t = (τ - F(Va)) / (F(Vb) - F(Va)), τ the
    band end crossed.  Triangles face out of the band.

    Parameters
    ----------
    volume : Volume or (nz, ny, nx) ndarray
        The grid: a Volume (its spacing and origin place the nodes in world
        units) or an array data[z, y, x] on unit spacing at the origin.
    low, high : float
        The band, in the volume's units (byte levels 0..255 for a byte volume).
        ±inf opens the band at that end.
    normals : bool
        Outward unit vertex normals from the central-difference gradient.
    close : bool
        Close the surface with the box's faces (close_with_box); by default
        it ends at the box.
    progress : callable, optional
        ``progress(done_layers, total_layers)`` (rqs.progress).

    Returns
    -------
    MeshSurface
        World units; empty when no node, or every node, is inside.

    Raises
    ------
    ParameterError
        A band end that is not a number, NaN, or low > high; progress not callable.
    InputError
        Not a Volume or a numeric 3-d array.
    """
    low, high = check_band(low, high)
    check_progress(progress)
    data, spacing, origin = volume_arrays(volume)
    build = close_with_box if close else march_array
    return build(data, spacing, origin, low, high, normals=normals, progress=progress,
                 volume=owner(volume))
