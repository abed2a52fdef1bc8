"""Ideal area and enclosed volume of a reference isosurface inside a box.

gsap (Eq. 4.2, 4.3) and vp (Eq. 4.4, 4.5) compare a reconstruction with the
isosurface F = τ of the reference, restricted to the world box of the volume
the reconstruction came from (design notes 10, 11).

The analytic functions of App. A.1 (and the torus) are surfaces of revolution
about an axis parallel to z through (a, b).  In a meridian plane the surface is
a profile curve (ρ(t), z(t)); the part inside the box [x₀,x₁]×[y₀,y₁]×[z₀,z₁]
has area

    A = ∫ Θ(ρ(t)) · ρ(t)·|(ρ', z')(t)| dt      over t with z(t) ∈ [z₀, z₁],

where Θ(ρ) is the angle of the circle of radius ρ about (a, b) that lies inside
the rectangle [x₀,x₁]×[y₀,y₁].  The volume of {F ≤ τ} inside the box is

    V = ∫ Σₖ ±D(ρₖ(z)) dz,

D(ρ) the area of the disc of radius ρ inside the rectangle (the cross-section
is a disc, or an annulus for the torus).  Θ and D have closed forms (arc and
circular-segment geometry); the remaining 1-D integrals are done with adaptive
Gauss–Kronrod quadrature (scipy.integrate.quad) split at every radius where
the circle meets a side or corner of the rectangle, so each piece is smooth.
The tolerance is 1e-10 relative, well inside the 1e-6 design note 10 asks.
Where the surface lies wholly inside the box the closed forms of App. A.1 are
used (4πr², 2πrh, 4π²Rr and the matching volumes).

A threshold band [τ_low, τ_high] contributes the surfaces of the band ends
that the data actually cross, and the volume of {τ_low ≤ F ≤ τ_high}.

For a volume reference the ideal surface is the volume's own isosurface: its
marching-cubes mesh, whose area and enclosed volume are summed directly.
"""

import math

import numpy as np

from rqs.algorithms.marching_cubes import march
from rqs.errors import InputError, RQSError
from rqs.metrics.band import volume_data

RTOL = 1e-10
REQUIRED_RTOL = 1e-6  # design note 10; quad aims at RTOL and must reach at least this
_GRID = 2049  # points used to bracket the breakpoints of each profile


# ---------------------------------------------------------------------------
# Circle and disc inside a rectangle (coordinates relative to the axis (a, b))


def _quadrant_arc(x, y, rho):
    """Angle of the quarter circle θ ∈ [0, π/2] with ρcosθ ≤ x, ρsinθ ≤ y (x, y ≥ 0)."""
    safe = np.maximum(rho, 1e-300)
    lo = np.arccos(np.minimum(1.0, x / safe))
    hi = np.arcsin(np.minimum(1.0, y / safe))
    return np.maximum(0.0, hi - lo)


def _quadrant_area(x, y, rho):
    """Area of {u² + v² ≤ ρ², 0 ≤ u ≤ x, 0 ≤ v ≤ y} for x, y ≥ 0."""
    xc = np.minimum(x, rho)
    yc = np.minimum(y, rho)
    safe = np.maximum(rho, 1e-300)

    def primitive(u):  # ∫₀ᵘ √(ρ² − s²) ds
        return 0.5 * (u * np.sqrt(np.maximum(rho * rho - u * u, 0.0))
                      + rho * rho * np.arcsin(np.clip(u / safe, -1.0, 1.0)))

    inside = xc * xc + yc * yc <= rho * rho
    xs = np.sqrt(np.maximum(rho * rho - yc * yc, 0.0))  # where the circle meets v = y
    xs = np.minimum(xs, xc)
    partial = xs * yc + primitive(xc) - primitive(xs)
    return np.where(inside, xc * yc, partial)


def _signed(fn, x, y, rho):
    """Extend a first-quadrant quantity to signed corners (odd in x and in y)."""
    return np.sign(x) * np.sign(y) * fn(np.abs(x), np.abs(y), rho)


