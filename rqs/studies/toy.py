"""A cheap point function to try the engine with: the area of a disk by Monte Carlo.

    from rqs.studies import Study, run_study
    from rqs.studies.toy import disk_area
    study = Study(disk_area, {"radius": [0.5, 1.0], "nsamples": [1000, 10000]}, seed=1)
    run_study(study, "disk").rows

It follows the contract every point function does: a top-level function of
the point's parameters and its seed, returning its row's results -- a value
with its 95% half-width (``area``, ``area_error``) and the seconds each stage
took (``seconds_<stage>``).
"""

import time


def disk_area(params, seed):
    """Monte Carlo area of the disk ``radius`` from ``nsamples`` points in its square."""
    import numpy as np

    start = time.perf_counter()
    radius = float(params["radius"])
    n = int(params.get("nsamples", 10000))
    points = np.random.default_rng(seed).uniform(-radius, radius, size=(n, 2))
    hits = (points ** 2).sum(axis=1) <= radius ** 2
    square = (2 * radius) ** 2
    return {
        "area": square * hits.mean(),
        "area_error": 1.96 * square * hits.std(ddof=1) / np.sqrt(n),
        "exact": np.pi * radius ** 2,
        "seconds_sample": time.perf_counter() - start,
    }
