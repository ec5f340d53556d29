"""Bandwidth, w_180 and tau_p against closed forms and an independent brentq solution."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from fqcheck.criteria.bandwidth import bandwidth_parameters
from fqcheck.criteria.inputs import FrequencyData


def _grid() -> np.ndarray:
    return np.logspace(-2, 2.5, 1200)


@pytest.mark.parametrize("tau", [0.05, 0.1, 0.25])
def test_integrator_with_delay_closed_form(tau: float) -> None:
    # theta/F = K e^(-tau s)/s: phase = -90 - w tau (deg); w_180 = pi/(2 tau),
    # w_BW,phase = pi/(4 tau), w_BW,gain = w_180/10^(6/20); phi(2 w_180) = -270 so
    # tau_p = 90/(57.3 * 2 w_180) = tau/2 (with 57.3 = 180/pi), phase rate 360 tau deg/Hz.
    w = _grid()
    K = 3.0
    H = K * np.exp(-1j * w * tau) / (1j * w)
    bp = bandwidth_parameters(FrequencyData(w, H, output="theta"))
    w180 = math.pi / (2 * tau)
    assert bp.omega_180 == pytest.approx(w180, rel=2e-5)
    assert bp.omega_bw_phase == pytest.approx(math.pi / (4 * tau), rel=2e-5)
    assert bp.omega_bw_gain == pytest.approx(w180 / 10 ** (6 / 20), rel=2e-5)
    assert bp.gain_180_db == pytest.approx(20 * math.log10(K / w180), abs=1e-3)
    assert bp.tau_p == pytest.approx(tau / 2, rel=2e-5)
    assert bp.phase_rate_deg_per_hz == pytest.approx(360 * tau, rel=2e-5)
    assert bp.phase_rate_deg_per_hz == pytest.approx(720 * bp.tau_p, rel=1e-12)


def test_same_answer_from_pitch_rate() -> None:
    w = _grid()
    q = 2.0 * np.exp(-1j * w * 0.1)
    a = bandwidth_parameters(FrequencyData(w, q, output="q"))
    b = bandwidth_parameters(FrequencyData(w, q / (1j * w), output="theta"))
    assert a == b


@pytest.mark.parametrize(("zeta", "wn", "tau"), [(0.7, 4.0, 0.08), (0.3, 6.0, 0.05),
                                                  (1.2, 2.5, 0.12)])
def test_second_order_with_delay_against_brentq(zeta: float, wn: float, tau: float) -> None:
    # theta/F = wn^2 e^(-tau s) / (s (s^2 + 2 zeta wn s + wn^2)); closed form phase and gain
    def phase_deg(w: float) -> float:
        return -90.0 - math.degrees(w * tau) - math.degrees(
            math.atan2(2 * zeta * wn * w, wn**2 - w**2))

    def gain_db(w: float) -> float:
        return 20 * math.log10(wn**2 / (w * math.hypot(wn**2 - w**2, 2 * zeta * wn * w)))

    w180 = brentq(lambda w: phase_deg(w) + 180.0, 1e-3, 100.0)
    w135 = brentq(lambda w: phase_deg(w) + 135.0, 1e-3, w180)
    wgain = brentq(lambda w: gain_db(w) - gain_db(w180) - 6.0, 1e-3, w180)
    tau_p = -(phase_deg(2 * w180) + 180.0) / (math.degrees(1.0) * 2 * w180)

    w = _grid()
    s = 1j * w
    H = wn**2 * np.exp(-tau * s) / (s * (s**2 + 2 * zeta * wn * s + wn**2))
    bp = bandwidth_parameters(FrequencyData(w, H, output="theta"))
    assert bp.omega_180 == pytest.approx(w180, rel=1e-4)
    assert bp.omega_bw_phase == pytest.approx(w135, rel=1e-4)
    assert bp.omega_bw_gain == pytest.approx(wgain, rel=1e-4)
    assert bp.tau_p == pytest.approx(tau_p, rel=1e-3)


def test_gain_limited_flag_matches_closed_form() -> None:
    # a lightly damped mode near w_180 raises the gain there: gain bandwidth < phase bandwidth
    from fqcheck.criteria import CriterionInputs, evaluate

    zeta, wn, tau = 0.15, 3.0, 0.02
    w = _grid()
    s = 1j * w
    H = wn**2 * np.exp(-tau * s) / (s * (s**2 + 2 * zeta * wn * s + wn**2))
    v = evaluate("bandwidth", CriterionInputs(response=FrequencyData(w, H, output="theta")))
    phase = lambda x: (-90.0 - math.degrees(x * tau)  # noqa: E731
                       - math.degrees(math.atan2(2 * zeta * wn * x, wn**2 - x**2)))
    gain = lambda x: 20 * math.log10(wn**2 / (x * math.hypot(wn**2 - x**2, 2 * zeta * wn * x)))  # noqa: E731
    w180 = brentq(lambda x: phase(x) + 180, 1e-3, 100)
    w135 = brentq(lambda x: phase(x) + 135, 1e-3, w180)
    # the gain crosses g180 + 6 dB more than once: the one found searching down from w_180
    xs = np.logspace(-2, math.log10(w180), 20000)[::-1]
    g = np.array([gain(x) for x in xs]) - gain(w180) - 6
    i = int(np.argmax(g >= 0))
    wgain = brentq(lambda x: gain(x) - gain(w180) - 6, xs[i], xs[i - 1])
    assert (wgain < w135) is True
    assert v.values["gain_limited"] == 1.0
    assert v.values["omega_bw"] == pytest.approx(wgain, rel=1e-3)
    assert "gain-limited" in v.reason


def test_only_coherent_points_are_used() -> None:
    w = _grid()
    H = np.exp(-1j * w * 0.1) / (1j * w)
    coh = np.ones_like(w)
    bad = (w > 5) & (w < 30)
    H_bad = H.copy()
    H_bad[bad] *= np.exp(1j * 2.0)  # corrupted phase where the coherence is low
    coh[bad] = 0.3
    clean = bandwidth_parameters(FrequencyData(w, H, coh, output="theta"))
    dirty = bandwidth_parameters(FrequencyData(w, H_bad, coh, output="theta"))
    # the coherent points around the crossings are missing: interpolation across the gap in
    # log w of a phase linear in w errs, but the corrupted phase is not used
    assert dirty.omega_180 == pytest.approx(clean.omega_180, rel=0.05)
    strict = bandwidth_parameters(FrequencyData(w, H_bad, coh, output="theta"), threshold=0.2)
    assert abs(strict.omega_180 - clean.omega_180) > 0.1 * clean.omega_180
