"""Rerun Chapter 6 of the dissertation: every study, every figure, and docs/chapter6.md.

    python3 scripts/chapter6/run.py            # full settings (about 20 minutes on 2 cores)
    python3 scripts/chapter6/run.py -quick     # coarse axes, few samples (under 2 minutes)

Options: -jobs N (worker processes, default all cores), -scheduler ADDR (a
dask.distributed scheduler; default $RQS_SCHEDULER), -out DIR (the tables,
default out/chapter6[-quick]), -images DIR (the figures, default
docs/images/chapter6 for the full run, else OUT/images), -doc FILE (default
docs/chapter6.md for the full run, else OUT/chapter6.md), -status (a progress
line per study), -note TEXT (a paragraph at the top of the report).  A run
stopped part way resumes where it stopped; -fresh drops the tables of an
earlier run first (do so after changing the library: rows are reused whenever
the point function and seed match).
"""

import argparse
import contextlib
import os
import subprocess
import sys
import time
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import checks  # the script's own folder
import studies
from report import write_report

from rqs.studies import local_pool, plot_study, run_study
from rqs.studies.measure import reconstruction
from rqs.studies.pictures import surface_pictures

ALL = studies.ALGORITHMS
REDUCED = checks.REDUCED  # Figs. 6.10-6.11
SPHERE, CONE = {"reference": "sphere"}, {"reference": "hyperboloid"}


@dataclass(frozen=True)
class Plot:
    number: str
    study: str
    y: str
    x: str
    where: dict
    methods: tuple
    title: str
    dense: bool = False  # the rows against a dense volume (Sec. 6.3.1), else the others


PLOTS = [
    Plot("6.2", "grid", "gsap_abs", "grid", SPHERE, ("march", "track", "tricon"),
         "GSAP_abs on sphere data"),
    Plot("6.3", "grid", "gsap_abs", "grid", CONE, ("march", "track", "tricon"),
         "GSAP_abs on cone data"),
    Plot("6.6", "grid", "pdp", "grid", SPHERE, ALL, "PDP on sphere data"),
    Plot("6.7", "grid", "pdp", "grid", CONE, ALL, "PDP on cone data"),
    Plot("6.8", "grid", "ivp", "grid", SPHERE, ALL, "IVP on sphere data, grid varied"),
    Plot("6.9", "grid", "ivp", "grid", CONE, ALL, "IVP on cone data, grid varied"),
    Plot("6.10", "grid", "ivp", "grid", SPHERE, (REDUCED, "splcon"),
         "IVP on sphere data, tricon at splcon's K"),
    Plot("6.11", "grid", "ivp", "grid", CONE, (REDUCED, "splcon"),
         "IVP on cone data, tricon at splcon's K"),
    Plot("6.12", "tau_sphere", "ivp", "tau", SPHERE, ALL, "IVP on sphere data, tau varied"),
    Plot("6.13", "tau_hyperboloid", "ivp", "tau", CONE, ALL,
         "IVP on hyperboloid data, tau varied"),
    Plot("6.14b", "sheets", "gsap_rel", "grid", CONE, ("march", "track"),
         "Relative gsap of the two-sheet hyperboloid"),
    Plot("6.15", "resampled_grid", "ivp", "grid", SPHERE, ALL,
         "IVP on volume sphere data (grid varied)", dense=True),
    Plot("6.16", "resampled_grid", "ivp", "grid", CONE, ALL,
         "IVP on volume cone data (grid varied)", dense=True),
    Plot("6.17", "resampled_tau", "ivp", "tau", SPHERE, ALL,
         "IVP on volume sphere data (tau varied)", dense=True),
    Plot("6.18", "resampled_tau", "ivp", "tau", CONE, ALL,
         "IVP on volume hyperboloid data (tau varied)", dense=True),
    Plot("6.19", "real_grid", "ivp", "resample", {}, ALL,
         "IVP on the irregular volume, grid varied"),
]


def _rows(results, plot):
    return [r for r in results[plot.study]
            if all(r.get(k) == v for k, v in plot.where.items())
            and r["method"] in plot.methods and ("dense" in r) == plot.dense]


def draw_plots(results, images):
    files = {}
    for plot in PLOTS:
        name = f"fig{plot.number.replace('.', '_')}"
        paths = plot_study(_rows(results, plot), plot.x, plot.y,
                           os.path.join(images, name + ".png"), series="method",
                           title=f"Fig. {plot.number}: {plot.title}")
        files[plot.number] = paths[0]
    return files


