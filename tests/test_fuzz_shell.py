"""The shell under generated hostile scripts (issue 18): scripts/fuzz.py's six
classes (mutated differential scripts, random command sequences, nesting, huge
numbers, invalid bytes, bad inputs to RQS commands), seeded, each run in a
fresh interpreter in a worker process with a memory and a time limit.

No script may crash the worker (a signal), hang where tclsh does not, or let an
internal error (a Python exception) reach the user or hide in a caught error.
KNOWN_OPEN lists the internal errors still open in issue 18, by the text that
identifies each; as they are fixed their entries go, and any other finding fails.
The long run (50,000 scripts, and 2,000 mutated scripts against tclsh) is
`python3 scripts/fuzz.py --scripts 50000 --compare 2000` (docs/qa.md).
"""

import importlib.util
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("rqs_fuzz", ROOT / "scripts" / "fuzz.py")
fuzz = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fuzz)

pytestmark = pytest.mark.skipif(shutil.which("tclsh") is None, reason="tclsh judges hangs")

# (text in the finding, where it is open) -- the remaining sites of issue 18.
KNOWN_OPEN = [
    # e.g. ('internal error in "format": ValueError', "cmd_format: format %.99999999999999999999999f 1"),
    # (the format, binary, string repeat and lrepeat sizes listed here were fixed, issue 18)
]

PER_CLASS = {"nesting": 40}      # nesting scripts are the slow ones
LIMIT = 15.0


def _open_findings(report):
    left = []
    for finding in report["findings"]:
        text = finding["problem"] + "\n" + finding["script"]
        if not any(mark in text for mark, _where in KNOWN_OPEN):
            left.append(finding)
    return left


@pytest.mark.parametrize("kind", fuzz.CLASSES)
def test_generated_scripts_neither_crash_nor_hang_nor_show_internal_errors(kind, monkeypatch):
    # CI nests up to 100 deep; the long run goes to 20,000.
    monkeypatch.setattr(fuzz, "NESTING_SIZES", [10, 50, 100])
    count = PER_CLASS.get(kind, 150)
    report = fuzz.fuzz(count, seed=18, limit=LIMIT, classes=(kind,))
    assert report["counts"]["scripts"] == count
    left = _open_findings(report)
    assert left == [], "\n\n".join(f"{f['problem'][:400]}\n--- script:\n{f['script'][:800]}"
                                   for f in left[:5])
