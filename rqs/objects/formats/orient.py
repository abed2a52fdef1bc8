"""From a header's voxel-to-world affine to rqs's axis-aligned [z][y][x] grid.

rqs grids are rectilinear and axis-aligned with positive spacing (design note 5).
A file whose voxel axes run along the world axes — in any order, either direction,
as NIfTI's radiological flips and DICOM's slice orders do — becomes such a grid
exactly, by transposing and flipping array axes. An oblique file (voxel axes at an
angle to the world axes) is refused with its affine shown, unless the caller asks
to resample it by trilinear interpolation onto the axis-aligned grid that covers it.
"""

import numpy as np

from rqs.errors import FileFormatError

_ALIGNED_TOL = 1e-5   # float32 headers (NIfTI's quaternion) carry ~1e-7 of rotation noise


def frame_index(path, shape, frame):
    """The index that takes the 3-D volume out of data of `shape`: all of a 3-D
    file, frame `frame` of a 4-D one (trailing axes of length 1 are dropped)."""
    shape = tuple(int(n) for n in shape)
    ndim = len(shape)
    while ndim > 3 and shape[ndim - 1] == 1 and not (ndim == 4 and frame is not None):
        ndim -= 1
    tail = (0,) * (len(shape) - ndim)
    if ndim < 3:
        raise FileFormatError(path, f'is {ndim}-D ({_dims(shape)}); an rqs volume needs 3-D data')
    if ndim > 4:
        raise FileFormatError(path, f'is {ndim}-D ({_dims(shape)}); '
                                    f'rqs reads 3-D volumes and frames of 4-D ones')
    if ndim == 3:
        if frame not in (None, 0):
            raise FileFormatError(path, f'is 3-D and has no frame {frame}')
        return (slice(None),) * 3 + tail
    count = shape[3]
    if frame is None:
        raise FileFormatError(path, f'is 4-D with {count} frames ({_dims(shape)}): '
                                    f'choose one with frame=N (-frame N), N in 0..{count - 1}')
    if not 0 <= frame < count:
        raise FileFormatError(path, f'has frames 0..{count - 1}, not {frame}')
    return (slice(None),) * 3 + (frame,) + tail


def _dims(shape):
    return ' x '.join(str(int(n)) for n in shape)


def axis_aligned(path, data_ijk, affine, resample=False):
    """Return (data [z][y][x], spacing (dz, dy, dx), origin (z0, y0, x0), meta).

    `data_ijk` is indexed by voxel index (i, j, k), and `affine` (4x4) maps
    (i, j, k, 1) to world (x, y, z, 1), as in NIfTI and DICOM.
    """
    affine = np.asarray(affine, dtype=np.float64)
    matrix, offset = affine[:3, :3], affine[:3, 3]
    steps = np.linalg.norm(matrix, axis=0)
    if not (np.isfinite(affine).all() and (steps > 0).all()) or abs(np.linalg.det(matrix)) == 0:
        raise FileFormatError(path, f'has a degenerate voxel-to-world affine\n{_show(affine)}')
    directions = matrix / steps
    world_axis = np.argmax(np.abs(directions), axis=0)      # the world axis each voxel axis follows
    permutation = sorted(set(world_axis.tolist())) == [0, 1, 2]
    off_axis = np.abs(directions).copy()
    off_axis[world_axis, range(3)] = 0
    if permutation and off_axis.max() <= _ALIGNED_TOL:
        return _reorder(data_ijk, matrix, offset, world_axis) + ({},)
    if not resample:
        raise FileFormatError(path, 'has an oblique orientation (its voxel axes are not along the '
                                    f'world axes); its voxel-to-world affine is\n{_show(affine)}\n'
                                    'rqs grids are axis-aligned: ask to resample onto the '
                                    'axis-aligned grid (resample=True, -resample)')
    spacing_xyz = (np.array([steps[list(world_axis).index(a)] for a in range(3)])
                   if permutation else np.full(3, steps.min()))
    data, spacing, origin = _resample(data_ijk, affine, spacing_xyz)
    return data, spacing, origin, {'resampled': True}


def _show(affine):
    return '\n'.join('  ' + ' '.join(f'{v:12.6g}' for v in row) for row in affine)


def _reorder(data_ijk, matrix, offset, world_axis):
    order = [int(np.where(world_axis == a)[0][0]) for a in range(3)]   # voxel axis of x, y, z
    data_xyz = np.transpose(data_ijk, order)
    spacing, origin = [], []
    for a, j in enumerate(order):
        step = matrix[a, j]
        n = data_ijk.shape[j]
        if step < 0:
            data_xyz = np.flip(data_xyz, axis=a)
            origin.append(offset[a] + step * (n - 1))
        else:
            origin.append(offset[a])
        spacing.append(abs(step))
    data = np.ascontiguousarray(np.transpose(data_xyz, (2, 1, 0)))
    return native(data), _floats(spacing[::-1]), _floats(origin[::-1])


def native(data):
    """`data` in the machine's byte order (the kernels expect it)."""
    return data.astype(data.dtype.newbyteorder('='), copy=False)


def _floats(values):
    return tuple(float(v) for v in values)


def _resample(data_ijk, affine, spacing_xyz):
    """Trilinear samples of the oblique volume on the axis-aligned grid covering it."""
    from scipy import ndimage

    shape = np.array(data_ijk.shape[:3])
    corners = np.array([[i, j, k, 1] for i in (0, shape[0] - 1) for j in (0, shape[1] - 1)
                        for k in (0, shape[2] - 1)], dtype=np.float64)
    world = corners @ affine.T
    lo, hi = world[:, :3].min(axis=0), world[:, :3].max(axis=0)
    counts = np.floor((hi - lo) / spacing_xyz + 1e-9).astype(int) + 1
    inverse = np.linalg.inv(affine)
    source = np.asarray(data_ijk, dtype=np.float64)
    fill = float(source.min())        # background outside the scanned box
    out = np.empty(counts[::-1], dtype=np.float64)
    ys, xs = np.meshgrid(lo[1] + spacing_xyz[1] * np.arange(counts[1]),
                         lo[0] + spacing_xyz[0] * np.arange(counts[0]), indexing='ij')
    for z in range(counts[2]):        # one slab at a time keeps the coordinates small
        points = np.stack([xs, ys, np.full_like(xs, lo[2] + spacing_xyz[2] * z), np.ones_like(xs)])
        ijk = np.tensordot(inverse[:3], points, axes=1)
        out[z] = ndimage.map_coordinates(source, ijk, order=1, mode='constant', cval=fill)
    return out, _floats(spacing_xyz[::-1]), _floats(lo[::-1])