def _rectangle_sum(fn, rect, rho):
    x0, x1, y0, y1 = rect
    return (_signed(fn, x1, y1, rho) - _signed(fn, x0, y1, rho)
            - _signed(fn, x1, y0, rho) + _signed(fn, x0, y0, rho))


def circle_angle_in_rect(rho, rect):
    """Θ(ρ): angle (radians) of the circle of radius ρ inside rect = (x0, x1, y0, y1)."""
    return _rectangle_sum(_quadrant_arc, rect, np.asarray(rho, dtype=np.float64))


def disc_area_in_rect(rho, rect):
    """D(ρ): area of the disc of radius ρ inside rect = (x0, x1, y0, y1)."""
    return _rectangle_sum(_quadrant_area, rect, np.asarray(rho, dtype=np.float64))


def _critical_radii(rect):
    """Radii at which the circle touches a side or passes a corner of rect."""
    x0, x1, y0, y1 = rect
    radii = [abs(x0), abs(x1), abs(y0), abs(y1)]
    radii += [math.hypot(x, y) for x in (x0, x1) for y in (y0, y1)]
    return sorted(set(r for r in radii if r > 0))


# ---------------------------------------------------------------------------
# Profiles of the functions' level sets


class Sheet:
    """One smooth piece of a profile: t ∈ [t0, t1] with z(t) increasing.

    rho(t) and weight(t) = ρ·|(ρ', z')| are vectorised; t_of_z(z) is the
    parameter at height z (z itself when the sheet is parametrised by z).
    """

    def __init__(self, t0, t1, rho, weight, t_of_z, turning=()):
        self.t0, self.t1 = t0, t1
        self.rho, self.weight, self.t_of_z = rho, weight, t_of_z
        self.turning = tuple(turning)  # parameters where ρ(t) has an extremum


def _identity(t):
    return t


def _level(function, tau):
    """(s², s) for the level set F = τ of a sphere, cylinder or torus, whose F is d² − r²
    (d the distance to the centre, axis or tube's core circle; r the radius or tube):
    s = √(r² + τ) is the level set's radius.  None where it is empty; InputError for
    a torus whose tube then reaches its axis (a horn or spindle torus)."""
    key = "tube" if function.name == "torus" else "radius"
    s2 = function.params[key] ** 2 + tau
    if s2 <= 0:
        return None
    s = math.sqrt(s2)
    if function.name == "torus" and s >= function.params["radius"]:
        raise InputError("the ideal isosurface of a torus whose tube radius reaches its axis "
                         "(a horn or spindle torus) is not supported")
    return s2, s


def _half_chord(s2, c):
    """z -> √(s² − (z − c)²): a circle's half-width at z (0 beyond it)."""
    return lambda z: np.sqrt(np.maximum(s2 - (z - c) ** 2, 0.0))


def _constant(s):
    return lambda z: np.full_like(z, s)


