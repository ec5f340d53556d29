"""Truth helpers: seed Eq. 3 equivalent fits, Eq. 4 response, bandwidth, YAML rounding."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from scipy import optimize


def seed_cost(h_ref: np.ndarray, h_fit: np.ndarray) -> np.ndarray:
    """Residuals of seed Eq. 3: gain (dB) and sqrt(0.02) x phase (deg), unwrapped."""
    g = 20 * np.log10(np.abs(h_ref)) - 20 * np.log10(np.abs(h_fit))
    p = np.unwrap(np.angle(h_ref)) - np.unwrap(np.angle(h_fit))
    p = np.degrees(p)
    p -= 360.0 * np.round(np.mean(p) / 360.0)
    return np.concatenate([g, math.sqrt(0.02) * p])


def equivalent_fit(h_ref: Callable[[np.ndarray], np.ndarray],
                   form: Callable[[np.ndarray, np.ndarray], np.ndarray],
                   x0: Sequence[float], omega_range: tuple[float, float],
                   names: Sequence[str]) -> dict[str, float]:
    """LOES-equivalent parameters of an analytic response (seed Eq. 3, 20 log points)."""
    w = np.logspace(math.log10(omega_range[0]), math.log10(omega_range[1]), 20)
    hr = h_ref(w)
    sol = optimize.least_squares(lambda x: seed_cost(hr, form(w, x)), np.asarray(x0, float),
                                 xtol=1e-13, ftol=1e-13, gtol=1e-13)
    out = {n: float(v) for n, v in zip(names, sol.x, strict=True)}
    out["cost"] = float(np.sum(sol.fun**2))
    return out


def eq4_response(w: np.ndarray, K: float, w_ph: float, z_ph: float, w_sp: float, z_sp: float,
                 it1: float, it2: float, tau: float) -> np.ndarray:
    s = 1j * w
    return (K * s * (s + it1) * (s + it2) * np.exp(-tau * s)
            / ((s * s + 2 * z_ph * w_ph * s + w_ph**2) * (s * s + 2 * z_sp * w_sp * s + w_sp**2)))


def bandwidth(h: Callable[[np.ndarray], np.ndarray]) -> dict[str, float | None]:
    """Bandwidth and phase delay of a pitch-attitude response (phase -135/-180 deg).

    omega_BW_phase where phase = -135 deg; omega_180 where phase = -180 deg;
    omega_BW_gain where the gain is 6 dB above the gain at omega_180;
    tau_p = -(phase(2 omega_180) + 180) / (57.3 * 2 omega_180).
    """
    w = np.logspace(-2, 2, 40001)
    hw = h(w)
    ph = np.degrees(np.unwrap(np.angle(hw)))
    ph -= 360.0 * np.round(ph[0] / 360.0)  # attitude responses start near 0 deg at low frequency
    gain = 20 * np.log10(np.abs(hw))

    def crossing(y: np.ndarray, level: float) -> float | None:
        idx = np.nonzero((y[:-1] - level) * (y[1:] - level) <= 0)[0]
        if not len(idx):
            return None
        i = int(idx[0])
        return float(np.interp(level, [y[i + 1], y[i]], [w[i + 1], w[i]]))

    w180 = crossing(ph, -180.0)
    w135 = crossing(ph, -135.0)
    if w180 is None:  # e.g. a bare airframe without delay: phase never reaches -180 deg
        return {"omega_180": None, "omega_BW_phase": w135, "omega_BW_gain": None,
                "tau_p_s": None}
    g180 = float(np.interp(w180, w, gain))
    # gain bandwidth: the lowest frequency above which gain stays < g180 + 6 dB
    above = np.nonzero(gain >= g180 + 6.0)[0]
    wg = float(w[above[-1]]) if len(above) else float("nan")
    p2 = float(np.interp(2 * w180, w, ph))
    return {"omega_180": w180, "omega_BW_phase": w135, "omega_BW_gain": wg,
            "tau_p_s": -(p2 + 180.0) / (57.3 * 2 * w180)}


def tf_dict(num: Sequence[float], den: Sequence[float], delay: float) -> dict[str, object]:
    return {"num": [sig(v) for v in num], "den": [sig(v) for v in den], "delay_s": sig(delay)}


def sig(v: float, digits: int = 10) -> float:
    """A float rounded to ``digits`` significant digits (for YAML output)."""
    v = float(v)
    if v == 0 or not math.isfinite(v):
        return v
    return float(f"{v:.{digits}g}")


def rounded(obj: object, digits: int = 10) -> object:
    if isinstance(obj, float):
        return sig(obj, digits)
    if isinstance(obj, dict):
        return {k: rounded(v, digits) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [rounded(v, digits) for v in obj]
    return obj
