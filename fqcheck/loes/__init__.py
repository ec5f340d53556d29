"""LOES stage: low-order equivalent system fits -> FitResult."""

from fqcheck.loes.result import CostConvention, FitResult, ParamResult, ResponseFit

__all__ = ["CostConvention", "FitResult", "ParamResult", "ResponseFit"]
