"""Compare stage: A-vs-B comparisons -> Comparison."""

from fqcheck.compare.comparison import Comparison, ParamDifference
from fqcheck.compare.criteria_diff import CriterionDifference, criteria_differences
from fqcheck.compare.envelope import EnvelopeTest, envelope_test
from fqcheck.compare.ratio import ResponseRatio, contiguous_bands, response_ratio, seed_cost
from fqcheck.compare.transparency import (
    KINDS,
    Side,
    Tolerances,
    compare,
    parameter_differences,
)

__all__ = [
    "KINDS", "Comparison", "CriterionDifference", "EnvelopeTest", "ParamDifference",
    "ResponseRatio", "Side", "Tolerances", "compare", "contiguous_bands",
    "criteria_differences", "envelope_test", "parameter_differences", "response_ratio",
    "seed_cost",
]