def _level_sheets(function, tau, box):
    """The profile sheets of F = τ for a function of revolution, or InputError."""
    name = function.name
    p = function.params
    c = function.center[2]
    z0, z1 = box[0, 2], box[1, 2]
    if name in ("sphere", "cylinder", "torus") and _level(function, tau) is None:
        return []
    if name == "sphere":
        s2, s = _level(function, tau)
        return [Sheet(c - s, c + s, _half_chord(s2, c), _constant(s), _identity, turning=(c,))]
    if name == "cylinder":
        s = _level(function, tau)[1]
        return [Sheet(z0, z1, _constant(s), _constant(s), _identity)]
    if name == "hyperboloid":
        k2 = (p["radius"] / p["height"]) ** 2

        def rho(z):
            return np.sqrt(np.maximum(tau + k2 * (z - c) ** 2, 0.0))

        def weight(z):  # ρ√(1 + ρ'²) = √(q + (q'/2)²) with q = ρ²
            w = z - c
            return np.sqrt(np.maximum(tau + k2 * w * w, 0.0) + (k2 * w) ** 2)

        if tau > 0:
            return [Sheet(z0, z1, rho, weight, _identity, turning=(c,))]
        w0 = math.sqrt(-tau / k2)
        return [Sheet(z0, c - w0, rho, weight, _identity),
                Sheet(c + w0, z1, rho, weight, _identity)]
    if name == "torus":
        big = p["radius"]
        s = _level(function, tau)[1]

        def t_of_z(z):
            return np.arcsin(np.clip((z - c) / s, -1.0, 1.0))

        sheets = []
        for sign in (1.0, -1.0):  # outer and inner half of the tube
            def rho(t, sign=sign):
                return big + sign * s * np.cos(t)

            def weight(t, rho=rho):
                return rho(t) * s

            sheets.append(Sheet(-math.pi / 2, math.pi / 2, rho, weight, t_of_z,
                                turning=(0.0,)))
        return sheets
    raise InputError(f"the ideal isosurface of a {name} function has no area or volume "
                     "formula here (sphere, cylinder, hyperboloid, torus and "
                     "Marschner-Lobb are supported)")


def _level_sections(function, tau, box):
    """Cross-sections of {F ≤ τ}: (z-interval, [(sign, ρ(z)), ...]) or None if empty."""
    name = function.name
    p = function.params
    c = function.center[2]
    z0, z1 = box[0, 2], box[1, 2]
    if name in ("sphere", "cylinder", "torus") and _level(function, tau) is None:
        return None
    if name == "sphere":
        s2, s = _level(function, tau)
        return (c - s, c + s), [(1.0, _half_chord(s2, c))], (c,)
    if name == "cylinder":
        return (z0, z1), [(1.0, _constant(_level(function, tau)[1]))], ()
    if name == "hyperboloid":
        k2 = (p["radius"] / p["height"]) ** 2
        return (z0, z1), [(1.0, lambda z: np.sqrt(np.maximum(tau + k2 * (z - c) ** 2, 0.0)))], (c,)
    if name == "torus":
        big = p["radius"]
        s2, s = _level(function, tau)
        half = _half_chord(s2, c)
        return ((c - s, c + s),
                [(1.0, lambda z: big + half(z)), (-1.0, lambda z: big - half(z))], (c,))
    _level_sheets(function, tau, box)  # raises the "not supported" error
    raise AssertionError("unreachable")


# ---------------------------------------------------------------------------
# Integration


def _breakpoints(rho, t0, t1, radii, extra=()):
    """Parameters in (t0, t1) where ρ(t) equals one of the critical radii."""
    from scipy.optimize import brentq

    t = np.linspace(t0, t1, _GRID)
    r = rho(t)
    points = {t0, t1}
    points.update(x for x in extra if t0 < x < t1)
    for radius in radii:
        g = r - radius
        for i in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]:
            points.add(brentq(lambda x: float(rho(np.array([x]))[0]) - radius, t[i], t[i + 1],
                              xtol=1e-15, rtol=4 * np.finfo(float).eps))
        points.update(t[np.nonzero(g == 0)[0]])
    return sorted(points)


def _integrate(fn, points):
    """Σ ∫ fn over the pieces; an RQSError when the accuracy of note 10 is not reached.

    scipy's IntegrationWarning never reaches the user: its error estimate is
    checked against design note 10's 1e-6 relative instead.
    """
    import warnings

    from scipy.integrate import IntegrationWarning, quad

    total = 0.0
    error = 0.0
    for a, b in zip(points[:-1], points[1:]):
        if b <= a:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", IntegrationWarning)
            value, estimate = quad(lambda x: float(fn(np.array([x]))[0]), a, b,
                                   epsabs=0.0, epsrel=RTOL, limit=200)
        total += value
        error += estimate
    if not error <= REQUIRED_RTOL * abs(total):
        raise RQSError(
            "the ideal isosurface's area/volume integral did not converge: "
            f"estimate {total:.6g} with error {error:.2g}, not within the "
            f"{REQUIRED_RTOL:g} relative accuracy design note 10 requires"
        )
    return total


