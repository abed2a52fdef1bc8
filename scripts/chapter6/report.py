"""docs/chapter6.md: for each figure the dissertation's claim, our figure and the verdict."""

import os
import platform

SECTIONS = [
    ("Figs. 6.2–6.4 — gsap_abs, grid varied (Sec. 6.2.1)", ("6.2", "6.3", "6.4"), "6.2",
     ("In general, as the density of the grid increases the algorithms perform better with "
     "respect to gsap_abs. […] We see, however, that the value of gsap_abs oscillates up and "
     "down for the contour triangulation algorithm. […] Each of these reconstructions are "
     "missing the “north and south poles” of the sphere.")),
    ("Figs. 6.6–6.7 — pdp, grid varied (Sec. 6.2.2)", ("6.6", "6.7"), "6.6",
     ("As the sampling grid becomes more dense, the algorithms perform better with respect to "
     "the metric being investigated. We also see that the following order (with respect to "
     "decreasing performance) is maintained in both figures; marching cubes, contour "
     "triangulation, spline lofted contour, and surface tracking.")),
    ("Figs. 6.8–6.9 — ivp, grid varied (Sec. 6.2.3)", ("6.8", "6.9"), "6.8",
     ("The results are very similar to those shown in Figure 6.6 and Figure 6.7. […] the "
     "contour triangulation algorithm performs better than the spline lofted contour "
     "algorithm.")),
    ("Figs. 6.10–6.11 — ivp, tricon with splcon's K contour points (Sec. 6.2.3)",
     ("6.10", "6.11"), "6.10",
     ("If we also reduce the number of points in the contour for the triangulation algorithm "
     "it now performs worse than the spline method.")),
    ("Figs. 6.12–6.13 — ivp, τ varied (Sec. 6.2.4)", ("6.12", "6.13"), "6.12",
     ("In general, as the size of the objects increase, the reconstruction algorithms perform "
     "better. […] For smaller objects, we see that the spline lofted contour algorithm "
     "performed better than the triangulated contour algorithm.")),
    ("Fig. 6.14 — the hyperboloid of two sheets by surface tracking (Sec. 6.2.4)",
     ("6.14", "6.14b"), "6.14",
     ("The surface tracking algorithm only reconstructs one sheet of the hyperboloid of two "
     "sheets. […] The gsap metric, for example, would have shown that the surface tracking "
     "algorithm produced a reconstruction of the hyperboloid of two sheets whose surface area "
     "was always approximately half that of the ideal reconstruction.")),
    ("Figs. 6.15–6.16 — ivp against a dense volume, grid varied (Sec. 6.3.1)",
     ("6.15", "6.16"), "6.15",
     ("If we compare these results with those shown in Figure 6.8 and Figure 6.9, we see that "
     "they are nearly identical.")),
    ("Figs. 6.17–6.18 — ivp against a 256³ volume resampled to 128³, τ varied (Sec. 6.3.1)",
     ("6.17", "6.18"), "6.17",
     ("Again, we see that the results are nearly identical to the corresponding analytic "
     "results shown in Figure 6.12 and Figure 6.13.")),
    ("Figs. 6.19–6.21 — ivp on irregular data, grid varied (Sec. 6.3.2)", ("6.19", "6.21"),
     "6.19",
     ("The contour lofting algorithm performs better than the contour triangulation algorithm. "
     "[…] for the first time, the surface tracking algorithm out performed both contour "
     "algorithms.")),
]

TABLE_CLAIM = ("On average the ordering (e.g., in order of decreasing performance; marching "
               "cubes, contour triangulation, contour lofting, surface tracking) that we saw in "
               "previous figures is generally preserved. […] the following order is maintained "
               "with respect to the standard deviation; marching cubes, surface tracking, "
               "contour triangulation, contour lofting.")

SETUP = """\
Every study evaluates `rqs.studies.measure.reconstruct_and_measure` over its axes
(`scripts/chapter6/studies.py`): the analytic functions on Sec. 6.2's box
(−1.5, −1.5, −1.5)..(1.5, 1.5, 1.5) — the sphere of radius 1 and the hyperboloid of radius 1
at height 1 (at τ = 0 the double cone) — sampled into float volumes, the isosurface F = τ
reconstructed from the band [min, τ], and measured against the function (Sec. 6.3: against
the dense volume). pdp and ivp use {nsamples} Monte Carlo samples with a seed derived from
each point's parameters. Sec. 6.3.2's CFD sets are not available; nibabel's sample T1 brain
(`anatomical.nii`, 33×41×25 at 2 mm, quantized to bytes as the CFD sets were) stands in for
an irregular volume, with the isosurface at intensity {real_tau:g}. The tables of every study
are `{out}/*.csv` (and `.jsonl`) after a run.
"""


def _rel(path, doc):
    return os.path.relpath(path, os.path.dirname(os.path.abspath(doc)) or ".")


def write_report(doc, s, out, files, found, stats, seconds, wall, jobs, commit, note=""):
    lines = ["# Chapter 6, rerun", "",
             "Written by `python3 scripts/chapter6/run.py"
             + (" -quick" if s.name == "quick" else "") + "` (issue 13): for each figure of "
             "the dissertation's Chapter 6, its claim, our figure from the same experiment, "
             "and a verdict — holds, holds in part, or does not hold — with the reason.", "",
             (f"Settings **{s.name}**; commit {commit}; {wall / 60:.1f} minutes on "
              f"{os.cpu_count()} cores ({jobs or 'all'} workers, {platform.machine()})."), "",
             *([f"**Note.** {note}", ""] if note else []),
             SETUP.format(nsamples=f"{s.nsamples:,}", real_tau=s.real_tau, out=out), "",
             "| study | points | computed now | failed | seconds |", "|---|---|---|---|---|"]
    for name, (secs, points, computed, failed) in seconds.items():
        lines.append(f"| {name} | {points} | {computed} | {failed} | {secs:.0f} |")
    lines.append("")
    for title, figures, key, claim in SECTIONS:
        verdict = found[key]
        lines += [f"## {title}", "", f"> {claim}", ""]
        lines += [f"![Fig. {n}]({_rel(files[n], doc)})" for n in figures if n in files]
        lines += ["", f"**Verdict: {verdict.verdict}.** {verdict.reason}", ""]
    table = found["table"]
    lines += ["## Table 6.1 — ivp on irregular data, τ varied (Sec. 6.3.2)", "",
              f"> {TABLE_CLAIM}", "",
              "| | " + " | ".join(stats) + " |", "|---|" + "---|" * len(stats),
              "| mean | " + " | ".join(f"{m:.4e}" for m, _, _ in stats.values()) + " |",
              "| std. dev. | " + " | ".join(f"{d:.4e}" for _, d, _ in stats.values()) + " |",
              "| τ values measured | " + " | ".join(str(n) for _, _, n in stats.values()) + " |",
              "",
              f"**Verdict: {table.verdict}.** {table.reason}", ""]
    directory = os.path.dirname(doc)
    if directory:
        os.makedirs(directory, exist_ok=True)
    with open(doc, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
