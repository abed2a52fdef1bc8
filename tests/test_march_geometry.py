"""march on analytic fields: area, volume, orientation, bands, normals, slabs (Sec. 3.1)."""

import numpy as np
import pytest

from rqs.algorithms import march_array
from rqs.algorithms._mc_kernel import marching_cubes


def grid(n, half=1.5):
    g = np.linspace(-half, half, n)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    h = g[1] - g[0]
    return x, y, z, (h, h, h), (-half, -half, -half)


def sphere_surface(n, radius=1.0):
    x, y, z, spacing, origin = grid(n)
    data = x * x + y * y + z * z - radius * radius          # inside: F <= 0
    return march_array(data, spacing, origin, low=-np.inf, high=0.0)


def test_area_agrees_with_scikit_image():
    measure = pytest.importorskip("skimage.measure")
    x, y, z, spacing, origin = grid(31)
    data = (x * x + 0.7 * y * y + 1.3 * z * z + 0.3 * np.sin(3 * x) - 1.0).astype(np.float32)
    ours = march_array(data, spacing, origin, low=-np.inf, high=0.0)
    verts, faces, _, _ = measure.marching_cubes(data, 0.0, spacing=spacing)
    theirs = measure.mesh_surface_area(verts, faces)
    assert len(ours.faces) == len(faces)
    assert abs(ours.area() - theirs) <= 1e-6 * theirs


def test_area_and_volume_converge_at_second_order():
    area_errors, volume_errors = [], []
    for n in (13, 25, 49):                       # spacing 0.25, 0.125, 0.0625
        surface = sphere_surface(n)
        area_errors.append(abs(surface.area() - 4 * np.pi))
        volume_errors.append(abs(surface.enclosed_volume() - 4 / 3 * np.pi))
    for errors in (area_errors, volume_errors):
        for coarse, fine in zip(errors, errors[1:]):
            assert 3.5 < coarse / fine < 4.5
    assert area_errors[-1] < 0.003 * 4 * np.pi


def test_orientation_is_outward_from_the_band():
    """The divergence-theorem volume is positive whichever side of the values is inside."""
    x, y, z, spacing, origin = grid(21)
    r2 = x * x + y * y + z * z
    below = march_array(r2 - 1.0, spacing, origin, low=-np.inf, high=0.0)
    above = march_array(1.0 - r2, spacing, origin, low=0.0, high=np.inf)
    assert below.enclosed_volume() > 0 and above.enclosed_volume() > 0
    assert below.enclosed_volume() == pytest.approx(above.enclosed_volume(), rel=1e-12)
    assert np.all(below.vertex_band == 1) and np.all(above.vertex_band == 0)
    # Face normals agree with the outward gradient normals at their corners.
    tri = below.vertices[below.faces]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.einsum("ij,ij->i", normal, below.normals[below.faces[:, 0]]) > 0)


def test_shell_band_crosses_both_ends():
    x, y, z, spacing, origin = grid(41)
    r2 = x * x + y * y + z * z
    shell = march_array(r2, spacing, origin, low=0.25, high=1.0)   # 0.5 <= r <= 1
    radius = np.linalg.norm(shell.vertices, axis=1)
    outer = shell.vertex_band == 1
    assert outer.any() and (~outer).any()
    assert np.allclose(radius[outer], 1.0, atol=0.01)
    assert np.allclose(radius[~outer], 0.5, atol=0.01)
    assert shell.boundary_edge_count() == 0
    assert shell.enclosed_volume() == pytest.approx(4 / 3 * np.pi * (1 - 0.125), rel=0.01)
    # Normals point out of the shell: away from the centre outside, towards it inside.
    radial = np.einsum("ij,ij->i", shell.normals, shell.vertices) / radius
    assert np.all(radial[outer] > 0.99) and np.all(radial[~outer] < -0.99)
    # Each vertex lies where the field equals its band end (Eq. 3.1 on a linear edge).
    end = np.where(outer, 1.0, 0.25)
    assert np.allclose(radius ** 2, end, atol=0.01)


def test_each_crossed_edge_gives_one_shared_vertex():
    rng = np.random.default_rng(3)
    data = rng.random((12, 13, 14))
    data[[0, -1]] = data[:, [0, -1]] = data[:, :, [0, -1]] = 2.0   # outside at the border
    surface = march_array(data, low=0.3, high=0.6)
    inside = (data >= 0.3) & (data <= 0.6)
    crossed = sum(int((np.diff(inside, axis=a) != 0).sum()) for a in range(3))
    assert len(surface.vertices) == crossed
    assert len(np.unique(surface.faces)) == crossed      # every vertex used
    assert surface.boundary_edge_count() == 0            # shared, so closed


def test_interpolation_is_eq_3_1_toward_the_crossed_end():
    data = np.zeros((2, 2, 2))
    data[:, :, 1] = [[10.0, 10.0], [10.0, 10.0]]
    data[:, :, 0] = [[4.0, 4.0], [4.0, 4.0]]
    # Band 3 <= v <= 6: the x = 0 nodes (4) are inside, x = 1 (10) above the band.
    surface = march_array(data, spacing=(2.0, 1.0, 1.0), low=3.0, high=6.0)
    t = (6.0 - 4.0) / (10.0 - 4.0)
    assert np.allclose(surface.vertices[:, 0], 2.0 * t)
    assert np.all(surface.vertex_band == 1)
    assert np.allclose(surface.normals, [1.0, 0.0, 0.0])


