"""Headerless raw volumes: every sample type in both byte orders (written by numpy),
header offsets, memory mapping, a Volume's own byte/float samples written and read
(the shell's -raw files), and the errors for sizes and options."""

import numpy as np
import pytest

from rqs.errors import FileAccessError, FileFormatError, InputError
from rqs.objects.formats import RAW_TYPES, read_raw, read_volume
from rqs.objects.formats import raw as raw_module
from rqs.objects.volume import Volume

RNG = np.random.default_rng(18)


def _values(dtype, shape):
    kind = np.dtype(dtype)
    if kind.kind == 'f':
        return RNG.standard_normal(shape).astype(kind) * 1000
    info = np.iinfo(kind)
    return RNG.integers(info.min, info.max, shape, endpoint=True, dtype=kind)


@pytest.mark.parametrize('byteorder', ['little', 'big'])
@pytest.mark.parametrize('dtype', RAW_TYPES)
def test_every_type_and_byte_order(tmp_path, dtype, byteorder):
    values = _values(dtype, (3, 4, 5))
    stored = values.astype(np.dtype(dtype).newbyteorder('<' if byteorder == 'little' else '>'))
    (tmp_path / 'v.raw').write_bytes(b'H' * 64 + stored.tobytes())
    volume = read_raw(tmp_path / 'v.raw', (3, 4, 5), dtype, byteorder, offset=64,
                      spacing=(2.0, 1.0, 0.5), origin=(-1.0, 0.0, 1.0))
    assert volume.data.dtype == np.dtype(dtype) and volume.data.dtype.isnative
    np.testing.assert_array_equal(volume.data, values)
    assert volume.spacing == (2.0, 1.0, 0.5) and volume.origin == (-1.0, 0.0, 1.0)
    assert volume.world == ((1.0, 0.0, -1.0), (1.0 + 0.5 * 4, 3.0, -1.0 + 2.0 * 2))


def test_memory_mapped_on_request_and_for_large_files(tmp_path, monkeypatch):
    values = _values('int16', (6, 7, 8))
    (tmp_path / 'big.raw').write_bytes(values.astype('>i2').tobytes())
    mapped = read_raw(tmp_path / 'big.raw', (6, 7, 8), 'int16', 'big', mmap=True)
    assert isinstance(mapped.data, np.memmap) and mapped.meta['memory_mapped']
    np.testing.assert_array_equal(mapped.data, values)
    mapped.data[0, 0, 0] += 1                   # copy-on-write: the file stays as it was
    assert (tmp_path / 'big.raw').read_bytes() == values.astype('>i2').tobytes()
    monkeypatch.setattr(raw_module, '_memory', lambda: 4 * values.nbytes - 4)   # "too large"
    assert isinstance(read_raw(tmp_path / 'big.raw', (6, 7, 8), 'int16', 'big').data, np.memmap)
    monkeypatch.setattr(raw_module, '_memory', lambda: 4 * values.nbytes)
    assert not isinstance(read_raw(tmp_path / 'big.raw', (6, 7, 8), 'int16', 'big').data,
                          np.memmap)


def test_read_volume_needs_the_raw_format_named(tmp_path):
    (tmp_path / 'v.raw').write_bytes(bytes(24))
    with pytest.raises(FileFormatError, match=r'v.raw: cannot tell the volume format'):
        read_volume(tmp_path / 'v.raw')
    assert read_volume(tmp_path / 'v.raw', 'raw', shape=(2, 3, 4)).data.shape == (2, 3, 4)


def test_header_and_data_sizes_disagree(tmp_path):
    (tmp_path / 'v.raw').write_bytes(bytes(100))
    with pytest.raises(FileFormatError, match=r'v.raw: is too long: 4 bytes of header and 4x3x2 '
                                              r'uint16 samples need 52 bytes, found 100'):
        read_raw(tmp_path / 'v.raw', (2, 3, 4), 'uint16', offset=4)
    with pytest.raises(FileFormatError, match=r'v.raw: is short: 5x4x2 float32 samples need 160 '
                                              r'bytes, found 100'):
        read_raw(tmp_path / 'v.raw', (2, 4, 5), 'float32')
    (tmp_path / 'v.raw').write_bytes(bytes(26))
    with pytest.raises(FileFormatError, match=r'is short: 3x3x3 uint8 samples need 27 bytes, found 26'):
        read_raw(tmp_path / 'v.raw', (3, 3, 3), 'byte')


@pytest.mark.parametrize("order", ["big", "little"])
def test_volume_samples_round_trip(tmp_path, order):
    # the bytes are numpy's own encoding of the samples: x fastest, float32 or uint8
    data = RNG.standard_normal((3, 4, 5)).astype(np.float32)
    path = tmp_path / "f.raw"
    raw_module.write_raw(Volume.from_array(data), str(path), order)
    assert path.read_bytes() == data.astype((">" if order == "big" else "<") + "f4").tobytes()
    np.testing.assert_array_equal(read_raw(path, (3, 4, 5), "float", order).data, data)
    bytes_vol = Volume.from_array(RNG.integers(0, 256, (2, 3, 4), dtype=np.uint8))
    raw_module.write_raw(bytes_vol, str(tmp_path / "b.raw"))
    assert (tmp_path / "b.raw").read_bytes() == bytes_vol.data.tobytes()
    back = read_raw(tmp_path / "b.raw", (2, 3, 4), "byte")
    assert back.data.dtype == np.uint8 and back.meta['datatype'] == 'uint8'
    np.testing.assert_array_equal(back.data, bytes_vol.data)
    with pytest.raises(InputError, match='bad byte order "native"'):
        raw_module.write_raw(bytes_vol, str(tmp_path / "b.raw"), "native")


@pytest.mark.parametrize('options, message', [
    ({'dtype': 'complex64'}, 'unknown raw type "complex64"'),
    ({'byteorder': 'middle'}, 'unknown byte order "middle"'),
    ({'shape': (2, 0, 4)}, 'three sizes of at least 1'),
    ({'offset': -1}, 'offset must be 0 or more'),
    ({'spacing': (1, 0, 1)}, 'spacing must be three positive numbers'),
    ({'origin': (0, float('nan'), 0)}, 'origin must be three finite numbers')])
def test_bad_options(tmp_path, options, message):
    (tmp_path / 'v.raw').write_bytes(bytes(24))
    arguments = {'shape': (2, 3, 4), **options}
    with pytest.raises(InputError, match=message):
        read_raw(tmp_path / 'v.raw', **arguments)


def test_unreadable_paths(tmp_path):
    with pytest.raises(FileAccessError, match=r'no.raw: cannot read raw file: no such file or directory'):
        read_raw(tmp_path / 'no.raw', (1, 1, 1))
    with pytest.raises(FileAccessError, match=r'cannot read raw file: is a directory'):
        read_raw(tmp_path, (1, 1, 1))
