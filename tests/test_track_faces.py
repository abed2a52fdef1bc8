"""track (Sec. 3.2): boundary faces of node-centred voxels, connected through shared edges.

Independent checks: face counts from neighbour differences, and the digital
topology fact that with 1-voxels joined through faces (6-connected) and
0-voxels through faces and edges (18-connected) the faces between one
1-component and one 0-component form one connected surface — so the tracked
surface is exactly the faces between the seed's two components, which
scipy.ndimage.label finds on its own.
"""

import numpy as np
import pytest
from scipy import ndimage

from rqs.algorithms import track_array
from rqs.errors import InputError

SIX = ndimage.generate_binary_structure(3, 1)
EIGHTEEN = ndimage.generate_binary_structure(3, 2)


def boundary_face_count(inside):
    """Faces between a 1-voxel and a 0-voxel or the outside, by neighbour differences."""
    padded = np.pad(inside, 1).astype(np.int8)
    return sum(int(np.abs(np.diff(padded, axis=a)).sum()) for a in range(3))


def faces_between(inside, one_label, zero_label):
    """Faces between 1-component one_label and 0-component zero_label (outside included)."""
    padded = np.pad(inside, 1)
    ones, _ = ndimage.label(padded, SIX)
    zeros, _ = ndimage.label(~padded, EIGHTEEN)
    count = 0
    for a in range(3):
        lo = [slice(None)] * 3
        hi = [slice(None)] * 3
        lo[a], hi[a] = slice(0, -1), slice(1, None)
        lo, hi = tuple(lo), tuple(hi)
        count += int(((ones[lo] == one_label) & (zeros[hi] == zero_label)).sum())
        count += int(((ones[hi] == one_label) & (zeros[lo] == zero_label)).sum())
    return count


def check_closed_and_oriented(surface, ninside, voxel=1.0):
    assert surface.faces.shape[1] == 4
    assert surface.boundary_edge_count() == 0
    # Counter-clockwise quads seen from outside: the divergence theorem gives the voxel volume.
    assert surface.enclosed_volume() == pytest.approx(ninside * voxel, rel=1e-12)


def test_single_voxel():
    data = np.zeros((3, 4, 5))
    data[1, 2, 3] = 1.0
    surface = track_array(data, spacing=(0.5, 1.0, 2.0), origin=(1.0, 1.0, 1.0), low=0.5, high=1.5)
    assert surface.polygon_count == 6 and len(surface.vertices) == 8
    check_closed_and_oriented(surface, 1, voxel=1.0)
    # The voxel is the box of one spacing around node (3, 2, 1).
    centre = np.array([1.0 + 3 * 0.5, 1.0 + 2 * 1.0, 1.0 + 1 * 2.0])
    assert np.allclose(np.abs(surface.vertices - centre), [0.25, 0.5, 1.0])
    assert surface.area() == pytest.approx(2 * (0.5 * 1 + 0.5 * 2 + 1 * 2))


def test_two_by_two_by_two_block():
    data = np.zeros((4, 4, 4))
    data[1:3, 1:3, 1:3] = 1.0
    surface = track_array(data, low=0.5, high=1.5)
    assert surface.polygon_count == 24 == boundary_face_count(data > 0.5)
    assert len(surface.vertices) == 26          # 3x3x3 lattice corners less the centre
    check_closed_and_oriented(surface, 8)


def test_sphere_face_count():
    g = np.linspace(-1.2, 1.2, 33)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    data = x * x + y * y + z * z
    inside = data <= 1.0
    surface = track_array(data, low=-1.0, high=1.0)
    assert surface.polygon_count == boundary_face_count(inside)
    check_closed_and_oriented(surface, int(inside.sum()))
    # Per direction, the faces equal the projected area: the same count each way.
    corner = surface.vertices[surface.faces]
    normals = np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])
    for axis in range(3):
        assert (normals[:, axis] > 0).sum() == (normals[:, axis] < 0).sum()


def test_block_touching_the_grid_edge_is_closed_by_the_edge():
    data = np.ones((3, 4, 5))
    # Every face lies on the box: none by default, all with close (design note 15).
    assert track_array(data, low=0.0, high=255.0).polygon_count == 0
    surface = track_array(data, low=0.0, high=255.0, close=True)
    assert surface.polygon_count == 2 * (3 * 4 + 4 * 5 + 3 * 5)
    check_closed_and_oriented(surface, 60)


def test_two_sheet_hyperboloid_gives_one_sheet():
    g = np.linspace(-2.0, 2.0, 29)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    # Design note 9: F = x² + y² − (r z / h)²; F <= −0.5 is the inside of both sheets.
    data = x * x + y * y - (1.0 * z / 1.0) ** 2
    inside = data <= -0.5
    ones, n = ndimage.label(inside, SIX)
    assert n == 2
    h = g[1] - g[0]
    # The sheets are the same size: the first in scan order; close keeps its box faces.
    surface = track_array(data, spacing=(h, h, h), origin=(-2.0, -2.0, -2.0),
                          low=-100.0, high=-0.5, close=True)
    total = boundary_face_count(inside)
    lower = boundary_face_count(ones == ones[0, 14, 14])
    assert surface.polygon_count == lower == total // 2
    assert surface.vertices[:, 2].max() < 0             # only the z < 0 sheet
    check_closed_and_oriented(surface, int((ones == ones[0, 14, 14]).sum()), voxel=h ** 3)


