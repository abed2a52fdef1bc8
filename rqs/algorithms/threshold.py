"""What every reconstruction takes: a threshold band and a volume's grid.

A grid node is inside when low <= v <= high (design note 7; NaN is outside).
Thresholds are in the volume's own units: byte levels 0..255 for a byte
volume, values for a float volume; ±inf leaves the band open at that end.
"""

import math

from rqs.errors import InputError, ParameterError

DEFAULT_LOW = 0.0
DEFAULT_HIGH = 255.0


def check_band(low, high):
    """ParameterError for a NaN end or an inverted band (a slip, not a band the data miss)."""
    for name, value in (("low", low), ("high", high)):
        if math.isnan(value):
            raise ParameterError(f"{name} must be a number, not NaN", name)
    if low > high:
        raise ParameterError(f"low {float(low)!r} is greater than high {float(high)!r}: "
                             "the threshold band is empty", "low", "high")


def volume_arrays(volume, spacing=None, origin=None):
    """(data[z, y, x], spacing (dx, dy, dz), origin (x0, y0, z0)) of a Volume or an array.

    A Volume supplies its own spacing and origin; for a bare array the
    defaults are unit spacing and the origin at 0 (design note 5).  A 2-d
    array is one slice.  Anything but 2 or 3 axes is an InputError.
    """
    import numpy as np

    data = volume if is_array(volume) else volume.data
    if data is None:
        raise InputError("the volume has no data (it was destroyed)")
    if spacing is None:
        spacing = getattr(volume, "spacing", (1.0, 1.0, 1.0))
    if origin is None:
        origin = getattr(volume, "origin", (0.0, 0.0, 0.0))
    data = np.asarray(data)
    if data.ndim == 2:
        data = data[np.newaxis]
    if data.ndim != 3:
        raise InputError(f"expected a 3-d array data[z, y, x], got shape {data.shape}")
    return data, np.asarray(spacing, dtype=np.float64), np.asarray(origin, dtype=np.float64)


def is_array(volume):
    """Whether `volume` is a bare array rather than a Volume (an ndarray has a .data too)."""
    import numpy as np

    return isinstance(volume, np.ndarray) or not hasattr(volume, "data")


def owner(volume):
    """The Volume a surface made from `volume` records as its source (None for an array)."""
    return None if is_array(volume) else volume
