"""Checks shared by the format tests: a VolumeData against its file's own affine."""

import numpy as np


def assert_same_world(volume, data_ijk, affine):
    """Every voxel (i, j, k) of the file lies, with its value, at the world point the
    file's affine gives it, in the VolumeData's [z][y][x] grid."""
    data_ijk = np.asarray(data_ijk)
    ijk = np.indices(data_ijk.shape).reshape(3, -1)
    world = (np.asarray(affine, float) @ np.vstack([ijk, np.ones(ijk.shape[1])]))[:3]
    origin_xyz = np.array(volume.origin[::-1])
    spacing_xyz = np.array(volume.spacing[::-1])
    index = (world - origin_xyz[:, None]) / spacing_xyz[:, None]
    rounded = np.rint(index).astype(int)
    np.testing.assert_allclose(index, rounded, atol=1e-6)
    x, y, z = rounded
    np.testing.assert_array_equal(volume.data[z, y, x], data_ijk[tuple(ijk)])
