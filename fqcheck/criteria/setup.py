"""A check's criterion options and boundary set, from the check and the spec's settings.

Data-free, so that ``fqcheck validate`` refuses a bad option or boundary as ``run`` does
without reading a record. ``check`` and ``settings`` are the spec's objects (any object
with their fields: this layer does not import the spec). Errors are FqcheckErrors whose
``key`` is relative to the check (``options.<name>``, ``boundaries.<name>``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from fqcheck.criteria.boundaries import BoundarySet, edition_sets, load_boundaries
from fqcheck.criteria.inputs import FLIGHT_PHASES, Options
from fqcheck.errors import FqcheckError


def check_options(check: Any, settings: Any) -> Options:
    """The Options of ``check``: its own category, flight phase, class and required Level,
    else the settings' (the check's flight phase, else the settings' when the check keeps
    the settings' category), and its ``options`` mapping."""
    phase = check.flight_phase or (settings.flight_phase if check.category in (
        None, settings.category) else None)
    try:
        return Options.from_mapping({
            "category": check.category or (FLIGHT_PHASES[phase] if phase else None)
            or settings.category,
            "flight_phase": phase,
            "aircraft_class": check.aircraft_class or settings.aircraft_class,
            "required_level": check.required_level or settings.required_level,
            "coherence_threshold": settings.coherence_threshold,
            "standard": settings.standard,
            **check.options,
        })
    except FqcheckError as err:
        raise type(err)(err.message, key=f"options.{err.key}" if err.key else None,
                        hint=err.hint) from err
    except (TypeError, ValueError) as exc:  # e.g. a word where an option wants a number
        bad = next((k for k, v in check.options.items() if not _option_ok(k, v)), None)
        raise FqcheckError(f"bad value for criterion option {bad!r} ({exc})" if bad else
                           f"bad criterion options ({exc})",
                           key=f"options.{bad}" if bad else "options",
                           hint="docs/criteria.md lists the options and their types") from None


def check_boundaries(chosen: str | Mapping[str, object] | None, settings: Any) -> BoundarySet:
    """The boundary set a check reads: the edition's sets (``settings.standard``), a named
    set added, or the edition's sets with inline overrides; ``chosen`` None means
    ``settings.boundaries``."""
    chosen = settings.boundaries if chosen is None else chosen
    sets = edition_sets(settings.standard)
    try:
        if isinstance(chosen, str):
            names = list(sets) + ([chosen] if chosen not in sets else [])
            return load_boundaries(names)
        return load_boundaries(sets, overrides=chosen)
    except FqcheckError as err:
        inline = err.key and not isinstance(chosen, str)
        raise type(err)(err.message, key=f"boundaries.{err.key}" if inline
                        else "boundaries", hint=err.hint) from err


def _option_ok(name: str, value: object) -> bool:
    try:
        Options.from_mapping({name: value})
    except (FqcheckError, TypeError, ValueError):
        return False
    return True
