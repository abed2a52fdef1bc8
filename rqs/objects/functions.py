"""Analytic function objects (Appendix A.1, Appendix C.2.1, design note 9).

Each function F: R³ → R has an isosurface F = τ; the dissertation's surfaces
are the τ = 0 ones.  Arrays of points are (N, 3) float64 and every method is
vectorised, so modules can evaluate millions of points at once:

    value(p) -> (N,)          F(p)
    gradient(p) -> (N, 3)     ∇F(p)
    distance(p, tau) -> (N,)  unsigned distance from p to the isosurface F = τ
    world -> (2, 3)           the domain box (min row, max row)
    min(), max()              extremes of F over the world box (exact)
    area()                    area of the τ = 0 surface (App. A closed forms)

Functions:

    Sphere        F = (x−a)² + (y−b)² + (z−c)² − r²                      (App. A.1)
    Cylinder      F = (x−a)² + (y−b)² − r²                               (App. A.1)
    Hyperboloid   F = (x−a)² + (y−b)² − (r(z−c)/h)²                      (App. A.1)
    Torus         F = (√((x−a)² + (y−b)²) − R)² + (z−c)² − r²            (beyond App. A)
    MarschnerLobb F = (1 − sin(πz/2) + α(1 + cos(2π f_M cos(πρ/2)))) / (2(1 + α)),
                  ρ = √(x² + y²), coordinates relative to the reference point
                  (Marschner and Lobb 1994; α = 0.25, f_M = 6 on [−1, 1]³)

Every function here is a sum of a term in ρ (or x, y) and a term in z, and
each term's range over an interval is known in closed form, so min and max
over the world box are exact (no sampling).
"""

import math

import numpy as np

from rqs.errors import InputError
from rqs.objects.arguments import triple
from rqs.objects.base import RQSObject, number_text, points_text

DEFAULT_WORLD = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))


def as_points(p):
    """Any array of points (last axis x, y, z) as a contiguous (N, 3) float64 array;
    anything else is an InputError, never a silent reshape of other numbers."""
    try:
        a = np.ascontiguousarray(p, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"points must be numbers, an (N, 3) array of x, y, z, not {p!r:.60}") from None
    if a.ndim == 0 or a.shape[-1] != 3:
        raise InputError(f"points must be an (N, 3) array of x, y, z, not one of shape {a.shape}")
    return a.reshape(-1, 3)


# ---------------------------------------------------------------- interval helpers

def square_range(lo, hi, c):
    """Range of (t − c)² for t in [lo, hi]."""
    near = min(max(c, lo), hi) - c
    far = max(abs(lo - c), abs(hi - c))
    return near * near, far * far


def radial_square_range(world, a, b):
    """Range of ρ² = (x−a)² + (y−b)² over the box's xy rectangle (connected, so all between)."""
    (x0, y0, _), (x1, y1, _) = world
    nx, fx = square_range(x0, x1, a)
    ny, fy = square_range(y0, y1, b)
    return nx + ny, fx + fy


def radial_range(world, a, b):
    """Range of ρ = √((x−a)² + (y−b)²) over the box's xy rectangle."""
    lo, hi = radial_square_range(world, a, b)
    return math.sqrt(lo), math.sqrt(hi)


def cos_range(lo, hi):
    """Range of cos(θ) for θ in [lo, hi] (exact: extremes at multiples of π or the ends)."""
    values = [math.cos(lo), math.cos(hi)]
    k = math.ceil(lo / math.pi)
    if k * math.pi <= hi:
        values.append(1.0 if k % 2 == 0 else -1.0)
        if (k + 1) * math.pi <= hi:
            values.append(1.0 if (k + 1) % 2 == 0 else -1.0)
    return min(values), max(values)


def _axis_terms(xs, ys, zs, a, b, c):
    """x − a, y − b, z − c shaped to broadcast over a [z, y, x] grid."""
    return (np.asarray(xs, dtype=np.float64)[None, None, :] - a,
            np.asarray(ys, dtype=np.float64)[None, :, None] - b,
            np.asarray(zs, dtype=np.float64)[:, None, None] - c)


# ---------------------------------------------------------------- base class

