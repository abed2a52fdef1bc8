"""Metrics on marching-cubes spheres: convergence with grid density, volume references."""

import math

import numpy as np
import pytest

from rqs.algorithms import march, track
from rqs.errors import InputError
from rqs.metrics import gsap, ivp, ivp_image, pdp, sampling, vp
from rqs.metrics.band import resolve_band
from rqs.metrics.preservation import ideal_surface_area
from rqs.objects.functions import Sphere
from rqs.objects.volume import Volume

WORLD = ((-1.5, -1.5, -1.5), (1.5, 1.5, 1.5))


@pytest.fixture(scope="module")
def spheres():
    s = Sphere(radius=1.0, world=WORLD)
    out = {}
    for n in (32, 64, 128):
        vol = Volume.from_function(s, (n, n, n), "float")
        out[n] = (vol, march(vol, -10.0, 0.0, normals=False))
    return s, out


def test_metrics_shrink_as_grid_doubles(spheres):
    s, meshes = spheres
    g = [abs(gsap(s, meshes[n][1], relative=True).value) for n in (32, 64, 128)]
    v = [abs(vp(s, meshes[n][1], relative=True).value) for n in (32, 64, 128)]
    p = [pdp(s, meshes[n][1], nsamples=50_000, seed=1).value for n in (32, 64, 128)]
    i = [ivp(s, meshes[n][1], nsamples=50_000, seed=1, normalize="range").value for n in (32, 64, 128)]
    for series in (g, v, p, i):
        assert series[0] > series[1] > series[2] > 0
    # Marching cubes is second order: about 4x less pdp per doubling.
    assert 2.5 < p[0] / p[1] < 6 and 2.5 < p[1] / p[2] < 6


def test_pdp_equals_independent_mean_on_the_same_samples(spheres):
    s, meshes = spheres
    mesh = meshes[64][1]
    result = pdp(s, mesh, nsamples=80_000, seed=123)
    value, error, seed = result.value, result.error, result.seed
    points = np.concatenate([p for p, _ in sampling.sample_chunks(mesh, 80_000, 123)])
    exact = np.abs(np.sqrt((points ** 2).sum(axis=1)) - 1.0)
    assert value == pytest.approx(exact.mean(), rel=1e-10)
    t = 1.9600  # t(0.975, 79999) to four digits
    assert error == pytest.approx(t * exact.std(ddof=1) / math.sqrt(exact.size), rel=1e-3)


def test_gsap_vs_float_march_matches_trimesh_area(spheres):
    import trimesh

    s, meshes = spheres
    mesh = meshes[64][1]
    tm = trimesh.Trimesh(mesh.vertices, mesh.triangles(), process=False)
    assert gsap(s, mesh).value == pytest.approx(tm.area - 4 * math.pi, rel=1e-9)
    assert vp(s, mesh).value == pytest.approx(tm.volume - 4 / 3 * math.pi, rel=1e-9)


def test_volume_reference_is_its_own_isosurface(spheres):
    s, meshes = spheres
    vol, mesh = meshes[32]
    # The reconstruction is the reference volume's isosurface: every metric is (almost) 0.
    assert gsap(vol, mesh).value == 0.0
    assert vp(vol, mesh).value == 0.0
    value = pdp(vol, mesh, nsamples=20_000, seed=4).value
    assert value < 1e-12
    value = ivp(vol, mesh, nsamples=20_000, seed=4, normalize="range").value
    assert value < 1e-15


def test_volume_reference_pdp_matches_analytic_distance(spheres):
    # A 32³ reconstruction against the 128³ volume: close to its distance to the true sphere.
    s, meshes = spheres
    fine = meshes[128][0]
    coarse = meshes[32][1]
    against_volume = pdp(fine, coarse, nsamples=20_000, seed=8).value
    against_sphere = pdp(s, coarse, nsamples=20_000, seed=8).value
    assert against_volume == pytest.approx(against_sphere, rel=0.15)