def draw_pictures(s, images):
    """Figs. 6.4, 6.14 and 6.21: reconstructions as pictures."""
    files = {}
    grids = (62, 65, 68, 71) if s.name == "full" else (22, 25, 28, 31)
    panels = [(f"tricon, {n}³", reconstruction({**studies.SPHERE, "grid": n,
                                                  "algorithm": "tricon"})[1]) for n in grids]
    files["6.4"] = os.path.join(images, "fig6_4.png")
    surface_pictures(panels, files["6.4"], elevation=35)
    grid = 64 if s.name == "full" else 32
    panels = [(f"{a}, {grid}³, tau {s.sheet_tau}",
               reconstruction({**studies.CONE, "grid": grid, "tau": s.sheet_tau,
                               "algorithm": a})[1]) for a in ("march", "track")]
    files["6.14"] = os.path.join(images, "fig6_14.png")
    surface_pictures(panels, files["6.14"], elevation=10)
    real = dict(studies.REAL, tau=s.real_tau, resample=s.real_tau_factor)
    panels = [(a, reconstruction({**real, "algorithm": a})[1])
              for a in ("march", "splcon", "track", "tricon")]
    files["6.21"] = os.path.join(images, "fig6_21.png")
    surface_pictures(panels, files["6.21"], elevation=20, azimuth=-120)
    return files


def run_studies(s, out, jobs, scheduler, status):
    """Run every study, all on one pool of workers (they start once); rows by study."""
    results, seconds = {}, {}
    with local_pool(jobs) as pool:
        for name, study in studies.studies(s).items():
            result = run_study(study, os.path.join(out, name), pool=pool,
                               scheduler=scheduler, status=status)
            for row in result.rows:
                row["method"] = studies.method(row)
            results[name] = result.rows
            seconds[name] = (result.seconds, len(result.rows), result.computed,
                             len(result.failed))
    return results, seconds


def verdicts(results):
    dense = [r for r in results["resampled_tau"] if "dense" in r]
    exact = [r for r in results["resampled_tau"] if "dense" not in r]
    table, stats = checks.table_6_1(results["real_tau"])
    return {
        "6.2": checks.gsap_grid(results["grid"]),
        "6.6": checks.pdp_grid(results["grid"]),
        "6.8": checks.ivp_grid(results["grid"]),
        "6.10": checks.reduced_tricon(results["grid"]),
        "6.12": checks.tau_varied(results["tau_sphere"], results["tau_hyperboloid"]),
        "6.14": checks.two_sheets(results["sheets"]),
        "6.15": checks.resampled_like_analytic(results["resampled_grid"], results["grid"]),
        "6.17": checks.resampled_like_analytic(dense, exact, x="tau"),
        "6.19": checks.irregular(results["real_grid"]),
        "table": table,
    }, stats


def main(argv=None):
    parser = argparse.ArgumentParser(prog="run.py", prefix_chars="-",
                                     description="Rerun Chapter 6 and write its report.")
    parser.add_argument("-quick", action="store_true", help="coarse axes, few samples")
    parser.add_argument("-jobs", type=int, default=None)
    parser.add_argument("-scheduler", default=None)
    parser.add_argument("-out", default=None)
    parser.add_argument("-images", default=None)
    parser.add_argument("-doc", default=None)
    parser.add_argument("-status", action="store_true")
    parser.add_argument("-fresh", action="store_true", help="drop an earlier run's tables")
    parser.add_argument("-note", default="", help="a paragraph put at the top of the report")
    args = parser.parse_args(argv)
    s = studies.QUICK if args.quick else studies.FULL
    out = args.out or os.path.join("out", "chapter6" + ("-quick" if args.quick else ""))
    images = args.images or (os.path.join(out, "images") if args.quick
                             else os.path.join("docs", "images", "chapter6"))
    doc = args.doc or (os.path.join(out, "chapter6.md") if args.quick
                       else os.path.join("docs", "chapter6.md"))
    if args.fresh:
        for name in studies.studies(s):
            for ext in (".csv", ".jsonl", ".study.json"):
                with contextlib.suppress(FileNotFoundError):
                    os.remove(os.path.join(out, name + ext))
    start = time.perf_counter()
    results, seconds = run_studies(s, out, args.jobs, args.scheduler, args.status)
    files = draw_plots(results, images)
    files.update(draw_pictures(s, images))
    found, stats = verdicts(results)
    wall = time.perf_counter() - start
    write_report(doc, s, out, files, found, stats, seconds, wall, args.jobs, _commit(),
                 args.note)
    print(f"chapter 6 ({s.name}): {sum(n for _, n, _, _ in seconds.values())} points in "
          f"{wall:.0f} s; report {doc}")
    return results, found


def _commit():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True,
                              cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


if __name__ == "__main__":
    main()