class Function(RQSObject):
    """Base of the analytic functions.

    `defaults` names each parameter, in the order the shell lists its options,
    with its default.  `params` holds the current values; `configure` changes
    them atomically (validate first, then commit).
    """

    kind = "function"
    default_tau = 0.0  # the isovalue `distance` uses when none is given (App. A: τ = 0)
    defaults = {}

    def __init__(self, **params):
        merged = dict(self.defaults)
        merged.update(params)
        self.params = self.validated(merged)

    # -- parameters

    def validated(self, params):
        """Check and normalise a full parameter dict; raise InputError if unusable."""
        unknown = set(params) - set(self.defaults)
        if unknown:
            raise InputError(f"{self.name} has no parameter {', '.join(sorted(unknown))}: "
                             f"its parameters are {', '.join(self.defaults)}")
        out = dict(params)
        for name in ("radius", "height", "tube"):
            if name in out:
                out[name] = _number(out[name], f"{self.name} {name}")
                if not math.isfinite(out[name]) or out[name] < 0:
                    raise InputError(f"{self.name} {name} must be a finite number >= 0, "
                                     f"not {number_text(out[name])}")
        if "point" in out:
            out["point"] = _triple(out["point"], f"{self.name} point")
        try:
            world = np.asarray(out["world"], dtype=np.float64)
        except (TypeError, ValueError):
            world = np.empty(0)
        if world.shape != (2, 3):
            raise InputError(f"{self.name} world must be two points (min, max) of x, y, z, "
                             f"not an array of shape {world.shape}")
        lo, hi = (tuple(float(c) for c in p) for p in world)
        if not all(math.isfinite(c) for c in lo + hi) or not all(l < h for l, h in zip(lo, hi)):
            raise InputError(f"{self.name} world must have min < max on every axis, not "
                             f"{points_text(lo, hi)}")
        out["world"] = (lo, hi)
        return out

    def configure(self, **params):
        merged = dict(self.params)
        merged.update(params)
        self.params = self.validated(merged)

    @property
    def world(self):
        return np.array(self.params["world"], dtype=np.float64)

    @property
    def center(self):
        return np.array(self.params.get("point", (0.0, 0.0, 0.0)), dtype=np.float64)

    def grid_value(self, xs, ys, zs):
        """F on the grid xs × ys × zs as an array [z, y, x] (a fast path for sampling).

        Subclasses compute it by broadcasting their separable terms; this
        generic version evaluates `value` on the grid's points.
        """
        Z, Y, X = np.meshgrid(zs, ys, xs, indexing="ij")
        pts = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
        return self.value(pts).reshape(len(zs), len(ys), len(xs))

    def min(self):
        """The least value of F over the world box (exact: each class's `_extreme(0)`)."""
        return self._extreme(0)

    def max(self):
        """The greatest value of F over the world box (`_extreme(1)`)."""
        return self._extreme(1)

    def range(self):
        return self.min(), self.max()

    def area(self):
        raise InputError(f"the {self.name} function has no closed-form surface area")

    def __getstate__(self):
        # The distance cache (a KD-tree over surface samples) is rebuilt on demand.
        state = dict(self.__dict__)
        state.pop("_sample_cache", None)
        return state

    def __repr__(self):
        args = ", ".join(f"{k}={v!r}" for k, v in self.params.items())
        return f"{type(self).__name__}({args})"


def _number(value, what):
    """`value` as a float, or an InputError naming `what` (a text, None, a list...)."""
    try:
        return float(value)
    except (TypeError, ValueError):
        raise InputError(f"{what} must be a number, not {value!r}") from None


def _triple(value, what):
    """Three finite coordinates (x, y, z) as floats."""
    return tuple(float(c) for c in triple(value, what))


