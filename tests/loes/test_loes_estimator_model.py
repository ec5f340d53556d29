"""The fit's model of the estimate (kernel smoothing) and the statistically weighted objective.

Truths: a Gaussian-kernel average of an analytic response computed by dense quadrature;
finite differences of the analytic smoothed response; noise-free analytic data.
"""

from __future__ import annotations

import numpy as np
import pytest

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes import convention, fit, get_form, smoothing
from fqcheck.loes.cost import error_correlation, prepare, prepare_weighted
from tests.loes.loes_helpers import grid

FORM = get_form("pitch_rate_sp")
# np.trapezoid is numpy >= 2.0 (np.trapz before; numpy 1.26 is in the supported range)
_trapezoid = getattr(np, "trapezoid", None) or np.trapz  # type: ignore[attr-defined]

TRUE = {"K": 2.0, "inv_T_theta2": 0.9, "zeta_sp": 0.25, "omega_sp": 2.5, "tau": 0.1}


def _gauss_average(omega: np.ndarray, sd: np.ndarray) -> np.ndarray:
    """int N(v; omega, sd) H(v) dv by a dense trapezoid over +-6 sd."""
    out = []
    for w, s in zip(omega, sd, strict=True):
        v = np.linspace(w - 6 * s, w + 6 * s, 4001)
        k = np.exp(-0.5 * ((v - w) / s) ** 2)
        out.append(_trapezoid(k * FORM.response(v, TRUE), v) / _trapezoid(k, v))
    return np.asarray(out)


def test_smoothed_form_is_the_gaussian_kernel_average_near_a_light_mode():
    omega = np.linspace(1.5, 4.0, 11)
    sd = np.full(len(omega), 0.15)  # below the omega / 8 limit everywhere here
    exact = _gauss_average(omega, sd)
    H_s = np.exp(smoothing.log_response(FORM, omega, TRUE, sd))
    plain = FORM.response(omega, TRUE)
    err_s = np.max(np.abs(H_s / exact - 1))
    err_plain = np.max(np.abs(plain / exact - 1))
    assert err_plain > 0.04  # the resolution bias at the peak is several per cent
    assert err_s < 0.004  # the three-point quadrature removes it to a tenth of that


def test_smoothed_jacobian_matches_finite_differences():
    omega = np.linspace(0.5, 10.0, 25)
    sd = 0.05 * omega
    d = smoothing.dlog(FORM, omega, TRUE, sd)
    for p, v in TRUE.items():
        h = 1e-6 * max(abs(v), 1.0)
        up = smoothing.log_response(FORM, omega, {**TRUE, p: v + h}, sd)
        dn = smoothing.log_response(FORM, omega, {**TRUE, p: v - h}, sd)
        np.testing.assert_allclose(d[p], (up - dn) / (2 * h), rtol=1e-5, atol=1e-8)


def test_kernel_is_limited_to_an_eighth_of_the_frequency():
    omega = np.array([0.3])
    wide = smoothing.log_response(FORM, omega, TRUE, np.array([0.2]))
    limit = smoothing.log_response(FORM, omega, TRUE, np.array([0.3 / 8]))
    assert wide == pytest.approx(limit, rel=1e-12)


def _measured(sd_rel: float | None, eps: float = 0.02) -> FrequencyResponse:
    """Noise-free data: the form smoothed by a kernel of sd = sd_rel omega (as a composite
    records it in method), with a random error eps everywhere."""
    w = grid(0.5, 10.0)
    n = len(w)
    method: dict[str, object] = {}
    if sd_rel is None:
        H = FORM.response(w, TRUE)
    else:
        sd = sd_rel * w
        H = np.exp(smoothing.log_response(FORM, w, TRUE, sd))
        method["kernel_sd_rad_s"] = sd.tolist()
    return FrequencyResponse("q", "u", "q", w, H, np.full(n, 0.95), np.full(n, eps),
                             method=method)


@pytest.mark.parametrize("name", ["seed", "weighted"])
def test_fit_of_a_smoothed_estimate_recovers_the_form(name):
    fr = _measured(0.08)
    res = fit(fr, "pitch_rate_sp", (0.5, 10.0), convention=convention(name))
    for p, v in TRUE.items():
        assert res.value(p) == pytest.approx(v, rel=1e-4, abs=1e-6), p
    # the same data without the kernel recorded: the fit reads the smoothing as damping
    bare = FrequencyResponse(fr.name, fr.input, fr.output, fr.omega, fr.H, fr.coherence,
                             fr.random_error)
    biased = fit(bare, "pitch_rate_sp", (0.5, 10.0), convention=convention(name))
    assert biased.value("zeta_sp") - TRUE["zeta_sp"] > 0.005


def test_weighted_objective_keeps_the_seed_cost_and_rating():
    fr = _measured(None)
    seed = fit(fr, "pitch_rate_sp", (0.5, 10.0))
    w = fit(fr, "pitch_rate_sp", (0.5, 10.0), convention=convention("weighted"))
    assert w.convention.objective == "weighted" and w.convention.K == 0.02
    assert len(w.per_response[0].omega) == 20  # the rating's 20 cost points
    assert w.cost == pytest.approx(seed.cost, abs=1e-8) and w.rating == "good"
    assert "statistically weighted" in w.convention.describe()
    for p, v in TRUE.items():
        assert w.value(p) == pytest.approx(v, rel=1e-5, abs=1e-7)


def test_weighted_points_and_weights():
    """Every coherent grid point in the range; weight c_k / sigma_G^2 with c_k = 1 / sum_j
    R_kj; K = (8.686 / 57.3)^2 (the same eps_r in gain dB and phase deg)."""
    fr = _measured(0.02, eps=0.05)
    m = prepare_weighted(fr, "q", (0.5, 10.0), 0.6)
    assert len(m.omega) == len(fr.omega)
    R = error_correlation(m.omega, 0.02 * m.omega)
    np.testing.assert_allclose(m.weight, 1.0 / R.sum(axis=1) / (8.686 * 0.05) ** 2, rtol=1e-3)
    assert m.phase_weight == pytest.approx((20 / np.log(10) / (180 / np.pi)) ** 2)
    seed_points = prepare(fr, "q", (0.5, 10.0), convention("seed"), 0.6)
    assert len(seed_points.omega) == 20 and seed_points.correlation is not None


def test_weighted_objective_needs_the_random_error():
    w = grid(0.5, 10.0)
    model = FrequencyResponse("m", "u", "y", w, FORM.response(w, TRUE), np.ones(len(w)),
                              np.zeros(len(w)), source="model")
    with pytest.raises(FitError, match="random error"):
        fit(model, "pitch_rate_sp", (0.5, 10.0), convention=convention("weighted"))
    with pytest.raises(FitError, match="objective"):
        convention("seed", objective="maximum")


def test_error_correlation_model():
    w = np.array([1.0, 1.01, 2.0])
    R = error_correlation(w, np.array([0.05, 0.05, 0.05]))
    assert R[0, 1] == pytest.approx(np.exp(-0.01**2 / (4 * 0.05**2)))
    assert R[0, 2] < 1e-40 and np.all(np.diag(R) == 1.0)
    np.testing.assert_array_equal(error_correlation(w, np.zeros(3)), np.eye(3))
