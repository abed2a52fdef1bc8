"""rawcon: slice contours as unconnected line loops.

The prediction is independent of marching squares: on a slice padded with
outside nodes, inside regions are 4-connected and outside regions
8-connected (the saddle rule), so the slice has one contour per inside
component and one per enclosed outside component, counted here with
scipy.ndimage.label on hand-made slices.
"""

import numpy as np
import pytest
from scipy import ndimage

from rqs.algorithms import rawcon
from rqs.algorithms.contours import signed_area


def predicted(inside):
    n_in = ndimage.label(inside)[1]
    n_out = ndimage.label(np.pad(~inside, 1, constant_values=True), structure=np.ones((3, 3)))[1]
    return n_in + n_out - 1


def hand_made_volume():
    s = np.zeros((5, 12, 14), dtype=np.uint8)
    # slice 0: a 3x3 block and a single node
    s[0, 2:5, 2:5] = 200
    s[0, 8, 10] = 200
    # slice 1: a ring (block with a hole) touching the left edge
    s[1, 2:9, 0:7] = 200
    s[1, 4:7, 2:5] = 0
    # slice 2: a checkerboard patch - saddles everywhere
    s[2, 3:7, 3:9] = (np.indices((4, 6)).sum(axis=0) % 2) * 200
    # slice 3: empty; slice 4: the whole slice inside
    s[4] = 150
    return s


def test_counts_and_closure_on_hand_made_slices():
    data = hand_made_volume()
    mesh = rawcon(data, 100, 255)
    z = np.rint(mesh.vertices[:, 2]).astype(int)
    per_slice = [0] * data.shape[0]
    for loop in mesh.loops:
        zs = set(z[loop])
        assert len(zs) == 1  # a loop stays on its slice
        per_slice[zs.pop()] += 1
        assert len(loop) >= 3
    expected = [predicted((data[k] >= 100) & (data[k] <= 255)) for k in range(data.shape[0])]
    assert expected == [2, 2, 12, 0, 1]
    assert per_slice == expected
    assert len(mesh.faces) == 0 and mesh.polygon_count == sum(expected)
    # Every vertex belongs to exactly one loop.
    assert sorted(np.concatenate(mesh.loops)) == list(range(len(mesh.vertices)))


def test_ring_orientation_and_area():
    data = hand_made_volume()[1:2]
    mesh = rawcon(data, 100, 255)
    areas = sorted(signed_area(mesh.vertices[loop]) for loop in mesh.loops)
    # Half-way interpolation between 0 and 200 at 100: the block's boundary
    # lies half a cell out, the hole's half a cell in; the block reaches the
    # left edge, where its curve runs along x = 0.
    assert areas[0] == pytest.approx(-(2 * 2 + 4 * 0.5 * 0.5 * 0.5 + 4 * 2 * 0.5))  # hole
    assert areas[1] > 0


def test_npts_resamples_every_loop():
    mesh = rawcon(hand_made_volume(), 100, 255, npts=7)
    assert all(len(loop) == 7 for loop in mesh.loops)
    assert len(mesh.loops) == 17


def test_empty_volume_gives_empty_mesh():
    mesh = rawcon(np.zeros((3, 4, 4)), 10, 20)
    assert len(mesh.vertices) == 0 and mesh.loops == [] and mesh.polygon_count == 0
