"""``checks:``, ``comparisons:`` and ``timing_checks:``: criteria, A-vs-B and channel timing."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    Discriminator,
    Field,
    StrictBool,
    Tag,
    field_validator,
    model_validator,
)

from fqcheck.data.models import TransferFunctionModel
from fqcheck.spec.schema.base import (
    MAX_ITEMS,
    MAX_PARAMS,
    Fraction,
    FreeMapping,
    FrequencyPair,
    Id,
    NonEmpty,
    NonNegativeNumber,
    StrictModel,
    Text,
    Windows,
    increasing_pair,
    positive_pair,
)
from fqcheck.spec.schema.datasets import TransferFunctionSpec
from fqcheck.spec.schema.settings import AircraftClass, Category, FlightPhase, Level, phase_category


def _boundaries_kind(v: Any) -> str:
    return "<boundary set name>" if isinstance(v, str) else "<inline boundaries>"


#: A boundary set by name, or boundaries given inline (a mapping checked as free values).
BoundariesSpec = Annotated[Annotated[NonEmpty, Tag("<boundary set name>")]
                           | Annotated[FreeMapping, Tag("<inline boundaries>")],
                           Discriminator(_boundaries_kind)]


class Check(StrictModel):
    """A criterion evaluated on a fit or a response.  ``id`` defaults to
    ``<criterion>:<fit or response>``."""

    criterion: NonEmpty
    fit: Id | None = None
    response: Id | None = None
    boundaries: BoundariesSpec | None = None
    category: Category | None = None
    flight_phase: FlightPhase | None = None
    aircraft_class: AircraftClass | None = None
    required_level: Level | None = None
    options: FreeMapping = {}
    required: StrictBool | None = Field(
        None, description="part of the campaign's claim (default true); false: informational")
    id: NonEmpty  # last, so a missing criterion/subject is reported before the auto id

    @model_validator(mode="before")
    @classmethod
    def _auto_id(cls, v: Any) -> Any:
        # a placeholder "?" part only survives when another error is raised anyway
        if isinstance(v, dict) and v.get("id") is None:
            subject = v.get("fit", v.get("response"))
            return {**v, "id": f"{v.get('criterion', '?')}:{subject or '?'}"}
        return v

    @model_validator(mode="after")
    def _one_subject(self) -> Check:
        if (self.fit is None) == (self.response is None):
            raise ValueError("give exactly one of 'fit' or 'response'")
        if self.flight_phase is not None:
            cat = phase_category(self.flight_phase)
            if self.category is not None and self.category != cat:
                raise ValueError(f"flight_phase {self.flight_phase} is Category {cat}, but "
                                 f"category is {self.category}")
        return self

    @property
    def subject(self) -> str:
        return self.fit if self.fit is not None else str(self.response)


def _param_tolerance_kind(v: Any) -> str:
    return "<per parameter>" if isinstance(v, dict) else "<every parameter>"


#: One tolerance for every parameter, or a mapping parameter -> tolerance.
ParamTolerance = Annotated[
    Annotated[NonNegativeNumber, Tag("<every parameter>")]
    | Annotated[dict[Text, NonNegativeNumber], Field(max_length=MAX_PARAMS),
                Tag("<per parameter>")],
    Discriminator(_param_tolerance_kind)]


class ComparisonTolerances(StrictModel):
    """What a comparison's claim allows (docs/spec.md, comparisons).  Every number is a
    finite number: a NaN or an infinity can never turn a difference into a pass."""

    band: Annotated[FrequencyPair, Field(description="[lo, hi] rad/s: the compared "
                                                      "(required) band")] | None = None
    required_band: Annotated[FrequencyPair, Field(description="model_following: [lo, hi] "
                                                               "rad/s where following must "
                                                               "be accurate")] | None = None
    require_muad: StrictBool = True
    spread_fraction: NonNegativeNumber = 0.25
    param_rel: ParamTolerance | None = None
    param_abs: ParamTolerance | None = None
    criteria_rel: NonNegativeNumber | None = None
    allow_level_change: StrictBool = False

    @model_validator(mode="before")
    @classmethod
    def _replaced(cls, v: Any) -> Any:
        if isinstance(v, dict):
            for old in ("muad_sigma", "muad_min_points"):
                if old in v:
                    raise ValueError(
                        f"'{old}' is no longer a tolerance: the random error is allowed for "
                        "by settings.confidence (the simultaneous confidence band of the "
                        "difference, docs/statistics.md), and no point is ignored")
        return v

    @field_validator("band", "required_band")
    @classmethod
    def _band(cls, v: tuple[float, float] | None) -> tuple[float, float] | None:
        return None if v is None else positive_pair(increasing_pair(v))


class Comparison(StrictModel):
    """A-vs-B.  ``baseline``/``candidate`` name fits (or responses; a fit wins if both
    have that id).  ``id`` defaults to ``<kind>:<baseline>:<candidate>``."""

    kind: Literal["redesign_transparency", "same_type_rating", "model_validation",
                  "model_following"]
    baseline: Id
    candidate: Id
    spread: Annotated[list[Id], Field(max_length=MAX_ITEMS)] | None = None
    tolerances: ComparisonTolerances = ComparisonTolerances()
    required: StrictBool | None = Field(
        None, description="part of the campaign's claim (default true); false: informational")
    id: NonEmpty  # last, like Check.id

    @model_validator(mode="before")
    @classmethod
    def _auto_id(cls, v: Any) -> Any:
        if isinstance(v, dict) and v.get("id") is None:
            parts = (v.get(k, "?") for k in ("kind", "baseline", "candidate"))
            return {**v, "id": ":".join(str(p) for p in parts)}
        return v


RELATIONS = ("same", "derivative", "integral")


def _relation_kind(v: Any) -> str:
    if isinstance(v, dict | TransferFunctionSpec):
        return "<reference transfer function>"
    return "<relation name>"


RelationSpec = Annotated[
    Annotated[Literal["same", "derivative", "integral"], Tag("<relation name>")]
    | Annotated[TransferFunctionSpec, Tag("<reference transfer function>")],
    Discriminator(_relation_kind),
]


class TimingCheck(StrictModel):
    """A relative time offset between two channels whose relation is known: ``output`` =
    H_ref(s) ``input`` with H_ref from ``relation`` (``same``: 1, ``derivative``: s,
    ``integral``: 1/s, or ``{num, den, delay}`` in s).  The response output/input is
    identified over ``band`` (rad/s) and the phase of H / H_ref fitted by a line
    (``freqresp.fit_time_offset``).  ``id`` defaults to ``timing:<dataset>:<input>:<output>``."""

    dataset: Id
    input: Id
    output: Id
    relation: RelationSpec = "same"
    band: Annotated[FrequencyPair,
                    Field(description="[lo, hi] in rad/s, 0 < lo < hi")] | None = None
    coherence_threshold: Fraction | None = None
    tolerance_s: NonNegativeNumber = 0.0
    windows: Windows | None = None
    id: NonEmpty  # last, like Check.id

    @model_validator(mode="before")
    @classmethod
    def _auto_id(cls, v: Any) -> Any:
        if isinstance(v, dict) and v.get("id") is None:
            parts = (v.get(k, "?") for k in ("dataset", "input", "output"))
            return {**v, "id": "timing:" + ":".join(str(p) for p in parts)}
        return v

    @field_validator("band")
    @classmethod
    def _band(cls, v: tuple[float, float] | None) -> tuple[float, float] | None:
        return None if v is None else positive_pair(increasing_pair(v))

    @property
    def reference(self) -> TransferFunctionModel:
        """H_ref(s) as a transfer function."""
        if isinstance(self.relation, TransferFunctionSpec):
            return self.relation.transfer_function()
        num, den = {"same": ((1.0,), (1.0,)), "derivative": ((1.0, 0.0), (1.0,)),
                    "integral": ((1.0,), (1.0, 0.0))}[self.relation]
        return TransferFunctionModel(num, den)
