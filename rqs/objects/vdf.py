"""Volume files: VDF (Appendix A.3, design note 8).  Raw samples: rqs.objects.formats.raw.

VDF: a 128-byte header, then dimX·dimY·dimZ one-byte samples, x fastest,
then y, then z (the order of Volume.data[z, y, x]).

    offset  field                  type
    0       magic 0xFEEDBEEF       int32
    4       description            80 chars (NUL padded)
    84      dimX dimY dimZ         3 × int32
    96      minX minY minZ         3 × float32
    108     maxX maxY maxZ         3 × float32
    120     extra1 extra2          2 × int32 (undefined; written as 0)

The magic's byte order gives the file's byte order: either is read; files are
written big-endian unless asked otherwise.  When a byte volume carries a
quantization scale (design note 6), the description holds it as
`rqs scale=V0,V255` (the values of byte levels 0 and 255, Python repr, exact)
and reading restores it.

A malformed file raises FileFormatError, an unreadable one FileAccessError
(rqs.errors), naming the file and the problem; the reader builds a fresh
array and never touches a volume until it succeeds.
"""

import math
import re
import struct

import numpy as np

from rqs.errors import FileFormatError, InputError
from rqs.objects.fileio import read_bytes
from rqs.objects.formats.atomic import write_bytes

MAGIC = 0xFEEDBEEF
HEADER = struct.Struct("I80s3i6f2i")
HEADER_SIZE = 128
assert HEADER.size == HEADER_SIZE
ORDERS = {"big": ">", "little": "<"}
SCALE_RE = re.compile(r"rqs scale=([^,\s]+),([^,\s]+)")


def _prefix(byteorder):
    """struct/numpy's prefix for "big" or "little"."""
    if byteorder not in ORDERS:
        raise InputError(f'bad byte order "{byteorder}": must be big or little')
    return ORDERS[byteorder]


def _malformed(path, problem, what="VDF file"):
    return FileFormatError(path, problem, what)


def read_vdf(path):
    """Parse a VDF file: returns dict(data uint8 [z, y, x], world (2, 3), description, scale, byteorder)."""
    blob = read_bytes(path, "VDF file")
    if len(blob) < HEADER_SIZE:
        raise _malformed(path, f"is too short for its header: "
                               f"{len(blob)} bytes, expected at least {HEADER_SIZE}")
    for name, prefix in ORDERS.items():
        if struct.unpack(prefix + "I", blob[:4])[0] == MAGIC:
            order = name
            break
    else:
        raise _malformed(path, f"has a bad magic number 0x{blob[:4].hex().upper()}: "
                               f"expected 0xFEEDBEEF (either byte order)")
    fields = struct.unpack(ORDERS[order] + HEADER.format, blob[:HEADER_SIZE])
    text = fields[1].split(b"\0", 1)[0].decode("latin-1")
    dims = fields[2:5]
    world = np.array(fields[5:11], dtype=np.float64).reshape(2, 3)
    if min(dims) <= 0:
        raise _malformed(path, f"has bad dimensions {dims[0]}x{dims[1]}x{dims[2]}: "
                               f"each must be positive")
    if not np.all(np.isfinite(world)):
        raise _malformed(path, "has a non-finite world box")
    for a in range(3):
        if world[1, a] < world[0, a] or (dims[a] > 1 and world[1, a] == world[0, a]):
            raise _malformed(path, "has a bad world box: min must be below max "
                                   "on every axis with more than one voxel")
    expected = dims[0] * dims[1] * dims[2]
    have = len(blob) - HEADER_SIZE
    if have != expected:
        problem = "short" if have < expected else "too long"
        raise _malformed(path, f"is {problem}: its header says "
                               f"{dims[0]}x{dims[1]}x{dims[2]} = {expected} bytes of data, found {have}")
    data = np.frombuffer(blob, dtype=np.uint8, offset=HEADER_SIZE).reshape(dims[2], dims[1], dims[0])
    scale = None
    match = SCALE_RE.search(text)
    if match:
        try:
            scale = (float(match.group(1)), float(match.group(2)))
        except ValueError:
            scale = None
        # Only a scale rqs could have written: two finite values (else a plain VDF).
        if scale is not None and not (math.isfinite(scale[0]) and math.isfinite(scale[1])):
            scale = None
    return {"data": data.copy(), "world": world, "description": text,
            "scale": scale, "byteorder": order}


def vdf_bytes(data, world, description="", byteorder="big"):
    """The VDF encoding of a uint8 [z, y, x] array and a world box."""
    depth, height, width = data.shape
    text = description.encode("latin-1", errors="replace")[:80]
    w = np.asarray(world, dtype=np.float64).reshape(6)
    header = struct.pack(_prefix(byteorder) + HEADER.format, MAGIC, text.ljust(80, b"\0"),
                         width, height, depth, *[float(c) for c in w], 0, 0)
    return header + np.ascontiguousarray(data, dtype=np.uint8).tobytes()


def write_vdf(volume, path, byteorder="big"):
    """Write a byte volume as VDF.  A float volume is refused (VDF holds bytes; use raw)."""
    data = volume.require_data()
    if volume.dtype != "byte":
        raise InputError('VDF holds one byte per voxel: write a float volume with "write -raw"')
    description = "rqs volume"
    if volume.scale is not None:
        description = f"rqs scale={volume.scale[0]!r},{volume.scale[1]!r}"
    write_bytes(path, vdf_bytes(data, volume.world, description, byteorder), "VDF file")

