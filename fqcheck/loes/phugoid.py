"""Phugoid frequency and damping from a pull-and-release, in the time domain.

After the release (t' = t - t_release >= 0) the free response is fitted with

    y(t') = e^(-zeta omega t') [a cos(omega_d t') + b sin(omega_d t')] + b0 + b1 t',
    omega_d = omega sqrt(1 - zeta^2)

(amplitude A = sqrt(a^2 + b^2)), by least squares over (zeta, omega, a, b, b0, b1)
started from a grid over omega_d (the nonlinear parameters) with the linear ones
solved exactly at each grid point.  Standard errors: s^2 (J^T J)^-1 with
s^2 = RSS / (n - 6) (white residuals assumed; coloured noise makes them optimistic).
The seed identifies the phugoid this way and then fixes omega_ph, zeta_ph in the LOES.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from fqcheck.errors import FitError
from fqcheck.freqresp.blas import one_blas_thread


@dataclass(frozen=True)
class PhugoidResult:
    omega_ph: float  # rad/s (undamped natural frequency)
    zeta_ph: float
    omega_ph_stderr: float
    zeta_ph_stderr: float
    amplitude: float  # A of the oscillation, signal units
    trend: tuple[float, float]  # b0, b1 (signal units, per s)
    rms_residual: float
    n_points: int
    t_release: float
    converged: bool = True
    message: str = ""

    @property
    def period_s(self) -> float:
        """Damped period 2 pi / omega_d, s."""
        wd = self.omega_ph * np.sqrt(max(1.0 - self.zeta_ph**2, 0.0))
        return float(2 * np.pi / wd) if wd > 0 else float("inf")


def _basis(t: np.ndarray, zeta: float, omega: float) -> np.ndarray:
    wd = omega * np.sqrt(max(1.0 - zeta**2, 1e-12))
    e = np.exp(-zeta * omega * t)
    return np.column_stack([e * np.cos(wd * t), e * np.sin(wd * t), np.ones_like(t), t])


def _grid_start(t: np.ndarray, y: np.ndarray, wd_grid: np.ndarray) -> tuple[float, float]:
    """(zeta, omega) of the grid point (zeta in 0, 0.05, 0.15, 0.3; omega_d on ``wd_grid``)
    whose least-squares fit of the basis leaves the smallest residual sum of squares.

    Every grid point at once: with P the projection off the trend columns (1, t'), the
    RSS of the 4-column fit is |Py|^2 - r^T G^-1 r with G the 2x2 Gram matrix of the
    projected oscillation columns Pc, Ps and r = (Pc.Py, Ps.Py): the same minimum as
    one ``lstsq`` per point, in a few array operations. Only a start is wanted, so the
    record is thinned to about 2000 samples (over 20 per period at the grid's top
    frequency of 100 cycles per record); the fit that follows uses every sample."""
    stride = max(1, t.size // 2000)
    t, y = t[::stride], y[::stride]
    q, _ = np.linalg.qr(np.column_stack([np.ones_like(t), t]))
    y_p = y - q @ (q.T @ y)
    phase = np.outer(t, wd_grid)
    cos_wd, sin_wd = np.cos(phase), np.sin(phase)
    best = (np.inf, 0.0, 0.0)
    for zeta0 in (0.0, 0.05, 0.15, 0.3):
        om = wd_grid / np.sqrt(1 - zeta0**2)
        e = np.exp(-zeta0 * np.outer(t, om))
        c = e * cos_wd
        sn = e * sin_wd
        c -= q @ (q.T @ c)
        sn -= q @ (q.T @ sn)
        g11, g12, g22 = np.sum(c * c, 0), np.sum(c * sn, 0), np.sum(sn * sn, 0)
        r1, r2 = y_p @ c, y_p @ sn
        det = g11 * g22 - g12**2
        with np.errstate(divide="ignore", invalid="ignore"):
            explained = (g22 * r1**2 - 2 * g12 * r1 * r2 + g11 * r2**2) / det
        rss = np.where(det > 1e-12 * g11 * g22, y_p @ y_p - explained, np.inf)
        k = int(np.argmin(rss))
        if rss[k] < best[0]:
            best = (float(rss[k]), zeta0, float(om[k]))
    return best[1], best[2]


def fit_phugoid(time_s: np.ndarray, signal: np.ndarray, t_release: float,
                t_end: float | None = None) -> PhugoidResult:
    """Fit the damped oscillation plus linear trend to ``signal`` after ``t_release``
    (BLAS on one thread, ``freqresp.blas``: the same numbers on any machine)."""
    with one_blas_thread():
        return _fit_phugoid(time_s, signal, t_release, t_end)


def _fit_phugoid(time_s: np.ndarray, signal: np.ndarray, t_release: float,
                 t_end: float | None) -> PhugoidResult:
    t_all = np.asarray(time_s, float)
    y_all = np.asarray(signal, float)
    if t_all.shape != y_all.shape or t_all.ndim != 1:
        raise FitError("time_s and signal must be 1-D arrays of one length", key="signal")
    end = t_all[-1] if t_end is None else float(t_end)
    sel = (t_all >= t_release) & (t_all <= end) & np.isfinite(y_all)
    t, y = t_all[sel] - t_release, y_all[sel]
    if t.size < 20:
        raise FitError(f"only {t.size} samples between t_release = {t_release:g} s and "
                       f"{end:g} s; need at least 20", key="t_release")
    span = t[-1] - t[0]
    if span <= 0:
        raise FitError("the record after the release has no duration", key="t_release")
    dt = float(np.median(np.diff(t)))
    # Grid: from one cycle per record to ten samples per cycle, log-spaced.
    wd_grid = np.geomspace(2 * np.pi / span, min(np.pi / (5 * dt), 200 * np.pi / span), 300)
    zeta0, om0 = _grid_start(t, y, wd_grid)
    coef0, *_ = np.linalg.lstsq(_basis(t, zeta0, om0), y, rcond=None)

    def resid(p: np.ndarray) -> np.ndarray:
        return np.asarray(_basis(t, p[0], p[1]) @ p[2:] - y)

    p0 = np.concatenate([[zeta0, om0], coef0])
    lb = np.array([-0.9, om0 / 3, -np.inf, -np.inf, -np.inf, -np.inf])
    ub = np.array([0.95, om0 * 3, np.inf, np.inf, np.inf, np.inf])
    try:
        res = least_squares(resid, p0, bounds=(lb, ub), x_scale="jac", method="trf")
    except (ValueError, np.linalg.LinAlgError) as e:
        return PhugoidResult(om0, zeta0, np.nan, np.nan, float(np.hypot(*coef0[:2])),
                             (float(coef0[2]), float(coef0[3])), np.nan, int(t.size),
                             float(t_release), False, f"least_squares failed: {e}")
    n, k = t.size, len(res.x)
    rss = float(res.fun @ res.fun)
    try:
        cov = np.linalg.inv(res.jac.T @ res.jac) * rss / (n - k)
        se = np.sqrt(np.diag(cov))
    except np.linalg.LinAlgError:
        se = np.full(k, np.nan)
    z, w, a, b, b0, b1 = res.x
    return PhugoidResult(
        omega_ph=float(w), zeta_ph=float(z), omega_ph_stderr=float(se[1]),
        zeta_ph_stderr=float(se[0]), amplitude=float(np.hypot(a, b)),
        trend=(float(b0), float(b1)), rms_residual=float(np.sqrt(rss / n)), n_points=int(n),
        t_release=float(t_release), converged=bool(res.status > 0), message=str(res.message),
    )
