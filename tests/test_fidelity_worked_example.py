"""Sec. 5.2.3 answers as the dissertation prints it (issue 12, design notes 6 and 10).

The worked example is typed word for word at the `rqs> ` prompt, through a
pseudo-terminal, continuation line included; the dissertation shows
`gsap 1.591412e-01`.  The quantization that gives it (design note 6) is
checked independently: the byte array is rebuilt here from the formula and
the sphere's own min/max, and its isosurface area computed by scikit-image.
"""

import math
import os
import sys

import numpy as np
import pytest

from rqs.shell import make_interp

pexpect = pytest.importorskip("pexpect")

PROMPT = "rqs> "

# The session of Sec. 5.2.3: (typed line, what the shell answers); None: a
# continuation line, answered by the continuation prompt.
SESSION = [
    ("load_module march.so InstallMarch", "module0"),
    ("load_module rqs.so InstallRQS", "module1"),
    ("fsphere -radius 1.0 -point { 0.0 0.0 0.0 } \\", None),
    ("-world { -1.5 -1.5 -1.5 } { 1.5 1.5 1.5 }", "sph0"),
    ("volume byte 64 64 64 -function sph0", "vol0"),
    ("march vol0 -low 0 -high 212", "surf0"),
    ("gsap sph0 surf0 -relative", "gsap 1.591412e-01"),
]


def test_worked_example_at_the_prompt_prints_the_dissertations_line(tmp_path):
    env = dict(os.environ, HOME=str(tmp_path), TERM="dumb")
    env.pop("RQS_HISTORY", None)
    child = pexpect.spawn(sys.executable, ["-m", "rqs"], env=env, encoding="utf-8",
                          timeout=60, dimensions=(24, 200))
    child.expect_exact(PROMPT)
    for line, answer in SESSION:
        child.sendline(line)
        if answer is None:
            child.expect_exact("> ")
            continue
        child.expect_exact(PROMPT)
        output = child.before.replace("\r\n", "\n").split("\n", 1)[-1].strip()
        assert output == answer, line
    child.sendline("exit")
    child.expect(pexpect.EOF)


def worked_example(interp, quantize=""):
    interp.eval("load_module march.so InstallMarch")
    interp.eval("load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 1.0 -point { 0.0 0.0 0.0 } -world { -1.5 -1.5 -1.5 } { 1.5 1.5 1.5 }")
    interp.eval(f"volume byte 64 64 64 -function sph0 {quantize}")
    interp.eval("march vol0 -low 0 -high 212")


def test_default_bytes_run_downward_from_the_functions_own_min_and_max():
    """v' = 255 − floor((v − min)/(max − min)·255), min/max of sph0 over its world (−1, 5.75)."""
    skimage = pytest.importorskip("skimage.measure")
    interp = make_interp("rqs", [])
    worked_example(interp)
    assert interp.eval("sph0 min") == "-1.0" and interp.eval("sph0 max") == "5.75"
    x = np.linspace(-1.5, 1.5, 64)
    z, y, xx = np.meshgrid(x, x, x, indexing="ij")
    f = xx**2 + y**2 + z**2 - 1.0
    expected = np.clip(255 - np.floor((f + 1.0) / 6.75 * 255), 0, 255).astype(np.uint8)
    for k, j, i in [(0, 0, 0), (31, 31, 31), (10, 40, 20), (63, 0, 32)]:
        assert int(float(interp.eval(f"vol0 value {{{x[i]} {x[j]} {x[k]}}}"))) == expected[k, j, i]
    # The volume keeps its scale: byte 0 is F = max, byte 255 is F = min.
    assert [float(v) for v in interp.eval("vol0 scale").split()] == [5.75, -1.0]
    # The band 0..212 is F >= 0.138: scikit-image's area of that isosurface
    # against the unit sphere's 4π is the dissertation's 0.159 (level 212, the
    # band's high end, where march interpolates).
    verts, faces, _, _ = skimage.marching_cubes(expected.astype(float), 212.0, spacing=(3 / 63,) * 3)
    area = skimage.mesh_surface_area(verts, faces)
    gsap = float(interp.eval("lindex [gsap sph0 surf0 -relative] 1"))
    assert gsap == pytest.approx(area / (4 * math.pi) - 1, abs=1e-6)
    assert gsap == pytest.approx(0.1591412, abs=5e-8)


def test_section_2_2_upward_quantization_is_one_option_away():
    """`-quantize up`: Sec. 2.2 as printed, floor((v − min)/(max − min)·255) over the samples."""
    interp = make_interp("rqs", [])
    worked_example(interp, "-quantize up")
    x = np.linspace(-1.5, 1.5, 64)
    fmin = 3 * (x[31] ** 2) - 1.0  # the sampled minimum, nearest nodes to the centre
    assert [float(v) for v in interp.eval("vol0 scale").split()] == pytest.approx([fmin, 5.75])
    assert float(interp.eval("vol0 value {1.5 1.5 1.5}")) == 255
    # Against the band's own isosurface (F = 4.61, eight corner caps) as before.
    assert interp.eval("gsap sph0 surf0 -relative -tau band") == "gsap -2.955375e-02"


def test_bad_quantize_is_an_error_that_names_the_choices():
    interp = make_interp("rqs", [])
    interp.eval("fsphere")
    with pytest.raises(Exception, match='bad -quantize "sideways": must be down or up'):
        interp.eval("volume byte 8 8 8 -function sph0 -quantize sideways")
    assert interp.eval("info commands vol0") == ""


def test_the_script_and_the_demo_print_the_dissertations_line():
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-m", "rqs", str(root / "scripts" / "worked_example.rqs")],
                         capture_output=True, text=True, check=True).stdout.split("\n")
    assert out[:6] == ["module0", "module1", "sph0", "vol0", "surf0", "gsap 1.591412e-01"]
