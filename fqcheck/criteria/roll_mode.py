"""Roll-mode time constant T_R = 1 / inv_T_R <= limit per Level (MIL-F-8785C, criteria.md
s7 [2src]; the Level-2 assignment of 1.4 vs 3.0 s by class is [unverified]). A roll mode
with inv_T_R <= 0 (neutral or divergent) has T_R = infinity.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from fqcheck.criteria._common import Quantity, base_from, missing, not_evaluated, range_verdict
from fqcheck.criteria.boundaries import BoundarySet, default_boundaries
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import Verdict

ID = "roll_mode"
TITLE = "Roll-mode time constant T_R"
REFERENCES = ("MIL-F-8785C roll-mode T_R maxima [2src]",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries or default_boundaries()
    if missing(inputs, ["inv_T_R"]):
        return not_evaluated(id, ID, inputs, options,
                             "the lateral LOES parameter inv_T_R is missing.")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        inv = v["inv_T_R"]
        return {"T_R": 1.0 / inv if inv > 0 else math.inf, "inv_T_R": inv}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="roll_mode",
        base=base_from(inputs, ["inv_T_R"]), quantities=quantities,
        checked=[Quantity("T_R", "s")],
    )