def _integrate_smoothed(fn, a, b):
    """∫ₐᵇ fn with s = a + (b − a)(1 − cos πt)/2: removes 1/√ endpoint singularities."""
    half = 0.5 * (b - a)

    def mapped(t):
        return fn(a + half * (1.0 - np.cos(math.pi * t))) * half * math.pi * np.sin(math.pi * t)

    return _integrate(mapped, [0.0, 1.0])


def _rect(function, box):
    a, b = function.center[0], function.center[1]
    return (box[0, 0] - a, box[1, 0] - a, box[0, 1] - b, box[1, 1] - b)


def _closed_form(function, tau, box):
    """(area, volume of {F ≤ τ}) when F = τ lies wholly inside the box, else None."""
    lo, hi = box
    centre = function.center
    name = function.name
    level = _level(function, tau) if name in ("sphere", "cylinder", "torus") else None
    if level is None:
        return None
    s2, s = level
    if name == "sphere":
        if np.all(centre - s >= lo) and np.all(centre + s <= hi):
            return 4.0 * math.pi * s2, 4.0 / 3.0 * math.pi * s2 * s
    elif name == "cylinder":
        if np.all(centre[:2] - s >= lo[:2]) and np.all(centre[:2] + s <= hi[:2]):
            h = hi[2] - lo[2]
            return 2.0 * math.pi * s * h, math.pi * s2 * h
    else:
        big = function.params["radius"]
        reach = np.array([big + s, big + s, s])
        if np.all(centre - reach >= lo) and np.all(centre + reach <= hi):
            return 4.0 * math.pi ** 2 * big * s, 2.0 * math.pi ** 2 * big * s2
    return None


def _direct(function, tau, box, which):
    """(area, volume)[which] without the profile integrals: Marschner-Lobb's own
    integrator, or the closed form of a surface wholly inside box; else None."""
    if function.name == "marschner-lobb":
        level = MarschnerLobbLevel(function, tau, box)
        return level.area() if which == 0 else level.volume()
    closed = _closed_form(function, tau, box)
    return None if closed is None else closed[which]


def level_area(function, tau, box):
    """Area of F = τ inside box (a (2, 3) array of min and max corners)."""
    box = np.asarray(box, dtype=np.float64)
    direct = _direct(function, tau, box, 0)
    if direct is not None:
        return direct
    rect = _rect(function, box)
    radii = _critical_radii(rect)
    z0, z1 = box[0, 2], box[1, 2]
    total = 0.0
    for sheet in _level_sheets(function, tau, box):
        ta = max(sheet.t0, float(sheet.t_of_z(np.array([z0]))[0]))
        tb = min(sheet.t1, float(sheet.t_of_z(np.array([z1]))[0]))
        if tb <= ta:
            continue

        def integrand(t, sheet=sheet):
            return sheet.weight(t) * circle_angle_in_rect(sheet.rho(t), rect)

        total += _integrate(integrand, _breakpoints(sheet.rho, ta, tb, radii, sheet.turning))
    return total


def sublevel_volume(function, tau, box):
    """Volume of {F ≤ τ} inside box."""
    box = np.asarray(box, dtype=np.float64)
    direct = _direct(function, tau, box, 1)
    if direct is not None:
        return direct
    sections = _level_sections(function, tau, box)
    if sections is None:
        return 0.0
    (za, zb), parts, turning = sections
    za, zb = max(za, box[0, 2]), min(zb, box[1, 2])
    if zb <= za:
        return 0.0
    rect = _rect(function, box)
    radii = _critical_radii(rect)

    def integrand(z):
        return sum(sign * disc_area_in_rect(rho(z), rect) for sign, rho in parts)

    points = {za, zb}
    for _, rho in parts:
        points.update(_breakpoints(rho, za, zb, radii, turning))
    return _integrate(integrand, sorted(points))


