"""DICOM series (a directory of single-frame slices) through pydicom.

The slices of one series (SeriesInstanceUID; choose with `series=` when the
directory holds several) are ordered by their position along the slice normal
(ImagePositionPatient projected on the cross product of ImageOrientationPatient's
row and column directions), not by file name or InstanceNumber. The voxel-to-world
affine is built from the orientation, PixelSpacing and the first and last slice
positions, in DICOM's LPS patient frame, in mm. A gantry tilt or a rotated
acquisition is therefore an oblique affine, refused unless `resample=True`.
Slice spacing must be uniform. Rescale slope and intercept are applied; integer
results stay integers.
"""

import os

import numpy as np

from rqs.errors import FileFormatError
from rqs.objects.formats.extras import require
from rqs.objects.formats.fileerrors import check_dtype, check_file, reading
from rqs.objects.formats.orient import axis_aligned
from rqs.objects.formats.volumedata import VolumeData

_REQUIRED = ('ImagePositionPatient', 'ImageOrientationPatient', 'PixelSpacing', 'Rows', 'Columns')
_SPACING_TOL = 1e-3     # relative variation of slice spacing accepted as uniform


def read_dicom(path, series=None, resample=False):
    """Read the DICOM series in directory `path` (the one with UID `series`)."""
    pydicom = require('pydicom', 'reading DICOM series')
    path = str(path)
    check_file(path, directory=True)
    headers, skipped = _headers(pydicom, path)
    if not headers:
        raise FileFormatError(path, 'holds no DICOM image files')
    by_series = {}
    for name, ds in headers:
        by_series.setdefault(str(ds.get('SeriesInstanceUID', '')), []).append((name, ds))
    if series is None and len(by_series) > 1:
        listing = '; '.join(f'{uid} ({len(s)} slices, "{s[0][1].get("SeriesDescription", "")}")'
                            for uid, s in sorted(by_series.items()))
        raise FileFormatError(path, f'holds {len(by_series)} series: choose one with series=UID '
                                    f'(-series UID): {listing}')
    uid = series if series is not None else next(iter(by_series))
    if uid not in by_series:
        raise FileFormatError(path, f'holds no series {uid}')
    slices = _ordered(path, by_series[uid])
    data = np.stack([_pixels(name, ds).T for name, ds in slices], axis=2)   # [column][row][slice]
    affine = _affine(path, slices)
    data, spacing, origin, extra = axis_aligned(path, data, affine, resample)
    first = slices[0][1]
    meta = {'format': 'dicom', 'series': uid, 'modality': str(first.get('Modality', '')),
            'description': str(first.get('SeriesDescription', '')), 'slices': len(slices),
            'files': [os.path.basename(n) for n, _ in slices], 'skipped': skipped,
            'affine': affine.tolist(), **extra}
    return VolumeData(data, spacing, origin, 'mm', 'LPS', path, meta)


def _headers(pydicom, path):
    headers, skipped = [], []
    for entry in sorted(os.listdir(path)):
        name = os.path.join(path, entry)
        if entry.startswith('.') or not os.path.isfile(name) or entry.upper() == 'DICOMDIR':
            continue
        with reading(name, 'DICOM'):      # (an unreadable file: rqs --safe's refusal too)
            try:
                ds = pydicom.dcmread(name, stop_before_pixels=True)
            except pydicom.errors.InvalidDicomError:
                skipped.append(entry)     # not DICOM at all: a README, a thumbnail, ...
                continue
            if 'Rows' not in ds:
                skipped.append(entry)     # a DICOM file with no image (a report, a DICOMDIR)
                continue
            headers.append((name, ds))
    return headers, skipped


def _ordered(path, slices):
    for name, ds in slices:
        missing = [tag for tag in _REQUIRED if tag not in ds]
        if missing:
            raise FileFormatError(name, f'lacks {", ".join(missing)}, needed to place the slice')
        if int(ds.get('NumberOfFrames', 1) or 1) > 1:
            raise FileFormatError(name, 'is a multi-frame image; rqs reads series of '
                                        'single-frame slices')
    sizes = {(int(ds.Rows), int(ds.Columns)) for _, ds in slices}
    if len(sizes) > 1:
        raise FileFormatError(path, f'has slices of different sizes {sorted(sizes)}')
    orientation = np.asarray(slices[0][1].ImageOrientationPatient, float)
    normal = np.cross(orientation[:3], orientation[3:])
    position = {name: float(np.dot(np.asarray(ds.ImagePositionPatient, float), normal))
                for name, ds in slices}
    slices = sorted(slices, key=lambda s: position[s[0]])
    if len(slices) < 2:
        raise FileFormatError(path, 'has one slice; an rqs volume needs at least two')
    gaps = np.diff([position[name] for name, _ in slices])
    if gaps.min() <= 0:
        raise FileFormatError(path, 'has two slices at the same position')
    if gaps.max() - gaps.min() > _SPACING_TOL * gaps.mean():
        raise FileFormatError(path, f'has slice spacing that varies from {gaps.min():g} to '
                                    f'{gaps.max():g} mm; rqs grids are uniform')
    return slices


def _pixels(name, ds):
    import pydicom

    with reading(name, 'DICOM'):
        ds = pydicom.dcmread(name)
        pixels = ds.pixel_array
        check_dtype(name, pixels.dtype)
        if pixels.ndim != 2:
            raise FileFormatError(name, f'has {pixels.ndim}-D pixel data (colour?); '
                                        'rqs reads scalar slices')
    slope = float(ds.get('RescaleSlope', 1) or 1)
    intercept = float(ds.get('RescaleIntercept', 0) or 0)
    if slope == 1 and intercept == int(intercept):
        return pixels.astype(np.int32) + int(intercept) if intercept else pixels
    return pixels * slope + intercept


def _affine(path, slices):
    first, last = slices[0][1], slices[-1][1]
    orientation = np.asarray(first.ImageOrientationPatient, float)
    row_spacing, column_spacing = (float(v) for v in first.PixelSpacing)
    affine = np.eye(4)
    affine[:3, 0] = orientation[:3] * column_spacing      # along a row: the column index
    affine[:3, 1] = orientation[3:] * row_spacing         # down a column: the row index
    p0 = np.asarray(first.ImagePositionPatient, float)
    affine[:3, 2] = (np.asarray(last.ImagePositionPatient, float) - p0) / (len(slices) - 1)
    affine[:3, 3] = p0
    return affine
