"""Colormaps for error images: a perceptual default and named published maps.

NAMES lists the colormaps a `-colormap NAME` option accepts:

  rqs       the default, described below
  viridis   sequential (van der Walt and Smith 2015), its published table
  cividis   sequential, readable with colour-vision deficiency (Nunez et al. 2018)
  coolwarm  diverging, for signed errors (Moreland 2009), computed by his Msh
            interpolation from the published end colours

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


def srgb_to_lab(rgb):
    """sRGB (n, 3) in 0..1 -> CIELAB (n, 3) (D65)."""
    rgb = np.atleast_2d(np.asarray(rgb, dtype=np.float64))
    lin = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    xyz = lin @ np.linalg.inv(_XYZ_TO_RGB).T / _WHITE
    eps = 6.0 / 29.0
    f = np.where(xyz > eps ** 3, np.cbrt(xyz), xyz / (3 * eps * eps) + 4.0 / 29.0)
    return np.stack([116.0 * f[:, 1] - 16.0, 500.0 * (f[:, 0] - f[:, 1]),
                     200.0 * (f[:, 1] - f[:, 2])], 1)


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


# --- coolwarm: Moreland, "Diverging Color Maps for Scientific Visualization" (2009) ---

_COOL = (0.2298057, 0.298717966, 0.753683153)   # the ends of the paper's table
_WARM = (0.705673158, 0.01555616, 0.150232812)
_WHITE_M = 88.0                 # the magnitude of the neutral middle


def _msh(rgb):
    lab = srgb_to_lab(rgb)[0]
    m = np.linalg.norm(lab)
    return m, np.arccos(lab[0] / m), np.arctan2(lab[2], lab[1])


def _adjust_hue(m_sat, s_sat, h_sat, m_unsat):
    """The hue that keeps a saturated end's hue turning evenly towards an unsaturated one."""
    if m_sat >= m_unsat:
        return h_sat
    spin = s_sat * np.sqrt(m_unsat ** 2 - m_sat ** 2) / (m_sat * np.sin(s_sat))
    return h_sat + spin if h_sat > -np.pi / 3 else h_sat - spin


def _diverging(t, c1=_COOL, c2=_WARM):
    """One colour of Moreland's diverging map between c1 (t = 0) and c2 (t = 1)."""
    (m1, s1, h1), (m2, s2, h2) = _msh([c1]), _msh([c2])
    if s1 > 0.05 and s2 > 0.05 and abs(h1 - h2) > np.pi / 3:
        mid = max(m1, m2, _WHITE_M)
        if t < 0.5:
            m2, s2, h2, t = mid, 0.0, 0.0, 2 * t
        else:
            m1, s1, h1, t = mid, 0.0, 0.0, 2 * t - 1
    if s1 < 0.05 and s2 > 0.05:
        h1 = _adjust_hue(m2, s2, h2, m1)
    elif s2 < 0.05 and s1 > 0.05:
        h2 = _adjust_hue(m1, s1, h1, m2)
    m, s, h = ((1 - t) * a + t * b for a, b in ((m1, m2), (s1, s2), (h1, h2)))
    lab = [m * np.cos(s), m * np.sin(s) * np.cos(h), m * np.sin(s) * np.sin(h)]
    return lab_to_srgb(np.array(lab))[0]


def coolwarm(n=256):
    """(n, 3) uint8: Moreland's cool-to-warm diverging map, blue through grey-white to red."""
    rgb = np.array([_diverging(t) for t in np.linspace(0.0, 1.0, n)])
    return np.round(np.clip(rgb, 0.0, 1.0) * 255).astype(np.uint8)


def _published(name):
    from rqs.gl import colormap_tables

    hexes = getattr(colormap_tables, name.upper())
    hexes = "".join(hexes)
    return np.frombuffer(bytes.fromhex(hexes), dtype=np.uint8).reshape(-1, 3).copy()


NAMES = {"rqs": perceptual, "viridis": lambda: _published("viridis"),
         "cividis": lambda: _published("cividis"), "coolwarm": coolwarm}
_tables = {}


def named(name):
    """(256, 3) uint8 table of a colormap in NAMES (computed once)."""
    if name not in _tables:
        _tables[name] = NAMES[name]()
    return _tables[name]


def colormap_option(word):
    """The (n, 3) uint8 table a -colormap option names: one of NAMES, or a colormap
    list (C.1: the entry count, then {r g b} triplets); the default when None."""
    if word is None:
        return named("rqs")
    if word in NAMES:
        return named(word)
    from rqs.modules.datatypes import parse_colormap
    from rqs.tcl.errors import TclError

    try:
        table = np.array(parse_colormap(word), dtype=np.uint8).reshape(-1, 3)
    except TclError as err:
        raise TclError(f'bad colormap "{word}": must be {", ".join(NAMES)} or a colormap '
                       f"list ({err})") from None
    if len(table) == 0:
        raise TclError("the colormap is empty")
    return table
