"""Local Polynomial Method (LPM): frequency response, noise and coherence from the record DFT.

Pintelon, Schoukens, Vandersteen & Barbe, "Estimation of nonparametric noise and FRF
models for multivariable systems -- Part I: theory", MSSP 24 (2010) 573-595; Pintelon &
Schoukens, *System Identification: A Frequency Domain Approach*, 2nd ed. (2012), Ch. 7.

Each segment s (one sweep, L_s samples, mean removed) is transformed without a taper,
U_s(omega) = sum_n u[n] exp(-j omega n dt) / sqrt(L_s) (likewise Y_s), at the lines
omega_k + r d_s, d_s = 2 pi / (L_s dt), r = -n_s .. n_s, *centred on the grid point
omega_k* (exact transforms at those frequencies, not FFT bins). Over that band

    Y_s(omega_k + r d_s) = G(x) U_s(omega_k + r d_s) + T_s(x) + V_s(r),   x = r d_s / B_k

with G(x) = sum_p g_p x^p and T_s(x) = sum_p t_sp x^p polynomials of degree R (default
2): T_s is the transient (leakage) term of a non-periodic record, one per segment; G is
shared by the segments. Least squares gives G(omega_k) = g_0 and, from the residuals
with q = rows - (R + 1)(S + 1) degrees of freedom, the noise variance per line
sigma_V^2 = |e|^2 / q and var(g_0) = sigma_V^2 [(K^H K)^-1]_00.

The half-band is B_k = max(cell_k / 2, n_min max_s d_s): every line of the grid
point's log cell is used (as band averaging would), and at least n_min lines each side.

Random error and coherence (consistent with Bendat & Piersol's H1 formulas, so the rest
of fqcheck reads them unchanged):

    eps_r   = sqrt(var(g_0) / 2) / |g_0|              (circular complex error: std of |G|)
    gamma^2 = P / (P + sigma_V^2),  P = (|g_0|^2 - var(g_0)) mean |U|^2   (input-explained
              share of the output power, T excluded; the var term removes the upward bias
              E|g_0|^2 = |G|^2 + var(g_0) of the estimate)
    n_d     = 1 / (mean |U|^2 [(K^H K)^-1]_00)        (= number of lines without T)

so that eps_r = sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d)) holds exactly.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fqcheck.errors import DataError
from fqcheck.freqresp.estimate import random_error
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.spectra import _cells, dft


def _min_half_width(order: int, n_segments: int, min_dof: int) -> int:
    """Smallest n with S (2 n + 1) - (R + 1)(S + 1) >= min_dof."""
    params = (order + 1) * (n_segments + 1)
    return max(1, int(np.ceil(((params + min_dof) / n_segments - 1.0) / 2.0)))


def lpm(
    u: np.ndarray,
    y: np.ndarray,
    sample_rate_hz: float,
    omega: np.ndarray,
    *,
    segments: Sequence[tuple[int, int]] | None = None,
    order: int = 2,
    min_dof: int = 4,
    name: str = "",
    input: str = "u",
    output: str = "y",
) -> FrequencyResponse:
    """LPM estimate of ``y`` to ``u`` on ``omega`` (rad/s); see the module docstring.

    ``order`` is the polynomial degree R of G and of the transients; the narrowest band
    has enough lines for ``min_dof`` complex degrees of freedom of the noise estimate.
    """
    if sample_rate_hz <= 0 or not np.isfinite(sample_rate_hz):
        raise DataError(
            f"sample_rate_hz must be positive, got {sample_rate_hz}", key="sample_rate_hz"
        )
    if order < 0 or int(order) != order:
        raise DataError(f"order must be a non-negative integer, got {order}", key="order")
    if min_dof < 1:
        raise DataError(f"min_dof must be at least 1, got {min_dof}", key="min_dof")
    data = np.vstack([np.asarray(u, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()])
    if not np.all(np.isfinite(data)):
        raise DataError("channels contain NaN or infinite values", key="channels")
    omega = np.asarray(omega, dtype=float).ravel()
    if omega.size == 0 or np.any(omega <= 0) or np.any(np.diff(omega) <= 0):
        raise DataError("omega must be positive and strictly increasing", key="omega")
    n_total = data.shape[1]
    segs = [(0, n_total)] if segments is None else [(int(a), int(b)) for a, b in segments]
    dt = 1.0 / sample_rate_hz
    n_seg = len(segs)
    n_min = _min_half_width(order, n_seg, min_dof)
    for a, b in segs:
        if not 0 <= a < b <= n_total:
            raise DataError(f"segment [{a}, {b}) is outside the {n_total} samples", key="segments")
        if b - a < 4 * n_min + 2:
            raise DataError(f"segment [{a}, {b}) is too short for the LPM", key="segments")
    spacing = np.array([2.0 * np.pi / ((b - a) * dt) for a, b in segs])
    half = np.maximum(0.5 * _cells(omega), n_min * spacing.max())

    # lines of every grid point in every segment, one transform call per segment
    lines: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    for (a, b), d in zip(segs, spacing, strict=True):
        n_half = np.floor(half / d + 1e-9).astype(int)
        count = 2 * n_half + 1
        owner = np.repeat(np.arange(len(omega)), count)
        first = np.concatenate([[0], np.cumsum(count)[:-1]])
        r = np.arange(int(count.sum())) - first[owner] - n_half[owner]
        seg = data[:, a:b] - data[:, a:b].mean(axis=1, keepdims=True)
        X = dft(seg, dt, omega[owner] + r * d) / np.sqrt(b - a)
        lines.append((X[0], X[1], r * d, first))

    R1 = order + 1
    H = np.empty(len(omega), dtype=complex)
    g2 = np.empty(len(omega))
    n_d = np.empty(len(omega))
    dof = np.empty(len(omega), dtype=int)
    for k in range(len(omega)):
        rows_k, y_k, u_k = [], [], []
        for s, (U, Y, off, first) in enumerate(lines):
            m = int(np.floor(half[k] / spacing[s] + 1e-9)) * 2 + 1
            sl = slice(int(first[k]), int(first[k]) + m)
            xp = np.vander(off[sl] / half[k], R1, increasing=True)  # (m, R + 1)
            block = np.zeros((m, R1 * (n_seg + 1)), dtype=complex)
            block[:, :R1] = U[sl, None] * xp
            block[:, R1 * (s + 1) : R1 * (s + 2)] = xp
            rows_k.append(block)
            y_k.append(Y[sl])
            u_k.append(U[sl])
        K = np.vstack(rows_k)
        Yk = np.concatenate(y_k)
        uu = np.concatenate(u_k)
        # column scaling keeps K^H K well conditioned (|U| and 1 differ by orders)
        col = np.linalg.norm(K, axis=0)
        col[col == 0.0] = 1.0
        Q, Rm = np.linalg.qr(K / col)
        theta = np.linalg.solve(Rm, Q.conj().T @ Yk) / col
        e = Yk - K @ theta
        q = K.shape[0] - K.shape[1]
        sigma2 = float(np.vdot(e, e).real) / q
        rinv = np.linalg.solve(Rm, np.eye(Rm.shape[0]))
        c00 = float(np.sum(np.abs(rinv[0]) ** 2)) / col[0] ** 2  # [(K^H K)^-1]_00
        mean_uu = float(np.mean(np.abs(uu) ** 2))
        H[k] = theta[0]
        # |g_0|^2 - var(g_0): E|g_0|^2 = |G|^2 + var(g_0) would bias gamma^2 upwards
        power = max(abs(theta[0]) ** 2 - sigma2 * c00, 0.0) * mean_uu
        g2[k] = power / (power + sigma2) if power + sigma2 > 0 else 0.0
        n_d[k] = 1.0 / (mean_uu * c00) if mean_uu * c00 > 0 else 0.0
        dof[k] = q
    return FrequencyResponse(
        name=name,
        input=input,
        output=output,
        omega=omega,
        H=H,
        coherence=g2,
        random_error=random_error(g2, n_d),
        method={
            "estimator": "LPM",
            "order": order,
            "min_dof": min_dof,
            "segments": len(segs),
            "half_band_rad_s": half.tolist(),
            "dof": dof.tolist(),
            "n_d": n_d.tolist(),
        },
    )
