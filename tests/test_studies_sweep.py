"""The shell's sweep command: lists of axis values, the same rows as the library, plots."""

import json

import pytest

from rqs.shell import make_interp
from rqs.studies import Study, run_study
from rqs.studies.measure import reconstruct_and_measure
from rqs.tcl.errors import TclError

RUN = ("sweep run out/s -reference {sphere {hyperboloid -radius 1 -height 1}} "
       "-grid {10 12} -algorithm {march {tricon -npts 12}} "
       "-metric {{gsap -abs} {ivp -nsamples 500}} -seed 4 -jobs 1")


@pytest.fixture
def interp():
    interp = make_interp("rqs", [])
    interp.eval("load_module sweep")
    return interp


def result(interp, script):
    return dict(zip(*[iter(interp.eval(f"list {{*}}[{script}]").split())] * 2))


def test_the_shell_gives_the_rows_the_library_gives(interp):
    summary = result(interp, RUN)
    assert (summary["points"], summary["computed"], summary["failed"]) == ("8", "8", "0")
    metrics = {"gsap_abs": {"metric": "gsap", "absolute": True},
               "ivp": {"metric": "ivp", "nsamples": 500}}
    study = Study(reconstruct_and_measure, {
        "reference": [{"reference": "sphere"},
                      {"reference": "hyperboloid", "radius": 1.0, "height": 1.0}],
        "grid": [10, 12], "datatype": ["float"], "tau": [0.0],
        "algorithm": ["march", {"algorithm": "tricon", "npts": 12}]},
        fixed={"metrics": metrics}, seed=4)
    expected = run_study(study, "out/library", jobs=1).rows
    with open("out/s.jsonl") as f:
        rows = [json.loads(line) for line in f]

    def untimed(rs):
        return [{k: v for k, v in r.items() if not k.startswith("seconds_")} for r in rs]

    assert untimed(rows) == untimed(expected)


def test_a_second_run_reuses_every_row(interp):
    interp.eval(RUN)
    summary = result(interp, RUN)
    assert (summary["computed"], summary["reused"]) == ("0", "8")


def test_one_value_with_options_needs_no_extra_braces(interp):
    summary = result(interp, "sweep run out/one -reference {sphere -radius 1.2} -grid 10 "
                             "-algorithm {tricon -npts 10} -metric {ivp -nsamples 300} -jobs 1")
    assert summary["points"] == "1"
    with open("out/one.jsonl") as f:
        row = json.loads(f.readline())
    assert (row["radius"], row["npts"], row["metrics"]) == (
        1.2, 10, {"ivp": {"metric": "ivp", "nsamples": 300}})


def test_plot_writes_the_figure_files(interp):
    interp.eval(RUN)
    files = interp.eval("sweep plot out/s.csv out/fig -x grid -y ivp "
                        "-where {reference sphere} -title {IVP on the sphere}")
    assert files == "out/fig.png out/fig.svg"
    with open("out/fig.png", "rb") as f:
        assert f.read(4) == b"\x89PNG"


@pytest.mark.parametrize("script, message", [
    ("sweep", "wrong # args"),
    ("sweep go out/x", 'bad subcommand "go": must be plot or run'),
    ("sweep run out/x", "needs -grid or -resample"),
    ("sweep run out/x -grid 8 -algorithm {cubes}", 'unknown algorithm "cubes"'),
    ("sweep run out/x -grid 8 -reference {sphere -radius}", 'value for "-radius" missing'),
    ("sweep run out/x -grid 8 -reference {sphere -size 2}", 'bad option "-size"'),
    ("sweep run out/x -grid 8 -metric {{gsap -abs} {gsap -abs}}", "give one a -label"),
    ("sweep run out/x -grid 8 -metric {{pdp -abs}}", 'bad option "-abs"'),
    ("sweep run out/x -grid 8 -tau {0} -band {{0 1}}", "not both"),
    ("sweep run out/x -grid {a}", 'expected integer but got "a"'),
    ("sweep run out/x -grid 8 -jobs 0", "jobs must be a positive integer"),
    ("sweep plot out/none.csv out/f -x grid -y ivp", "out/none.csv"),
    ("sweep plot out/none.csv out/f -x grid", "needs -y"),
])
def test_errors_say_what_is_wrong(interp, script, message):
    with pytest.raises(TclError, match=message):
        interp.eval(script)


@pytest.mark.parametrize("reference, command", [
    ("sphere -radius -1", "fsphere -radius -1"),
    ("torus -tube -1", "ftorus -tube -1"),
    ("marschner-lobb -alpha -2", "fmarschnerlobb -alpha -2"),
    ("cylinder -world {1 1 1} {0 0 0}", "fcylinder -world {1 1 1} {0 0 0}")])
def test_a_bad_reference_is_refused_before_any_work(interp, tmp_path, reference, command):
    # QA 2026-12-17: it ran and reported "failed 1"; now the function command's own words
    with pytest.raises(TclError) as own:
        interp.eval(command)
    with pytest.raises(TclError) as err:
        interp.eval(f"sweep run {{{tmp_path / 'x'}}} -grid 8 -reference {{{{{reference}}}}}")
    assert str(err.value) == str(own.value)
    assert list(tmp_path.iterdir()) == []
