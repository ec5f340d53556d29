"""The spec's schema: frozen pydantic models, one per YAML mapping.

Every model forbids unknown keys and is immutable.  ``docs/spec.md`` documents
each key; the names here are the contract the pipeline codes against.
Cross-references between sections (a response naming a dataset, a fixed value
naming another fit ...) are checked after this schema, in ``crossref``.
"""

from __future__ import annotations

import itertools
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    Strict,
    StrictBool,
    StrictInt,
    StringConstraints,
    Tag,
    field_validator,
    model_validator,
)

from fqcheck.data.models import TransferFunctionModel

SCHEMA_VERSION = 1
ID_PATTERN = r"^[A-Za-z_][A-Za-z0-9_\-]*$"
FORMATS = ("csv", "mat", "hdf5", "parquet")
COST_CONVENTIONS = ("seed", "mil1797a", "cifer")
COMPARISON_KINDS = ("redesign_transparency", "same_type_rating", "model_validation",
                    "model_following")

# A finite number; a bool or a quoted string is not a number.
Number = Annotated[float, Strict(), Field(allow_inf_nan=False)]
PositiveNumber = Annotated[float, Strict(), Field(allow_inf_nan=False, gt=0)]
NonNegativeNumber = Annotated[float, Strict(), Field(allow_inf_nan=False, ge=0)]
Id = Annotated[str, StringConstraints(pattern=ID_PATTERN)]
Text = Annotated[str, Strict()]
NonEmpty = Annotated[str, Strict(), StringConstraints(min_length=1)]


def _pair(value: Any) -> Any:
    if isinstance(value, list | tuple) and len(value) != 2:
        raise ValueError(f"must be a pair [lo, hi], got {len(value)} value(s)")
    return value


def _increasing_pair(value: tuple[float, float]) -> tuple[float, float]:
    if not value[0] < value[1]:
        raise ValueError(f"needs lo < hi, got [{value[0]:g}, {value[1]:g}]")
    return value


def _positive_pair(value: tuple[float, float]) -> tuple[float, float]:
    if not value[0] > 0:
        raise ValueError(f"both ends must be > 0, got [{value[0]:g}, {value[1]:g}]")
    return value


Pair = Annotated[tuple[Number, Number], BeforeValidator(_pair)]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


# --- settings -------------------------------------------------------------------------


class CostSettings(_Model):
    """LOES matching cost.  ``None`` means: the convention's own value (criteria.md sec. 1)."""

    convention: Literal["seed", "mil1797a", "cifer"] = "seed"
    K: NonNegativeNumber | None = None
    n_points: Annotated[StrictInt, Field(ge=2)] | None = None
    normalise_20_over_n: StrictBool | None = None
    coherence_weighting: StrictBool | None = None


class CostOverride(_Model):
    """A fit's override of ``settings.cost``: only the keys given replace the settings."""

    convention: Literal["seed", "mil1797a", "cifer"] | None = None
    K: NonNegativeNumber | None = None
    n_points: Annotated[StrictInt, Field(ge=2)] | None = None
    normalise_20_over_n: StrictBool | None = None
    coherence_weighting: StrictBool | None = None


class OmegaGrid(_Model):
    """Log-spaced frequency grid, rad/s."""

    min: PositiveNumber = 0.05
    max: PositiveNumber = 50.0
    points_per_decade: Annotated[StrictInt, Field(ge=1, le=1000)] = 30

    @model_validator(mode="after")
    def _ordered(self) -> OmegaGrid:
        if not self.min < self.max:
            raise ValueError(f"needs min < max, got min={self.min:g}, max={self.max:g}")
        return self


class OmegaOverride(_Model):
    """A response's override of ``settings.omega``: only the keys given replace the settings."""

    min: PositiveNumber | None = None
    max: PositiveNumber | None = None
    points_per_decade: Annotated[StrictInt, Field(ge=1, le=1000)] | None = None