def test_normals_are_interpolated_central_difference_gradients():
    rng = np.random.default_rng(2)
    data = rng.random((10, 9, 12)).astype(np.float32)
    spacing = np.array([0.5, 1.0, 2.0])
    origin = np.array([1.0, 2.0, 3.0])
    surface = march_array(data, spacing, origin, low=0.3, high=0.6)
    gz, gy, gx = np.gradient(data.astype(np.float64), *spacing[::-1])
    grad = np.stack([gx, gy, gz], axis=-1)
    # Recover each vertex's edge: the grid coordinate with a fractional part.
    g = (surface.vertices - origin) / spacing
    base = np.floor(g + 1e-9).astype(int)
    frac = g - base
    axis = np.argmax(frac, axis=1)
    t = frac[np.arange(len(g)), axis]
    other = base.copy()
    other[np.arange(len(g)), axis] += 1
    on_edge = t > 1e-6                        # skip vertices that sit on a node
    ga = grad[base[:, 2], base[:, 1], base[:, 0]]
    gb = grad[other[:, 2], other[:, 1], other[:, 0]]
    expect = ga + t[:, None] * (gb - ga)
    expect /= np.linalg.norm(expect, axis=1)[:, None]
    expect *= np.where(surface.vertex_band == 1, 1.0, -1.0)[:, None]
    # float32 data: the kernel takes the differences in float32.
    assert np.allclose(surface.normals[on_edge], expect[on_edge], atol=1e-6)
    float64 = march_array(data.astype(np.float64), spacing, origin, low=0.3, high=0.6)
    assert np.allclose(float64.normals[on_edge], expect[on_edge], atol=1e-12)


def canonical(mesh):
    """A mesh up to vertex numbering: sorted vertex rows and the set of oriented triangles."""
    vertices, faces, normals, band = mesh
    order = np.lexsort(vertices.T[::-1])
    rank = np.empty(len(order), dtype=np.int64)
    rank[order] = np.arange(len(order))
    # Rotate each triangle so its smallest index leads (keeps the orientation).
    lead = np.argmin(rank[faces], axis=1)
    rotated = np.stack([rank[faces][np.arange(len(faces)), (lead + k) % 3] for k in range(3)], 1)
    return (vertices[order], normals[order], band[order],
            {tuple(t) for t in rotated}, len(faces))


def test_slabs_do_not_change_the_mesh():
    rng = np.random.default_rng(4)
    data = rng.random((11, 7, 70)).astype(np.float32)
    whole = canonical(marching_cubes(data, 0.2, 0.7, slab_cells=1 << 30))
    for slab_cells in (1, 490, 1000, 4000):
        parts = canonical(marching_cubes(data, 0.2, 0.7, slab_cells=slab_cells))
        for a, b in zip(whole[:3], parts[:3]):
            assert np.array_equal(a, b)
        assert parts[3] == whole[3] and parts[4] == whole[4] == len(whole[3])


def test_empty_and_full_bands_give_empty_surfaces():
    data = np.arange(27, dtype=np.uint8).reshape(3, 3, 3)
    for low, high in ((100, 200), (0, 255), (5, 4), (-10, -1)):
        surface = march_array(data, low=low, high=high)
        assert surface.polygon_count == 0 and len(surface.vertices) == 0
        assert (surface.low, surface.high) == (low, high)


def test_nan_nodes_are_outside():
    data = np.ones((5, 5, 5))
    data[2, 2, 2] = np.nan
    surface = march_array(data, low=0.0, high=2.0)
    # The NaN node is a hole: a closed surface round it, facing the hole.
    assert len(surface.faces) > 0 and surface.boundary_edge_count() == 0
    assert np.allclose(np.abs(surface.vertices - 2.0).max(axis=1), 0.5)
    assert surface.enclosed_volume() < 0


def test_byte_thresholds_are_levels_and_exact():
    data = np.array([[[10, 40], [40, 40]], [[40, 40], [40, 40]]], dtype=np.uint8)
    # 37.5 and 38 select the same nodes; 10 is inside only once low <= 10.
    assert len(march_array(data, low=37.5, high=255).faces) == 1
    assert len(march_array(data, low=38, high=255).faces) == 1
    assert len(march_array(data, low=10, high=255).faces) == 0
    assert len(march_array(data, low=0, high=39.9).faces) == 1


def test_float32_thresholds_compare_exactly():
    v = np.float32(0.1)                     # 0.100000001490116...
    data = np.zeros((2, 2, 2), dtype=np.float32)
    data[0, 0, 0] = v
    assert len(march_array(data, low=0.1, high=1.0).faces) == 1        # v >= 0.1
    assert len(march_array(data, low=0.05, high=0.1).faces) == 0       # v > 0.1: outside
    assert len(march_array(data, low=0.05, high=float(v)).faces) == 1  # v <= v
