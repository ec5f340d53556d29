"""The campaign's working state while the stages run, and its freezing into Results."""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from fqcheck import __version__, compare, criteria, freqresp, loes
from fqcheck.criteria.inputs import CriterionInputs, Mismatch, Options
from fqcheck.criteria.registry import evaluate as evaluate_criterion
from fqcheck.data import Finding, TimeHistory, TransferFunctionModel
from fqcheck.data.readers import reader_libraries
from fqcheck.loes.phugoid import PhugoidResult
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


@dataclass
class Campaign:
    """Mutable working state while the stages run; frozen into Results at the end."""

    spec: Spec
    histories: dict[str, TimeHistory]
    models: dict[str, TransferFunctionModel]
    phugoids: dict[str, PhugoidResult]
    responses: dict[str, freqresp.FrequencyResponse]
    fits: dict[str, loes.FitResult]
    findings: list[Finding]
    timing: list[TimingCheckResult] = field(default_factory=list)
    # stage, item, done, total: told before each item of a stage (the CLI's progress display)
    progress: Callable[[str, str, int, int], None] = field(default=lambda *_: None)
    provenance: dict[str, str] = field(default_factory=dict)  # report.provenance


def freeze(c: Campaign, inputs: tuple[InputFile, ...], checks: tuple[criteria.Verdict, ...],
             comparisons: tuple[compare.Comparison, ...]) -> Results:
    """Freeze the working state into Results (boundaries used, deduplicated in order)."""
    spec = c.spec
    seen: dict[tuple[str, str], criteria.BoundaryRef] = {}
    for v in checks:
        for b in v.boundaries:
            seen.setdefault((b.set, b.name), b)
    fit_datasets = {fid: spec.responses[f.response_ids[0]].dataset
                    for fid, f in spec.fits.items()}
    return Results(
        title=spec.title, aircraft=spec.aircraft, purpose=spec.purpose,
        data_date=spec.data_date, spec_path=_display_path(spec.path),
        spec_sha256=spec.sha256, spec_text=spec.text, inputs=inputs,
        datasets=_summaries(c), responses=c.responses, fits=c.fits, checks=checks,
        comparisons=comparisons, findings=tuple(c.findings),
        convention=convention(spec, None), boundaries=tuple(seen.values()),
        versions=_versions(spec),
        fit_datasets=fit_datasets,
        muad_by_fit={fid: _muad_inside(c, fid) for fid in c.fits},
        timing=tuple(c.timing),
        response_datasets={rid: r.dataset for rid, r in spec.responses.items()},
        records=_records(c),
        provenance=c.provenance,
    )


def _records(c: Campaign) -> dict[str, RecordTrace]:
    """Every recorded or simulated dataset a response uses, thinned for the report's time
    history figures: the responses' inputs, then their outputs."""
    out: dict[str, RecordTrace] = {}
    for ds_id, h in c.histories.items():
        used = [r for r in c.spec.responses.values() if r.dataset == ds_id]
        if not used:
            continue
        ds = c.spec.datasets[ds_id]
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


def _muad_inside(c: Campaign, fid: str) -> bool | None:
    """The MUAD envelope test on every response of a fit (default boundaries), whether or
    not the spec asked for a ``muad`` check: the seed reads every fit's mismatch so."""
    fit = c.fits[fid]
    if not fit.converged:
        return None
    verdicts = []
    for i, rid in enumerate(fit.responses):
        w, dg, dp = loes.mismatch(fit, c.responses[rid], i)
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


def _summaries(c: Campaign) -> dict[str, DatasetSummary]:
    out: dict[str, DatasetSummary] = {}
    for ds_id, ds in c.spec.datasets.items():
        if isinstance(ds, ModelDataset):
            m = c.models[ds_id]
            out[ds_id] = DatasetSummary(ds_id, "model", f"num {list(m.num)}, den {list(m.den)}, "
                                        f"delay {m.delay_s:g} s", dict(ds.condition))
            continue
        h = c.histories[ds_id]
        kind = "measured" if isinstance(ds, FileDataset) else "simulated"
        source = ds.file if isinstance(ds, FileDataset) else h.source
        out[ds_id] = DatasetSummary(ds_id, kind, source, dict(h.condition), h.duration_s,
                                    h.sample_rate_hz)
    return out
