"""The result of every volume reader: the samples and the world box they cover.

Conventions (those of the rest of rqs):
  data     a 3-D ndarray indexed [z][y][x], so x varies fastest (C order), in the
           file's own dtype (integers stay integers; a raw file too large for
           memory is an np.memmap);
  spacing  the distance between neighbouring samples along each ARRAY axis, so
           (dz, dy, dx) — scikit-image's convention, in array-axis order; all > 0;
  origin   the world position of sample [0][0][0], again as (z0, y0, x0);
  units    the length unit of spacing and origin ('mm' for medical images, '' when
           the file does not say);
  space    the world frame the coordinates are in: 'RAS' (NIfTI), 'LPS' (DICOM,
           most NRRD), or '' when the file names none;
  path     the file (or DICOM directory) read;
  meta     a dict of what else the header said (datatype, scaling, the original
           affine, frame, resampled, ...), plain values only so it pickles.

Samples are node-centred (design note 5): the world box runs from the first
sample to the last, so `world` is origin .. origin + spacing * (n - 1), given as
rqs's `-world` pair of (x, y, z) points.
"""

from typing import NamedTuple


class VolumeData(NamedTuple):
    data: object
    spacing: tuple
    origin: tuple
    units: str
    space: str
    path: str
    meta: dict

    @property
    def world(self):
        """((xmin, ymin, zmin), (xmax, ymax, zmax)), as the volume command's -world."""
        lo = tuple(float(o) for o in self.origin)
        hi = tuple(float(o + s * (n - 1))
                   for o, s, n in zip(self.origin, self.spacing, self.data.shape))
        return lo[::-1], hi[::-1]
