"""Short-period damping ratio zeta_sp alone, against the per-Level limits of the CAP table.

The limits are the ``cap.<CAT>.level_n.zeta_sp`` keys of the boundary set (MIL-F-8785C
3.2.2.1.2 Table IV; MIL-STD-1797A App. A 4.2.1.2): one number, one place, whichever
criterion reads it.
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

ID = "zeta_sp"
TITLE = "Short-period damping ratio zeta_sp"
REFERENCES = ("MIL-F-8785C 3.2.2.1.2, Table IV", "MIL-STD-1797A App. A 4.2.1.2 (zeta_sp)")
PREFIXES = ("cap",)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    if missing(inputs, ["zeta_sp"]):
        return not_evaluated(id, ID, inputs, options,
                             "the LOES parameter zeta_sp is missing.")

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        return {"zeta_sp": v["zeta_sp"]}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix="cap",
        base=base_from(inputs, ["zeta_sp"]), quantities=quantities,
        checked=[Quantity("zeta_sp", "-")],
    )
