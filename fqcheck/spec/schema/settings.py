"""``settings:``: cost convention, frequency grid, coherence threshold, criteria options."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (
    Field,
    StrictBool,
    StrictInt,
    field_validator,
    model_validator,
)

from fqcheck.spec.schema.base import (
    MAX_COST_POINTS,
    MAX_GRID_POINTS,
    MAX_POINTS_PER_DECADE,
    Fraction,
    Frequency,
    NonEmpty,
    NonNegativeNumber,
    Number,
    StrictModel,
)
from fqcheck.spec.schema.units import CanonicalUnits

CostPoints = Annotated[StrictInt, Field(ge=2, le=MAX_COST_POINTS)]
PointsPerDecade = Annotated[StrictInt, Field(ge=1, le=MAX_POINTS_PER_DECADE)]


def grid_points(omega_min: float, omega_max: float, points_per_decade: int) -> int:
    """Points of the log grid from ``omega_min`` to ``omega_max`` (the identification's
    ``ceil(ppd * decades) + 1``; decades by a difference of logs, which cannot overflow)."""
    decades = math.log10(omega_max) - math.log10(omega_min)
    return math.ceil(points_per_decade * decades) + 1


def check_grid(omega_min: float, omega_max: float, points_per_decade: int) -> None:
    """ValueError unless min < max and the grid has at most MAX_GRID_POINTS points."""
    if not omega_min < omega_max:
        raise ValueError(f"needs min < max, got min={omega_min:g}, max={omega_max:g}")
    n = grid_points(omega_min, omega_max, points_per_decade)
    if n > MAX_GRID_POINTS:
        raise ValueError(f"{points_per_decade} points per decade from {omega_min:g} to "
                         f"{omega_max:g} rad/s make {n} points; at most {MAX_GRID_POINTS}")


class CostSettings(StrictModel):
    """LOES matching cost.  ``None`` means: the convention's own value (criteria.md sec. 1)."""

    convention: Literal["seed", "mil1797a", "dryden", "cifer", "weighted"] = "seed"
    K: NonNegativeNumber | None = None
    n_points: CostPoints | None = None
    normalise_20_over_n: StrictBool | None = None
    coherence_weighting: StrictBool | None = None


class CostOverride(StrictModel):
    """A fit's override of ``settings.cost``: only the keys given replace the settings."""

    convention: Literal["seed", "mil1797a", "dryden", "cifer", "weighted"] | None = None
    K: NonNegativeNumber | None = None
    n_points: CostPoints | None = None
    normalise_20_over_n: StrictBool | None = None
    coherence_weighting: StrictBool | None = None


class OmegaGrid(StrictModel):
    """Log-spaced frequency grid, rad/s."""

    min: Frequency = 0.05
    max: Frequency = 50.0
    points_per_decade: PointsPerDecade = 30

    @model_validator(mode="after")
    def _ordered(self) -> OmegaGrid:
        check_grid(self.min, self.max, self.points_per_decade)
        return self


class OmegaOverride(StrictModel):
    """A response's override of ``settings.omega``: only the keys given replace the settings."""

    min: Frequency | None = None
    max: Frequency | None = None
    points_per_decade: PointsPerDecade | None = None


Category = Literal["A", "B", "C"]
#: II-C carrier-based, II-L land-based (MIL-F-8785C 1.3); plain II where the tables agree.
AircraftClass = Literal["I", "II", "II-C", "II-L", "III", "IV"]
Level = Literal[1, 2, 3]
#: Flight phases (MIL-F-8785C 1.3.2) by category; fqcheck.criteria.inputs.FLIGHT_PHASES.
PHASES_BY_CATEGORY = {
    "A": ("CO", "GA", "WD", "AR", "RC", "RR", "TF", "AS", "FF"),
    "B": ("CL", "CR", "LO", "RT", "D", "ED", "DE", "AD"),
    "C": ("TO", "CT", "PA", "WO", "L"),
}
FlightPhase = Literal["CO", "GA", "WD", "AR", "RC", "RR", "TF", "AS", "FF",
                      "CL", "CR", "LO", "RT", "D", "ED", "DE", "AD",
                      "TO", "CT", "PA", "WO", "L"]
Standard = Literal["MIL-STD-1797A", "MIL-F-8785C"]


def phase_category(phase: str) -> str:
    return next(c for c, ps in PHASES_BY_CATEGORY.items() if phase in ps)


class Settings(StrictModel):
    coherence_threshold: Fraction = 0.6
    confidence: Annotated[Number, Field(ge=0.5, lt=1, description=(
        "the confidence at which checks and comparisons must show their claims "
        "(docs/statistics.md)"))] = 0.95
    cost: CostSettings = CostSettings()
    boundaries: NonEmpty = "mil-std-1797a"
    standard: Standard = "MIL-STD-1797A"
    category: Category = "A"
    flight_phase: FlightPhase | None = None
    aircraft_class: AircraftClass = "III"
    required_level: Level = 1
    omega: OmegaGrid = OmegaGrid()
    units: CanonicalUnits = {}  # {kind: units} replacing entries of the canonical set

    @field_validator("required_level", mode="before")
    @classmethod
    def _no_bool(cls, v: Any) -> Any:
        if isinstance(v, bool):
            raise ValueError("must be 1, 2 or 3")
        return v

    @model_validator(mode="after")
    def _phase_in_category(self) -> Settings:
        """A flight phase sets the category unless one is given; a given one must match."""
        if self.flight_phase is None:
            return self
        cat = phase_category(self.flight_phase)
        if "category" in self.model_fields_set and self.category != cat:
            raise ValueError(f"flight_phase {self.flight_phase} is Category {cat}, but "
                             f"category is {self.category}")
        object.__setattr__(self, "category", cat)
        return self
