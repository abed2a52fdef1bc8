"""Headerless raw volumes: the caller gives what a header would (rqs's one raw reader
and writer: the shell's `-raw` files and read_volume(fmt='raw') both come here).

    read_raw(path, shape=(depth, height, width), dtype='int16', byteorder='little',
             offset=0, spacing=(dz, dy, dx), origin=(z0, y0, x0), mmap=None)
    write_raw(volume, path, byteorder='little')

`dtype` is a numpy name or a Volume's own type: 'byte' (uint8) or 'float' (float32).

Samples are stored x fastest ([z][y][x], C order) after `offset` bytes of header
that are skipped. The file must hold exactly offset + depth*height*width*itemsize
bytes, else it is refused with both sizes. A file larger than a quarter of the
machine's memory (or any file, with mmap=True) is opened memory-mapped and
copy-on-write, in the file's byte order; otherwise it is read and put in the machine's
byte order.
"""

import os

import numpy as np

from rqs.errors import FileFormatError, InputError
from rqs.objects.arguments import triple
from rqs.objects.fileio import system_errors
from rqs.objects.formats.atomic import write_bytes
from rqs.objects.formats.fileerrors import reading
from rqs.objects.formats.orient import native
from rqs.objects.formats.volumedata import VolumeData

RAW_TYPES = ('uint8', 'int8', 'uint16', 'int16', 'uint32', 'int32', 'float32', 'float64')
BYTE_ORDERS = {'little': '<', 'big': '>', 'native': '='}
VOLUME_TYPES = {'byte': 'uint8', 'float': 'float32'}    # a Volume's samples in a raw file


def read_raw(path, shape, dtype='uint8', byteorder='little', offset=0, spacing=(1.0, 1.0, 1.0),
             origin=(0.0, 0.0, 0.0), mmap=None):
    """Read a raw [z][y][x] volume of `shape` (depth, height, width)."""
    path = str(path)
    dtype = VOLUME_TYPES.get(str(dtype), str(dtype))
    if dtype not in RAW_TYPES:
        raise InputError(f'unknown raw type "{dtype}": must be {", ".join(RAW_TYPES)}')
    if byteorder not in BYTE_ORDERS:
        raise InputError(f'unknown byte order "{byteorder}": must be little, big or native')
    shape = tuple(int(n) for n in shape)
    if len(shape) != 3 or min(shape) < 1:
        raise InputError(f'a raw volume needs three sizes of at least 1, not {shape}')
    if int(offset) < 0:
        raise InputError(f'the header offset must be 0 or more, not {offset}')
    spacing, origin = _triple('spacing', spacing, positive=True), _triple('origin', origin)
    kind = np.dtype(BYTE_ORDERS[byteorder] + np.dtype(dtype).str[1:])
    expected = int(offset) + int(np.prod(shape)) * kind.itemsize
    with system_errors('read raw file', path), open(path, 'rb') as f:   # the system's reason
        actual = os.fstat(f.fileno()).st_size
    if actual != expected:
        header = f'{offset} bytes of header and ' if offset else ''
        raise FileFormatError(path, f'is {"short" if actual < expected else "too long"}: '
                                    f'{header}{shape[2]}x{shape[1]}x{shape[0]} {dtype} samples '
                                    f'need {expected} bytes, found {actual}', 'raw file')
    if mmap is None:
        mmap = expected > _memory() // 4
    with reading(path, 'raw'), system_errors('read raw file', path):
        if mmap:
            # copy-on-write: a volume may change its samples, the file never changes
            data = np.memmap(path, dtype=kind, mode='c', offset=int(offset), shape=shape)
        else:
            with open(path, 'rb') as f:
                f.seek(int(offset))
                data = native(np.fromfile(f, dtype=kind, count=int(np.prod(shape))).reshape(shape))
    meta = {'format': 'raw', 'datatype': str(dtype), 'byteorder': byteorder,
            'offset': int(offset), 'memory_mapped': bool(mmap)}
    return VolumeData(data, spacing, origin, '', '', path, meta)


def write_raw(volume, path, byteorder='little'):
    """A Volume's samples, x fastest, as uint8 (byte) or float32 (float) in `byteorder`."""
    if byteorder not in ('little', 'big'):
        raise InputError(f'bad byte order "{byteorder}": must be big or little')
    kind = np.dtype(BYTE_ORDERS[byteorder] + np.dtype(VOLUME_TYPES[volume.dtype]).str[1:])
    write_bytes(path, np.ascontiguousarray(volume.require_data()).astype(kind).tobytes(),
                'raw file')


def _triple(name, values, positive=False):
    return tuple(triple(values, f'the {name}', 'dz, dy, dx', positive).tolist())


def _memory():
    try:
        return os.sysconf('SC_PAGE_SIZE') * os.sysconf('SC_PHYS_PAGES')
    except (ValueError, OSError, AttributeError):
        return 1 << 32