Category = Literal["A", "B", "C"]
AircraftClass = Literal["I", "II", "III", "IV"]
Level = Literal[1, 2, 3]


class Settings(_Model):
    coherence_threshold: Annotated[float, Strict(), Field(gt=0, lt=1)] = 0.6
    cost: CostSettings = CostSettings()
    boundaries: NonEmpty = "mil-std-1797a"
    category: Category = "A"
    aircraft_class: AircraftClass = "III"
    required_level: Level = 1
    omega: OmegaGrid = OmegaGrid()

    @field_validator("required_level", mode="before")
    @classmethod
    def _no_bool(cls, v: Any) -> Any:
        if isinstance(v, bool):
            raise ValueError("must be 1, 2 or 3")
        return v


# --- datasets -------------------------------------------------------------------------

Condition = dict[str, Number | Text]


class ChannelSpec(_Model):
    """A channel of a file dataset: ``values = scale * column``, shifted earlier by ``delay`` s.

    ``time``: the channel's own time column in the same file (a channel recorded at another
    rate); it is resampled onto the dataset's time base (rows where that column is blank are
    not samples of the channel).
    """

    column: NonEmpty
    units: Text = ""
    scale: Number = 1.0
    delay: Number = 0.0
    time: NonEmpty | None = None

    @field_validator("scale")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if v == 0:
            raise ValueError("scale must not be 0")
        return v


Segment = Annotated[Pair, Field(json_schema_extra={"description": "[t0, t1] in s"})]


class FileDataset(_Model):
    """Measured time histories in a data file."""

    file: NonEmpty
    format: Literal["csv", "mat", "hdf5", "parquet"] | None = None
    time: NonEmpty | None = "time"
    sample_rate_hz: PositiveNumber | None = None
    channels: Annotated[dict[Id, ChannelSpec], Field(min_length=1)]
    segments: list[Segment] | None = None
    condition: Condition = {}
    description: Text = ""

    @field_validator("segments")
    @classmethod
    def _segments(cls, v: list[tuple[float, float]] | None) -> list[tuple[float, float]] | None:
        if v is None:
            return v
        if not v:
            raise ValueError("segments must list at least one [t0, t1] (or leave it out)")
        for i, seg in enumerate(v):
            if not seg[0] < seg[1]:
                raise ValueError(f"segment [{i}] needs t0 < t1, got [{seg[0]:g}, {seg[1]:g}]")
        order = sorted(range(len(v)), key=lambda i: v[i][0])
        for a, b in itertools.pairwise(order):
            if v[b][0] < v[a][1]:
                raise ValueError(f"segments [{a}] and [{b}] overlap; a sample may be used once")
        return v

    @model_validator(mode="after")
    def _time_base(self) -> FileDataset:
        if self.time is None and self.sample_rate_hz is None:
            raise ValueError("time: null needs sample_rate_hz (the time base is then n / rate)")
        return self


Matrix = list[list[Number]]


class TransferFunctionSpec(_Model):
    """H(s) = num(s) / den(s) e^(-delay s), coefficients in descending powers of s."""

    num: Annotated[list[Number], Field(min_length=1)]
    den: Annotated[list[Number], Field(min_length=1)]
    delay: NonNegativeNumber = 0.0

    @field_validator("den")
    @classmethod
    def _den(cls, v: list[float]) -> list[float]:
        if all(c == 0 for c in v):
            raise ValueError("den must have a non-zero coefficient")
        return v

    def transfer_function(self) -> TransferFunctionModel:
        return TransferFunctionModel(tuple(self.num), tuple(self.den), self.delay)

    @property
    def proper(self) -> bool:
        num = np.trim_zeros(np.asarray(self.num, dtype=float), "f")
        den = np.trim_zeros(np.asarray(self.den, dtype=float), "f")
        return len(num) <= len(den)


