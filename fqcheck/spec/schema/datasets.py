"""``datasets:``: recorded files (channels, delays, segments), models and simulations."""

from __future__ import annotations

import itertools
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    Discriminator,
    Field,
    StrictInt,
    Tag,
    field_validator,
    model_validator,
)

from fqcheck.data.models import TransferFunctionModel
from fqcheck.spec.schema.base import (
    MAX_CHANNELS,
    MAX_COEFFICIENTS,
    MAX_MAGNITUDE,
    MAX_PARAMS,
    MAX_SEGMENTS,
    MAX_STATES,
    Coefficient,
    Id,
    LongText,
    NonNegativeNumber,
    Number,
    NumberOrText,
    Pair,
    PathText,
    PositiveNumber,
    StrictModel,
    Text,
)
from fqcheck.spec.schema.units import UnitsText

Condition = Annotated[dict[Text, NumberOrText], Field(max_length=MAX_PARAMS)]


class ChannelSpec(StrictModel):
    """A channel of a file dataset: ``values = scale * column``, shifted earlier by ``delay`` s.

    ``time``: the channel's own time column in the same file (a channel recorded at another
    rate); it is resampled onto the dataset's time base (rows where that column is blank are
    not samples of the channel).
    """

    column: PathText
    units: UnitsText = ""
    scale: Number = 1.0
    delay: Number = 0.0
    time: PathText | None = None

    @field_validator("scale")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if v == 0:
            raise ValueError("scale must not be 0")
        return v


Segment = Annotated[Pair, Field(json_schema_extra={"description": "[t0, t1] in s"})]


class FileDataset(StrictModel):
    """Measured time histories in a data file."""

    file: PathText
    format: Literal["csv", "mat", "hdf5", "parquet"] | None = None
    time: PathText | None = "time"
    sample_rate_hz: PositiveNumber | None = None
    channel_set: Id | None = None  # where the channels came from (channel_sets; expanded)
    channels: Annotated[dict[Id, ChannelSpec], Field(min_length=1, max_length=MAX_CHANNELS)]
    segments: Annotated[list[Segment], Field(max_length=MAX_SEGMENTS)] | None = None
    condition: Condition = {}
    description: LongText = ""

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


Coefficients = Annotated[list[Coefficient], Field(min_length=1, max_length=MAX_COEFFICIENTS)]
Matrix = Annotated[list[Annotated[list[Coefficient], Field(max_length=MAX_STATES)]],
                   Field(max_length=MAX_STATES)]


class TransferFunctionSpec(StrictModel):
    """H(s) = num(s) / den(s) e^(-delay s), coefficients in descending powers of s."""

    num: Coefficients
    den: Coefficients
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


class StateSpaceSpec(StrictModel):
    """x' = A x + B u, y = C x + D u; the transfer function from ``input`` to ``output``
    (0-based indices into u and y) with the pure delay ``delay``."""

    A: Matrix
    B: Matrix
    C: Matrix
    D: Matrix
    delay: NonNegativeNumber = 0.0
    input: Annotated[StrictInt, Field(ge=0, le=MAX_STATES)] = 0
    output: Annotated[StrictInt, Field(ge=0, le=MAX_STATES)] = 0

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


class ModelUnits(StrictModel):
    """The units a model's input and output are written in (``units: {input, output}``)."""

    input: UnitsText = ""
    output: UnitsText = ""


class ModelDataset(StrictModel):
    """An analytic model evaluated as a frequency response."""

    model: ModelSpec
    units: ModelUnits = ModelUnits()
    condition: Condition = {}
    description: LongText = ""


class SimulationInput(StrictModel):
    dataset: Id
    channel: Id


class Simulation(StrictModel):
    """``model`` driven by a recorded input channel of a file dataset."""

    model: ModelSpec
    input: SimulationInput
    output: Id
    output_units: UnitsText = ""
    noise_std: NonNegativeNumber = 0.0
    seed: Annotated[StrictInt, Field(ge=0, le=int(MAX_MAGNITUDE))] = 0

    @model_validator(mode="after")
    def _proper(self) -> Simulation:
        if not self.model.proper:
            raise ValueError("an improper transfer function (more zeros than poles) "
                             "cannot be simulated")
        if self.output == self.input.channel:
            raise ValueError(f"output {self.output!r} must differ from the input channel name")
        return self


class SimulateDataset(StrictModel):
    simulate: Simulation
    condition: Condition = {}
    description: LongText = ""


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
