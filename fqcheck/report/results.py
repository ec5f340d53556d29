"""Results: everything one campaign run produced, the input of the report stage."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from fqcheck.compare.comparison import Comparison
from fqcheck.criteria.confidence import combine
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.data.findings import Finding
from fqcheck.freqresp.records import TimeOffset
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import CostConvention, FitResult
from fqcheck.report.records import RecordTrace

RESULTS_SCHEMA_VERSION = 2


@dataclass(frozen=True)
class InputFile:
    path: str  # as written in the spec, relative to the spec file
    sha256: str


@dataclass(frozen=True)
class DatasetSummary:
    id: str
    kind: str  # "measured", "model" or "simulated"
    source: str  # file path or model description
    condition: Mapping[str, object]
    duration_s: float | None = None
    sample_rate_hz: float | None = None


@dataclass(frozen=True)
class TimingCheckResult:
    """A timing check: the offset of ``output`` against ``relation`` applied to ``input``.

    ``exceeds``: |offset| - tolerance_s > 2 sigma (a warning finding);
    ``output_delay_s``: the ``delay`` declared on the output channel (None when the dataset
    declares no channels, e.g. a simulation); ``suggested_delay_s`` = output_delay_s + offset;
    the alternative on the input channel: ``suggested_input_delay_s`` = input_delay_s - offset.
    """

    id: str
    dataset: str
    input: str
    output: str
    relation: str  # "same", "derivative", "integral" or "num/den" text
    tolerance_s: float
    offset: TimeOffset
    exceeds: bool
    output_delay_s: float | None = None
    suggested_delay_s: float | None = None
    input_delay_s: float | None = None
    suggested_input_delay_s: float | None = None


@dataclass(frozen=True)
class Results:
    title: str
    spec_path: str
    spec_sha256: str
    spec_text: str
    inputs: tuple[InputFile, ...]
    datasets: Mapping[str, DatasetSummary]
    responses: Mapping[str, FrequencyResponse]
    fits: Mapping[str, FitResult]
    checks: tuple[Verdict, ...]
    comparisons: tuple[Comparison, ...]
    findings: tuple[Finding, ...]
    convention: CostConvention
    boundaries: tuple[BoundaryRef, ...]
    versions: Mapping[str, str]
    aircraft: str = ""
    purpose: str = ""
    data_date: str = ""
    fit_datasets: Mapping[str, str] = field(default_factory=dict)  # fit id -> dataset id
    # every fit's HOS/LOES mismatch against the MUAD envelopes, checked or not:
    # True inside (all its responses), False outside, None not evaluable
    muad_by_fit: Mapping[str, bool | None] = field(default_factory=dict)
    timing: tuple[TimingCheckResult, ...] = ()  # spec timing_checks, in order
    response_datasets: Mapping[str, str] = field(default_factory=dict)  # response -> dataset
    records: Mapping[str, RecordTrace] = field(default_factory=dict)  # dataset -> thinned record
    # the run: started (ISO 8601 UTC), and the git state of the spec's and fqcheck's
    # repositories (report.provenance.run_provenance)
    provenance: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("datasets", "responses", "fits", "versions", "fit_datasets", "muad_by_fit",
                     "response_datasets", "records", "provenance"):
            object.__setattr__(self, name, MappingProxyType(dict(getattr(self, name))))

    @property
    def claim_outcomes(self) -> tuple[tuple[str, str], ...]:
        """(id, outcome) of every check and comparison that is part of the claim (required,
        and for a check not advisory: an unverified boundary never decides the claim)."""
        return tuple((v.id, v.result) for v in self.checks if v.in_claim) + tuple(
            (c.id, c.verdict) for c in self.comparisons if c.required)

    def _repr_html_(self) -> str:
        from fqcheck.report.display import results_html

        return results_html(self)

    @property
    def verdict(self) -> str:
        """The campaign's claim: 'fail' when a required check or comparison fails, 'pass'
        when every one passes, 'inconclusive' otherwise (also when nothing is required)."""
        return combine([o for _, o in self.claim_outcomes])
