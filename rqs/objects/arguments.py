"""The one check of a point, spacing or origin argument: three finite numbers."""

import numpy as np

from rqs.errors import InputError


def triple(value, what, order="x, y, z", positive=False):
    """`value` as a (3,) float64 array of finite numbers (all > 0 where `positive`), else
    an InputError: '{what} must be three finite numbers ({order}), not VALUE'."""
    try:
        p = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        p = np.empty(0)
    if p.shape != (3,) or not np.all(np.isfinite(p)) or (positive and np.any(p <= 0)):
        need = "positive" if positive else "finite"
        raise InputError(f"{what} must be three {need} numbers ({order}), not {value!r}")
    return p
