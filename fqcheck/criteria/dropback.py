"""Gibson dropback: attitude dropback after a step-and-release of the pitch-rate LOES.

q/F = K (s + 1/T_theta2) e^(-tau s) / (s^2 + 2 zeta_sp omega_sp s + omega_sp^2).

Closed form (derived, checked by the simulation below):
DB/q_ss = T_theta2 - 2 zeta_sp/omega_sp - tau,
where DB is the attitude at the moment the input is released minus the final attitude,
after a step held until the response is steady. (During the hold theta -> q_ss (t - L)
with L = 2 zeta/omega + tau - T_theta2, while the final attitude is q_ss times the hold
time, so DB = -q_ss L.) The peak-rate ratio q_m/q_ss comes from the simulated step.
Also simulated: the step-and-release itself (scipy lsim), DB read from the attitude history.

Satisfactory precision-tracking region in (DB/q_ss, q_m/q_ss): (0,1), (0,3), (0.055,3),
(0.3,1) (Gibson, AGARD-CP-333; as TU Delft's AE4301 code and Hendarko, ICAS 2002, give it).
A pass/fail criterion: Verdict.level is None; level_uncertain says whether the outcome
could change within +/- 1 stderr of the LOES parameters.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from fqcheck.criteria._common import (
    as_polygon,
    base_from,
    boundaries_for,
    finish,
    level_uncertainty,
    missing,
    not_evaluated,
    point_in_polygon,
    polygon_margin,
)
from fqcheck.criteria._levels import alternative_outcomes
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.errors import SpecError

if TYPE_CHECKING:
    from scipy import signal

ID = "dropback"
TITLE = "Gibson attitude dropback and pitch-rate overshoot (DB/q_ss, q_m/q_ss)"
REFERENCES = ("Gibson, AGARD-CP-333 (1982): dropback satisfactory region",
              "DB/q_ss = T_theta2 - 2 zeta_sp/omega_sp - tau (derived, checked by simulation)")
PREFIXES = ("dropback",)
KEY = "dropback.satisfactory.region"
PARAMS = ("inv_T_theta2", "zeta_sp", "omega_sp", "tau")
MAX_SAMPLES = 2_000_000  # of the simulated step-and-release (usually ~10 000)


def dropback_closed_form(inv_T_theta2: float, zeta_sp: float, omega_sp: float,
                         tau: float) -> float:
    """DB/q_ss = T_theta2 - 2 zeta_sp/omega_sp - tau, in s."""
    return 1.0 / inv_T_theta2 - 2.0 * zeta_sp / omega_sp - tau


def _rational(inv_T_theta2: float, zeta_sp: float, omega_sp: float) -> signal.TransferFunction:
    # unit steady state: (T_theta2 s + 1) / (s^2/w^2 + 2 zeta s/w + 1)
    from scipy import signal  # imported here: `fqcheck validate` loads no scipy

    return signal.TransferFunction([1.0 / inv_T_theta2, 1.0],
                                   [1.0 / omega_sp**2, 2.0 * zeta_sp / omega_sp, 1.0])


def _settling_time(zeta_sp: float, omega_sp: float) -> float:
    poles = np.roots([1.0, 2.0 * zeta_sp * omega_sp, omega_sp**2])
    slowest = float(np.min(-poles.real))
    return 1.0 / slowest


def peak_rate_ratio(inv_T_theta2: float, zeta_sp: float, omega_sp: float) -> float:
    """q_m/q_ss: peak of the unit step response of the rational part (delay only shifts)."""
    ts = _settling_time(zeta_sp, omega_sp)
    t = np.linspace(0.0, 15.0 * ts, 6001)
    from scipy import signal

    _, y = signal.step(_rational(inv_T_theta2, zeta_sp, omega_sp), T=t)
    return float(max(np.max(y), 1.0))


def simulate_step_release(
    inv_T_theta2: float, zeta_sp: float, omega_sp: float, tau: float,
    hold_s: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(time_s, q, theta, t_release) of a unit step held ``hold_s`` then released.

    q_ss = 1; the delay is applied to the input; theta integrates q (trapezoid).
    """
    ts = _settling_time(zeta_sp, omega_sp)
    hold = hold_s if hold_s is not None else 15.0 * ts + tau
    dt = min(ts, 1.0 / omega_sp) / 200.0
    if tau > 0:  # delay and hold on the grid, so the zero-order-hold input is exact
        dt = tau / math.ceil(tau / dt)
    hold = round(hold / dt) * dt
    t_on = 0.0
    t_end = t_on + hold + 15.0 * ts + tau
    n = round(t_end / dt) + 1 if math.isfinite(t_end / dt) else math.inf
    if not 2 <= n <= MAX_SAMPLES:
        raise ValueError(f"the simulated step-and-release would take {n:.3g} samples "
                         f"(at most {MAX_SAMPLES})")
    t = np.arange(0, n) * dt
    u = ((t >= t_on + tau - dt / 2) & (t < t_on + tau + hold - dt / 2)).astype(float)
    from scipy import signal

    _, q, _ = signal.lsim(_rational(inv_T_theta2, zeta_sp, omega_sp), U=u, T=t, interp=False)
    theta = np.concatenate(([0.0], np.cumsum(0.5 * (q[1:] + q[:-1]) * dt)))
    return t, q, theta, t_on + hold


