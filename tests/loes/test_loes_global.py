"""Global search, ill-posedness, branch alignment, coherence, errors, failure handling."""

from __future__ import annotations

import numpy as np
import pytest
from loes_helpers import grid, model_response

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes import fit, fit_report, mismatch
from fqcheck.loes import fitting as fit_module
from fqcheck.loes.forms import get_form

TRUTH4 = {"K": 2.0, "inv_T_theta1": 0.05, "inv_T_theta2": 0.8, "zeta_ph": 0.08,
          "omega_ph": 0.12, "zeta_sp": 0.6, "omega_sp": 1.5, "tau": 0.1}


def _hos(lo: float, hi: float) -> FrequencyResponse:
    """A high-order system: Eq. 4 airframe x actuator 20/(s+20) x 2nd-order filter
    (zeta 0.7, 25 rad/s) x e^(-0.05 s)."""
    w = grid(lo, hi)
    s = 1j * w
    H = (get_form("pitch_rate_4th").response(w, {**TRUTH4, "tau": 0.05})
         * 20 / (s + 20) * 625 / (s * s + 35 * s + 625))
    return FrequencyResponse("q", "dcc", "q", w, H, np.ones_like(w), np.zeros_like(w))


def test_fifty_random_starts_reach_one_minimum():
    fr = _hos(0.05, 10)
    rng = np.random.default_rng(50)
    costs, wsp = [], []
    for k in range(50):
        init = {"inv_T_theta1": 10 ** rng.uniform(-2, 0), "inv_T_theta2": 10 ** rng.uniform(-1, 1),
                "zeta_ph": rng.uniform(0, 1), "omega_ph": 10 ** rng.uniform(-1.5, 0.5),
                "zeta_sp": rng.uniform(0.1, 1.5), "omega_sp": 10 ** rng.uniform(-0.5, 1),
                "tau": rng.uniform(0, 0.5), "K": 10 ** rng.uniform(-1, 1)}
        res = fit([fr], "pitch_rate_4th", (0.05, 10), initial=init, seed=k)
        assert res.converged
        costs.append(res.cost)
        wsp.append(res.value("omega_sp"))
    costs = np.array(costs)
    assert costs.max() - costs.min() < 1e-6, costs
    assert 0 < costs.min() < 25  # a real (high-order) mismatch, rated good
    assert np.ptp(wsp) < 1e-4
    # the extra lag of actuator and filter appears as equivalent delay
    assert res.value("tau") > 0.05


def test_ill_posed_flagged_when_roots_cancel():
    # pure delay fitted with first-over-first, zero and pole free: any zero = pole fits
    fr = model_response("first_over_first", {"K": 1, "zero": 5, "pole": 5, "tau": 0.03}, 0.3, 10)
    res = fit([fr], "first_over_first", (0.3, 10))
    assert res.ill_posed
    assert any("ill-posed" in w for w in res.warnings)
    assert res.params["tau"].value == pytest.approx(0.03, rel=1e-3)
    well = fit([fr], "first_over_first", (0.3, 10), fixed={"zero": 5})
    assert not well.ill_posed and well.n_best_basin >= 1


def test_branch_offset_is_not_a_mismatch():
    # phase at the range start is -253 deg: the measured unwrapped phase starts at +107
    truth = {"K": 5.0, "inv_T_R": 1.5, "tau": 0.3}
    fr = model_response("roll_rate", truth, 10, 30)
    assert fr.phase_deg[0] > 0
    res = fit([fr], "roll_rate", (10, 30))
    assert res.cost < 1e-12
    assert res.value("tau") == pytest.approx(0.3, rel=1e-6)
    w, dg, dp = mismatch(res, fr, 0)
    assert len(w) == len(fr.omega) and np.abs(dp).max() < 1e-6 and np.abs(dg).max() < 1e-8


def test_incoherent_points_are_ignored_and_too_few_raise():
    truth = {"K": 400.0, "zeta": 0.41, "omega": 20.4, "tau": 0.012}
    clean = model_response("second_order", truth, 0.3, 30)
    H = clean.H.copy()
    coh = np.ones_like(clean.omega)
    bad = np.arange(len(H)) % 10 == 5  # never a cost point
    H[bad] *= 3.0 * np.exp(1j)
    coh[bad] = 0.3
    fr = FrequencyResponse("x", "F", "d", clean.omega, H, coh, np.zeros_like(coh))
    res = fit([fr], "second_order", (0.3, 30))
    assert res.value("omega") == pytest.approx(20.4, rel=1e-6)
    w, _, _ = mismatch(res, fr, 0)
    assert len(w) == int((~bad).sum())
    with pytest.raises(FitError, match=r"\[0.3, 30\]"):
        fit([fr], "second_order", (0.3, 30), coherence_threshold=1.01)


def test_names_are_checked_with_suggestions():
    fr = model_response("second_order", {"K": 1, "zeta": 0.5, "omega": 2, "tau": 0}, 0.3, 30)
    with pytest.raises(FitError, match="did you mean 'zeta'"):
        fit([fr], "second_order", (0.3, 30), fixed={"zetta": 0.5})
    with pytest.raises(FitError, match="valid parameters: K, zeta, omega, tau"):
        fit([fr], "second_order", (0.3, 30), bounds={"w": (1, 3)})
    with pytest.raises(FitError, match="unknown LOES form"):
        fit([fr], "second_ordre", (0.3, 30))
    with pytest.raises(FitError, match="range"):
        fit([fr], "second_order", (30, 0.3))


def test_optimizer_failure_is_a_result_not_an_exception(monkeypatch):
    fr = model_response("second_order", {"K": 1, "zeta": 0.5, "omega": 2, "tau": 0}, 0.3, 30)

    def broken(*a, **k):
        raise ValueError("residuals are not finite in the initial point")

    monkeypatch.setattr(fit_module, "least_squares", broken)
    res = fit([fr], "second_order", (0.3, 30))
    assert not res.converged and res.rating == "poor"
    assert "not finite" in res.message
    assert "did not converge" in fit_report(res)


def test_bounds_and_physics_warnings():
    truth = {"K": 400.0, "zeta": 0.41, "omega": 20.4, "tau": 0.012}
    fr = model_response("second_order", truth, 0.3, 30)
    res = fit([fr], "second_order", (0.3, 30), bounds={"omega": (1, 15)})
    assert res.params["omega"].at_bound and res.params["omega"].value == pytest.approx(15)
    assert any("upper bound" in w for w in res.warnings)
    assert "(at bound)" in fit_report(res)
    # an unstable truth with bounds that allow it is fitted and flagged
    fr2 = model_response("second_order", {**truth, "zeta": -0.1}, 0.3, 30)
    res2 = fit([fr2], "second_order", (0.3, 30))
    assert res2.value("zeta") == pytest.approx(-0.1, rel=1e-5)
    assert any("unstable" in w for w in res2.warnings)
    fr3 = model_response("second_order", {**truth, "tau": -0.02}, 0.3, 30)
    res3 = fit([fr3], "second_order", (0.3, 30), bounds={"tau": (-0.1, 1)})
    assert any("negative delay" in w for w in res3.warnings)
