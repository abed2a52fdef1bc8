"""NIfTI volumes through nibabel: files nibabel writes, nibabel's own sample images,
rqs's writer read back by nibabel, and every bad-file class."""

import os

import numpy as np
import pytest

from formats_helpers import assert_same_world
from rqs.errors import FileAccessError, FileFormatError
from rqs.objects.formats import read_nifti, read_volume, write_nifti

nib = pytest.importorskip('nibabel')
SAMPLES = os.path.join(os.path.dirname(nib.__file__), 'tests', 'data')
RNG = np.random.default_rng(14)


def _save(path, data, affine, cls=None):
    image = (cls or nib.Nifti1Image)(data, affine)
    image.header.set_xyzt_units('mm')
    nib.save(image, str(path))
    return str(path)


def test_axis_aligned_file_keeps_values_spacing_and_origin(tmp_path):
    data = RNG.integers(-500, 3000, (6, 7, 8)).astype(np.int16)      # [x][y][z]
    affine = np.diag([0.5, 0.75, 2.0, 1.0])
    affine[:3, 3] = (-10, 20, 5)
    volume = read_nifti(_save(tmp_path / 'a.nii.gz', data, affine))
    assert volume.data.dtype == np.int16 and volume.data.shape == (8, 7, 6)
    np.testing.assert_array_equal(volume.data, data.transpose(2, 1, 0))
    assert volume.spacing == (2.0, 0.75, 0.5) and volume.origin == (5.0, 20.0, -10.0)
    assert (volume.units, volume.space) == ('mm', 'RAS')
    assert volume.world == ((-10.0, 20.0, 5.0), (-10 + 0.5 * 5, 20 + 0.75 * 6, 5 + 2.0 * 7))


@pytest.mark.parametrize('order, signs', [((0, 1, 2), (-1, 1, 1)), ((1, 2, 0), (1, -1, -1)),
                                          ((2, 0, 1), (1, 1, -1))])
def test_flipped_and_permuted_axes_land_on_the_axis_aligned_grid(tmp_path, order, signs):
    data = RNG.random((4, 5, 6)).astype(np.float32)
    affine = np.zeros((4, 4))
    for voxel_axis, world_axis in enumerate(order):
        affine[world_axis, voxel_axis] = signs[voxel_axis] * (1.0 + voxel_axis)
    affine[:3, 3] = (3, -4, 7)
    affine[3, 3] = 1
    volume = read_nifti(_save(tmp_path / 'p.nii', data, affine))
    assert min(volume.spacing) > 0
    assert_same_world(volume, data, affine)


def test_nibabels_anatomical_sample_image():
    path = os.path.join(SAMPLES, 'anatomical.nii')
    image = nib.load(path)
    volume = read_volume(path)
    assert volume.data.shape == image.shape[::-1] and volume.data.dtype == np.int16
    assert volume.spacing == (2.0, 2.0, 2.0) and volume.units == 'mm'
    assert_same_world(volume, np.asanyarray(image.dataobj), image.affine)


def test_four_d_needs_a_frame(tmp_path):
    data = RNG.integers(0, 100, (3, 4, 5, 3)).astype(np.uint8)
    path = _save(tmp_path / 'four.nii.gz', data, np.eye(4))
    with pytest.raises(FileFormatError, match=r'four.nii.gz: is 4-D with 3 frames .*frame=N'):
        read_nifti(path)
    np.testing.assert_array_equal(read_nifti(path, frame=2).data, data[..., 2].transpose(2, 1, 0))
    with pytest.raises(FileFormatError, match='has frames 0..2, not 3'):
        read_nifti(path, frame=3)


def test_oblique_file_is_refused_showing_its_affine():
    path = os.path.join(SAMPLES, 'example4d.nii.gz')
    with pytest.raises(FileFormatError) as info:
        read_nifti(path, frame=0)
    message = str(info.value)
    assert 'oblique' in message and 'resample=True' in message
    assert '1.97371' in message and '-0.355528' in message      # the affine's rotation


def test_oblique_resampling_is_exact_for_a_linear_field(tmp_path):
    """Trilinear interpolation reproduces a linear function exactly, so every
    resampled sample inside the scan equals the function at its world point."""
    angle = np.radians(25)
    rotation = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0],
                         [0, 0, 1]])
    affine = np.eye(4)
    affine[:3, :3] = rotation @ np.diag([1.0, 1.5, 2.0])
    affine[:3, 3] = (4, -3, 1)
    ijk = np.indices((12, 10, 6)).reshape(3, -1)
    world = affine[:3, :3] @ ijk + affine[:3, 3:]

    def field(x, y, z):
        return 100 + 2 * x - 3 * y + 0.5 * z

    data = field(*world).reshape(12, 10, 6)
    volume = read_nifti(_save(tmp_path / 'oblique.nii', data, affine), resample=True)
    assert volume.meta['resampled'] is True
    z, y, x = np.indices(volume.data.shape)
    oz, oy, ox = volume.origin
    dz, dy, dx = volume.spacing
    expected = field(ox + dx * x, oy + dy * y, oz + dz * z)
    inside = volume.data != data.min()
    assert inside.sum() > 0.3 * inside.size
    np.testing.assert_allclose(volume.data[inside], expected[inside], atol=1e-9)


def test_nifti2_and_scaled_data(tmp_path):
    data = RNG.integers(0, 1000, (5, 4, 3)).astype(np.int16)
    image = nib.Nifti2Image(data, np.eye(4))
    image.header.set_slope_inter(0.5, -10)
    nib.save(image, str(tmp_path / 'two.nii'))
    volume = read_nifti(tmp_path / 'two.nii')
    np.testing.assert_array_equal(volume.data, (data * 0.5 - 10).transpose(2, 1, 0))
    assert volume.meta['scl_slope'] == 0.5 and volume.meta['scl_inter'] == -10


