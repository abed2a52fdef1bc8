"""Differential testing against tclsh: run a Tcl script under rqs and under
/usr/bin/tclsh and compare stdout, stderr and exit status exactly.

Scripts live in tests/tcl_scripts/<area>/*.tcl.  A test module does

    from tcl_diff import scripts, check_script
    @pytest.mark.parametrize("path", scripts("core"), ids=lambda p: p.name)
    def test_core(path):
        check_script(path)

rqs runs in-process by default (fast: a fresh Interp per script, with the
shell's batch semantics: uncaught error -> ::errorInfo on stderr, status 1;
`exit N` -> status N).  Set RQS_DIFF_SUBPROCESS=1 to run `python3 -P -m rqs
SCRIPT` instead.  Both run with the script's directory as working directory
and the script named by its file name, so traces agree.
"""

import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

TCLSH = shutil.which("tclsh") or ("/usr/bin/tclsh" if os.path.exists("/usr/bin/tclsh") else None)
ROOT = Path(__file__).resolve().parent / "tcl_scripts"
TIMEOUT = 60


def scripts(area):
    return sorted((ROOT / area).glob("*.tcl"))


def run_tclsh(path):
    p = subprocess.run([TCLSH, path.name], cwd=path.parent, capture_output=True,
                       timeout=TIMEOUT)
    return p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), p.returncode


def run_rqs_subprocess(path):
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parent.parent)
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    p = subprocess.run([sys.executable, "-P", "-m", "rqs", path.name], cwd=path.parent,
                       capture_output=True, timeout=TIMEOUT, env=env)
    return p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), p.returncode


def run_rqs_inprocess(path):
    from rqs.tcl import Interp
    from rqs.tcl.errors import TclError, TclExit

    interp = Interp()
    out, err = io.StringIO(), io.StringIO()
    interp.stdout, interp.stderr = out, err
    interp.set_var("argv0", path.name)
    interp.set_var("argv", "")
    interp.set_var("argc", "0")
    interp.set_var("tcl_interactive", "0")
    old = os.getcwd()
    os.chdir(path.parent)
    code = 0
    try:
        interp.eval_file(path.name)
    except TclExit as e:
        code = e.code
    except TclError as e:
        err.write((e.errorinfo or e.message) + "\n")
        code = 1
    finally:
        os.chdir(old)
        flush = getattr(interp, "flush_channels", None)
        if flush is not None:
            try:
                flush()
            except Exception:
                pass
    # as bytes written by a process (lone surrogates as their 3 UTF-8 bytes), read as tclsh's
    return tuple(s.encode("utf-8", "surrogatepass").decode("utf-8", "replace")
                 for s in (out.getvalue(), err.getvalue())) + (code,)


def run_rqs(path):
    if os.environ.get("RQS_DIFF_SUBPROCESS"):
        return run_rqs_subprocess(path)
    return run_rqs_inprocess(path)


def check_script(path):
    """Assert rqs and tclsh agree on stdout, stderr and exit status."""
    if TCLSH is None:
        pytest.skip("tclsh not installed")
    want = run_tclsh(path)
    got = run_rqs(path)
    assert got[0] == want[0], f"stdout differs for {path.name}"
    assert got[1] == want[1], f"stderr differs for {path.name}"
    assert got[2] == want[2], f"exit status differs for {path.name}"


def main(argv):
    """python3 tests/tcl_diff.py FILE...: show both outputs side by side."""
    for name in argv:
        path = Path(name).resolve()
        want = run_tclsh(path)
        got = run_rqs(path)
        ok = want == got
        print(f"== {path.name}: {'same' if ok else 'DIFFERENT'}")
        if not ok:
            for label, w, g in zip(("stdout", "stderr", "status"), want, got):
                if w != g:
                    print(f"-- {label} tclsh:\n{w}\n-- {label} rqs:\n{g}")


if __name__ == "__main__":
    main(sys.argv[1:])
