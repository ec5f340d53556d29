"""Cramer-Rao lower bound of LOES parameters from a record (output error, frequency domain).

Model: y[n] = (G(p) u)[n] + v[n], v stationary Gaussian with two-sided PSD S_v(omega)
(per sample: E|V_k|^2 = N S_v for the N-point DFT), u known. For the N-point DFT
lines omega_k = 2 pi k / (N dt) of a record, the Fisher information of p is
asymptotically (Whittle; Pintelon & Schoukens, *System Identification*, 2nd ed., 2012,
Sec. 9.7; Ljung, *System Identification*, 2nd ed., 1999, Sec. 9.2)::

    F_ab = sum_k 2 Re[ conj(dG_k/dp_a) dG_k/dp_b ] |U_k|^2 / (N S_v(omega_k))

summed over the lines inside the band used (0 < omega_k < Nyquist; for white noise and a
record of whole periods this is exactly the time-domain (1/sigma^2) sum_n s_a[n] s_b[n],
s = dy/dp). Several records (segments) add their information. dG/dp = G d ln G/dp comes
from the form's analytic derivative (``Form.dlog``). The bound on the standard deviation of
any unbiased estimate of p_a from those lines is sqrt([F^-1]_aa).

What it is not: an estimate from a windowed frequency response uses less than the record's
lines (tapers, overlap) and a fit to 20 log-spaced points weights them otherwise; the ratio
of an estimator's RMS error to this bound is its efficiency (``benchmarks/loes_accuracy.py``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np

from fqcheck.errors import FitError
from fqcheck.loes.forms import Form, get_form


def record_lines(u: np.ndarray, sample_rate_hz: float, band: tuple[float, float],
                 segments: Sequence[tuple[int, int]] | None = None
                 ) -> list[tuple[np.ndarray, np.ndarray, int]]:
    """Per segment: the DFT lines omega_k inside ``band`` (rad/s), |U_k|^2 there and N.

    U_k = sum_n u[n] exp(-j omega_k n dt) of the segment (mean removed, no taper).
    """
    u = np.asarray(u, dtype=float).ravel()
    segs = [(0, len(u))] if segments is None else [(int(a), int(b)) for a, b in segments]
    dt = 1.0 / sample_rate_hz
    out = []
    for a, b in segs:
        x = u[a:b] - np.mean(u[a:b])
        n = len(x)
        w = 2.0 * np.pi * np.fft.rfftfreq(n, dt)
        X = np.fft.rfft(x)
        keep = (w >= band[0]) & (w <= band[1]) & (w > 0) & (w < np.pi * sample_rate_hz)
        out.append((w[keep], np.abs(X[keep]) ** 2, n))
    return out


def fisher_information(form: str | Form, values: Mapping[str, float], free: Sequence[str],
                       lines: Sequence[tuple[np.ndarray, np.ndarray, int]],
                       noise_psd: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """F (len(free) x len(free)) of the module docstring for ``form`` at ``values``.

    ``lines``: from :func:`record_lines`; ``noise_psd(omega)``: the two-sided PSD S_v per
    sample (variance = (1/2 pi) int_-pi^pi S_v dtheta; white noise of variance
    sigma^2: S_v = sigma^2).
    """
    f = get_form(form) if isinstance(form, str) else form
    unknown = [p for p in free if p not in f.param_names]
    if unknown:
        raise FitError(f"unknown parameter(s) {unknown} of form {f.name!r}", key="free")
    F = np.zeros((len(free), len(free)))
    for omega, u2, n in lines:
        if omega.size == 0:
            continue
        H = f.response(omega, dict(values))
        d = f.dlog(omega, dict(values))
        dG = np.array([d[p] * H for p in free])  # (P, K)
        snr = u2 / (n * np.asarray(noise_psd(omega), dtype=float))
        F += 2.0 * np.real(np.conj(dG) @ (dG * snr).T)
    return F


def cramer_rao(form: str | Form, values: Mapping[str, float], free: Sequence[str],
               lines: Sequence[tuple[np.ndarray, np.ndarray, int]],
               noise_psd: Callable[[np.ndarray], np.ndarray]) -> dict[str, float]:
    """sqrt(diag(F^-1)): the lower bound on the standard deviation of each parameter in
    ``free`` (NaN when F is singular)."""
    F = fisher_information(form, values, free, lines, noise_psd)
    try:
        cov = np.linalg.inv(F)
    except np.linalg.LinAlgError:
        return {p: float("nan") for p in free}
    sd = np.sqrt(np.where(np.diag(cov) > 0, np.diag(cov), np.nan))
    return {p: float(s) for p, s in zip(free, sd, strict=True)}
