"""VDF (App. A.3, design note 8): round trips and every malformed case (raw files: test_formats_raw)."""

import struct

import numpy as np
import pytest

from rqs.errors import FileAccessError, FileFormatError, InputError
from rqs.objects import vdf
from rqs.objects.functions import Sphere
from rqs.objects.volume import Volume

RNG = np.random.default_rng(3)


def header(order=">", magic=0xFEEDBEEF, dims=(4, 3, 2), world=(-1, -2, -3, 1, 2, 3), text=b"test"):
    """A VDF header built field by field from the App. A.3 table (independent of vdf.py)."""
    return (struct.pack(order + "I", magic) + text.ljust(80, b"\0")
            + struct.pack(order + "3i", *dims) + struct.pack(order + "6f", *world)
            + struct.pack(order + "2i", 0, 0))


@pytest.mark.parametrize("order", [">", "<"])
def test_reads_hand_built_file_in_either_byte_order(tmp_path, order):
    data = RNG.integers(0, 256, 24, dtype=np.uint8)
    path = tmp_path / "a.vdf"
    path.write_bytes(header(order) + data.tobytes())
    got = vdf.read_vdf(str(path))
    assert len(header(order)) == 128
    np.testing.assert_array_equal(got["data"], data.reshape(2, 3, 4))  # x fastest, z slowest
    np.testing.assert_array_equal(got["world"], [[-1, -2, -3], [1, 2, 3]])
    assert got["description"] == "test"
    assert got["byteorder"] == {">": "big", "<": "little"}[order]


@pytest.mark.parametrize("order", ["big", "little"])
def test_write_read_round_trip_is_bit_exact(tmp_path, order):
    s = Sphere(radius=0.9, world=((-1.25, -1.5, -1.0), (1.25, 1.5, 1.0)))
    vol = Volume.from_function(s, (7, 8, 9), "byte")
    path = tmp_path / "v.vdf"
    vdf.write_vdf(vol, str(path), order)
    blob = path.read_bytes()
    assert len(blob) == 128 + 9 * 8 * 7
    prefix = ">" if order == "big" else "<"
    assert struct.unpack(prefix + "I", blob[:4])[0] == 0xFEEDBEEF
    assert struct.unpack(prefix + "3i", blob[84:96]) == (9, 8, 7)
    assert blob[128:] == vol.data.tobytes()
    back = vdf.read_vdf(str(path))
    np.testing.assert_array_equal(back["data"], vol.data)
    np.testing.assert_array_equal(back["world"], vol.world)  # these worlds are exact in float32
    assert back["scale"] == vol.scale                        # exact, from the description
    # Writing what was read gives the same bytes.
    again = Volume.from_array(back["data"], world=back["world"], scale=back["scale"])
    path2 = tmp_path / "w.vdf"
    vdf.write_vdf(again, str(path2), order)
    assert path2.read_bytes() == blob


def test_default_write_is_big_endian(tmp_path):
    vol = Volume("byte", 2, 2, 2)
    path = tmp_path / "d.vdf"
    vdf.write_vdf(vol, str(path))
    assert path.read_bytes()[:4] == bytes.fromhex("FEEDBEEF")


@pytest.mark.parametrize("blob, message", [
    (b"", "too short for its header"),
    (header()[:100], "too short for its header"),
    (header(magic=0x12345678) + bytes(24), "bad magic number 0x12345678"),
    (header() + bytes(23), "is short.*24 bytes of data, found 23"),
    (header() + bytes(25), "too long.*found 25"),
    (header(dims=(0, 3, 2)), "bad dimensions 0x3x2"),
    (header(dims=(4, -3, 2)) + bytes(24), "bad dimensions"),
    (header(world=(1, 0, 0, -1, 1, 1)) + bytes(24), "bad world box"),
    (header(world=(float("nan"), 0, 0, 1, 1, 1)) + bytes(24), "non-finite"),
])
def test_malformed_vdf_files(tmp_path, blob, message):
    path = tmp_path / "bad.vdf"
    path.write_bytes(blob)
    with pytest.raises(FileFormatError, match=message) as err:
        vdf.read_vdf(str(path))
    assert err.value.path == str(path) and str(err.value).startswith(str(path))


def test_unreadable_paths(tmp_path):
    with pytest.raises(FileAccessError, match="no-such.vdf: cannot read VDF file: no such file"):
        vdf.read_vdf(str(tmp_path / "no-such.vdf"))
    with pytest.raises(FileAccessError, match="cannot read VDF file"):
        vdf.read_vdf(str(tmp_path))  # a directory
    with pytest.raises(FileAccessError, match="cannot write VDF file"):
        vdf.write_vdf(Volume("byte", 2, 2, 2), str(tmp_path / "missing-dir" / "x.vdf"))


def test_float_volume_cannot_be_vdf(tmp_path):
    with pytest.raises(InputError, match="write -raw"):
        vdf.write_vdf(Volume("float", 2, 2, 2), str(tmp_path / "x.vdf"))
