"""A study's table on disk: rows streamed to CSV and JSON lines as points finish.

``NAME.jsonl`` is the record: one JSON object per finished point, appended
and flushed at once, so a study stopped at any moment (Ctrl-C, a killed
worker, a closed laptop) keeps every row it finished.  ``NAME.csv`` holds the
same rows for spreadsheets and plots.  ``NAME.study.json`` says which point
function and study seed made the rows, so that a rerun with the same output
reuses them only when they are the same study's.
"""

import csv
import io
import json
import os

from rqs.errors import FileFormatError, InputError
from rqs.objects.fileio import access_error
from rqs.objects.formats.atomic import atomic_write
from rqs.studies.design import ID


def base_name(output):
    """The output name without the extension of either table."""
    output = os.fspath(output)
    for ext in (".csv", ".jsonl", ".study.json"):
        if output.endswith(ext):
            return output[: -len(ext)]
    return output


def _cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (bool, list, dict)):
        return json.dumps(value)
    return value


def read_rows(path):
    """The rows of a JSON lines table; a last line cut off mid-write is dropped."""
    rows = []
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
    except FileNotFoundError:
        return rows
    except OSError as exc:
        raise access_error("read study rows", path, exc) from exc
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            if number >= len(lines) - 1:  # the unfinished last write of a stopped study
                break
            raise FileFormatError(path, f"line {number} is not a JSON object") from None
        if not isinstance(row, dict) or ID not in row:
            raise FileFormatError(path, f'line {number} is not a study row (no "{ID}" key)')
        rows.append(row)
    return rows


class RowStore:
    """The rows of one output, kept in memory and mirrored to its two tables."""

    def __init__(self, output, description):
        base = base_name(output)
        self.csv_path = base + ".csv"
        self.jsonl_path = base + ".jsonl"
        self.meta_path = base + ".study.json"
        directory = os.path.dirname(base)
        try:
            if directory:
                os.makedirs(directory, exist_ok=True)
            self._check_description(description)
        except OSError as exc:
            raise access_error("create study", exc.filename or base, exc) from exc
        self.rows = {row[ID]: row for row in read_rows(self.jsonl_path)}
        self.columns = []
        self._rewrite(list(self.rows.values()))

    def _check_description(self, description):
        try:
            with open(self.meta_path, encoding="utf-8") as f:
                old = json.load(f)
        except FileNotFoundError:
            _replace(self.meta_path, json.dumps(description, indent=1))
            return
        except json.JSONDecodeError:
            raise FileFormatError(self.meta_path, "not a study description (JSON)") from None
        if old != description:
            raise InputError(
                f"{self.jsonl_path} holds another study's rows ({old}, this study is "
                f"{description}): choose another output or delete the old one")

    def _add_columns(self, row):
        new = [key for key in row if key not in self.columns]
        self.columns.extend(new)
        return bool(new)

    def _rewrite(self, rows):
        self.columns = []
        for row in rows:
            self._add_columns(row)
        _replace(self.jsonl_path, "".join(json.dumps(row) + "\n" for row in rows))
        self._rewrite_csv(rows)

    def _rewrite_csv(self, rows):
        text = io.StringIO(newline="")
        writer = csv.DictWriter(text, self.columns)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: _cell(v) for k, v in row.items()})
        _replace(self.csv_path, text.getvalue())

    def add(self, row):
        """Store a finished point's row in both tables at once."""
        self.rows[row[ID]] = row
        with open(self.jsonl_path, "a", encoding="utf-8") as f:
            f.write(json.dumps(row) + "\n")
        if self._add_columns(row):  # a column the header lacks: write the CSV anew
            self._rewrite_csv(list(self.rows.values()))
        else:
            with open(self.csv_path, "a", encoding="utf-8", newline="") as f:
                csv.DictWriter(f, self.columns).writerow({k: _cell(v) for k, v in row.items()})

    def finish(self, order):
        """Write both tables in the study's order (rows of other points after them)."""
        rank = {pid: i for i, pid in enumerate(order)}
        rows = sorted(self.rows.values(), key=lambda r: rank.get(r[ID], len(rank)))
        self._rewrite(rows)


def _replace(path, text):
    """A whole table written anew replaces the old one only once complete (formats.atomic);
    rows appended as points finish are a log that a resumed study reads back."""
    with atomic_write(path) as f:
        f.write(text.encode("utf-8"))
