"""Phugoid frequency and damping from a pull-and-release, in the time domain.

After the release (t' = t - t_release >= 0) the free response is fitted with

    y(t') = e^(-zeta omega t') [a cos(omega_d t') + b sin(omega_d t')] + b0 + b1 t',
    omega_d = omega sqrt(1 - zeta^2)

(amplitude A = sqrt(a^2 + b^2)), by least squares over (zeta, omega, a, b, b0, b1)
started from a grid over omega_d (the nonlinear parameters) with the linear ones
solved exactly at each grid point.  Standard errors: the sandwich with a modelled noise
covariance (``coloured_covariance``): the residual after a release is correlated over
seconds (turbulence, the short period), where s^2 (J^T J)^-1 with white residuals
assumed was 12-18x too small (``benchmarks/phugoid_coverage.py``).
The seed identifies the phugoid this way and then fixes omega_ph, zeta_ph in the LOES.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats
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
    #: False where the noise model's correction did not settle: the errors are cautious
    errors_settled: bool = True

    @property
    def period_s(self) -> float:
        """Damped period 2 pi / omega_d, s."""
        wd = self.omega_ph * np.sqrt(max(1.0 - self.zeta_ph**2, 0.0))
        return float(2 * np.pi / wd) if wd > 0 else float("inf")


def _basis(t: np.ndarray, zeta: float, omega: float) -> np.ndarray:
    wd = omega * np.sqrt(max(1.0 - zeta**2, 1e-12))
    e = np.exp(-zeta * omega * t)
    return np.column_stack([e * np.cos(wd * t), e * np.sin(wd * t), np.ones_like(t), t])


def coloured_covariance(jac: np.ndarray, resid: np.ndarray, block: int
                        ) -> tuple[np.ndarray, bool]:
    """Covariance of a least-squares estimate whose noise is serially correlated.

    cov = A^-1 J^T Sigma J A^-1 with A = J^T J and Sigma the noise covariance. The noise is
    modelled, not read off the residual's products with J (those vanish at the optimum,
    J^T r = 0, so any lag window of them is biased low: 1.4-1.7x in
    ``benchmarks/phugoid_coverage.py``). The record is cut into blocks of ``block``
    samples, short against the regressors' period, so that J^T e = sum_b d J_b e_b with
    J_b, e_b block means; an AR(p) model of the residual's block means (Yule-Walker,
    Levinson-Durbin, p <= 8 by BIC) gives their autocovariance and
    J^T Sigma J = d^2 J_b^T Toeplitz(gamma) J_b. The residual is (I - P) e, P the hat
    matrix, so the model is fitted to the residual's autocovariance plus what (I - P) takes
    off under the model, to a fixed point (1 % in the variance, at most
    ``CORRECTION_STEPS``; n / (n - k) of s^2 for white noise, for which the whole is
    s^2 (J^T J)^-1). Then (t_0.975(nu) / z_0.975)^2 with nu the effective degrees of
    freedom of the noise variance, so that +-1.96 sigma is a 95 % interval when the noise
    is correlated over a fair part of the record. Returns (covariance, whether the
    correction settled)."""
    n, k = jac.shape
    d = max(1, int(block))
    nb = n // d
    jb = jac[: nb * d].reshape(nb, d, k).mean(axis=1)
    rb = resid[: nb * d].reshape(nb, d).mean(axis=1)
    lag = np.abs(np.subtract.outer(np.arange(nb), np.arange(nb)))
    # The residual is (I - P) e, P the hat matrix: it lacks the noise the fit absorbed,
    # which sits where the regressors are (the phugoid's frequency, the trend's). So the
    # AR model is fitted to the residual's autocovariance plus what the projection took
    # off it under the model itself, repeated to a fixed point (bias-corrected Yule-Walker;
    # for white noise this is the n / (n - k) of s^2).
    keep = np.eye(nb) - jb @ np.linalg.solve(jb.T @ jb, jb.T)
    observed = np.array([rb[: nb - m] @ rb[m:] / nb for m in range(AR_MAX_ORDER + 1)])
    acov = observed
    settled = False
    for _ in range(CORRECTION_STEPS):
        sigma_b = _ar_autocovariance(acov, nb)[lag]
        seen = keep @ sigma_b @ keep
        expected = np.array([np.trace(seen, m) / nb for m in range(AR_MAX_ORDER + 1)])
        before, acov = acov[0], observed + (sigma_b[0, : AR_MAX_ORDER + 1] - expected)
        if abs(acov[0] - before) <= 1e-2 * abs(acov[0]):
            settled = True
            break
    sigma_b = _ar_autocovariance(acov, nb)[lag]
    meat = d * d * (jb.T @ sigma_b @ jb)
    bread = np.linalg.inv(jac.T @ jac)
    # and the variance estimate rests on few independent values when the noise is
    # correlated over much of the record: Student's t with the effective degrees of freedom
    # (tr Sigma)^2 / tr(Sigma^2) - k, as the 1.96 of a normal interval (squared)
    total = float(np.trace(sigma_b))
    dof = max(total**2 / float(np.sum(sigma_b * sigma_b)) - k, 1.0)
    t_ratio = float(stats.t.ppf(0.975, dof) / stats.norm.ppf(0.975))
    return np.asarray(bread @ meat @ bread * t_ratio**2), settled


AR_MAX_ORDER = 8
#: Steps of the noise model's bias correction at most; where it has not settled by then
#: (a record of one or two phugoid periods whose noise the trend and the oscillation
#: absorb) it grows with every step, and the errors of the last are a cautious reading.
CORRECTION_STEPS = 8


def _ar_autocovariance(acov: np.ndarray, n_lags: int) -> np.ndarray:
    """Autocovariance at lags 0 .. n_lags - 1 of the AR(p) model with the sample
    autocovariance ``acov`` (lags 0 .. p_max, over n_lags values), p (0 .. p_max) of least
    BIC, n ln(innovation variance) + p ln n (AIC's 2 p chose spurious orders on white
    noise: stated errors 11 % noisy, 4 % low)."""
    n = n_lags
    c = np.asarray(acov, dtype=float)
    p_max = c.size - 1
    best = (n * np.log(max(c[0], 1e-300)), np.zeros(0), c[0])
    phi = np.zeros(0)
    var = c[0]
    for p in range(1, min(p_max, n // 4) + 1):  # Levinson-Durbin
        if var <= 0:
            break
        kappa = (c[p] - phi @ c[p - 1:0:-1]) / var
        if abs(kappa) >= 1.0:  # not a stationary model: stop at the last one that was
            break
        phi = np.concatenate([phi - kappa * phi[::-1], [kappa]])
        var *= 1.0 - kappa**2
        bic = n * np.log(max(var, 1e-300)) + p * np.log(n)
        if bic < best[0]:
            best = (bic, phi.copy(), var)
    _, phi, var = best
    # the model's spectrum on a fine grid; its inverse transform is the autocovariance
    m = 1 << int(np.ceil(np.log2(8 * max(n_lags, 16))))
    w = 2 * np.pi * np.arange(m // 2 + 1) / m
    a = np.ones(w.size, dtype=complex)
    for j, ph in enumerate(phi):
        a -= ph * np.exp(-1j * (j + 1) * w)
    return np.asarray(np.fft.irfft(var / np.abs(a) ** 2, m)[:n_lags])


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
        # tight tolerances: the errors below depend on the residual, which must not depend
        # on where a looser stop happened to land (the BLAS of another numpy moved it 1e-4)
        res = least_squares(resid, p0, bounds=(lb, ub), x_scale="jac", method="trf",
                            ftol=1e-12, xtol=1e-12, gtol=1e-12)
    except (ValueError, np.linalg.LinAlgError) as e:
        return PhugoidResult(om0, zeta0, np.nan, np.nan, float(np.hypot(*coef0[:2])),
                             (float(coef0[2]), float(coef0[3])), np.nan, int(t.size),
                             float(t_release), False, f"least_squares failed: {e}")
    n, k = t.size, len(res.x)
    rss = float(res.fun @ res.fun)
    try:
        wd = res.x[1] * np.sqrt(max(1.0 - res.x[0] ** 2, 1e-12))
        # blocks of 1/40 of the damped period, at least 200 over the record
        block = min(2 * np.pi / wd / 40.0, span / 200.0) / dt
        cov, settled = coloured_covariance(np.asarray(res.jac), np.asarray(res.fun),
                                           int(block))
        se = np.sqrt(np.diag(cov))
    except np.linalg.LinAlgError:
        se, settled = np.full(k, np.nan), True
    message = str(res.message)
    if not settled:
        message += ("; the record's noise could not be told apart from the phugoid and the "
                    f"trend (its model did not settle in {CORRECTION_STEPS} steps): the "
                    "standard errors are a cautious reading")
    z, w, a, b, b0, b1 = res.x
    return PhugoidResult(
        omega_ph=float(w), zeta_ph=float(z), omega_ph_stderr=float(se[1]),
        zeta_ph_stderr=float(se[0]), amplitude=float(np.hypot(a, b)),
        trend=(float(b0), float(b1)), rms_residual=float(np.sqrt(rss / n)), n_points=int(n),
        t_release=float(t_release), converged=bool(res.status > 0), message=message,
        errors_settled=settled,
    )
