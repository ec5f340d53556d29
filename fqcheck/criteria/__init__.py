"""Criteria stage: one module per criterion, boundaries as cited data -> Verdict.

    from fqcheck.criteria import CriterionInputs, Options, load_boundaries, evaluate
    v = evaluate("cap", CriterionInputs(params={...}, V_tas_mps=120.0), Options(category="C"))
"""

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
