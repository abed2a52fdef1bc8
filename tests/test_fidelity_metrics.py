"""What gsap, vp and pdp measure against (issue 12, design notes 10-12).

With a function reference the real surface is the function object's own,
F = 0 (its `area`, App. A's distance functions), clipped to the world box;
`-tau band` measures against the band's isosurface F = τ (in function units),
`-tau VALUE` against F = VALUE.  ivp keeps comparing F(p) with the band's τ
(Eq. 4.7).  A volume reference is unchanged: its isosurface at the band.

Truth: a marching-cubes sphere of radius a = √1.21 = 1.1 (band F ≤ 0.21 of
the unit sphere's F) measured against the unit sphere has relative area
error ≈ a² − 1 = 0.21, relative volume error ≈ a³ − 1 = 0.331 and mean
distance ≈ a − 1 = 0.1; against its own band, errors of the grid's order.
"""

import math

import pytest

from rqs.shell import make_interp


@pytest.fixture
def interp():
    interp = make_interp("rqs", [])
    interp.eval("load_module march")
    interp.eval("load_module rqs.so InstallRQS")
    interp.eval("fsphere -radius 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume float 40 40 40 -function sph0")
    interp.eval("march vol0 -low -10 -high 0.21")
    return interp


def value(interp, command, index=1):
    result = interp.eval(command)
    word = interp.eval(f"lindex {{{result}}} {index}")
    return float(interp.eval(f"lindex {{{word}}} 0"))


def test_gsap_measures_against_the_function_s_own_surface(interp):
    """Same reconstructed area, ideal 4π (F = 0), 4π·1.21 (the band) or 4π·1.44 (F = 0.44)."""
    band = value(interp, "gsap sph0 surf0 -relative -tau band")
    assert abs(band) < 3e-3  # march's own error against its band's sphere
    assert value(interp, "gsap sph0 surf0 -relative") == pytest.approx((1 + band) * 1.21 - 1, rel=1e-6)
    assert value(interp, "gsap sph0 surf0 -relative -tau 0.21") == pytest.approx(band, rel=1e-6)
    assert value(interp, "gsap sph0 surf0 -relative -tau 0.44") == pytest.approx(
        (1 + band) * 1.21 / 1.44 - 1, rel=1e-6)
    area = (1 + band) * 1.21 * 4 * math.pi
    assert value(interp, "gsap sph0 surf0") == pytest.approx(area - 4 * math.pi, rel=1e-6)


def test_vp_measures_against_the_region_of_f_0(interp):
    """Ideal volumes 4π/3 (F <= 0) and 4π/3·1.1³ (the band)."""
    band = value(interp, "vp sph0 surf0 -relative -tau band")
    assert abs(band) < 5e-3
    assert value(interp, "vp sph0 surf0 -relative") == pytest.approx((1 + band) * 1.331 - 1, rel=1e-6)


def test_pdp_measures_distance_to_f_0(interp):
    """Marching cubes' points lie inside the sphere of radius 1.1 (F is convex along every
    edge, so each vertex and chord is inside): the distance to the unit sphere is
    ρ − 1 = 0.1 − (distance to the band's sphere), sample by sample, and to F = 0.44
    (radius 1.2) 0.1 + that distance."""
    sampled = "pdp sph0 surf0 -seed 7 -nsamples 5000"
    band = value(interp, f"{sampled} -tau band", 2)
    assert 0 < band < (3 / 39) ** 2 / (2 * 1.1)  # a chord's sagitta h²/2ρ at most
    assert value(interp, sampled, 2) == pytest.approx(0.1 - band, rel=1e-6)
    assert value(interp, f"{sampled} -tau 0.44", 2) == pytest.approx(0.1 + band, rel=1e-6)


def test_ivp_keeps_the_band_s_tau(interp):
    """Eq. 4.7: H = ((F(p) − τ)/τ)² with τ = 0.21, the band's end: small on this surface."""
    assert value(interp, "ivp sph0 surf0 -seed 7 -nsamples 5000", 3) < 1e-3
    with pytest.raises(Exception, match='bad option "-tau"'):
        interp.eval("ivp sph0 surf0 -tau band")


def test_a_volume_reference_is_unchanged(interp):
    """Its isosurface at the band: march's own surface, so gsap is 0."""
    assert value(interp, "gsap vol0 surf0 -relative") == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("metric", ["gsap", "vp", "pdp"])
def test_bad_tau_is_an_error(interp, metric):
    with pytest.raises(Exception, match='bad -tau "middle": must be band or a number'):
        interp.eval(f"{metric} sph0 surf0 -tau middle")
