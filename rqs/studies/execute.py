"""Running a study: in this process, in a local process pool, or on a Dask cluster.

Every point is evaluated by `evaluate` wherever it runs, and its row is stored
the moment it comes back, so a study stopped at any point keeps what it
finished; running it again with the same output computes only the rest.
Rows do not depend on where, in what order or by how many workers the points
ran (except the ``seconds_*`` timings).
"""

import os
import sys
import time
from dataclasses import dataclass, field

from rqs.errors import InputError, MissingExtraError, RQSError
from rqs.progress import report
from rqs.studies.design import ID, RESERVED, point_id, point_seed
from rqs.studies.status import StatusLine
from rqs.studies.store import RowStore

# Threads per worker: the workers are the parallelism, so numerical libraries
# must not each start one thread per core on top of them.
_THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


class WorkerLost(RQSError, RuntimeError):
    """A worker process died mid-point; the rows finished so far are kept."""


def _plain(value):
    """numpy scalars and arrays as the JSON types a table holds."""
    if hasattr(value, "tolist"):
        return value.tolist()
    return value


def evaluate(point, params, seed):
    """Evaluate one point: (its results, the error it raised or None, seconds)."""
    start = time.perf_counter()
    try:
        results = {key: _plain(value) for key, value in point(dict(params), seed).items()}
        error = None
    except Exception as exc:  # noqa: BLE001 -- a point that fails is a row with its reason, not a dead study
        results, error = {}, f"{type(exc).__name__}: {exc}"
    return results, error, time.perf_counter() - start


def _row(pid, params, seed, outcome):
    results, error, seconds = outcome
    row = {ID: pid, **params, "seed": seed}
    clash = sorted(key for key in results if key in row or key in RESERVED)
    if clash:
        results, error = {}, f"the point function returned parameter or reserved names: {clash}"
    row.update(results)
    row["error"] = error
    row["seconds_total"] = seconds
    return row


def _start_worker():
    import signal

    for var in _THREAD_VARS:
        os.environ.setdefault(var, "1")
    # Ctrl-C is the parent's to handle: it stops the workers (a worker that took it
    # itself would break the pool mid-point and print a traceback).
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _exit_if_a_starting_worker():
    """A script that runs a study at its top level, with no `if __name__ == "__main__":`,
    runs it again in every worker, which imports the script as it starts (spawn): stop
    that worker with the reason (multiprocessing's own check says only "bootstrapping")."""
    from multiprocessing import process

    if getattr(process.current_process(), "_inheriting", False):
        sys.exit('rqs: a worker process started to run the study again: a script that '
                 'runs a study with jobs > 1 must do it under  if __name__ == "__main__":  '
                 '(each worker imports the script)')


def _serial(point, todo):
    for pid, params, seed in todo:
        yield pid, evaluate(point, params, seed)


def _jobs(jobs):
    """The number of workers: as given, or every core this process may use."""
    if jobs is None:
        return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    if not isinstance(jobs, int) or isinstance(jobs, bool) or jobs < 1:
        raise InputError(f"jobs must be a positive integer, not {jobs!r}")
    return jobs


