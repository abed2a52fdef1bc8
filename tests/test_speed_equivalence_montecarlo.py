"""Monte Carlo on all cores (issue 15) returns exactly what one core returns.

montecarlo.on_all_cores evaluates a metric's error function over row blocks in
threads; the mesh distance queries its KD-tree with workers=-1.  Same seed,
same samples, same order of accumulation: pdp and ivp on 1 and on 3 threads
must agree bit for bit, on analytic and on volume references, meshes and splines.
"""

import numpy as np
import pytest

import rqs
from rqs.metrics.montecarlo import MIN_ROWS_PER_THREAD, on_all_cores


@pytest.fixture(scope="module")
def surfaces():
    sphere = rqs.sphere(radius=0.8)
    volume = rqs.Volume.from_function(sphere, (24, 24, 24), "float")
    return sphere, volume, rqs.march(volume, -1.0, 0.0), rqs.splcon(volume, -1.0, 0.0)


def test_blocks_are_evaluated_apart_and_joined_in_order(monkeypatch):
    monkeypatch.setenv("RQS_THREADS", "3")
    calls = []

    def row_sums(points):
        calls.append(len(points))
        return points.sum(axis=1)

    points = np.random.default_rng(0).random((3 * MIN_ROWS_PER_THREAD + 5, 3))
    assert np.array_equal(on_all_cores(row_sums, points), points.sum(axis=1))
    assert sorted(calls) == [MIN_ROWS_PER_THREAD + 1] + [MIN_ROWS_PER_THREAD + 2] * 2
    calls.clear()
    on_all_cores(row_sums, points[: MIN_ROWS_PER_THREAD + 1])  # too few rows for two threads
    assert calls == [MIN_ROWS_PER_THREAD + 1]


@pytest.mark.parametrize("reference_kind", ["function", "volume"])
@pytest.mark.parametrize("surface_kind", ["mesh", "spline"])
@pytest.mark.parametrize("metric", ["pdp", "ivp"])
def test_one_and_several_threads_give_identical_results(monkeypatch, surfaces, metric,
                                                        surface_kind, reference_kind):
    sphere, volume, mesh, spline = surfaces
    surface = mesh if surface_kind == "mesh" else spline
    reference = sphere if reference_kind == "function" else volume
    if reference_kind == "volume" and surface_kind == "spline":
        reference = rqs.Volume.from_function(  # a wider grid: the spline bulges past the box
            rqs.sphere(radius=0.8, world=((-1.2,) * 3, (1.2,) * 3)), (30, 30, 30), "float")
    results = []
    for threads in ("1", "3"):
        monkeypatch.setenv("RQS_THREADS", threads)
        results.append(getattr(rqs, metric)(reference, surface, nsamples=60_000, seed=5))
    one, several = results
    assert (one.value, one.error) == (several.value, several.error)
