"""Shared pieces of the spec schema: strict number and text types, ids, pairs, the base model.

Every number a spec gives passes through one of the number types here (finite, at most
``MAX_MAGNITUDE`` in size) and every string through one of the text types (bounded
length, no control characters); the ``MAX_*`` constants are the limits on every size the
spec controls (docs/reliability.md lists them). A new key should take one of these types,
so it inherits the limits.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Annotated, Any

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    Strict,
    StringConstraints,
    Tag,
)

SCHEMA_VERSION = 1
ID_PATTERN = r"^[A-Za-z_][A-Za-z0-9_\-]*$"
FORMATS = ("csv", "mat", "hdf5", "parquet")
COST_CONVENTIONS = ("seed", "mil1797a", "dryden", "cifer", "weighted")
COMPARISON_KINDS = ("redesign_transparency", "same_type_rating", "model_validation",
                    "model_following")

# --- limits on what a spec may ask for ----------------------------------------------------
#: Largest magnitude of a spec number (2^53 ~ 9e15 is where float64 stops counting whole
#: units); model coefficients, which are products of many roots, may reach MAX_COEFFICIENT.
MAX_MAGNITUDE = 1e15
MAX_COEFFICIENT = 1e100
#: Frequencies (rad/s) a spec may name: grids, fit ranges, bands.
MIN_FREQUENCY, MAX_FREQUENCY = 1e-6, 1e6
MAX_ID_CHARS = 64
MAX_TEXT_CHARS = 500
MAX_LONG_TEXT_CHARS = 20_000  # purpose, description
MAX_PATH_CHARS = 4096  # Linux PATH_MAX
MAX_ITEMS = 200  # datasets, responses, fits, phugoids, checks, comparisons, timing checks
MAX_CHANNELS = 100
MAX_SEGMENTS = 100
MAX_WINDOWS = 12
MAX_COEFFICIENTS = 31  # a polynomial of order 30
MAX_STATES = 30
MAX_PARAMS = 50  # entries of fixed, initial, bounds, condition; factors of a custom form
MAX_COST_POINTS = 1000
MAX_POINTS_PER_DECADE = 1000
MAX_GRID_POINTS = 5000
MAX_FREE_ITEMS = 1000  # a list or mapping inside options, tolerances, inline boundaries
MAX_FREE_DEPTH = 10

# C0 and C1 control characters other than tab, newline and carriage return; the
# non-characters XML (the report) refuses
_CONTROL_RE = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\ufffe\uffff]")


def _magnitude(limit: float) -> AfterValidator:
    def check(v: float) -> float:
        if abs(v) > limit:
            raise ValueError(f"{v:g} is larger in magnitude than {limit:g}, the most a spec "
                             "number may be (a typo, or a number that overflows)")
        return v

    return AfterValidator(check)


def _no_control(v: str) -> str:
    m = _CONTROL_RE.search(v)
    if m is not None:
        what = "non-character" if ord(m.group()) > 0xFFFD else "control character"
        raise ValueError(f"{what} U+{ord(m.group()):04X} at position {m.start()} is not "
                         "allowed in a spec string")
    return v


# Numbers: finite floats of at most MAX_MAGNITUDE; a bool or a quoted string is not a number.
# Narrow one with pydantic's constraints, e.g. ``Annotated[Number, Field(gt=0, lt=1)]``.
Number = Annotated[float, Strict(), Field(allow_inf_nan=False), _magnitude(MAX_MAGNITUDE)]
PositiveNumber = Annotated[Number, Field(gt=0)]
NonNegativeNumber = Annotated[Number, Field(ge=0)]
Fraction = Annotated[Number, Field(gt=0, lt=1)]  # coherence thresholds
Frequency = Annotated[Number, Field(ge=MIN_FREQUENCY, le=MAX_FREQUENCY)]  # rad/s
Coefficient = Annotated[float, Strict(), Field(allow_inf_nan=False),
                        _magnitude(MAX_COEFFICIENT)]

# Text: at most MAX_TEXT_CHARS characters (LongText, PathText: more), no control characters.
Text = Annotated[str, Strict(), StringConstraints(max_length=MAX_TEXT_CHARS),
                 AfterValidator(_no_control)]
LongText = Annotated[str, Strict(), StringConstraints(max_length=MAX_LONG_TEXT_CHARS),
                     AfterValidator(_no_control)]
NonEmpty = Annotated[str, Strict(), StringConstraints(min_length=1, max_length=MAX_TEXT_CHARS),
                     AfterValidator(_no_control)]
PathText = Annotated[str, Strict(), StringConstraints(min_length=1, max_length=MAX_PATH_CHARS),
                     AfterValidator(_no_control)]
Id = Annotated[str, StringConstraints(pattern=ID_PATTERN, max_length=MAX_ID_CHARS)]


def _number_or_text(v: Any) -> str | None:
    if isinstance(v, str):
        return "<text>"
    if isinstance(v, int | float) and not isinstance(v, bool):
        return "<number>"
    return None


#: A number or a string (a condition value, a fixed value or its reference): a number's
#: error is a number's alone (no "or a valid string").
NumberOrText = Annotated[Annotated[Number, Tag("<number>")] | Annotated[Text, Tag("<text>")],
                         Discriminator(_number_or_text, custom_error_type="number_or_text",
                                       custom_error_message="must be a number or a string")]


def check_free_value(value: Any, depth: int = 0) -> Any:
    """A free-form value (criterion options, tolerances, inline boundaries): numbers are
    finite and at most MAX_MAGNITUDE, strings bounded, containers bounded and shallow.
    A ValueError names the offending part (``[2].lo``) relative to the key."""

    def fail(where: str, message: str) -> ValueError:
        return ValueError(f"{where}: {message}" if where else message)

    def walk(v: Any, d: int, where: str) -> None:
        if d > MAX_FREE_DEPTH:
            raise fail(where, f"nested deeper than {MAX_FREE_DEPTH} levels")
        if isinstance(v, bool) or v is None:
            return
        if isinstance(v, int):
            if abs(v) > MAX_MAGNITUDE:
                raise fail(where, f"{v} is larger in magnitude than {MAX_MAGNITUDE:g}")
            return
        if isinstance(v, float):
            if not math.isfinite(v):
                raise fail(where, f"must be a finite number, got {v!r}")
            if abs(v) > MAX_MAGNITUDE:
                raise fail(where, f"{v:g} is larger in magnitude than {MAX_MAGNITUDE:g}")
            return
        if isinstance(v, str):
            if len(v) > MAX_TEXT_CHARS:
                raise fail(where, f"a string of {len(v)} characters (at most "
                                  f"{MAX_TEXT_CHARS})")
            _no_control(v)
            return
        if isinstance(v, list | tuple | Mapping):
            if len(v) > MAX_FREE_ITEMS:
                raise fail(where, f"{len(v)} items (at most {MAX_FREE_ITEMS})")
            items = (v.items() if isinstance(v, Mapping) else enumerate(v))
            for k, item in items:
                sub = f"{where}[{k}]" if isinstance(k, int) else (f"{where}.{k}" if where
                                                                  else str(k))
                walk(item, d + 1, sub)
            return
        raise fail(where, f"unsupported value {type(v).__name__}")

    walk(value, depth, "")
    return value


#: Any YAML value, checked by ``check_free_value`` (the values of options, tolerances ...).
def _free_value(value: Any) -> Any:
    # one parameter: pydantic 2.6 passes a ValidationInfo as the second argument of a
    # validator that has one, even a defaulted one (check_free_value's depth)
    return check_free_value(value)


FreeValue = Annotated[Any, AfterValidator(_free_value)]
#: A free-form mapping (criterion options, tolerances, inline boundaries): its values are
#: checked here and given their meaning where they are used.
FreeMapping = Annotated[dict[Text, FreeValue], Field(max_length=MAX_PARAMS)]
#: Window lengths (s) of a composite: at most MAX_WINDOWS of them.
Windows = Annotated[list[PositiveNumber], Field(min_length=1, max_length=MAX_WINDOWS)]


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
FrequencyPair = Annotated[tuple[Frequency, Frequency], BeforeValidator(as_pair)]


class StrictModel(BaseModel):
    """Every spec mapping: unknown keys are errors, the result is immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)
