"""Compiled kernels of march, track and the slice contours (optional), numpy the fallback.

The C extension ``_native`` (sources here: march.c, track.c, contours.c,
common.c, module.c) is built when rqs is installed (setup.py marks it
optional, so a machine without a compiler still installs).  If it is absent
or fails to load, the numpy kernels run instead (rqs.algorithms._mc_kernel,
_track_kernel, contours._slice_contours_numpy, normals._gradient_at_numpy),
which give the same output bit for bit: they are the reference the tests
hold the C kernels to.  Wrappers: march.py, track.py, contours.py, normals.py.

    available()       True when the compiled kernels are in use
    implementation()  "C" or "numpy"
    threads()         worker threads march uses (RQS_THREADS, else the cores)
"""

import os

# The interface of _native this wrapper calls (module.c's INTERFACE).
INTERFACE = 4

try:
    from rqs.algorithms.native import _native
except ImportError:     # not built (no compiler at install) or not loadable here
    _native = None
if getattr(_native, "INTERFACE", None) != INTERFACE:     # a stale build: not used
    _native = None

# numpy dtype names the kernels read, numbered as module.c's T_* codes.
DTYPES = ("uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64")


def available():
    """Whether the compiled kernels loaded (else march and track use numpy)."""
    return _native is not None


def implementation():
    """Name of the kernels march and track run: "C" or "numpy"."""
    return "C" if available() else "numpy"


def threads():
    """Worker threads for march: $RQS_THREADS, else the cores this process may use."""
    value = os.environ.get("RQS_THREADS", "").strip()
    if value:
        if not value.isdigit() or int(value) < 1:
            from rqs.errors import InputError
            raise InputError(f"RQS_THREADS must be a number of threads (1 or more), not {value!r}")
        return int(value)
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def dtype_code(dtype):
    """The kernels' code for a numpy dtype, or None when they do not read it (numpy runs)."""
    if _native is None or not dtype.isnative:
        return None
    name = "uint8" if dtype.name == "bool" else dtype.name
    return DTYPES.index(name) if name in DTYPES else None


def thresholds_of(dtype, band):
    """band_thresholds' (low_t, high_t) as two finite-or-infinite numbers for the C band test."""
    import numpy as np

    lo_t, hi_t = band
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        return (float(info.min) if lo_t is None else float(lo_t),
                float(info.max) if hi_t is None else float(hi_t))
    return (-np.inf if lo_t is None else float(lo_t), np.inf if hi_t is None else float(hi_t))
