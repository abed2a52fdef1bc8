"""DICOM series through pydicom: series pydicom writes (shuffled, feet-first,
sagittal, rescaled, several series), pydicom's and nibabel's own sample slices,
and every bad-file class."""

import os

import numpy as np
import pytest

from formats_helpers import assert_same_world
from rqs.errors import FileAccessError, FileFormatError
from rqs.objects.formats import read_dicom, read_volume

pydicom = pytest.importorskip('pydicom')
from pydicom.dataset import Dataset, FileMetaDataset  # noqa: E402
from pydicom.uid import ExplicitVRLittleEndian, MRImageStorage, generate_uid  # noqa: E402

RNG = np.random.default_rng(16)
AXIAL = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _slice(path, pixels, position, orientation=AXIAL, spacing=(0.8, 0.6), series='1.2.3.4',
           slope=None, intercept=None, instance=1):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = MRImageStorage
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = Dataset()
    ds.file_meta = meta
    ds.SOPClassUID, ds.SOPInstanceUID = MRImageStorage, meta.MediaStorageSOPInstanceUID
    ds.Modality, ds.SeriesInstanceUID, ds.SeriesDescription = 'MR', series, 'test'
    ds.InstanceNumber = instance
    ds.ImagePositionPatient = [float(v) for v in position]
    ds.ImageOrientationPatient = [float(v) for v in orientation]
    ds.PixelSpacing = [float(v) for v in spacing]
    ds.Rows, ds.Columns = pixels.shape
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, 'MONOCHROME2'
    ds.BitsAllocated, ds.BitsStored, ds.HighBit = 16, 16, 15
    ds.PixelRepresentation = 1 if pixels.dtype == np.int16 else 0
    if slope is not None:
        ds.RescaleSlope, ds.RescaleIntercept = slope, intercept
    ds.PixelData = pixels.tobytes()
    ds.save_as(str(path), enforce_file_format=True)


def _series(directory, volume_rcz, positions, orientation=AXIAL, spacing=(0.8, 0.6), **kw):
    """Write volume[:, :, s] (rows x columns) as slice s, file names shuffled."""
    directory.mkdir(exist_ok=True)
    names = RNG.permutation(len(positions))
    for s, position in enumerate(positions):
        _slice(directory / f'IM{names[s]:04d}', volume_rcz[:, :, s], position, orientation,
               spacing, instance=int(names[s]), **kw)
    return str(directory)


def _affine(orientation, spacing, first, step):
    """The voxel (column, row, slice) -> LPS affine, from the DICOM standard's C.7.6.2.1."""
    affine = np.eye(4)
    affine[:3, 0] = np.array(orientation[:3]) * spacing[1]
    affine[:3, 1] = np.array(orientation[3:]) * spacing[0]
    affine[:3, 2] = step
    affine[:3, 3] = first
    return affine


@pytest.mark.parametrize('step', [(0, 0, 2.5), (0, 0, -2.5)])      # head-first, feet-first
def test_axial_series_ordered_by_position_not_by_file_name(tmp_path, step):
    pixels = RNG.integers(-500, 3000, (7, 9, 5)).astype(np.int16)   # [row][column][slice]
    first = np.array([-100.0, -50.0, 20.0])
    positions = [first + s * np.array(step) for s in range(5)]
    volume = read_dicom(_series(tmp_path / 'series', pixels, positions))
    assert volume.data.shape == (5, 7, 9) and volume.data.dtype == np.int16
    assert volume.spacing == (2.5, 0.8, 0.6) and (volume.units, volume.space) == ('mm', 'LPS')
    assert_same_world(volume, pixels.transpose(1, 0, 2), _affine(AXIAL, (0.8, 0.6), first, step))


def test_sagittal_series(tmp_path):
    orientation = (0.0, 1.0, 0.0, 0.0, 0.0, -1.0)
    pixels = RNG.integers(0, 4000, (6, 8, 4)).astype(np.uint16)
    first = np.array([-30.0, -60.0, 80.0])
    positions = [first + s * np.array([1.2, 0, 0]) for s in range(4)]
    volume = read_volume(_series(tmp_path / 'sag', pixels, positions, orientation))
    assert_same_world(volume, pixels.transpose(1, 0, 2),
                      _affine(orientation, (0.8, 0.6), first, (1.2, 0, 0)))


def test_rescale_slope_and_intercept(tmp_path):
    pixels = RNG.integers(0, 4000, (4, 4, 3)).astype(np.uint16)
    positions = [(0, 0, z) for z in range(3)]
    ct = read_dicom(_series(tmp_path / 'ct', pixels, positions, slope=1, intercept=-1024))
    assert ct.data.dtype.kind == 'i'
    np.testing.assert_array_equal(ct.data, pixels.transpose(2, 0, 1).astype(int) - 1024)
    scaled = read_dicom(_series(tmp_path / 'pet', pixels, positions, slope=0.25, intercept=1.5))
    np.testing.assert_allclose(scaled.data, pixels.transpose(2, 0, 1) * 0.25 + 1.5)


def test_several_series_need_a_choice_and_other_files_are_skipped(tmp_path):
    pixels = RNG.integers(0, 100, (4, 4, 3)).astype(np.uint16)
    positions = [(0, 0, z) for z in range(3)]
    _series(tmp_path / 'd', pixels, positions, series='1.2.3.1')
    for z in range(2):
        _slice(tmp_path / 'd' / f'other{z}', pixels[:, :, z], (0, 0, z), series='1.2.3.2')
    (tmp_path / 'd' / 'README.txt').write_text('not DICOM')
    with pytest.raises(FileFormatError, match=r'holds 2 series: choose one with series=UID.*'
                                              r'1\.2\.3\.1 \(3 slices'):
        read_dicom(tmp_path / 'd')
    volume = read_dicom(tmp_path / 'd', series='1.2.3.1')
    assert volume.data.shape == (3, 4, 4) and volume.meta['skipped'] == ['README.txt']


