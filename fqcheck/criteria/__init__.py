"""Criteria stage: one module per criterion, boundaries as cited data -> Verdict."""

from fqcheck.criteria.verdict import BEYOND_LEVEL_3, BoundaryRef, Verdict

__all__ = ["BEYOND_LEVEL_3", "BoundaryRef", "Verdict"]
