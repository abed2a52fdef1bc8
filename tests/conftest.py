"""Shared test set-up.

Each test runs in its own temporary directory, so a command that writes a
file by a relative name (`vol0 write -raw NAME`, `glImage get NAME`) can
never leave it in the repository.
"""

import pytest


@pytest.fixture(autouse=True)
def _run_in_tmp_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
