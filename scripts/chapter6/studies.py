"""Chapter 6's experiments as studies: one per figure (or pair of figures).

Each study is a `rqs.studies.Study` over `reconstruct_and_measure`; its
settings come from FULL (what the dissertation's text implies: every grid
size over the plotted range, 125,000 samples) or QUICK (coarse axes, few
samples: the whole chapter in under two minutes, for tests).  `run.py` runs
them, draws the figures and writes docs/chapter6.md; `checks.py` turns each
study's rows into the verdict on the dissertation's claim.
"""

from dataclasses import dataclass

from rqs.studies import Study
from rqs.studies.measure import reconstruct_and_measure

SPHERE = {"reference": "sphere", "radius": 1.0}  # Sec. 6.2: r = 1 in the box -1.5..1.5
CONE = {"reference": "hyperboloid", "radius": 1.0, "height": 1.0}  # tau = 0: the double cone
ALGORITHMS = ("march", "track", "tricon", "splcon")
SPLINE_K = 25  # splcon's default number of contour points (App. C.3)


@dataclass(frozen=True)
class Settings:
    name: str
    grids: tuple  # Figs. 6.2-6.11
    nsamples: int
    sphere_taus: tuple  # Figs. 6.12, 6.17 (a sphere of radius sqrt(1 + tau))
    hyperboloid_taus: tuple  # Figs. 6.13, 6.18 (two sheets below 0, one above)
    tau_grid: int
    sheet_grids: tuple  # Fig. 6.14
    sheet_tau: float
    dense: int  # Sec. 6.3.1: the reference volume's nodes per axis
    resampled_grids: tuple
    dense_tau: int  # Figs. 6.17-6.18: 256³ resampled to 128³
    dense_tau_grid: int
    dense_taus: tuple
    real_factors: tuple  # Sec. 6.3.2: resampling factors of the real volume
    real_taus: tuple  # Table 6.1
    real_tau: float
    real_tau_factor: float  # the resampling factor of Table 6.1 and Fig. 6.21


def _steps(first, last, step):
    count = round((last - first) / step)
    return tuple(round(first + i * step, 6) for i in range(count + 1))


def _no_zero(values):
    return tuple(v for v in values if abs(v) > 1e-9)  # ivp divides by tau


FULL = Settings(
    name="full", grids=tuple(range(16, 129)), nsamples=125_000,
    sphere_taus=_no_zero(_steps(-0.9, 1.2, 0.1)),
    hyperboloid_taus=_no_zero(_steps(-1.0, 1.0, 0.1)), tau_grid=64,
    sheet_grids=tuple(range(16, 65, 2)), sheet_tau=-0.25,
    dense=128, resampled_grids=tuple(range(16, 65)),
    dense_tau=256, dense_tau_grid=128, dense_taus=(-0.5, -0.25, 0.25, 0.5, 1.0),
    real_factors=_steps(0.3, 1.0, 0.05), real_taus=_steps(5000, 12000, 1000), real_tau=10000,
    real_tau_factor=1.0)

QUICK = Settings(
    name="quick", grids=tuple(range(16, 35, 3)), nsamples=2000,
    sphere_taus=(-0.8, -0.5, -0.2, 0.3, 0.8), hyperboloid_taus=(-0.6, -0.2, 0.2, 0.6),
    tau_grid=24, sheet_grids=(16, 24, 32), sheet_tau=-0.25,
    dense=48, resampled_grids=(12, 16, 20, 24),
    dense_tau=48, dense_tau_grid=24, dense_taus=(-0.5, 0.5),
    real_factors=(0.4, 0.6), real_taus=(8000, 10000), real_tau=10000, real_tau_factor=0.5)


def _metrics(nsamples, *names):
    table = {"gsap_abs": {"metric": "gsap", "absolute": True},
             # against the band's own isosurface F = tau (the two sheets), not F = 0
             "gsap_rel": {"metric": "gsap", "relative": True, "tau": "band"},
             "pdp": {"metric": "pdp", "nsamples": nsamples},
             "ivp": {"metric": "ivp", "nsamples": nsamples}}
    return {name: table[name] for name in names}


def _algorithms(s, metrics, *, reduced_tricon=False, names=ALGORITHMS):
    """The algorithm axis; each value carries its metrics (Sec. 4.2.1: no gsap of splines)."""
    values = []
    for name in names:
        wanted = [m for m in metrics if not (name == "splcon" and m.startswith("gsap"))]
        values.append({"algorithm": name, "metrics": _metrics(s.nsamples, *wanted)})
        if name == "tricon" and reduced_tricon:  # Figs. 6.10-6.11: tricon with splcon's K
            values.append({"algorithm": "tricon", "npts": SPLINE_K,
                           "metrics": _metrics(s.nsamples, *wanted)})
    return values


