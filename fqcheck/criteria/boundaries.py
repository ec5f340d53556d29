"""Boundary sets: criterion numbers as data, each with its source and confidence.

A shipped set is a YAML file in ``fqcheck/criteria/boundaries/``::

    set: mil-std-1797a
    title: ...
    boundaries:
      equivalent_time_delay.level_1:
        value: 0.10          # a limit, a range [lo, hi] (null = open) or a polygon [[x, y], ...]
        units: s
        source: MIL-STD-1797A App. A (criteria.md s4)
        confidence: 1src     # seed | 2src | 1src | derived | unverified (| spec)
        note: optional remark

Keys are dotted: ``<criterion>.<category>.<class>.level_<n>.<quantity>`` with the category
and class parts present only where the number depends on them; a lookup tries the most
specific key first. Sets combine left to right (later sets override earlier keys), and a
caller's own numbers (company criteria) override with ``BoundarySet.with_overrides``; those
entries carry ``set = "spec"``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from importlib import resources
from types import MappingProxyType

import yaml

from fqcheck.criteria.verdict import BoundaryRef
from fqcheck.errors import SpecError

CONFIDENCE_TAGS = ("seed", "2src", "1src", "derived", "unverified", "spec")
SPEC_SET = "spec"

Range = tuple[float | None, float | None]
Polygon = tuple[tuple[float, float], ...]


def _number(key: str, x: object) -> float:
    if isinstance(x, bool) or not isinstance(x, int | float):
        raise SpecError(f"expected a number, got {x!r}", key=key)
    f = float(x)
    if math.isnan(f):
        raise SpecError("NaN is not a boundary", key=key)
    return f


def _parse_value(key: str, v: object) -> float | Range | Polygon | tuple[float, ...]:
    """A limit (number), a range [lo, hi] (None = open end), a polygon of >= 3 [x, y] or a
    vector of >= 3 numbers (polynomial coefficients, highest power first)."""
    if isinstance(v, list | tuple):
        if len(v) >= 3 and not any(isinstance(p, list | tuple) for p in v):
            return tuple(_number(key, p) for p in v)
        if len(v) >= 3 and all(isinstance(p, list | tuple) for p in v):
            pts = []
            for i, p in enumerate(v):
                if len(p) != 2:
                    raise SpecError(f"polygon vertex {i} must be [x, y], got {p!r}", key=key)
                pts.append((_number(key, p[0]), _number(key, p[1])))
            return tuple(pts)
        if len(v) == 2 and not any(isinstance(p, list | tuple) for p in v):
            lo = None if v[0] is None else _number(key, v[0])
            hi = None if v[1] is None else _number(key, v[1])
            if lo is not None and hi is not None and lo > hi:
                raise SpecError(f"range [{lo}, {hi}] has low > high", key=key)
            return (lo, hi)
        raise SpecError(
            "expected a number, a range [lo, hi], a polygon [[x, y], ...] (>= 3 vertices) "
            "or a vector of >= 3 numbers",
            key=key,
        )
    return _number(key, v)


def _entry(set_name: str, key: str, raw: object, default_source: str | None) -> BoundaryRef:
    if not isinstance(raw, Mapping):
        raise SpecError("expected a mapping with value, source, confidence", key=key)
    unknown = set(raw) - {"value", "units", "source", "confidence", "note"}
    if unknown:
        raise SpecError(f"unknown field(s) {sorted(unknown)}", key=key)
    if "value" not in raw:
        raise SpecError("missing 'value'", key=key)
    source = raw.get("source", default_source)
    if not isinstance(source, str) or not source.strip():
        raise SpecError("missing 'source' (where the number comes from)", key=f"{key}.source")
    conf = raw.get("confidence")
    if conf not in CONFIDENCE_TAGS:
        raise SpecError(
            f"confidence must be one of {', '.join(CONFIDENCE_TAGS)}, got {conf!r}",
            key=f"{key}.confidence",
        )
    return BoundaryRef(
        set=set_name,
        name=key,
        value=_parse_value(f"{key}.value", raw["value"]),
        source=source,
        confidence=str(conf),
        units=str(raw.get("units", "")),
        note=str(raw.get("note", "")),
    )


@dataclass(frozen=True)
class BoundarySet:
    """An immutable collection of boundaries keyed by dotted name."""

    name: str
    entries: Mapping[str, BoundaryRef]

    def __post_init__(self) -> None:
        object.__setattr__(self, "entries", MappingProxyType(dict(self.entries)))

    @classmethod
    def from_mapping(cls, data: Mapping[str, object], *, where: str = "") -> BoundarySet:
        """Validate a set given as the YAML mapping above; errors name the key."""
        if not isinstance(data, Mapping):
            raise SpecError("a boundary set must be a mapping", file=where or None)
        name = data.get("set")
        if not isinstance(name, str) or not name:
            raise SpecError("missing 'set' (the set's name)", key="set", file=where or None)
        bounds = data.get("boundaries")
        if not isinstance(bounds, Mapping) or not bounds:
            raise SpecError("missing or empty 'boundaries'", key="boundaries", file=where or None)
        default_source = data.get("source")
        try:
            entries = {
                str(k): _entry(name, str(k), v, default_source if isinstance(
                    default_source, str) else None)
                for k, v in bounds.items()
            }
        except SpecError as exc:
            raise exc.located(file=where or None) from None
        return cls(name=name, entries=entries)

    def get(self, *keys: str) -> BoundaryRef | None:
        """The first of ``keys`` present (most specific first), or None."""
        for k in keys:
            if k in self.entries:
                return self.entries[k]
        return None

    def __contains__(self, key: object) -> bool:
        return key in self.entries

    def combined(self, other: BoundarySet) -> BoundarySet:
        """This set with ``other``'s keys added or replacing ours."""
        return BoundarySet(name=f"{self.name}+{other.name}", entries={**self.entries,
                                                                       **other.entries})

    def with_overrides(self, overrides: Mapping[str, object]) -> BoundarySet:
        """Caller-supplied numbers (company criteria) replacing or adding keys.

        Each value is either the bare value (number, range or polygon) or a mapping with
        ``value`` and optional ``units``, ``source``, ``confidence``, ``note``. Entries get
        ``set = "spec"``, source "spec-supplied" and confidence "spec" unless given.
        """
        new = dict(self.entries)
        for k, v in overrides.items():
            key = str(k)
            raw: dict[str, object]
            raw = dict(v) if isinstance(v, Mapping) else {"value": v}
            old = self.entries.get(key)
            raw.setdefault("source", "spec-supplied (company criteria)")
            raw.setdefault("confidence", "spec")
            if old is not None:
                raw.setdefault("units", old.units)
            new[key] = _entry(SPEC_SET, key, raw, None)
        return BoundarySet(name=f"{self.name}+spec", entries=new)


