"""``settings:``: cost convention, frequency grid, coherence threshold, criteria options."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    Field,
    Strict,
    StrictBool,
    StrictInt,
    field_validator,
    model_validator,
)

from fqcheck.spec.schema.base import NonEmpty, NonNegativeNumber, PositiveNumber, StrictModel
from fqcheck.spec.schema.units import CanonicalUnits


class CostSettings(StrictModel):
    """LOES matching cost.  ``None`` means: the convention's own value (criteria.md sec. 1)."""

    convention: Literal["seed", "mil1797a", "cifer"] = "seed"
    K: NonNegativeNumber | None = None
    n_points: Annotated[StrictInt, Field(ge=2)] | None = None
    normalise_20_over_n: StrictBool | None = None
    coherence_weighting: StrictBool | None = None


class CostOverride(StrictModel):
    """A fit's override of ``settings.cost``: only the keys given replace the settings."""

    convention: Literal["seed", "mil1797a", "cifer"] | None = None
    K: NonNegativeNumber | None = None
    n_points: Annotated[StrictInt, Field(ge=2)] | None = None
    normalise_20_over_n: StrictBool | None = None
    coherence_weighting: StrictBool | None = None


class OmegaGrid(StrictModel):
    """Log-spaced frequency grid, rad/s."""

    min: PositiveNumber = 0.05
    max: PositiveNumber = 50.0
    points_per_decade: Annotated[StrictInt, Field(ge=1, le=1000)] = 30

    @model_validator(mode="after")
    def _ordered(self) -> OmegaGrid:
        if not self.min < self.max:
            raise ValueError(f"needs min < max, got min={self.min:g}, max={self.max:g}")
        return self


class OmegaOverride(StrictModel):
    """A response's override of ``settings.omega``: only the keys given replace the settings."""

    min: PositiveNumber | None = None
    max: PositiveNumber | None = None
    points_per_decade: Annotated[StrictInt, Field(ge=1, le=1000)] | None = None


Category = Literal["A", "B", "C"]
AircraftClass = Literal["I", "II", "III", "IV"]
Level = Literal[1, 2, 3]


class Settings(StrictModel):
    coherence_threshold: Annotated[float, Strict(), Field(gt=0, lt=1)] = 0.6
    confidence: Annotated[float, Strict(), Field(ge=0.5, lt=1, description=(
        "the confidence at which checks and comparisons must show their claims "
        "(docs/statistics.md)"))] = 0.95
    cost: CostSettings = CostSettings()
    boundaries: NonEmpty = "mil-std-1797a"
    category: Category = "A"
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
