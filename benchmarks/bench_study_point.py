"""Benchmark (issue 15): spline metrics, contour algorithms and a whole study point.

    python3 benchmarks/bench_study_point.py [--quick]

CPU seconds (time.process_time) of one call each, so the figures mean the same
on a loaded shared machine as on an idle one; everything runs on one thread
(RQS_THREADS=1 for march and track) in this one process.  Three parts:

The field is the sphere F = |x|² − 0.8² sampled as a float volume over
[−1, 1]³, the band F in [−1, 0] (the ball; its surface is closed and clear of
the box's walls).

1. Spline metrics: splcon at 128³ with 128 points a contour: 12,928 patches,
   the size of the brain surface of issue 15 (13,100); then gsap, pdp and ivp
   at 125,000 samples (seed 1).  vp needs a closed mesh (design note 11): on a
   spline it refuses at once.  Target ≤ 2 s each.
2. Contours at 256³: rawcon, tricon, splcon (25 points a contour).  Targets ≤ 1 s.
3. A study point: the sphere sampled at 128³, reconstructed by each algorithm,
   then gsap, vp, pdp and ivp at 125,000 samples; seconds per step (n/a: the
   metric refuses that surface, e.g. vp on a spline).

Run it on an old checkout (PYTHONPATH=old/tree) for the before figures.
"""

import os
import sys
import time

os.environ.setdefault("RQS_THREADS", "1")

import rqs

SAMPLES = 125_000
RADIUS = 0.8
BAND = (-1.0, 0.0)


def cpu(fn):
    """(result or the error's class name, CPU seconds) of one call."""
    t0 = time.process_time()
    try:
        result = fn()
    except rqs.RQSError as error:
        result = type(error).__name__
    return result, time.process_time() - t0


def metrics(reference, surface):
    """CPU seconds of gsap, vp, pdp, ivp on one surface (None where the metric refuses)."""
    calls = {
        "gsap": lambda: rqs.gsap(reference, surface),
        "vp": lambda: rqs.vp(reference, surface),
        "pdp": lambda: rqs.pdp(reference, surface, nsamples=SAMPLES, seed=1),
        "ivp": lambda: rqs.ivp(reference, surface, nsamples=SAMPLES, seed=1),
    }
    out = {}
    for name, call in calls.items():
        result, seconds = cpu(call)
        out[name] = (seconds, result)
    return out


def spline_metrics():
    sphere = rqs.sphere(radius=RADIUS)
    volume = rqs.Volume.from_function(sphere, (128, 128, 128), "float")
    spline, seconds = cpu(lambda: rqs.splcon(volume, *BAND, npts=128))
    print(f"splcon sphere 128^3 -npts 128: {spline.npatches} patches, {seconds:.2f} s")
    for name, (seconds, result) in metrics(sphere, spline).items():
        value = getattr(result, "value", result)
        print(f"  {name:5} {seconds:7.2f} s  (target 2 s)  -> {value}")


def contours(n):
    volume = rqs.Volume.from_function(rqs.sphere(radius=RADIUS), (n, n, n), "float")
    for name in ("rawcon", "tricon", "splcon"):
        algorithm = getattr(rqs, name)
        _, seconds = cpu(lambda: algorithm(volume, *BAND))  # noqa: B023 (called at once)
        print(f"  {name:6} {n}^3 {seconds:7.2f} s  (target 1 s)")


def study_point(n):
    sphere = rqs.sphere(radius=RADIUS)
    volume, sample = cpu(lambda: rqs.Volume.from_function(sphere, (n, n, n), "float"))
    print(f"study point: sphere sampled at {n}^3 in {sample:.2f} s; CPU s per step")
    print(f"  {'algorithm':9} {'build':>6} {'gsap':>6} {'vp':>6} {'pdp':>6} {'ivp':>6} "
          f"{'total':>6}")
    for name in ("march", "track", "tricon", "splcon"):
        algorithm = getattr(rqs, name)
        surface, build = cpu(lambda: algorithm(volume, *BAND))  # noqa: B023 (called at once)
        steps = metrics(sphere, surface)
        cells = " ".join(f"{s:6.2f}" if not isinstance(r, str) else f"{'n/a':>6}"
                         for s, r in steps.values())
        total = sample + build + sum(s for s, _ in steps.values())
        print(f"  {name:9} {build:6.2f} {cells} {total:6.2f}")


def main(quick=False):
    print(f"rqs from {os.path.dirname(rqs.__file__)}; load average "
          f"{' '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} cores")
    spline_metrics()
    print("contours:")
    contours(128 if quick else 256)
    study_point(64 if quick else 128)


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
