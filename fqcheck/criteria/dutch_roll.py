"""Dutch roll: minimum zeta_d, zeta_d omega_d and omega_d per Level, category and class
(MIL-F-8785C, criteria.md s7 [2src]), from the lateral LOES zeta_d, omega_d.
"""

from __future__ import annotations

from collections.abc import Mapping

from fqcheck.criteria._common import Quantity, base_from, missing, not_evaluated, range_verdict
from fqcheck.criteria.boundaries import BoundarySet, default_boundaries
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import Verdict

ID = "dutch_roll"
TITLE = "Dutch roll damping and frequency (zeta_d, zeta_d omega_d, omega_d)"
REFERENCES = ("MIL-F-8785C Dutch roll minima [2src]",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries or default_boundaries()
    miss = missing(inputs, ["zeta_d", "omega_d"])
    if miss:
        return not_evaluated(id, ID, inputs, options,
                             f"the lateral LOES parameter(s) {', '.join(miss)} are missing.")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        return {"zeta_d": v["zeta_d"], "omega_d": v["omega_d"],
                "zeta_omega_d": v["zeta_d"] * v["omega_d"]}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="dutch_roll",
        base=base_from(inputs, ["zeta_d", "omega_d"]), quantities=quantities,
        checked=[Quantity("zeta_d", "-"), Quantity("zeta_omega_d", "rad/s"),
                 Quantity("omega_d", "rad/s")],
    )
