"""Dropback closed form against a simulated step-and-release of the pitch-rate LOES."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from fqcheck.criteria import CriterionInputs, evaluate
from fqcheck.criteria.dropback import dropback_closed_form, simulate_step_release


def _lsim_dropback(inv_T2: float, zeta: float, wn: float, tau: float) -> tuple[float, float]:
    """(DB/q_ss, q_m/q_ss) measured on the attitude history of an independent lsim run."""
    K = 2.5  # any gain: q_ss = K / (T_theta2 wn^2) * wn^2 ... measured, not assumed
    sys = signal.lti([K, K * inv_T2], [1.0, 2 * zeta * wn, wn**2])
    dt = 1e-3
    t = np.arange(0.0, 60.0, dt)
    t_rel = 25.0
    u = ((t >= tau) & (t < t_rel + tau)).astype(float)  # input delayed by tau
    _, q, _ = signal.lsim(sys, u, t, interp=False)
    theta = np.concatenate(([0.0], np.cumsum((q[1:] + q[:-1]) / 2) * dt))
    q_ss = q[int((t_rel - 1.0) / dt)]
    db = (np.interp(t_rel, t, theta) - theta[-1]) / q_ss
    return float(db), float(q.max() / q_ss)


@pytest.mark.parametrize(("inv_T2", "zeta", "wn", "tau"), [
    (0.8, 0.7, 2.0, 0.1), (1.25, 0.7, 3.0, 0.1), (3.0, 0.5, 2.0, 0.0), (0.6, 1.1, 2.5, 0.15)])
def test_closed_form_matches_simulation(inv_T2: float, zeta: float, wn: float, tau: float) -> None:
    db_sim, qm_sim = _lsim_dropback(inv_T2, zeta, wn, tau)
    db = dropback_closed_form(inv_T2, zeta, wn, tau)
    assert db == pytest.approx(db_sim, abs=2e-3)
    # the module's own simulation path agrees too
    t, _, theta, t_rel = simulate_step_release(inv_T2, zeta, wn, tau)
    assert (np.interp(t_rel, t, theta) - theta[-1]) == pytest.approx(db, abs=1e-4)
    v = evaluate("dropback", CriterionInputs(params={"inv_T_theta2": inv_T2, "zeta_sp": zeta,
                                                     "omega_sp": wn, "tau": tau}))
    assert v.values["db_over_qss"] == pytest.approx(db, rel=1e-12)
    assert v.values["db_over_qss_simulated"] == pytest.approx(db, abs=1e-4)
    assert v.values["qm_over_qss"] == pytest.approx(qm_sim, rel=1e-3)