def test_byte_volume_threshold_converted_to_function_units():
    # Sec. 2.2's upward bytes: level L is τ = min + L·(max − min)/255 in the sphere's units.
    s = Sphere(radius=1.0, world=WORLD)
    vol = Volume.from_function(s, (32, 32, 32), "byte", quantize="up")
    level = 60
    mesh = march(vol, 0, level, normals=False)
    fmin, fmax = vol.scale
    tau = fmin + level * (fmax - fmin) / 255
    result = ivp(s, mesh, nsamples=20_000, seed=3)
    assert (result.low, result.high, result.byte_levels) == (0, 60, True)
    assert result.tau_high == pytest.approx(tau, rel=1e-12)
    band = resolve_band(s, mesh)
    assert not band.active_low and band.active_high
    # The ideal area is that of the sphere F = τ.
    assert ideal_surface_area(s, mesh) == pytest.approx(4 * math.pi * (1 + tau), rel=1e-12)


def test_track_staircase_area_is_three_halves(spheres):
    # A staircase of voxel faces has area ∫ (|n_x| + |n_y| + |n_z|) dA, which is 3/2 of the
    # sphere's area: gsap_signed → 0.5 for surface tracking while vp → 0.
    s, meshes = spheres
    vol = meshes[64][0]
    quads = track(vol, -10.0, 0.0)
    assert quads.faces.shape[1] == 4
    assert gsap(s, quads, relative=True).value == pytest.approx(0.5, abs=0.04)
    assert abs(vp(s, quads, relative=True).value) < 0.03
    result = pdp(s, quads, nsamples=20_000, seed=2)
    value, error = result.value, result.error
    assert 0 < value < vol.spacing[0]


def test_ivp_against_a_byte_reference_volume_uses_its_levels(spheres):
    # Reference: a byte volume quantized from the sphere; surface: from the float volume.
    # τ = 0 in function units is the byte level (0 − v0)/(v255 − v0)·255 of the reference,
    # scale = (v0, v255); its bytes run downward, so that is the band's low end there.
    s, meshes = spheres
    mesh = meshes[32][1]
    ref = Volume.from_function(s, (48, 48, 48), "byte")
    v0, v255 = ref.scale
    tau = (0.0 - v0) / (v255 - v0) * 255
    result = ivp(ref, mesh, nsamples=30_000, seed=6, normalize="none")
    value = result.value
    assert result.tau_low == pytest.approx(tau, rel=1e-12)
    points = np.concatenate([p for p, _ in sampling.sample_chunks(mesh, 30_000, 6)])
    assert value == pytest.approx(np.mean((ref.value(points) - tau) ** 2), rel=1e-9)


def test_pdp_with_two_crossed_band_ends_uses_the_nearer_sheet(spheres):
    s, meshes = spheres
    vol = meshes[64][0]
    shell = march(vol, -0.36, 0.44, normals=False)  # radii 0.8 and 1.2
    value = pdp(s, shell, nsamples=30_000, seed=3, tau="band").value
    points = np.concatenate([p for p, _ in sampling.sample_chunks(shell, 30_000, 3)])
    r = np.linalg.norm(points, axis=1)
    expected = np.minimum(np.abs(r - 0.8), np.abs(r - 1.2)).mean()
    assert value == pytest.approx(expected, rel=1e-10)
    assert ideal_surface_area(s, shell) == pytest.approx(4 * math.pi * (0.64 + 1.44), rel=1e-12)
    assert vp(s, shell, relative=True, tau="band").value == pytest.approx(
        (shell.enclosed_volume() - 4 / 3 * math.pi * (1.2 ** 3 - 0.8 ** 3))
        / (4 / 3 * math.pi * (1.2 ** 3 - 0.8 ** 3)), rel=1e-9)


def test_nan_reference_values_are_an_error_not_a_nan_result(spheres):
    s, meshes = spheres
    vol, mesh = meshes[32]
    holey = Volume.from_array(vol.data.copy(), world=vol.world)
    holey.data[:, :, 16:] = np.nan
    with pytest.raises(InputError, match="no finite value"):
        ivp(holey, mesh, nsamples=5000, seed=1, normalize="none")
    with pytest.raises(InputError, match="no finite value"):
        ivp_image(holey, mesh, normalize="none")
    assert "error" not in mesh.vertex_data
