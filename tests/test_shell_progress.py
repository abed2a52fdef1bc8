"""Progress while a function is sampled into a volume (issue 17), through rqs.progress:
with -status, or at the prompt from 256^3 nodes; silent otherwise."""

import re

import pytest


def make(interactive):
    from rqs.shell import make_interp

    interp = make_interp("test", [], interactive=interactive)
    interp.eval("fsphere -radius 1")
    return interp


def slices(text):
    return [(int(a), int(b)) for a, b in re.findall(r"^volume: slice (\d+)/(\d+) \(\d+%\)$",
                                                    text, re.MULTILINE)]


@pytest.mark.parametrize("dtype", ["float", "byte"])
def test_status_reports_the_slices_sampled(capsys, dtype):
    interp = make(False)
    handle = interp.eval(f"volume {dtype} 256 256 100 -function sph0 -status")
    steps = slices(capsys.readouterr().err)
    assert steps and steps[-1] == (100, 100)
    assert all(total == 100 for _, total in steps)
    done = [d for d, _ in steps]
    assert done == sorted(done) and len(done) >= 2
    # the volume is the one sampled without -status
    other = interp.eval(f"volume {dtype} 256 256 100 -function sph0")
    assert capsys.readouterr().err == ""            # batch: silent without -status
    assert interp.eval(f"{handle} range") == interp.eval(f"{other} range")


def test_the_prompt_shows_progress_for_a_large_volume_only(capsys):
    interp = make(True)
    interp.eval("volume float 32 32 32 -function sph0")
    assert capsys.readouterr().err == ""
    interp.eval("volume float 256 256 256 -function sph0")
    assert slices(capsys.readouterr().err)[-1] == (256, 256)
