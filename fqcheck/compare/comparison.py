"""Comparison: the frozen result of an A-vs-B comparison."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from fqcheck.criteria.bands import DifferenceBand


@dataclass(frozen=True)
class ParamDifference:
    """candidate - baseline of one LOES parameter, with its simultaneous confidence
    interval ``difference +/- resolvable`` (``resolvable`` = c sigma, NaN if unknown).

    ``significant``: the interval excludes zero (the data show a difference).
    ``tolerance``/``outcome``: the equivalence test against the spec's tolerance (None / ""
    when the spec sets none for this parameter).
    """

    name: str
    baseline: float
    candidate: float
    difference: float
    resolvable: float
    significant: bool
    sigma: float = float("nan")
    tolerance: float | None = None
    outcome: str = ""


@dataclass(frozen=True)
class Component:
    """One part of a comparison's claim and what the data show about it.

    ``decides``: the part is in the claim (False: reported only, e.g. a parameter
    difference without a tolerance, or the MUAD test with ``require_muad: false``).
    """

    name: str
    outcome: str  # "pass", "fail" or "inconclusive"
    sentence: str
    resolve: str = ""
    decides: bool = True
    summary: str = ""  # the sentence in brief, for the first page ("" : the sentence)


@dataclass(frozen=True)
class Comparison:
    """Baseline vs candidate. ``verdict`` is what the data show about the claim at
    ``confidence``: "pass" (shown), "fail" (shown false) or "inconclusive" (neither); the
    ``components`` say which part decided it and ``resolve`` what would resolve an
    inconclusive one. ``required``: the comparison is part of the campaign's claim."""

    id: str
    kind: str
    baseline: str
    candidate: str
    verdict: str
    reasons: tuple[str, ...]
    omega: np.ndarray  # common coherent grid, rad/s
    ratio_gain_db: np.ndarray  # candidate / baseline
    ratio_phase_deg: np.ndarray
    inside_muad: bool | None  # the envelope claim shown (None: not tested)
    param_differences: tuple[ParamDifference, ...] = ()
    details: Mapping[str, object] = field(default_factory=dict)
    components: tuple[Component, ...] = ()
    confidence: float = 0.95
    required: bool = True
    resolve: str = ""
    ratio_gain_sigma_db: np.ndarray | None = None  # 1-sigma random error of the ratio
    ratio_phase_sigma_deg: np.ndarray | None = None
    # the simultaneous confidence band the claim tested, at its points (the required band's
    # coherent points of the first channel): for the report's ratio plot
    claim_omega: np.ndarray | None = None
    claim_band: DifferenceBand | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "details", MappingProxyType(dict(self.details)))