class MarschnerLobbLevel:
    """F = τ of the Marschner–Lobb function as graphs over the (x, y) plane.

    With w = z − c and s the distance from the axis, F = τ reads
    sin(πw/2) = σ(s) := 1 + α(1 + ρ_r(s)) − 2τ(1 + α), ρ_r(s) = cos(2π f_M cos(πs/2)).
    Where |σ| ≤ 1 it has the branches w = g(s) + 4k and w = 2 − g(s) + 4k,
    g = (2/π) asin σ, each a graph of revolution with area element
    √(1 + g'²) dx dy, so the clipped area is Σ ∫ s Θ(s) √(1 + g'(s)²) ds over the
    s where the branch lies in the box.  {F ≤ τ} is {sin(πw/2) ≥ σ(s)}: over
    each (x, y) the w-intervals [g, 2 − g] + 4k, of total length L(s) inside
    [w₀, w₁], so the volume is ∫ s Θ(s) L(s) ds.  The s-axis is split where σ
    has an extremum (so σ is monotone on each piece), where |σ| = 1, where a
    branch meets w₀ or w₁ and at the critical radii of the rectangle.
    """

    def __init__(self, function, tau, box):
        p = function.params
        self.alpha, self.fm = p["alpha"], p["fm"]
        self.tau = tau
        self.rect = _rect(function, box)
        c = function.center[2]
        self.w0, self.w1 = box[0, 2] - c, box[1, 2] - c
        x0, x1, y0, y1 = self.rect
        self.s_max = max(math.hypot(x, y) for x in (x0, x1) for y in (y0, y1))
        self.s_min = 0.0 if (x0 <= 0 <= x1 and y0 <= 0 <= y1) else min(
            math.hypot(min(max(0.0, x0), x1), min(max(0.0, y0), y1)), self.s_max)
        self.ks = range(math.floor((self.w0 - 3) / 4), math.ceil((self.w1 + 1) / 4) + 1)

    def sigma(self, s):
        a, f = self.alpha, self.fm
        rho = np.cos(2 * math.pi * f * np.cos(0.5 * math.pi * s))
        return 1.0 + a * (1.0 + rho) - 2.0 * self.tau * (1.0 + a)

    def dsigma(self, s):
        a, f = self.alpha, self.fm
        phase = 2 * math.pi * f * np.cos(0.5 * math.pi * s)
        return a * math.pi ** 2 * f * np.sin(0.5 * math.pi * s) * np.sin(phase)

    def g(self, s):
        return (2.0 / math.pi) * np.arcsin(np.clip(self.sigma(s), -1.0, 1.0))

    def _roots(self, fn, pieces):
        """Roots of fn on each monotone piece (at most one per piece)."""
        from scipy.optimize import brentq

        roots = []
        for a, b in zip(pieces[:-1], pieces[1:]):
            fa, fb = fn(a), fn(b)
            if fa == 0.0:
                roots.append(a)
            elif fa * fb < 0:
                roots.append(brentq(fn, a, b, xtol=1e-15, rtol=4 * np.finfo(float).eps))
        return roots

    def _breakpoints(self):
        lo, hi = self.s_min, self.s_max
        grid = np.linspace(lo, hi, max(2001, int(4000 * self.fm * (hi - lo)) + 1))
        d = self.dsigma(grid)
        pieces = {lo, hi}
        pieces.update(self._roots(lambda x: float(self.dsigma(x)),
                                  list(grid[np.r_[True, np.sign(d[1:]) != np.sign(d[:-1])]])
                                  + [hi]))
        pieces.update(r for r in _critical_radii(self.rect) if lo < r < hi)
        pieces = sorted(pieces)
        points = set(pieces)
        for level in (-1.0, 1.0):
            points.update(self._roots(lambda x: float(self.sigma(x)) - level, pieces))
        for k in self.ks:
            for w in (self.w0, self.w1):
                for shift, sign in ((4 * k, 1.0), (2 + 4 * k, -1.0)):
                    target = (w - shift) * sign  # g(s) = target on this branch
                    if -1.0 <= target <= 1.0:
                        level = math.sin(0.5 * math.pi * target)
                        points.update(self._roots(lambda x: float(self.sigma(x)) - level, pieces))
        return sorted(p for p in points if lo <= p <= hi)

    def _theta(self, s):
        return circle_angle_in_rect(s, self.rect)

    def area(self):
        points = self._breakpoints()
        total = 0.0
        for k in self.ks:
            for shift, sign in ((4 * k, 1.0), (2 + 4 * k, -1.0)):
                def w(s):
                    return shift + sign * self.g(s)

                def integrand(s):
                    sig = np.clip(self.sigma(s), -1.0, 1.0)
                    slope = (2.0 / math.pi) * self.dsigma(s) / np.sqrt(np.maximum(1 - sig * sig, 1e-300))
                    return s * self._theta(s) * np.sqrt(1.0 + slope * slope)

                for a, b in zip(points[:-1], points[1:]):
                    mid = np.array([0.5 * (a + b)])
                    if abs(float(self.sigma(mid)[0])) > 1.0:
                        continue
                    if self.w0 <= float(w(mid)[0]) <= self.w1:
                        total += _integrate_smoothed(integrand, a, b)
        return total

    def column_length(self, s):
        """L(s): length of {w ∈ [w₀, w₁] : sin(πw/2) ≥ σ(s)}."""
        sig = self.sigma(s)
        g = self.g(s)
        length = np.zeros_like(sig)
        for k in self.ks:
            lo = np.maximum(g + 4 * k, self.w0)
            hi = np.minimum(2 - g + 4 * k, self.w1)
            length += np.maximum(hi - lo, 0.0)
        length = np.where(sig <= -1.0, self.w1 - self.w0, length)
        return np.where(sig > 1.0, 0.0, length)

    def volume(self):
        points = self._breakpoints()
        return sum(_integrate_smoothed(lambda s: s * self._theta(s) * self.column_length(s), a, b)
                   for a, b in zip(points[:-1], points[1:]) if b > a)


