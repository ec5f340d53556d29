"""Boundary sets: criterion numbers as data, each traced to its document.

A shipped set is a YAML file in ``fqcheck/criteria/boundaries/``::

    set: mil-f-8785c
    title: ...
    document: MIL-F-8785C          # set-level defaults for the entries below
    edition: 5 November 1980
    boundaries:
      dutch_roll.B.level_1.zeta_d:
        value: [0.08, null]        # a limit, a range [lo, hi] (null = open), a polygon
        units: "-"                 #   [[x, y], ...] or a coefficient vector
        ref: 3.3.1.1, Table VI     # paragraph / table / figure of the document
        confirmed_by: [8785C-T, 8785C-V]   # ids of boundaries/_sources.yaml
        confidence: 2src           # 2src | 1src | seed | derived | unverified (| spec)
        note: optional remark
        alternatives:              # disputed readings, each named, with its own source
          - {name: ..., value: ..., document: ..., ref: ..., confirmed_by: [...], ...}

Keys are dotted: ``<criterion>.<selector>.level_<n>.<quantity>``; the selector is any of a
flight phase (``CO``), a category (``A``) and a class (``IV``, ``II-C``), most specific
first (``_common.candidate_keys``). An entry's ``source`` (the one-line citation) is
composed from document, edition, ref and confirmed_by unless given. Sets combine left to
right (later sets override earlier keys); a caller's own numbers (company criteria)
override with ``BoundarySet.with_overrides`` and carry ``set = "spec"``.

Editions: ``STANDARDS`` maps a ``settings.standard`` to its sets. The selected document's
set comes last, so its numbers win wherever both documents give one; numbers only the
other document gives stay in force and cite that document.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace
from importlib import resources
from types import MappingProxyType

import yaml

from fqcheck.criteria.verdict import BoundaryRef
from fqcheck.errors import SpecError

CONFIDENCE_TAGS = ("seed", "2src", "1src", "derived", "unverified", "spec")
SPEC_SET = "spec"
SOURCES_FILE = "_sources.yaml"

Range = tuple[float | None, float | None]
Polygon = tuple[tuple[float, float], ...]

_ENTRY_FIELDS = {"value", "units", "source", "confidence", "note", "document", "edition", "ref",
                 "confirmed_by", "alternatives"}
_SET_DEFAULTS = ("source", "document", "edition", "confirmed_by", "confidence")


@functools.lru_cache(maxsize=1)
def secondary_sources() -> Mapping[str, Mapping[str, str]]:
    """The secondary sources by id: {id: {"what": ..., "where": ...}}."""
    res = resources.files("fqcheck.criteria").joinpath("boundaries", SOURCES_FILE)
    data = yaml.safe_load(res.read_text(encoding="utf-8"))
    return MappingProxyType({str(k): MappingProxyType(dict(v))
                             for k, v in data["sources"].items()})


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


def citation(document: str, edition: str, ref: str, confirmed_by: Iterable[str]) -> str:
    """``MIL-F-8785C (5 November 1980) 3.3.1.1, Table VI; confirmed by 8785C-T, 8785C-V``."""
    head = document + (f" ({edition})" if edition else "")
    if ref:
        head = f"{head} {ref}" if head else ref
    by = list(confirmed_by)
    return head + (f"; confirmed by {', '.join(by)}" if by else "")


def _confirmed(key: str, raw: object) -> tuple[str, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list | tuple) or not all(isinstance(s, str) for s in raw):
        raise SpecError("must be a list of source ids", key=key)
    known = secondary_sources()
    for s in raw:
        if s not in known:
            raise SpecError(f"unknown source id {s!r} (known: {', '.join(known)})", key=key)
    return tuple(raw)


def _entry(set_name: str, key: str, raw: object, defaults: Mapping[str, object],
           variant: str = "") -> BoundaryRef:
    if not isinstance(raw, Mapping):
        raise SpecError("expected a mapping with value, source, confidence", key=key)
    allowed = _ENTRY_FIELDS | ({"name"} if variant else set())
    unknown = set(raw) - allowed
    if unknown:
        raise SpecError(f"unknown field(s) {sorted(unknown)}", key=key)
    if "value" not in raw:
        raise SpecError("missing 'value'", key=key)
    merged = {**{k: v for k, v in defaults.items() if v is not None}, **raw}
    document = str(merged.get("document", "") or "")
    edition = str(merged.get("edition", "") or "")
    ref = str(merged.get("ref", "") or "")
    confirmed_by = _confirmed(f"{key}.confirmed_by", merged.get("confirmed_by"))
    source = raw.get("source")
    if source is None and (document or ref):
        source = citation(document, edition, ref, confirmed_by)
    if source is None:
        source = defaults.get("source")
    if not isinstance(source, str) or not source.strip():
        raise SpecError("missing 'source' (where the number comes from): give a source or "
                        "document and ref", key=f"{key}.source")
    conf = merged.get("confidence")
    if conf not in CONFIDENCE_TAGS:
        raise SpecError(
            f"confidence must be one of {', '.join(CONFIDENCE_TAGS)}, got {conf!r}",
            key=f"{key}.confidence",
        )
    ref_obj = BoundaryRef(
        set=set_name,
        name=key,
        value=_parse_value(f"{key}.value", raw["value"]),
        source=source,
        confidence=str(conf),
        units=str(merged.get("units", "")),
        note=str(raw.get("note", "")),
        document=document,
        edition=edition,
        ref=ref,
        confirmed_by=confirmed_by,
        variant=variant,
    )
    alts = raw.get("alternatives")
    if alts is None:
        return ref_obj
    if variant:
        raise SpecError("an alternative cannot have alternatives", key=key)
    if not isinstance(alts, list) or not alts:
        raise SpecError("must be a non-empty list of alternatives", key=f"{key}.alternatives")
    parsed = []
    for i, alt in enumerate(alts):
        where = f"{key}.alternatives[{i}]"
        name = alt.get("name") if isinstance(alt, Mapping) else None
        if not isinstance(name, str) or not name:
            raise SpecError("every alternative needs a 'name'", key=where)
        # an alternative inherits units only; its document and sources are its own
        parsed.append(_entry(set_name, key, alt, {"units": ref_obj.units}, variant=name))
    names = [a.variant for a in parsed]
    if len(set(names)) != len(names):
        raise SpecError(f"alternative names repeat: {names}", key=f"{key}.alternatives")
    return replace(ref_obj, alternatives=tuple(parsed))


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
        defaults = {k: data.get(k) for k in _SET_DEFAULTS}
        try:
            entries = {str(k): _entry(name, str(k), v, defaults) for k, v in bounds.items()}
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
            if "source" not in raw and not ("document" in raw or "ref" in raw):
                raw["source"] = "spec-supplied (company criteria)"
            raw.setdefault("confidence", "spec")
            if old is not None:
                raw.setdefault("units", old.units)
            new[key] = _entry(SPEC_SET, key, raw, {})
        return BoundarySet(name=f"{self.name}+spec", entries=new)


def available_sets() -> tuple[str, ...]:
    """Names of the shipped boundary sets (file stems; ``_*.yaml`` are not sets)."""
    folder = resources.files("fqcheck.criteria").joinpath("boundaries")
    return tuple(sorted(p.name[:-5] for p in folder.iterdir()
                        if p.name.endswith(".yaml") and not p.name.startswith("_")))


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


#: ``settings.standard`` -> the two editions' sets, the selected document last (it wins).
STANDARDS: Mapping[str, tuple[str, ...]] = MappingProxyType({
    "MIL-STD-1797A": ("mil-f-8785c", "mil-std-1797a"),
    "MIL-F-8785C": ("mil-std-1797a", "mil-f-8785c"),
})
DEFAULT_STANDARD = "MIL-STD-1797A"
#: Criteria neither MIL edition tabulates here: secondary sets, the same under both.
COMMON_SETS = ("bandwidth-dryden", "gibson", "neal-smith-dryden", "muad")


def edition_sets(standard: str = DEFAULT_STANDARD) -> tuple[str, ...]:
    """The shipped sets for a ``settings.standard``, in combining order."""
    if standard not in STANDARDS:
        raise SpecError(f"unknown standard {standard!r} (known: {', '.join(STANDARDS)})",
                        key="standard")
    return (*STANDARDS[standard], *COMMON_SETS)


# The sets that together cover every criterion under the default standard.
DEFAULT_SETS = edition_sets(DEFAULT_STANDARD)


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


@functools.lru_cache(maxsize=4)
def default_boundaries(standard: str = DEFAULT_STANDARD) -> BoundarySet:
    """Every set of ``standard`` combined: what a criterion uses when the caller names none."""
    return load_boundaries(edition_sets(standard))
