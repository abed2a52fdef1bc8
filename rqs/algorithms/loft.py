"""Lofting control polygons between slices into bicubic patches (Sec. 3.4.2-3.4.3).

Given control polygons P^0 .. P^n (each K points, one per slice, in
corresponding order), the surface between slices j and j+1 is the
Catmull-Rom spline of definition 3.5 (Eq. 3.7-3.8) in v, applied to
whole B-spline curves in u.  Patch (i, j) has the geometry of Eq. 3.9:

    I_{i,j}(u, v) = sum_{n=-1..2} Phi_n(v) sum_{m=-1..2} Psi_m(u) P_{i+m, j+n}

with Psi the B-spline basis (Eq. 3.11), periodic in i (P_{-1} = P_{K-1},
P_K = P_0, P_{K+1} = P_1, the closed-curve conditions after Eq. 3.4), and
Phi the Catmull-Rom basis (Eq. 3.10) with the end conditions stated after
definition 3.5: P^{-1} = P^0 and P^{n+1} = P^n (the "bending free" ends).
The patch the end conditions would add beyond the last slice (from P^n to
P^{n+1} = P^n) has zero extent in v and is not made.

Patches are stored as rqs.objects.surface.SplineSurface expects:
patches[p, m, q] = P_{i+m-1, j+q-1}, m along u, q along v.
"""

import numpy as np


def loft_patches(controls):
    """Patches (K*n, 4, 4, 3) lofting control polygons controls (n+1, K, 3) between slices.

    Patch order: slice gap j outer, contour segment i inner (p = j*K + i).
    Fewer than two polygons give no patches.
    """
    controls = np.asarray(controls, dtype=np.float64)
    if controls.ndim != 3 or len(controls) < 2:
        return np.zeros((0, 4, 4, 3))
    count, k, _ = controls.shape
    gaps = count - 1
    # v indices j-1 .. j+2 with P^{-1} = P^0 and P^{n+1} = P^n.
    jv = np.clip(np.arange(gaps)[:, None] + np.arange(-1, 3)[None, :], 0, count - 1)  # (gaps, 4)
    iu = (np.arange(k)[:, None] + np.arange(-1, 3)[None, :]) % k  # (K, 4), periodic
    # patches[j, i, m, q] = controls[jv[j, q], iu[i, m]]
    patches = controls[jv[:, None, None, :], iu[None, :, :, None]]
    return patches.reshape(gaps * k, 4, 4, 3)