def box_volume(box):
    box = np.asarray(box, dtype=np.float64)
    return float(np.prod(box[1] - box[0]))


def ideal_area(function, band, box):
    """Σ area of F = τ over the band ends the data cross (band: rqs.metrics.band.Band)."""
    return sum(level_area(function, tau, box) for tau in band.active_taus())


def ideal_volume(function, band, box):
    """Volume of the band's region {τ_low ≤ F ≤ τ_high} inside box."""
    low, high = band.region()
    upper = box_volume(box) if high is None else sublevel_volume(function, high, box)
    lower = 0.0 if low is None else sublevel_volume(function, low, box)
    return upper - lower


# ---------------------------------------------------------------------------
# Volume references: the ideal surface is the volume's own isosurface


def reference_mesh(volume, band):
    """The marching-cubes mesh of a reference volume on the band (reference units)."""
    low, high = band.region()
    data = volume_data(volume)
    finite = data[np.isfinite(data)] if data.dtype.kind == "f" else data
    lo = float(finite.min()) - 1.0 if low is None else low
    hi = float(finite.max()) + 1.0 if high is None else high
    return march(volume, lo, hi, normals=False)


def mesh_ideal_area(volume, band):
    return reference_mesh(volume, band).area()


def mesh_ideal_volume(volume, band):
    mesh = reference_mesh(volume, band)
    open_edges = mesh.boundary_edge_count()
    if open_edges:
        raise InputError(f"the isosurface of this reference volume is not closed inside its "
                         f"world ({open_edges} boundary edges): its enclosed volume is undefined")
    return mesh.enclosed_volume()
