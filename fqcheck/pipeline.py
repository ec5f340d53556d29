"""The whole campaign, top to bottom: spec -> data -> freqresp -> loes -> criteria -> compare.

``run(spec) -> Results`` is the only place that knows every stage; ``run_to`` adds
the report, written atomically. Bad input found on the way (a missing column, a
fit range with no coherent point) is a located ``FqcheckError`` raised before
anything is written; a failed criterion or comparison is a result.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fqcheck import __version__, compare, criteria, freqresp, loes
from fqcheck.compare.transparency import Side, Tolerances
from fqcheck.criteria.boundaries import DEFAULT_SETS, BoundarySet, load_boundaries
from fqcheck.criteria.inputs import CriterionInputs, FrequencyData, Mismatch, Options
from fqcheck.criteria.registry import CRITERION_IDS
from fqcheck.criteria.registry import evaluate as evaluate_criterion
from fqcheck.data import Channel, Finding, TimeHistory, TransferFunctionModel
from fqcheck.errors import FqcheckError, SpecError
from fqcheck.loes.phugoid import PhugoidResult
from fqcheck.report import atomic
from fqcheck.report.results import DatasetSummary, InputFile, Results, TimingCheckResult
from fqcheck.report.writer import write_report
from fqcheck.spec import Spec, load_spec
from fqcheck.spec.schema import (
    CustomForm,
    FileDataset,
    ModelDataset,
    SimulateDataset,
    TimingCheck,
    TransferFunctionSpec,
)

PHUGOID_FIELDS = {"omega": "omega_ph", "omega_ph": "omega_ph", "zeta": "zeta_ph",
                  "zeta_ph": "zeta_ph"}


def load(spec_path: Path) -> Spec:
    """Load and validate a spec against the LOES forms and criteria this build knows."""
    known_forms = {name: form.param_names for name, form in loes.FORMS.items()}
    return load_spec(spec_path, known_forms=known_forms, known_criteria=CRITERION_IDS)


def run_to(spec_path: Path, out_dir: Path) -> Results:
    """Run the campaign and replace ``out_dir`` with its report, atomically."""
    atomic.check_output_dir(out_dir)
    results = run(load(spec_path))
    with atomic.atomic_directory(out_dir) as tmp:
        write_report(results, tmp)
    return results


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


@dataclass
class _Campaign:
    """Mutable working state while the stages run; frozen into Results at the end."""

    spec: Spec
    histories: dict[str, TimeHistory]
    models: dict[str, TransferFunctionModel]
    phugoids: dict[str, PhugoidResult]
    responses: dict[str, freqresp.FrequencyResponse]
    fits: dict[str, loes.FitResult]
    findings: list[Finding]
    timing: list[TimingCheckResult] = field(default_factory=list)


def run(spec: Spec) -> Results:
    """Every stage of the campaign in order; returns the frozen Results."""
    c = _Campaign(spec, {}, {}, {}, {}, {}, [])
    inputs = _load_datasets(c)
    _identify_phugoids(c)
    _identify_responses(c)
    _fit_all(c)
    _quality_findings(c)
    _timing_checks(c)
    checks = _check_all(c)
    comparisons = _compare_all(c)
    return _results(c, inputs, checks, comparisons)


def _check_all(c: _Campaign) -> tuple[criteria.Verdict, ...]:
    return tuple(_check(c, i) for i in range(len(c.spec.checks)))


def _compare_all(c: _Campaign) -> tuple[compare.Comparison, ...]:
    return tuple(_compare(c, i) for i in range(len(c.spec.comparisons)))


def _results(c: _Campaign, inputs: tuple[InputFile, ...], checks: tuple[criteria.Verdict, ...],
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
        convention=_convention(spec, None), boundaries=tuple(seen.values()),
        versions={"fqcheck": __version__},
        fit_datasets=fit_datasets,
        muad_by_fit={fid: _muad_inside(c, fid) for fid in c.fits},
        timing=tuple(c.timing),
    )


def _muad_inside(c: _Campaign, fid: str) -> bool | None:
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


# --- data --------------------------------------------------------------------------------


def _load_datasets(c: _Campaign) -> tuple[InputFile, ...]:
    spec = c.spec
    inputs: list[InputFile] = []
    for ds_id, ds in spec.datasets.items():
        if isinstance(ds, FileDataset):
            c.histories[ds_id] = _with_own_time_channels(c, ds_id, spec.read_dataset(ds_id))
            inputs.append(InputFile(ds.file, _sha256(spec.data_path(ds_id))))
        elif isinstance(ds, ModelDataset):
            c.models[ds_id] = ds.model.transfer_function()
    for ds_id, ds in spec.datasets.items():
        if isinstance(ds, SimulateDataset):
            c.histories[ds_id] = _simulate(c, ds_id, ds)
    return tuple(inputs)


def _with_own_time_channels(c: _Campaign, ds_id: str, h: TimeHistory) -> TimeHistory:
    """Add the channels recorded with their own ``time`` column, resampled onto ``h``'s
    time base (``freqresp.resample_to``), each shifted earlier by its ``delay``."""
    ds = c.spec.datasets[ds_id]
    assert isinstance(ds, FileDataset)
    own = [n for n, ch in ds.channels.items() if ch.time is not None]
    if not own:
        return h
    channels = dict(h.channels)
    for n in own:
        ch = ds.channels[n]
        t, x, new_t = c.spec.read_own_time_channel(ds_id, n, h)
        try:
            values = freqresp.resample_to(t, x, new_t + ch.delay)
        except FqcheckError as err:
            raise c.spec.error(f"channel {n!r} (own time column {ch.time!r}): {err.message}",
                               f"datasets.{ds_id}.channels.{n}.time", err.hint,
                               type(err)) from err
        channels[n] = Channel(n, values, units=ch.units, delay_s=ch.delay)
    return TimeHistory(name=h.name, time_s=h.time_s, sample_rate_hz=h.sample_rate_hz,
                       channels=channels, segments=h.segments, source=h.source,
                       condition=h.condition)


def _simulate(c: _Campaign, ds_id: str, ds: SimulateDataset) -> TimeHistory:
    """The model driven by a recorded input, segment by segment from rest (deviation
    from the input's first sample of each segment), plus optional seeded noise."""
    sim = ds.simulate
    source = c.histories.get(sim.input.dataset)
    if source is None:
        raise c.spec.error(f"dataset {sim.input.dataset!r} has no time histories to drive "
                           "the model", f"datasets.{ds_id}.simulate.input.dataset")
    model = sim.model.transfer_function()
    u = source[sim.input.channel]
    y = np.empty_like(u)
    for a, b in source.segments:
        seg_u = u[a:b] - u[a]
        y[a:b] = model.simulate(source.time_s[a:b], seg_u)
    if sim.noise_std:
        y = y + np.random.default_rng(sim.seed).normal(0.0, sim.noise_std, y.shape)
    channels = {
        sim.input.channel: source.channels[sim.input.channel],
        sim.output: Channel(sim.output, y, units=""),
    }
    return TimeHistory(name=ds_id, time_s=source.time_s, sample_rate_hz=source.sample_rate_hz,
                       channels=channels, segments=source.segments,
                       source=f"simulation driven by {sim.input.dataset}.{sim.input.channel}",
                       condition=dict(ds.condition or source.condition))


def _summaries(c: _Campaign) -> dict[str, DatasetSummary]:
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


def _identify_phugoids(c: _Campaign) -> None:
    for pid, p in c.spec.phugoid.items():
        key = f"phugoid.{pid}"
        h = c.histories.get(p.dataset)
        if h is None:
            raise c.spec.error(f"dataset {p.dataset!r} has no time histories", f"{key}.dataset")
        try:
            c.phugoids[pid] = loes.fit_phugoid(h.time_s, h[p.channel], p.release, p.end)
        except FqcheckError as err:
            raise c.spec.error(err.message, f"{key}.{err.key or 'release'}", err.hint,
                               type(err)) from err


# --- frequency responses -----------------------------------------------------------------


def _cost_points(spec: Spec, rid: str) -> np.ndarray:
    """The cost frequencies of every fit of response ``rid``: putting them on the
    response's grid makes the fit see the estimate itself, not an interpolation."""
    pts = [np.logspace(np.log10(f.range[0]), np.log10(f.range[1]),
                       _convention(spec, fid).n_points)
           for fid, f in spec.fits.items() if rid in f.response_ids]
    return np.concatenate(pts) if pts else np.zeros(0)


def _grid(c: _Campaign, rid: str, band: tuple[float, float] | None) -> np.ndarray:
    g = c.spec.omega_for(rid)
    lo, hi = g.min, g.max
    if band is not None:
        lo, hi = max(lo, band[0]), min(hi, band[1])
    if not lo < hi:
        raise c.spec.error(f"the frequency grid {g.min:g}-{g.max:g} rad/s lies outside what the "
                           f"data support ({band[0]:.3g}-{band[1]:.3g} rad/s)" if band else
                           "empty frequency grid", f"responses.{rid}.omega")
    n = int(np.ceil(g.points_per_decade * np.log10(hi / lo))) + 1
    grid = freqresp.log_grid(lo, hi, max(n, 2))
    extra = _cost_points(c.spec, rid)
    extra = extra[(extra >= lo) & (extra <= hi)]
    if extra.size == 0:
        return grid
    # a grid point within 0.1 % of a cost point gives way to it
    dist = np.min(np.abs(np.log(grid[:, None] / extra[None, :])), axis=1)
    return np.unique(np.concatenate([grid[dist > 1e-3], extra]))


def _identify_responses(c: _Campaign) -> None:
    spec = c.spec
    for rid, r in spec.responses.items():
        key = f"responses.{rid}"
        if r.dataset in c.models:
            c.responses[rid] = freqresp.model_response(
                c.models[r.dataset], _grid(c, rid, None), name=rid,
                input=r.input or "input", output=r.output or "output")
            continue
        h = c.histories[r.dataset]
        if r.input is None or r.output is None:
            raise spec.error("a response of time histories names its input and output channels",
                             f"{key}.{'input' if r.input is None else 'output'}")
        longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
        try:
            band = freqresp.default_band(h.sample_rate_hz, h.duration_s, longest)
            if r.conditioned_on is None:
                fr = freqresp.identify(h, r.input, r.output, omega=_grid(c, rid, band),
                                       windows_s=r.windows, overlap=r.overlap, name=rid)
            else:
                fr = _conditioned(c, rid, h, _grid(c, rid, band))
            c.responses[rid] = _filter_removed(c, rid, h, fr)
        except FqcheckError as err:
            if err.file is not None and err.line is not None:
                raise
            raise spec.error(err.message, f"{key}.{err.key}" if err.key else key, err.hint,
                             type(err)) from err


def _conditioned(c: _Campaign, rid: str, h: TimeHistory,
                 omega: np.ndarray) -> freqresp.FrequencyResponse:
    """Output/input conditioned on the second input ``conditioned_on`` (partial coherence
    as its coherence), composite over ``windows`` (default: the composite's windows)."""
    r = c.spec.responses[rid]
    assert r.input is not None and r.output is not None and r.conditioned_on is not None
    cr = freqresp.conditioned(
        h[r.input], h[r.conditioned_on], h[r.output], h.sample_rate_hz, omega, r.windows,
        r.overlap, segments=h.segments, names=(r.input, r.conditioned_on, r.output))
    fr = cr.first
    return freqresp.FrequencyResponse(
        name=rid, input=r.input, output=r.output, omega=fr.omega, H=fr.H,
        coherence=fr.coherence, random_error=fr.random_error,
        input_units=h.units(r.input), output_units=h.units(r.output), source="measured",
        method={**fr.method, "dataset": h.name})


def _filter_removed(c: _Campaign, rid: str, h: TimeHistory,
                    fr: freqresp.FrequencyResponse) -> freqresp.FrequencyResponse:
    """Divide the data system's filter (``filter_removed``) out of ``fr``."""
    f = c.spec.responses[rid].filter_removed
    if f is None:
        return fr
    nyq = h.sample_rate_hz / 2.0
    if not f.cutoff_hz < nyq:
        raise c.spec.error(f"cutoff_hz {f.cutoff_hz:g} Hz is not below the Nyquist frequency "
                           f"{nyq:g} Hz of dataset {h.name!r}",
                           f"responses.{rid}.filter_removed.cutoff_hz")
    filt = freqresp.lowpass(f.cutoff_hz, h.sample_rate_hz, f.order)
    return freqresp.filtered(fr, filt, f.applied_to)


def _quality_findings(c: _Campaign) -> None:
    ranges: dict[str, tuple[float, float]] = {}
    for fid, f in c.spec.fits.items():
        for rid in f.response_ids:
            lo, hi = f.range
            old = ranges.get(rid)
            ranges[rid] = (min(lo, old[0]), max(hi, old[1])) if old else (lo, hi)
        del fid
    for rid, r in c.spec.responses.items():
        h = c.histories.get(r.dataset)
        if h is None:
            continue
        c.findings.extend(freqresp.findings(
            h, c.responses[rid], fit_range=ranges.get(rid),
            coherence_threshold=c.spec.coherence_threshold_for(rid)))


# --- timing checks -----------------------------------------------------------------------


def _timing_checks(c: _Campaign) -> None:
    """Each timing check: the offset, its finding (a warning beyond tolerance + 2 sigma)."""
    for i, tc in enumerate(c.spec.timing_checks):
        result = _timing_check(c, i)
        c.timing.append(result)
        c.findings.append(_timing_finding(tc, result))


def _relation_text(tc: TimingCheck) -> str:
    if isinstance(tc.relation, TransferFunctionSpec):
        m = tc.reference
        text = f"num {list(m.num)}, den {list(m.den)}"
        return text + (f", delay {m.delay_s:g} s" if m.delay_s else "")
    return tc.relation


def _reference_name(tc: TimingCheck) -> str:
    """How the finding names the reference signal built from the input."""
    if tc.relation == "same":
        return tc.input
    if tc.relation == "derivative":
        return f"d({tc.input})/dt"
    if tc.relation == "integral":
        return f"the integral of {tc.input}"
    return f"{tc.input} through the reference relation"


def _timing_check(c: _Campaign, index: int) -> TimingCheckResult:
    spec = c.spec
    tc = spec.timing_checks[index]
    key = f"timing_checks[{index}]"
    h = c.histories[tc.dataset]
    g = spec.settings.omega
    longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
    threshold = (tc.coherence_threshold if tc.coherence_threshold is not None
                 else spec.settings.coherence_threshold)
    try:
        lo, hi = freqresp.default_band(h.sample_rate_hz, h.duration_s, longest)
    except FqcheckError as err:
        raise spec.error(err.message, f"{key}.dataset", err.hint, type(err)) from err
    lo, hi = max(lo, g.min), min(hi, g.max)
    if tc.band is not None:
        if not (tc.band[0] < hi and tc.band[1] > lo):
            raise spec.error(f"band {tc.band[0]:g}-{tc.band[1]:g} rad/s lies outside what the "
                             f"data support ({lo:.3g}-{hi:.3g} rad/s)", f"{key}.band")
        lo, hi = max(lo, tc.band[0]), min(hi, tc.band[1])
    n = int(np.ceil(g.points_per_decade * np.log10(hi / lo))) + 1
    omega = freqresp.log_grid(lo, hi, max(n, 3))
    try:
        fr = freqresp.identify(h, tc.input, tc.output, omega=omega, windows_s=tc.windows,
                               name=tc.id)
        ref = freqresp.model_response(tc.reference, omega, input=tc.input, output=tc.output)
        offset = freqresp.fit_time_offset(fr, ref, (lo, hi), threshold)
    except FqcheckError as err:
        if err.file is not None and err.line is not None:
            raise
        where = {"omega_band": "band", "omega": "band", "model": "relation"}.get(
            err.key or "", err.key)
        raise spec.error(err.message, f"{key}.{where}" if where else key, err.hint,
                         type(err)) from err
    ds = spec.datasets[tc.dataset]
    delay = ds.channels[tc.output].delay if isinstance(ds, FileDataset) else None
    in_delay = ds.channels[tc.input].delay if isinstance(ds, FileDataset) else None
    excess = abs(offset.offset_s) - tc.tolerance_s
    return TimingCheckResult(
        id=tc.id, dataset=tc.dataset, input=tc.input, output=tc.output,
        relation=_relation_text(tc), tolerance_s=tc.tolerance_s, offset=offset,
        exceeds=bool(excess > 2.0 * offset.stderr_s),
        output_delay_s=delay,
        suggested_delay_s=None if delay is None else delay + offset.offset_s,
        input_delay_s=in_delay,
        suggested_input_delay_s=None if in_delay is None else in_delay - offset.offset_s)


def _seconds(x: float, decimals: int) -> str:
    return f"{x:.{decimals}f}"


def _now(delay_s: float | None) -> str:
    return f" (now {delay_s:g})" if delay_s else ""


def _timing_finding(tc: TimingCheck, r: TimingCheckResult) -> Finding:
    """One sentence: who lags whom, by how much, over which band, and what to declare."""
    o = r.offset
    # as many decimals as the standard error needs (at least ms)
    dec = max(3, min(6, 1 - int(np.floor(np.log10(o.stderr_s)))) if o.stderr_s > 0 else 3)
    verb = "lags" if o.offset_s >= 0 else "leads"
    band = f"{o.band[0]:.3g}-{o.band[1]:.3g} rad/s"
    text = (f"{tc.output} {verb} {_reference_name(tc)} by {_seconds(abs(o.offset_s), dec)} "
            f"+- {_seconds(o.stderr_s, dec)} s over {band} ({o.n_points} points with "
            f"coherence >= {o.coherence_threshold:g})")
    if not r.exceeds:
        text += (f"; within the tolerance {tc.tolerance_s:g} s (2 sigma)" if tc.tolerance_s
                 else "; consistent with no offset (within 2 sigma)")
        return Finding(tc.id, "time_offset", "info", text)
    text += (f", beyond the tolerance {tc.tolerance_s:g} s by more than 2 sigma"
             if tc.tolerance_s else ", more than 2 sigma from zero")
    if r.suggested_delay_s is not None and r.suggested_input_delay_s is not None:
        text += (f": declare `delay: {_seconds(r.suggested_delay_s, dec)}` on channel "
                 f"{tc.output}{_now(r.output_delay_s)} or `delay: "
                 f"{_seconds(r.suggested_input_delay_s, dec)}` on channel "
                 f"{tc.input}{_now(r.input_delay_s)}, whichever channel is mistimed")
    else:
        text += f": find the skew between {tc.input} and {tc.output}"
    return Finding(tc.id, "time_offset", "warning", text)


# --- LOES fits ---------------------------------------------------------------------------


def _convention(spec: Spec, fit_id: str | None) -> loes.CostConvention:
    cost = spec.cost_for(fit_id) if fit_id is not None else spec.settings.cost
    overrides = {k: v for k, v in cost.model_dump().items() if k != "convention" and v is not None}
    return loes.convention(cost.convention, **overrides)


def _resolve_fixed(c: _Campaign, fid: str) -> dict[str, float]:
    out: dict[str, float] = {}
    for name, v in c.spec.fits[fid].fixed.items():
        if not isinstance(v, str):
            out[name] = float(v)
            continue
        section, ref_id, field_name = v.split(".", 2)
        key = f"fits.{fid}.fixed.{name}"
        if section == "phugoid":
            attr = PHUGOID_FIELDS.get(field_name)
            if attr is None:
                raise c.spec.error(f"a phugoid result has no {field_name!r}", key,
                                   "use phugoid.<id>.omega or phugoid.<id>.zeta")
            ph = c.phugoids[ref_id]
            if not ph.converged:
                raise c.spec.error(f"phugoid {ref_id!r} did not converge ({ph.message}); its "
                                   f"{field_name} cannot be fixed", key)
            out[name] = float(getattr(ph, attr))
        else:
            ref = c.fits[ref_id]
            if not ref.converged:
                raise c.spec.error(f"fit {ref_id!r} did not converge; its {field_name} cannot "
                                   "be fixed", key)
            out[name] = ref.params[field_name].value
    return out


def _form_of(form: str | list[str] | CustomForm, fid: str) -> str | loes.Form | list[str]:
    if isinstance(form, CustomForm):
        return loes.custom_form(fid, form.model_dump())
    return form


def _fit_all(c: _Campaign) -> None:
    spec = c.spec
    for fid in spec.fit_order:
        f = spec.fits[fid]
        key = f"fits.{fid}"
        try:
            c.fits[fid] = loes.fit(
                [c.responses[rid] for rid in f.response_ids], _form_of(f.form, fid),
                (f.range[0], f.range[1]), fixed=_resolve_fixed(c, fid), bounds=dict(f.bounds),
                initial=dict(f.initial), convention=_convention(spec, fid),
                coherence_threshold=max(spec.coherence_threshold_for(r) for r in f.response_ids),
                name=fid, labels=list(f.response_ids))
        except FqcheckError as err:
            if err.file is not None and err.line is not None:
                raise
            raise spec.error(err.message, f"{key}.{err.key}" if err.key else key, err.hint,
                             type(err)) from err


# --- criteria ----------------------------------------------------------------------------


def _boundaries(spec: Spec, chosen: str | Mapping[str, object] | None, key: str) -> BoundarySet:
    chosen = spec.settings.boundaries if chosen is None else chosen
    try:
        if isinstance(chosen, str):
            names = list(DEFAULT_SETS) + ([chosen] if chosen not in DEFAULT_SETS else [])
            return load_boundaries(names)
        return load_boundaries(DEFAULT_SETS, overrides=chosen)
    except FqcheckError as err:
        where = f"{key}.{err.key}" if err.key and not isinstance(chosen, str) else key
        raise spec.error(err.message, where, err.hint, type(err)) from err


def _condition_number(cond: Mapping[str, object], name: str) -> float | None:
    v = cond.get(name)
    return float(v) if isinstance(v, int | float) and not isinstance(v, bool) else None


def _option_ok(name: str, value: object) -> bool:
    try:
        Options.from_mapping({name: value})
    except (FqcheckError, TypeError, ValueError):
        return False
    return True


def _check(c: _Campaign, index: int) -> criteria.Verdict:
    spec = c.spec
    chk = spec.checks[index]
    key = f"checks[{index}]"
    try:
        opts = Options.from_mapping({
            "category": chk.category or spec.settings.category,
            "aircraft_class": chk.aircraft_class or spec.settings.aircraft_class,
            "required_level": chk.required_level or spec.settings.required_level,
            "coherence_threshold": spec.settings.coherence_threshold,
            **chk.options,
        })
    except FqcheckError as err:
        raise spec.error(err.message, f"{key}.options.{err.key}" if err.key else key,
                         err.hint) from err
    except (TypeError, ValueError) as exc:  # e.g. a word where an option wants a number
        bad = next((k for k, v in chk.options.items() if not _option_ok(k, v)), None)
        raise spec.error(f"bad value for criterion option {bad!r} ({exc})" if bad else
                         f"bad criterion options ({exc})",
                         f"{key}.options.{bad}" if bad else f"{key}.options",
                         "docs/criteria.md lists the options and their types") from None
    bset = _boundaries(spec, chk.boundaries, f"{key}.boundaries")
    fit = c.fits.get(chk.fit) if chk.fit else None
    rid = fit.responses[0] if fit is not None else str(chk.response)
    fr = c.responses[rid]
    dataset = spec.responses[rid].dataset
    cond = spec.datasets[dataset].condition
    params = ({n: (p.value, p.stderr) for n, p in fit.params.items()} if fit is not None else {})
    mismatch = None
    if fit is not None and chk.criterion == "muad" and fit.converged:
        w, dg, dp = loes.mismatch(fit, fr, 0)
        mismatch = Mismatch(w, dg, dp)
    output = "theta" if (spec.responses[rid].output or "").lower().startswith("theta") else "q"
    n_alpha = _condition_number(cond, "n_alpha")
    try:
        inputs = CriterionInputs(
            params=params,
            response=FrequencyData(fr.omega, fr.H, fr.coherence, output=output),
            V_tas_mps=_condition_number(cond, "V_tas_mps"),
            n_alpha=n_alpha,
            mismatch=mismatch,
            subject=chk.subject,
            subject_kind="fit" if chk.fit else "response",
            label=str(cond.get("config", dataset)),
        )
    except FqcheckError as err:  # e.g. a negative V_tas_mps in the dataset's condition
        where = (f"datasets.{dataset}.condition.{err.key}" if err.key in ("V_tas_mps", "n_alpha")
                 else key)
        raise spec.error(err.message, where, err.hint, type(err)) from err
    if fit is not None and not fit.converged:
        return criteria.Verdict(chk.id, chk.criterion, chk.subject, "fit", {}, passed=False,
                                evaluated=False,
                                reason=f"fit {fit.name!r} did not converge: {fit.message}")
    return evaluate_criterion(chk.criterion, inputs, opts, bset, chk.id)


# --- comparisons -------------------------------------------------------------------------


def _side(c: _Campaign, ref: str, with_checks: bool = True) -> Side:
    """A comparison side: the fit (all its responses) or the response ``ref``, with the
    verdicts of the checks that name it (for criteria side by side and chart overlays)."""
    checks = _checks_of(c, ref) if with_checks else ()
    if ref in c.fits:
        fit = c.fits[ref]
        return Side(ref, c.responses[fit.responses[0]], fit,
                    responses=tuple(c.responses[r] for r in fit.responses), checks=checks)
    return Side(ref, c.responses[ref], checks=checks)


def _checks_of(c: _Campaign, ref: str) -> tuple[criteria.Verdict, ...]:
    """The verdicts of the checks on ``ref`` (re-evaluated: deterministic and cheap)."""
    return tuple(_check(c, i) for i, chk in enumerate(c.spec.checks) if chk.subject == ref)


def _compare(c: _Campaign, index: int) -> compare.Comparison:
    spec = c.spec
    cmp = spec.comparisons[index]
    key = f"comparisons[{index}]"
    try:
        tol = Tolerances.from_mapping(cmp.tolerances, spec.settings.coherence_threshold)
    except (TypeError, ValueError) as exc:
        known = list(Tolerances.__dataclass_fields__)  # every field is a spec key
        named = next((k for k in cmp.tolerances if str(k) in str(exc)), None)
        where = f"{key}.tolerances"  # the message names the tolerance itself
        line = spec.nearest_line(f"{where}.{named}" if named is not None else where)
        raise SpecError(f"bad tolerances ({exc})", file=spec.path, line=line, key=where,
                        hint=f"known tolerances: {', '.join(known)}") from None
    return compare.compare(
        id=cmp.id, kind=cmp.kind, baseline=_side(c, cmp.baseline),
        candidate=_side(c, cmp.candidate),
        spread=[_side(c, s, with_checks=False) for s in cmp.spread or ()],
        tolerances=tol)
