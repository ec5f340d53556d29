"""Phugoid from a simulated pull-and-release; end to end on SIDPAC fdoe_example.mat."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from fqcheck.data import Channel, TimeHistory
from fqcheck.errors import FitError
from fqcheck.freqresp import identify, log_grid
from fqcheck.loes import fit, fit_phugoid, mismatch
from tests.sidpac import sidpac_file


@pytest.mark.parametrize(("omega", "zeta"), [(0.12, 0.05), (0.2, 0.1)])
def test_phugoid_from_pull_and_release(omega, zeta):
    dt = 0.1
    t = np.arange(0, 420, dt)
    t_rel = 20.0
    pull = np.where((t >= 5) & (t < t_rel), 1.0, 0.0)  # column pull, then release
    sys = signal.lti([0.5 * omega**2], [1, 2 * zeta * omega, omega**2])
    _, theta, _ = signal.lsim(sys, pull, t)
    rng = np.random.default_rng(3)
    drift = 0.2 + 0.002 * t  # trim drift
    y = theta + drift + 0.02 * np.abs(theta).max() * rng.standard_normal(len(t))
    res = fit_phugoid(t, y, t_rel)
    assert res.converged
    assert res.omega_ph == pytest.approx(omega, rel=0.02)
    assert abs(res.zeta_ph - zeta) < 0.02
    assert 0 < res.omega_ph_stderr < 0.01 * omega and 0 < res.zeta_ph_stderr < 0.02
    assert res.period_s == pytest.approx(2 * np.pi / (omega * np.sqrt(1 - zeta**2)), rel=0.02)
    with pytest.raises(FitError, match="t_release"):
        fit_phugoid(t, y, 419.5)


def _released(rng: np.random.Generator, tau_s: float | None) -> tuple[np.ndarray, np.ndarray]:
    """300 s at 50 Hz after a release: phugoid (0.09 rad/s, 0.06) and a trim drift, plus
    white noise (``tau_s`` None) or first-order noise correlated over ``tau_s``."""
    t = np.arange(0.0, 300.0, 0.02)
    wd = 0.09 * np.sqrt(1 - 0.06**2)
    y = np.exp(-0.06 * 0.09 * t) * (2.0 * np.cos(wd * t) + 0.5 * np.sin(wd * t)) + 0.3 - 0.002 * t
    if tau_s is None:
        return t, y + 0.02 * rng.standard_normal(t.size)
    a = np.exp(-0.02 / tau_s)
    e = 0.02 * np.sqrt(1 - a * a) * rng.standard_normal(t.size)
    return t, y + signal.lfilter([1.0], [1.0, -a], e)


def test_white_noise_errors_are_the_textbook_ones():
    """For white noise the modelled covariance is s^2 (J^T J)^-1 (here computed apart)."""
    rng = np.random.default_rng(11)
    ratios = []
    for _ in range(10):
        t, y = _released(rng, None)
        res = fit_phugoid(t, y, 0.0)
        wd = res.omega_ph * np.sqrt(1 - res.zeta_ph**2)
        h = 1e-6
        def model(z: float, w: float, t=t, y=y) -> np.ndarray:
            d = w * np.sqrt(1 - z**2)
            e = np.exp(-z * w * t)
            b = np.column_stack([e * np.cos(d * t), e * np.sin(d * t), np.ones_like(t), t])
            return b @ np.linalg.lstsq(b, y, rcond=None)[0]
        e = np.exp(-res.zeta_ph * res.omega_ph * t)
        jac = np.column_stack([
            (model(res.zeta_ph + h, res.omega_ph) - model(res.zeta_ph - h, res.omega_ph)) / 2 / h,
            (model(res.zeta_ph, res.omega_ph + h) - model(res.zeta_ph, res.omega_ph - h)) / 2 / h,
            e * np.cos(wd * t), e * np.sin(wd * t), np.ones_like(t), t])
        r = y - model(res.zeta_ph, res.omega_ph)
        cov = np.linalg.inv(jac.T @ jac) * (r @ r) / (t.size - 6)
        ratios.append([res.zeta_ph_stderr / np.sqrt(cov[0, 0]),
                       res.omega_ph_stderr / np.sqrt(cov[1, 1])])
    assert np.mean(ratios, axis=0) == pytest.approx([1.0, 1.0], abs=0.07)


def test_coloured_noise_errors_cover_the_truth():
    """Noise correlated over 3 s (turbulence, the short period in the residual): the
    textbook errors were 18x too small and held the truth 8 % of the time; the modelled
    noise covariance (benchmarks/phugoid_coverage.py: 88-90 % at 100 runs)."""
    rng = np.random.default_rng(5)
    err, se = [], []
    for _ in range(40):
        t, y = _released(rng, 3.0)
        res = fit_phugoid(t, y, 0.0)
        err.append(res.omega_ph - 0.09)
        se.append(res.omega_ph_stderr)
    err, se = np.array(err), np.array(se)
    assert np.mean(np.abs(err) < 1.96 * se) >= 0.8
    assert 0.8 <= np.std(err) / np.mean(se) <= 1.35


def test_noise_as_slow_as_the_phugoid_gives_cautious_errors_and_says_so():
    """140 s (two periods) with noise correlated over 30 s: the trend and the oscillation
    absorb the noise, the model's correction does not settle in most records, and those
    say so (and carry larger errors than the settled ones of 300 s with 3 s noise)."""
    rng = np.random.default_rng(3)
    unsettled = []
    for _ in range(10):
        t = np.arange(0.0, 140.0, 0.02)
        wd = 0.09 * np.sqrt(1 - 0.06**2)
        y = np.exp(-0.0054 * t) * (2 * np.cos(wd * t) + 0.5 * np.sin(wd * t)) + 0.3 - 0.002 * t
        a = np.exp(-0.02 / 30.0)
        y = y + signal.lfilter([1.0], [1.0, -a], 0.05 * np.sqrt(1 - a * a)
                               * rng.standard_normal(t.size))
        res = fit_phugoid(t, y, 0.0)
        if not res.errors_settled:
            unsettled.append(res)
            assert "cautious" in res.message
    assert len(unsettled) >= 5
    settled = fit_phugoid(*_released(np.random.default_rng(5), 3.0), 0.0)
    assert settled.errors_settled and "cautious" not in settled.message
    assert min(r.omega_ph_stderr for r in unsettled) > settled.omega_ph_stderr


def test_the_grid_start_is_the_per_point_least_squares_minimum():
    """The vectorised grid (projection off the trend, 2x2 normal equations) picks the grid
    point that one ``lstsq`` per point would pick, here on a record short enough that
    nothing is thinned."""
    from fqcheck.loes.phugoid import _grid_start

    rng = np.random.default_rng(7)
    t = np.arange(0.0, 150.0, 0.1)
    y = (np.exp(-0.011 * t) * (0.8 * np.cos(0.105 * t) - 0.3 * np.sin(0.105 * t))
         + 0.1 - 0.001 * t + 0.05 * rng.standard_normal(t.size))
    grid = np.geomspace(2 * np.pi / t[-1], 0.6, 120)
    best = (np.inf, 0.0, 0.0)
    for zeta in (0.0, 0.05, 0.15, 0.3):
        for wd in grid:
            om = wd / np.sqrt(1 - zeta**2)
            e = np.exp(-zeta * om * t)
            basis = np.column_stack([e * np.cos(wd * t), e * np.sin(wd * t), np.ones_like(t), t])
            coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
            rss = float(np.sum((y - basis @ coef) ** 2))
            if rss < best[0]:
                best = (rss, zeta, om)
    zeta0, om0 = _grid_start(t, y, grid)
    assert (zeta0, om0) == pytest.approx(best[1:], rel=1e-12)


def test_sidpac_fdoe_time_history_to_pitch_rate_sp():
    """Time history to LOES with fqcheck's own estimator, noisy channel ``z``.

    True q/u = (0.4 s + 0.1) e^(-0.2 s)/(s^2 + 0.9 s + 2): omega_sp 1.414, zeta_sp 0.318,
    1/T_theta2 0.25, tau 0.2 (SIDPAC README). Composite H1 on a log grid holding the 20
    cost points; fit range 0.3-6 rad/s (inside the 0.13-12.6 rad/s sweep)."""
    from scipy.io import loadmat

    d = loadmat(sidpac_file("fdoe_example.mat"))
    u, z, fs = d["u"].ravel(), d["z"].ravel(), 32.0
    history = TimeHistory("fdoe", np.arange(len(u)) / fs, fs,
                          {"u": Channel("u", u, "cm"), "q": Channel("q", z, "deg/s")})
    fit_range = (0.3, 6.0)
    cost_points = np.logspace(np.log10(fit_range[0]), np.log10(fit_range[1]), 20)
    grid = np.unique(np.concatenate([log_grid(0.1, 12.0), cost_points]))
    fr = identify(history, "u", "q", omega=grid)
    res = fit([fr], "pitch_rate_sp", fit_range)
    assert res.converged and res.rating == "good"
    assert res.value("omega_sp") == pytest.approx(1.414, rel=0.03)
    assert abs(res.value("zeta_sp") - 0.318) < 0.03
    assert abs(res.value("tau") - 0.2) < 0.015
    w, dg, dp = mismatch(res, fr, 0)
    assert w.min() >= 0.3 * (1 - 1e-9) and w.max() <= 6.0 * (1 + 1e-9)
    assert len(w) == len(dg) == len(dp) > 20
