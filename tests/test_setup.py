"""The README's first command: scripts/install.sh makes a virtual environment, installs
rqs there and runs a command in it (issue 17), with this Python or the system one.

The venvs see the installed packages (--system-site-packages, and --without-pip:
the installed pip serves) and pip resolves no dependencies, so the tests are
quick; what they check is the set-up itself: a fresh venv, an editable install
of this checkout, its `rqs` command, and the demo run through it.  With the
system Python the build needs no network either (Debian's setuptools and wheel
build it); with this one pip fetches setuptools for the build, and the test is
skipped when the package index cannot be reached.
"""

import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "scripts" / "install.sh"
QUICK = {"RQS_VENV_OPTIONS": "--system-site-packages --without-pip",
         "RQS_PIP_OPTIONS": "--no-deps"}
OFFLINE = dict(QUICK, RQS_PIP_OPTIONS="--no-deps --no-build-isolation")
NO_INDEX = ("Could not find a version that satisfies", "Failed to establish",
            "Max retries exceeded", "Temporary failure in name resolution")


def install(venv, *command, python=sys.executable, options=QUICK, timeout=300):
    env = dict(os.environ, PYTHON=python, RQS_VENV=str(venv), **options)
    env.pop("VIRTUAL_ENV", None)
    return subprocess.run(["sh", str(SCRIPT), *command], env=env, capture_output=True, check=False,
                          text=True, timeout=timeout)


def test_the_first_command_installs_into_a_fresh_venv_and_runs_the_demo(tmp_path):
    venv = tmp_path / "venv"
    run = install(venv, "rqs", "--version")
    if run.returncode and any(text in run.stderr for text in NO_INDEX):
        pytest.skip("the package index is out of reach (pip needs setuptools to build)")
    assert run.returncode == 0, run.stderr
    assert (venv / "bin" / "rqs").exists()
    check_version(run.stdout)
    # the rqs found on PATH is the venv's, and its Python is the venv's
    run = install(venv, "sh", "-c", "command -v rqs; python -c 'import sys; print(sys.prefix)'")
    assert run.stdout.split() == [str(venv / "bin" / "rqs"), str(venv)]
    stamp = (venv / ".rqs-installed").stat().st_mtime_ns
    out = tmp_path / "out"
    run = install(venv, "rqs", str(ROOT / "scripts" / "demo.rqs"), str(out))
    assert run.returncode == 0, run.stderr
    assert "gsap 1.591412e-01" in run.stdout and "wrote" in run.stdout   # Sec. 5.2.3
    assert (out / "demo.png").stat().st_size > 10_000
    # a second run does not install again
    assert (venv / ".rqs-installed").stat().st_mtime_ns == stamp


def check_version(text):
    """`rqs --version` of a fresh install names every extra of pyproject.toml, each
    present exactly when the distributions it requires are installed."""
    lines = text.splitlines()
    assert lines[0].startswith("rqs ") and "rqs-shell" in lines[0]
    listed = {}
    for line in lines[1:]:
        head, _, names = line.partition(": ")
        for name in names.split("  (")[0].split():
            listed[name] = head == "extras present"
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]
    assert set(listed) == set(extras)
    from importlib.util import find_spec

    assert listed["plot"] == (find_spec("matplotlib") is not None)


def test_an_unknown_python_is_a_clear_error(tmp_path):
    run = install(tmp_path / "venv", "rqs", python=str(tmp_path / "no-python"))
    assert run.returncode != 0 and "cannot make virtual environments" in run.stderr
    assert not (tmp_path / "venv").exists()


SYSTEM_PYTHON = Path("/usr/bin/python3")


@pytest.mark.skipif(not SYSTEM_PYTHON.exists() or not list(
    Path("/usr/lib").glob("python3*/EXTERNALLY-MANAGED")), reason="no externally managed "
    "system Python here")
def test_the_system_python_that_refuses_pip_works_through_the_venv(tmp_path):
    if subprocess.run([str(SYSTEM_PYTHON), "-c", "import ensurepip, venv"],
                      check=False).returncode:
        pytest.skip("the system Python has no venv (python3-venv is not installed)")
    if subprocess.run([str(SYSTEM_PYTHON), "-c", "import setuptools, wheel"],
                      check=False).returncode:
        pytest.skip("the system Python has no setuptools to build without the network")
    # the premise: PEP 668 refuses installing into the system Python itself
    if shutil.which("pip", path="/usr/bin"):
        refused = subprocess.run([str(SYSTEM_PYTHON), "-m", "pip", "install", "--dry-run",
                                  "--no-deps", "--no-build-isolation", "-e", str(ROOT)],
                                 capture_output=True, text=True, check=False)
        assert refused.returncode != 0 and "externally-managed" in refused.stderr
    run = install(tmp_path / "venv", "rqs", "-c", "puts [expr {6 * 7}]",
                  python=str(SYSTEM_PYTHON), options=OFFLINE)
    assert run.returncode == 0, run.stderr
    assert run.stdout == "42\n"
