"""``channel_sets``, ``dataset_defaults`` and ``test_matrix``: the keys that make a spec
scale (``fqcheck.spec.expand`` expands them before the rest is validated; these models
document them for editors and check what is left of them)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field

from fqcheck.spec.schema.base import Id, NonEmpty, Number, PositiveNumber, StrictModel, Text
from fqcheck.spec.schema.datasets import ChannelSpec, Condition, Segment
from fqcheck.spec.schema.units import UnitsText

ChannelSets = dict[Id, Annotated[dict[Id, ChannelSpec], Field(min_length=1)]]


class ChannelOverride(StrictModel):
    """Keys of a channel that replace those of its channel set (or default) entry."""

    column: NonEmpty | None = None
    units: UnitsText | None = None
    scale: Number | None = None
    delay: Number | None = None
    time: NonEmpty | None = None


class DatasetDefaults(StrictModel):
    """Keys every file dataset (and test point) starts from; its own keys win."""

    file: NonEmpty | None = None
    format: Literal["csv", "mat", "hdf5", "parquet"] | None = None
    time: NonEmpty | None = None
    sample_rate_hz: PositiveNumber | None = None
    channel_set: Id | None = None
    channels: dict[Id, ChannelOverride] = {}
    segments: list[Segment] | None = None
    condition: Condition = {}
    description: Text = ""


Rule = dict[str, Any]


class TestMatrix(StrictModel):
    """A table of test points (one row each) and the rules that expand over its rows."""

    __test__ = False  # not a pytest test class

    columns: Annotated[list[NonEmpty], Field(min_length=1)]
    points: list[list[Any]] = []
    rule_columns: list[NonEmpty] = []
    dataset: Rule = {}
    responses: dict[str, Rule] = {}
    phugoid: dict[str, Rule] = {}
    fits: dict[str, Rule] = {}
    checks: list[Rule] = []
    comparisons: list[Rule] = []
    timing_checks: list[Rule] = []


__all__ = ["ChannelOverride", "ChannelSets", "DatasetDefaults", "TestMatrix"]
