"""Simultaneous fits (shared denominator) and parameter uncertainty."""

from __future__ import annotations

import numpy as np
import pytest
from loes_helpers import model_response

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes import convention, fit, fit_report

DEN = {"zeta_ph": 0.08, "omega_ph": 0.12, "zeta_sp": 0.6, "omega_sp": 1.5}
Q = {"K": 2.0, "inv_T_theta1": 0.05, "inv_T_theta2": 0.8, "tau": 0.1, **DEN}
NZ = {"K": 0.05, "inv_T_nz1": 0.03, "inv_T_nz2": 0.2, "inv_T_nz3": 2.0, "inv_T_nz4": 6.0,
      "tau": 0.12, **DEN}


def test_q_and_nz_share_the_denominator():
    q = model_response("pitch_rate_4th", Q, 0.05, 10, name="q")
    nz = model_response("normal_accel_4th", NZ, 0.05, 10, name="nz")
    res = fit([q, nz], ["pitch_rate_4th", "normal_accel_4th"], (0.05, 10),
              fixed={"zeta_ph": 0.08, "omega_ph": 0.12})
    assert res.responses == ("q", "nz")
    assert res.form == "pitch_rate_4th+normal_accel_4th"
    for n, v in DEN.items():
        assert res.value(n) == pytest.approx(v, rel=1e-5)
    for n in ("K", "inv_T_theta1", "inv_T_theta2", "tau"):
        assert res.value(f"q.{n}") == pytest.approx(Q[n], rel=1e-5)
    for n in ("K", "inv_T_nz1", "inv_T_nz2", "inv_T_nz3", "inv_T_nz4", "tau"):
        assert res.value(f"nz.{n}") == pytest.approx(NZ[n], rel=1e-5)
    assert len(res.per_response) == 2
    assert res.cost == pytest.approx(sum(r.cost for r in res.per_response))
    np.testing.assert_allclose(res.evaluate(nz.omega, 1), nz.H, rtol=1e-5)
    assert "q.K" in fit_report(res)


def test_bare_name_in_fixed_applies_to_every_response():
    sp = {"zeta_sp": 0.7, "omega_sp": 1.2}
    q = model_response("pitch_rate_sp", {"K": 0.4, "inv_T_theta2": 0.6, "tau": 0.0, **sp},
                       0.1, 10, name="q")
    a = model_response("alpha_sp", {"K": 0.3, "tau": 0.0, **sp}, 0.1, 10, name="alpha")
    res = fit([q, a], ["pitch_rate_sp", "alpha_sp"], (0.1, 10), fixed={"tau": 0.0})
    assert res.params["q.tau"].fixed and res.params["alpha.tau"].fixed
    assert res.value("omega_sp") == pytest.approx(1.2, rel=1e-6)
    assert res.value("alpha.K") == pytest.approx(0.3, rel=1e-6)
    res2 = fit([q, a], ["pitch_rate_sp", "alpha_sp"], (0.1, 10), fixed={"q.tau": 0.0})
    assert res2.params["q.tau"].fixed and not res2.params["alpha.tau"].fixed
    with pytest.raises(FitError, match="share one denominator"):
        fit([q, a], ["pitch_rate_sp", "roll_rate"], (0.1, 10))


def test_share_makes_one_parameter_of_all_responses():
    """Both responses generated with one delay (0.1 s): shared, it is one parameter 'tau'."""
    q = model_response("pitch_rate_4th", Q, 0.05, 10, name="q")
    nz = model_response("normal_accel_4th", {**NZ, "tau": 0.1}, 0.05, 10, name="nz")
    res = fit([q, nz], ["pitch_rate_4th", "normal_accel_4th"], (0.05, 10),
              fixed={"zeta_ph": 0.08, "omega_ph": 0.12}, share=("tau",))
    assert "tau" in res.params and "q.tau" not in res.params and "nz.tau" not in res.params
    assert res.value("tau") == pytest.approx(0.1, rel=1e-6)
    assert res.value("omega_sp") == pytest.approx(1.5, rel=1e-6)
    with pytest.raises(FitError, match="cannot share 'inv_T_theta2'") as exc:
        fit([q, nz], ["pitch_rate_4th", "normal_accel_4th"], (0.05, 10),
            share=("inv_T_theta2",))
    assert exc.value.key == "share.inv_T_theta2"
    with pytest.raises(FitError, match="only a simultaneous fit"):
        fit([q], "pitch_rate_4th", (0.05, 10), share=("tau",))


def _noisy(eps: float, seed: int) -> FrequencyResponse:
    """Eq. 6 with multiplicative noise exp(eps (n1 + j n2)): gain sigma 8.686 eps dB and
    phase sigma 57.3 eps deg, exactly the random-error model of the fit."""
    clean = model_response("second_order", {"K": 400, "zeta": 0.41, "omega": 20.4,
                                            "tau": 0.012}, 0.3, 30)
    r = np.random.default_rng(seed)
    n = len(clean.omega)
    H = clean.H * np.exp(eps * (r.standard_normal(n) + 1j * r.standard_normal(n)))
    return FrequencyResponse("col", "F", "d", clean.omega, H, np.full(n, 0.9), np.full(n, eps))


def test_standard_errors_match_monte_carlo_scatter():
    eps = 0.02
    fits = [fit([_noisy(eps, s)], "second_order", (0.3, 30)) for s in range(40)]
    for n in ("zeta", "omega", "tau"):
        vals = np.array([f.value(n) for f in fits])
        se = np.median([f.params[n].stderr for f in fits])
        assert 0.7 < np.std(vals, ddof=1) / se < 1.4, n
    assert "random error" in fits[0].message
    assert fits[0].correlation.shape == (4, 4)
    assert np.allclose(np.diag(fits[0].correlation), 1.0)


def test_residual_variance_used_without_random_error_and_conventions():
    fr = _noisy(0.02, 1)
    unknown = FrequencyResponse(fr.name, fr.input, fr.output, fr.omega, fr.H, fr.coherence,
                                np.full(len(fr.omega), np.nan))
    res = fit([unknown], "second_order", (0.3, 30))
    assert "residual variance" in res.message
    assert np.isfinite(res.params["omega"].stderr) and res.params["omega"].stderr > 0
    # cifer: 20/n normalisation with coherence weight W(0.9) = [1.58 (1 - e^-0.9)]^2
    c = convention("cifer")
    rc = fit([unknown], "second_order", (0.3, 30), convention=c)
    w = (1.58 * (1 - np.exp(-0.9))) ** 2
    r = rc.per_response[0]
    manual = (20 / 20) * w * np.sum(r.mismatch_gain_db**2 + 0.01745 * r.mismatch_phase_deg**2)
    assert rc.cost == pytest.approx(manual, rel=1e-9)
    # MIL-STD-1797A App. B: (20/n) sum [dG^2 + 0.02 dphi^2]; 0.0175 is the Dryden toolbox's
    assert (convention("mil1797a").K, convention("mil1797a").normalise_20_over_n) == (0.02, True)
    assert (convention("dryden").K, convention("dryden").normalise_20_over_n) == (0.0175, True)
    assert convention("seed", n_points=30).n_points == 30
    with pytest.raises(FitError, match="did you mean 'cifer'"):
        convention("cifre")
