"""Criterion registry: every criterion module by its id (part of the spec contract).

    evaluate(criterion_id, inputs, options, boundaries, id) -> Verdict

calls the module's ``evaluate``; ``list_criteria()`` gives (id, title, references) for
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
from fqcheck.criteria.verdict import Verdict
from fqcheck.errors import SpecError

Evaluator = Callable[[CriterionInputs, Options | None, BoundarySet | None, str], Verdict]


class CriterionInfo(NamedTuple):
    id: str
    title: str
    references: tuple[str, ...]


_MODULES: dict[str, ModuleType] = {}


def register(module: ModuleType) -> None:
    """Register a criterion module (needs ID, TITLE, REFERENCES, evaluate)."""
    for attr in ("ID", "TITLE", "REFERENCES", "evaluate"):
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
    """(id, title, references) of every registered criterion, in registry order."""
    return [CriterionInfo(m.ID, m.TITLE, tuple(m.REFERENCES)) for m in _MODULES.values()]
