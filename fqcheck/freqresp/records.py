"""Record handling around an identification: delays, filters, resampling, time offsets.

* :func:`remove_delay` multiplies a response by exp(+j omega tau) (undoes a delay tau).
* :func:`lowpass` / :class:`DigitalFilter` describe a causal digital filter applied to a
  channel; :func:`filtered` divides its exact response out of an identified response.
* :func:`resample_to` brings a channel recorded at another rate onto a new time base.
* :func:`fit_time_offset` finds a relative time offset from a phase slope, with its
  standard error (:class:`TimeOffset`); :func:`estimate_time_offset` gives the offset alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import interpolate, signal

from fqcheck.errors import DataError
from fqcheck.freqresp.response import FrequencyResponse


def _replace(fr: FrequencyResponse, H: np.ndarray, **method: object) -> FrequencyResponse:
    m = dict(fr.method)
    m.update(method)
    return FrequencyResponse(
        name=fr.name,
        input=fr.input,
        output=fr.output,
        omega=fr.omega,
        H=H,
        coherence=fr.coherence,
        random_error=fr.random_error,
        input_units=fr.input_units,
        output_units=fr.output_units,
        source=fr.source,
        method=m,
    )


def remove_delay(fr: FrequencyResponse, delay_s: float) -> FrequencyResponse:
    """H(j omega) exp(+j omega delay_s): removes a pure delay of ``delay_s`` s from ``fr``.

    Gain, coherence and random error are unchanged; the phase rises by omega * delay_s.
    """
    if not np.isfinite(delay_s):
        raise DataError(f"delay_s must be finite, got {delay_s}", key="delay_s")
    removed = float(fr.method.get("delay_removed_s", 0.0)) + float(delay_s)  # type: ignore[arg-type]
    return _replace(fr, fr.H * np.exp(1j * fr.omega * delay_s), delay_removed_s=removed)


@dataclass(frozen=True)
class DigitalFilter:
    """A causal digital filter b(z)/a(z) at ``sample_rate_hz`` (scipy.signal ``lfilter`` form)."""

    b: tuple[float, ...]
    a: tuple[float, ...]
    sample_rate_hz: float
    description: str = ""

    def apply(self, values: np.ndarray) -> np.ndarray:
        """y = lfilter(b, a, values), started from rest at the first sample's steady state."""
        x = np.asarray(values, dtype=float)
        zi = signal.lfilter_zi(self.b, self.a) * x[0]
        y, _ = signal.lfilter(self.b, self.a, x, zi=zi)
        return np.asarray(y)

    def response(self, omega: np.ndarray) -> np.ndarray:
        """Exact response F(e^{j omega dt}) at ``omega`` rad/s (``scipy.signal.freqz``)."""
        w = np.asarray(omega, dtype=float) / self.sample_rate_hz  # rad/sample
        _, h = signal.freqz(self.b, self.a, worN=w)
        return np.asarray(h)


def lowpass(cutoff_hz: float, sample_rate_hz: float, order: int = 4) -> DigitalFilter:
    """Butterworth low-pass of ``order`` with -3 dB at ``cutoff_hz`` (``scipy.signal.butter``)."""
    nyq = sample_rate_hz / 2.0
    if not 0 < cutoff_hz < nyq:
        raise DataError(
            f"cutoff_hz must be between 0 and Nyquist ({nyq} Hz), got {cutoff_hz}", key="cutoff_hz"
        )
    if order < 1:
        raise DataError(f"order must be at least 1, got {order}", key="order")
    b, a = signal.butter(order, cutoff_hz / nyq)
    return DigitalFilter(
        tuple(float(c) for c in b),
        tuple(float(c) for c in a),
        sample_rate_hz,
        f"Butterworth low-pass, order {order}, {cutoff_hz} Hz",
    )