def local_pool(jobs=None):
    """A process pool for studies: ``jobs`` workers (default every core), spawned.

    Give it to several `run_study` calls (``pool=``) so they share the workers
    and pay their start-up (importing numpy and scipy) once; close it with
    ``shutdown()`` or a ``with`` block.
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    # spawn, never fork: a forked GL context hangs Mesa (design note 13).
    return ProcessPoolExecutor(_jobs(jobs), mp_context=multiprocessing.get_context("spawn"),
                               initializer=_start_worker)


def _pool(point, todo, executor, owned):
    from concurrent.futures import as_completed
    from concurrent.futures.process import BrokenProcessPool

    futures = {}
    try:
        for pid, params, seed in todo:
            futures[executor.submit(evaluate, point, params, seed)] = pid
        for future in as_completed(futures):
            try:
                outcome = future.result()
            except BrokenProcessPool:
                raise WorkerLost("a worker process died (killed, out of memory, or it could "
                                 "not start: see its message above); the finished points "
                                 "are saved: run the study again to compute the rest") from None
            yield futures[future], outcome
    except BaseException:
        if owned:  # Ctrl-C or an error here: stop the points running now, not after them
            for process in list(getattr(executor, "_processes", {}).values()):
                process.terminate()
        raise
    finally:
        if owned:
            executor.shutdown(wait=False, cancel_futures=True)
        else:  # the caller's pool goes on serving other studies
            for future in futures:
                future.cancel()


def _dask(point, todo, address):
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise MissingExtraError("distributed", "dask", "running a study on a Dask cluster") from None
    try:
        client = Client(address, timeout=30)
    except (OSError, TimeoutError) as exc:
        raise InputError(f'cannot reach the Dask scheduler "{address}": {exc}') from None
    futures = {}
    try:
        for pid, params, seed in todo:
            futures[client.submit(evaluate, point, params, seed, pure=False)] = pid
        for future in as_completed(futures):
            try:
                outcome = future.result()
            except Exception as exc:  # noqa: BLE001 -- the task itself never raises: the worker was lost
                raise WorkerLost(f"the Dask cluster lost a point ({type(exc).__name__}: "
                                 f"{exc}); the finished points are saved: run the study "
                                 f"again to compute the rest") from None
            yield futures[future], outcome
    finally:
        client.cancel(list(futures))
        client.close()


@dataclass
class StudyResult:
    """What a study run produced: its rows in study order and where they are."""

    rows: list
    csv: str
    jsonl: str
    computed: int  # points evaluated in this run
    reused: int  # points found done in the output
    failed: list = field(default_factory=list)  # rows whose point raised
    seconds: float = 0.0


def _scheduler(scheduler):
    if scheduler is None:
        scheduler = os.environ.get("RQS_SCHEDULER", "")
    return scheduler or None


def run_study(study, output, *, jobs=None, pool=None, scheduler=None, progress=None,
              status=None):
    """Run every point of ``study`` not already in ``output``; return a `StudyResult`.

    A point function with a ``check(params)`` attribute has every point checked
    first: its error stops the study before anything is computed or written.

    ``output`` names the tables (``NAME.csv``, ``NAME.jsonl``; an extension
    given is dropped).  ``jobs`` worker processes (default: every core; 1
    runs the points in this process), or ``pool``, a `local_pool` to share with
    other studies.  ``scheduler`` is a dask.distributed
    scheduler address (default: the environment's ``RQS_SCHEDULER``; ``""``
    forces local work).  ``progress(done, total)`` counts points;
    ``status`` shows a line on stderr (default: when stderr is a terminal).
    """
    _exit_if_a_starting_worker()
    start = time.perf_counter()
    points = study.points()
    check = getattr(study.point, "check", None)     # e.g. measure.check_point
    for params in points if check else ():
        check(params)
    ids = [point_id(p) for p in points]
    store = RowStore(output, study.describe())
    todo = [(pid, p, point_seed(study.seed, p))
            for pid, p in zip(ids, points) if pid not in store.rows]
    total, done = len(points), len(points) - len(todo)
    jobs = _jobs(jobs)
    address = _scheduler(scheduler)
    if status is None:
        status = sys.stderr.isatty()
    line = StatusLine(sys.stderr, total, done) if status else None
    report(progress, done, total)

    if address and todo:
        finished = _dask(study.point, todo, address)
    elif pool is not None:
        finished = _pool(study.point, todo, pool, owned=False)
    elif jobs == 1 or len(todo) <= 1:
        finished = _serial(study.point, todo)
    else:
        finished = _pool(study.point, todo, local_pool(min(jobs, len(todo))), owned=True)
    by_id = {pid: (params, seed) for pid, params, seed in todo}
    try:
        for pid, outcome in finished:
            row = _row(pid, *by_id[pid], outcome)
            store.add(row)
            done += 1
            report(progress, done, total)
            if line:
                line.update(row)
    finally:
        finished.close()  # stops the workers now, not when the traceback is freed
        if line:
            line.close()
    store.finish(ids)
    rows = [store.rows[pid] for pid in ids]
    return StudyResult(rows=rows, csv=store.csv_path, jsonl=store.jsonl_path,
                       computed=len(todo), reused=total - len(todo),
                       failed=[row for row in rows if row.get("error")],
                       seconds=time.perf_counter() - start)