def test_nibabels_nifti2_sample_resampled():
    volume = read_nifti(os.path.join(SAMPLES, 'example_nifti2.nii.gz'), frame=1, resample=True)
    assert volume.data.ndim == 3 and volume.meta['resampled']


@pytest.mark.parametrize('space, flip', [('RAS', (1, 1, 1)), ('LPS', (-1, -1, 1))])
def test_writer_is_read_back_by_nibabel_at_the_same_place(tmp_path, space, flip):
    data = RNG.random((4, 5, 6))                       # [z][y][x]
    spacing, origin = (2.0, 0.5, 0.25), (-7.0, 3.0, 11.0)
    write_nifti(tmp_path / 'out.nii.gz', data, spacing, origin, 'mm', space)
    image = nib.load(str(tmp_path / 'out.nii.gz'))
    np.testing.assert_array_equal(np.asanyarray(image.dataobj), data.transpose(2, 1, 0))
    # RAS world of voxel (i, j, k) = flip * (origin + spacing * index), in x, y, z order
    expected = np.diag(list(np.multiply(flip, spacing[::-1])) + [1.0])
    expected[:3, 3] = np.multiply(flip, origin[::-1])
    np.testing.assert_allclose(image.affine, expected)
    assert image.header.get_xyzt_units()[0] == 'mm'
    assert int(image.header['sform_code']) == 1 and int(image.header['qform_code']) == 1
    if space == 'RAS':
        back = read_nifti(tmp_path / 'out.nii.gz')
        np.testing.assert_array_equal(back.data, data)
        assert back.spacing == spacing and back.origin == origin


# ---------------------------------------------------------------- bad files

@pytest.fixture
def good(tmp_path):
    data = RNG.integers(0, 30000, (40, 40, 40)).astype(np.int16)
    return _save(tmp_path / 'good.nii', data, np.eye(4)), _save(tmp_path / 'good.nii.gz', data,
                                                                 np.eye(4))


def test_truncated_gzip(tmp_path, good):
    blob = open(good[1], 'rb').read()
    for cut in (len(blob) // 2, 100):
        (tmp_path / 'cut.nii.gz').write_bytes(blob[:cut])
        with pytest.raises(FileFormatError, match=r'cut.nii.gz: truncated or corrupt'):
            read_nifti(tmp_path / 'cut.nii.gz')


def test_wrong_magic(tmp_path, good):
    blob = bytearray(open(good[0], 'rb').read())
    blob[344:348] = b'xyz\0'
    (tmp_path / 'magic.nii').write_bytes(bytes(blob))
    with pytest.raises(FileFormatError, match=r'magic.nii: wrong magic'):
        read_nifti(tmp_path / 'magic.nii')
    (tmp_path / 'text.nii').write_text('not an image at all')
    with pytest.raises(FileFormatError, match=r'text.nii: wrong magic'):
        read_nifti(tmp_path / 'text.nii')


def test_unsupported_datatype(tmp_path):
    path = _save(tmp_path / 'complex.nii', np.ones((3, 3, 3), np.complex64), np.eye(4))
    with pytest.raises(FileFormatError, match=r'complex.nii: has samples of type complex64'):
        read_nifti(path)
    blob = bytearray(open(path, 'rb').read())
    blob[70:72] = np.int16(999).tobytes()                 # no such NIfTI datatype code
    (tmp_path / 'code.nii').write_bytes(bytes(blob))
    with pytest.raises(FileFormatError, match=r'code.nii: .*999'):
        read_nifti(tmp_path / 'code.nii')


def test_header_and_data_sizes_disagree(tmp_path, good):
    blob = open(good[0], 'rb').read()
    (tmp_path / 'short.nii').write_bytes(blob[:-1000])
    with pytest.raises(FileFormatError, match=r'short.nii: header and data sizes disagree: .*'
                                              r'need 128352 bytes .* the file has 127352'):
        read_nifti(tmp_path / 'short.nii')


def test_unreadable_paths(tmp_path):
    with pytest.raises(FileAccessError, match=r'missing.nii: no such file or directory'):
        read_nifti(tmp_path / 'missing.nii')
    with pytest.raises(FileAccessError, match=r'is a directory'):
        read_nifti(tmp_path)


@pytest.mark.parametrize('nans, message', [(None, 'every sample is NaN or infinite'),
                                           (5, '5 of 60 samples are NaN or infinite')])
def test_nan_samples_refused_as_bytes_and_kept_as_floats(tmp_path, nans, message):
    # A byte has no NaN: the scan was quietly made all zeros (QA note); now an error, while a
    # float volume keeps exactly the NaN samples nibabel reads (design note 7: outside)
    from rqs.objects.volume import Volume

    data = np.full((3, 4, 5), np.nan, np.float32)
    if nans is not None:
        data = RNG.random((3, 4, 5)).astype(np.float32)
        data.flat[RNG.choice(data.size, nans, replace=False)] = np.nan
    path = _save(tmp_path / 'nan.nii', data, np.eye(4))
    with pytest.raises(FileFormatError, match=f'nan.nii: {message}: a byte volume cannot hold'):
        Volume.read(path, 'byte')
    floats = Volume.read(path, 'float')
    expected = np.asarray(nib.load(path).dataobj).transpose(2, 1, 0)
    np.testing.assert_array_equal(np.isnan(floats.data), np.isnan(expected))
    np.testing.assert_array_equal(floats.data[~np.isnan(expected)], expected[~np.isnan(expected)])
