"""Composite weighting="correlated": the least-MSE convex weights of correlated windows."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import signal

from fqcheck.errors import DataError
from fqcheck.freqresp import composite, estimate, log_grid
from fqcheck.freqresp.composite import combine, min_mse_weights
from fqcheck.freqresp.spectra import spectra


def _mse(w: np.ndarray, sd: np.ndarray, ksd: np.ndarray, b: np.ndarray) -> float:
    R = np.sqrt(2 * np.outer(ksd, ksd) / (ksd[:, None] ** 2 + ksd[None, :] ** 2))
    return float(w @ (R * np.outer(sd, sd) + np.outer(b, b)) @ w)


def test_nested_windows_put_all_weight_on_the_least_noisy() -> None:
    # short window: sd 1, kernel 2 rad/s; long: sd 2, kernel 1 -> rho = sqrt(0.8) and
    # rho * 2 > 1, so any weight on the long window adds error (Q^-1 1 has a negative entry)
    w = min_mse_weights(
        np.array([[1.0], [4.0]]), np.zeros((2, 1)), np.array([[2.0], [1.0]]), np.ones((2, 1), bool)
    )
    np.testing.assert_allclose(w[:, 0], [1.0, 0.0], atol=1e-12)


def test_weights_are_the_constrained_optimum_against_brute_force() -> None:
    rng = np.random.default_rng(3)
    grid = [
        np.array(c) / 40.0 for c in itertools.product(range(41), repeat=3) if sum(c) == 40
    ]
    for _ in range(6):
        sd = rng.uniform(0.2, 2.0, 3)
        ksd = rng.uniform(0.1, 3.0, 3)
        b = rng.uniform(0.0, 2.0, 3)
        w = min_mse_weights(
            (sd**2)[:, None], b[:, None], ksd[:, None], np.ones((3, 1), bool)
        )[:, 0]
        assert w.min() >= 0.0
        assert w.sum() == pytest.approx(1.0)
        brute = min(_mse(g, sd, ksd, b) for g in grid)
        assert _mse(w, sd, ksd, b) <= brute + 1e-12
        assert _mse(w, sd, ksd, b) >= brute - 0.02 * brute  # the grid is 1/40 fine


def test_bias_moves_weight_to_the_long_window() -> None:
    # Q = [[5, 2.789], [2.789, 4.25]] -> w = Q^-1 1 / 1'Q^-1 1 = [0.398, 0.602]
    w = min_mse_weights(
        np.array([[1.0], [4.0]]), np.array([[2.0], [0.5]]), np.array([[2.0], [1.0]]),
        np.ones((2, 1), bool),
    )[:, 0]
    q = np.array([[5.0, 2.0 * np.sqrt(0.8) + 1.0], [2.0 * np.sqrt(0.8) + 1.0, 4.25]])
    x = np.linalg.solve(q, np.ones(2))
    np.testing.assert_allclose(w, x / x.sum(), rtol=1e-9)


def test_invalid_windows_get_no_weight() -> None:
    valid = np.array([[False, True], [True, True]])
    w = min_mse_weights(
        np.ones((2, 2)), np.zeros((2, 2)), np.array([[2.0, 2.0], [1.0, 1.0]]), valid
    )
    np.testing.assert_allclose(w[:, 0], [0.0, 1.0])
    np.testing.assert_allclose(w.sum(axis=0), 1.0)


def test_unknown_weighting_names_the_key() -> None:
    u = np.random.default_rng(0).standard_normal(2000)
    sp = [spectra([u, u], 50.0, log_grid(1.0, 10.0), w) for w in (5.0, 10.0)]
    with pytest.raises(DataError, match="weighting"):
        combine(sp, weighting="inverse")


def test_delay_composite_matches_the_best_window_against_the_exact_response() -> None:
    """A pure delay has no resolution bias to speak of: the least-MSE composite must be
    as good as the best of its own windows against exp(-j omega tau) (the former 1/var
    weighting averaged in the noisier long windows: 0.91 dB / 5.0 deg here)."""
    fs, n, tau = 50.0, 10000, 0.1
    rng = np.random.default_rng(0)
    u = signal.lfilter(*signal.butter(2, 5 / (fs / 2)), rng.standard_normal(n))
    lag = round(tau * fs)
    noise = signal.lfilter(*signal.butter(1, 1 / (fs / 2)), rng.standard_normal(n))
    y = np.concatenate([np.zeros(lag), u[:-lag]]) + 1.5 * np.std(u) * noise
    omega = log_grid(0.5, 15.0)
    H_true = np.exp(-1j * omega * tau)

    def rms(H: np.ndarray) -> tuple[float, float]:
        e = np.log(H / H_true)
        return (
            float(np.sqrt(np.mean((20 / np.log(10) * e.real) ** 2))),
            float(np.sqrt(np.mean(np.degrees(e.imag) ** 2))),
        )

    # the weights on plain H1 windows (a stationary random input has no taper-slope bias)
    fr = composite(u, y, fs, omega, slope_correction=False)
    assert fr.method["weighting"] == "correlated"
    gain, phase = rms(fr.H)
    singles = [rms(estimate(u, y, fs, omega, w).H) for w in fr.method["windows_s"]]
    assert gain <= 1.02 * min(s[0] for s in singles)
    assert phase <= 1.02 * min(s[1] for s in singles)
    assert gain < 0.8 and phase < 4.5
    # the default's taper-slope correction costs one average per window: on this input
    # measured 4.85 deg against 4.33 (+12 %); its purpose is the sweep bias
    # (tests/freqresp/test_slope_correction.py)
    g1, p1 = rms(composite(u, y, fs, omega).H)
    assert g1 < 1.15 * gain and p1 < 1.15 * phase
