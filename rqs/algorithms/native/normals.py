"""Trilinear grey-level gradients through the compiled kernel (None where it cannot run).

Same output, bit for bit, as rqs.algorithms.normals._gradient_at_numpy.
"""

import numpy as np

from rqs.algorithms.native import _native, dtype_code


def gradient_at(data, points, spacing):
    """(K, 3) gradients at finite points (K, 3) in index x, y, z; None if the kernel can't."""
    code = dtype_code(data.dtype) if _native is not None else None
    if code is None or data.ndim != 3 or data.size == 0:
        return None
    points = np.ascontiguousarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3 or not np.isfinite(points).all():
        return None
    if data.dtype == bool:
        data = data.view(np.uint8)
    data = np.ascontiguousarray(data)
    out = np.empty_like(points)
    _native.gradient_at(data.reshape(-1), code, *data.shape, points,
                        tuple(float(h) for h in spacing), out)
    return out
