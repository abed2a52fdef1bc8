"""The Python API session of docs/api.md: it runs as written, without Tcl, and agrees with the shell.

The code is taken from the document's ```python blocks, so the two cannot
drift apart.  It runs in a fresh interpreter that must never import rqs.tcl;
the same inputs then go through the shell's commands, and every number the
shell prints must be the one the library returned.
"""

import json
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "api.md"

# Run after the document's blocks: what the shell is compared with, as JSON.
REPORT = """
import json, sys
print(json.dumps({
    "tcl_imported": any(m == "rqs.tcl" or m.startswith("rqs.tcl.") for m in sys.modules),
    "gsap": area.value, "gsap_relative": relative.value, "vp_relative": enclosed.value,
    "pdp": [distance.value, distance.error, distance.seed, distance.nsamples],
    "ivp": [isovalue.value, isovalue.error, isovalue.tau_low, isovalue.tau_high],
    "march": [len(surface.vertices), surface.polygon_count],
    "track": [len(tracked.vertices), tracked.polygon_count],
    "tricon": [len(tiled.vertices), tiled.polygon_count],
    "splcon": lofted.npatches,
    "from_array": [len(ball.vertices), ball.polygon_count, grid.shape],
}))
"""


def blocks():
    return re.findall(r"```python\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    code = "\n".join(blocks()) + REPORT
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path_factory.mktemp("api"), check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_the_document_has_the_whole_session():
    code = "\n".join(blocks())
    for call in ("rqs.sphere(", "rqs.Volume.from_function(", "rqs.march(", "rqs.gsap(",
                 "rqs.pdp(", "rqs.ivp(", "rqs.vp(", "rqs.Volume.from_array("):
        assert call in code


def test_the_session_runs_without_tcl(session):
    assert session["tcl_imported"] is False


def test_import_rqs_imports_no_numpy_and_no_tcl():
    code = ("import sys, rqs\n"
            "print(sorted(m for m in sys.modules if m == 'numpy' or m.startswith('rqs.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "['rqs.lazy']"


def shell(script):
    from rqs.shell import make_interp

    interp = make_interp("rqs", [])
    return [interp.eval(line) for line in script.strip().splitlines()]


def numbers(word):
    from rqs.tcl.values import split_list

    out = []
    for item in split_list(word):
        out += numbers(item) if len(split_list(item)) > 1 else [float(item)]
    return out


def counts(stats):
    """[vertices, polygons] of an mstats list."""
    from rqs.tcl.values import split_list

    fields = dict(split_list(item) for item in split_list(stats)[:2])
    return [int(fields["vertices"]), int(fields["polygons"])]


def test_the_metrics_equal_the_shells(session):
    results = shell("""
        fsphere -radius 0.8
        volume float 32 32 32 -function sph0
        load_module march
        load_module rqs.so
        march vol0 -low -1 -high 0
        gsap sph0 surf0
        gsap sph0 surf0 -relative
        vp sph0 surf0 -relative
        pdp sph0 surf0 -nsamples 20000 -seed 7
        ivp sph0 surf0 -nsamples 20000 -seed 7
        mstats surf0
    """)
    gsap, relative, vp, pdp, ivp, stats = results[5:]
    # The shell prints C's %e (App. C.4); the library's values print the same.
    assert gsap == f"gsap {session['gsap']:e}"
    assert relative == f"gsap {session['gsap_relative']:e}"
    assert vp == f"vp {session['vp_relative']:e}"
    value, error, seed, nsamples = session["pdp"]
    assert pdp == f"pdp {{{nsamples} {seed}}} {{{value:e} {error:e}}}"
    value, error, tau_low, tau_high = session["ivp"]
    assert numbers(ivp.split(" ", 1)[1]) == \
        [20000, 7, tau_low, tau_high, float(f"{value:e}"), float(f"{error:e}")]
    assert counts(stats) == session["march"]


def test_the_reconstructions_equal_the_shells(session):
    results = shell("""
        fsphere -radius 0.8
        volume float 32 32 32 -function sph0
        load_module track
        load_module tricon
        load_module splcon
        track vol0 -low -1 -high 0
        tricon vol0 -low -1 -high 0
        splcon vol0 -low -1 -high 0
        mstats surf0
        mstats surf1
        spline surf2 npatches
    """)
    track, tricon, npatches = results[8:]
    assert counts(track) == session["track"]
    assert counts(tricon) == session["tricon"]
    assert int(npatches) == session["splcon"]


def test_from_array_agrees_with_the_shells_raw_volume(session, tmp_path):
    # The document's array, written as raw float32 (x fastest) and read by `volume -raw`.
    z, y, x = np.mgrid[-1:1:24j, -1:1:32j, -1:1:40j]
    (x**2 + y**2 + z**2).astype("<f4").tofile(tmp_path / "ball.raw")
    results = shell(f"""
        volume float 40 32 24 -raw {tmp_path}/ball.raw -world {{-1 -1 -1}} {{1 1 1}}
        load_module march
        march vol0 -low 0.0 -high 0.64
        mstats surf0
    """)
    vertices, polygons, shape = session["from_array"]
    assert counts(results[-1]) == [vertices, polygons]
    assert shape == [40, 32, 24]


@pytest.mark.parametrize("points", [np.zeros((4, 2)), np.zeros((3, 2)), [1.0, 2.0],
                                    [[0, 0, "a"]], 3.0, np.zeros((2, 3, 2))])
def test_points_that_are_not_xyz_are_input_errors(points):
    """value/gradient/distance take (N, 3) points (docs/api.md): other shapes were
    reshaped silently ((3, 2) became two points) or raised numpy's ValueError (QA B38)."""
    import rqs

    sphere = rqs.sphere(radius=0.8)
    volume = rqs.Volume.from_function(sphere, (8, 8, 8), "float")
    for evaluate in (sphere.value, sphere.gradient, sphere.distance, volume.value):
        with pytest.raises(rqs.InputError, match=r"points must be"):
            evaluate(points)
    p = np.array([[0.1, -0.2, 0.3], [0.5, 0.5, 0.5]])        # the accepted forms: the formula's values
    expected = (p ** 2).sum(axis=1) - 0.64
    assert np.allclose(sphere.value(p), expected)
    assert np.allclose(sphere.value(p[0]), expected[:1])
    assert np.allclose(sphere.value(p.reshape(1, 2, 3)), expected)


@pytest.mark.parametrize("function", [None, "sph0", 3])
def test_sampling_something_that_is_not_a_function_is_an_input_error(function):
    import rqs

    with pytest.raises(rqs.InputError, match=r"must be a function or a volume, not"):
        rqs.Volume.from_function(function, (8, 8, 8), "float")
