"""NRRD volumes through pynrrd: files pynrrd writes (attached and detached, LPS
and RAS spaces, 4-D), rqs's writer read back by pynrrd, and every bad-file class."""

import numpy as np
import pytest

from formats_helpers import assert_same_world
from rqs.errors import FileAccessError, FileFormatError
from rqs.objects.formats import read_nrrd, read_volume, write_nrrd

nrrd = pytest.importorskip('nrrd')
RNG = np.random.default_rng(15)


def _affine(directions, origin):
    affine = np.eye(4)
    affine[:3, :3] = np.asarray(directions, float).T
    affine[:3, 3] = origin
    return affine


@pytest.mark.parametrize('encoding', ['raw', 'gzip'])
def test_space_directions_and_origin_give_the_world_box(tmp_path, encoding):
    data = RNG.integers(-1000, 2000, (6, 5, 4)).astype(np.int16)       # [x][y][z], x fastest
    directions = [[0.5, 0, 0], [0, 0.8, 0], [0, 0, 2.5]]
    header = {'space': 'left-posterior-superior', 'space directions': directions,
              'space origin': [10.0, -20.0, 30.0], 'space units': ['mm', 'mm', 'mm'],
              'encoding': encoding, 'kinds': ['domain'] * 3}
    nrrd.write(str(tmp_path / 'v.nrrd'), data, header)
    volume = read_volume(tmp_path / 'v.nrrd')
    assert volume.data.dtype == np.int16
    np.testing.assert_array_equal(volume.data, data.transpose(2, 1, 0))
    assert volume.spacing == (2.5, 0.8, 0.5) and volume.origin == (30.0, -20.0, 10.0)
    assert (volume.units, volume.space) == ('mm', 'LPS')


def test_flipped_directions_and_detached_header(tmp_path):
    data = RNG.random((4, 6, 5)).astype(np.float32)
    directions = [[0, -1.5, 0], [2.0, 0, 0], [0, 0, -1.0]]             # a coronal-ish order
    header = {'space': 'right-anterior-superior', 'space directions': directions,
              'space origin': [1.0, 2.0, 3.0], 'encoding': 'raw'}
    nrrd.write(str(tmp_path / 'v.nhdr'), data, header, detached_header=True)
    volume = read_nrrd(tmp_path / 'v.nhdr')
    assert volume.space == 'RAS'
    assert_same_world(volume, data, _affine(directions, [1.0, 2.0, 3.0]))


def test_spacings_without_space(tmp_path):
    data = RNG.integers(0, 255, (3, 4, 5)).astype(np.uint8)
    nrrd.write(str(tmp_path / 's.nrrd'), data, {'spacings': [1.5, 2.0, 0.25],
                                                 'axis mins': [-1.0, 0.0, 4.0]})
    volume = read_nrrd(tmp_path / 's.nrrd')
    assert volume.spacing == (0.25, 2.0, 1.5) and volume.origin == (4.0, 0.0, -1.0)
    assert volume.space == '' and volume.units == ''


