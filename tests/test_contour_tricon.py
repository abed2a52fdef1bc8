"""tricon (Sec. 3.3): tiling with elementary triangles by Eq. 3.2.

Truth: the tiling constraints of Sec. 3.3.1 checked by counting edges, the
frustum's lateral area pi (r1 + r2) sqrt((r1 - r2)^2 + h^2), and the
analytic area of the spherical caps beyond the first and last slice that
holds a contour (Sec. 6.2.1, Fig. 6.4).
"""

import numpy as np
import pytest

from rqs.algorithms import tricon
from rqs.algorithms.tiling import tile_pair
from rqs.errors import ParameterError


def circle(r, n, z, phase=0.0):
    t = phase + 2 * np.pi * np.arange(n) / n
    return np.stack([r * np.cos(t), r * np.sin(t), np.full(n, z)], axis=1)


def edge_counts(faces):
    edges = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2)
    edges.sort(axis=1)
    uniq, counts = np.unique(edges, axis=0, return_counts=True)
    return {tuple(e): c for e, c in zip(uniq, counts)}


def band_area(vertices, faces):
    v = vertices
    return 0.5 * np.linalg.norm(np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]]), axis=1).sum()


def frustum_area(r1, r2, h):
    return np.pi * (r1 + r2) * np.hypot(r1 - r2, h)


@pytest.mark.parametrize("n, m", [(40, 57), (57, 40), (3, 30), (64, 64)])
def test_concentric_circles_tiling_constraints(n, m):
    lower, upper = circle(2.0, n, 0.0), circle(1.2, m, 0.8, phase=0.3)
    faces = tile_pair(lower, upper)
    assert len(faces) == n + m
    counts = edge_counts(faces)
    # Constraint 1: every contour segment is in exactly one tile.
    for i in range(n):
        assert counts[tuple(sorted((i, (i + 1) % n)))] == 1
    for j in range(m):
        assert counts[tuple(sorted((n + j, n + (j + 1) % m)))] == 1
    # Constraint 2: every span is shared by exactly two tiles (left of one,
    # right of the next), so the band is closed round.
    spans = [e for e in counts if (e[0] < n) != (e[1] < n)]
    assert all(counts[e] == 2 for e in spans)
    assert len(spans) == n + m
    # Outward normals (away from the axis).
    v = np.vstack([lower, upper])
    normal = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    centre = v[faces].mean(axis=1)
    assert (np.einsum("ij,ij->i", normal[:, :2], centre[:, :2]) > 0).all()


def test_concentric_circles_band_area_is_frustum_area():
    r1, r2, h = 2.0, 1.2, 0.8
    for n in (200, 400):
        lower, upper = circle(r1, n, 0.0), circle(r2, int(n * 0.7), h, phase=0.01)
        area = band_area(np.vstack([lower, upper]), tile_pair(lower, upper))
        assert area == pytest.approx(frustum_area(r1, r2, h), rel=4.0 / n)


def test_tricon_frustum_from_a_volume():
    # Two slices of a cone-like field: slice z holds the disc of radius r_z.
    n, h = 161, 0.0125
    g = -1.0 + h * np.arange(n)
    y, x = np.meshgrid(g, g, indexing="ij")
    radii = (0.8, 0.5)
    data = np.stack([np.hypot(x, y) - r for r in radii])
    dz = 0.3
    mesh = tricon(data, -1e30, 0.0, spacing=(h, h, dz), origin=(-1, -1, 0))
    assert mesh.area() == pytest.approx(frustum_area(*radii, dz), rel=2e-3)
    # An open band: its boundary is exactly the two contours.
    assert mesh.boundary_edge_count() == len(mesh.vertices)
    assert len(mesh.faces) == len(mesh.vertices)


def sphere_grid(n, r=1.0):
    g = np.linspace(-1.5, 1.5, n)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    return g, x * x + y * y + z * z - r * r


