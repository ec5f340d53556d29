"""omega_sp T_theta2 criterion for Class III transports (criteria.md s4, [1src]: NASA CR
on Tu-144 flight test): per Level, zeta_sp range, tau <= limit, omega_sp T_theta2 >= limit,
Cat B and C; T_theta2 = 1 / inv_T_theta2.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from fqcheck.criteria._common import Quantity, base_from, missing, not_evaluated, range_verdict
from fqcheck.criteria.boundaries import BoundarySet, default_boundaries
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import Verdict

ID = "omega_sp_T_theta2"
TITLE = "omega_sp T_theta2 with zeta_sp and equivalent delay (Class III transport)"
REFERENCES = ("NASA CR on Tu-144 flight test, Cat B and C [1src]",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries or default_boundaries()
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

    note = ("derived for Class III transports"
            + ("" if options.aircraft_class == "III"
               else f"; applied here to Class {options.aircraft_class}"))
    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset,
        prefix="omega_sp_T_theta2", base=base, quantities=quantities,
        checked=[Quantity("zeta_sp", "-"), Quantity("tau", "s"),
                 Quantity("omega_sp_T_theta2", "-")],
        extra_details={"note": note},
    )
