"""Shared machinery of the criteria: Level from per-level ranges, margins, stderr checks.

Conventions (docs/criteria.md):

- A ``level_n`` boundary is the region where the Level is n *or better*; the Level is the
  smallest n whose boundaries all hold. When a Level-3 boundary exists and fails, the Level
  is BEYOND_LEVEL_3; when the set stops at Level 2, failing it is Level 3 ("not Level 2").
- Boundaries are inclusive (a value on the boundary meets it; relative tolerance 1e-9).
- The margin is measured against the *required* Level's boundaries, positive inside:
  among the quantities checked, the one closest in relative terms (inside) or the worst
  violated (outside), in that quantity's units.
- ``level_uncertain``: the Level is re-evaluated at every combination of +/- 1 stderr of
  the inputs that carry one; True when any differs from the nominal Level.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BEYOND_LEVEL_3, BoundaryRef, Verdict
from fqcheck.errors import SpecError

REL_TOL = 1e-9
G0 = 9.80665  # standard gravity, m/s^2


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


def candidate_keys(prefix: str, options: Options, level: int, quantity: str) -> list[str]:
    """Most specific first: prefix.CAT.CLASS.level_n.q, prefix.CAT.level_n.q,
    prefix.CLASS.level_n.q, prefix.level_n.q."""
    c, k, tail = options.category, options.aircraft_class, f"level_{level}.{quantity}"
    return [f"{prefix}.{c}.{k}.{tail}", f"{prefix}.{c}.{tail}", f"{prefix}.{k}.{tail}",
            f"{prefix}.{tail}"]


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


def as_number(ref: BoundaryRef) -> float:
    if not isinstance(ref.value, float):
        raise SpecError(f"expected a number, got {ref.value!r}", key=ref.name)
    return ref.value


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


def _tol(bound: float) -> float:
    return REL_TOL * max(abs(bound), 1.0)


def in_range(x: float, rng: tuple[float | None, float | None]) -> bool:
    if math.isnan(x):
        return False
    lo, hi = rng
    return (lo is None or x >= lo - _tol(lo)) and (hi is None or x <= hi + _tol(hi))


@dataclass(frozen=True)
class Quantity:
    """A checked quantity: its name in the boundary keys and values, units, label."""

    name: str
    units: str


@dataclass
class RangeLevels:
    """Per-level ranges found in a boundary set: {level: {quantity: BoundaryRef}}."""

    levels: dict[int, dict[str, BoundaryRef]]

    @classmethod
    def find(
        cls, bset: BoundarySet, prefix: str, options: Options, quantities: Sequence[str]
    ) -> RangeLevels:
        levels: dict[int, dict[str, BoundaryRef]] = {}
        for n in (1, 2, 3):
            found = {}
            for q in quantities:
                ref = bset.get(*candidate_keys(prefix, options, n, q))
                if ref is not None:
                    as_range(ref)
                    found[q] = ref
            if found:
                levels[n] = found
        return cls(levels)

    def refs(self) -> tuple[BoundaryRef, ...]:
        return tuple(r for n in sorted(self.levels) for r in self.levels[n].values())

    def level(self, values: Mapping[str, float]) -> int:
        for n in sorted(self.levels):
            if all(in_range(values[q], as_range(r)) for q, r in self.levels[n].items()):
                return n
        if not self.levels:
            return BEYOND_LEVEL_3
        worst = max(self.levels)
        return BEYOND_LEVEL_3 if worst >= 3 else worst + 1

    def margin(
        self, values: Mapping[str, float], required: int, units: Mapping[str, str]
    ) -> tuple[float | None, str, dict[str, float]]:
        """Margin to the required Level's boundaries (see module doc) and per quantity."""
        checks = self.levels.get(required)
        if not checks:
            return None, "", {}
        per: dict[str, float] = {}
        best: tuple[float, float, str] | None = None  # (rel, margin, quantity)
        for q, ref in checks.items():
            m, bound = range_margin(values[q], as_range(ref))
            if not math.isfinite(m):
                continue
            per[q] = m
            rel = m / max(abs(bound), 1e-12) if bound != 0 else m
            if best is None or rel < best[0]:
                best = (rel, m, q)
        if best is None:
            return None, "", per
        return best[1], f"{units.get(best[2], '')} ({best[2]})".strip(), per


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
    extra_details: Mapping[str, object] | None = None,
) -> Verdict:
    """A Level criterion of per-level ranges on quantities computed from ``base`` inputs."""
    names = [q.name for q in checked]
    levels = RangeLevels.find(bset, prefix, options, names)
    nominal_in = {k: v for k, (v, _) in base.items()}
    values = quantities(nominal_in)
    if not levels.levels:
        return not_evaluated(
            id, criterion, inputs, options,
            f"the boundary set has no {criterion} boundaries for Category {options.category}, "
            f"Class {options.aircraft_class}.",
            values=values,
        )

    def level_of(v: Mapping[str, float]) -> int:
        return levels.level(quantities(v))

    level = levels.level(values)
    units = {q.name: q.units for q in checked}
    margin, margin_units, per = levels.margin(values, options.required_level, units)
    uncertain, corner_levels = level_uncertainty(base, level_of, level)
    stderrs = {k: s for k, (_, s) in base.items() if math.isfinite(s)}
    details: dict[str, object] = {
        "label": inputs.label,
        "category": options.category,
        "aircraft_class": options.aircraft_class,
        "inputs": {k: v for k, (v, _) in base.items()},
        "stderrs": stderrs,
        "margins": per,
        "corner_levels": corner_levels,
        **(extra_details or {}),
    }
    if margin is not None and not math.isfinite(margin):
        margin = None
    return Verdict(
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


def base_from(inputs: CriterionInputs, names: Iterable[str]) -> dict[str, tuple[float, float]]:
    return {n: (inputs.value(n), inputs.stderr(n)) for n in names}  # type: ignore[misc]


# --- polygons ------------------------------------------------------------------------------


def point_in_polygon(x: float, y: float, poly: Sequence[tuple[float, float]]) -> bool:
    """Inside or on the boundary (even-odd rule; edges count as inside)."""
    if on_polygon_edge(x, y, poly):
        return True
    inside = False
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if xc > x:
                inside = not inside
    return inside


def on_polygon_edge(x: float, y: float, poly: Sequence[tuple[float, float]]) -> bool:
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        dx, dy = x2 - x1, y2 - y1
        scale = max(abs(dx), abs(dy), 1e-300)
        cross = (x - x1) * dy - (y - y1) * dx
        if abs(cross) <= 1e-9 * scale * max(abs(x) + abs(y), scale, 1.0):
            t = ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy)
            if -1e-9 <= t <= 1 + 1e-9:
                return True
    return False


