"""Simulation at INTERNAL_HZ: exact first-order-hold lsim and whole-sample delays."""

from __future__ import annotations

import math

import numpy as np
from scipy import linalg, signal

from fqcheck.data.models import TransferFunctionModel

from .atmosphere import TurbulenceSpec, dryden_w
from .constants import DEG, INTERNAL_HZ
from .models import AIRFRAME_OUTPUTS, Airframe, airframe_ss


def delay_samples(delay_s: float) -> int:
    n = round(delay_s * INTERNAL_HZ)
    if abs(n - delay_s * INTERNAL_HZ) > 1e-9:
        raise ValueError(f"delay_s={delay_s} is not a whole number of 1/{INTERNAL_HZ} s")
    return n


def shift(y: np.ndarray, delay_s: float) -> np.ndarray:
    """y(t - delay), holding the first value before the record starts."""
    n = delay_samples(delay_s)
    if n == 0:
        return y.copy()
    return np.concatenate([np.full(n, y[0]), y[:-n]])


def simulate_tf(model: TransferFunctionModel, time_s: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Response from rest of a rational transfer function times a whole-sample delay."""
    _, y, _ = signal.lsim(signal.lti(list(model.num), list(model.den)), shift(u, model.delay_s),
                          time_s - time_s[0], interp=True)
    return np.asarray(y, dtype=float)


def simulate_airframe(a: Airframe, time_s: np.ndarray, delta: np.ndarray,
                      gust: TurbulenceSpec, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Airframe (plus Dryden filter) driven by the delayed input and white noise.

    Returns incremental outputs AIRFRAME_OUTPUTS and the gust angle 'alpha_g' (deg).
    """
    ac = airframe_ss(a)
    dr = dryden_w(gust.sigma_w_mps, gust.L_w_m, a.V_tas_mps)
    V = a.V_tas_mps
    n_a, n_d = ac.A.shape[0], dr.A.shape[0]
    # augmented: x = [airframe, dryden]; alpha_g = w_g / V = (C_d x_d + D_d e) / V
    A = np.block([[ac.A, ac.B[:, 1:2] @ dr.C / V], [np.zeros((n_d, n_a)), dr.A]])
    B = np.block([[ac.B[:, 0:1], ac.B[:, 1:2] @ dr.D / V], [np.zeros((n_d, 1)), dr.B]])
    C = np.block([[ac.C, ac.D[:, 1:2] @ dr.C / V], [np.zeros((1, n_a)), dr.C * DEG / V]])
    D = np.block([[ac.D[:, 0:1], ac.D[:, 1:2] @ dr.D / V], [np.zeros((1, 1)), dr.D * DEG / V]])
    P = linalg.solve_continuous_lyapunov(dr.A, -dr.B @ dr.B.T)
    x0 = np.zeros(n_a + n_d)
    x0[n_a:] = np.linalg.cholesky(P + 1e-15 * np.eye(n_d)) @ rng.standard_normal(n_d)
    white = rng.standard_normal(len(time_s)) * math.sqrt(INTERNAL_HZ)
    u = np.column_stack([shift(delta, a.delay_s), white])
    _, y, _ = signal.lsim(signal.StateSpace(A, B, C, D), u, time_s - time_s[0], X0=x0,
                          interp=True)
    names = (*AIRFRAME_OUTPUTS, "alpha_g")
    return {n: np.asarray(y[:, i], dtype=float) for i, n in enumerate(names)}