class Sphere(Function):
    """F = (x−a)² + (y−b)² + (z−c)² − r² (App. A.1).  F = τ is the sphere of radius √(r² + τ)."""

    name = "sphere"
    defaults = {"radius": 1.0, "point": (0.0, 0.0, 0.0), "world": DEFAULT_WORLD}

    def grid_value(self, xs, ys, zs):
        a, b, c = self.params["point"]
        dx, dy, dz = _axis_terms(xs, ys, zs, a, b, c)
        return dx * dx + dy * dy + dz * dz - self.params["radius"] ** 2

    def value(self, p):
        d = as_points(p) - self.center
        return np.einsum("ij,ij->i", d, d) - self.params["radius"] ** 2

    def gradient(self, p):
        return 2.0 * (as_points(p) - self.center)

    def level_radius(self, tau):
        """Radius of the isosurface F = τ; NaN when it is empty (r² + τ < 0)."""
        s = self.params["radius"] ** 2 + tau
        return math.sqrt(s) if s >= 0 else math.nan

    def distance(self, p, tau=0.0):
        """D = |‖p − c‖ − √(r² + τ)| (App. A.1, Fig. A.1); inf where the level set is empty."""
        s = self.level_radius(tau)
        d = np.linalg.norm(as_points(p) - self.center, axis=1)
        return np.full(len(d), math.inf) if s != s else np.abs(d - s)

    def _extreme(self, which):
        (lo, hi) = self.params["world"]
        c = self.params["point"]
        total = sum(square_range(lo[i], hi[i], c[i])[which] for i in range(3))
        return total - self.params["radius"] ** 2

    def area(self):
        """4πr² (App. A.1)."""
        return 4.0 * math.pi * self.params["radius"] ** 2


class Cylinder(Function):
    """F = (x−a)² + (y−b)² − r² (App. A.1), the axis parallel to z; the z of -point is ignored."""

    name = "cylinder"
    defaults = Sphere.defaults

    def grid_value(self, xs, ys, zs):
        a, b, c = self.params["point"]
        dx, dy, dz = _axis_terms(xs, ys, zs, a, b, c)
        plane = dx * dx + dy * dy - self.params["radius"] ** 2
        return np.broadcast_to(plane, (len(zs), len(ys), len(xs))).copy()

    def value(self, p):
        d = as_points(p)[:, :2] - self.center[:2]
        return np.einsum("ij,ij->i", d, d) - self.params["radius"] ** 2

    def gradient(self, p):
        g = 2.0 * (as_points(p) - self.center)
        g[:, 2] = 0.0
        return g

    def distance(self, p, tau=0.0):
        """D = |√((x−a)² + (y−b)²) − √(r² + τ)| (App. A.1, Fig. A.2)."""
        s = self.params["radius"] ** 2 + tau
        d = np.linalg.norm(as_points(p)[:, :2] - self.center[:2], axis=1)
        return np.full(len(d), math.inf) if s < 0 else np.abs(d - math.sqrt(s))

    def _extreme(self, which):
        a, b, _ = self.params["point"]
        rho2 = radial_square_range(self.params["world"], a, b)[which]
        return rho2 - self.params["radius"] ** 2

    def height(self):
        """The cylinder's height: the world box's z extent (design note 9)."""
        lo, hi = self.params["world"]
        return hi[2] - lo[2]

    def area(self):
        """2πrh with h the world's z extent (App. A.1, design note 9)."""
        return 2.0 * math.pi * self.params["radius"] * self.height()