def test_pydicoms_sample_ct_series():
    import pydicom.data

    directory = os.path.join(os.path.dirname(pydicom.data.__file__), 'test_files',
                             'dicomdirtests', '98892001', 'CT5N')
    slices = [pydicom.dcmread(os.path.join(directory, f)) for f in os.listdir(directory)]
    slices.sort(key=lambda ds: float(ds.ImagePositionPatient[2]))
    volume = read_dicom(directory)
    expected = np.stack([ds.pixel_array * float(ds.RescaleSlope) + float(ds.RescaleIntercept)
                         for ds in slices])
    np.testing.assert_array_equal(volume.data, expected)
    assert volume.spacing[1:] == tuple(float(v) for v in slices[0].PixelSpacing)
    assert volume.origin[0] == float(slices[0].ImagePositionPatient[2])


def test_nibabels_sample_slices_are_slightly_oblique():
    import nibabel

    directory = os.path.join(os.path.dirname(nibabel.__file__), 'tests', 'data')
    with pytest.raises(FileFormatError, match=r'oblique(.|\n)*-0\.00940844'):
        read_dicom(directory)
    volume = read_dicom(directory, resample=True)
    assert volume.meta['resampled'] and volume.meta['slices'] == 2


# ---------------------------------------------------------------- bad files

def test_non_uniform_or_duplicate_slice_positions(tmp_path):
    pixels = np.zeros((3, 3, 3), np.uint16)
    with pytest.raises(FileFormatError, match=r'slice spacing that varies from 1 to 2 mm'):
        read_dicom(_series(tmp_path / 'gap', pixels, [(0, 0, 0), (0, 0, 1), (0, 0, 3)]))
    with pytest.raises(FileFormatError, match=r'two slices at the same position'):
        read_dicom(_series(tmp_path / 'dup', pixels, [(0, 0, 0), (0, 0, 1), (0, 0, 1)]))


def test_truncated_pixel_data_names_the_slice(tmp_path):
    pixels = RNG.integers(0, 100, (16, 16, 3)).astype(np.uint16)
    directory = _series(tmp_path / 't', pixels, [(0, 0, z) for z in range(3)])
    victim = os.path.join(directory, sorted(os.listdir(directory))[1])
    blob = open(victim, 'rb').read()
    open(victim, 'wb').write(blob[:-200])
    with pytest.raises(FileFormatError, match=os.path.basename(victim)):
        read_dicom(directory)


def test_wrong_magic_leaves_no_dicom_images(tmp_path):
    pixels = np.zeros((3, 3, 2), np.uint16)
    directory = _series(tmp_path / 'm', pixels, [(0, 0, 0), (0, 0, 1)])
    for name in os.listdir(directory):
        blob = bytearray(open(os.path.join(directory, name), 'rb').read())
        blob[128:132] = b'XXXX'                                  # the "DICM" prefix
        open(os.path.join(directory, name), 'wb').write(bytes(blob))
    with pytest.raises(FileFormatError, match=r'holds no DICOM image files'):
        read_dicom(directory)


def test_colour_slices_are_an_unsupported_datatype(tmp_path):
    pixels = np.zeros((3, 3, 2), np.uint16)
    directory = _series(tmp_path / 'rgb', pixels, [(0, 0, 0), (0, 0, 1)])
    for name in os.listdir(directory):
        ds = pydicom.dcmread(os.path.join(directory, name))
        ds.SamplesPerPixel, ds.PhotometricInterpretation, ds.PlanarConfiguration = 3, 'RGB', 0
        ds.BitsAllocated, ds.BitsStored, ds.HighBit = 8, 8, 7
        ds.PixelData = np.zeros((3, 3, 3), np.uint8).tobytes() + b'\0'
        ds.save_as(os.path.join(directory, name), enforce_file_format=True)
    with pytest.raises(FileFormatError, match=r'colour'):
        read_dicom(directory)


def test_unreadable_paths(tmp_path):
    with pytest.raises(FileAccessError, match=r'nowhere: no such file or directory'):
        read_dicom(tmp_path / 'nowhere')
    (tmp_path / 'slice.dcm').write_bytes(b'')
    with pytest.raises(FileAccessError, match=r'slice.dcm: is a file, not a directory'):
        read_dicom(tmp_path / 'slice.dcm')


@pytest.mark.parametrize('name', ['IM0001.dcm', 'IM0001'])
def test_one_slice_of_a_series_names_its_directory(tmp_path, name):
    """A clinician picks one slice of the series (QA B37): pydicom reads it as DICOM,
    so the error says to give the directory, with or without the .dcm name."""
    _series(tmp_path / 'ct', RNG.integers(0, 1000, (4, 5, 3)).astype(np.int16),
            [(0, 0, z) for z in range(3)])
    one = tmp_path / 'ct' / name
    os.rename(tmp_path / 'ct' / 'IM0001', one)
    import pydicom
    assert pydicom.dcmread(str(one)).Rows == 4
    with pytest.raises(FileFormatError, match=r'is one DICOM file .* its directory, "[^"]*ct"'):
        read_volume(one)
    assert read_volume(tmp_path / 'ct').data.shape == (3, 4, 5)   # slices, rows, columns
