"""Studies: a sweep of parameter axes, evaluated point by point into a tidy table.

    from rqs.studies import Study, run_study, plot_study
    study = Study(point, {"grid": [16, 24, 32], "algorithm": ["march", "track"]}, seed=1)
    result = run_study(study, "out/grid", jobs=2)      # out/grid.csv, out/grid.jsonl
    plot_study(result.csv, "grid", "ivp", "out/grid")  # out/grid.png, out/grid.svg

`design` says what a study and its points are, `store` keeps the rows on
disk, `execute` runs the points (here, in a process pool or on Dask), `plot`
draws Chapter 6's figures.  Tcl-free: the shell's `sweep` command
(rqs/modules/sweep.py) is a thin layer over these functions.
"""

from rqs.studies.design import Study, point_id, point_seed
from rqs.studies.execute import StudyResult, WorkerLost, local_pool, run_study
from rqs.studies.plot import plot_study, read_table, study_figure

__all__ = ["Study", "StudyResult", "WorkerLost", "local_pool", "plot_study", "point_id",
           "point_seed", "read_table", "run_study", "study_figure"]
