"""NIfTI-1 and NIfTI-2 volumes (.nii, .nii.gz, .hdr/.img pairs) through nibabel.

Read: the voxel-to-world affine is the header's sform, or its qform when the sform
code is 0 (nibabel's choice, as in every NIfTI tool); world coordinates are RAS in
the header's length unit. With neither code set the grid is pixdim-spaced from 0.
Scaling (scl_slope, scl_inter) is applied; unscaled integer data stay integers.

Write: a NIfTI-1 (or, for a .nii name with data too large for it, NIfTI-2) file
whose sform and qform both give the world box, so Slicer, ITK-SNAP and FSL place
it where rqs had it.
"""

import gzip
import os

import numpy as np

from rqs.errors import FileFormatError
from rqs.objects.formats.atomic import atomic_path
from rqs.objects.formats.extras import require
from rqs.objects.formats.fileerrors import check_dtype, check_file, reading
from rqs.objects.formats.orient import axis_aligned, frame_index
from rqs.objects.formats.volumedata import VolumeData

_UNITS = {'mm': 'mm', 'meter': 'm', 'micron': 'um', 'unknown': ''}
_SPACE_TO_RAS = {'RAS': (1, 1, 1), 'LPS': (-1, -1, 1), '': (1, 1, 1)}


def read_nifti(path, frame=None, resample=False):
    """Read a NIfTI volume; a 4-D file needs `frame`; an oblique one `resample=True`."""
    nib = require('nibabel', 'reading NIfTI files')
    path = str(path)
    check_file(path)
    with reading(path, 'NIfTI'):
        _check_magic(path)
        image = nib.load(path)
        header = image.header
        if not isinstance(image, (nib.Nifti1Image, nib.Nifti2Image, nib.Nifti1Pair,
                                  nib.Nifti2Pair)):
            raise FileFormatError(path, f'is a {type(image).__name__}, not a NIfTI file')
        check_dtype(path, image.get_data_dtype())
        _check_size(path, image)
        index = frame_index(path, image.shape, frame)
        data = np.asanyarray(image.dataobj[index])
    sform, qform = int(header['sform_code']), int(header['qform_code'])
    if sform or qform:
        affine, space = image.affine, 'RAS'
    else:
        affine, space = np.diag(list(header.get_zooms()[:3]) + [1.0]), ''
    data, spacing, origin, extra = axis_aligned(path, data, affine, resample)
    slope, inter = image.dataobj.slope, image.dataobj.inter
    meta = {'format': 'nifti', 'datatype': str(image.get_data_dtype()),
            'scl_slope': float(slope), 'scl_inter': float(inter),
            'affine': np.asarray(image.affine).tolist(), 'sform_code': sform,
            'qform_code': qform, 'frame': frame, **extra}
    units = _UNITS.get(header.get_xyzt_units()[0], '')
    return VolumeData(data, spacing, origin, units, space, path, meta)


def _check_magic(path):
    """Refuse a .nii(.gz) whose header is not NIfTI's, in words nibabel does not give."""
    if not path.lower().endswith(('.nii', '.nii.gz')):
        return
    opener = gzip.open if path.lower().endswith('.gz') else open
    with opener(path, 'rb') as f:
        head = f.read(540)
    size = int.from_bytes(head[:4], 'little') if len(head) >= 4 else 0
    if size not in (348, 540):
        size = int.from_bytes(head[:4], 'big')
    magic = head[344:348] if size == 348 else head[4:8]
    if size not in (348, 540) or len(head) < size or magic not in (b'n+1\0', b'n+2\0'):
        raise FileFormatError(path, f'wrong magic: not a NIfTI-1 (348-byte header, magic "n+1") '
                                    f'or NIfTI-2 (540 bytes, "n+2") single file; it starts '
                                    f'{head[:8]!r}')


def _check_size(path, image):
    """An uncompressed single file must hold all the samples its header promises."""
    if not path.lower().endswith('.nii'):
        return
    dtype = image.get_data_dtype()
    offset = int(image.dataobj.offset)
    need = offset + int(np.prod(image.shape)) * dtype.itemsize
    have = os.path.getsize(path)
    if have < need:
        dims = 'x'.join(str(n) for n in image.shape)
        raise FileFormatError(path, f'header and data sizes disagree: the header\'s {dims} '
                                    f'{dtype.name} samples need {need} bytes (from offset '
                                    f'{offset}), the file has {have}')


def write_nifti(path, data, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), units='mm',
                space='RAS', scaling=None):
    """Write `data` [z][y][x] with `spacing`/`origin` in (z, y, x) order to `path`.

    `space` is the frame the coordinates are in ('RAS', 'LPS' or '' for RAS);
    NIfTI stores RAS, so LPS coordinates are turned round. `scaling` (slope,
    intercept) maps stored values to real ones (scl_slope, scl_inter).
    """
    nib = require('nibabel', 'writing NIfTI files')
    data = np.asarray(data)
    if data.ndim != 3:
        raise FileFormatError(path, f'cannot write {data.ndim}-D data as a volume')
    check_dtype(path, data.dtype)
    affine = nifti_affine(spacing, origin, space)
    kind = nib.Nifti2Image if max(data.shape) > 32767 else nib.Nifti1Image
    image = kind(np.transpose(data, (2, 1, 0)), affine)
    image.header.set_xyzt_units(xyz={v: k for k, v in _UNITS.items()}.get(units, 'unknown'))
    if scaling is not None:
        image.header.set_slope_inter(*scaling)
    image.set_sform(affine, code='scanner')
    image.set_qform(affine, code='scanner')
    with atomic_path(path) as tmp:
        nib.save(image, tmp)


def nifti_affine(spacing, origin, space='RAS'):
    """The voxel (i, j, k) -> RAS world affine of an axis-aligned [z][y][x] grid."""
    flip = np.array(_SPACE_TO_RAS[space], dtype=np.float64)
    affine = np.eye(4)
    affine[:3, :3] = np.diag(flip * np.asarray(spacing, dtype=np.float64)[::-1])
    affine[:3, 3] = flip * np.asarray(origin, dtype=np.float64)[::-1]
    return affine