class StateSpaceSpec(_Model):
    """x' = A x + B u, y = C x + D u; the transfer function from ``input`` to ``output``
    (0-based indices into u and y) with the pure delay ``delay``."""

    A: Matrix
    B: Matrix
    C: Matrix
    D: Matrix
    delay: NonNegativeNumber = 0.0
    input: Annotated[StrictInt, Field(ge=0)] = 0
    output: Annotated[StrictInt, Field(ge=0)] = 0

    @model_validator(mode="after")
    def _shapes(self) -> StateSpaceSpec:
        def shape(name: str, m: list[list[float]]) -> tuple[int, int]:
            widths = {len(r) for r in m}
            if len(widths) > 1:
                raise ValueError(f"{name} has rows of different lengths {sorted(widths)}")
            return len(m), (widths.pop() if widths else 0)

        n, n2 = shape("A", self.A)
        if n == 0 or n != n2:
            raise ValueError(f"A must be square and non-empty, got {n}x{n2}")
        nb, m = shape("B", self.B)
        p, nc = shape("C", self.C)
        pd, md = shape("D", self.D)
        if nb != n or m == 0:
            raise ValueError(f"B must be {n}xm (m >= 1), got {nb}x{m}")
        if nc != n or p == 0:
            raise ValueError(f"C must be px{n} (p >= 1), got {p}x{nc}")
        if (pd, md) != (p, m):
            raise ValueError(f"D must be {p}x{m}, got {pd}x{md}")
        if self.input >= m:
            raise ValueError(f"input {self.input} out of range: B has {m} column(s) (0-based)")
        if self.output >= p:
            raise ValueError(f"output {self.output} out of range: C has {p} row(s) (0-based)")
        return self

    def transfer_function(self) -> TransferFunctionModel:
        """num/den by ``scipy.signal.ss2tf`` for the chosen input and output."""
        from scipy import signal

        num, den = signal.ss2tf(np.asarray(self.A, float), np.asarray(self.B, float),
                                np.asarray(self.C, float), np.asarray(self.D, float), self.input)
        return TransferFunctionModel(tuple(np.atleast_2d(num)[self.output]), tuple(den),
                                     self.delay)

    @property
    def proper(self) -> bool:
        return True


def _model_kind(v: Any) -> str | None:
    if isinstance(v, dict):
        has_tf = "num" in v or "den" in v
        has_ss = any(k in v for k in ("A", "B", "C", "D"))
        if has_tf != has_ss:
            return "<transfer function>" if has_tf else "<state space>"
        return None
    if isinstance(v, TransferFunctionSpec):
        return "<transfer function>"
    if isinstance(v, StateSpaceSpec):
        return "<state space>"
    return None


ModelSpec = Annotated[
    Annotated[TransferFunctionSpec, Tag("<transfer function>")]
    | Annotated[StateSpaceSpec, Tag("<state space>")],
    Discriminator(_model_kind, custom_error_type="model_kind",
                  custom_error_message="a model is either {num, den, delay} or {A, B, C, D, ...}"),
]


class ModelDataset(_Model):
    """An analytic model evaluated as a frequency response."""

    model: ModelSpec
    condition: Condition = {}
    description: Text = ""


class SimulationInput(_Model):
    dataset: Id
    channel: Id


class Simulation(_Model):
    """``model`` driven by a recorded input channel of a file dataset."""

    model: ModelSpec
    input: SimulationInput
    output: Id
    noise_std: NonNegativeNumber = 0.0
    seed: StrictInt = 0

    @model_validator(mode="after")
    def _proper(self) -> Simulation:
        if not self.model.proper:
            raise ValueError("an improper transfer function (more zeros than poles) "
                             "cannot be simulated")
        if self.output == self.input.channel:
            raise ValueError(f"output {self.output!r} must differ from the input channel name")
        return self


class SimulateDataset(_Model):
    simulate: Simulation
    condition: Condition = {}
    description: Text = ""


DATASET_KINDS = ("file", "model", "simulate")