class Hyperboloid(Function):
    """F = (x−a)² + (y−b)² − (r(z−c)/h)² (App. A.1).

    τ < 0: two sheets; τ = 0: the double cone with apex (a, b, c) and radius r
    at z = c ± h; τ > 0: one sheet.
    """

    name = "hyperboloid"
    defaults = {"radius": 1.0, "point": (0.0, 0.0, 0.0), "height": 1.0, "world": DEFAULT_WORLD}

    def validated(self, params):
        for name in ("radius", "height"):  # F divides by h, and r = 0 has no cone
            value = _number(params[name], f"hyperboloid {name}")
            if not (math.isfinite(value) and value > 0):
                raise InputError(f"hyperboloid radius and height must both be finite numbers "
                                 f"> 0, not {name} {number_text(value)}")
        return super().validated(params)

    @property
    def slope(self):
        """k = r/h, so F = ρ² − k²(z − c)²."""
        return self.params["radius"] / self.params["height"]

    def grid_value(self, xs, ys, zs):
        a, b, c = self.params["point"]
        dx, dy, dz = _axis_terms(xs, ys, zs, a, b, c)
        k = self.slope
        return dx * dx + dy * dy - (k * dz) ** 2

    def value(self, p):
        d = as_points(p) - self.center
        k = self.slope
        return d[:, 0] ** 2 + d[:, 1] ** 2 - (k * d[:, 2]) ** 2

    def gradient(self, p):
        g = 2.0 * (as_points(p) - self.center)
        g[:, 2] *= -self.slope ** 2
        return g

    def distance(self, p, tau=0.0):
        """Distance to F = τ in the meridian plane (ρ, w = z − c), where F = τ is ρ² − k²w² = τ.

        τ = 0: the cone's closed form of App. A.1, min(|−hρ + rw|, |hρ + rw|)/√(h² + r²).
        Otherwise the closest point (ρ', w') satisfies the Lagrange conditions
        ρ' = ρ/(1 − μ), w' = w/(1 + μk²); on μ ∈ (−1/k², 1) the constraint
        g(μ) = ρ²/(1−μ)² − k²w²/(1+μk²)² − τ is strictly increasing, so its one
        root there (found by bisection to machine precision) is the closest point
        in the same quadrant, which is where the closest point lies by symmetry.
        The point is then put exactly on the curve from whichever coordinate is
        well conditioned, so the distance is accurate to about 1e-12.
        """
        d = as_points(p) - self.center
        rho = np.hypot(d[:, 0], d[:, 1])
        w = d[:, 2]
        r, h = self.params["radius"], self.params["height"]
        if tau == 0.0:
            norm = math.hypot(h, r)
            return np.minimum(np.abs(-h * rho + r * w), np.abs(h * rho + r * w)) / norm
        return hyperbola_distance(rho, w, self.slope, tau)

    def _extreme(self, which):
        a, b, c = self.params["point"]
        (lo, hi) = self.params["world"]
        rho2 = radial_square_range(self.params["world"], a, b)
        zz = square_range(lo[2], hi[2], c)
        k2 = self.slope ** 2
        # min F = min ρ² − k² max (z−c)²; max F = max ρ² − k² min (z−c)².
        return rho2[which] - k2 * zz[1 - which]

    def area(self):
        """2πr√(r² + h²): the double cone between z = c − h and z = c + h (App. A.1)."""
        r, h = self.params["radius"], self.params["height"]
        return 2.0 * math.pi * r * math.hypot(r, h)


def hyperbola_distance(rho, w, k, tau, iterations=200):
    """Distance from (ρ ≥ 0, w) to the curve ρ'² − k²w'² = τ (τ ≠ 0), vectorised.

    See Hyperboloid.distance for the method.
    """
    rho = np.asarray(rho, dtype=np.float64)
    w = np.asarray(w, dtype=np.float64)
    k2 = k * k
    lo = np.full(rho.shape, -1.0 / k2)
    hi = np.ones(rho.shape)
    P2, W2 = rho * rho, k2 * w * w
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            g = P2 / (1.0 - mid) ** 2 - W2 / (1.0 + mid * k2) ** 2 - tau
            up = g < 0
            # g is increasing: a negative value means the root is above mid.
            lo = np.where(up, mid, lo)
            hi = np.where(up, hi, mid)
            if np.all(hi - lo <= 4e-16 * np.maximum(1.0, np.abs(lo))):
                break
        mu = 0.5 * (lo + hi)
        sign = np.where(w < 0, -1.0, 1.0)
        # Candidate A: w' from the Lagrange condition, ρ' from the curve.
        wa = w / (1.0 + mu * k2)
        ra2 = tau + k2 * wa * wa
        ra = np.sqrt(np.where(ra2 >= 0, ra2, np.nan))
        da = np.hypot(ra - rho, wa - w)
        # Candidate B: ρ' from the Lagrange condition, w' from the curve.
        rb = rho / (1.0 - mu)
        wb2 = (rb * rb - tau) / k2
        wb = sign * np.sqrt(np.where(wb2 >= 0, wb2, np.nan))
        db = np.hypot(rb - rho, wb - w)
    da = np.where(np.isfinite(da), da, np.inf)
    db = np.where(np.isfinite(db), db, np.inf)
    return np.minimum(da, db)


