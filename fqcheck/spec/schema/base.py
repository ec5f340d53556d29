"""Shared pieces of the spec schema: strict number and text types, ids, pairs, the base model."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    Strict,
    StringConstraints,
)

SCHEMA_VERSION = 1
ID_PATTERN = r"^[A-Za-z_][A-Za-z0-9_\-]*$"
FORMATS = ("csv", "mat", "hdf5", "parquet")
COST_CONVENTIONS = ("seed", "mil1797a", "dryden", "cifer", "weighted")
COMPARISON_KINDS = ("redesign_transparency", "same_type_rating", "model_validation",
                    "model_following")


# A finite number; a bool or a quoted string is not a number.
Number = Annotated[float, Strict(), Field(allow_inf_nan=False)]
PositiveNumber = Annotated[float, Strict(), Field(allow_inf_nan=False, gt=0)]
NonNegativeNumber = Annotated[float, Strict(), Field(allow_inf_nan=False, ge=0)]
Id = Annotated[str, StringConstraints(pattern=ID_PATTERN)]
Text = Annotated[str, Strict()]
NonEmpty = Annotated[str, Strict(), StringConstraints(min_length=1)]


def as_pair(value: Any) -> Any:
    """A two-element list or tuple passes; any other length is an error naming it."""
    if isinstance(value, list | tuple) and len(value) != 2:
        raise ValueError(f"must be a pair [lo, hi], got {len(value)} value(s)")
    return value


def increasing_pair(value: tuple[float, float]) -> tuple[float, float]:
    if not value[0] < value[1]:
        raise ValueError(f"needs lo < hi, got [{value[0]:g}, {value[1]:g}]")
    return value


def positive_pair(value: tuple[float, float]) -> tuple[float, float]:
    if not value[0] > 0:
        raise ValueError(f"both ends must be > 0, got [{value[0]:g}, {value[1]:g}]")
    return value


Pair = Annotated[tuple[Number, Number], BeforeValidator(as_pair)]


class StrictModel(BaseModel):
    """Every spec mapping: unknown keys are errors, the result is immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)
