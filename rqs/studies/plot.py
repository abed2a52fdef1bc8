"""The figure Chapter 6 draws, from a study's table.

One metric against one parameter (the grid size, tau), one series per value of
another (the algorithm), each with its own symbol; 95% error bars where the
table has ``METRIC_error``; a logarithmic axis when the values span a decade
or more; and each series' mean drawn as a horizontal line with the
series' symbol at its ends ("each plot is drawn with the average value drawn
as a horizontal line with the appropriate symbol at the end points", Sec. 6.2).
matplotlib's Agg canvas draws it, so no display is needed.
"""

import csv
import math
import os

from rqs.errors import FileAccessError, InputError, MissingExtraError
from rqs.objects.fileio import access_error
from rqs.objects.formats.atomic import atomic_path
from rqs.studies.design import RESERVED

SYMBOLS = ("o", "s", "^", "D", "v", "P", "X", "*")
FORMATS = (".png", ".svg")


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


def read_table(path):
    """A study's CSV as rows of numbers (where a cell is one) and strings."""
    try:
        with open(path, encoding="utf-8", newline="") as f:
            return [{k: _number(v) if v != "" else None for k, v in row.items()}
                    for row in csv.DictReader(f)]
    except OSError as exc:
        raise access_error("read table", path, exc) from exc


def _matches(row, where):
    return all(row.get(k) == _number(v) or str(row.get(k)) == str(v) for k, v in where.items())


def _series(rows, x, y, series, where):
    """{series value: [(x, y, error)]}, sorted by x, in order of first appearance."""
    if not rows:
        raise InputError("the table has no rows")
    for name, role in ((x, "x"), (y, "y"), (series, "series")):
        if name not in rows[0]:
            raise InputError(f'the table has no column "{name}" for the {role} '
                             f'(columns: {", ".join(rows[0])})')
    error = y + "_error"
    groups, seen = {}, {}
    for row in rows:
        if not _matches(row, where) or not isinstance(row.get(y), (int, float)):
            continue
        key = (row[series], row[x])
        if key in seen:
            differ = sorted(k for k in row if not k.startswith("seconds_")
                            and k not in (*RESERVED, y, error)
                            and row[k] != seen[key].get(k))
            raise InputError(f"{series} {row[series]} has two rows at {x} = {row[x]} "
                             f"(they differ in {', '.join(differ)}): choose one with where")
        seen[key] = row
        groups.setdefault(row[series], []).append((row[x], row[y], row.get(error)))
    if not groups:
        raise InputError(f"no row has a value of {y} (where {where})")
    return {name: sorted(points) for name, points in groups.items()}


def _wants_log(groups):
    values = [v for points in groups.values() for _, v, _ in points]
    return min(values) > 0 and max(values) / min(values) >= 10


def study_figure(table, x, y, *, series="algorithm", where=None, title=None,
                 xlabel=None, ylabel=None, log=None):
    """A matplotlib Figure of ``y`` against ``x``, one series per value of ``series``.

    ``table`` is a study's CSV file or its rows; ``where`` keeps the rows whose
    columns have the given values (``{"reference": "sphere"}``); ``log`` forces
    the y axis logarithmic (True) or linear (False), by default logarithmic when
    the values span a decade.
    """
    try:
        from matplotlib.figure import Figure
    except ImportError:
        raise MissingExtraError("matplotlib", "plot", "plotting a study") from None
    rows = read_table(table) if isinstance(table, (str, os.PathLike)) else list(table)
    groups = _series(rows, x, y, series, dict(where or {}))
    figure = Figure(figsize=(6.4, 4.4))
    axes = figure.add_subplot()
    if log if log is not None else _wants_log(groups):
        axes.set_yscale("log")
    for index, (name, points) in enumerate(groups.items()):
        symbol = SYMBOLS[index % len(SYMBOLS)]
        xs = [p[0] for p in points]
        ys = [p[1] for p in points]
        errors = [p[2] if isinstance(p[2], (int, float)) and math.isfinite(p[2]) else 0.0
                  for p in points]
        drawn = axes.errorbar(xs, ys, yerr=errors if any(errors) else None, marker=symbol,
                              markersize=4, linewidth=1, capsize=2, label=str(name))
        colour = drawn.lines[0].get_color()
        mean = sum(ys) / len(ys)
        axes.plot([min(xs), max(xs)], [mean, mean], linestyle="--", linewidth=0.8,
                  color=colour, marker=symbol, markersize=7, markerfacecolor="none",
                  label="_mean")
    axes.set_xlabel(xlabel or x)
    axes.set_ylabel(ylabel or y)
    if title:
        axes.set_title(title)
    axes.grid(True, which="major", linewidth=0.3)
    axes.legend(title=series, fontsize="small")
    figure.tight_layout()
    return figure


def plot_study(table, x, y, output, **options):
    """Draw `study_figure` and write it; return the files written.

    ``output`` ending in .png or .svg writes that file; any other name writes
    both ``output.png`` and ``output.svg``.
    """
    figure = study_figure(table, x, y, **options)
    output = os.fspath(output)
    ext = os.path.splitext(output)[1].lower()
    paths = [output] if ext in FORMATS else [output + e for e in FORMATS]
    for path in paths:
        save_figure(figure, path)
    return paths


def save_figure(figure, path, dpi=120):
    """Write a Figure (the format from the name), making its folder."""
    directory = os.path.dirname(os.fspath(path))
    try:
        if directory:
            os.makedirs(directory, exist_ok=True)
        with atomic_path(path) as tmp:  # a failed save keeps the old figure
            figure.savefig(tmp, dpi=dpi)
    except FileAccessError:
        raise
    except OSError as exc:
        raise access_error("write figure", path, exc) from exc
