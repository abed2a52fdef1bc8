"""The Tcl-free library (rqs.algorithms, rqs.metrics): named results, plain exceptions,
pickling for worker processes, and the same numbers as the shell's commands."""

import math
import pickle
import subprocess
import sys

import numpy as np
import pytest

from rqs import algorithms, metrics
from rqs.errors import CoverageError, InputError, ParameterError
from rqs.metrics.band import NoBandError
from rqs.objects.functions import Sphere
from rqs.objects.volume import Volume

WORLD = ((-1.5, -1.5, -1.5), (1.5, 1.5, 1.5))


@pytest.fixture(scope="module")
def case():
    sphere = Sphere(radius=1.0, world=WORLD)
    volume = Volume.from_function(sphere, (24, 24, 24), "float")
    return sphere, volume, algorithms.march(volume, -10.0, 0.0)


def test_packages_import_neither_numpy_nor_tcl():
    code = ("import sys, rqs.algorithms, rqs.metrics; "
            "print(sorted(m for m in sys.modules if m == 'numpy' or m.startswith("
            "('rqs.tcl', 'rqs.gl', 'rqs.modules'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_running_the_library_loads_no_tcl():
    code = ("import sys\n"
            "from rqs import algorithms, metrics\n"
            "from rqs.objects.functions import Sphere\n"
            "from rqs.objects.volume import Volume\n"
            "s = Sphere(radius=1.0, world=((-1.5,) * 3, (1.5,) * 3))\n"
            "v = Volume.from_function(s, (12, 12, 12), 'float')\n"
            "for m in (algorithms.march(v, -9, 0), algorithms.track(v, -9, 0),\n"
            "          algorithms.tricon(v, -9, 0), algorithms.splcon(v, -9, 0)):\n"
            "    metrics.gsap(s, m); metrics.pdp(s, m, nsamples=100, seed=1)\n"
            "    metrics.ivp(s, m, nsamples=100, seed=1)\n"
            "print(sorted(m for m in sys.modules if m.startswith(('rqs.tcl', 'rqs.gl', 'rqs.modules'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_results_are_named_and_pickle(case):
    sphere, _, mesh = case
    g = metrics.gsap(sphere, mesh, relative=True)
    assert isinstance(g, metrics.GsapResult) and g.mode == "relative"
    assert g.value == pytest.approx((g.estimate - g.exact) / g.exact)
    assert g.exact == pytest.approx(4 * math.pi, rel=1e-12)
    v = metrics.vp(sphere, mesh)
    assert v.mode == "difference" and v.value == pytest.approx(v.estimate - v.exact)
    p = metrics.pdp(sphere, mesh, nsamples=2000, seed=5)
    i = metrics.ivp(sphere, mesh, nsamples=2000, seed=5, normalize="range")
    assert (p.nsamples, p.seed, p.low, p.high) == (2000, 5, -10.0, 0.0)
    assert i.tau_high == 0.0 and not i.byte_levels
    image = metrics.pdp_image(sphere, mesh)
    assert image.min == pytest.approx(mesh.vertex_data["error"].min())
    for result in (g, v, p, i, image):
        assert pickle.loads(pickle.dumps(result)) == result
    with pytest.raises(AttributeError):
        p.value = 0.0                       # frozen


def test_surfaces_pickle(case):
    _, volume, mesh = case
    for surface in (mesh, algorithms.splcon(volume, -10.0, 0.0)):
        copy = pickle.loads(pickle.dumps(surface))
        assert metrics.gsap(Sphere(radius=1.0, world=WORLD), copy) == \
            metrics.gsap(Sphere(radius=1.0, world=WORLD), surface)


def test_exceptions_are_plain_python_errors_and_pickle(case):
    sphere, volume, mesh = case
    with pytest.raises(ParameterError) as info:
        metrics.pdp(sphere, mesh, nsamples=1)
    assert isinstance(info.value, ValueError) and info.value.parameters == ("nsamples",)
    assert str(info.value).startswith("nsamples must be at least 2")
    with pytest.raises(ParameterError, match="low 5.0 is greater than high 1.0"):
        algorithms.march(volume, 5, 1)
    with pytest.raises(ParameterError, match="npts 2 is too small"):
        algorithms.tricon(volume, -10.0, 0.0, npts=2)
    small = Sphere(radius=0.5, world=((-0.5,) * 3, (0.5,) * 3))
    with pytest.raises(CoverageError, match="the reference does not cover the surface"):
        metrics.gsap(small, mesh)
    with pytest.raises(InputError, match="outside the grid"):
        algorithms.track(volume, -10.0, 0.0, seed=(99, 0, 0))
    for exc in (ParameterError("nsamples must be at least 2", "nsamples"),
                NoBandError("low", "high"), CoverageError("the reference does not cover")):
        copy = pickle.loads(pickle.dumps(exc))
        assert type(copy) is type(exc) and str(copy) == str(exc)
        assert getattr(copy, "parameters", None) == getattr(exc, "parameters", None)


def test_progress_is_done_total(case):
    _, volume, mesh = case
    calls = []
    algorithms.march(volume, -10.0, 0.0, progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (24, 24)
    calls.clear()
    metrics.pdp(Sphere(radius=1.0, world=WORLD), mesh, nsamples=300_000, seed=1,
                progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (300_000, 300_000) and len(calls) > 1


def test_library_equals_the_shell(case):
    from rqs.modules.registry import registry
    from rqs.shell import make_interp

    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so")
    interp.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume float 24 24 24 -function sph0")
    handle = interp.eval("march vol0 -low -10 -high 0")
    sphere = registry(interp).get("sph0")
    mesh = registry(interp).get(handle)
    p = metrics.pdp(sphere, mesh, nsamples=5000, seed=3)
    assert interp.eval(f"pdp sph0 {handle} -nsamples 5000 -seed 3") == \
        f"pdp {{5000 3}} {{{p.value:e} {p.error:e}}}"
    i = metrics.ivp(sphere, mesh, nsamples=5000, seed=3)
    assert interp.eval(f"ivp sph0 {handle} -nsamples 5000 -seed 3") == \
        f"ivp {{5000 3}} {{-10.0 0.0}} {{{i.value:e} {i.error:e}}}"
    assert interp.eval(f"gsap sph0 {handle} -abs") == \
        f"gsap {metrics.gsap(sphere, mesh, absolute=True).value:e}"
    assert np.array_equal(algorithms.march(registry(interp).get("vol0"), -10, 0).faces, mesh.faces)


def test_the_shell_names_options_and_handles_in_library_errors():
    from rqs.shell import make_interp
    from rqs.tcl.errors import TclError

    interp = make_interp("rqs", [])
    interp.eval("load_module march; load_module rqs.so; fsphere; volume float 8 8 8 -function sph0")
    interp.eval("march vol0 -low -10 -high 0")
    interp.eval("fsphere -radius 0.3 -world {-0.3 -0.3 -0.3} {0.3 0.3 0.3}")
    cases = {
        "pdp sph0 surf0 -nsamples 1": "-nsamples must be at least 2: the 95% interval needs two samples",
        "pdp sph0 surf0 -seed -1": '-seed must be a non-negative integer but got "-1"',
        "march vol0 -low 3 -high 1": "march: -low 3.0 is greater than -high 1.0: the threshold band is empty",
        "ivp sph0 surf0 -low 1 -high 0": "-low 1.0 is greater than -high 0.0: the threshold band is empty",
    }
    for script, message in cases.items():
        with pytest.raises(TclError) as info:
            interp.eval(script)
        assert info.value.message == message
    with pytest.raises(TclError, match='^reference "sph1" does not cover surface "surf0": '):
        interp.eval("gsap sph1 surf0")


@pytest.mark.parametrize("call, kind, message", [
    (lambda s, m: metrics.gsap(s, m, tau=[1]), ParameterError, r'bad tau "\[1\]": must be band'),
    (lambda s, m: metrics.vp(s, m, tau=math.nan), ParameterError, "tau must be a number, not NaN"),
    (lambda s, m: metrics.ivp(s, m, low="a"), ParameterError, "low must be a number, not 'a'"),
    (lambda s, m: metrics.ivp(s, m, high=math.nan), ParameterError, "high must be a number, not NaN"),
    (lambda s, m: metrics.pdp_image(None, m), InputError, "reference must be a function or a volume, not None"),
    (lambda s, m: metrics.ivp_image(m, m), InputError, "not a MeshSurface"),
])
def test_bad_metric_arguments_are_rqs_errors(case, call, kind, message):
    # QA 2026-12-17 evening: TypeError, an integral "not converging" on NaN, ValueError, AttributeError
    sphere, _, mesh = case
    with pytest.raises(kind, match=message):
        call(sphere, mesh)
    assert metrics.gsap(sphere, mesh, tau=np.float32(0.0)) == metrics.gsap(sphere, mesh)
