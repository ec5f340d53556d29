"""Oracle combinations of single-window estimates (they use the truth: bounds, not methods).

Used by ``benchmarks/freqresp_accuracy.py`` to say what *any* composite of windowed H1
estimates could reach. With r_j(omega) = H_j(omega) / H_true(omega) the ratio of window
j's estimate to the truth, an error is e = ln(H / H_true): Re e (Np) is the gain error
(x 20/ln 10 for dB), Im e the phase error (rad). Every oracle is fitted per metric (gain
and phase separately, the most generous choice), on the linearised error of a weighted
mean H = sum_j w_j H_j:  Re(sum_j w_j r_j) - 1 for the gain, Im(sum_j w_j r_j) for the
phase (exact to first order in the errors); the error of the fitted H is then exact.

* :func:`select_rms` -- per-frequency best window (oracle selection, in sample).
* :func:`smooth_weights` -- weights w_j(omega) = sum_k c_jk B_k(log omega) on K hat
  functions over the band, convex (c >= 0, sum_j c_jk = 1) or affine (sum_j c_jk = 1,
  any sign), fitted to the truth of this very record (in sample).
* :func:`pointwise_weights` -- per-frequency weights (fitted on the 7 grid points
  around each frequency) on *other* records of the same system and noise level
  (training seeds) and applied to the benchmark's record:
  the best fixed rule for this system and noise, knowing its statistics but not the
  realisation (out of sample, so it cannot fit the noise).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import optimize

_PENALTY = 1e4


def log_error(H: np.ndarray, H_true: np.ndarray) -> np.ndarray:
    """e = ln(H / H_true): gain error in Np (real part), phase error in rad (imaginary)."""
    r = H / H_true
    return np.asarray(np.log(np.abs(r)) + 1j * np.angle(r))


def rms_db_deg(e: np.ndarray) -> tuple[float, float]:
    """RMS gain (dB) and phase (deg) of the log errors ``e``."""
    return (
        float(np.sqrt(np.mean((20.0 / np.log(10.0) * e.real) ** 2))),
        float(np.sqrt(np.mean(np.degrees(e.imag) ** 2))),
    )


def select_rms(estimates: Sequence[np.ndarray], H_true: np.ndarray) -> tuple[float, float]:
    """RMS error of the per-frequency best estimate, chosen per metric with the truth."""
    e = np.array([log_error(H, H_true) for H in estimates])
    g = np.min(np.abs(e.real), axis=0)
    p = np.min(np.abs(e.imag), axis=0)
    return rms_db_deg(g + 1j * p)


def _constrained_lsq(
    A: np.ndarray, b: np.ndarray, E: np.ndarray, f: np.ndarray, convex: bool
) -> np.ndarray:
    """min |A x - b|^2 subject to E x = f (penalty rows) and, if ``convex``, 0 <= x <= 1."""
    M = np.vstack([A, _PENALTY * E])
    v = np.concatenate([b, _PENALTY * f])
    bounds = (0.0, 1.0) if convex else (-np.inf, np.inf)
    return np.asarray(optimize.lsq_linear(M, v, bounds=bounds, method="bvls").x)


def hats(log_omega: np.ndarray, k: int) -> np.ndarray:
    """(k, n) hat functions on k nodes equally spaced over [min, max] of log_omega."""
    if k == 1:
        return np.ones((1, len(log_omega)))
    nodes = np.linspace(log_omega.min(), log_omega.max(), k)
    return np.clip(1.0 - np.abs(log_omega[None, :] - nodes[:, None]) / (nodes[1] - nodes[0]), 0, 1)


def _part(z: np.ndarray, metric: str) -> np.ndarray:
    return np.asarray(z.real if metric == "gain" else z.imag)


def smooth_weights(
    estimates: Sequence[np.ndarray],
    H_true: np.ndarray,
    omega: np.ndarray,
    k: int,
    convex: bool,
    metric: str,
) -> np.ndarray:
    """Weights (n_estimates, n_omega) on ``k`` hat functions of log omega fitted in sample."""
    r = np.array([H / H_true for H in estimates])  # (J, n)
    J, n = r.shape
    B = hats(np.log(omega), k)  # (K, n)
    # unknown c_jk, column index j * K + kk
    A = np.einsum("jn,kn->njk", _part(r, metric), B).reshape(n, J * k)
    b = np.ones(n) if metric == "gain" else np.zeros(n)
    E = np.zeros((k, J * k))
    for kk in range(k):
        E[kk, kk::k] = 1.0
    c = _constrained_lsq(A, b, E, np.ones(k), convex).reshape(J, k)
    return np.asarray(c @ B)


def pointwise_weights(
    training: Sequence[tuple[Sequence[np.ndarray], np.ndarray, np.ndarray]],
    n_omega: int,
    convex: bool,
    metric: str,
    halfwidth: int = 3,
) -> np.ndarray:
    """Per-frequency weights (J, n_omega) fitted on training records.

    ``training`` holds, per record, (its J estimates, the truth, the mask of the points
    it is judged on). The weights at grid point i are fitted on the points
    i - halfwidth .. i + halfwidth of every training record (so that there are more
    equations than weights). A point that no training record covers gets equal weights.
    """
    J = len(training[0][0])
    w = np.full((J, n_omega), 1.0 / J)
    for i in range(n_omega):
        near = range(max(0, i - halfwidth), min(n_omega, i + halfwidth + 1))
        rows = [
            np.array([H[k] / H_true[k] for H in ests])
            for ests, H_true, mask in training
            for k in near
            if mask[k]
        ]
        if not rows:
            continue
        A = _part(np.array(rows), metric)
        b = np.ones(len(rows)) if metric == "gain" else np.zeros(len(rows))
        w[:, i] = _constrained_lsq(A, b, np.ones((1, J)), np.ones(1), convex)
    return w


def weighted_rms(
    estimates: Sequence[np.ndarray],
    H_true: np.ndarray,
    weights: tuple[np.ndarray, np.ndarray],
) -> tuple[float, float]:
    """RMS (dB, deg) of sum_j w_j H_j with the gain weights and the phase weights."""
    ests = np.array(estimates)
    g = rms_db_deg(log_error(np.sum(weights[0] * ests, axis=0), H_true))[0]
    p = rms_db_deg(log_error(np.sum(weights[1] * ests, axis=0), H_true))[1]
    return g, p