def available_sets() -> tuple[str, ...]:
    """Names of the shipped boundary sets (file stems)."""
    folder = resources.files("fqcheck.criteria").joinpath("boundaries")
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml")))


@functools.lru_cache(maxsize=32)
def _load_one(name: str) -> BoundarySet:
    if name not in available_sets():
        raise SpecError(
            f"no shipped boundary set {name!r} (available: {', '.join(available_sets())})",
            key="boundaries",
        )
    res = resources.files("fqcheck.criteria").joinpath("boundaries", f"{name}.yaml")
    data = yaml.safe_load(res.read_text(encoding="utf-8"))
    bset = BoundarySet.from_mapping(data, where=f"{name}.yaml")
    if bset.name != name:
        raise SpecError(f"file {name}.yaml declares set {bset.name!r}", key="set")
    return bset


# The sets that together cover every criterion; alternatives (e.g. *-alternative) are opt-in.
DEFAULT_SETS = (
    "mil-std-1797a",
    "mil-f-8785c",
    "transport-tu144",
    "bandwidth-unverified",
    "gibson",
    "neal-smith-unverified",
    "muad",
)


def load_boundaries(
    names: str | Iterable[str] = DEFAULT_SETS,
    overrides: Mapping[str, object] | None = None,
) -> BoundarySet:
    """Shipped set(s) by name, combined left to right, then the caller's ``overrides``."""
    seq = [names] if isinstance(names, str) else list(names)
    if not seq:
        raise SpecError("name at least one boundary set", key="boundaries")
    result = _load_one(seq[0])
    for n in seq[1:]:
        result = result.combined(_load_one(n))
    if overrides:
        result = result.with_overrides(overrides)
    return result


def default_boundaries() -> BoundarySet:
    """Every default set combined: what a criterion uses when the caller names nothing."""
    return load_boundaries(DEFAULT_SETS)
