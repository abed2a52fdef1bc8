"""Contour correspondence between slices (rqs/modules/contour_match.py).

Truth: regions built by hand (discs, rings, islands) whose overlaps are
known from their geometry.
"""

import numpy as np

from rqs.algorithms.contour_match import (
    chains,
    enclosed_nodes,
    match_slices,
    match_volume,
)
from rqs.algorithms.contours import signed_area, slice_contours_index

N = 80
Y, X = np.mgrid[0:N, 0:N].astype(float)


def disc(cx, cy, r):
    return np.hypot(X - cx, Y - cy) <= r


def contours_of(mask):
    return slice_contours_index(mask.astype(float), 0.5, 1.5)


def test_enclosed_nodes_of_a_disc_are_the_disc():
    mask = disc(40.3, 39.6, 21.0)
    (curve,) = contours_of(mask)
    nodes = enclosed_nodes(curve, (N, N))
    np.testing.assert_array_equal(nodes, np.flatnonzero(mask))


def test_nested_regions_pair_by_orientation():
    # A disc with a hole holding an island, the next slice slightly shifted.
    def nested(dx):
        return disc(40 + dx, 40, 30) & ~disc(40 + dx, 40, 18) | disc(40 + dx, 40, 8)

    lower, upper = contours_of(nested(0)), contours_of(nested(2))
    assert len(lower) == len(upper) == 3
    pairs = match_slices(lower, upper, (N, N))
    assert len(pairs) == 3
    for a, b in pairs:
        assert (signed_area(lower[a]) > 0) == (signed_area(upper[b]) > 0)
        # Paired curves have about the same size.
        assert abs(abs(signed_area(lower[a])) - abs(signed_area(upper[b]))) < 0.05 * abs(signed_area(lower[a]))


def test_branching_keeps_the_larger_overlap():
    below = contours_of(disc(25, 40, 10) | disc(55, 40, 10))
    above = contours_of(disc(30, 40, 12))  # overlaps the left disc only
    pairs = match_slices(below, above, (N, N))
    assert len(pairs) == 1
    (a, b), = pairs
    assert below[a][:, 0].mean() < 40
    # Disjoint regions never pair.
    assert match_slices(contours_of(disc(15, 15, 5)), contours_of(disc(60, 60, 5)), (N, N)) == []


def test_chains_follow_matches():
    slices = [contours_of(disc(20, 40, 8) | disc(60, 40, 8)),
              contours_of(disc(21, 40, 8) | disc(60, 41, 8)),
              contours_of(disc(22, 40, 8)),
              [],
              contours_of(disc(22, 40, 8))]
    runs = chains(slices, match_volume(slices, (N, N)))
    lengths = sorted(len(r) for r in runs)
    assert lengths == [1, 2, 3]
    for run in runs:
        assert [z for z, _ in run] == list(range(run[0][0], run[0][0] + len(run)))


def test_overlaps_count_the_common_nodes_of_nested_regions():
    """overlaps against counting each pair's common nodes directly (np.intersect1d)."""
    from rqs.algorithms.contour_match import overlaps, slice_regions

    def nested(dx):
        return disc(40 + dx, 40, 30) & ~disc(40 + dx, 40, 18) | disc(40 + dx, 40, 8) \
            | disc(8 + dx, 8, 5)
    lower, upper = contours_of(nested(0)), contours_of(nested(3))
    (reg_l, _), (reg_u, _) = slice_regions(lower, (N, N)), slice_regions(upper, (N, N))
    rows, cols, counts = overlaps(reg_l, reg_u)
    want = [(a, b, len(np.intersect1d(enclosed_nodes(ca, (N, N)), enclosed_nodes(cb, (N, N)))))
            for a, ca in enumerate(lower) for b, cb in enumerate(upper)]
    want = [w for w in want if w[2] > 0]
    assert list(zip(rows.tolist(), cols.tolist(), counts.tolist())) == want
    assert len(want) >= 6        # nesting: the island lies in the outer disc's region too
    assert all(len(r) == 0 for r in overlaps(reg_l, slice_regions([], (N, N))[0]))