def filtered(
    fr: FrequencyResponse, filt: DigitalFilter, applied_to: str = "output"
) -> FrequencyResponse:
    """Divide the response of ``filt`` out of ``fr`` identified from filtered data.

    ``applied_to="output"``: the output was filtered, H = H_meas / F;
    ``"input"``: the input was filtered, H = H_meas * F; ``"both"``: F cancels, H unchanged.
    """
    F = filt.response(fr.omega)
    if applied_to == "output":
        H = fr.H / F
    elif applied_to == "input":
        H = fr.H * F
    elif applied_to == "both":
        H = np.asarray(fr.H)
    else:
        raise DataError(
            f"applied_to must be 'output', 'input' or 'both', got {applied_to!r}", key="applied_to"
        )
    return _replace(fr, H, filter=filt.description or "digital filter", filter_on=applied_to)


def resample_to(time_s: np.ndarray, values: np.ndarray, new_time_s: np.ndarray) -> np.ndarray:
    """``values`` sampled at ``time_s`` evaluated at ``new_time_s`` (same clock).

    When the new rate is lower, the channel is first low-passed without phase shift
    (4th-order Butterworth at 0.8 x the new Nyquist, ``filtfilt``) against aliasing;
    then a not-a-knot cubic spline is evaluated at the new times (a cubic spline is
    nearly flat in gain and has no phase lag below about a quarter of the old rate).
    New times outside the old record raise a DataError.
    """
    t = np.asarray(time_s, dtype=float).ravel()
    x = np.asarray(values, dtype=float).ravel()
    tn = np.asarray(new_time_s, dtype=float).ravel()
    if len(t) != len(x):
        raise DataError(f"time_s has {len(t)} samples, values {len(x)}", key="values")
    if len(t) < 4 or np.any(np.diff(t) <= 0):
        raise DataError("time_s must be strictly increasing with at least 4 samples", key="time_s")
    tol = 1e-9 * max(1.0, abs(t[-1]))
    if tn.min() < t[0] - tol or tn.max() > t[-1] + tol:
        raise DataError(
            f"new_time_s [{tn.min()}, {tn.max()}] s lies outside the record [{t[0]}, {t[-1]}] s",
            key="new_time_s",
        )
    old_rate = (len(t) - 1) / (t[-1] - t[0])
    if len(tn) > 1:
        new_rate = (len(tn) - 1) / (tn[-1] - tn[0])
        if new_rate < old_rate * 0.999:
            b, a = signal.butter(4, min(0.8 * new_rate / old_rate, 0.99))
            x = signal.filtfilt(b, a, x)
    spline = interpolate.CubicSpline(t, x)
    return np.asarray(spline(np.clip(tn, t[0], t[-1])))


@dataclass(frozen=True)
class TimeOffset:
    """A relative time offset from a phase-slope fit (:func:`fit_time_offset`).

    ``offset_s`` tau (positive: the response lags the reference), ``stderr_s`` its 1-sigma
    standard error, ``phase0_deg`` the fitted intercept phi_0, ``omega`` (rad/s) and
    ``phase_deg`` the points used (phase of H / H_ref, unwrapped), ``chi2_reduced`` the
    weighted residual sum of squares over n - 2, ``n_effective`` the number of independent
    points after the residuals' lag-1 autocorrelation, ``gain_ratio`` the geometric mean
    of |H / H_ref| over the points used.
    """

    offset_s: float
    stderr_s: float
    phase0_deg: float
    band: tuple[float, float]
    coherence_threshold: float
    omega: np.ndarray
    phase_deg: np.ndarray
    chi2_reduced: float
    n_effective: float
    gain_ratio: float

    @property
    def n_points(self) -> int:
        return len(self.omega)


