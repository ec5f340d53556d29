"""Shared machinery of the criteria: Verdicts from per-Level boundaries, margins, stderrs.

Conventions (docs/criteria.md):

- A ``level_n`` boundary is the region where the Level is n *or better*; the Level is the
  smallest n whose boundaries all hold. When a Level-3 boundary exists and fails, the Level
  is BEYOND_LEVEL_3; when the set stops at Level 2, failing it is Level 3 ("not Level 2").
  A criterion with no Level-1 boundary for the options is not evaluated.
- Boundaries are inclusive (a value on the boundary meets it; relative tolerance 1e-9).
- The margin is measured against the *required* Level's boundaries, positive inside:
  among the quantities checked, the one closest in relative terms (inside) or the worst
  violated (outside), in that quantity's units.
- ``level_uncertain``: the Level is re-evaluated at every combination of +/- 1 stderr of
  the inputs that carry one; True when any differs from the nominal Level.
- Advisory, alternatives: ``_levels.finish``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from fqcheck.criteria._levels import (
    LevelSet,
    Limit,
    LimitSpec,
    as_polygon,
    as_range,
    candidate_keys,
    class_chain,
    finish,
    in_range,
    keys_for,
    level_alternatives,
    range_margin,
    unselected_phases,
)
from fqcheck.criteria._polygons import point_in_polygon, polygon_margin
from fqcheck.criteria.boundaries import BoundarySet, default_boundaries
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BEYOND_LEVEL_3, BoundaryRef, Verdict
from fqcheck.errors import SpecError

__all__ = [
    "G0", "LevelSet", "Limit", "LimitSpec", "Quantity", "applicability", "as_number",
    "as_polygon", "as_range", "base_from", "boundaries_for", "candidate_keys", "class_chain",
    "finish", "in_range", "keys_for", "level_name", "level_uncertainty", "missing",
    "not_evaluated", "point_in_polygon", "polygon_level", "polygon_margin", "polygon_regions",
    "range_margin", "range_verdict", "region_levels", "stderr_corners",
]

G0 = 9.80665  # standard gravity, m/s^2


def boundaries_for(options: Options, boundaries: BoundarySet | None) -> BoundarySet:
    """The caller's boundaries, or the shipped sets of ``options.standard``."""
    return boundaries if boundaries is not None else default_boundaries(options.standard)


def level_name(level: int | None) -> str:
    if level is None:
        return "-"
    return "beyond Level 3" if level == BEYOND_LEVEL_3 else f"Level {level}"


def not_evaluated(
    id: str,
    criterion: str,
    inputs: CriterionInputs,
    options: Options,
    reason: str,
    values: Mapping[str, float] | None = None,
    boundaries: Sequence[BoundaryRef] = (),
    details: Mapping[str, object] | None = None,
) -> Verdict:
    """A check that could not be made: evaluated=False, passed=False, the reason."""
    return Verdict(
        id=id,
        criterion=criterion,
        subject=inputs.subject,
        subject_kind=inputs.subject_kind,
        values=dict(values or {}),
        passed=False,
        evaluated=False,
        required_level=options.required_level,
        boundaries=tuple(boundaries),
        reason=reason,
        details={"label": inputs.label, **(details or {})},
    )


def missing(inputs: CriterionInputs, names: Iterable[str]) -> list[str]:
    """Parameter names absent from the inputs or not finite."""
    out = []
    for n in names:
        v = inputs.value(n)
        if v is None or not math.isfinite(v):
            out.append(n)
    return out


def as_number(ref: BoundaryRef) -> float:
    if not isinstance(ref.value, float):
        raise SpecError(f"expected a number, got {ref.value!r}", key=ref.name)
    return ref.value


@dataclass(frozen=True)
class Quantity:
    """A checked quantity: its name in the boundary keys and values, and its units."""

    name: str
    units: str


def stderr_corners(
    base: Mapping[str, tuple[float, float]],
) -> list[dict[str, float]]:
    """Every combination of value +/- stderr for the inputs with a finite, positive stderr."""
    uncertain = [k for k, (_, s) in base.items() if math.isfinite(s) and s > 0]
    if not uncertain:
        return []
    out = []
    for signs in itertools.product((-1.0, 1.0), repeat=len(uncertain)):
        vals = {k: v for k, (v, _) in base.items()}
        for k, sgn in zip(uncertain, signs, strict=True):
            vals[k] = base[k][0] + sgn * base[k][1]
        out.append(vals)
    return out


def level_uncertainty(
    base: Mapping[str, tuple[float, float]],
    level_of: Callable[[Mapping[str, float]], int | bool],
    nominal: int | bool,
) -> tuple[bool | None, list[int | bool]]:
    """(could the outcome change within +/- 1 stderr, the outcomes at the corners)."""
    corners = stderr_corners(base)
    if not corners:
        return None, []
    outcomes = [level_of(c) for c in corners]
    return any(o != nominal for o in outcomes), outcomes


def base_from(inputs: CriterionInputs, names: Iterable[str]) -> dict[str, tuple[float, float]]:
    return {n: (inputs.value(n), inputs.stderr(n)) for n in names}  # type: ignore[misc]


def _selection(options: Options) -> str:
    phase = f", flight phase {options.flight_phase}" if options.flight_phase else ""
    return f"Category {options.category}, Class {options.aircraft_class}{phase}"