def test_sphere_missing_caps_explain_the_area_deficit():
    """Fig. 6.2/6.4: the poles fall between slices; the deficit is the caps."""
    r = 1.0
    deficits, caps = [], []
    for n in range(60, 73):
        g, field = sphere_grid(n, r)
        h = g[1] - g[0]
        mesh = tricon(field, -1e30, 0.0, spacing=(h, h, h), origin=(-1.5, -1.5, -1.5))
        # Slices whose contour encloses some area: a node strictly inside.
        zs = g[(field < -1e-9).any(axis=(1, 2))]
        caps.append(2 * np.pi * r * (r - zs.max()) + 2 * np.pi * r * (r + zs.min()))
        deficits.append(4 * np.pi * r * r - mesh.area())
        assert mesh.boundary_edge_count() > 0  # open poles
    deficits, caps = np.array(deficits), np.array(caps)
    # What is left is the faceting of the slices (about 0.1% of the area).
    assert np.abs(deficits - caps).max() < 0.02
    # The deficit oscillates with grid size: up and down, not monotone.
    steps = np.sign(np.diff(deficits))
    assert (steps > 0).sum() >= 2 and (steps < 0).sum() >= 2


def test_two_objects_and_branching():
    n = 60
    y, x = np.mgrid[0:n, 0:n].astype(float)
    a = np.hypot(x - 15, y - 30) - 8
    b = np.hypot(x - 45, y - 30) - 8
    # slice 0: two discs; slice 1: the same two; slice 2: one disc over the left.
    data = np.stack([np.minimum(a, b), np.minimum(a, b), np.hypot(x - 17, y - 30) - 9])
    mesh = tricon(data, -1e30, 0.0)
    # Gap 0: two bands; gap 1: the left disc continues, the right is left open.
    zs = mesh.vertices[mesh.faces].mean(axis=1)
    lower_gap = zs[zs[:, 2] < 1]
    upper_gap = zs[zs[:, 2] > 1]
    assert (lower_gap[:, 0] < 30).any() and (lower_gap[:, 0] > 30).any()
    assert (upper_gap[:, 0] < 30).all()


def test_empty_and_npts():
    assert len(tricon(np.zeros((3, 5, 5)), 1.0, 2.0).faces) == 0
    g, field = sphere_grid(33)
    mesh = tricon(field, -1e30, 0.0, npts=12)
    slices = np.unique(mesh.vertices[:, 2])
    assert len(mesh.vertices) == 12 * len(slices)
    assert len(mesh.faces) == 2 * 12 * (len(slices) - 1)
    with pytest.raises(ParameterError, match="npts 2 is too small"):
        tricon(field, -1e30, 0.0, npts=2)


def greedy_eq_3_2(lower, upper):
    """Sec. 3.3.2 step by step: add L_i L_{i+1} U_j when
    |Phi_l + phi_i - Phi_u| < |Phi_u + phi_j - Phi_l|, else L_i U_j U_{j+1}."""
    def weights(c):
        seg = np.linalg.norm(np.roll(c, -1, axis=0) - c, axis=1)
        return seg / seg.sum()

    phi_l, phi_u = weights(lower), weights(upper)
    n, m = len(lower), len(upper)
    i = j = 0
    big_l = big_u = 0.0
    tiles = []
    while i < n or j < m:
        lower_ok = i < n and (j == m or abs(big_l + phi_l[i] - big_u) < abs(big_u + phi_u[j] - big_l))
        if lower_ok:
            tiles.append((i % n, (i + 1) % n, n + j % m))
            big_l += phi_l[i]
            i += 1
        else:
            tiles.append((i % n, n + (j + 1) % m, n + j % m))
            big_u += phi_u[j]
            j += 1
    return np.array(tiles)


@pytest.mark.parametrize("seed", range(5))
def test_merge_equals_the_step_by_step_rule(seed):
    rng = np.random.default_rng(seed)
    n, m = rng.integers(3, 60, size=2)
    # Irregular spacing so the choices are not trivial.
    t_l = np.sort(rng.random(n)) * 2 * np.pi
    t_u = np.sort(rng.random(m)) * 2 * np.pi
    lower = np.stack([np.cos(t_l), np.sin(t_l), np.zeros(n)], axis=1)
    upper = np.stack([0.8 * np.cos(t_u), 0.8 * np.sin(t_u), np.ones(m)], axis=1)
    np.testing.assert_array_equal(tile_pair(lower, upper), greedy_eq_3_2(lower, upper))
