"""Comparison: the frozen result of an A-vs-B comparison."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np


@dataclass(frozen=True)
class ParamDifference:
    name: str
    baseline: float
    candidate: float
    difference: float
    resolvable: float  # combined 2-sigma uncertainty of the difference (NaN if unknown)
    significant: bool  # |difference| exceeds what the data can resolve


@dataclass(frozen=True)
class Comparison:
    """Baseline vs candidate. ``verdict`` is 'pass' when the claim holds
    (no difference a pilot would perceive; the model is valid), else 'fail'."""

    id: str
    kind: str
    baseline: str
    candidate: str
    verdict: str
    reasons: tuple[str, ...]
    omega: np.ndarray  # common coherent grid, rad/s
    ratio_gain_db: np.ndarray  # candidate / baseline
    ratio_phase_deg: np.ndarray
    inside_muad: bool | None
    param_differences: tuple[ParamDifference, ...] = ()
    details: Mapping[str, object] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "details", MappingProxyType(dict(self.details)))