def real_volume():
    """The real irregular volume standing in for the CFD sets: nibabel's sample T1 brain
    (anatomical.nii, 33x41x25 at 2 mm; the nifti extra installs it)."""
    from rqs.objects.formats.samples import sample_path

    return sample_path("anatomical")


# The real volume as Sec. 6.3.2 used the CFD sets: quantized to bytes, the isosurface
# around the bright matter; padded by four background nodes so the brain, which touches
# the file's box, has a closed surface inside it; track on the brain, not on a speck.
REAL = {"reference": "file", "file": real_volume(), "pad": 4, "datatype": "byte",
        "inside": "above", "track_from": "largest"}


def grid_study(s):
    """Figs. 6.2-6.3 (gsap_abs), 6.6-6.7 (pdp), 6.8-6.9 (ivp), 6.10-6.11 (tricon at K)."""
    return Study(reconstruct_and_measure, {
        "reference": [SPHERE, CONE], "grid": list(s.grids),
        "algorithm": _algorithms(s, ("gsap_abs", "pdp", "ivp"), reduced_tricon=True)}, seed=62)


def tau_study(s):
    """Figs. 6.12-6.13: ivp with tau varied, sphere and hyperboloid."""
    axes = {"reference": [SPHERE], "tau": list(s.sphere_taus), "grid": [s.tau_grid],
            "algorithm": _algorithms(s, ("ivp",))}
    sphere = Study(reconstruct_and_measure, axes, seed=612)
    hyperboloid = Study(reconstruct_and_measure,
                        dict(axes, reference=[CONE], tau=list(s.hyperboloid_taus)), seed=613)
    return sphere, hyperboloid


def sheet_study(s):
    """Fig. 6.14: the hyperboloid of two sheets by track and march, and its gsap."""
    return Study(reconstruct_and_measure, {
        "reference": [CONE], "tau": [s.sheet_tau], "grid": list(s.sheet_grids),
        "algorithm": _algorithms(s, ("gsap_rel",), names=("march", "track"))}, seed=614)


def resampled_grid_study(s):
    """Figs. 6.15-6.16: ivp against a dense volume, the grid resampled from it."""
    return Study(reconstruct_and_measure, {
        "reference": [SPHERE, CONE], "grid": list(s.resampled_grids),
        "algorithm": _algorithms(s, ("ivp",))}, fixed={"dense": s.dense}, seed=615)


def resampled_tau_study(s):
    """Figs. 6.17-6.18: 256³ resampled to 128³, tau varied, ivp against the 256³ volume --
    and against the function on the same 128³ grid, to compare with."""
    dense = [dict(SPHERE, dense=s.dense_tau), dict(CONE, dense=s.dense_tau)]
    return Study(reconstruct_and_measure, {
        "reference": [*dense, SPHERE, CONE], "tau": list(s.dense_taus),
        "grid": [s.dense_tau_grid], "algorithm": _algorithms(s, ("ivp",))}, seed=617)


def real_grid_study(s):
    """Figs. 6.19-6.20: ivp on the real volume (bytes, as the CFD sets), resampled."""
    return Study(reconstruct_and_measure, {
        "resample": list(s.real_factors), "algorithm": _algorithms(s, ("ivp",))},
        fixed=dict(REAL, tau=s.real_tau), seed=619)


def real_tau_study(s):
    """Table 6.1: ivp on the real volume with tau varied (mean and deviation)."""
    return Study(reconstruct_and_measure, {
        "tau": list(s.real_taus), "algorithm": _algorithms(s, ("ivp",))},
        fixed=dict(REAL, resample=s.real_tau_factor), seed=6101)


def studies(s):
    """{name: Study} of the whole chapter."""
    sphere_tau, hyperboloid_tau = tau_study(s)
    return {"grid": grid_study(s), "tau_sphere": sphere_tau,
            "tau_hyperboloid": hyperboloid_tau, "sheets": sheet_study(s),
            "resampled_grid": resampled_grid_study(s),
            "resampled_tau": resampled_tau_study(s),
            "real_grid": real_grid_study(s), "real_tau": real_tau_study(s)}


def method(row):
    """A row's series label: the algorithm, with its contour points when reduced."""
    npts = row.get("npts")
    return f"{row['algorithm']} K={int(npts)}" if npts else row["algorithm"]
