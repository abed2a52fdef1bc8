"""Closed periodic uniform cubic B-splines through given points (Sec. 3.4.1).

A closed control polygon V_0..V_m defines the periodic uniform B-spline of
Eq. 3.3-3.4, segment i being

    P_i(U) = [U^3 U^2 U 1] B_bspline [V_{i-1} V_i V_{i+1} V_{i+2}]^T,

indices modulo m+1.  At U = 0 (Eq. 3.5)

    P_i(0) = (V_{i-1} + 4 V_i + V_{i+1}) / 6,

so asking the curve to pass through m+1 points P_i gives a cyclic
(circulant) linear system A V = P with A = circ(4/6, 1/6, 0, ..., 0, 1/6).
A circulant matrix is diagonalised by the discrete Fourier transform; its
eigenvalues are lambda_k = (4 + 2 cos(2 pi k / (m+1))) / 6 >= 1/3, never
zero, so the solve

    V = IFFT( FFT(P) / lambda )

is exact (to rounding) for every m+1 >= 3, not a least-squares fit.
"""

import numpy as np

from rqs.errors import InputError
from rqs.objects.surface import BSPLINE_BASIS


def fit_closed_bspline(points):
    """Control polygon V (K, d) whose closed B-spline passes through points (K, d) at U = 0."""
    points = np.asarray(points, dtype=np.float64)
    k = len(points)
    if k < 3:
        raise InputError("a closed B-spline needs at least 3 points")
    lam = (4.0 + 2.0 * np.cos(2.0 * np.pi * np.arange(k) / k)) / 6.0
    return np.real(np.fft.ifft(np.fft.fft(points, axis=0) / lam[:, None], axis=0))


def interpolation_residual(control, points):
    """max |(V_{i-1} + 4 V_i + V_{i+1}) / 6 - P_i|: how well Eq. 3.5 holds."""
    control = np.asarray(control, dtype=np.float64)
    fitted = (np.roll(control, 1, axis=0) + 4.0 * control + np.roll(control, -1, axis=0)) / 6.0
    return float(np.abs(fitted - np.asarray(points)).max())


def evaluate_closed_bspline(control, samples_per_segment=8):
    """Points on the closed B-spline of Eq. 3.3: samples_per_segment per segment, (K*s, d).

    Segment i is sampled at U = 0, 1/s, ..., (s-1)/s, so the first sample of
    each segment is the interpolated point P_i(0).
    """
    control = np.asarray(control, dtype=np.float64)
    k = len(control)
    u = np.arange(samples_per_segment) / samples_per_segment
    weights = np.stack([u**3, u**2, u, np.ones_like(u)], axis=1) @ BSPLINE_BASIS  # (s, 4)
    idx = (np.arange(k)[:, None] + np.arange(-1, 3)[None, :]) % k  # V_{i-1}..V_{i+2}
    geometry = control[idx]  # (K, 4, d)
    return np.einsum("sm,kmd->ksd", weights, geometry).reshape(-1, control.shape[1])
