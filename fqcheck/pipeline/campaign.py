"""What the stages share: the loaded data (stage 1's frozen result), the cost convention of
a fit, file hashes, and the freezing of every stage's result into Results.

Each stage is a pure function of the spec and the frozen results of the stages before it
(pipeline/__init__.py lists them in order); none mutates anything it is given, so a stage's
result can be cached by the hash of its inputs (pipeline/cache.py) or computed in another
process."""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import TypeVar

from fqcheck import __version__, compare, criteria, freqresp, loes
from fqcheck.criteria.inputs import CriterionInputs, Mismatch, Options
from fqcheck.criteria.registry import evaluate as evaluate_criterion
from fqcheck.data import Finding, TimeHistory, TransferFunctionModel
from fqcheck.data.readers import reader_libraries
from fqcheck.report.records import RecordTrace, trace
from fqcheck.report.results import DatasetSummary, InputFile, Results, TimingCheckResult
from fqcheck.report.versions import distribution_version
from fqcheck.spec import Spec
from fqcheck.spec.schema import (
    FileDataset,
    ModelDataset,
)


def convention(spec: Spec, fit_id: str | None) -> loes.CostConvention:
    """The cost convention of fit ``fit_id`` (the campaign's setting when None)."""
    cost = spec.cost_for(fit_id) if fit_id is not None else spec.settings.cost
    overrides = {k: v for k, v in cost.model_dump().items() if k != "convention" and v is not None}
    return loes.convention(cost.convention, **overrides)


def sha256(path: Path) -> str:
    """The SHA-256 of a file, hex (provenance of every input)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


@dataclass(frozen=True)
class Data:
    """Stage 1's result: the time histories and models of the datasets, the input files."""

    histories: Mapping[str, TimeHistory]
    models: Mapping[str, TransferFunctionModel]
    inputs: tuple[InputFile, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "histories", MappingProxyType(dict(self.histories)))
        object.__setattr__(self, "models", MappingProxyType(dict(self.models)))


V = TypeVar("V")

#: stage, item, done, total: told before each item of a stage (the CLI's progress display)
Progress = Callable[[str, str, int, int], None]


def silent(stage: str, item: str, done: int, total: int) -> None:
    """The progress callback that shows nothing."""


#: The progress callback of the run under way (``pipeline.run`` sets it): an observer the
#: stages tell, outside their arguments, so it can never change what they compute.
_PROGRESS: ContextVar[Progress] = ContextVar("fqcheck_progress", default=silent)


def tell(stage: str, item: str, done: int, total: int) -> None:
    """Tell the run's progress display that ``item`` (``done`` of ``total``) starts."""
    _PROGRESS.get()(stage, item, done, total)


@contextmanager
def progress_to(progress: Progress) -> Iterator[None]:
    """The stages run in this block tell ``progress``."""
    token = _PROGRESS.set(progress)
    try:
        yield
    finally:
        _PROGRESS.reset(token)


def frozen(mapping: Mapping[str, V]) -> Mapping[str, V]:
    """A read-only view of a stage's result mapping."""
    return MappingProxyType(dict(mapping))


def freeze(spec: Spec, data: Data, responses: Mapping[str, freqresp.FrequencyResponse],
           fits: Mapping[str, loes.FitResult], findings: tuple[Finding, ...],
           timing: tuple[TimingCheckResult, ...], checks: tuple[criteria.Verdict, ...],
           comparisons: tuple[compare.Comparison, ...],
           provenance: Mapping[str, str] | None = None) -> Results:
    """Every stage's result as Results (boundaries used, deduplicated in order);
    ``provenance``: the run's start and commits (``report.provenance.run_provenance``)."""
    seen: dict[tuple[str, str], criteria.BoundaryRef] = {}
    for v in checks:
        for b in v.boundaries:
            seen.setdefault((b.set, b.name), b)
    fit_datasets = {fid: spec.responses[f.response_ids[0]].dataset
                    for fid, f in spec.fits.items()}
    return Results(
        title=spec.title, aircraft=spec.aircraft, purpose=spec.purpose,
        data_date=spec.data_date, spec_path=_display_path(spec.path),
        spec_sha256=spec.sha256, spec_text=spec.text, inputs=data.inputs,
        datasets=_summaries(spec, data), responses=responses, fits=fits, checks=checks,
        comparisons=comparisons, findings=findings,
        convention=convention(spec, None), boundaries=tuple(seen.values()),
        versions=_versions(spec),
        fit_datasets=fit_datasets,
        muad_by_fit={fid: _muad_inside(responses, fits, fid) for fid in fits},
        timing=timing,
        response_datasets={rid: r.dataset for rid, r in spec.responses.items()},
        records=_records(spec, data),
        provenance=dict(provenance or {}),
    )


def _records(spec: Spec, data: Data) -> dict[str, RecordTrace]:
    """Every recorded or simulated dataset a response uses, thinned for the report's time
    history figures: the responses' inputs, then their outputs."""
    out: dict[str, RecordTrace] = {}
    for ds_id, h in data.histories.items():
        used = [r for r in spec.responses.values() if r.dataset == ds_id]
        if not used:
            continue
        ds = spec.datasets[ds_id]
        segments = ds.segments or () if isinstance(ds, FileDataset) else ()
        out[ds_id] = trace(h, [r.input for r in used if r.input],
                           [r.output for r in used if r.output], segments)
    return out


def _versions(spec: Spec) -> dict[str, str]:
    """fqcheck's version and those of the readers the campaign's data files needed."""
    libraries = sorted({
        lib
        for ds_id, ds in spec.datasets.items()
        if isinstance(ds, FileDataset)
        for lib in reader_libraries(spec.data_path(ds_id), spec.data_format(ds_id))
    })
    return {"fqcheck": __version__} | {lib: distribution_version(lib) for lib in libraries}


def _muad_inside(responses: Mapping[str, freqresp.FrequencyResponse],
                 fits: Mapping[str, loes.FitResult], fid: str) -> bool | None:
    """The MUAD envelope test on every response of a fit (default boundaries), whether or
    not the spec asked for a ``muad`` check: the seed reads every fit's mismatch so."""
    fit = fits[fid]
    if not fit.converged:
        return None
    verdicts = []
    for i, rid in enumerate(fit.responses):
        w, dg, dp = loes.mismatch(fit, responses[rid], i)
        if w.size == 0:
            return None
        inputs = CriterionInputs(mismatch=Mismatch(w, dg, dp), subject=fid)
        verdicts.append(evaluate_criterion("muad", inputs, Options(), None, f"muad:{fid}"))
    if not all(v.evaluated for v in verdicts):
        return None
    return all(v.passed for v in verdicts)


def _display_path(path: Path) -> str:
    try:
        return os.path.relpath(path)
    except ValueError:
        return str(path)


def _summaries(spec: Spec, data: Data) -> dict[str, DatasetSummary]:
    out: dict[str, DatasetSummary] = {}
    for ds_id, ds in spec.datasets.items():
        if isinstance(ds, ModelDataset):
            m = data.models[ds_id]
            out[ds_id] = DatasetSummary(ds_id, "model", f"num {list(m.num)}, den {list(m.den)}, "
                                        f"delay {m.delay_s:g} s", dict(ds.condition))
            continue
        h = data.histories[ds_id]
        kind = "measured" if isinstance(ds, FileDataset) else "simulated"
        source = ds.file if isinstance(ds, FileDataset) else h.source
        out[ds_id] = DatasetSummary(ds_id, kind, source, dict(h.condition), h.duration_s,
                                    h.sample_rate_hz)
    return out
