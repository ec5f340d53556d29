"""Compare stage: A-vs-B comparisons -> Comparison."""

from fqcheck.compare.comparison import Comparison, ParamDifference

__all__ = ["Comparison", "ParamDifference"]
