"""NRRD volumes (.nrrd, and .nhdr with detached data) through pynrrd.

Read: the voxel-to-world affine comes from `space directions` and `space origin`
(or, without them, `spacings` and `axis mins`); coordinates are in the header's
`space` (LPS or RAS, as Slicer writes them) and `space units`. An axis whose space
direction is `none` (a time or list axis) is the frame axis of a 4-D file.

Write: an attached, gzip-compressed .nrrd with `space`, `space directions`,
`space origin` and `space units`, so Slicer places the volume where rqs had it.
"""

import zlib

import numpy as np

from rqs.errors import FileFormatError
from rqs.objects.formats.atomic import atomic_path
from rqs.objects.formats.extras import require
from rqs.objects.formats.fileerrors import check_dtype, check_file, reading
from rqs.objects.formats.orient import axis_aligned, frame_index
from rqs.objects.formats.volumedata import VolumeData

_SPACES = {'left-posterior-superior': 'LPS', 'lps': 'LPS',
           'right-anterior-superior': 'RAS', 'ras': 'RAS'}
_SPACE_NAMES = {'LPS': 'left-posterior-superior', 'RAS': 'right-anterior-superior',
                '': 'right-anterior-superior'}


def read_nrrd(path, frame=None, resample=False):
    """Read an NRRD volume; a 4-D file needs `frame`; an oblique one `resample=True`."""
    nrrd = require('nrrd', 'reading NRRD files')
    path = str(path)
    check_file(path)
    with reading(path, 'NRRD'):
        header = nrrd.read_header(path)
        dimension = int(header['dimension'])
        spatial = _spatial_axes(header, dimension)
        if len(spatial) != 3:
            raise FileFormatError(path, f'has {len(spatial)} space axes; an rqs volume needs 3')
        if header.get('type') == 'block':
            raise FileFormatError(path, 'has samples of type block; rqs reads scalar samples')
        data = _data(nrrd, path, header)
        check_dtype(path, data.dtype)
        others = [a for a in range(dimension) if a not in spatial]
        data = np.transpose(data, spatial + others)
        data = np.asarray(data[frame_index(path, data.shape, frame)])
    affine = _affine(path, header, spatial)
    data, spacing, origin, extra = axis_aligned(path, data, affine, resample)
    units = set(header.get('space units', []))
    meta = {'format': 'nrrd', 'datatype': str(header.get('type')),
            'encoding': str(header.get('encoding')), 'affine': affine.tolist(),
            'frame': frame, **extra}
    space = _SPACES.get(str(header.get('space', '')).lower(), '')
    return VolumeData(data, spacing, origin, units.pop() if len(units) == 1 else '', space,
                      path, meta)


def _data(nrrd, path, header):
    """The samples, with pynrrd's complaints about compressed or short data made plain."""
    try:
        return nrrd.read(path, index_order='F')[0]
    except nrrd.NRRDError as err:
        if 'Size of the data' in str(err):
            problem = _compressed_problem(path, header)
            raise FileFormatError(path, problem or f'header and data sizes disagree: {err}') \
                from None
        raise
    except ValueError:
        problem = _compressed_problem(path, header)
        if problem:
            raise FileFormatError(path, problem) from None
        raise


def _compressed_problem(path, header):
    """For attached gzip data: why the stream is cut short or corrupt, or None."""
    if header.get('encoding') not in ('gzip', 'gz') or 'data file' in header \
            or 'datafile' in header:
        return None
    with open(path, 'rb') as f:
        blob = f.read()
    start = blob.find(b'\n\n')
    stream = zlib.decompressobj(16 + zlib.MAX_WBITS)
    try:
        stream.decompress(blob[start + 2:])
    except zlib.error as err:
        return f'corrupt gzip data ({err})'
    return None if stream.eof else 'truncated gzip data (the compressed stream ends early)'


def _spatial_axes(header, dimension):
    directions = header.get('space directions')
    if directions is not None:
        return [a for a in range(dimension) if np.isfinite(np.asarray(directions[a], float)).all()]
    kinds = header.get('kinds')
    if kinds is not None:
        return [a for a in range(dimension) if kinds[a] in ('domain', 'space')]
    return list(range(min(dimension, 3)))


def _affine(path, header, spatial):
    affine = np.eye(4)
    directions = header.get('space directions')
    if directions is not None:
        matrix = np.array([np.asarray(directions[a], float) for a in spatial])
        if matrix.shape[1] != 3:
            raise FileFormatError(path, f'has a {matrix.shape[1]}-D space; rqs volumes are 3-D')
        affine[:3, :3] = matrix.T
        affine[:3, 3] = np.asarray(header.get('space origin', np.zeros(3)), float)
    else:
        spacings = np.asarray(header.get('spacings', np.ones(len(spatial) + 1)), float)
        mins = np.asarray(header.get('axis mins', np.zeros(len(spatial) + 1)), float)
        affine[:3, :3] = np.diag(np.where(np.isfinite(spacings[spatial]), spacings[spatial], 1))
        affine[:3, 3] = np.where(np.isfinite(mins[spatial]), mins[spatial], 0)
    return affine


def write_nrrd(path, data, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), units='mm',
               space='RAS', scaling=None):
    """Write `data` [z][y][x] with `spacing`/`origin` in (z, y, x) order to `path`.

    NRRD has no scaling field: with `scaling` (slope, intercept) the real values
    slope * data + intercept are written, as float32.
    """
    nrrd = require('nrrd', 'writing NRRD files')
    data = np.asarray(data)
    if data.ndim != 3:
        raise FileFormatError(path, f'cannot write {data.ndim}-D data as a volume')
    check_dtype(path, data.dtype)
    if scaling is not None:
        data = (data * float(scaling[0]) + float(scaling[1])).astype(np.float32)
    if str(path).lower().endswith('.nhdr'):
        raise FileFormatError(path, 'rqs writes attached .nrrd files; use a .nrrd name')
    header = {'space': _SPACE_NAMES[space],
              'space directions': np.diag(np.asarray(spacing, float)[::-1]),
              'space origin': np.asarray(origin, float)[::-1],
              'kinds': ['domain'] * 3, 'encoding': 'gzip'}
    if units:
        header['space units'] = [units] * 3
    with atomic_path(path) as tmp:
        nrrd.write(tmp, np.ascontiguousarray(data), header, index_order='C')
