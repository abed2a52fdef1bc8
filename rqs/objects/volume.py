"""Volume objects (Appendix C.2.2, Sec. 2.2, design notes 5 and 6).

A volume is a node-centred rectilinear grid of width × height × depth samples
(Sec. 2.2.1).  Node (i, j, k) lies at

    world_min + (i·dx, j·dy, k·dz),   dx = (xmax − xmin)/(width − 1), ...

(App. C.2.2's voxelWidth; an axis with one node has spacing 0 and that node
at world_min).  `data` is indexed [z, y, x] so x varies fastest, as in VDF;
it is uint8 for "byte" volumes and float32 for "float" volumes.

Byte volumes sampled from a function are quantized as RQS did (design note
6, which reproduces Sec. 5.2.3's printed `gsap 1.591412e-01`):
v' = 255 − floor((v − min)/(max − min) · 255), clamped to 0..255, with min and
max the function object's own (over its world), so the byte scale runs
downward.  quantize="up" is Sec. 2.2's formula as printed,
v' = floor((v − min)/(max − min) · 255) with the sampled extremes; other data
(a float volume resampled into bytes) quantize upward from their own range.
The volume keeps `scale = (v0, v255)`, the function values of byte levels 0
and 255, so a byte level L is the value v0 + L/255 · (v255 − v0).
"""

import math
import os

import numpy as np

from rqs.errors import FileFormatError, InputError, ParameterError
from rqs.objects.arguments import triple
from rqs.objects.base import RQSObject, number_text, points_text
from rqs.objects.functions import as_points
from rqs.objects.memory import available_memory  # noqa: F401  (also imported from here)
from rqs.progress import report

DTYPES = {"byte": np.uint8, "float": np.float32}
LEVELS = 255  # N of Sec. 2.2: byte values 0..255

# Points per block when sampling a function or resampling a volume, so the
# (N, 3) float64 coordinate arrays stay around 50 MB whatever the grid size.
BLOCK_POINTS = 1 << 21


def check_dimensions(dtype, width, height, depth, extra_bytes_per_voxel=0):
    """Refuse non-positive dimensions or a size that would exhaust memory, before allocating."""
    if dtype not in DTYPES:
        raise InputError(f'bad volume type "{dtype}": must be byte or float')
    for label, n in (("width", width), ("height", height), ("depth", depth)):
        if n <= 0:
            raise InputError(f"volume {label} must be a positive integer, not {n}")
    voxels = width * height * depth
    need = voxels * (np.dtype(DTYPES[dtype]).itemsize + extra_bytes_per_voxel)
    avail = available_memory()
    if avail is not None and need > 0.8 * avail:
        raise InputError(f"a {dtype} volume of {width}x{height}x{depth} needs about "
                       f"{_human(need)} but only {_human(avail)} of memory is available")
    return voxels


