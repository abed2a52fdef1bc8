"""Benchmark: a study on 2 worker processes against the same study on 1, same run.

    python3 benchmarks/bench_studies.py [--quick] [--jobs N]

The study is a slice of Chapter 6's grid sweep (Figs. 6.2-6.9): the unit
sphere on grids 16..48, reconstructed by march, track and tricon and measured
by gsap_abs, pdp and ivp with Chapter 6's 125,000 samples -- 99 points
(--quick: grids 16..31, 48 points, 20,000 samples).  Each worker's start-up
(spawning, importing numpy and scipy: seconds on a loaded machine) counts
against jobs=N, so a study much shorter than a minute shows less speedup.  It runs the study with jobs=1 (in this process,
numerical libraries on one thread, as in a worker) and jobs=N (default 2):
cold, a fresh pool whose start-up counts, and warm, on a pool whose workers
have started.  Each run writes a fresh output; the tables must agree row by
row.  It prints the wall times, the speedups (target: >= 1.7x on a 2-core
machine) and the load average before and after, since other work on the
machine takes cores away.
"""

import argparse
import os
import tempfile
import time

# One thread per process, set before numpy loads: one worker is one core.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from rqs.studies import Study, local_pool, run_study
from rqs.studies.measure import reconstruct_and_measure


def study(quick):
    nsamples = 20000 if quick else 125000
    metrics = {"gsap_abs": {"metric": "gsap", "absolute": True},
               "pdp": {"metric": "pdp", "nsamples": nsamples},
               "ivp": {"metric": "ivp", "nsamples": nsamples}}
    return Study(reconstruct_and_measure, {
        "reference": [{"reference": "sphere", "radius": 1.0}],
        "grid": list(range(16, 32 if quick else 49)),
        "algorithm": ["march", "track", "tricon"]}, fixed={"metrics": metrics}, seed=1)


def timed(s, output, **where):
    start = time.perf_counter()
    result = run_study(s, output, status=False, **where)
    return time.perf_counter() - start, result.rows


def untimed(rows):
    return [{k: v for k, v in r.items() if not k.startswith("seconds_")} for r in rows]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    s = study(args.quick)
    reconstruct_and_measure(s.points()[0], 0)  # import numpy, scipy here before timing
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as directory:
        serial, rows1 = timed(s, os.path.join(directory, "one"), jobs=1)
        cold, rows2 = timed(s, os.path.join(directory, "cold"), jobs=args.jobs)
        with local_pool(args.jobs) as pool:
            warmups = [pool.submit(reconstruct_and_measure, s.points()[0], 0)
                       for _ in range(args.jobs)]
            for future in warmups:
                future.result()
            warm, rows3 = timed(s, os.path.join(directory, "warm"), pool=pool)
    load_after = os.getloadavg()
    assert untimed(rows1) == untimed(rows2) == untimed(rows3), "the tables differ"
    print(f"study of {len(rows1)} points on {os.cpu_count()} cores")
    print(f"  jobs=1                 {serial:8.1f} s")
    print(f"  jobs={args.jobs} (cold pool)     {cold:8.1f} s   speedup {serial / cold:.2f}x")
    print(f"  jobs={args.jobs} (started pool)  {warm:8.1f} s   speedup {serial / warm:.2f}x"
          f"   (target >= 1.7x on 2 cores)")
    print(f"  load average    {load_before[0]:.1f} before, {load_after[0]:.1f} after "
          f"(1-minute; this benchmark alone adds about {args.jobs})")


if __name__ == "__main__":
    main()
