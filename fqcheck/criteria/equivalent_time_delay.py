"""Equivalent time delay of the pitch LOES: tau <= 0.10 / 0.20 / 0.25 s for Levels 1 / 2 / 3
(MIL-STD-1797A App. A 4.2.1.2; SIDPAC milstd.m, and the same numbers on the roll axis).

The LOES delay is ``tau`` (the seed's T_theta is accepted as an alias).
"""

from __future__ import annotations

from collections.abc import Mapping

from fqcheck.criteria._common import (
    Quantity,
    boundaries_for,
    missing,
    not_evaluated,
    range_verdict,
)
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import Verdict

ID = "equivalent_time_delay"
TITLE = "Equivalent time delay (pitch LOES)"
REFERENCES = ("MIL-STD-1797A App. A 4.2.1.2 (equivalent time delay)",)
PREFIXES = ("equivalent_time_delay",)
ALIASES = ("tau", "T_theta")


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    name = next((n for n in ALIASES if not missing(inputs, [n])), None)
    if name is None:
        return not_evaluated(id, ID, inputs, options,
                             "the LOES delay parameter tau (or T_theta) is missing.")
    base = {"tau": (inputs.value(name), inputs.stderr(name))}

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        return {"tau": v["tau"]}

    return range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset,
        prefix="equivalent_time_delay", base=base, quantities=quantities,  # type: ignore[arg-type]
        checked=[Quantity("tau", "s")],
    )
