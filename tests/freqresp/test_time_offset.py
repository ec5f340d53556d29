"""fit_time_offset: the phase-slope offset and its standard error against known skews.

Truth: y = u(t - tau) (+ white measurement noise of known level, independent of u), so
H / H_ref = e^{-j omega tau} exactly; the standard error is judged against the spread of
the estimate over independent noise realisations (Monte Carlo).
"""

from __future__ import annotations

import numpy as np
import pytest
from freqresp_signals import random_input, sweep

from fqcheck.data.models import TransferFunctionModel
from fqcheck.errors import DataError
from fqcheck.freqresp import (
    composite,
    estimate_time_offset,
    fit_time_offset,
    log_grid,
    model_response,
)

FS = 50.0
N = int(120 * FS)
T = np.arange(N) / FS
OMEGA = log_grid(0.3, 20.0, 56)  # 30 points per decade
UNITY = model_response(TransferFunctionModel((1.0,), (1.0,)), OMEGA)


def skewed(u: np.ndarray, tau_s: float, noise: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.interp(T - tau_s, T, u, left=0.0) + noise * np.std(u) * rng.standard_normal(N)


def test_offset_and_standard_error_of_a_skewed_sweep() -> None:
    u = sweep(120.0, FS, 0.3, 20.0)
    fr = composite(u, skewed(u, 0.07, 0.3, 1), FS, OMEGA)
    off = fit_time_offset(fr, UNITY, (0.5, 10.0))
    assert off.offset_s == pytest.approx(0.07, abs=3 * off.stderr_s)
    assert 5e-4 < off.stderr_s < 5e-3
    assert off.phase0_deg == pytest.approx(0.0, abs=5.0)
    assert off.gain_ratio == pytest.approx(1.0, abs=0.03)
    assert off.band == (0.5, 10.0) and off.n_points == len(off.omega) > 20
    # the float-returning function is the same estimate
    assert estimate_time_offset(fr, UNITY, (0.5, 10.0)) == off.offset_s


def test_standard_error_matches_the_monte_carlo_spread() -> None:
    estimates, stderrs = [], []
    for seed in range(20):
        u = random_input(N, FS, 5.0, seed)
        fr = composite(u, skewed(u, 0.07, 0.5, 1000 + seed), FS, OMEGA, [20.0, 40.0])
        off = fit_time_offset(fr, UNITY, (0.5, 10.0))
        estimates.append(off.offset_s)
        stderrs.append(off.stderr_s)
    spread = float(np.std(estimates, ddof=1))
    # unbiased to within the standard error of the mean ...
    assert np.mean(estimates) == pytest.approx(0.07, abs=3 * spread / np.sqrt(20))
    # ... and the reported 1-sigma error is the spread (20 runs: the spread itself is
    # known to about +-16 %; the effective-points correction is what makes it so)
    assert 0.7 < np.mean(stderrs) / spread < 1.5


def test_a_derivative_relation_and_a_zero_offset() -> None:
    u = sweep(120.0, FS, 0.3, 20.0)
    du = np.gradient(u, 1 / FS)
    derivative = model_response(TransferFunctionModel((1.0, 0.0), (1.0,)), OMEGA)
    off = fit_time_offset(composite(u, skewed(du, 0.05, 0.1, 2), FS, OMEGA), derivative,
                          (0.5, 10.0))
    assert off.offset_s == pytest.approx(0.05, abs=max(3 * off.stderr_s, 1e-3))
    zero = fit_time_offset(composite(u, skewed(u, 0.0, 0.3, 3), FS, OMEGA), UNITY, (0.5, 10.0))
    assert abs(zero.offset_s) < 2 * zero.stderr_s


def test_bad_arguments_name_the_parameter() -> None:
    u = sweep(120.0, FS, 0.3, 20.0)
    fr = composite(u, skewed(u, 0.0, 0.3, 3), FS, OMEGA)
    with pytest.raises(DataError) as e:
        fit_time_offset(fr, UNITY, (10.0, 0.5))
    assert e.value.key == "omega_band"
    with pytest.raises(DataError) as e:
        fit_time_offset(fr, UNITY, (30.0, 40.0))  # no point of the grid in the band
    assert e.value.key == "omega_band"
    with pytest.raises(DataError) as e:
        fit_time_offset(fr, UNITY, (0.5, 10.0), coherence_threshold=1.5)
    assert e.value.key == "coherence_threshold"
