"""track finds the surface a user means (issue 12, Sec. 3.2, Sec. 6.2.4).

- By default the largest connected piece (by area; ties go to the piece
  whose first boundary face comes first in scan order, x fastest), `-seed`
  the piece holding that voxel, `-all` every piece.
- A volume reference accepts its own track surface: track's voxel faces reach
  half a voxel past the outermost nodes, and a point within half a voxel of
  the reference's world box is measured at the nearest point of the box.

Independent truth: scipy.ndimage labels the band's voxels (6-connected, as
face-connected voxels share a tracked surface) and counts their boundary
faces with the grid's inside; the faces of a piece are its voxels' faces to
0-voxels inside the grid (no wall faces by default, design note 15).
"""

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.shell import make_interp

ndimage = pytest.importorskip("scipy.ndimage")


def interior_faces(mask):
    """Faces between a voxel of mask and a 0-voxel, both inside the grid."""
    m = mask.astype(np.int8)
    return sum(int(np.abs(np.diff(m, axis=a)).sum()) for a in range(3))


@pytest.fixture
def blobs(tmp_path):
    """A float volume: a small ball first in scan order, a big ball, a middle one."""
    n = 32
    x = np.arange(n, dtype=np.float32)
    z, y, xx = np.meshgrid(x, x, x, indexing="ij")
    balls = [((4, 4, 4), 2.5), ((18, 18, 18), 8.0), ((24, 6, 26), 4.0)]
    data = np.full((n, n, n), 100.0, dtype=np.float32)
    for (cx, cy, cz), r in balls:
        data = np.minimum(data, np.sqrt((xx - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) - r)
    (tmp_path / "blobs.raw").write_bytes(data.astype("<f4").tobytes())
    interp = make_interp("rqs", [])
    interp.eval("load_module track")
    interp.eval(f"volume float {n} {n} {n} -raw {tmp_path / 'blobs.raw'}")
    labels, count = ndimage.label(data <= 0)
    assert count == 3
    return interp, data, labels


def surface(interp, command):
    return registry(interp).get(interp.eval(command))


def test_default_is_the_largest_piece(blobs):
    interp, _, labels = blobs
    big = labels == labels[18, 18, 18]
    tracked = surface(interp, "track vol0 -low -100 -high 0")
    assert tracked.polygon_count == interior_faces(big)
    # Its vertices are all around the big ball.
    assert np.all(np.abs(tracked.vertices - 18) <= 9.5)


def test_seed_picks_a_piece_and_all_keeps_every_piece(blobs):
    interp, data, labels = blobs
    small = labels == labels[4, 4, 4]
    assert surface(interp, "track vol0 -low -100 -high 0 -seed {4 4 4}").polygon_count == interior_faces(small)
    everything = surface(interp, "track vol0 -low -100 -high 0 -all")
    assert everything.polygon_count == interior_faces(data <= 0)
    # Every piece of -all is closed here (no ball touches the box).
    assert everything.boundary_edge_count() == 0


def test_two_sheet_hyperboloid_gives_one_sheet_deterministically():
    """Sec. 6.2.4 (Fig. 6.14): the sheets are mirror images; the one at z < 0 comes first."""
    interp = make_interp("rqs", [])
    interp.eval("load_module track")
    interp.eval("hyperboloid -radius 1.0 -height 1.0 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}")
    interp.eval("volume float 33 33 33 -function hyp0")
    first = surface(interp, "track vol0 -low -100 -high -0.5")
    again = surface(interp, "track vol0 -low -100 -high -0.5")
    assert np.array_equal(first.vertices, again.vertices)
    assert first.vertices[:, 2].max() < 0
    both = surface(interp, "track vol0 -low -100 -high -0.5 -all")
    assert both.polygon_count == 2 * first.polygon_count
    assert both.vertices[:, 2].min() < 0 < both.vertices[:, 2].max()
    data = registry(interp).get("vol0").data
    assert both.polygon_count == interior_faces((data >= -100) & (data <= -0.5))


def test_a_volume_reference_accepts_its_own_track_surface():
    interp = make_interp("rqs", [])
    for module in ("track", "gsap", "pdp", "ivp"):
        interp.eval(f"load_module {module}")
    interp.eval("fsphere -radius 1.2 -world {-1 -1 -1} {1 1 1}")
    interp.eval("volume float 21 21 21 -function sph0")
    interp.eval("track vol0 -low -10 -high 0")
    h = 0.1
    lo, hi = registry(interp).get("surf0").bounds()
    # The faces reach half a voxel past the box, which the sphere leaves.
    assert lo.min() == pytest.approx(-1 - h / 2) and hi.max() == pytest.approx(1 + h / 2)
    value = float(interp.eval("lindex [lindex [pdp vol0 surf0 -seed 1 -nsamples 2000] 2] 0"))
    # Distances to the volume's own marching-cubes surface: at most a voxel diagonal's half.
    assert 0 < value < np.sqrt(3) * h / 2
    interp.eval("gsap vol0 surf0")
    interp.eval("ivp vol0 surf0 -seed 1 -nsamples 2000")


def test_further_than_half_a_voxel_is_still_an_error():
    interp = make_interp("rqs", [])
    for module in ("track", "gsap"):
        interp.eval(f"load_module {module}")
    interp.eval("fsphere -radius 1.2 -world {-1 -1 -1} {1 1 1}")
    interp.eval("volume float 21 21 21 -function sph0")
    # A reference whose world is a voxel smaller than the surface's volume.
    interp.eval("volume float 19 19 19 -function sph0 -world {-0.9 -0.9 -0.9} {0.9 0.9 0.9}")
    interp.eval("track vol0 -low -10 -high 0")
    with pytest.raises(Exception, match='reference "vol1" does not cover surface "surf0"'):
        interp.eval("gsap vol1 surf0")
