"""contour_match.enclosed_nodes drops repeated nodes in one linear pass (issue 15).

It used np.unique; the spans it fills are generated row by row, left to right, so the
node list is already non-decreasing and the pass gives np.unique's sorted set exactly
when the result comes out strictly increasing -- on real slice contours and on random
self-intersecting polygons with corners on grid nodes (where two spans share a node).
"""

import numpy as np

import rqs
from rqs.algorithms.contour_match import enclosed_nodes
from rqs.algorithms.contours import volume_contours_index


def strictly_increasing(nodes):
    return bool(np.all(nodes[1:] > nodes[:-1]))


def test_slice_contours_give_a_sorted_set():
    field = rqs.marschner_lobb()
    data = rqs.Volume.from_function(field, (40, 40, 40), "float").data
    count = 0
    for curves in volume_contours_index(data, 0.3, 0.6, None):
        for curve in curves:
            nodes = enclosed_nodes(curve, data.shape[1:])
            assert strictly_increasing(nodes)
            count += 1
    assert count > 100


def test_random_polygons_with_corners_on_nodes_give_a_sorted_set():
    rng = np.random.default_rng(3)
    for _ in range(1000):
        curve = rng.random((int(rng.integers(3, 12)), 2)) * 20.0
        curve[::2] = np.round(curve[::2])  # crossings exactly at nodes
        nodes = enclosed_nodes(curve, (20, 20))
        assert strictly_increasing(nodes)
        assert nodes.min() >= 0 and nodes.max() < 400
