"""Criterion registry: every criterion module by its id (part of the spec contract).

    evaluate(criterion_id, inputs, options, boundaries, id) -> Verdict

calls the module's ``evaluate``; ``list_criteria()`` gives (id, title, references,
prefixes) and ``criterion_boundaries`` the boundaries a criterion reads, for
``fqcheck criteria``.
"""

from __future__ import annotations

from collections.abc import Callable
from types import ModuleType
from typing import NamedTuple

from fqcheck.criteria import (
    bandwidth,
    cap,
    dropback,
    dutch_roll,
    equivalent_time_delay,
    muad,
    neal_smith,
    omega_sp,
    omega_sp_t_theta2,
    phase_rate,
    roll_mode,
    spiral,
    zeta_sp,
)
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.errors import SpecError

Evaluator = Callable[[CriterionInputs, Options | None, BoundarySet | None, str], Verdict]


class CriterionInfo(NamedTuple):
    id: str
    title: str
    references: tuple[str, ...]
    prefixes: tuple[str, ...] = ()  # the boundary-key prefixes it reads


_MODULES: dict[str, ModuleType] = {}


def register(module: ModuleType) -> None:
    """Register a criterion module (needs ID, TITLE, REFERENCES, PREFIXES, evaluate)."""
    for attr in ("ID", "TITLE", "REFERENCES", "PREFIXES", "evaluate"):
        if not hasattr(module, attr):
            raise TypeError(f"criterion module {module.__name__} lacks {attr}")
    if module.ID in _MODULES and _MODULES[module.ID] is not module:
        raise ValueError(f"criterion id {module.ID!r} registered twice")
    _MODULES[module.ID] = module


for _m in (cap, zeta_sp, omega_sp, omega_sp_t_theta2, equivalent_time_delay, muad, bandwidth,
           phase_rate, dropback, neal_smith, dutch_roll, roll_mode, spiral):
    register(_m)

CRITERION_IDS = tuple(_MODULES)


def get(criterion_id: str) -> Evaluator:
    """The evaluate function of a criterion; SpecError naming the id if unknown."""
    if criterion_id not in _MODULES:
        raise SpecError(
            f"unknown criterion {criterion_id!r} (known: {', '.join(CRITERION_IDS)})",
            key="criterion",
        )
    return _MODULES[criterion_id].evaluate


def evaluate(
    criterion_id: str,
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str | None = None,
) -> Verdict:
    """Evaluate one criterion; ``id`` is the check's id (defaults to the criterion id)."""
    return get(criterion_id)(inputs, options, boundaries, id or criterion_id)


def list_criteria() -> list[CriterionInfo]:
    """(id, title, references, prefixes) of every registered criterion, in registry order."""
    return [CriterionInfo(m.ID, m.TITLE, tuple(m.REFERENCES), tuple(m.PREFIXES))
            for m in _MODULES.values()]


def criterion_boundaries(criterion_id: str, bset: BoundarySet) -> list[BoundaryRef]:
    """The boundaries of ``bset`` that criterion ``criterion_id`` reads, in set order."""
    prefixes = tuple(_MODULES[criterion_id].PREFIXES) if criterion_id in _MODULES else ()
    if not prefixes:
        get(criterion_id)  # raises SpecError naming the unknown id
    return [r for k, r in bset.entries.items() if k.split(".", 1)[0] in prefixes]
