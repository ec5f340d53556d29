"""Verdict: the frozen result of one criterion check, and the boundaries it rests on."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

BEYOND_LEVEL_3 = 4  # a Level worse than 3

#: Confidence tags from the weakest to the strongest (``spec``: the spec author's numbers).
CONFIDENCE_ORDER = ("unverified", "1src", "derived", "seed", "spec", "2src")


@dataclass(frozen=True)
class BoundaryRef:
    """The boundary a verdict rests on, with its provenance.

    ``document``, ``edition`` and ``ref`` (paragraph, table or figure) say where the number
    is printed; ``confirmed_by`` names the secondary sources (ids of
    ``fqcheck/criteria/boundaries/_sources.yaml``) that give the same number; ``source`` is
    the citation as one line. ``confidence`` is the tag: 2src, 1src, seed, derived,
    unverified (not confirmed as the document's value: advisory) or spec (caller-supplied).
    ``alternatives`` are disputed readings of the same boundary, each a BoundaryRef with
    its own ``variant`` name; the primary has ``variant == ""``.
    """

    set: str  # e.g. "mil-std-1797a" or "spec" for spec-supplied limits
    name: str  # e.g. "equivalent_time_delay.level_1.tau"
    value: object  # the number, range or polygon used
    source: str
    confidence: str
    units: str = ""  # units of ``value``, e.g. "s" or "1/(g s^2)"
    note: str = ""  # e.g. "sources disagree: 0.15 or 0.10"
    document: str = ""  # e.g. "MIL-F-8785C"
    edition: str = ""  # e.g. "5 November 1980"
    ref: str = ""  # paragraph / table / figure, e.g. "3.3.1.1, Table VI"
    confirmed_by: tuple[str, ...] = ()
    variant: str = ""  # "" for the primary value, the alternative's name otherwise
    alternatives: tuple[BoundaryRef, ...] = ()

    @property
    def unverified(self) -> bool:
        return self.confidence == "unverified"


@dataclass(frozen=True)
class AlternativeOutcome:
    """What a disputed boundary's alternative reading would make of the same inputs.

    Only alternatives that change the outcome (the Level, or pass/fail for the pass/fail
    criteria) are kept on a Verdict.
    """

    boundary: str  # the boundary's name
    variant: str  # the alternative's name
    value: object
    source: str
    confidence: str
    level: int | None
    passed: bool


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

    ``advisory`` True: the outcome rests on a boundary tagged ``unverified`` and the check
    did not opt in (``Options.enforce_unverified``); ``level`` and the outcome are shown
    but the verdict is never part of the claim (``in_claim``). ``boundary_confidence`` is
    the weakest tag among the boundaries the outcome rests on. ``alternatives`` are the
    disputed readings that would change the outcome.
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
    advisory: bool = False
    boundary_confidence: str = ""
    alternatives: tuple[AlternativeOutcome, ...] = ()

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

    @property
    def in_claim(self) -> bool:
        """Part of the campaign's claim: required by the spec and not advisory."""
        return self.required and not self.advisory

    @property
    def fails_claim(self) -> bool:
        """True when this verdict fails the campaign's claim."""
        return self.in_claim and self.result == "fail"