def _dataset_kind(v: Any) -> str | None:
    if isinstance(v, dict):
        present = [k for k in DATASET_KINDS if k in v]
        return f"<{present[0]} dataset>" if len(present) == 1 else None
    for kind, cls in (("file", FileDataset), ("model", ModelDataset),
                      ("simulate", SimulateDataset)):
        if isinstance(v, cls):
            return f"<{kind} dataset>"
    return None


Dataset = Annotated[
    Annotated[FileDataset, Tag("<file dataset>")]
    | Annotated[ModelDataset, Tag("<model dataset>")]
    | Annotated[SimulateDataset, Tag("<simulate dataset>")],
    Discriminator(_dataset_kind, custom_error_type="dataset_kind",
                  custom_error_message="a dataset needs exactly one of file, model, simulate"),
]



# --- responses, fits, phugoid ---------------------------------------------------------


class FilterRemoved(_Model):
    """A filter the data system applied, whose exact response is divided out of the
    identified response (``freqresp.filtered``): a digital Butterworth low-pass of ``order``
    with -3 dB at ``cutoff_hz``, at the dataset's sample rate, on the output, the input or
    both channels."""

    kind: Literal["lowpass"]
    cutoff_hz: PositiveNumber
    order: Annotated[StrictInt, Field(ge=1, le=10)] = 4
    applied_to: Literal["output", "input", "both"] = "output"


class Response(_Model):
    """A frequency response of a dataset (input -> output for time histories).

    ``conditioned_on``: a second, correlated input channel whose linearly related part is
    removed from input and output (``freqresp.conditioned``); ``filter_removed``: a data
    system filter divided out of the result."""

    dataset: Id
    input: Id | None = None
    output: Id | None = None
    windows: Annotated[list[PositiveNumber], Field(min_length=1)] | None = None
    overlap: Annotated[float, Strict(), Field(ge=0, lt=1)] = 0.8
    omega: OmegaOverride | None = None
    coherence_threshold: Annotated[float, Strict(), Field(gt=0, lt=1)] | None = None
    conditioned_on: Id | None = None
    filter_removed: FilterRemoved | None = None


class Polynomial(_Model):
    """Factors of a custom form's polynomial: ``s`` integrators, real roots (s + a) and
    quadratics (s^2 + 2 zeta w s + w^2) named by their parameters."""

    s: Annotated[StrictInt, Field(ge=0)] = 0
    real: list[Id] = []
    quadratic: list[Annotated[tuple[Id, Id], BeforeValidator(_pair)]] = []


class CustomForm(_Model):
    """A custom LOES form, K * num / den * e^(-tau s) (the keys of ``loes.forms.custom_form``)."""

    numerator: Polynomial | None = None
    denominator: Polynomial
    gain: Id = "K"
    delay: Id | None = "tau"
    rhp_zeros_expected: StrictBool = False
    bounds: dict[Text, Annotated[Pair, BeforeValidator(_pair)]] = {}
    description: Text = ""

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
    | Annotated[list[NonEmpty], Field(min_length=1), Tag("<form list>")]
    | Annotated[CustomForm, Tag("<custom form>")],
    Discriminator(_form_kind),
]


class Fit(_Model):
    """A LOES fit of one response, or a simultaneous fit of several."""

    response: Id | None = None
    responses: Annotated[list[Id], Field(min_length=1)] | None = None
    form: FormSpec
    range: Annotated[Pair, Field(description="[lo, hi] in rad/s, 0 < lo < hi")]
    fixed: dict[Text, Number | Text] = {}
    initial: dict[Text, Number] = {}
    bounds: dict[Text, Pair] = {}
    cost: CostOverride | None = None

    @field_validator("range")
    @classmethod
    def _range(cls, v: tuple[float, float]) -> tuple[float, float]:
        return _positive_pair(_increasing_pair(v))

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
        return self

    @property
    def response_ids(self) -> tuple[str, ...]:
        """The fitted responses in order (one for a single fit)."""
        return (self.response,) if self.response is not None else tuple(self.responses or ())


class Phugoid(_Model):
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


# --- checks and comparisons -----------------------------------------------------------


