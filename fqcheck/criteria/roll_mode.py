"""Roll-mode time constant T_R = 1 / inv_T_R <= limit per Level (MIL-F-8785C 3.3.1.2 Table
VII; MIL-STD-1797A Table XXIV): Category A and C Classes I, IV (and II-C in C) 1.0 / 1.4 s,
the others 1.4 / 3.0 s, Level 3 10 s. A roll mode with inv_T_R <= 0 (neutral or divergent)
has T_R = infinity.
"""

from __future__ import annotations

import math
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

ID = "roll_mode"
TITLE = "Roll-mode time constant T_R"
REFERENCES = ("MIL-F-8785C 3.3.1.2, Table VII", "MIL-STD-1797A App. A 4.5.1.1, Table XXIV")
PREFIXES = ("roll_mode",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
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
