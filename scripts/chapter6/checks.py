"""The dissertation's claims about each figure, checked on our rows.

Each check takes the rows of its study (with a "method" label) and returns a
Verdict: "holds", "holds in part" or "does not hold", with the reason in a
sentence or two built from the numbers.
"""

from dataclasses import dataclass
from itertools import pairwise
from statistics import mean, pstdev

from studies import ALGORITHMS as ALL
from studies import SPLINE_K

HOLDS, PART, FAILS = "holds", "holds in part", "does not hold"
REDUCED = f"tricon K={SPLINE_K}"


@dataclass(frozen=True)
class Verdict:
    verdict: str
    reason: str


def _verdict(parts):
    """'holds' when every part holds, 'does not hold' when none does."""
    held = sum(bool(p) for p in parts)
    return HOLDS if held == len(parts) else FAILS if held == 0 else PART


def series(rows, y, x="grid", **where):
    """{method: [(x, y), ...] sorted by x} of the rows matching `where` that have y."""
    result = {}
    for row in rows:
        if all(row.get(k) == v for k, v in where.items()) and row.get(y) is not None:
            result.setdefault(row["method"], []).append((row[x], row[y]))
    return {m: sorted(points) for m, points in result.items()}


def ys(points):
    return [y for _, y in points]


def improves(points):
    """The mean over the densest third of the axis is below the mean over the coarsest third."""
    values = ys(points)
    third = max(1, len(values) // 3)
    return mean(values[-third:]) < mean(values[:third])


def turns(points):
    """How many times the series changes direction (up then down, or down then up)."""
    values = ys(points)
    steps = [b - a for a, b in pairwise(values) if b != a]
    return sum(1 for a, b in pairwise(steps) if (a > 0) != (b > 0))


def means(rows, y, methods, x="grid", **where):
    by_method = series(rows, y, x=x, **where)
    return {m: mean(ys(by_method[m])) for m in methods if m in by_method}


def order(values):
    """Methods from best (lowest) to worst."""
    return sorted(values, key=values.get)


def _fmt(value):
    return f"{value:.3g}"


def gsap_grid(rows):
    """Figs. 6.2-6.3."""
    methods = ("march", "track", "tricon")
    sphere = series(rows, "gsap_abs", reference="sphere")
    cone = series(rows, "gsap_abs", reference="hyperboloid")
    improving = [f"{m} on the {name}" for name, s in (("sphere", sphere), ("cone", cone))
                 for m in methods if improves(s[m])]
    stuck = [f"{m} on the {name}" for name, s in (("sphere", sphere), ("cone", cone))
             for m in methods if not improves(s[m])]
    tricon_turns, march_turns = turns(sphere["tricon"]), turns(sphere["march"])
    oscillates = tricon_turns >= max(3, len(sphere["tricon"]) // 4)
    track = mean(ys(sphere["track"]))
    reason = (f"tricon's gsap_abs on the sphere changes direction {tricon_turns} times over "
              f"{len(sphere['tricon'])} grid sizes (march: {march_turns}), "
              f"{'so it oscillates' if oscillates else 'so it does not oscillate'}. ")
    if stuck:
        reason += (f"Not better with a denser grid: {', '.join(stuck)}; surface tracking's "
                   f"gsap_abs stays near {track:.2f} on the sphere because voxel faces carry "
                   f"about 1.5x the true area at every grid.")
    else:
        reason += f"All three improve with the grid ({', '.join(improving)})."
    return Verdict(_verdict([oscillates, not stuck]), reason)


def _ordering(rows, y, claimed):
    found = {name: order(means(rows, y, ALL, reference=ref))
             for name, ref in (("sphere", "sphere"), ("cone", "hyperboloid"))}
    kept = [name for name, o in found.items() if o == list(claimed)]
    text = "; ".join(f"{name}: {' < '.join(o)}" for name, o in found.items())
    return kept, found, text


CLAIMED_ORDER = ("march", "tricon", "splcon", "track")  # Sec. 6.2.2, best first


def pdp_grid(rows):
    """Figs. 6.6-6.7."""
    kept, _, text = _ordering(rows, "pdp", CLAIMED_ORDER)
    improving = all(improves(p) for ref in ("sphere", "hyperboloid")
                    for m, p in series(rows, "pdp", reference=ref).items() if m in ALL)
    reason = (f"Mean pdp over the grids, best first — {text} (claimed: "
              f"{' < '.join(CLAIMED_ORDER)}). "
              f"{'Every algorithm' if improving else 'Not every algorithm'} improves as the "
              f"grid gets denser.")
    return Verdict(_verdict([len(kept) == 2, improving]), reason)


def ivp_grid(rows):
    """Figs. 6.8-6.9: like pdp, and tricon better than splcon."""
    kept, found, text = _ordering(rows, "ivp", CLAIMED_ORDER)
    tricon_better = [name for name, o in found.items()
                     if o.index("tricon") < o.index("splcon")]
    reason = (f"Mean ivp over the grids, best first — {text}. tricon beats splcon on "
              f"{', '.join(tricon_better) or 'neither'} (claimed: on both).")
    return Verdict(_verdict([len(kept) == 2, len(tricon_better) == 2]), reason)


def reduced_tricon(rows):
    """Figs. 6.10-6.11: tricon with its contours reduced to K points is worse than splcon."""
    parts, texts = [], []
    for name, ref in (("sphere", "sphere"), ("cone", "hyperboloid")):
        s = series(rows, "ivp", reference=ref)
        reduced, spline = dict(s[REDUCED]), dict(s["splcon"])
        worse = sum(reduced[g] > spline[g] for g in reduced if g in spline)
        parts.append(worse > len(reduced) / 2)
        texts.append(f"{name}: {REDUCED} is worse than splcon at {worse} of {len(reduced)} "
                     f"grids (mean ivp {_fmt(mean(reduced.values()))} vs "
                     f"{_fmt(mean(spline.values()))})")
    return Verdict(_verdict(parts), "; ".join(texts) + ".")


def tau_varied(rows_sphere, rows_hyperboloid):
    """Figs. 6.12-6.13: bigger objects are easier; small ones favour splcon over tricon."""
    s = series(rows_sphere, "ivp", x="tau")
    bigger_better = [m for m in ALL if improves(s[m])]
    small = sorted(s["tricon"])[: max(1, len(s["tricon"]) // 4)]
    small_taus = [t for t, _ in small]
    spline_small = dict(s["splcon"])
    splcon_better = sum(spline_small[t] < v for t, v in small if t in spline_small)
    h = series(rows_hyperboloid, "ivp", x="tau")
    reason = (f"On the sphere, ivp falls as the radius grows for {', '.join(bigger_better) or 'none'}"
              f" of the four; at the smallest spheres (tau {', '.join(map(_fmt, small_taus))}) "
              f"splcon beats tricon at {splcon_better} of {len(small)}. On the hyperboloid the "
              f"means are " + ", ".join(f"{m} {_fmt(mean(ys(h[m])))}" for m in ALL if m in h)
              + ".")
    return Verdict(_verdict([len(bigger_better) >= 3, splcon_better > len(small) / 2]), reason)


def two_sheets(rows):
    """Fig. 6.14: track finds one sheet of the two, and gsap shows about half the area."""
    def at(method, column):
        return [r[column] for r in rows if r["method"] == method and r.get(column) is not None]

    track_sheets, march_sheets = at("track", "components"), at("march", "components")
    one_sheet = all(c == 1 for c in track_sheets) and all(c == 2 for c in march_sheets)
    gsap = mean(at("track", "gsap_rel"))
    half = abs(gsap + 0.5) < 0.15
    reason = (f"track's surface has {sorted(set(track_sheets))} connected sheet(s) at every "
              f"grid, march's {sorted(set(march_sheets))}; track's mean relative gsap is "
              f"{gsap:+.2f} (claimed: about -0.5, half the ideal area)"
              + ("." if half else
                 f": its voxel faces carry more area than the sheet they stand for (about "
                 f"1.5x on the sphere, Fig. 6.2), so one sheet of two measures "
                 f"{1 + gsap:.2f}x the ideal area, and gsap shows the loss only in part."))
    return Verdict(_verdict([one_sheet, half]), reason)


def resampled_like_analytic(rows_resampled, rows_analytic, x="grid"):
    """Figs. 6.15-6.18: ivp against the dense volume is nearly that against the function."""
    texts, parts = [], []
    for name, ref in (("sphere", "sphere"), ("cone", "hyperboloid")):
        dense = series(rows_resampled, "ivp", x=x, reference=ref)
        exact = series(rows_analytic, "ivp", x=x, reference=ref)
        ratios = [v / dict(exact[m])[g] for m in dense if m in exact
                  for g, v in dense[m] if g in dict(exact[m]) and dict(exact[m])[g] > 0]
        if not ratios:
            continue
        ratios.sort()
        median = ratios[len(ratios) // 2]
        parts.append(0.5 <= median <= 2.0)
        texts.append(f"{name}: median ratio to the analytic ivp {median:.2f} over "
                     f"{len(ratios)} points")
    return Verdict(_verdict(parts), "; ".join(texts) + ".")


def irregular(rows):
    """Figs. 6.19-6.20: on irregular data splcon beats tricon and track beats both."""
    m = means(rows, "ivp", ALL, x="resample")
    found = order(m)
    spline_better = m["splcon"] < m["tricon"]
    track_better = m["track"] < min(m["tricon"], m["splcon"])
    reason = (f"Mean ivp over the resampling factors, best first: {' < '.join(found)} "
              f"({', '.join(f'{k} {_fmt(v)}' for k, v in m.items())}). The dissertation: splcon "
              f"better than tricon, track better than both contour methods.")
    return Verdict(_verdict([spline_better, track_better]), reason)


def table_6_1(rows):
    """Table 6.1: mean and deviation of ivp with tau varied on the irregular data."""
    values = {}
    for row in rows:
        if row.get("ivp") is not None:
            values.setdefault(row["method"], []).append(row["ivp"])
    stats = {k: (mean(v), pstdev(v), len(v)) for k, v in values.items()}
    by_mean = sorted(stats, key=lambda k: stats[k][0])
    by_std = sorted(stats, key=lambda k: stats[k][1])
    march_best = by_mean[0] == "march" and by_std[0] == "march"
    reason = (f"By mean, best first: {' < '.join(by_mean)}; by deviation: {' < '.join(by_std)} "
              f"(the dissertation: mean march, tricon, splcon, track with exceptions; deviation "
              f"march, track, tricon, splcon). Marching cubes is "
              f"{'best on both' if march_best else 'not best on both'}.")
    return Verdict(_verdict([march_best, by_std == ["march", "track", "tricon", "splcon"]]),
                   reason), stats
