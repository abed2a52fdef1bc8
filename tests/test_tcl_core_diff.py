"""Differential tests of the Tcl core: every script in tests/tcl_scripts/core
must give tclsh's stdout, stderr and exit status (see tests/tcl_diff.py)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from tcl_diff import check_script, scripts  # noqa: E402


@pytest.mark.parametrize("path", scripts("core"), ids=lambda p: p.name)
def test_core_script(path):
    check_script(path)
