"""Standard file formats in and out, Tcl-free (issue 14; design note 17).

Volumes in (each returns a VolumeData: [z][y][x] data, spacing and origin in
array-axis order (z, y, x), units, world frame, path, header facts):

    read_volume(path, fmt=None, **options)   by extension, or fmt=
        nifti  .nii .nii.gz .hdr .img (nibabel)   frame=, resample=
        nrrd   .nrrd .nhdr (pynrrd)               frame=, resample=
        dicom  a directory of slices (pydicom)    series=, resample=
        tiff   .tif .tiff (tifffile)              frame=
        raw    any name: shape=, dtype=, byteorder=, offset=, spacing=, origin=, mmap=

Volumes out: write_volume(path, data, spacing, origin, units, space, fmt=None)
to .nii/.nii.gz or .nrrd. Meshes out (plain arrays: vertices, faces, normals,
dict of per-vertex arrays): write_ply (MeshLab's quality and colours), write_vtp
and write_vtk (ParaView's named point data); to_/from_trimesh, to_/from_pyvista.

Every write goes through atomic.atomic_path/atomic_write. The optional libraries
are imported on first use; a missing one is a MissingExtraError naming the extra.
"""

import os

from rqs.errors import FileFormatError, InputError
from rqs.objects.fileio import file_name
from rqs.objects.formats.atomic import atomic_path, atomic_write
from rqs.objects.formats.dicom import read_dicom
from rqs.objects.formats.fileerrors import check_file
from rqs.objects.formats.meshdata import MeshData, mesh_data
from rqs.objects.formats.meshlibs import from_pyvista, from_trimesh, to_pyvista, to_trimesh
from rqs.objects.formats.nifti import read_nifti, write_nifti
from rqs.objects.formats.nrrd import read_nrrd, write_nrrd
from rqs.objects.formats.ply import write_ply
from rqs.objects.formats.raw import RAW_TYPES, read_raw
from rqs.objects.formats.tiff import read_tiff
from rqs.objects.formats.volumedata import VolumeData
from rqs.objects.formats.vtk import write_vtk, write_vtp

VOLUME_READERS = {'nifti': read_nifti, 'nrrd': read_nrrd, 'dicom': read_dicom,
                  'tiff': read_tiff, 'raw': read_raw}
VOLUME_WRITERS = {'nifti': write_nifti, 'nrrd': write_nrrd}
_EXTENSIONS = (('.nii.gz', 'nifti'), ('.nii', 'nifti'), ('.hdr', 'nifti'), ('.img', 'nifti'),
               ('.img.gz', 'nifti'), ('.nrrd', 'nrrd'), ('.nhdr', 'nrrd'), ('.tif', 'tiff'),
               ('.tiff', 'tiff'))


def volume_format(path, fmt=None, writing=False):
    """The format `fmt` names, or the one `path`'s extension (or a directory) implies."""
    known = VOLUME_WRITERS if writing else VOLUME_READERS
    path = file_name(path, "volume file")
    if fmt is not None:
        if fmt not in known:
            raise InputError(f'unknown volume format "{fmt}": must be {", ".join(known)}')
        return fmt
    if not writing and os.path.isdir(path):
        return 'dicom'
    name = str(path).lower()
    for ending, kind in _EXTENSIONS:
        if name.endswith(ending) and kind in known:
            return kind
    if not writing and not os.path.exists(path):
        check_file(path)        # no such file: say that, not that its name has no format
    if not writing and _one_dicom_file(path):
        raise FileFormatError(path, 'is one DICOM file (a slice): a DICOM series is read from '
                                    f'its directory, "{os.path.dirname(path) or "."}"')
    endings = ', '.join(e for e, k in _EXTENSIONS if k in known)
    raise FileFormatError(path, f'cannot tell the volume format from the name: use {endings}'
                                + ('' if writing else ', a DICOM directory, or name the format '
                                   '(raw files need their shape and type)'))


def _one_dicom_file(path):
    """A DICOM file by its name or its preamble ("DICM" at byte 128): users pick a
    slice of the series they mean."""
    if not os.path.isfile(path):
        return False
    if str(path).lower().endswith(('.dcm', '.dicom', '.ima')):
        return True
    try:
        with open(path, 'rb') as f:
            return f.read(132)[128:] == b'DICM'
    except (OSError, ValueError):
        return False     # unreadable: the reader's own error says why


def read_volume(path, fmt=None, **options):
    """Read a volume file into a VolumeData (see the module docstring for options)."""
    return VOLUME_READERS[volume_format(path, fmt)](path, **options)


def write_volume(path, data, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), units='mm',
                 space='RAS', fmt=None, scaling=None):
    """Write `data` [z][y][x] with spacing/origin (z, y, x) as NIfTI or NRRD; `scaling`
    (slope, intercept) turns stored values into real ones."""
    VOLUME_WRITERS[volume_format(path, fmt, writing=True)](path, data, spacing, origin, units,
                                                           space, scaling)


__all__ = ['VolumeData', 'MeshData', 'mesh_data', 'read_volume', 'write_volume', 'volume_format',
           'read_nifti', 'read_nrrd', 'read_dicom', 'read_tiff', 'read_raw', 'RAW_TYPES',
           'write_nifti', 'write_nrrd', 'write_ply', 'write_vtp', 'write_vtk', 'to_trimesh',
           'from_trimesh', 'to_pyvista', 'from_pyvista', 'atomic_path', 'atomic_write']
