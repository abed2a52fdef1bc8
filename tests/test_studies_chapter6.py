"""Chapter 6 rerun at its quick setting: the qualitative outcomes that must hold today.

Runs `scripts/chapter6/run.py -quick` (every study, figure and the report) and
checks, on the rows themselves, what the issue lists: tricon's gsap
oscillates with the grid, marching cubes has the lowest pdp on the cone,
tricon reduced to splcon's K contour points is worse than splcon on ivp, and
track gives one sheet of the two-sheet hyperboloid.
"""

import importlib.util
import os
import re
import sys
from itertools import pairwise
from statistics import mean

import pytest

pytest.importorskip("matplotlib")
pytest.importorskip("nibabel")

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "scripts", "chapter6")


@pytest.fixture(scope="module")
def chapter(tmp_path_factory):
    out = tmp_path_factory.mktemp("chapter6")
    sys.path.insert(0, SCRIPTS)
    try:
        spec = importlib.util.spec_from_file_location("chapter6_run", os.path.join(SCRIPTS, "run.py"))
        run = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(run)
        results, found = run.main(["-quick", "-jobs", "2", "-out", str(out)])
    finally:
        sys.path.remove(SCRIPTS)
    return out, results, found


def values(rows, column, method, **where):
    return [r[column] for r in sorted(rows, key=lambda r: r.get("grid", 0))
            if r["method"] == method and all(r.get(k) == v for k, v in where.items())
            and r.get(column) is not None]


def test_tricon_gsap_oscillates_with_the_grid(chapter):
    _, results, _ = chapter
    gsap = values(results["grid"], "gsap_abs", "tricon", reference="sphere")
    steps = [b - a for a, b in pairwise(gsap)]
    turns = sum((a > 0) != (b > 0) for a, b in pairwise(steps))
    assert len(gsap) == 7 and turns >= 2


def test_marching_cubes_has_the_lowest_pdp_on_the_cone(chapter):
    _, results, _ = chapter
    pdp = {m: mean(values(results["grid"], "pdp", m, reference="hyperboloid"))
           for m in ("march", "track", "tricon", "splcon")}
    assert min(pdp, key=pdp.get) == "march"


def test_tricon_with_splcons_points_is_worse_than_splcon_on_ivp(chapter):
    _, results, _ = chapter
    for reference in ("sphere", "hyperboloid"):
        reduced = values(results["grid"], "ivp", "tricon K=25", reference=reference)
        spline = values(results["grid"], "ivp", "splcon", reference=reference)
        assert mean(reduced) > mean(spline)


def test_track_gives_one_sheet_of_the_two_sheet_hyperboloid(chapter):
    _, results, _ = chapter
    assert set(values(results["sheets"], "components", "track")) == {1}
    assert set(values(results["sheets"], "components", "march")) == {2}


def test_the_report_has_every_figure_and_a_verdict_for_each(chapter):
    out, _, found = chapter
    with open(out / "chapter6.md", encoding="utf-8") as f:
        text = f.read()
    images = re.findall(r"!\[Fig\. ([\d.b]+)\]\(([^)]+)\)", text)
    assert len(images) == 19
    for _, path in images:
        assert os.path.getsize(out / path) > 1000
    assert len(re.findall(r"\*\*Verdict: (holds|holds in part|does not hold)\.\*\*", text)) == 10
    assert found["6.10"].verdict == "holds"
