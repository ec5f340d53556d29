"""The LOES as the estimator sees it: the model averaged over the estimate's spectral kernel.

A windowed estimate does not measure H(omega) but H averaged over its spectral kernel (the
taper's window in frequency and the band-averaging cell); to second order the bias is the
resolution bias H'' m2 / 2 (Bendat & Piersol, *Random Data*, 4th ed., Sec. 8.5 / 9.1), m2 the
kernel's second moment. Near a lightly damped mode it is not small: with zeta 0.25 at
2.5 rad/s, H''/H = -2 / (zeta omega)^2 = -5.1 (rad/s)^-2 and a 28 s Hann window
(m2 = 4 pi^2 / (3 T^2) = 0.017) lowers the peak by 4 %, which a fit of the plain form reads
as zeta + 0.01 (``benchmarks/loes_accuracy.py``: 4 x the Cramer-Rao bound). So the fit
compares the estimate with the form averaged the same way, a Gaussian kernel of sd s by
three-point Gauss-Hermite quadrature::

    H_s(omega) = 2/3 H(omega) + 1/6 [H(omega + a) + H(omega - a)],   a = sqrt(3) |s|

(H_s = H + H'' s^2 / 2 + H'''' s^4 / 8 + ..., a Gaussian's moments to the fifth).

``s`` is the response's ``method["kernel_sd_rad_s"]``: for the composite the root of
sum_i w_i m2_i over its windows, m2_i the taper's second moment as the data see it (measured
by the slope correction, ``freqresp.conditioning.slope_corrected``: a sweep that holds a
frequency near the windows' ends sees less than the stationary 4 pi^2 / (3 T^2), even a
negative moment) plus the band-averaging cell. A negative moment comes as a negative s, and
then H_s = H - 1/6 [H(omega + a) + H(omega - a) - 2 H(omega)]. s is 0 for a model or where
unknown, and |s| is at most omega / 8: the expansion is for kernels narrower than the
frequency itself. Where the composite leans on a window holding one or two periods (the
start of a sweep) its kernel is a third of omega wide, the input's spectrum changes by
orders of magnitude across it and the estimate is the response near the frequencies the
input holds, not a symmetric average (measured on the 717 approach record at 0.3 rad/s:
without the limit the quadrature reached the phugoid at 0.16 rad/s and the cost rose from
2.3 to 48). d ln H_s / dp = sum_n c_n H_n d ln H_n / dp / H_s, c_n the quadrature weights.
"""

from __future__ import annotations

import numpy as np

from fqcheck.loes.factors import Values
from fqcheck.loes.forms import DEG, LN10_DB, Form

_C1 = 1.0 / 6.0
MAX_RELATIVE_SD = 1.0 / 8.0


def _ratios(form: Form, omega: np.ndarray, values: Values, kernel_sd: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(a, sign of the moment, ln H, H(omega + a) / H, H(omega - a) / H)."""
    a = np.sqrt(3.0) * np.minimum(np.abs(kernel_sd), MAX_RELATIVE_SD * np.asarray(omega))
    # the three abscissae in one evaluation: the forms' cost is per call, not per point
    l0, lp, lm = _split(form.log_response(_nodes(omega, a), values), np.shape(omega))
    return a, np.sign(kernel_sd), l0, np.exp(lp - l0), np.exp(lm - l0)


def _nodes(omega: np.ndarray, a: np.ndarray) -> np.ndarray:
    """(omega, omega + a, omega - a) end to end along the frequency (last) axis, which a
    batch of parameter values (shape (n, 1)) broadcasts against."""
    w, a = np.broadcast_arrays(np.asarray(omega, dtype=float), a)
    return np.concatenate([w, w + a, w - a], axis=-1)


def _split(x: np.ndarray, shape: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three thirds of ``x`` along its last axis, as :func:`_nodes` put them."""
    n = shape[-1] if shape else 1
    x = np.asarray(x)
    if x.shape[-1] != 3 * n:  # a constant derivative (e.g. of the gain) broadcast
        x = np.broadcast_to(x, (*x.shape[:-1], 3 * n))
    return x[..., :n], x[..., n:2 * n], x[..., 2 * n:]


def log_response(form: Form, omega: np.ndarray, values: Values,
                 kernel_sd: np.ndarray) -> np.ndarray:
    """ln H_s(j omega) (imaginary part: continuous phase, rad); plain ln H where s = 0."""
    if not np.any(kernel_sd != 0):
        return form.log_response(omega, values)
    _, sign, l0, ep, em = _ratios(form, omega, values, kernel_sd)
    # H_s / H = 1 + sign / 6 (e^(lp - l0) + e^(lm - l0) - 2) stays near 1, so the
    # principal log keeps the phase continuous
    return np.asarray(l0 + np.log(1.0 + sign * _C1 * (ep + em - 2.0)))


def gain_phase(form: Form, omega: np.ndarray, values: Values,
               kernel_sd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(gain dB, continuous phase deg) of H_s."""
    lh = log_response(form, omega, values, kernel_sd)
    return LN10_DB * lh.real, DEG * lh.imag


def dlog(form: Form, omega: np.ndarray, values: Values,
         kernel_sd: np.ndarray) -> dict[str, np.ndarray]:
    """d ln H_s / dp for every parameter p."""
    if not np.any(kernel_sd != 0):
        return form.dlog(omega, values)
    a, sign, _, ep, em = _ratios(form, omega, values, kernel_sd)
    shape = np.shape(omega)
    nodes = {p: _split(v, shape) for p, v in form.dlog(_nodes(omega, a), values).items()}
    c = sign * _C1
    total = 1.0 + c * (ep + em - 2.0)
    return {p: ((1.0 - 2.0 * c) * d0 + c * (ep * dp + em * dm)) / total
            for p, (d0, dp, dm) in nodes.items()}
