"""Short-period frequency floors omega_sp >= limit (``omega_sp...`` keys).

MIL-F-8785C 3.2.2.1.1: Figure 1 (Category A) 1.0 rad/s for Level 1 and 0.6 rad/s shared by
Levels 2 and 3 (below it: worse than Level 3); Figure 3 (Category C) 0.6 rad/s for Classes
I, II-C and IV. MIL-STD-1797A App. A 4.2.1.2: Category A 1.0 / 0.6 rad/s, no Level 3 floor.
No floor is drawn for Category B, nor for Category C Classes II-L and III: not evaluated.
"""

from __future__ import annotations

from collections.abc import Mapping

from fqcheck.criteria._common import (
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

ID = "omega_sp"
TITLE = "Short-period frequency floors"
REFERENCES = ("MIL-F-8785C 3.2.2.1.1, Figures 1 and 3",
              "MIL-STD-1797A App. A 4.2.1.2 (omega_sp vs n/alpha)")
PREFIXES = ("omega_sp",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    if missing(inputs, ["omega_sp"]):
        return not_evaluated(id, ID, inputs, options, "the LOES parameter omega_sp is missing.")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        return {"omega_sp": v["omega_sp"]}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="omega_sp",
        base=base_from(inputs, ["omega_sp"]), quantities=quantities,
        checked=[Quantity("omega_sp", "rad/s")],
    )
