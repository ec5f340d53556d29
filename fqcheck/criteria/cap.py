"""CAP: Control Anticipation Parameter with short-period damping and frequency floors.

CAP = omega_sp^2 / (n/alpha)  [1/(g s^2)], n/alpha = (V_tas / g) (1/T_theta2) [g/rad],
g = 9.80665 m/s^2 (Dryden CapCrit.m ``cap = w^2./nzAlpha``); a measured nz/alpha
(``inputs.n_alpha``) is used instead when given. Level n holds when every Level-n boundary
of the short-period figure holds: the CAP lines and zeta_sp limits (``cap...level_n.cap``,
``...zeta_sp``; MIL-F-8785C 3.2.2.1.1 Figures 1-3 and Table IV, MIL-STD-1797A App. A
4.2.1.2), the n/alpha floor (``cap...level_n.n_alpha``, Figure 3) and the omega_sp floors
(the ``omega_sp...`` keys, Figures 1 and 3).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from fqcheck.criteria._common import (
    G0,
    LimitSpec,
    Quantity,
    base_from,
    boundaries_for,
    missing,
    not_evaluated,
    range_verdict,
)
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import Verdict

ID = "cap"
TITLE = "Control anticipation parameter and short-period damping (CAP vs zeta_sp)"
REFERENCES = ("MIL-F-8785C 3.2.2.1.1, Figures 1-3; 3.2.2.1.2, Table IV",
              "MIL-STD-1797A App. A 4.2.1.2 (CAP, zeta_sp, omega_sp vs n/alpha)")
PREFIXES = ("cap", "omega_sp")
UNITS = {"cap": "1/(g s^2)", "zeta_sp": "-", "omega_sp": "rad/s", "n_alpha": "g/rad"}


def n_alpha_from(V_tas_mps: float, inv_T_theta2: float) -> float:
    """n/alpha = (V/g)(1/T_theta2) in g/rad (V in m/s, 1/T_theta2 in 1/s)."""
    return V_tas_mps / G0 * inv_T_theta2


def n_alpha_base(
    inputs: CriterionInputs,
) -> tuple[dict[str, tuple[float, float]], str] | str:
    """The n/alpha inputs (measured, or V and 1/T_theta2) or the reason they are missing."""
    if inputs.n_alpha is not None:
        return {"n_alpha": inputs.n_alpha}, "measured"  # type: ignore[dict-item]
    if inputs.V_tas_mps is None:
        return ("CAP needs n/alpha: give a measured n/alpha or V_tas_mps (true airspeed) with "
                "the LOES 1/T_theta2; V_tas_mps is missing.")
    if missing(inputs, ["inv_T_theta2"]):
        return ("CAP needs n/alpha = (V/g)(1/T_theta2), but the LOES parameter inv_T_theta2 is "
                "missing.")
    return {
        "inv_T_theta2": (inputs.value("inv_T_theta2"), inputs.stderr("inv_T_theta2")),  # type: ignore[dict-item]
        "V_tas_mps": (inputs.V_tas_mps, math.nan),
    }, "V/g * 1/T_theta2"


def n_alpha_of(v: Mapping[str, float]) -> float:
    if "n_alpha" in v:
        return v["n_alpha"]
    return n_alpha_from(v["V_tas_mps"], v["inv_T_theta2"])


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    miss = missing(inputs, ["zeta_sp", "omega_sp"])
    if miss:
        return not_evaluated(id, ID, inputs, options,
                             f"CAP needs the LOES parameter(s) {', '.join(miss)}, missing.")
    got = n_alpha_base(inputs)
    if isinstance(got, str):
        return not_evaluated(id, ID, inputs, options, got)
    na_base, na_source = got
    base = {**base_from(inputs, ["zeta_sp", "omega_sp"]), **na_base}
    n_alpha = n_alpha_of({k: v for k, (v, _) in base.items()})
    if not (math.isfinite(n_alpha) and n_alpha > 0):
        return not_evaluated(id, ID, inputs, options,
                             f"n/alpha = {n_alpha:.4g} g/rad is not positive: CAP is undefined.",
                             values={"n_alpha": n_alpha})

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        na = n_alpha_of(v)
        cap = v["omega_sp"] ** 2 / na if na > 0 else math.inf
        return {"cap": cap, "zeta_sp": v["zeta_sp"], "omega_sp": v["omega_sp"], "n_alpha": na}

    # linearised stderrs for the chart's error bars
    w, sw = base["omega_sp"]
    na_rel = 0.0
    if "n_alpha" in base:
        na_rel = base["n_alpha"][1] / n_alpha
    else:
        na_rel = base["inv_T_theta2"][1] / base["inv_T_theta2"][0]
    cap_rel = math.hypot(2 * sw / w, na_rel)
    cap = w**2 / n_alpha
    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="cap",
        base=base, quantities=quantities,
        checked=[Quantity("cap", UNITS["cap"]), Quantity("zeta_sp", UNITS["zeta_sp"]),
                 Quantity("n_alpha", UNITS["n_alpha"])],
        extra_specs=[LimitSpec("omega_sp", "omega_sp", ("omega_sp",))],
        extra_units={"omega_sp": UNITS["omega_sp"]},
        extra_details={
            "n_alpha_source": na_source,
            "value_stderrs": {"cap": cap * cap_rel, "zeta_sp": base["zeta_sp"][1],
                              "omega_sp": sw, "n_alpha": n_alpha * na_rel},
            "units": UNITS,
        },
    )
