"""Per-Level boundaries of a criterion: lookup by flight phase, category and class; the
Level of a point; which boundaries it rests on; the disputed alternatives that would move it.

Key selectors, most specific first (``selectors``): ``<phase>.<class>``, ``<phase>``,
``<category>.<class>``, ``<category>``, ``<class>``, none; a class II-C or II-L also tries
plain II after itself. A ``level_n`` boundary is the region where the Level is n *or
better*; the Level is the smallest n whose boundaries all hold.

The outcome *rests on* (``LevelSet.deciding``): every boundary of the Level found, and for
each better Level that failed, one failed boundary that is not ``unverified`` when there is
one (else all of its failed boundaries). A verdict is advisory when it rests on an
unverified boundary and the options do not ``enforce_unverified``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

from fqcheck.criteria._polygons import point_in_polygon, polygon_margin
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import FLIGHT_PHASES, Options
from fqcheck.criteria.verdict import (
    BEYOND_LEVEL_3,
    CONFIDENCE_ORDER,
    AlternativeOutcome,
    BoundaryRef,
    Verdict,
)
from fqcheck.errors import SpecError

REL_TOL = 1e-9


def class_chain(aircraft_class: str) -> list[str]:
    return [aircraft_class, "II"] if aircraft_class in ("II-C", "II-L") else [aircraft_class]


def selectors(options: Options) -> list[str]:
    """Key selectors, most specific first ("" = none)."""
    chain = class_chain(options.aircraft_class)
    out: list[str] = []
    if options.flight_phase:
        out += [f"{options.flight_phase}.{c}" for c in chain] + [options.flight_phase]
    out += [f"{options.category}.{c}" for c in chain] + [options.category] + chain + [""]
    return out


def keys_for(prefix: str, options: Options, tail: str) -> list[str]:
    """``prefix.<selector>.tail`` for every selector, most specific first."""
    return [f"{prefix}.{s}.{tail}" if s else f"{prefix}.{tail}" for s in selectors(options)]


def candidate_keys(prefix: str, options: Options, level: int, quantity: str) -> list[str]:
    return keys_for(prefix, options, f"level_{level}.{quantity}")


def unselected_phases(bset: BoundarySet, prefix: str, options: Options) -> list[str]:
    """Flight phases of the options' category with rows of their own for this class in the
    set (``prefix.<phase>...``) when the options name no phase: the check cannot tell which
    row applies."""
    if options.flight_phase:
        return []
    chain = class_chain(options.aircraft_class)
    found = set()
    for key in bset.entries:
        parts = key.split(".")
        if len(parts) < 3 or parts[0] != prefix or parts[1] not in FLIGHT_PHASES:
            continue
        if FLIGHT_PHASES[parts[1]] != options.category:
            continue
        if parts[2] in chain or parts[2].startswith("level_"):
            found.add(parts[1])
    return sorted(found)


def _tol(bound: float) -> float:
    return REL_TOL * max(abs(bound), 1.0)


def as_range(ref: BoundaryRef) -> tuple[float | None, float | None]:
    v = ref.value
    if not (isinstance(v, tuple) and len(v) == 2 and not isinstance(v[0], tuple)):
        raise SpecError(f"expected a range [lo, hi], got {v!r}", key=ref.name)
    return v


def as_polygon(ref: BoundaryRef) -> tuple[tuple[float, float], ...]:
    v = ref.value
    if not (isinstance(v, tuple) and len(v) >= 3 and all(isinstance(p, tuple) for p in v)):
        raise SpecError(f"expected a polygon [[x, y], ...], got {v!r}", key=ref.name)
    return v


def in_range(x: float, rng: tuple[float | None, float | None]) -> bool:
    if math.isnan(x):
        return False
    lo, hi = rng
    return (lo is None or x >= lo - _tol(lo)) and (hi is None or x <= hi + _tol(hi))


def range_margin(x: float, rng: tuple[float | None, float | None]) -> tuple[float, float]:
    """(signed margin in x's units, the bound it is measured to); positive inside."""
    lo, hi = rng
    best = (math.inf, math.nan)
    for bound, m in ((lo, None if lo is None else x - lo), (hi, None if hi is None else hi - x)):
        if bound is None or m is None:
            continue
        if m < best[0]:
            best = (m, bound)
    return best


@dataclass(frozen=True)
class Limit:
    """One boundary of one Level: a range on a quantity or a region in a plane of two."""

    ref: BoundaryRef
    quantities: tuple[str, ...]  # (q,) for a range, (x, y) for a region

    def __post_init__(self) -> None:
        (as_range if len(self.quantities) == 1 else as_polygon)(self.ref)

    def holds(self, values: Mapping[str, float]) -> bool:
        if len(self.quantities) == 1:
            return in_range(values[self.quantities[0]], as_range(self.ref))
        x, y = (values[q] for q in self.quantities)
        return (math.isfinite(x) and math.isfinite(y)
                and point_in_polygon(x, y, as_polygon(self.ref)))

    def margin(self, values: Mapping[str, float], units: Mapping[str, str]
               ) -> tuple[float, float, str, dict[str, float]] | None:
        """(relative margin, margin, units label, per-quantity margins), + inside."""
        if len(self.quantities) == 1:
            q = self.quantities[0]
            m, bound = range_margin(values[q], as_range(self.ref))
            if not math.isfinite(m):
                return None
            rel = m / max(abs(bound), 1e-12) if bound != 0 else m
            return rel, m, f"{units.get(q, '')} ({q})".strip(), {q: m}
        xq, yq = self.quantities
        x, y = values[xq], values[yq]
        if not (math.isfinite(x) and math.isfinite(y)):
            return None
        m2, label, per = polygon_margin(x, y, as_polygon(self.ref), (xq, yq),
                                        (units.get(xq, ""), units.get(yq, "")))
        if m2 is None:
            return None
        axis = xq if label.endswith(f"({xq})") else yq
        return m2 / max(abs(values[axis]), 1e-12), m2, label.strip(), per


@dataclass(frozen=True)
class LimitSpec:
    """Where a criterion's limits live: ``prefix...level_n.<key>`` on ``quantities``."""

    prefix: str
    key: str
    quantities: tuple[str, ...]


@dataclass(frozen=True)
class LevelSet:
    """The Limits of each Level found in a boundary set: {level: [Limit, ...]}."""

    levels: Mapping[int, tuple[Limit, ...]]

    @classmethod
    def find(cls, bset: BoundarySet, options: Options, specs: Iterable[LimitSpec]) -> LevelSet:
        specs = list(specs)
        levels: dict[int, tuple[Limit, ...]] = {}
        for n in (1, 2, 3):
            found = []
            for sp in specs:
                ref = bset.get(*candidate_keys(sp.prefix, options, n, sp.key))
                if ref is not None:
                    found.append(Limit(ref, sp.quantities))
            if found:
                levels[n] = tuple(found)
        return cls(levels)

    def refs(self) -> tuple[BoundaryRef, ...]:
        return tuple(lim.ref for n in sorted(self.levels) for lim in self.levels[n])

    def level(self, values: Mapping[str, float]) -> int:
        for n in sorted(self.levels):
            if all(lim.holds(values) for lim in self.levels[n]):
                return n
        if not self.levels:
            return BEYOND_LEVEL_3
        worst = max(self.levels)
        return BEYOND_LEVEL_3 if worst >= 3 else worst + 1

    def deciding(self, values: Mapping[str, float], level: int) -> list[BoundaryRef]:
        """The boundaries the Level found rests on (module docstring)."""
        out: list[BoundaryRef] = []
        for n in sorted(self.levels):
            if n < level:
                failed = [lim.ref for lim in self.levels[n] if not lim.holds(values)]
                verified = [r for r in failed if not r.unverified]
                out += verified[:1] or failed
            elif n == level:
                out += [lim.ref for lim in self.levels[n]]
        return out

    def margin(self, values: Mapping[str, float], required: int, units: Mapping[str, str]
               ) -> tuple[float | None, str, dict[str, float]]:
        """Margin to the required Level's boundaries: among them the closest in relative
        terms (inside) or the worst violated (outside), in that quantity's units."""
        per: dict[str, float] = {}
        best: tuple[float, float, str] | None = None
        for lim in self.levels.get(required, ()):
            got = lim.margin(values, units)
            if got is None:
                continue
            rel, m, label, p = got
            per.update(p)
            if best is None or rel < best[0]:
                best = (rel, m, label)
        if best is None:
            return None, "", per
        return best[1], best[2], per

    def substituted(self, name: str, alt: BoundaryRef) -> LevelSet:
        return LevelSet({n: tuple(Limit(alt, lim.quantities) if lim.ref.name == name else lim
                                  for lim in lims) for n, lims in self.levels.items()})


def weakest_confidence(refs: Iterable[BoundaryRef]) -> str:
    tags = [r.confidence for r in refs]
    known = [t for t in CONFIDENCE_ORDER if t in tags]
    return known[0] if known else ""


def alternative_outcomes(
    refs: Iterable[BoundaryRef], outcome: Callable[[str, BoundaryRef], tuple[int | None, bool]],
    nominal: tuple[int | None, bool],
) -> tuple[AlternativeOutcome, ...]:
    """Each alternative of ``refs`` re-evaluated by ``outcome(name, alternative_ref)``;
    those that change (Level, passed) from ``nominal`` are kept."""
    out = []
    for ref in refs:
        for alt in ref.alternatives:
            level, passed = outcome(ref.name, alt)
            if (level, passed) != nominal:
                out.append(AlternativeOutcome(ref.name, alt.variant, alt.value, alt.source,
                                              alt.confidence, level, passed))
    return tuple(out)


def level_alternatives(levels: LevelSet, values: Mapping[str, float], required: int,
                       nominal: int) -> tuple[AlternativeOutcome, ...]:
    def outcome(name: str, alt: BoundaryRef) -> tuple[int | None, bool]:
        lv = levels.substituted(name, alt).level(values)
        return lv, lv <= required

    return alternative_outcomes(levels.refs(), outcome, (nominal, nominal <= required))


def _outcome_text(level: int | None, passed: bool) -> str:
    if level is None:
        return "pass" if passed else "fail"
    return "beyond Level 3" if level == BEYOND_LEVEL_3 else f"Level {level}"


def finish(v: Verdict, deciding: Sequence[BoundaryRef], options: Options,
           alternatives: Sequence[AlternativeOutcome] = ()) -> Verdict:
    """``v`` with its advisory flag, the weakest confidence it rests on and the disputed
    alternatives that would change it, each also said in the reason."""
    unverified = [r for r in deciding if r.unverified]
    advisory = bool(unverified) and not options.enforce_unverified
    reason = v.reason.rstrip(".")
    if unverified:
        names = list(dict.fromkeys(r.name for r in unverified))
        what = f"unverified boundar{'ies' if len(names) > 1 else 'y'} {', '.join(names)}"
        if advisory:
            reason += (f"; ADVISORY: rests on {what}, so it does not count towards the "
                       "verdict (option enforce_unverified makes it count)")
        else:
            reason += f"; rests on {what} (enforced by the spec)"
    for a in alternatives:
        reason += (f"; alternative {a.variant!r} of {a.boundary} ({a.source}) would give "
                   f"{_outcome_text(a.level, a.passed)}")
    return replace(v, advisory=advisory, boundary_confidence=weakest_confidence(deciding),
                   alternatives=tuple(alternatives), reason=reason + ".")
