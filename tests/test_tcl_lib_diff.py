"""Differential tests of the Tcl library commands (lists, strings, format,
scan, regexp, dicts, I/O, files, clock): every script in
tests/tcl_scripts/lib must give tclsh's stdout, stderr and exit status
(see tests/tcl_diff.py)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from tcl_diff import check_script, scripts  # noqa: E402


@pytest.mark.parametrize("path", scripts("lib"), ids=lambda p: p.name)
def test_lib_script(path):
    check_script(path)