class Check(_Model):
    """A criterion evaluated on a fit or a response.  ``id`` defaults to
    ``<criterion>:<fit or response>``."""

    criterion: NonEmpty
    fit: Id | None = None
    response: Id | None = None
    boundaries: NonEmpty | dict[Text, Any] | None = None
    category: Category | None = None
    aircraft_class: AircraftClass | None = None
    required_level: Level | None = None
    options: dict[Text, Any] = {}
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
        return self

    @property
    def subject(self) -> str:
        return self.fit if self.fit is not None else str(self.response)


class Comparison(_Model):
    """A-vs-B.  ``baseline``/``candidate`` name fits (or responses; a fit wins if both
    have that id).  ``id`` defaults to ``<kind>:<baseline>:<candidate>``."""

    kind: Literal["redesign_transparency", "same_type_rating", "model_validation",
                  "model_following"]
    baseline: Id
    candidate: Id
    spread: list[Id] | None = None
    tolerances: dict[Text, Any] = {}
    id: NonEmpty  # last, like Check.id

    @model_validator(mode="before")
    @classmethod
    def _auto_id(cls, v: Any) -> Any:
        if isinstance(v, dict) and v.get("id") is None:
            parts = (v.get(k, "?") for k in ("kind", "baseline", "candidate"))
            return {**v, "id": ":".join(str(p) for p in parts)}
        return v


# --- timing checks --------------------------------------------------------------------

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


class TimingCheck(_Model):
    """A relative time offset between two channels whose relation is known: ``output`` =
    H_ref(s) ``input`` with H_ref from ``relation`` (``same``: 1, ``derivative``: s,
    ``integral``: 1/s, or ``{num, den, delay}`` in s).  The response output/input is
    identified over ``band`` (rad/s) and the phase of H / H_ref fitted by a line
    (``freqresp.fit_time_offset``).  ``id`` defaults to ``timing:<dataset>:<input>:<output>``."""

    dataset: Id
    input: Id
    output: Id
    relation: RelationSpec = "same"
    band: Annotated[Pair, Field(description="[lo, hi] in rad/s, 0 < lo < hi")] | None = None
    coherence_threshold: Annotated[float, Strict(), Field(gt=0, lt=1)] | None = None
    tolerance_s: NonNegativeNumber = 0.0
    windows: Annotated[list[PositiveNumber], Field(min_length=1)] | None = None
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
        return None if v is None else _positive_pair(_increasing_pair(v))

    @property
    def reference(self) -> TransferFunctionModel:
        """H_ref(s) as a transfer function."""
        if isinstance(self.relation, TransferFunctionSpec):
            return self.relation.transfer_function()
        num, den = {"same": ((1.0,), (1.0,)), "derivative": ((1.0, 0.0), (1.0,)),
                    "integral": ((1.0,), (1.0, 0.0))}[self.relation]
        return TransferFunctionModel(num, den)


# --- the document ---------------------------------------------------------------------


class SpecDocument(_Model):
    """The whole YAML document."""

    fqcheck: StrictInt
    title: NonEmpty
    aircraft: Text = ""
    purpose: Text = ""
    data_date: Text = ""
    allow_outside_paths: StrictBool = False
    settings: Settings = Settings()
    datasets: Annotated[dict[Id, Dataset], Field(min_length=1)]
    responses: dict[Id, Response] = {}
    fits: dict[Id, Fit] = {}
    phugoid: dict[Id, Phugoid] = {}
    checks: list[Check] = []
    comparisons: list[Comparison] = []
    timing_checks: list[TimingCheck] = []

    @model_validator(mode="before")
    @classmethod
    def _empty_sections(cls, v: Any) -> Any:
        # "fits:" with nothing under it is an empty section, not an error
        if isinstance(v, dict):
            empty: dict[str, Any] = {"responses": {}, "fits": {}, "phugoid": {}, "checks": [],
                                     "comparisons": [], "timing_checks": [], "settings": {}}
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
}
