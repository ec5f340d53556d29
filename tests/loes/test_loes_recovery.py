"""Noise-free data from every form, random fixed/free subsets: parameters to 1e-4."""

from __future__ import annotations

import numpy as np
import pytest
from loes_helpers import model_response

from fqcheck.loes import fit, fit_report

# truth (ascending within exchangeable groups, as the fit labels them) and fit range
CASES = {
    "second_order": ({"K": 400.0, "zeta": 0.41, "omega": 20.4, "tau": 0.012}, (0.3, 30)),
    "first_over_first": ({"K": 1.3, "zero": 2.0, "pole": 8.0, "tau": 0.05}, (0.3, 30)),
    "pitch_rate_sp": ({"K": 0.4, "inv_T_theta2": 0.25, "zeta_sp": 0.318, "omega_sp": 1.414,
                       "tau": 0.2}, (0.1, 10)),
    "normal_accel_sp": ({"K": 2.5, "zeta_sp": 0.7, "omega_sp": 1.2, "tau": 0.1}, (0.1, 10)),
    "alpha_sp": ({"K": 1.5, "zeta_sp": 0.55, "omega_sp": 2.0, "tau": 0.08}, (0.1, 10)),
    "pitch_rate_4th": ({"K": 2.0, "inv_T_theta1": 0.05, "inv_T_theta2": 0.8, "zeta_ph": 0.08,
                        "omega_ph": 0.12, "zeta_sp": 0.6, "omega_sp": 1.5, "tau": 0.1},
                       (0.05, 10)),
    "normal_accel_4th": ({"K": 0.05, "inv_T_nz1": 0.03, "inv_T_nz2": 0.2, "inv_T_nz3": 2.0,
                          "inv_T_nz4": 6.0, "zeta_ph": 0.08, "omega_ph": 0.12, "zeta_sp": 0.6,
                          "omega_sp": 1.5, "tau": 0.1}, (0.05, 10)),
    "roll_rate": ({"K": 5.0, "inv_T_R": 1.5, "tau": 0.1}, (0.3, 20)),
    "bank_angle": ({"K": 5.0, "inv_T_R": 1.5, "tau": 0.1}, (0.3, 20)),
    "roll_full": ({"K": 5.0, "zeta_phi": 0.15, "omega_phi": 1.1, "inv_T_S": 0.03,
                   "inv_T_R": 1.8, "zeta_d": 0.12, "omega_d": 1.3, "tau": 0.1}, (0.01, 10)),
    "sideslip_full": ({"K": 0.1, "inv_T_b1": 0.05, "inv_T_b2": 0.8, "inv_T_b3": 15.0,
                       "inv_T_S": 0.03, "inv_T_R": 1.8, "zeta_d": 0.12, "omega_d": 1.3,
                       "tau": 0.1}, (0.01, 30)),
}


def _subsets(form: str, truth: dict[str, float]) -> list[dict[str, float]]:
    """All free, plus two seeded random fixed subsets (the gain always free)."""
    rng = np.random.default_rng(sum(map(ord, form)))
    names = [n for n in truth if n != "K"]
    out: list[dict[str, float]] = [{}]
    for _ in range(2):
        mask = rng.random(len(names)) < 0.4
        out.append({n: truth[n] for n, m in zip(names, mask, strict=True) if m})
    return out


@pytest.mark.parametrize("form", sorted(CASES))
def test_recovers_every_form(form):
    truth, rng = CASES[form]
    fr = model_response(form, truth, *rng)
    for fixed in _subsets(form, truth):
        res = fit([fr], form, rng, fixed=fixed)
        assert res.converged, res.message
        assert res.cost < 1e-10, fit_report(res)
        for n, v in truth.items():
            p = res.params[n]
            assert p.fixed == (n in fixed)
            assert p.value == pytest.approx(v, rel=1e-4), f"{form} {n} fixed={fixed}"
        # the fitted LOES reproduces the data; rating of a perfect fit is good
        np.testing.assert_allclose(res.evaluate(fr.omega, 0), fr.H, rtol=1e-5)
        assert res.rating == "good"


def test_seed_simona_motion_fit_only_delay_free():
    # pure delay e^(-0.012 s); first over first with pole = zero = 100 fixed (seed SIMONA)
    truth = {"K": 1.0, "zero": 100.0, "pole": 100.0, "tau": 0.012}
    fr = model_response("first_over_first", truth, 0.3, 10)
    res = fit([fr], "first_over_first", (0.3, 10), fixed={"zero": 100, "pole": 100, "K": 1})
    assert res.params["tau"].value == pytest.approx(0.012, rel=1e-6)
    assert [n for n, p in res.params.items() if not p.fixed] == ["tau"]
