"""Compare stage: A-vs-B comparisons -> Comparison."""

from fqcheck.compare.comparison import Comparison, ParamDifference
from fqcheck.compare.transparency import Side, Tolerances, compare

__all__ = ["Comparison", "ParamDifference", "Side", "Tolerances", "compare"]
