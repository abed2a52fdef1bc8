"""What every reconstruction takes: a threshold band and a volume's grid.

A grid node is inside when low <= v <= high (design note 7; NaN is outside).
Thresholds are in the volume's own units: byte levels 0..255 for a byte
volume, values for a float volume; ±inf leaves the band open at that end.
"""

import math

from rqs.errors import InputError, ParameterError

DEFAULT_LOW = 0.0
DEFAULT_HIGH = 255.0


def band_ends(low, high):
    """The band's ends as floats; ParameterError for one that is not a number, or NaN.
    An inverted band is allowed here (the *_array kernels give it an empty surface)."""
    ends = []
    for name, value in (("low", low), ("high", high)):
        ends.append(real(name, value))
        if math.isnan(ends[-1]):
            raise ParameterError(f"{name} must be a number, not NaN", name)
    return tuple(ends)


def check_band(low, high):
    """band_ends, and ParameterError for an inverted band (a slip, not a band the data miss)."""
    low, high = band_ends(low, high)
    if low > high:
        raise ParameterError(f"low {low!r} is greater than high {high!r}: "
                             "the threshold band is empty", "low", "high")
    return low, high


def real(name, value):
    """`value` as a float; ParameterError naming `name` for text, None, a list, ..."""
    import numbers

    if isinstance(value, numbers.Real) or (hasattr(value, "dtype") and getattr(value, "ndim", 1) == 0
                                           and value.dtype.kind in "biuf"):
        return float(value)
    raise ParameterError(f"{name} must be a number, not {value!r}", name)


def integer(name, value):
    """`value` as an int; ParameterError for 1.5, "3", True, None, ..."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(f"{name} must be an integer, not {value!r}", name)
    return int(value)


def check_progress(progress):
    """ParameterError unless `progress` is None or callable(done, total)."""
    if progress is not None and not callable(progress):
        raise ParameterError(f"progress must be a function progress(done, total) or None, "
                             f"not {progress!r}", "progress")


def volume_arrays(volume, spacing=None, origin=None):
    """(data[z, y, x], spacing (dx, dy, dz), origin (x0, y0, z0)) of a Volume or an array.

    A Volume supplies its own spacing and origin; for a bare array the
    defaults are unit spacing and the origin at 0 (design note 5).  A 2-d
    array is one slice.  Anything but 2 or 3 axes, samples that are not
    numbers, or a bad spacing or origin is an InputError (grid_arrays).
    """
    if volume is None or getattr(volume, "kind", None) in ("function", "surface"):
        what = "None" if volume is None else f"a {type(volume).__name__} ({volume.kind})"
        raise InputError(f"expected a Volume or an array data[z, y, x], not {what}")
    data = volume if is_array(volume) else volume.data
    if data is None:
        raise InputError("the volume has no data (it was destroyed)")
    if spacing is None:
        spacing = getattr(volume, "spacing", (1.0, 1.0, 1.0))
    if origin is None:
        origin = getattr(volume, "origin", (0.0, 0.0, 0.0))
    return grid_arrays(data, spacing, origin, slices=True)


def grid_arrays(data, spacing, origin, slices=False):
    """data as a numeric 3-d array (a 2-d one as one slice where `slices`), spacing
    (dx, dy, dz) three positive numbers, origin (x0, y0, z0) three finite ones."""
    import numpy as np

    from rqs.objects.arguments import triple

    data = np.asarray(data)
    if data.ndim == 2 and slices:
        data = data[np.newaxis]
    if data.ndim != 3:
        raise InputError(f"expected a 3-d array data[z, y, x], got shape {data.shape}")
    if data.dtype.kind not in "biuf":
        raise InputError(f"the samples must be numbers, not {data.dtype} values")
    spacing = triple(spacing, "the spacing")
    if ((spacing < 0) | ((spacing == 0) & (np.array(data.shape[::-1]) > 1))).any():
        raise InputError(f"the spacing must be positive (x, y, z) on every axis with more "
                         f"than one node, not {tuple(spacing.tolist())}")
    return data, spacing, triple(origin, "the origin")


def is_array(volume):
    """Whether `volume` is a bare array rather than a Volume (an ndarray has a .data too)."""
    import numpy as np

    return isinstance(volume, np.ndarray) or not hasattr(volume, "data")


def owner(volume):
    """The Volume a surface made from `volume` records as its source (None for an array)."""
    return None if is_array(volume) else volume
