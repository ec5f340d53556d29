"""Criteria stage: one module per criterion, boundaries as cited data -> Verdict.

    from fqcheck.criteria import CriterionInputs, Options, load_boundaries, evaluate
    v = evaluate("cap", CriterionInputs(params={...}, V_tas_mps=120.0), Options(category="C"))

Names are imported on first use (PEP 562): ``fqcheck.criteria.registry`` alone (the ids
``fqcheck validate`` checks) loads no scipy.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fqcheck.criteria.boundaries import (
        BoundarySet,
        available_sets,
        default_boundaries,
        load_boundaries,
    )
    from fqcheck.criteria.inputs import CriterionInputs, FrequencyData, Mismatch, Options
    from fqcheck.criteria.muad import muad_envelopes
    from fqcheck.criteria.registry import CRITERION_IDS, evaluate, list_criteria
    from fqcheck.criteria.verdict import BEYOND_LEVEL_3, BoundaryRef, Verdict

_LAZY = {
    "BoundarySet": "fqcheck.criteria.boundaries",
    "available_sets": "fqcheck.criteria.boundaries",
    "default_boundaries": "fqcheck.criteria.boundaries",
    "load_boundaries": "fqcheck.criteria.boundaries",
    "CriterionInputs": "fqcheck.criteria.inputs",
    "FrequencyData": "fqcheck.criteria.inputs",
    "Mismatch": "fqcheck.criteria.inputs",
    "Options": "fqcheck.criteria.inputs",
    "muad_envelopes": "fqcheck.criteria.muad",
    "CRITERION_IDS": "fqcheck.criteria.registry",
    "evaluate": "fqcheck.criteria.registry",
    "list_criteria": "fqcheck.criteria.registry",
    "BEYOND_LEVEL_3": "fqcheck.criteria.verdict",
    "BoundaryRef": "fqcheck.criteria.verdict",
    "Verdict": "fqcheck.criteria.verdict",
}

__all__ = [
    "BEYOND_LEVEL_3",
    "CRITERION_IDS",
    "BoundaryRef",
    "BoundarySet",
    "CriterionInputs",
    "FrequencyData",
    "Mismatch",
    "Options",
    "Verdict",
    "available_sets",
    "default_boundaries",
    "evaluate",
    "list_criteria",
    "load_boundaries",
    "muad_envelopes",
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