def fit_time_offset(
    fr: FrequencyResponse,
    reference_fr: FrequencyResponse,
    omega_band: tuple[float, float],
    coherence_threshold: float = 0.6,
) -> TimeOffset:
    """Relative time offset tau (s) of ``fr`` against ``reference_fr``, with its standard error.

    The phase of H / H_ref, unwrapped along omega, is fitted over ``omega_band``
    (points with coherence >= ``coherence_threshold``) by the line
    phi(omega) = -omega tau + phi_0 in weighted least squares, weights
    1 / sigma_phi^2 with sigma_phi = eps_r rad (Bendat & Piersol, *Random Data*, Sec. 9.2),
    eps_r floored at 1e-3.  Positive tau: ``fr`` lags the reference (e.g. an unremoved sensor
    delay).  ``reference_fr`` (a model or a known response) is interpolated to ``fr.omega``.
    The intercept phi_0 is free, so neither a gain nor its sign enters tau.

    Standard error: sigma_tau = sqrt(C_00 * max(1, chi2_r) * n / n_eff), C = (A^T W A)^-1
    the weighted normal-equations covariance, chi2_r the reduced chi-square (a scatter
    larger than eps_r predicts widens it, as lmfit's ``scale_covar``), and
    n_eff = n (1 - r1) / (1 + r1) for lag-1 autocorrelation r1 > 0 of the weighted residuals
    along omega (neighbouring grid points finer than a window's resolution are not
    independent; the AR(1) effective sample size, Bretherton et al., J. Climate 12, 1999).
    """
    lo, hi = omega_band
    if not 0 <= lo < hi:
        raise DataError(
            f"omega_band must be (low, high) with low < high, got {omega_band}", key="omega_band"
        )
    if not 0 <= coherence_threshold < 1:
        raise DataError(
            f"coherence_threshold must be in [0, 1), got {coherence_threshold}",
            key="coherence_threshold",
        )
    sel = (fr.omega >= lo) & (fr.omega <= hi) & (fr.coherence >= coherence_threshold)
    if sel.sum() < 3:
        raise DataError(
            f"fewer than 3 points with coherence >= {coherence_threshold} in {lo:g}-{hi:g} rad/s",
            key="omega_band",
        )
    w = fr.omega[sel]
    ref = reference_fr.H
    ref_i = np.interp(w, reference_fr.omega, ref.real) + 1j * np.interp(
        w, reference_fr.omega, ref.imag
    )
    ratio = fr.H[sel] / ref_i
    phi = np.unwrap(np.angle(ratio))
    sig = np.maximum(np.nan_to_num(fr.random_error[sel], nan=1.0, posinf=1e3), 1e-3)
    A = np.column_stack([-w, np.ones_like(w)]) / sig[:, None]
    b = phi / sig
    coef, *_ = np.linalg.lstsq(A, b, rcond=None)
    n = len(w)
    resid = b - A @ coef
    chi2_r = float(resid @ resid / (n - 2)) if n > 2 else 1.0
    r1 = 0.0
    if n > 3 and resid @ resid > 0:
        r1 = float(np.clip(resid[:-1] @ resid[1:] / (resid @ resid), 0.0, 0.99))
    n_eff = n * (1.0 - r1) / (1.0 + r1)
    cov = np.linalg.inv(A.T @ A)
    stderr = float(np.sqrt(cov[0, 0] * max(1.0, chi2_r) * n / max(n_eff, 1.0)))
    return TimeOffset(
        offset_s=float(coef[0]),
        stderr_s=stderr,
        phase0_deg=float(np.degrees(coef[1])),
        band=(float(lo), float(hi)),
        coherence_threshold=float(coherence_threshold),
        omega=np.asarray(w),
        phase_deg=np.degrees(phi),
        chi2_reduced=chi2_r,
        n_effective=float(n_eff),
        gain_ratio=float(np.exp(np.mean(np.log(np.abs(ratio))))),
    )


def estimate_time_offset(
    fr: FrequencyResponse,
    reference_fr: FrequencyResponse,
    omega_band: tuple[float, float],
    coherence_threshold: float = 0.6,
) -> float:
    """Relative time offset tau (s) of ``fr`` against ``reference_fr`` from the phase slope.

    ``fit_time_offset(...).offset_s``; see :func:`fit_time_offset` (which also gives the
    standard error).  Positive tau: ``fr`` lags the reference.
    """
    return fit_time_offset(fr, reference_fr, omega_band, coherence_threshold).offset_s
