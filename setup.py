"""Build of the optional C kernels of march, track and the contours (rqs.algorithms.native).

Everything else about the package is in pyproject.toml.  The extension is
optional: if it does not compile (no compiler, no Python headers), pip still
installs rqs and march and track use their numpy kernels.
"""

from setuptools import Extension, setup

NATIVE = "rqs/algorithms/native/"

setup(ext_modules=[Extension(
    "rqs.algorithms.native._native",
    sources=[NATIVE + name for name in ("module.c", "march.c", "track.c", "contours.c", "common.c")],
    depends=[NATIVE + "kernels.h"],
    # -ffp-contract=off: no fused multiply-add, so the roundings are numpy's.
    extra_compile_args=["-O3", "-ffp-contract=off", "-std=c11"],
    optional=True,
)])