def _axis_crossings(c: float, poly: Sequence[tuple[float, float]], axis: int) -> list[float]:
    """Where the line (x = c if axis 0 else y = c) crosses the polygon, along the other axis."""
    out = []
    n = len(poly)
    a, b = axis, 1 - axis
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        if (p[a] - c) * (q[a] - c) <= 0 and p[a] != q[a]:
            t = (c - p[a]) / (q[a] - p[a])
            out.append(p[b] + t * (q[b] - p[b]))
        elif p[a] == q[a] == c:
            out.extend([p[b], q[b]])
    return out


def polygon_margin(
    x: float, y: float, poly: Sequence[tuple[float, float]], names: tuple[str, str],
    units: tuple[str, str],
) -> tuple[float | None, str, dict[str, float]]:
    """The smallest move along one axis that crosses the polygon boundary, signed (+ inside),
    in that axis's units; the axis is chosen by the smaller relative move. For a point
    outside whose axis line misses the polygon, the move to the polygon's extent along
    that axis is used (a lower bound of the move needed)."""
    inside = point_in_polygon(x, y, poly)
    sign = 1.0 if inside else -1.0
    per: dict[str, float] = {}
    best: tuple[float, float, int] | None = None
    for axis, (v, other) in enumerate(((x, y), (y, x))):
        # moving along `axis` means holding the other coordinate: crossings of that line
        crossings = _axis_crossings(other, poly, 1 - axis)
        if not crossings:
            if inside:
                continue
            crossings = [min(p[axis] for p in poly), max(p[axis] for p in poly)]
        d = min(abs(cx - v) for cx in crossings)
        per[names[axis]] = sign * d
        rel = d / max(abs(v), 1e-12)
        if best is None or rel < best[0]:
            best = (rel, sign * d, axis)
    if best is None:
        return None, "", per
    return best[1], f"{units[best[2]]} ({names[best[2]]})", per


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


def polygon_level(x: float, y: float, regions: Mapping[int, BoundaryRef]) -> int:
    """The best Level whose polygon holds (x, y); outside all: one worse than the worst
    polygon given (BEYOND_LEVEL_3 when the Level 3 polygon is given)."""
    for n in sorted(regions):
        if point_in_polygon(x, y, as_polygon(regions[n])):
            return n
    worst = max(regions)
    return BEYOND_LEVEL_3 if worst >= 3 else worst + 1
