"""The study engine: points, seeds, streaming tables, resume, and where points run.

The point function is the engine's cheap example (`rqs.studies.toy.disk_area`)
or the crashing one below; the real Chapter 6 point function has its own tests.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from rqs.errors import InputError, MissingExtraError
from rqs.studies import Study, WorkerLost, local_pool, point_id, point_seed, run_study
from rqs.studies.toy import disk_area

AXES = {"radius": [0.5, 1.0, 2.0], "nsamples": [2000, 4000, 8000]}


def study(seed=7, axes=AXES, point=disk_area):
    return Study(point, axes, seed=seed)


def untimed(rows):
    return [{k: v for k, v in row.items() if not k.startswith("seconds_")} for row in rows]


def crashing_point(params, seed):
    """disk_area, except that the worker dies at the radius RQS_TEST_CRASH names."""
    if os.environ.get("RQS_TEST_CRASH") == str(params["radius"]):
        os._exit(3)
    return disk_area(params, seed)


# -- points, ids and seeds ---------------------------------------------------

def test_points_are_the_product_of_the_axes_last_axis_fastest():
    points = study().points()
    assert [(p["radius"], p["nsamples"]) for p in points] == [
        (r, n) for r in AXES["radius"] for n in AXES["nsamples"]]


def test_dict_values_set_an_option_with_their_axis():
    s = Study(disk_area, {"radius": [1.0], "method": ["plain", {"method": "k", "npts": 8}]},
              fixed={"nsamples": 100})
    assert s.points() == [{"nsamples": 100, "radius": 1.0, "method": "plain"},
                          {"nsamples": 100, "radius": 1.0, "method": "k", "npts": 8}]


@pytest.mark.parametrize("axes, fixed, message", [
    ({"radius": []}, {}, "has no values"),
    ({"radius": 1.0}, {}, "give a list"),
    ({"method": [{"npts": 8}]}, {}, 'must set "method"'),
    ({"radius": [1.0], "m": [{"m": 1, "radius": 2.0}]}, {}, 'set by axis "radius" and by axis "m"'),
    ({"radius": [1.0]}, {"radius": 2.0}, "set by the fixed parameters and by axis"),
    ({"radius": [1.0, 1.0]}, {}, "same point twice"),
    ({"radius": [float("nan")]}, {}, "finite"),
    ({"seed": [1, 2]}, {}, "seed cannot be a parameter"),
])
def test_bad_axes_are_clear_errors(axes, fixed, message):
    with pytest.raises(InputError, match=message):
        Study(disk_area, axes, fixed=fixed).points()


def test_id_and_seed_ignore_key_order_and_follow_values():
    a = {"radius": 1.0, "nsamples": 10}
    b = {"nsamples": 10, "radius": 1.0}
    assert point_id(a) == point_id(b) and point_seed(3, a) == point_seed(3, b)
    assert point_seed(3, a) != point_seed(4, a)
    assert point_seed(3, a) != point_seed(3, {"radius": 1.0, "nsamples": 11})
    assert 0 <= point_seed(3, a) < 2 ** 32


def test_seed_is_the_same_in_another_process_with_another_hash_salt():
    code = ("from rqs.studies import point_seed, point_id;"
            "print(point_id({'a': 'x', 'b': [1, 2.5]}), point_seed(9, {'b': [1, 2.5], 'a': 'x'}))")
    outputs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env={**os.environ, "PYTHONHASHSEED": salt}, check=True).stdout
               for salt in ("1", "2")}
    here = f"{point_id({'a': 'x', 'b': [1, 2.5]})} {point_seed(9, {'a': 'x', 'b': [1, 2.5]})}\n"
    assert outputs == {here}


# -- rows ----------------------------------------------------------------------

def test_rows_hold_parameters_seed_results_and_timings():
    result = run_study(study(), "out/disk", jobs=1)
    assert result.computed == 9 and result.reused == 0 and not result.failed
    for row, params in zip(result.rows, study().points()):
        assert row["point_id"] == point_id(params)
        assert row["seed"] == point_seed(7, params)
        assert {k: row[k] for k in params} == params
        assert row["error"] is None and row["seconds_total"] >= row["seconds_sample"] >= 0
        # the value is the disk's area within its 95% half-width (4 of them: 9 rows never miss)
        assert abs(row["area"] - np.pi * row["radius"] ** 2) < 4 * row["area_error"]


def test_csv_and_jsonl_hold_the_same_rows_in_study_order():
    result = run_study(study(), "out/disk.csv", jobs=1)
    assert result.csv == "out/disk.csv" and result.jsonl == "out/disk.jsonl"
    with open(result.jsonl) as f:
        lines = [json.loads(line) for line in f]
    assert lines == result.rows
    import csv
    with open(result.csv, newline="") as f:
        table = list(csv.DictReader(f))
    assert [r["point_id"] for r in table] == [r["point_id"] for r in result.rows]
    assert [float(r["area"]) for r in table] == [r["area"] for r in result.rows]
    assert table[0]["error"] == ""


def test_a_point_that_raises_is_a_row_with_its_reason():
    s = Study(disk_area, {"radius": [1.0, "wide"]}, fixed={"nsamples": 100})
    result = run_study(s, "out/bad", jobs=1)
    assert result.rows[0]["error"] is None
    assert result.failed == [result.rows[1]]
    assert result.rows[1]["error"].startswith("ValueError: could not convert string to float")


# -- the same rows wherever the points run ---------------------------------------

def test_one_worker_two_workers_and_a_dask_cluster_give_the_same_rows():
    distributed = pytest.importorskip("distributed")
    one = run_study(study(), "out/one", jobs=1)
    two = run_study(study(), "out/two", jobs=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        on_dask = run_study(study(), "out/dask", scheduler=cluster.scheduler_address)
    assert untimed(one.rows) == untimed(two.rows) == untimed(on_dask.rows)
    assert len({r["seed"] for r in one.rows}) == 9


def test_studies_can_share_one_pool():
    other = study(seed=8)
    with local_pool(2) as pool:
        first = run_study(study(), "out/shared1", pool=pool)
        second = run_study(other, "out/shared2", pool=pool)
    assert untimed(first.rows) == untimed(run_study(study(), "out/alone1", jobs=1).rows)
    assert untimed(second.rows) == untimed(run_study(other, "out/alone2", jobs=1).rows)


def test_the_scheduler_comes_from_rqs_scheduler(monkeypatch):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, processes=False, dashboard_address=None) as cluster:
        monkeypatch.setenv("RQS_SCHEDULER", cluster.scheduler_address)
        seen = []
        result = run_study(study(), "out/env", progress=lambda d, t: seen.append(d))
        assert "evaluate" in cluster.scheduler.task_prefixes  # the points ran there
    assert result.computed == 9 and seen == list(range(10))


def test_without_dask_the_scheduler_option_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(MissingExtraError, match=r'pip install "rqs[-\w]*\[dask\]"'):
        run_study(study(), "out/none", scheduler="tcp://127.0.0.1:8786")


# -- resuming ---------------------------------------------------------------------

def test_after_ctrl_c_a_rerun_computes_only_the_missing_points():
    def interrupt_after_four(done, total):
        if done == 4:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_study(study(), "out/resume", jobs=1, progress=interrupt_after_four)
    with open("out/resume.jsonl") as f:
        assert len(f.readlines()) == 4
    again = run_study(study(), "out/resume", jobs=2)
    assert (again.computed, again.reused) == (5, 4)
    assert untimed(again.rows) == untimed(run_study(study(), "out/whole", jobs=1).rows)


def test_after_a_worker_is_killed_nothing_finished_is_lost(monkeypatch):
    monkeypatch.setenv("RQS_TEST_CRASH", "2.0")
    with pytest.raises(WorkerLost, match="run the study again"):
        run_study(study(point=crashing_point), "out/killed", jobs=2)
    with open("out/killed.jsonl") as f:
        kept = [json.loads(line) for line in f]
    assert all(row["radius"] != 2.0 for row in kept)
    monkeypatch.delenv("RQS_TEST_CRASH")
    again = run_study(study(point=crashing_point), "out/killed", jobs=2)
    assert (again.computed, again.reused) == (9 - len(kept), len(kept))
    assert untimed(again.rows) == untimed(run_study(study(), "out/whole", jobs=1).rows)


def test_a_row_cut_off_mid_write_is_computed_again():
    run_study(study(), "out/cut", jobs=1)
    with open("out/cut.jsonl") as f:
        lines = f.readlines()
    with open("out/cut.jsonl", "w") as f:
        f.writelines(lines[:6])
        f.write(lines[6][:40])
    again = run_study(study(), "out/cut", jobs=1)
    assert (again.computed, again.reused) == (3, 6)
    with open("out/cut.jsonl") as f:
        assert len(f.readlines()) == 9


def test_extending_an_axis_computes_only_the_new_points():
    run_study(study(), "out/grow", jobs=1)
    wider = dict(AXES, radius=AXES["radius"] + [3.0])
    again = run_study(study(axes=wider), "out/grow", jobs=1)
    assert (again.computed, again.reused) == (3, 9)


def test_another_studys_output_is_refused():
    run_study(study(seed=7), "out/mine", jobs=1)
    with pytest.raises(InputError, match="holds another study's rows"):
        run_study(study(seed=8), "out/mine", jobs=1)


@pytest.mark.parametrize("jobs", [0, -1, 1.5])
def test_bad_jobs(jobs):
    with pytest.raises(InputError, match="jobs must be a positive integer"):
        run_study(study(), "out/jobs", jobs=jobs)


# -- progress --------------------------------------------------------------------------

def test_progress_counts_points_and_the_status_line_shows_them(capsys):
    run_study(study(), "out/status", jobs=1, status=False)
    seen = []
    extended = dict(AXES, nsamples=AXES["nsamples"] + [16000])
    run_study(study(axes=extended), "out/status", jobs=1, status=True,
              progress=lambda done, total: seen.append((done, total)))
    assert seen == [(9, 12), (10, 12), (11, 12), (12, 12)]
    err = capsys.readouterr().err
    assert "study: 12/12 points  slowest stage: sample" in err and err.endswith("\n")


def test_batch_runs_are_silent_unless_asked(capsys):
    run_study(study(), "out/quiet", jobs=1)
    assert capsys.readouterr().err == ""


def test_an_unguarded_script_with_workers_is_told_to_guard_itself(tmp_path):
    # spawned workers import the main script: one that runs its study at the top level ran
    # it again in each worker, and the user read "killed, or out of memory" (QA)
    body = ("from rqs.studies import Study, run_study\n"
            "from rqs.studies.toy import disk_area\n"
            "study = Study(disk_area, {'radius': [0.5, 1.0]}, seed=1)\n"
            "{indent}print(len(run_study(study, 'out/d', jobs=2).rows))\n")
    for guarded in (False, True):
        text = body.replace("{indent}", "if __name__ == '__main__':\n    " if guarded else "")
        (tmp_path / "s.py").write_text(text)
        run = subprocess.run([sys.executable, "-P", "s.py"], cwd=tmp_path, capture_output=True,
                             text=True, timeout=300)
        if guarded:
            assert run.returncode == 0 and run.stdout == "2\n", run.stderr
        else:
            assert run.returncode == 1
            assert 'must do it under  if __name__ == "__main__":' in run.stderr
            assert "WorkerLost" in run.stderr and "could not start" in run.stderr