class Torus(Function):
    """F = (√((x−a)² + (y−b)²) − R)² + (z−c)² − r², axis parallel to z.

    -radius is R (centre of the tube to the axis), -tube is r (the tube's
    radius).  F = τ is the torus of tube radius √(r² + τ); its distance is
    exact while that radius is below R (a ring torus).
    """

    name = "torus"
    defaults = {"radius": 0.6, "tube": 0.3, "point": (0.0, 0.0, 0.0), "world": DEFAULT_WORLD}

    def _parts(self, p):
        d = as_points(p) - self.center
        rho = np.hypot(d[:, 0], d[:, 1])
        return d, rho

    def grid_value(self, xs, ys, zs):
        a, b, c = self.params["point"]
        dx, dy, dz = _axis_terms(xs, ys, zs, a, b, c)
        rho = np.hypot(dx, dy)
        return (rho - self.params["radius"]) ** 2 + dz * dz - self.params["tube"] ** 2

    def value(self, p):
        d, rho = self._parts(p)
        return (rho - self.params["radius"]) ** 2 + d[:, 2] ** 2 - self.params["tube"] ** 2

    def gradient(self, p):
        d, rho = self._parts(p)
        R = self.params["radius"]
        # ∂/∂x (ρ − R)² = 2(ρ − R)(x − a)/ρ; on the axis (ρ = 0) take the limit along x.
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = np.where(rho > 0, 2.0 * (rho - R) / rho, 0.0)
        g = np.empty_like(d)
        g[:, 0] = scale * d[:, 0]
        g[:, 1] = scale * d[:, 1]
        g[:, 2] = 2.0 * d[:, 2]
        return g

    def distance(self, p, tau=0.0):
        """D = |√((ρ − R)² + (z − c)²) − √(r² + τ)|: distance to the core circle minus the tube."""
        d, rho = self._parts(p)
        s = self.params["tube"] ** 2 + tau
        core = np.hypot(rho - self.params["radius"], d[:, 2])
        return np.full(len(core), math.inf) if s < 0 else np.abs(core - math.sqrt(s))

    def _extreme(self, which):
        a, b, c = self.params["point"]
        (lo, hi) = self.params["world"]
        R = self.params["radius"]
        r0, r1 = radial_range(self.params["world"], a, b)
        ends = ((r0 - R) ** 2, (r1 - R) ** 2)
        rr = (0.0 if r0 <= R <= r1 else min(ends), max(ends))
        zz = square_range(lo[2], hi[2], c)
        return rr[which] + zz[which] - self.params["tube"] ** 2

    def area(self):
        """4π²Rr (Pappus)."""
        return 4.0 * math.pi ** 2 * self.params["radius"] * self.params["tube"]