def test_list_axis_is_the_frame_axis(tmp_path):
    data = RNG.random((2, 4, 5, 6))                                    # [t][x][y][z]
    header = {'space': 'left-posterior-superior', 'kinds': ['list', 'domain', 'domain', 'domain'],
              'space directions': [[np.nan] * 3, [1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    nrrd.write(str(tmp_path / 't.nrrd'), data, header)
    with pytest.raises(FileFormatError, match=r't.nrrd: is 4-D with 2 frames'):
        read_nrrd(tmp_path / 't.nrrd')
    np.testing.assert_array_equal(read_nrrd(tmp_path / 't.nrrd', frame=1).data,
                                  data[1].transpose(2, 1, 0))


def test_oblique_directions_are_refused_with_the_affine(tmp_path):
    c, s = np.cos(0.3), np.sin(0.3)
    header = {'space': 'left-posterior-superior',
              'space directions': [[c, s, 0], [-s, c, 0], [0, 0, 1]]}
    nrrd.write(str(tmp_path / 'o.nrrd'), np.zeros((3, 3, 3)), header)
    with pytest.raises(FileFormatError, match=r'oblique(.|\n)*0\.955336'):
        read_nrrd(tmp_path / 'o.nrrd')
    assert read_nrrd(tmp_path / 'o.nrrd', resample=True).meta['resampled']


@pytest.mark.parametrize('space', ['LPS', 'RAS'])
def test_writer_is_read_back_by_pynrrd(tmp_path, space):
    data = RNG.integers(0, 4000, (4, 5, 6)).astype(np.uint16)           # [z][y][x]
    write_nrrd(tmp_path / 'w.nrrd', data, (3.0, 0.5, 0.25), (-1.0, 2.0, -3.0), 'mm', space)
    back, header = nrrd.read(str(tmp_path / 'w.nrrd'), index_order='C')
    np.testing.assert_array_equal(back, data)
    assert header['space'] == {'LPS': 'left-posterior-superior',
                               'RAS': 'right-anterior-superior'}[space]
    np.testing.assert_array_equal(header['space directions'], np.diag([0.25, 0.5, 3.0]))
    np.testing.assert_array_equal(header['space origin'], [-3.0, 2.0, -1.0])
    assert list(header['space units']) == ['mm'] * 3
    volume = read_nrrd(tmp_path / 'w.nrrd')
    assert volume.spacing == (3.0, 0.5, 0.25) and volume.origin == (-1.0, 2.0, -3.0)


# ---------------------------------------------------------------- bad files

@pytest.fixture
def blobs(tmp_path):
    data = RNG.integers(0, 30000, (40, 40, 40)).astype(np.int16)
    nrrd.write(str(tmp_path / 'g.nrrd'), data, {'encoding': 'gzip'})
    nrrd.write(str(tmp_path / 'r.nrrd'), data, {'encoding': 'raw'})
    return (tmp_path / 'g.nrrd').read_bytes(), (tmp_path / 'r.nrrd').read_bytes()


def test_truncated_gzip(tmp_path, blobs):
    for cut in (len(blobs[0]) // 2, len(blobs[0]) - 20):
        (tmp_path / 'cut.nrrd').write_bytes(blobs[0][:cut])
        with pytest.raises(FileFormatError, match=r'cut.nrrd: truncated gzip data'):
            read_nrrd(tmp_path / 'cut.nrrd')


def test_wrong_magic(tmp_path, blobs):
    (tmp_path / 'm.nrrd').write_bytes(b'NRRX0004' + blobs[1][8:])
    with pytest.raises(FileFormatError, match=r'm.nrrd: .*magic'):
        read_nrrd(tmp_path / 'm.nrrd')


def test_unsupported_datatype(tmp_path, blobs):
    (tmp_path / 'b.nrrd').write_bytes(blobs[1].replace(b'type: int16', b'type: block'))
    with pytest.raises(FileFormatError, match=r'b.nrrd: has samples of type block'):
        read_nrrd(tmp_path / 'b.nrrd')


def test_header_and_data_sizes_disagree(tmp_path, blobs):
    (tmp_path / 's.nrrd').write_bytes(blobs[1][:-100])
    with pytest.raises(FileFormatError, match=r's.nrrd: header and data sizes disagree'):
        read_nrrd(tmp_path / 's.nrrd')


def test_unreadable_paths(tmp_path):
    with pytest.raises(FileAccessError, match=r'none.nrrd: no such file or directory'):
        read_nrrd(tmp_path / 'none.nrrd')
    nrrd.write(str(tmp_path / 'd.nhdr'), np.zeros((2, 2, 2)), {'encoding': 'raw'},
               detached_header=True)
    (tmp_path / 'd.raw').unlink()
    with pytest.raises(FileAccessError, match=r'd.nhdr: no such file or directory \(.*d.raw\)'):
        read_nrrd(tmp_path / 'd.nhdr')
