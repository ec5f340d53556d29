"""The whole YAML document, and the tags of its tagged unions."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import (
    BaseModel,
    Field,
    StrictBool,
    StrictInt,
    field_validator,
    model_validator,
)

from fqcheck.spec.schema.analysis import CustomForm, Fit, Phugoid, Response
from fqcheck.spec.schema.base import (
    MAX_ITEMS,
    SCHEMA_VERSION,
    Id,
    LongText,
    NonEmpty,
    StrictModel,
    Text,
)
from fqcheck.spec.schema.checks import Check, Comparison, TimingCheck
from fqcheck.spec.schema.datasets import (
    Dataset,
    FileDataset,
    ModelDataset,
    SimulateDataset,
    StateSpaceSpec,
    TransferFunctionSpec,
)
from fqcheck.spec.schema.scaling import ChannelSets, DatasetDefaults, TestMatrix
from fqcheck.spec.schema.settings import Settings


class SpecDocument(StrictModel):
    """The whole YAML document."""

    fqcheck: StrictInt
    title: NonEmpty
    aircraft: Text = ""
    purpose: LongText = ""
    data_date: Text = ""
    allow_outside_paths: StrictBool = False
    settings: Settings = Settings()
    channel_sets: ChannelSets = {}
    dataset_defaults: DatasetDefaults = DatasetDefaults()
    test_matrix: TestMatrix | None = None
    datasets: Annotated[dict[Id, Dataset], Field(min_length=1, max_length=MAX_ITEMS)]
    responses: Annotated[dict[Id, Response], Field(max_length=MAX_ITEMS)] = {}
    fits: Annotated[dict[Id, Fit], Field(max_length=MAX_ITEMS)] = {}
    phugoid: Annotated[dict[Id, Phugoid], Field(max_length=MAX_ITEMS)] = {}
    checks: Annotated[list[Check], Field(max_length=MAX_ITEMS)] = []
    comparisons: Annotated[list[Comparison], Field(max_length=MAX_ITEMS)] = []
    timing_checks: Annotated[list[TimingCheck], Field(max_length=MAX_ITEMS)] = []

    @model_validator(mode="before")
    @classmethod
    def _empty_sections(cls, v: Any) -> Any:
        # "fits:" with nothing under it is an empty section, not an error
        if isinstance(v, dict):
            empty: dict[str, Any] = {"responses": {}, "fits": {}, "phugoid": {}, "checks": [],
                                     "comparisons": [], "timing_checks": [], "settings": {},
                                     "channel_sets": {}, "dataset_defaults": {}}
            return {k: (empty[k] if k in empty and val is None else val) for k, val in v.items()}
        return v

    @field_validator("fqcheck")
    @classmethod
    def _version(cls, v: int) -> int:
        if v != SCHEMA_VERSION:
            raise ValueError(f"schema version {v} is not supported; this fqcheck reads "
                             f"version {SCHEMA_VERSION}")
        return v


# loc elements pydantic inserts for tagged unions (they are not keys of the YAML).
UNION_TAGS: dict[str, type[BaseModel] | None] = {
    "<form name>": None, "<form list>": None, "<custom form>": CustomForm,
    "<transfer function>": TransferFunctionSpec, "<state space>": StateSpaceSpec,
    "<file dataset>": FileDataset, "<model dataset>": ModelDataset,
    "<simulate dataset>": SimulateDataset,
    "<relation name>": None, "<reference transfer function>": TransferFunctionSpec,
    "<number>": None, "<text>": None,
    "<boundary set name>": None, "<inline boundaries>": None,
    "<every parameter>": None, "<per parameter>": None,
}