def applicability(bset: BoundarySet, prefix: str, criterion: str, options: Options,
                  levels: LevelSet) -> str | None:
    """Why the boundaries found cannot give a Level (None when they can): a flight phase
    with rows of its own not named, no boundaries, no Level-1 boundary (a plain Class II
    where the tables split II-C and II-L)."""
    phases = unselected_phases(bset, prefix, options)
    if phases:
        return (f"the {criterion} boundaries have rows of their own for flight phase(s) "
                f"{', '.join(phases)} in Category {options.category} (Class "
                f"{options.aircraft_class}); set flight_phase to say which applies.")
    if 1 not in levels.levels:
        hint = ""
        if options.aircraft_class == "II" and any(
                f".{c}." in k for k in bset.entries if k.startswith(prefix + ".")
                for c in ("II-C", "II-L")):
            hint = (" The tables split Class II into II-C (carrier-based) and II-L "
                    "(land-based) here: set aircraft_class to one of them.")
        what = "no" if not levels.levels else "no Level 1"
        return (f"the boundary set has {what} {criterion} boundaries for "
                f"{_selection(options)}.{hint}")
    return None


def range_verdict(
    *,
    id: str,
    criterion: str,
    inputs: CriterionInputs,
    options: Options,
    bset: BoundarySet,
    prefix: str,
    base: Mapping[str, tuple[float, float]],
    quantities: Callable[[Mapping[str, float]], dict[str, float]],
    checked: Sequence[Quantity],
    extra_specs: Sequence[LimitSpec] = (),
    extra_units: Mapping[str, str] | None = None,
    adjust: Callable[[LevelSet, Mapping[str, float]], LevelSet] | None = None,
    extra_details: Mapping[str, object] | None = None,
) -> Verdict:
    """A Level criterion of per-level boundaries on quantities computed from ``base``
    inputs: ranges ``<prefix>...level_n.<q>`` for ``checked``, plus ``extra_specs``
    (other prefixes, regions). ``adjust(levels, quantities)`` may move boundaries that
    depend on the point itself (e.g. the Dutch roll |phi/beta| increase)."""
    specs = [LimitSpec(prefix, q.name, (q.name,)) for q in checked] + list(extra_specs)
    found = LevelSet.find(bset, options, specs)
    nominal_in = {k: v for k, (v, _) in base.items()}
    values = quantities(nominal_in)
    why = applicability(bset, prefix, criterion, options, found)
    if why is not None:
        return not_evaluated(id, criterion, inputs, options, why, values=values)

    def levels_at(q: Mapping[str, float]) -> LevelSet:
        return adjust(found, q) if adjust is not None else found

    def level_of(v: Mapping[str, float]) -> int:
        q = quantities(v)
        return levels_at(q).level(q)

    levels = levels_at(values)
    level = levels.level(values)
    units = {q.name: q.units for q in checked} | dict(extra_units or {})
    margin, margin_units, per = levels.margin(values, options.required_level, units)
    uncertain, corner_levels = level_uncertainty(base, level_of, level)
    stderrs = {k: s for k, (_, s) in base.items() if math.isfinite(s)}
    details: dict[str, object] = {
        "label": inputs.label,
        "category": options.category,
        "aircraft_class": options.aircraft_class,
        "flight_phase": options.flight_phase,
        "inputs": {k: v for k, (v, _) in base.items()},
        "stderrs": stderrs,
        "margins": per,
        "corner_levels": corner_levels,
        **(extra_details or {}),
    }
    if margin is not None and not math.isfinite(margin):
        margin = None
    v = Verdict(
        id=id,
        criterion=criterion,
        subject=inputs.subject,
        subject_kind=inputs.subject_kind,
        values={**values},
        passed=level <= options.required_level,
        level=level,
        required_level=options.required_level,
        margin=margin,
        margin_units=margin_units if margin is not None else "",
        boundaries=levels.refs(),
        level_uncertain=uncertain,
        reason=f"{level_name(level)} (required: Level {options.required_level})",
        details=details,
    )
    return finish(v, levels.deciding(values, level), options,
                  level_alternatives(levels, values, options.required_level, level))


# --- Level regions in a plane (bandwidth, Neal-Smith) -------------------------------------


def polygon_regions(bset: BoundarySet, prefix: str, options: Options
                    ) -> dict[int, BoundaryRef]:
    """The Level polygons ``<prefix>...level_<n>.region`` for the options' category and
    class, most specific key first: {level: BoundaryRef} (validated as polygons)."""
    out = {}
    for n in (1, 2, 3):
        ref = bset.get(*candidate_keys(prefix, options, n, "region"))
        if ref is not None:
            as_polygon(ref)
            out[n] = ref
    return out


def region_levels(regions: Mapping[int, BoundaryRef], axes: tuple[str, str]) -> LevelSet:
    return LevelSet({n: (Limit(ref, axes),) for n, ref in regions.items()})


def polygon_level(x: float, y: float, regions: Mapping[int, BoundaryRef]) -> int:
    """The best Level whose polygon holds (x, y); outside all: one worse than the worst
    polygon given (BEYOND_LEVEL_3 when the Level 3 polygon is given)."""
    return region_levels(regions, ("x", "y")).level({"x": x, "y": y})

