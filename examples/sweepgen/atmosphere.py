"""Turbulence: the Dryden vertical gust (MIL-F-8785C form)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import linalg, signal


@dataclass(frozen=True)
class TurbulenceSpec:
    sigma_w_mps: float
    L_w_m: float = 533.4  # 1750 ft, MIL-F-8785C Dryden above 2000 ft


def dryden_w(sigma_mps: float, L_m: float, V_mps: float) -> signal.StateSpace:
    """Dryden vertical gust w_g (m/s) from unit white noise:

        H(s) = k (1 + sqrt(3) T s) / (1 + T s)^2,   T = L/V

    k is set so the stationary variance of w_g is sigma^2 when the filter is
    driven by discrete white noise of variance INTERNAL_HZ (unit two-sided PSD).
    """
    T = L_m / V_mps
    ss = signal.tf2ss([math.sqrt(3) * T, 1.0], [T * T, 2 * T, 1.0])
    A, B, C, D = (np.asarray(m, dtype=float) for m in ss)
    P = linalg.solve_continuous_lyapunov(A, -B @ B.T)
    var = float((C @ P @ C.T)[0, 0])
    k = sigma_mps / math.sqrt(var)
    return signal.StateSpace(A, B, k * C, k * D)
