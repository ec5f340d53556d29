"""Verdict: the frozen result of one criterion check."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

BEYOND_LEVEL_3 = 4  # a Level worse than 3


@dataclass(frozen=True)
class BoundaryRef:
    """The boundary a verdict rests on, with its provenance.

    ``confidence`` is the tag of the reference table: seed, 2src, 1src, derived, unverified.
    """

    set: str  # e.g. "mil-std-1797a" or "spec" for spec-supplied limits
    name: str  # e.g. "equivalent_time_delay.level_1"
    value: object  # the number, range or polygon used
    source: str
    confidence: str
    units: str = ""  # units of ``value``, e.g. "s" or "1/(g s^2)"
    note: str = ""  # e.g. "sources disagree: 0.15 or 0.10"


@dataclass(frozen=True)
class Verdict:
    """One criterion evaluated on one fit or response.

    ``evaluated`` False means it could not be computed; ``reason`` says why and
    ``passed`` is False (a check that cannot be made is not a pass).
    ``level`` is 1, 2, 3 or BEYOND_LEVEL_3; None for pass/fail criteria (MUAD).

    ``passed`` and ``level`` describe the point estimate. What the data show, at the
    stated ``confidence`` (:mod:`fqcheck.criteria.confidence`), is ``outcome``: "pass",
    "fail" or "inconclusive" ("" until assessed), with ``level_range`` the (best, worst)
    Level over the confidence region, ``outcome_reason`` one sentence why and
    ``resolve`` what would resolve an inconclusive outcome. ``required``: the check is
    part of the campaign's claim (False: informational).
    """

    id: str
    criterion: str
    subject: str  # the fit or response id
    subject_kind: str  # "fit" or "response"
    values: Mapping[str, float]
    passed: bool
    evaluated: bool = True
    level: int | None = None
    required_level: int | None = None
    margin: float | None = None  # distance to the nearest boundary, in the criterion's units
    margin_units: str = ""
    boundaries: tuple[BoundaryRef, ...] = ()
    level_uncertain: bool | None = None  # could the Level change within the fit's stderr?
    reason: str = ""
    details: Mapping[str, object] = field(default_factory=dict)  # chart data
    outcome: str = ""
    confidence: float | None = None
    level_range: tuple[int, int] | None = None
    outcome_reason: str = ""
    resolve: str = ""
    required: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "values", MappingProxyType(dict(self.values)))
        object.__setattr__(self, "details", MappingProxyType(dict(self.details)))

    @property
    def result(self) -> str:
        """``outcome``; for a verdict not assessed at a confidence, pass/fail on the
        estimate (inconclusive when not evaluated)."""
        if self.outcome:
            return self.outcome
        if not self.evaluated:
            return "inconclusive"
        return "pass" if self.passed else "fail"
