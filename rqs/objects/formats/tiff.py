"""TIFF stacks (.tif, .tiff; one page per z slice, ImageJ hyperstacks) through tifffile.

The stack is read as [z][y][x] (pages, rows, columns: rows run down the image, so y
grows downward as in the file). Spacing comes from XResolution/YResolution (pixels
per unit) and ImageJ's `spacing` for z, in ImageJ's `unit` (micron -> 'um'), or in
mm when ResolutionUnit is inch or centimetre; without them it is 1 and the unit
unknown. The origin is 0. A time axis (ImageJ's T) is the frame axis; colour
(samples or channels > 1) is refused: rqs volumes are scalar.
"""

import contextlib
import logging

import numpy as np

from rqs.errors import FileFormatError
from rqs.objects.formats.extras import require
from rqs.objects.formats.fileerrors import check_dtype, check_file, reading
from rqs.objects.formats.orient import frame_index, native
from rqs.objects.formats.volumedata import VolumeData

_UNITS = {'micron': 'um', '\u00b5m': 'um', 'um': 'um', 'nm': 'nm', 'mm': 'mm', 'cm': 'cm',
          'm': 'm', 'meter': 'm', 'pixel': '', '': ''}
_PER_MM = {2: 25.4, 3: 10.0}     # TIFF ResolutionUnit inch, centimetre: mm per unit


def read_tiff(path, frame=None):
    """Read a TIFF stack as [z][y][x]; a stack with a time axis needs `frame`."""
    tifffile = require('tifffile', 'reading TIFF stacks')
    path = str(path)
    check_file(path)
    with reading(path, 'TIFF'), _complaints(path):
        with tifffile.TiffFile(path) as tif:
            series = tif.series[0]
            axes, data = series.axes, series.asarray()
            page = tif.pages[0]
            imagej = tif.imagej_metadata or {}
            resolution = (_ratio(page.tags, 'XResolution'), _ratio(page.tags, 'YResolution'))
            tags = page.tags
            unit_code = int(tags['ResolutionUnit'].value) if 'ResolutionUnit' in tags else 2
    check_dtype(path, data.dtype)
    data = _stack(path, data, axes)
    data = data[frame_index(path, data.shape, frame)]
    spacing, units = _spacing(resolution, unit_code, imagej)
    meta = {'format': 'tiff', 'datatype': str(data.dtype), 'axes': axes, 'frame': frame}
    return VolumeData(native(np.ascontiguousarray(data)), spacing, (0.0, 0.0, 0.0), units, '',
                      path, meta)


@contextlib.contextmanager
def _complaints(path):
    """tifffile logs, rather than raises, a page it cannot reach (a truncated file)
    and then returns fewer pages: make that an error."""
    records = []
    handler = logging.Handler(logging.WARNING)
    handler.emit = records.append
    logger = logging.getLogger('tifffile')
    logger.addHandler(handler)
    propagate, logger.propagate = logger.propagate, False
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.propagate = propagate
    if records:
        raise FileFormatError(path, 'is damaged or truncated (its pages and the data disagree): '
                                    + records[0].getMessage())


def _ratio(tags, name):
    if name not in tags:
        return None
    value = tags[name].value
    number = value[0] / value[1] if isinstance(value, tuple) else float(value)
    return number if number > 0 else None


def _stack(path, data, axes):
    """`data` as [z][y][x], or [z][y][x][t] with the time axis last for frame_index."""
    keep = [a for a, n in zip(axes, data.shape) if n > 1 or a in 'YX']
    data = data.reshape([n for a, n in zip(axes, data.shape) if a in keep])
    axes = ''.join(keep)
    colour = [a for a in axes if a in 'SC']
    if colour == ['C'] and 'Z' not in axes:
        # tifffile.imwrite(imagej=True) of a 3-D array without axes makes its first axis
        # channels: most often slices that were meant
        n = data.shape[axes.index('C')]
        raise FileFormatError(path, f'has {n} channels and no slices ({axes} axes, shape '
                                    f'{data.shape}); rqs reads stacks of slices (ZYX): if the '
                                    'channels are slices, write the stack with axes ZYX '
                                    '(tifffile: metadata={"axes": "ZYX"})')
    if colour:
        raise FileFormatError(path, f'has colour ({axes} axes, shape {data.shape}); '
                                    'rqs reads scalar (grey) stacks')
    if not axes.endswith('YX') or len(axes) > 4 or (len(axes) == 4 and axes[0] != 'T'):
        raise FileFormatError(path, f'has axes {axes} (shape {data.shape}); rqs reads '
                                    'stacks of pages (ZYX) and their time series (TZYX)')
    if len(axes) == 4:
        return np.moveaxis(data, 0, 3)
    return data


def _spacing(resolution, unit_code, imagej):
    """(dz, dy, dx) and their unit."""
    dz = float(imagej.get('spacing', 1.0))
    dy, dx = (1.0 / r if r else 1.0 for r in resolution[::-1])
    if imagej.get('unit') is not None:
        return (dz, dy, dx), _UNITS.get(str(imagej['unit']).lower(), str(imagej['unit']))
    if unit_code in _PER_MM and any(resolution):
        per_mm = _PER_MM[unit_code]
        return (dz, dy * per_mm, dx * per_mm), 'mm'
    return (dz, dy, dx), ''
