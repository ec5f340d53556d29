"""Compare stage: A-vs-B comparisons -> Comparison (pass, fail or inconclusive)."""

from fqcheck.compare.comparison import Comparison, Component, ParamDifference
from fqcheck.compare.criteria_diff import CriterionDifference, criteria_differences
from fqcheck.compare.parameters import parameter_differences
from fqcheck.compare.ratio import ResponseRatio, response_ratio
from fqcheck.compare.spread import cost_bounds
from fqcheck.compare.transparency import KINDS, Side, Tolerances, compare

__all__ = [
    "KINDS", "Comparison", "Component", "CriterionDifference", "ParamDifference",
    "ResponseRatio", "Side", "Tolerances", "compare", "cost_bounds", "criteria_differences",
    "parameter_differences", "response_ratio",
]
