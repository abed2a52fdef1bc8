"""TIFF stacks through tifffile: stacks tifffile writes (ImageJ hyperstacks with
spacing, plain multi-page, time series, colour), scikit-image's sample stack, and
every bad-file class."""

import os

import numpy as np
import pytest

from rqs.errors import FileAccessError, FileFormatError
from rqs.objects.formats import read_tiff, read_volume

tifffile = pytest.importorskip('tifffile')
RNG = np.random.default_rng(17)


def test_imagej_stack_with_spacing(tmp_path):
    data = RNG.integers(0, 4000, (5, 6, 7)).astype(np.uint16)
    tifffile.imwrite(tmp_path / 's.tif', data, imagej=True, resolution=(1 / 0.5, 1 / 0.25),
                     metadata={'spacing': 2.0, 'unit': 'micron', 'axes': 'ZYX'})
    volume = read_volume(tmp_path / 's.tif')
    np.testing.assert_array_equal(volume.data, data)
    assert volume.spacing == (2.0, 0.25, 0.5) and volume.units == 'um'
    assert volume.origin == (0.0, 0.0, 0.0)


def test_plain_stack_with_resolution_in_centimetres(tmp_path):
    data = RNG.random((3, 4, 5)).astype(np.float32)
    tifffile.imwrite(tmp_path / 'p.tiff', data, photometric='minisblack', resolution=(20.0, 40.0),
                     resolutionunit='CENTIMETER')
    volume = read_tiff(tmp_path / 'p.tiff')
    np.testing.assert_array_equal(volume.data, data)
    assert volume.units == 'mm'
    np.testing.assert_allclose(volume.spacing, (1.0, 10 / 40.0, 10 / 20.0))


def test_time_series_needs_a_frame(tmp_path):
    data = RNG.integers(0, 255, (3, 4, 5, 6)).astype(np.uint8)
    tifffile.imwrite(tmp_path / 't.tif', data, imagej=True, metadata={'axes': 'TZYX'})
    with pytest.raises(FileFormatError, match=r't.tif: is 4-D with 3 frames'):
        read_tiff(tmp_path / 't.tif')
    np.testing.assert_array_equal(read_tiff(tmp_path / 't.tif', frame=2).data, data[2])


def test_scikit_images_sample_stack():
    skimage = pytest.importorskip('skimage')
    path = os.path.join(os.path.dirname(skimage.__file__), 'data', 'multipage.tif')
    volume = read_tiff(path)
    np.testing.assert_array_equal(volume.data, tifffile.imread(path))
    assert volume.data.shape == (2, 15, 10)


# ---------------------------------------------------------------- bad files

def test_colour_and_unsupported_datatypes(tmp_path):
    tifffile.imwrite(tmp_path / 'rgb.tif', np.zeros((3, 4, 5, 3), np.uint8), photometric='rgb')
    with pytest.raises(FileFormatError, match=r'rgb.tif: has colour'):
        read_tiff(tmp_path / 'rgb.tif')
    tifffile.imwrite(tmp_path / 'c.tif', np.zeros((3, 4, 5), np.complex64),
                     photometric='minisblack')
    with pytest.raises(FileFormatError, match=r'c.tif: has samples of type complex64'):
        read_tiff(tmp_path / 'c.tif')
    tifffile.imwrite(tmp_path / 'flat.tif', np.zeros((4, 5), np.uint8))
    with pytest.raises(FileFormatError, match=r'flat.tif: is 2-D \(4 x 5\)'):
        read_tiff(tmp_path / 'flat.tif')


def test_an_imagej_stack_written_without_axes_says_how_to_write_slices(tmp_path):
    """tifffile.imwrite(imagej=True) of a 3-D array without axes: tifffile itself reads
    the first axis as channels (QA B44: rqs said only 'has colour'); written with axes
    ZYX, as the message advises, it reads as that stack."""
    stack = RNG.integers(0, 1000, (6, 4, 5)).astype(np.uint16)
    tifffile.imwrite(tmp_path / 'ch.tif', stack, imagej=True)
    with tifffile.TiffFile(tmp_path / 'ch.tif') as tif:
        assert tif.series[0].axes == 'CYX'
    with pytest.raises(FileFormatError, match=r'ch.tif: has 6 channels and no slices .* '
                                              r'write the stack with axes ZYX'):
        read_tiff(tmp_path / 'ch.tif')
    tifffile.imwrite(tmp_path / 'z.tif', stack, imagej=True, metadata={'axes': 'ZYX'})
    assert np.array_equal(read_tiff(tmp_path / 'z.tif').data, stack)


@pytest.mark.parametrize('compression', [None, 'zlib'])
def test_truncated_data(tmp_path, compression):
    tifffile.imwrite(tmp_path / 'g.tif', RNG.integers(0, 1000, (4, 50, 60)).astype(np.uint16),
                     compression=compression, photometric='minisblack')
    blob = (tmp_path / 'g.tif').read_bytes()
    (tmp_path / 'cut.tif').write_bytes(blob[:len(blob) // 2])
    with pytest.raises(FileFormatError, match=r'cut.tif: (is damaged or truncated|not a valid '
                                              r'TIFF file: failed to read 24000 bytes)'):
        read_tiff(tmp_path / 'cut.tif')


def test_wrong_magic(tmp_path):
    tifffile.imwrite(tmp_path / 'g.tif', np.zeros((2, 3, 4), np.uint8))
    (tmp_path / 'm.tif').write_bytes(b'XX' + (tmp_path / 'g.tif').read_bytes()[2:])
    with pytest.raises(FileFormatError, match=r'm.tif: not a valid TIFF file: not a TIFF file'):
        read_tiff(tmp_path / 'm.tif')


def test_unreadable_paths(tmp_path):
    with pytest.raises(FileAccessError, match=r'gone.tif: no such file or directory'):
        read_tiff(tmp_path / 'gone.tif')