class MarschnerLobb(Function):
    """The Marschner–Lobb test signal (Marschner and Lobb 1994), values in [0, 1].

    F = (1 − sin(πz/2) + α(1 + ρ_r(√(x² + y²)))) / (2(1 + α)),
    ρ_r(s) = cos(2π f_M cos(πs/2)), coordinates relative to -point.
    The usual isovalue is τ = 0.5.  Its isosurface has no closed-form area.
    """

    name = "marschner-lobb"
    defaults = {"alpha": 0.25, "fm": 6.0, "point": (0.0, 0.0, 0.0), "world": DEFAULT_WORLD}

    def validated(self, params):
        out = super().validated(params)
        out["alpha"] = _number(out["alpha"], "marschner-lobb alpha")
        out["fm"] = _number(out["fm"], "marschner-lobb fm")
        if not (math.isfinite(out["alpha"]) and out["alpha"] > -1):
            raise InputError(f"marschner-lobb alpha must be a finite number > -1, "
                             f"not {number_text(out['alpha'])}")
        if not math.isfinite(out["fm"]):
            raise InputError(f"marschner-lobb fm must be a finite number, "
                             f"not {number_text(out['fm'])}")
        return out

    def grid_value(self, xs, ys, zs):
        a, b, c = self.params["point"]
        dx, dy, dz = _axis_terms(xs, ys, zs, a, b, c)
        al, fm = self.params["alpha"], self.params["fm"]
        rho_r = np.cos(2.0 * math.pi * fm * np.cos(0.5 * math.pi * np.hypot(dx, dy)))
        return (1.0 - np.sin(0.5 * math.pi * dz) + al * (1.0 + rho_r)) / (2.0 * (1.0 + al))

    def value(self, p):
        d = as_points(p) - self.center
        a, fm = self.params["alpha"], self.params["fm"]
        s = np.hypot(d[:, 0], d[:, 1])
        rho_r = np.cos(2.0 * math.pi * fm * np.cos(0.5 * math.pi * s))
        return (1.0 - np.sin(0.5 * math.pi * d[:, 2]) + a * (1.0 + rho_r)) / (2.0 * (1.0 + a))

    def gradient(self, p):
        d = as_points(p) - self.center
        a, fm = self.params["alpha"], self.params["fm"]
        s = np.hypot(d[:, 0], d[:, 1])
        inner = 2.0 * math.pi * fm * np.cos(0.5 * math.pi * s)
        # d ρ_r/ds = sin(inner) · 2π f_M · sin(πs/2) · π/2
        drho = np.sin(inner) * 2.0 * math.pi * fm * np.sin(0.5 * math.pi * s) * 0.5 * math.pi
        k = a / (2.0 * (1.0 + a))
        with np.errstate(invalid="ignore", divide="ignore"):
            radial = np.where(s > 0, k * drho / s, 0.0)
        g = np.empty_like(d)
        g[:, 0] = radial * d[:, 0]
        g[:, 1] = radial * d[:, 1]
        g[:, 2] = -0.5 * math.pi * np.cos(0.5 * math.pi * d[:, 2]) / (2.0 * (1.0 + a))
        return g

    def _extreme(self, which):
        a, fm = self.params["alpha"], self.params["fm"]
        px, py, pz = self.params["point"]
        (lo, hi) = self.params["world"]
        s0, s1 = radial_range(self.params["world"], px, py)
        t = cos_range(0.5 * math.pi * s0, 0.5 * math.pi * s1)            # cos(πs/2)
        u = 2.0 * math.pi * fm
        rho = cos_range(*sorted((u * t[0], u * t[1])))                     # ρ_r
        # sin θ = cos(θ − π/2) over θ = π(z − c)/2.
        sz = cos_range(0.5 * math.pi * (lo[2] - pz) - 0.5 * math.pi,
                       0.5 * math.pi * (hi[2] - pz) - 0.5 * math.pi)
        scale = 2.0 * (1.0 + a)
        if which == 0:
            return (1.0 - sz[1] + a * (1.0 + (rho[0] if a >= 0 else rho[1]))) / scale
        return (1.0 - sz[0] + a * (1.0 + (rho[1] if a >= 0 else rho[0]))) / scale

    default_tau = 0.5

    def distance(self, p, tau=0.0, iterations=50):
        """Distance to the part of F = τ inside the world box, numerically.

        No closed form exists.  A dense set of points on the isosurface is made
        once per (parameters, τ): F is sampled on a 129³ grid over the world,
        every grid edge that crosses τ gives a point by linear interpolation,
        and two Newton steps q ← q − (F(q) − τ)∇F/|∇F|² put it on the surface.
        Each query starts from its nearest such point (a KD-tree) and is refined
        by Hartmann's foot-point iteration: a tangential step to the projection
        of p on the tangent plane at q, then Newton steps back onto the
        surface, until p − q is parallel to the normal (to 1e-10).  The start
        is within about one grid spacing of the global closest point, so the
        refinement finds it unless two sheets are that close; the result is
        documented as accurate to 1e-10 where the iteration converges.
        Points with no isosurface in the box give inf.
        """
        p = as_points(p)
        samples, tree = self._surface_samples(tau)
        if tree is None:
            return np.full(len(p), math.inf)
        _, nearest = tree.query(p)
        q = samples[nearest].copy()
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            for _ in range(iterations):
                g = self.gradient(q)
                n = g / np.linalg.norm(g, axis=1)[:, None]
                v = p - q
                step = v - np.einsum("ij,ij->i", v, n)[:, None] * n
                # A tangent step never longer than the sample spacing keeps q on its sheet.
                length = np.linalg.norm(step, axis=1)
                step *= np.minimum(1.0, self._spacing / np.maximum(length, 1e-300))[:, None]
                q = self._newton(q + step, tau, 3)
                if np.nanmax(length, initial=0.0) < 1e-10:
                    break
            better = np.linalg.norm(p - q, axis=1)
        start = np.linalg.norm(p - samples[nearest], axis=1)
        # Keep the refined point only where it is a real improvement on the start.
        return np.where(np.isfinite(better) & (better <= start + 1e-12), better, start)

    def _newton(self, q, tau, steps):
        for _ in range(steps):
            g = self.gradient(q)
            q = q - ((self.value(q) - tau) / np.einsum("ij,ij->i", g, g))[:, None] * g
        return q

    def _surface_samples(self, tau, n=129):
        key = (tuple(sorted(self.params.items())), float(tau))
        cache = getattr(self, "_sample_cache", None)
        if cache is not None and cache[0] == key:
            return cache[1], cache[2]
        from scipy.spatial import cKDTree

        lo, hi = self.world
        axes = [np.linspace(lo[a], hi[a], n) for a in range(3)]
        self._spacing = float(max((hi - lo) / (n - 1)))
        Z, Y, X = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
        grid = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
        f = self.value(grid).reshape(n, n, n) - tau
        pts = []
        coords = grid.reshape(n, n, n, 3)
        for axis in range(3):
            a = [slice(None)] * 3
            b = [slice(None)] * 3
            a[axis], b[axis] = slice(0, -1), slice(1, None)
            fa, fb = f[tuple(a)], f[tuple(b)]
            cross = (fa <= 0) != (fb <= 0)
            t = (fa[cross] / (fa[cross] - fb[cross]))[:, None]
            pa, pb = coords[tuple(a)][cross], coords[tuple(b)][cross]
            pts.append(pa + t * (pb - pa))
        samples = np.concatenate(pts)
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            samples = self._newton(samples, tau, 2)
        samples = samples[np.all(np.isfinite(samples), axis=1)]
        tree = cKDTree(samples) if len(samples) else None
        self._sample_cache = (key, samples, tree)
        return samples, tree



