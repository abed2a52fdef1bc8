"""Tab completion that knows what comes next, driven through a pseudo-terminal (issue 17).

Each case types a partial line and Tab; the line is then finished and run, so
what the completion wrote shows in what the command does.
"""

import os
import sys

import pytest

pexpect = pytest.importorskip("pexpect")

PROMPT = "rqs> "
SETUP = ("load_module march; load_module rqs.so InstallRQS; "
         "fsphere -radius 1 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}; "
         "volume float 16 16 16 -function sph0; march vol0 -low -3 -high 0; puts ready")


@pytest.fixture
def child(tmp_path):
    env = dict(os.environ, HOME=str(tmp_path), TERM="dumb")
    env.pop("RQS_HISTORY", None)
    child = pexpect.spawn(sys.executable, ["-m", "rqs"], env=env, cwd=str(tmp_path),
                          encoding="utf-8", timeout=60, dimensions=(24, 200))
    child.expect_exact(PROMPT)
    child.sendline(SETUP)
    child.expect_exact("ready")
    child.expect_exact(PROMPT)
    yield child
    child.sendline("exit")
    child.expect(pexpect.EOF)


def run(child, *keys):
    """Send the keys, then Enter; the output up to the next prompt."""
    for k in keys:
        child.send(k)
    child.send("\r")
    child.expect_exact(PROMPT)
    return child.before.replace("\r\n", "\n")


def test_widget_subcommand_after_a_handle(child):
    # Tcl's own commands concat and continue also start with "con": a handle's
    # subcommands come first
    out = run(child, "sph0 con\t")
    assert "sph0 configure" in out and "{-radius 1.0}" in out


def test_options_of_the_command_and_of_its_subcommand(child, tmp_path):
    out = run(child, "march vol0 -lo\t-3 -hi\t0")
    # Python's readline appends nothing to a unique match: the completer adds the space
    assert "march vol0 -low -3 -high 0" in out and "surf1" in out
    (tmp_path / "target-volume.raw").write_text("")
    out = run(child, "vol0 write -r\tta\t")
    assert "vol0 write -raw target-volume.raw" in out
    assert (tmp_path / "target-volume.raw").stat().st_size == 4 * 16 ** 3


def test_handles_of_the_kind_the_argument_wants(child):
    # gsap's reference is a function or volume (so "s" is sph0, not surf0), then a surface
    out = run(child, "gsap s\ts\t-rel\t")
    assert "gsap sph0 surf0 -relative" in out and "gsap -" in out
    # after march, only volumes
    out = run(child, "march \t-low -3 -high 0")
    assert "march vol0 -low" in out and "surf1" in out


def test_ambiguous_completions_are_listed(child):
    # two handles fit gsap's reference (the function and the volume): a second Tab lists both
    child.send("gsap \t\t")
    child.expect(r"sph0\s+vol0")
    child.expect_exact(PROMPT)   # readline redraws the prompt and the line
    child.send("\x15")     # clear the line
    out = run(child, "puts listed")
    assert "listed" in out


def test_file_names_after_a_file_option(child, tmp_path):
    (tmp_path / "pictures").mkdir()
    out = run(child, "snapshot surf0 pic\tone.png -err\tn\t")
    assert "snapshot surf0 pictures/one.png -error none" in out
    assert (tmp_path / "pictures" / "one.png").stat().st_size > 1000


def test_completer_contexts_without_a_terminal(tmp_path):
    """The same completer, asked directly: each context of the synopses."""
    from rqs.completion import Completer
    from rqs.shell import make_interp

    interp = make_interp("test", [])
    interp.eval(SETUP.replace("; puts ready", "") + "; glRaster .r; load_module splcon; splcon vol0 -low -3 -high 0")
    complete = Completer(interp)

    def ask(line):
        text = "" if line.endswith(" ") else line.split()[-1]
        return sorted({c for c in complete.candidates(line, len(line) - len(text), text)
                       if c.startswith(text)})

    assert ask("sph0 con") == ["configure"]
    assert ask("sph0 configure -r") == ["-radius"]
    assert ask(".r ") == ["configure", "current", "destroy", "mapped", "normal", "overlay",
                          "underlay"]
    assert ask("vol0 write -") == ["-byteorder", "-raw", "-vdf"]
    assert ask("vol0 write -raw x -byteorder ") == ["big", "little"]
    assert ask("glImage ") == ["get", "put"]
    assert ask("glImage get x.png -") == ["-composite", "-height", "-width", "-x", "-y"]
    assert ask("pdp ") == ["sph0", "vol0"]                  # a reference: function or volume
    assert ask("volume float 8 8 8 -function ") == ["sph0"]  # only functions
    assert ask("mstats ") == ["surf0"] and ask("splmesh ") == ["surf1"]
    assert ask("objDelete ") == ["sph0", "surf0", "surf1", "vol0"]
    assert ask("destroy ") == [".r"]
    assert ask("unload_module ") == ["module0", "module1", "module2"]
    assert "tricon" in ask("load_module tr")
    assert ask("help ma") == ["march"] and "volume" in ask("help v")
    assert ask("spline surf1 ") == []     # spline's "command" is not help's
    assert {"obj", "ply", "stl"} <= set(ask("meshwrite surf0 x.ply -format "))
    given = ask("march vol0 -low 0 -")                 # -low is given already
    assert "-low" not in given and {"-high", "-status"} <= set(given)
    assert ask("puts [march ") == ["vol0"] and ask("set a 1; gsap sph0 ") == ["surf0", "surf1"]
    assert ask("set x $") and all(c.startswith("$") for c in ask("set x $"))
