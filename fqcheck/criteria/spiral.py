"""Spiral stability: minimum time to double amplitude per Level (MIL-F-8785C 3.3.1.3 Table
VIII; MIL-STD-1797A Table XXV): Cat A 12 s, B 20 s, C 12 s; Level 2 8 s; Level 3 4 s.

The spiral pole of the lateral LOES factor (s + 1/T_S) is s = -inv_T_S; a divergent spiral
(inv_T_S < 0) doubles in T_2 = ln 2 / (-inv_T_S); a stable or neutral one never doubles
(T_2 = infinity, meets every Level).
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

ID = "spiral"
TITLE = "Spiral stability (minimum time to double amplitude)"
REFERENCES = ("MIL-F-8785C 3.3.1.3, Table VIII", "MIL-STD-1797A App. A 4.5.1.2, Table XXV")
PREFIXES = ("spiral",)


def time_to_double(inv_T_S: float) -> float:
    """T_2 = ln 2 / (-1/T_S) for a divergent spiral, infinity otherwise (s)."""
    return math.log(2.0) / -inv_T_S if inv_T_S < 0 else math.inf


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    if missing(inputs, ["inv_T_S"]):
        return not_evaluated(id, ID, inputs, options,
                             "the lateral LOES parameter inv_T_S is missing.")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        return {"time_to_double": time_to_double(v["inv_T_S"]), "inv_T_S": v["inv_T_S"]}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="spiral",
        base=base_from(inputs, ["inv_T_S"]), quantities=quantities,
        checked=[Quantity("time_to_double", "s")],
        extra_details={"stable": inputs.value("inv_T_S") >= 0},  # type: ignore[operator]
    )
