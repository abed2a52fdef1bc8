"""Marching squares on a z slice through the compiled kernel (None where it cannot run).

Output as rqs.algorithms.contours._slice_contours_numpy's, bit for bit:
the curves (K, 2) in grid-index x, y and their band ends (K,) int8.
"""

import numpy as np

from rqs.algorithms.native import _native, dtype_code


def slice_contours(data, z, low, high):
    """(curves, bands) of slice z of data[z, y, x]; None when the kernel does not read data."""
    code = dtype_code(data.dtype) if _native is not None else None
    if code is None or data.ndim != 3 or data.size == 0:
        return None
    if data.dtype == bool:
        data = data.view(np.uint8)
    if not data.flags.c_contiguous:
        data = np.ascontiguousarray(data[z:z + 1])
        z = 0
    points, band, lengths = _native.slice_contours(data.reshape(-1), code, *data.shape, int(z),
                                                   float(low), float(high))
    lengths = np.frombuffer(lengths, dtype=np.int64)
    if not len(lengths):
        return [], []
    # Writable copies (callers may edit a curve), one block each, split into views.
    cuts = np.cumsum(lengths)[:-1]
    curves = np.split(np.frombuffer(points, dtype=np.float64).reshape(-1, 2).copy(), cuts)
    bands = np.split(np.frombuffer(band, dtype=np.int8).copy(), cuts)
    return curves, bands
