"""``responses:``, ``fits:`` and ``phugoid:``: what to identify and which LOES to fit."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    BeforeValidator,
    Discriminator,
    Field,
    StrictBool,
    StrictInt,
    Tag,
    field_validator,
    model_validator,
)

from fqcheck.spec.schema.base import (
    MAX_PARAMS,
    Fraction,
    FrequencyPair,
    Id,
    LongText,
    NonEmpty,
    NonNegativeNumber,
    Number,
    NumberOrText,
    Pair,
    PositiveNumber,
    StrictModel,
    Text,
    Windows,
    as_pair,
    increasing_pair,
    positive_pair,
)
from fqcheck.spec.schema.settings import CostOverride, OmegaOverride


class FilterRemoved(StrictModel):
    """A filter the data system applied, whose exact response is divided out of the
    identified response (``freqresp.filtered``): a digital Butterworth low-pass of ``order``
    with -3 dB at ``cutoff_hz``, at the dataset's sample rate, on the output, the input or
    both channels."""

    kind: Literal["lowpass"]
    cutoff_hz: PositiveNumber
    order: Annotated[StrictInt, Field(ge=1, le=10)] = 4
    applied_to: Literal["output", "input", "both"] = "output"


class Response(StrictModel):
    """A frequency response of a dataset (input -> output for time histories).

    ``conditioned_on``: a second, correlated input channel whose linearly related part is
    removed from input and output (``freqresp.conditioned``); ``filter_removed``: a data
    system filter divided out of the result."""

    dataset: Id
    input: Id | None = None
    output: Id | None = None
    windows: Windows | None = None
    overlap: Annotated[Number, Field(ge=0, lt=1)] = 0.8
    omega: OmegaOverride | None = None
    coherence_threshold: Fraction | None = None
    conditioned_on: Id | None = None
    filter_removed: FilterRemoved | None = None


class Polynomial(StrictModel):
    """Factors of a custom form's polynomial: ``s`` integrators, real roots (s + a) and
    quadratics (s^2 + 2 zeta w s + w^2) named by their parameters."""

    s: Annotated[StrictInt, Field(ge=0, le=10)] = 0
    real: Annotated[list[Id], Field(max_length=MAX_PARAMS)] = []
    quadratic: Annotated[list[Annotated[tuple[Id, Id], BeforeValidator(as_pair)]],
                         Field(max_length=MAX_PARAMS)] = []


class CustomForm(StrictModel):
    """A custom LOES form, K * num / den * e^(-tau s) (the keys of ``loes.forms.custom_form``)."""

    numerator: Polynomial | None = None
    denominator: Polynomial
    gain: Id = "K"
    delay: Id | None = "tau"
    rhp_zeros_expected: StrictBool = False
    bounds: Annotated[dict[Text, Annotated[Pair, BeforeValidator(as_pair)]],
                      Field(max_length=MAX_PARAMS)] = {}
    description: LongText = ""

    @property
    def param_names(self) -> tuple[str, ...]:
        out: list[str] = [self.gain]
        for poly in (self.numerator, self.denominator):
            if poly is not None:
                out += list(poly.real) + [p for q in poly.quadratic for p in q]
        if self.delay is not None:
            out.append(self.delay)
        return tuple(out)


def _form_kind(v: Any) -> str:
    if isinstance(v, dict | CustomForm):
        return "<custom form>"
    if isinstance(v, list):
        return "<form list>"
    return "<form name>"


FormSpec = Annotated[
    Annotated[NonEmpty, Tag("<form name>")]
    | Annotated[list[NonEmpty], Field(min_length=1, max_length=MAX_PARAMS), Tag("<form list>")]
    | Annotated[CustomForm, Tag("<custom form>")],
    Discriminator(_form_kind),
]


class Fit(StrictModel):
    """A LOES fit of one response, or a simultaneous fit of several."""

    response: Id | None = None
    responses: Annotated[list[Id], Field(min_length=1, max_length=MAX_PARAMS)] | None = None
    form: FormSpec
    range: Annotated[FrequencyPair, Field(description="[lo, hi] in rad/s, 0 < lo < hi")]
    fixed: Annotated[dict[Text, NumberOrText], Field(max_length=MAX_PARAMS)] = {}
    initial: Annotated[dict[Text, Number], Field(max_length=MAX_PARAMS)] = {}
    bounds: Annotated[dict[Text, Pair], Field(max_length=MAX_PARAMS)] = {}
    cost: CostOverride | None = None
    share: list[Id] = Field(default=[], description="parameters every response of a "
                            "simultaneous fit shares beyond the denominator, e.g. [tau]")

    @field_validator("range")
    @classmethod
    def _range(cls, v: tuple[float, float]) -> tuple[float, float]:
        return positive_pair(increasing_pair(v))

    @field_validator("bounds")
    @classmethod
    def _bounds(cls, v: dict[str, tuple[float, float]]) -> dict[str, tuple[float, float]]:
        for name, b in v.items():
            if not b[0] < b[1]:
                raise ValueError(f"bounds of {name!r} need lo < hi, got [{b[0]:g}, {b[1]:g}]")
        return v

    @model_validator(mode="after")
    def _one_source(self) -> Fit:
        if (self.response is None) == (self.responses is None):
            raise ValueError("give exactly one of 'response' (one) or 'responses' (simultaneous)")
        if isinstance(self.form, list):
            if self.responses is None:
                raise ValueError("a list of forms needs 'responses' (one form per response)")
            if len(self.form) != len(self.responses):
                raise ValueError(f"{len(self.form)} forms for {len(self.responses)} responses; "
                                 "give one form per response")
        if self.share and len(self.response_ids) < 2:
            raise ValueError("'share' needs a simultaneous fit ('responses' with two or more)")
        return self

    @property
    def response_ids(self) -> tuple[str, ...]:
        """The fitted responses in order (one for a single fit)."""
        return (self.response,) if self.response is not None else tuple(self.responses or ())


class Phugoid(StrictModel):
    """Time-domain phugoid identification from a pull-and-release (seed: phugoid fixed)."""

    dataset: Id
    channel: Id
    release: NonNegativeNumber
    end: PositiveNumber | None = None

    @model_validator(mode="after")
    def _order(self) -> Phugoid:
        if self.end is not None and not self.end > self.release:
            raise ValueError(f"end ({self.end:g} s) must be after release ({self.release:g} s)")
        return self
