"""Chapter 6's figure from a study's table, checked on matplotlib's figure objects."""

import csv

import pytest

from rqs.errors import InputError, MissingExtraError
from rqs.studies import plot_study, study_figure

pytest.importorskip("matplotlib")

ALGORITHMS = ("march", "track", "tricon")


def write_table(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return path


def table(values, with_error=True, extra=None):
    """Rows of ivp (and ivp_error) against grid for each algorithm's list of values."""
    rows = []
    for algorithm, ys in values.items():
        for grid, y in zip((16, 24, 32, 48), ys):
            row = {"point_id": f"{algorithm}{grid}", "grid": grid, "algorithm": algorithm,
                   "ivp": y, "seconds_total": 0.1}
            if with_error:
                row["ivp_error"] = y / 10
            row.update(extra or {})
            rows.append(row)
    return rows


VALUES = {"march": [4e-3, 2e-3, 1e-3, 5e-4], "track": [4e-2, 3e-2, 2e-2, 1e-2],
          "tricon": [8e-3, 9e-3, 4e-3, 6e-3]}


def series_lines(figure):
    """(each series' data line, labelled as its series; the mean lines)."""
    axes = figure.axes[0]
    data = []
    for container in axes.containers:  # one errorbar container per series
        line = container.lines[0]
        line.set_label(container.get_label())
        data.append(line)
    means = [line for line in axes.get_lines() if line.get_label() == "_mean"]
    return data, means


def test_one_series_per_algorithm_each_with_its_own_symbol():
    figure = study_figure(write_table("t.csv", table(VALUES)), "grid", "ivp")
    data, _ = series_lines(figure)
    assert [line.get_label() for line in data] == list(ALGORITHMS)
    assert len({line.get_marker() for line in data}) == 3
    assert [t.get_text() for t in figure.axes[0].get_legend().get_texts()] == list(ALGORITHMS)
    for line, (algorithm, ys) in zip(data, VALUES.items()):
        assert list(line.get_xdata()) == [16, 24, 32, 48]
        assert list(line.get_ydata()) == pytest.approx(ys)


def test_each_series_mean_is_a_horizontal_line_with_the_series_symbol_at_its_ends():
    figure = study_figure(table(VALUES), "grid", "ivp")
    data, means = series_lines(figure)
    assert len(means) == 3
    for line, mean, ys in zip(data, means, VALUES.values()):
        assert list(mean.get_xdata()) == [16, 48]
        assert list(mean.get_ydata()) == pytest.approx([sum(ys) / 4] * 2)
        assert mean.get_marker() == line.get_marker() and mean.get_color() == line.get_color()


def test_95_percent_error_bars_where_the_metric_has_them():
    figure = study_figure(table(VALUES), "grid", "ivp")
    containers = figure.axes[0].containers
    assert len(containers) == 3 and all(c.has_yerr for c in containers)
    segments = containers[0].lines[2][0].get_segments()
    assert [tuple(s[:, 1]) for s in segments] == pytest.approx(
        [(y - y / 10, y + y / 10) for y in VALUES["march"]])
    figure = study_figure(table(VALUES, with_error=False), "grid", "ivp")
    assert not any(c.has_yerr for c in figure.axes[0].containers)


def test_log_axis_only_when_the_values_span_decades():
    assert study_figure(table(VALUES), "grid", "ivp").axes[0].get_yscale() == "log"
    narrow = {"march": [0.5, 0.45, 0.52, 0.5], "track": [0.55, 0.5, 0.5, 0.11]}
    assert study_figure(table(narrow), "grid", "ivp").axes[0].get_yscale() == "linear"
    assert study_figure(table(narrow), "grid", "ivp", log=True).axes[0].get_yscale() == "log"


def test_where_picks_one_reference_and_two_rows_at_one_x_are_an_error():
    rows = table(VALUES, extra={"reference": "sphere"}) + table(
        {"march": [1, 2, 3, 4]}, extra={"reference": "cone"})
    figure = study_figure(rows, "grid", "ivp", where={"reference": "cone"})
    data, _ = series_lines(figure)
    assert [line.get_label() for line in data] == ["march"]
    with pytest.raises(InputError, match="march has two rows at grid = 16 .*reference"):
        study_figure(rows, "grid", "ivp")


def test_failed_points_are_left_out():
    rows = table(VALUES)
    rows[1]["ivp"] = None
    data, _ = series_lines(study_figure(rows, "grid", "ivp"))
    assert list(data[0].get_xdata()) == [16, 32, 48]


@pytest.mark.parametrize("x, y, message", [("tau", "ivp", 'no column "tau"'),
                                           ("grid", "pdp", 'no column "pdp"')])
def test_unknown_columns(x, y, message):
    with pytest.raises(InputError, match=message):
        study_figure(table(VALUES), x, y)


def test_png_and_svg_files():
    paths = plot_study(write_table("t.csv", table(VALUES)), "grid", "ivp", "fig/ivp")
    assert paths == ["fig/ivp.png", "fig/ivp.svg"]
    with open("fig/ivp.png", "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    with open("fig/ivp.svg") as f:
        assert "<svg" in f.read()
    assert plot_study(table(VALUES), "grid", "ivp", "one.svg") == ["one.svg"]


def test_without_matplotlib_the_error_says_what_to_install(monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "matplotlib.figure", None)
    with pytest.raises(MissingExtraError, match=r'pip install "rqs[-\w]*\[plot\]"'):
        study_figure(table(VALUES), "grid", "ivp")