def _human(n):
    for unit in ("bytes", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if n < 1024 or unit == "PiB":
            return f"{n:.0f} {unit}" if unit == "bytes" else f"{n:.1f} {unit}"
        n /= 1024.0


def quantize(values, vmin=None, vmax=None, downward=False):
    """floor((v − min)/(max − min)·255) (Sec. 2.2), or 255 minus it when downward (note 6).

    Clamped to 0..255, as uint8; min and max default to those of `values`; a
    constant field maps to 0 (255 downward).  Returns (bytes, scale), scale
    the values of bytes 0 and 255: (min, max), or (max, min) downward.
    A byte has no NaN or infinity: such values are an InputError (they made
    min and max NaN, and every byte 0).
    """
    values = np.asarray(values, dtype=np.float64)
    bad = non_finite(values)
    if bad:
        raise InputError(f"{bad} of {values.size} values are NaN or infinite: a byte volume "
                         f"cannot hold them (make a float volume, which keeps NaN as outside)")
    if vmin is None:
        vmin = float(values.min()) if values.size else 0.0
    if vmax is None:
        vmax = float(values.max()) if values.size else 0.0
    span = vmax - vmin
    if span > 0:
        q = values - vmin          # one temporary, then in place, in the formula's order
        q /= span
        q *= LEVELS
        np.floor(q, out=q)
    else:
        q = np.zeros_like(values)
    if downward:
        np.subtract(LEVELS, q, out=q)
    np.clip(q, 0, LEVELS, out=q)
    scale = (float(vmax), float(vmin)) if downward else (float(vmin), float(vmax))
    return q.astype(np.uint8), scale


def non_finite(values):
    """How many of `values` are NaN or infinite (0 for integers, without a pass)."""
    values = np.asarray(values)
    return 0 if values.dtype.kind in "biu" else int(values.size - np.count_nonzero(np.isfinite(values)))


QUANTIZE = ("down", "up")  # design note 6's default, and Sec. 2.2 as printed


class Volume(RQSObject):
    """A byte or float volume: data[z, y, x], world (2, 3), bad value, optional byte scale."""

    kind = "volume"
    name = "volume"
    units = ""   # the world box's length unit and frame ("mm", "RAS"), as a file's header said
    space = ""

    def __init__(self, dtype, width, height, depth, world=None, bad=0.0, data=None):
        check_dimensions(dtype, width, height, depth)
        self.dtype = dtype
        self.bad = float(bad)
        self.scale = None
        if data is None:
            data = np.zeros((depth, height, width), dtype=DTYPES[dtype])
        self.data = np.ascontiguousarray(data, dtype=DTYPES[dtype]).reshape(depth, height, width)
        self._dims = (width, height, depth)
        self.world_is_default = world is None
        self.world = self.default_world() if world is None else np.array(world, dtype=np.float64)

    # -- construction

    @classmethod
    def from_array(cls, data, spacing=None, origin=None, *, world=None, dtype=None,
                   axes="zyx", bad=0.0, scale=None):
        """A volume holding a 3-D array.

        Parameters
        ----------
        data : ndarray, 3-D
            The samples, indexed ``[z, y, x]`` (x fastest, as VDF and
            scikit-image), or ``[x, y, z]`` with ``axes="xyz"`` (as nibabel
            returns NIfTI data); uint8 makes a byte volume, a real float or
            integer array a float volume (stored as float32).
        spacing : 3 floats, optional
            Node spacing in array-axis order: ``(dz, dy, dx)`` for
            ``axes="zyx"``, as scikit-image's ``spacing``; default 1.
        origin : 3 floats, optional
            World position of node ``[0, 0, 0]``, in the same axis order;
            default 0.  With neither (and no world) the world is design
            note 5's ``{0 0 0}..{w-1 h-1 d-1}``.
        world : (2, 3) array, optional
            Instead of spacing and origin: the box ``((xmin, ymin, zmin),
            (xmax, ymax, zmax))`` the nodes span, in x, y, z order as the shell.
        dtype : "byte" or "float", optional
            Checked against the array: a byte volume needs uint8 data.
        bad : float
            The value outside the grid.
        scale : (v0, v255), optional
            The function values of byte levels 0 and 255 (design note 6).

        Raises
        ------
        InputError
            For a dtype, dimension or axis order that does not fit: never a
            silent reinterpretation.
        """
        data = np.asarray(data)
        if data.ndim != 3:
            raise InputError(f"volume data must be a 3-D array [z, y, x], not {data.ndim}-D "
                             f"(shape {data.shape}); give a single slice an axis, "
                             f"e.g. a[np.newaxis]")
        if axes not in ("zyx", "xyz"):
            raise InputError(f'axes must be "zyx" (array indexed [z, y, x]) or "xyz", not {axes!r}')
        dtype = _volume_dtype(data, dtype)
        if world is not None and (spacing is not None or origin is not None):
            raise InputError("give either world or spacing/origin, not both")
        if world is None and (spacing is not None or origin is not None):
            world = _world_of(data.shape, spacing, origin, axes)
        if axes == "xyz":
            data = data.transpose(2, 1, 0)
        depth, height, width = data.shape
        if data.dtype != DTYPES[dtype]:     # a converted copy: check the room first, as the grid form
            check_dimensions(dtype, width, height, depth)
        vol = cls(dtype, width, height, depth, world=world, bad=bad,
                  data=data if data.dtype == DTYPES[dtype] else _exact_float32(data))
        vol.scale = None if scale is None else (float(scale[0]), float(scale[1]))
        return vol

    @classmethod
    def from_function(cls, function, shape, dtype="float", world=None, bad=0.0, progress=None,
                      quantize="down"):
        """Sample a function (or a volume, trilinearly) at the nodes of a grid.

        Parameters
        ----------
        function : Function or Volume
            Anything with ``value(points) -> values`` and a ``world``.
        shape : (depth, height, width)
            Nodes per axis in array-axis order ``(nz, ny, nx)``, as
            ``numpy.zeros(shape)``; the data is indexed ``[z, y, x]``.
        dtype : "float" or "byte"
            float32 samples, or bytes quantized as design note 6, keeping
            ``scale`` so byte levels convert back to function units.
        world : (2, 3) array, optional
            The box the nodes span, x, y, z order; default the function's world.
        bad : float
            The value outside the grid.
        progress : callable(done, total), optional
            Called as slices are sampled (rqs.progress).
        quantize : "down" or "up"
            How an analytic function becomes bytes (see sample): RQS's downward
            scale from its own min and max, or Sec. 2.2 as printed.
        """
        if not (hasattr(function, "value") and hasattr(function, "world")):
            raise InputError(f"the function to sample must be a function or a volume, "
                             f"not {type(function).__name__}")
        depth, height, width = _shape3(shape)
        vol = cls(dtype, width, height, depth, bad=bad)
        if world is not None:
            vol.set_world(world)
        else:
            try:
                vol.set_world(function.world)
            except InputError:
                # A one-node volume's world may be flat along that axis.
                raise InputError(
                    f"the reference's world {points_text(*function.world)} has no extent "
                    f"along an axis where a {width}x{height}x{depth} volume has more than "
                    f"one node: give the new volume a -world") from None
        vol.sample(function, progress, quantize)
        return vol

    @classmethod
    def read_vdf(cls, path, dtype="byte", bad=0.0):
        """A volume from a VDF file (App. A.3): its dimensions, world and byte scale.

        `dtype` "float" holds the file's byte levels as float32 (the shell's
        ``volume float ... -vdf FILE``).  Raises FileFormatError or FileAccessError.
        """
        from rqs.objects import vdf

        contents = vdf.read_vdf(path)
        return cls.from_array(contents["data"], world=contents["world"], dtype=dtype, bad=bad,
                              scale=contents["scale"])

    @classmethod
    def read(cls, path, dtype="float", fmt=None, bad=0.0, **options):
        """A volume from a NIfTI, NRRD, TIFF, raw file or DICOM directory (rqs.objects.formats).

        Size, spacing and world box come from the header (``options``: ``frame``,
        ``resample``, ``series``; raw files ``shape``, ``dtype``, ...: see
        `rqs.objects.formats.read_volume`).  "float" holds the samples as float32,
        integers exactly; "byte" quantizes other than uint8 samples upward from their
        own range (design note 6), keeping the scale so that byte levels convert back
        to the file's units.  Raises FileFormatError, FileAccessError, MissingExtraError.
        """
        from rqs.objects.formats import read_volume

        return cls.from_volume_data(read_volume(path, fmt, **options), dtype, bad)

    @classmethod
    def from_volume_data(cls, volume_data, dtype="float", bad=0.0):
        """A volume from a reader's VolumeData (see `read`)."""
        data, scale = volume_data.data, None
        if dtype == "byte" and data.dtype != np.uint8:
            bad = non_finite(data)
            if bad:     # a byte has no NaN: refused, not quietly made bytes (design note 6)
                what = "every sample is" if bad == data.size else f"{bad} of {data.size} samples are"
                raise FileFormatError(volume_data.path, f"{what} NaN or infinite: a byte volume "
                                      f"cannot hold them; read it as a float volume, which "
                                      f"keeps NaN (outside every band)")
            data, scale = quantize(data)
        vol = cls.from_array(data, volume_data.spacing, volume_data.origin, dtype=dtype, bad=bad,
                             scale=scale)
        vol.units, vol.space = volume_data.units, volume_data.space
        return vol

    def write_file(self, path, fmt=None):
        """Write as NIfTI (.nii, .nii.gz) or NRRD (.nrrd) with the world box as spacing and
        origin; a byte volume's scale becomes NIfTI's scl_slope/scl_inter."""
        from rqs.objects.formats import write_volume

        zyx = (self.spacing[::-1], tuple(self.origin[::-1]))
        scaling = None
        if self.scale is not None:
            inter = self.to_function_units(0)
            scaling = (self.to_function_units(1) - inter, inter)
        write_volume(path, self.require_data(), *zyx, self.units, self.space, fmt,
                     scaling)

    def write_vdf(self, path, byteorder="big"):
        """Write this byte volume as VDF (big-endian unless asked), its scale in the description."""
        from rqs.objects import vdf

        vdf.write_vdf(self, path, byteorder)

    def __repr__(self):
        w, h, d = self.shape
        return f"<Volume {self.dtype} {w}x{h}x{d} world {points_text(*self.world)}>"

    def default_world(self):
        """Design note 5: {0 0 0}..{w−1 h−1 d−1} when no world is given."""
        w, h, d = self.shape
        return np.array([[0.0, 0.0, 0.0], [w - 1.0, h - 1.0, d - 1.0]])

    # -- geometry

    @property
    def shape(self):
        """(width, height, depth)."""
        return self._dims

    @property
    def origin(self):
        return self.world[0]

    @property
    def spacing(self):
        """(dx, dy, dz) = (max − min)/(n − 1) per axis (C.2.2); 0 for a one-node axis."""
        n = np.array(self.shape, dtype=np.float64)
        span = self.world[1] - self.world[0]
        with np.errstate(invalid="ignore", divide="ignore"):
            return tuple(float(s) for s in np.where(n > 1, span / np.maximum(n - 1, 1), 0.0))

    def node_coordinates(self, axis):
        """World coordinates of the nodes along axis 0 (x), 1 (y) or 2 (z)."""
        n = self.shape[axis]
        return self.world[0, axis] + np.arange(n, dtype=np.float64) * self.spacing[axis]

    def require_data(self):
        if self.data is None:
            handle = self.handle or "volume"  # the shell's name, if it has one
            raise InputError(f'volume "{handle}" has no data (it was destroyed; '
                           f'use "{handle} create" to reallocate it)')
        return self.data

    # -- sampling

    def sample(self, function, progress=None, direction="down"):
        """Fill the grid from F at its nodes: float32 for float, quantized (note 6) for byte.

        `function` is anything with value((N, 3)) -> (N,): an analytic function
        or another Volume (trilinear resampling, Sec. 6.1.3).  A byte volume
        resampled from a byte volume stays in the source's byte units (rounded
        to the nearest level) and keeps its scale.  An analytic function is
        quantized downward from its own min and max (direction "down", RQS's
        scale) or upward from the sampled extremes ("up", Sec. 2.2 as
        printed); a float volume upward from its samples' range.
        """
        if direction not in QUANTIZE:
            raise ParameterError(f'bad quantize "{direction}": must be down or up', "quantize")
        source_is_byte = isinstance(function, Volume) and function.dtype == "byte"
        # A float volume is sampled straight into float32; bytes need float64 for min/max.
        values = self._sample_values(function, np.float32 if self.dtype == "float" else np.float64,
                                     progress)
        if self.dtype == "float":
            self.data = values
            self.scale = function.scale if isinstance(function, Volume) else None
        elif source_is_byte:
            self.data = np.clip(np.floor(values + 0.5), 0, LEVELS).astype(np.uint8)
            self.scale = function.scale
        else:
            if not np.isfinite(values).all():
                finite = values[np.isfinite(values)]
                if finite.size == 0:
                    raise InputError("cannot quantize: the function has no finite value on the grid")
                values = np.nan_to_num(values, nan=finite.min(), posinf=finite.max(),
                                       neginf=finite.min())
            if direction == "down" and not isinstance(function, Volume):
                fmin, fmax = float(function.min()), float(function.max())
                if not (math.isfinite(fmin) and math.isfinite(fmax)):
                    fmin, fmax = float(values.min()), float(values.max())
                self.data, self.scale = quantize(values, fmin, fmax, downward=True)
            else:
                self.data, self.scale = quantize(values)
        self.data = self.data.reshape(self.shape[::-1])

    def _sample_values(self, function, dtype=np.float64, progress=None):
        """F at every node, [z, y, x], evaluated in blocks of slices."""
        w, h, d = self.shape
        xs, ys, zs = (self.node_coordinates(a) for a in range(3))
        out = np.empty((d, h, w), dtype=dtype)
        per_slice = max(1, w * h)
        step = max(1, BLOCK_POINTS // per_slice)
        if hasattr(function, "grid_value"):
            # Analytic functions broadcast their separable terms over the grid.
            for k0 in range(0, d, step):
                out[k0:k0 + step] = function.grid_value(xs, ys, zs[k0:k0 + step])
                report(progress, min(d, k0 + step), d)
            return out
        yy, xx = np.meshgrid(ys, xs, indexing="ij")
        plane = np.stack([xx.ravel(), yy.ravel()], axis=1)
        for k0 in range(0, d, step):
            k1 = min(d, k0 + step)
            n = k1 - k0
            pts = np.empty((n * per_slice, 3))
            pts[:, :2] = np.tile(plane, (n, 1))
            pts[:, 2] = np.repeat(zs[k0:k1], per_slice)
            out[k0:k1] = np.asarray(function.value(pts)).reshape(n, h, w)
            report(progress, k1, d)
        return out

    # -- values

    def value(self, p):
        """Trilinear interpolation at points p (N, 3) (C.2.2 `value`); `bad` outside the grid.

        With fractional index (u, v, s) in cell (i, j, k) the value is
        Σ over the 8 corners of f[k+c, j+b, i+a] · (a ? u : 1−u)(b ? v : 1−v)(c ? s : 1−s).
        """
        data = self.require_data()
        p = as_points(p)
        dims = np.array(self.shape)
        lo = self.world[0]
        span = self.world[1] - lo
        idx = np.empty_like(p)
        inside = np.ones(len(p), dtype=bool)
        for a in range(3):
            n = dims[a]
            tol = 1e-9 * max(abs(span[a]), 1.0)
            if n > 1:
                t = (p[:, a] - lo[a]) / span[a] * (n - 1)
                inside &= (t >= -1e-9 * (n - 1)) & (t <= (n - 1) * (1 + 1e-9))
                idx[:, a] = np.clip(t, 0.0, n - 1)
            else:
                inside &= (p[:, a] >= lo[a] - tol) & (p[:, a] <= self.world[1, a] + tol)
                idx[:, a] = 0.0
        inside &= np.all(np.isfinite(p), axis=1)
        result = np.full(len(p), self.bad, dtype=np.float64)
        if not inside.any():
            return result
        q = idx[inside]
        base = np.minimum(np.floor(q).astype(np.int64), np.maximum(dims - 2, 0))
        frac = q - base
        i0, j0, k0 = base[:, 0], base[:, 1], base[:, 2]
        i1 = np.minimum(i0 + 1, dims[0] - 1)
        j1 = np.minimum(j0 + 1, dims[1] - 1)
        k1 = np.minimum(k0 + 1, dims[2] - 1)
        u, v, s = frac[:, 0], frac[:, 1], frac[:, 2]
        f = data  # gathered samples promote to float64 below; no copy of the grid
        c00 = f[k0, j0, i0] * (1 - u) + f[k0, j0, i1] * u
        c10 = f[k0, j1, i0] * (1 - u) + f[k0, j1, i1] * u
        c01 = f[k1, j0, i0] * (1 - u) + f[k1, j0, i1] * u
        c11 = f[k1, j1, i0] * (1 - u) + f[k1, j1, i1] * u
        result[inside] = (c00 * (1 - v) + c10 * v) * (1 - s) + (c01 * (1 - v) + c11 * v) * s
        return result

    def min(self):
        return float(self.require_data().min())

    def max(self):
        return float(self.require_data().max())

    def range(self):
        return self.min(), self.max()

    # -- units (design note 6)

    def to_function_units(self, level):
        """A byte level in the function's units: v0 + level/255·(v255 − v0), scale (v0, v255).

        Unchanged without a scale.  Scalars give floats, arrays give arrays.
        """
        if self.scale is None:
            return level
        fmin, fmax = self.scale
        v = fmin + np.asarray(level, dtype=np.float64) / LEVELS * (fmax - fmin)
        return float(v) if np.ndim(v) == 0 else v

    def from_function_units(self, v):
        """A function value as a (fractional) byte level: (v − v0)/(v255 − v0)·255."""
        if self.scale is None:
            return v
        fmin, fmax = self.scale
        v = np.asarray(v, dtype=np.float64)
        level = (v - fmin) / (fmax - fmin) * LEVELS if fmax != fmin else np.zeros_like(v)
        return float(level) if np.ndim(level) == 0 else level

    # -- lifetime (C.2.2 create, destroy, clear)

    def create(self, width, height, depth):
        """(Re)allocate as zeros; a default world follows the new dimensions."""
        check_dimensions(self.dtype, width, height, depth)
        if not self.world_is_default:
            # A world made for one node along an axis may have no extent there.
            for axis, n in zip("xyz", (width, height, depth)):
                lo, hi = self.world[:, "xyz".index(axis)]
                if n > 1 and hi == lo:
                    raise InputError(
                        f"cannot create {width}x{height}x{depth}: the volume's world has no "
                        f"extent along {axis} (min = max = {number_text(lo)}); give it "
                        f"one first with the world subcommand")
        self.data = None  # release the old array before allocating the new one
        self.data = np.zeros((depth, height, width), dtype=DTYPES[self.dtype])
        self._dims = (width, height, depth)
        self.scale = None
        if self.world_is_default:
            self.world = self.default_world()

    def destroy(self):
        self.data = None
        self.scale = None

    def clear(self):
        """Every voxel := bad (clamped and rounded into 0..255 for a byte volume)."""
        data = self.require_data()
        if self.dtype == "byte":
            bad = self.bad if math.isfinite(self.bad) else 0.0
            data.fill(int(min(LEVELS, max(0, math.floor(bad + 0.5)))))
        else:
            data.fill(self.bad)
        self.scale = None

    def set_world(self, world):
        world = np.array(world, dtype=np.float64).reshape(2, 3)
        for a, n in enumerate(self.shape):
            lo, hi = world[:, a]
            if not (math.isfinite(lo) and math.isfinite(hi)) or hi < lo or (n > 1 and hi == lo):
                raise InputError("volume world must have min < max on every axis with more than "
                               "one node (min <= max otherwise)")
        self.world = world
        self.world_is_default = False

    def replace(self, other):
        """Take over another volume's contents (used after reading a file into a fresh one)."""
        self.dtype, self.data, self._dims = other.dtype, other.data, other._dims
        self.world, self.world_is_default = other.world, other.world_is_default
        self.scale, self.bad = other.scale, other.bad
        self.units, self.space = other.units, other.space


def _volume_dtype(data, dtype):
    """The volume type for an array: uint8 is byte, other real numbers float; a mismatch is an error."""
    kind = data.dtype
    if kind.kind not in "uif":
        raise InputError(f"volume data must be real numbers, not {kind}")
    if dtype is None:
        dtype = "byte" if kind == np.uint8 else "float"
    if dtype not in DTYPES:
        raise InputError(f'bad volume type "{dtype}": must be byte or float')
    if dtype == "byte" and kind != np.uint8:
        raise InputError(f"a byte volume needs uint8 data, not {kind}: quantize it first "
                         f"(rqs.objects.volume.quantize) or make a float volume")
    return dtype


def _exact_float32(data):
    """The samples as float32; integers beyond 2**24 would change, so they are refused."""
    if data.dtype.kind in "ui" and data.size and \
            max(abs(int(data.min())), abs(int(data.max()))) > 1 << 24:
        raise InputError(f"{data.dtype} values beyond 2**24 do not fit a float volume's "
                         f"float32 exactly: scale them first")
    return data.astype(np.float32)


def _shape3(shape):
    """(depth, height, width) as three ints."""
    try:
        dims = tuple(int(n) for n in shape)
        exact = len(dims) == 3 and all(n == m for n, m in zip(dims, shape))
    except (TypeError, ValueError):
        exact = False
    if not exact:
        raise InputError(f"shape must be three integers (depth, height, width) in array-axis "
                         f"order [z, y, x], not {shape!r}")
    return dims


def _world_of(shape, spacing, origin, axes):
    """The x, y, z world box (2, 3) of nodes with this spacing and origin (array-axis order)."""
    order = f"array-axis order {', '.join(axes)}"
    step = np.ones(3) if spacing is None else triple(spacing, "spacing", order)
    start = np.zeros(3) if origin is None else triple(origin, "origin", order)
    if np.any(step <= 0):
        raise InputError(f"spacing must be positive on every axis, not {tuple(step.tolist())}")
    counts = np.array(shape, dtype=np.float64)
    if axes == "zyx":  # the world box is x, y, z
        step, start, counts = step[::-1], start[::-1], counts[::-1]
    return np.stack([start, start + step * (counts - 1)])