def dropback_from_history(time_s: np.ndarray, theta: np.ndarray, t_release: float,
                          q_ss: float = 1.0) -> float:
    """DB/q_ss = (theta at input release - final theta) / q_ss, in s."""
    th_rel = float(np.interp(t_release, time_s, theta))
    return (th_rel - float(theta[-1])) / q_ss


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    miss = missing(inputs, PARAMS)
    if miss:
        return not_evaluated(id, ID, inputs, options,
                             f"dropback needs the pitch LOES parameter(s) {', '.join(miss)}.")
    v0 = {n: inputs.value(n) for n in PARAMS}
    if not (v0["inv_T_theta2"] > 0 and v0["omega_sp"] > 0 and v0["zeta_sp"] > 0):  # type: ignore[operator]
        return not_evaluated(id, ID, inputs, options,
                             "dropback needs a stable short period and 1/T_theta2 > 0 "
                             f"(got {v0}).")
    if not v0["tau"] >= 0:  # type: ignore[operator]
        return not_evaluated(id, ID, inputs, options,
                             f"dropback needs a delay tau >= 0 (got {v0['tau']:g} s).")
    ref = bset.get(KEY)
    if ref is None:
        raise SpecError("missing the dropback region", key=KEY)
    poly = as_polygon(ref)

    def point(v: Mapping[str, float]) -> tuple[float, float]:
        db = dropback_closed_form(v["inv_T_theta2"], v["zeta_sp"], v["omega_sp"], v["tau"])
        if v["inv_T_theta2"] <= 0 or v["zeta_sp"] <= 0 or v["omega_sp"] <= 0:
            return db, math.nan
        return db, peak_rate_ratio(v["inv_T_theta2"], v["zeta_sp"], v["omega_sp"])

    def inside(v: Mapping[str, float]) -> bool:
        x, y = point(v)
        return math.isfinite(y) and point_in_polygon(x, y, poly)

    base = base_from(inputs, PARAMS)
    x, y = point(v0)  # type: ignore[arg-type]
    try:
        t, _, theta, t_rel = simulate_step_release(*(v0[n] for n in PARAMS))  # type: ignore[arg-type]
    except ValueError as exc:
        return not_evaluated(id, ID, inputs, options, f"dropback: {exc}.")
    db_sim = dropback_from_history(t, theta, t_rel)
    passed = point_in_polygon(x, y, poly)
    uncertain, _ = level_uncertainty(base, inside, passed)
    margin, munits, per = polygon_margin(x, y, poly, ("db_over_qss", "qm_over_qss"), ("s", "-"))
    where = "inside" if passed else "outside"

    def outcome(name: str, alt: BoundaryRef) -> tuple[int | None, bool]:
        return None, point_in_polygon(x, y, as_polygon(alt))

    alternatives = alternative_outcomes([ref], outcome, (None, passed))
    v = Verdict(
        id=id, criterion=ID, subject=inputs.subject, subject_kind=inputs.subject_kind,
        values={"db_over_qss": x, "db_over_qss_simulated": db_sim, "qm_over_qss": y,
                "T_theta2": 1.0 / v0["inv_T_theta2"]},  # type: ignore[operator]
        passed=passed, level=None, required_level=None, margin=margin, margin_units=munits,
        boundaries=(ref,), level_uncertain=uncertain,
        reason=f"DB/q_ss {x:.3f} s, q_m/q_ss {y:.2f}: {where} Gibson's satisfactory region",
        details={"label": inputs.label, "x": x, "y": y, "margins": per,
                 "stderrs": {k: s for k, (_, s) in base.items() if math.isfinite(s)}},
    )
    return finish(v, [ref], options, alternatives)
