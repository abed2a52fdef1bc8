"""Colormaps for error images: a perceptual default for RGBA buffers.

The default runs through CIELAB with lightness rising linearly from dark to
light (so equal steps of error are equal steps of perceived lightness) while
the hue turns from blue-violet through teal and green to yellow; chroma is
the largest that keeps each colour inside the sRGB gamut, capped so the ramp
stays even.  It is computed here, not copied from any published table.
"""

import numpy as np

_WHITE = np.array([0.95047, 1.0, 1.08883])   # D65
_XYZ_TO_RGB = np.array([[3.2404542, -1.5371385, -0.4985314],
                        [-0.9692660, 1.8760108, 0.0415560],
                        [0.0556434, -0.2040259, 1.0572252]])


def lab_to_srgb(lab):
    """CIELAB (n, 3) -> sRGB (n, 3) in 0..1, unclipped."""
    lab = np.atleast_2d(lab)
    fy = (lab[:, 0] + 16.0) / 116.0
    fx = fy + lab[:, 1] / 500.0
    fz = fy - lab[:, 2] / 200.0
    f = np.stack([fx, fy, fz], 1)
    eps = 6.0 / 29.0
    xyz = np.where(f > eps, f ** 3, 3 * eps * eps * (f - 4.0 / 29.0)) * _WHITE
    lin = xyz @ _XYZ_TO_RGB.T
    return np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * np.abs(lin) ** (1 / 2.4) - 0.055)


def _in_gamut(rgb):
    return np.all((rgb >= 0.0) & (rgb <= 1.0), axis=1)


def perceptual(n=256, chroma_cap=48.0):
    """(n, 3) uint8: the default error colormap, dark blue-violet to light yellow."""
    t = np.linspace(0.0, 1.0, n)
    lightness = 18.0 + 75.0 * t
    hue = np.radians(290.0 - 195.0 * t)
    lo, hi = np.zeros(n), np.full(n, chroma_cap)
    for _ in range(40):   # the largest in-gamut chroma, by bisection per entry
        mid = (lo + hi) / 2
        lab = np.stack([lightness, mid * np.cos(hue), mid * np.sin(hue)], 1)
        ok = _in_gamut(lab_to_srgb(lab))
        lo = np.where(ok, mid, lo)
        hi = np.where(ok, hi, mid)
    lab = np.stack([lightness, lo * np.cos(hue), lo * np.sin(hue)], 1)
    rgb = np.clip(lab_to_srgb(lab), 0.0, 1.0)
    return np.round(rgb * 255).astype(np.uint8)


def scale_to_index(values, vmin, vmax, size):
    """Per-vertex values -> colormap indices 0..size-1 (vmin -> 0, vmax -> size-1)."""
    values = np.asarray(values, dtype=np.float64)
    if vmax == vmin:
        t = np.where(values >= vmax, 1.0, 0.0)
    else:
        t = (values - vmin) / (vmax - vmin)
    t = np.nan_to_num(t, nan=0.0)
    return np.clip(np.round(t * (size - 1)), 0, size - 1).astype(np.int64)