def test_hollow_sphere_gives_the_seed_sheet():
    g = np.linspace(-1.2, 1.2, 31)
    h = g[1] - g[0]
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    r = np.sqrt(x * x + y * y + z * z)
    shell = (r >= 0.5) & (r <= 1.0)
    cavity = r < 0.5
    # Default seed: the first 1-voxel in scan order lies on the outer sheet.
    outer = track_array(r, spacing=(h, h, h), low=0.5, high=1.0)
    outside_count = faces_between(shell, 1, 1)        # label 1: the component holding voxel 0
    assert outer.polygon_count == outside_count
    check_closed_and_oriented(outer, int(shell.sum() + cavity.sum()), voxel=h ** 3)
    # A seed voxel just above the cavity starts on its Z̄ face, on the inner sheet.
    k = int(np.flatnonzero(shell[:, 15, 15] & (np.arange(31) > 15))[0])
    inner = track_array(r, spacing=(h, h, h), low=0.5, high=1.0, seed=(15, 15, k))
    assert inner.polygon_count == boundary_face_count(cavity)
    assert outer.polygon_count + inner.polygon_count == boundary_face_count(shell)
    # Band ends: r above 1 outside the outer sheet, below 0.5 in the cavity.
    assert np.all(outer.vertex_band == 1) and np.all(inner.vertex_band == 0)
    # Its faces point into the cavity, away from the shell.
    assert inner.enclosed_volume() == pytest.approx(-cavity.sum() * h ** 3, rel=1e-12)


def test_tracked_surface_is_the_boundary_between_the_seed_components():
    rng = np.random.default_rng(7)
    data = ndimage.gaussian_filter(rng.random((18, 19, 20)), 1.2)
    inside = data > np.median(data)
    # Seeded at the first 1-voxel in scan order, whose −z face is a boundary face
    # (below it is the outside or a 0-voxel); closed by the box's faces.
    first = np.unravel_index(np.flatnonzero(inside)[0], inside.shape)
    surface = track_array(data, low=float(np.median(data)) + 1e-12, high=np.inf,
                          seed=first[::-1], close=True)
    padded = np.pad(inside, 1)
    ones, _ = ndimage.label(padded, SIX)
    zeros, _ = ndimage.label(~padded, EIGHTEEN)
    p = tuple(c + 1 for c in first)
    below = (p[0] - 1, p[1], p[2])
    assert surface.polygon_count == faces_between(inside, ones[p], zeros[below])
    assert surface.boundary_edge_count() == 0


def test_seed_follows_an_interior_voxel_down():
    data = np.zeros((6, 5, 5))
    data[1:5, 1:4, 1:4] = 1.0
    data[0:2, 0, 0] = 1.0                          # a second, separate piece
    # By default the largest piece, the block; the small one through its seed.
    assert track_array(data, low=0.5, high=2).polygon_count == 66
    assert track_array(data, low=0.5, high=2, seed=(0, 0, 1), close=True).polygon_count == 10
    block = track_array(data, low=0.5, high=2, seed=(2, 2, 3))    # interior voxel
    assert block.polygon_count == boundary_face_count(data[1:5, 1:4, 1:4] > 0)
    with pytest.raises(InputError, match="not inside the band"):
        track_array(data, low=0.5, high=2, seed=(4, 4, 4))
    with pytest.raises(InputError, match="outside the grid"):
        track_array(data, low=0.5, high=2, seed=(5, 0, 0))


def test_empty_band_and_nan():
    data = np.zeros((5, 5, 5))
    assert track_array(data, low=1.0, high=2.0).polygon_count == 0
    data[2, 2, 2] = np.nan
    # NaN is a 0-voxel: a cavity, the only surface off the box's faces.
    assert track_array(data, low=-1.0, high=1.0).polygon_count == 6
    surface = track_array(data, low=-1.0, high=1.0, close=True)
    assert surface.polygon_count == 6 * 25
    inner = track_array(data, low=-1.0, high=1.0, seed=(2, 2, 3))
    assert inner.polygon_count == 6 and inner.enclosed_volume() == pytest.approx(-1.0)


def test_normals_from_grey_levels_point_outward():
    g = np.linspace(-1.2, 1.2, 25)
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    data = x * x + y * y + z * z
    h = g[1] - g[0]
    surface = track_array(data, spacing=(h, h, h), origin=(-1.2, -1.2, -1.2),
                          low=0.0, high=0.8)
    assert np.allclose(np.linalg.norm(surface.normals, axis=1), 1.0)
    radial = np.einsum("ij,ij->i", surface.normals, surface.vertices)
    radial /= np.linalg.norm(surface.vertices, axis=1)
    assert radial.min() > 0.9
    # Outside above the band: the band end is high for every vertex.
    assert np.all(surface.vertex_band == 1)


@pytest.mark.parametrize("shape", [(3, 4, 62), (3, 4, 63), (2, 3, 64), (2, 66, 3), (2, 2, 130)])
def test_boundary_faces_across_word_boundaries(shape):
    """Voxel rows are compared 64 to a word: all faces are found whatever the width."""
    from rqs.algorithms._track_kernel import boundary_faces, inside_padded

    data = np.random.default_rng(sum(shape)).random(shape)
    keys = boundary_faces(inside_padded(data, 0.5, 1.0))
    assert len(keys) == len(np.unique(keys)) == boundary_face_count(data >= 0.5)
