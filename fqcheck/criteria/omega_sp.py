"""Short-period frequency floors omega_sp >= limit (MIL-STD-1797A App. A, criteria.md s4).

Cat A: Level 1 >= 1.0, Level 2 >= 0.6 rad/s [2src]; Cat C Class III: 0.7 / 0.4 rad/s
[unverified]. Below the Level-2 floor the Level is 3 (the set has no Level-3 floor).
"""

from __future__ import annotations

from collections.abc import Mapping

from fqcheck.criteria._common import Quantity, base_from, missing, not_evaluated, range_verdict
from fqcheck.criteria.boundaries import BoundarySet, default_boundaries
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import Verdict

ID = "omega_sp"
TITLE = "Short-period frequency floors"
REFERENCES = (
    "MIL-STD-1797A App. A, Cat A omega_sp floors [2src]",
    "MIL-STD-1797A App. A, Cat C Class III omega_sp floors [unverified]",
)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries or default_boundaries()
    if missing(inputs, ["omega_sp"]):
        return not_evaluated(id, ID, inputs, options, "the LOES parameter omega_sp is missing.")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        return {"omega_sp": v["omega_sp"]}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="omega_sp",
        base=base_from(inputs, ["omega_sp"]), quantities=quantities,
        checked=[Quantity("omega_sp", "rad/s")],
    )
