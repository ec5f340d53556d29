"""omega_sp T_theta2 criterion (MIL-STD-1797A App. A 4.2.1.2, as the NASA Dryden
PitchRespCrit.m codes it; applied to the Tu-144LL in NASA/TM-2000-209020): per Level, a
zeta_sp range, omega_sp T_theta2 >= limit and tau <= limit (SIDPAC milstd.m judges them
together), Categories A, B and C; T_theta2 = 1 / inv_T_theta2. Where the boundary is not a
box (Category C Level 2: omega_sp T_theta2 >= 0.7 for zeta_sp >= 0.4, rising to 1.1 at
zeta_sp 0.25) it is a region ``...level_n.region`` in the (zeta_sp, omega_sp T_theta2)
plane.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from fqcheck.criteria._common import (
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

ID = "omega_sp_T_theta2"
TITLE = "omega_sp T_theta2 with zeta_sp and equivalent delay"
REFERENCES = ("MIL-STD-1797A App. A 4.2.1.2 (omega_sp T_theta2 vs zeta_sp)",
              "NASA/TM-2000-209020 (Tu-144LL, the criterion applied)")
PREFIXES = ("omega_sp_T_theta2",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    names = ["zeta_sp", "omega_sp", "inv_T_theta2", "tau"]
    if missing(inputs, ["tau"]) and not missing(inputs, ["T_theta"]):
        names[3] = "T_theta"
    miss = missing(inputs, names)
    if miss:
        return not_evaluated(id, ID, inputs, options,
                             f"the LOES parameter(s) {', '.join(miss)} are missing.")
    base = base_from(inputs, names)
    if names[3] != "tau":
        base["tau"] = base.pop("T_theta")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        inv = v["inv_T_theta2"]
        T2 = 1.0 / inv if inv > 0 else math.nan
        return {"omega_sp_T_theta2": v["omega_sp"] * T2, "zeta_sp": v["zeta_sp"],
                "tau": v["tau"], "omega_sp": v["omega_sp"], "T_theta2": T2}

    note = ("used for Class III transports (NASA/TM-2000-209020)"
            + ("" if options.aircraft_class == "III"
               else f"; applied here to Class {options.aircraft_class}"))
    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset,
        prefix="omega_sp_T_theta2", base=base, quantities=quantities,
        checked=[Quantity("zeta_sp", "-"), Quantity("tau", "s"),
                 Quantity("omega_sp_T_theta2", "-")],
        extra_specs=[LimitSpec("omega_sp_T_theta2", "region", ("zeta_sp", "omega_sp_T_theta2"))],
        extra_details={"note": note},
    )
