"""Gibson phase rate of pitch attitude theta/F at the -180 deg crossover.

phase rate = -(phi(2 w_180) + 180) / ((2 w_180 - w_180) / (2 pi))   [deg/Hz]

the average rate of phase fall between w_180 and 2 w_180 (= 720 tau_p exactly: the
derivation in bandwidth.py); the local slope -d phi/d f at w_180 is reported as well. About
100 deg/Hz is Gibson's PIO-prone line (= tau_p 0.139 s; no transcription of it was found,
so the boundary is tagged unverified and a check on it is advisory). From the frequency
response, as for bandwidth (coherent points only, log-w interpolation). A pass/fail
criterion: Verdict.level is None.
"""

from __future__ import annotations

import math

import numpy as np

from fqcheck.criteria._common import (
    as_range,
    boundaries_for,
    finish,
    in_range,
    not_evaluated,
    range_margin,
)
from fqcheck.criteria._levels import alternative_outcomes
from fqcheck.criteria.bandwidth import attitude_response, bandwidth_parameters
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.errors import SpecError

ID = "phase_rate"
TITLE = "Gibson phase rate at the -180 deg crossover (PIO tendency)"
REFERENCES = ("Gibson phase-rate criterion, 100 deg/Hz PIO line (unverified)",)
PREFIXES = ("phase_rate",)
KEY = "phase_rate.pio.phase_rate"


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    if inputs.response is None:
        return not_evaluated(id, ID, inputs, options,
                             "phase rate needs a frequency response (q/F or theta/F); none given.")
    ref = bset.get(KEY)
    if ref is None:
        raise SpecError("missing the phase-rate limit", key=KEY)
    limit = as_range(ref)
    bp = bandwidth_parameters(inputs.response, options.coherence_threshold)
    if not (math.isfinite(bp.omega_180) and math.isfinite(bp.phase_rate_deg_per_hz)):
        return not_evaluated(id, ID, inputs, options, bp.reason, boundaries=(ref,))
    r = attitude_response(inputs.response, options.coherence_threshold)
    # local slope of the segment that contains w_180
    i = int(np.searchsorted(r.omega, bp.omega_180))
    i = min(max(i, 1), len(r.omega) - 1)
    df_hz = (r.omega[i] - r.omega[i - 1]) / (2 * math.pi)
    local = float(-(r.phase_deg[i] - r.phase_deg[i - 1]) / df_hz)
    rate = bp.phase_rate_deg_per_hz
    passed = in_range(rate, limit)
    margin, _ = range_margin(rate, limit)
    values = {
        "phase_rate_deg_per_hz": rate,
        "local_phase_rate_deg_per_hz": local,
        "omega_180": bp.omega_180,
        "f_180_hz": bp.omega_180 / (2 * math.pi),
        "tau_p": bp.tau_p,
    }
    verdict = "within" if passed else "beyond"
    line = f"{limit[1]:g} deg/Hz PIO line" if limit[1] is not None else f"limit {limit}"

    def outcome(name: str, alt: BoundaryRef) -> tuple[int | None, bool]:
        return None, in_range(rate, as_range(alt))

    alternatives = alternative_outcomes([ref], outcome, (None, passed))
    v = Verdict(
        id=id, criterion=ID, subject=inputs.subject, subject_kind=inputs.subject_kind,
        values=values, passed=passed, level=None, required_level=None,
        margin=margin if math.isfinite(margin) else None,
        margin_units="deg/Hz (phase_rate)", boundaries=(ref,), level_uncertain=None,
        reason=f"phase rate {rate:.1f} deg/Hz at f_180 {values['f_180_hz']:.3g} Hz is {verdict} "
               f"the {line}",
        details={"label": inputs.label, "x": values["f_180_hz"], "y": rate},
    )
    return finish(v, [ref], options, alternatives)