# ---------------------------------------------------------------- the Python API's constructors

def sphere(radius=1.0, point=(0.0, 0.0, 0.0), world=DEFAULT_WORLD):
    """The sphere function F(x, y, z) = (x−a)² + (y−b)² + (z−c)² − r² (App. A.1).

    Parameters
    ----------
    radius : float
        r ≥ 0, in world units; F = 0 is the sphere of that radius, area 4πr².
    point : (a, b, c)
        The centre, in world coordinates x, y, z.
    world : ((xmin, ymin, zmin), (xmax, ymax, zmax))
        The domain box: where volumes sample F by default, and where min/max hold.

    Returns
    -------
    Sphere
        ``value(p)``, ``gradient(p)``, ``distance(p, tau)`` on (N, 3) points,
        ``min()``, ``max()``, ``area()``; as the shell's ``fsphere``.
    """
    return Sphere(radius=radius, point=point, world=world)


def cylinder(radius=1.0, point=(0.0, 0.0, 0.0), world=DEFAULT_WORLD):
    """The cylinder function F = (x−a)² + (y−b)² − r², axis parallel to z (App. A.1).

    The z of `point` is ignored; the area 2πrh takes h from the world box's z
    extent (design note 9).  Parameters as :func:`sphere`; as ``fcylinder``.
    """
    return Cylinder(radius=radius, point=point, world=world)


def hyperboloid(radius=1.0, height=1.0, point=(0.0, 0.0, 0.0), world=DEFAULT_WORLD):
    """The hyperboloid function F = (x−a)² + (y−b)² − (r(z−c)/h)² (App. A.1).

    F = 0 is the double cone with apex `point` and radius r at z = c ± h;
    r and h must be > 0.  Other parameters as :func:`sphere`; as ``hyperboloid``.
    """
    return Hyperboloid(radius=radius, height=height, point=point, world=world)


def torus(radius=0.6, tube=0.3, point=(0.0, 0.0, 0.0), world=DEFAULT_WORLD):
    """The torus function F = (√((x−a)² + (y−b)²) − R)² + (z−c)² − r², axis parallel to z.

    `radius` is R (tube centre to axis), `tube` is r; area 4π²Rr.  As ``ftorus``.
    """
    return Torus(radius=radius, tube=tube, point=point, world=world)


def marschner_lobb(alpha=0.25, fm=6.0, point=(0.0, 0.0, 0.0), world=DEFAULT_WORLD):
    """The Marschner–Lobb test signal, values in [0, 1]; the usual isovalue is 0.5.

    F = (1 − sin(πz/2) + α(1 + cos(2π f_M cos(πρ/2)))) / (2(1 + α)), ρ = √(x² + y²),
    coordinates relative to `point`.  As ``fmarschnerlobb``.
    """
    return MarschnerLobb(alpha=alpha, fm=fm, point=point, world=world)
