"""results.json: the machine-readable record of a run (contract: docs/results.md).

Deterministic by construction: keys in the order of ``Results`` (sorted where
``Results`` has none), floats rounded to ``SIGNIFICANT_DIGITS`` significant
digits so that last-bit platform noise does not change the bytes, NaN and
infinities written as ``null`` (strict JSON), UTF-8, one trailing newline.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import fields, is_dataclass
from typing import Any

import numpy as np

from fqcheck import __version__
from fqcheck.compare.comparison import Comparison
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import CostConvention, FitResult
from fqcheck.report.results import RESULTS_SCHEMA_VERSION, Results, TimingCheckResult
from fqcheck.report.versions import software_versions

SIGNIFICANT_DIGITS = 10


def round_sig(x: float, digits: int = SIGNIFICANT_DIGITS) -> float | None:
    """``x`` rounded to ``digits`` significant digits; None for NaN or +-inf."""
    x = float(x)
    if not math.isfinite(x):
        return None
    if x == 0.0:
        return 0.0  # also folds -0.0
    return float(f"{x:.{digits - 1}e}")


def jsonable(value: Any) -> Any:
    """Plain JSON types for numbers, arrays, mappings, sequences and dataclasses."""
    if value is None or isinstance(value, bool | str):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        return round_sig(float(value))
    if isinstance(value, complex | np.complexfloating):
        z = complex(value)
        return {"re": round_sig(z.real), "im": round_sig(z.imag)}
    if isinstance(value, np.ndarray):
        return [jsonable(v) for v in value.tolist()]
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: jsonable(getattr(value, f.name)) for f in fields(value)}
    raise TypeError(f"cannot write {type(value).__name__} to results.json")


def _boundary(b: BoundaryRef) -> dict[str, Any]:
    out = {
        "set": b.set,
        "name": b.name,
        "value": jsonable(b.value),
        "units": b.units,
        "note": b.note,
        "source": b.source,
        "confidence": b.confidence,
        "document": b.document,
        "edition": b.edition,
        "ref": b.ref,
        "confirmed_by": list(b.confirmed_by),
    }
    if b.variant:
        out["variant"] = b.variant
    if b.alternatives:
        out["alternatives"] = [_boundary(a) for a in b.alternatives]
    return out


def _response(fr: FrequencyResponse) -> dict[str, Any]:
    out: dict[str, Any] = {
        "input": fr.input,
        "output": fr.output,
        "input_units": fr.input_units,
        "output_units": fr.output_units,
        "source": fr.source,
        "omega": jsonable(fr.omega),
        "gain_db": jsonable(fr.gain_db),
        "phase_deg": jsonable(fr.phase_deg),
        "coherence": jsonable(fr.coherence),
    }
    if np.any(np.isfinite(fr.random_error)):
        out["random_error"] = jsonable(fr.random_error)
    out["method"] = jsonable(dict(sorted(fr.method.items())))
    return out


def muad_inside(results: Results, fit_id: str) -> bool | None:
    """Verdict of the ``muad`` check on ``fit_id``; without such a check the pipeline's
    own MUAD evaluation of every fit; None when not evaluable."""
    for v in results.checks:
        if v.criterion == "muad" and v.subject_kind == "fit" and v.subject == fit_id:
            return bool(v.passed) if v.evaluated else None  # on the estimate
    return results.muad_by_fit.get(fit_id)


def _fit(fit: FitResult, results: Results) -> dict[str, Any]:
    params = {
        name: {
            "value": round_sig(p.value),
            "fixed": bool(p.fixed),
            "stderr": round_sig(p.stderr),
            "at_bound": bool(p.at_bound),
            "min": round_sig(p.min),
            "max": round_sig(p.max),
            "units": p.units,
            **({"source": p.source} if p.source else {}),
        }
        for name, p in fit.params.items()
    }
    per_response = [
        {
            "response": r.response,
            "omega": jsonable(r.omega),
            "measured_gain_db": jsonable(r.measured_gain_db),
            "measured_phase_deg": jsonable(r.measured_phase_deg),
            "loes_gain_db": jsonable(r.loes_gain_db),
            "loes_phase_deg": jsonable(r.loes_phase_deg),
            "cost": round_sig(r.cost),
        }
        for r in fit.per_response
    ]
    return {
        "form": fit.form,
        "dataset": results.fit_datasets.get(fit.name),
        "responses": list(fit.responses),
        "range": [round_sig(fit.range[0]), round_sig(fit.range[1])],
        "cost": round_sig(fit.cost),
        "rating": fit.rating,
        "converged": bool(fit.converged),
        "message": fit.message,
        "stderr_basis": fit.stderr_basis,
        "params": params,
        "per_response": per_response,
        "muad": {"inside": muad_inside(results, fit.name)},
        "warnings": list(fit.warnings),
        "n_starts": int(fit.n_starts),
        "n_best_basin": int(fit.n_best_basin),
        "ill_posed": bool(fit.ill_posed),
        "correlation": {
            "names": list(fit.correlation_names),
            "matrix": jsonable(np.asarray(fit.correlation, dtype=float)),
        },
    }


def _check(v: Verdict) -> dict[str, Any]:
    return {
        "id": v.id,
        "criterion": v.criterion,
        ("fit" if v.subject_kind == "fit" else "response"): v.subject,
        "values": {k: round_sig(x) for k, x in v.values.items()},
        "level": v.level,
        "required_level": v.required_level,
        "level_range": list(v.level_range) if v.level_range else None,
        "outcome": v.result,
        "pass": v.result == "pass",
        "pass_on_estimate": bool(v.passed),
        "confidence": v.confidence,
        "required": bool(v.required),
        "evaluated": bool(v.evaluated),
        "reason": v.reason,
        "why": v.outcome_reason,
        "resolve": v.resolve,
        "margin": None if v.margin is None else round_sig(v.margin),
        "margin_units": v.margin_units,
        "advisory": bool(v.advisory),
        "boundary_confidence": v.boundary_confidence,
        "alternatives": [
            {"boundary": a.boundary, "variant": a.variant, "value": jsonable(a.value),
             "source": a.source, "confidence": a.confidence, "level": a.level,
             "pass": bool(a.passed)}
            for a in v.alternatives
        ],
        "boundaries": [_boundary(b) for b in v.boundaries],
    }


def _comparison(c: Comparison) -> dict[str, Any]:
    return {
        "id": c.id,
        "kind": c.kind,
        "baseline": c.baseline,
        "candidate": c.candidate,
        "verdict": c.verdict,
        "confidence": c.confidence,
        "required": bool(c.required),
        "reasons": list(c.reasons),
        "resolve": c.resolve,
        "components": [{"name": p.name, "outcome": p.outcome, "decides": bool(p.decides),
                        "sentence": p.sentence, "resolve": p.resolve} for p in c.components],
        "inside_muad": c.inside_muad,
        "details": jsonable(dict(sorted(c.details.items()))),
        "param_differences": [
            {
                "name": d.name,
                "baseline": round_sig(d.baseline),
                "candidate": round_sig(d.candidate),
                "difference": round_sig(d.difference),
                "resolvable": round_sig(d.resolvable),
                "sigma": round_sig(d.sigma),
                "significant": bool(d.significant),
                "tolerance": None if d.tolerance is None else round_sig(d.tolerance),
                "outcome": d.outcome,
            }
            for d in c.param_differences
        ],
        "ratio": {
            "omega": jsonable(c.omega),
            "gain_db": jsonable(c.ratio_gain_db),
            "phase_deg": jsonable(c.ratio_phase_deg),
            "gain_sigma_db": (None if c.ratio_gain_sigma_db is None
                              else jsonable(c.ratio_gain_sigma_db)),
            "phase_sigma_deg": (None if c.ratio_phase_sigma_deg is None
                                else jsonable(c.ratio_phase_sigma_deg)),
        },
    }


def _timing(t: TimingCheckResult) -> dict[str, Any]:
    o = t.offset
    return {
        "id": t.id,
        "dataset": t.dataset,
        "input": t.input,
        "output": t.output,
        "relation": t.relation,
        "band": [round_sig(o.band[0]), round_sig(o.band[1])],
        "coherence_threshold": round_sig(o.coherence_threshold),
        "offset_s": round_sig(o.offset_s),
        "stderr_s": round_sig(o.stderr_s),
        "tolerance_s": round_sig(t.tolerance_s),
        "exceeds": bool(t.exceeds),
        "output_delay_s": None if t.output_delay_s is None else round_sig(t.output_delay_s),
        "suggested_delay_s": (None if t.suggested_delay_s is None
                              else round_sig(t.suggested_delay_s)),
        "input_delay_s": None if t.input_delay_s is None else round_sig(t.input_delay_s),
        "suggested_input_delay_s": (None if t.suggested_input_delay_s is None
                                    else round_sig(t.suggested_input_delay_s)),
        "phase0_deg": round_sig(o.phase0_deg),
        "gain_ratio": round_sig(o.gain_ratio),
        "n_points": o.n_points,
        "n_effective": round_sig(o.n_effective),
        "chi2_reduced": round_sig(o.chi2_reduced),
        "omega": jsonable(o.omega),
        "phase_deg": jsonable(o.phase_deg),
    }


def _convention(c: CostConvention) -> dict[str, Any]:
    return {
        "name": c.name,
        "K": round_sig(c.K),
        "n_points": int(c.n_points),
        "normalise_20_over_n": bool(c.normalise_20_over_n),
        "coherence_weighting": bool(c.coherence_weighting),
        "good_max": round_sig(c.good_max),
        "acceptable_max": round_sig(c.acceptable_max),
        "tag": c.tag,
        "description": c.describe(),
    }


def all_boundaries(results: Results) -> list[BoundaryRef]:
    """Every boundary of the run: ``results.boundaries`` then those of the checks, once each."""
    seen: set[tuple[str, str, str]] = set()
    out: list[BoundaryRef] = []
    for b in (*results.boundaries, *(b for v in results.checks for b in v.boundaries)):
        key = (b.set, b.name, repr(jsonable(b.value)))
        if key not in seen:
            seen.add(key)
            out.append(b)
    return out


def results_to_json(results: Results) -> dict[str, Any]:
    """The results.json document as a dict (schema ``RESULTS_SCHEMA_VERSION``)."""
    return {
        "schema_version": RESULTS_SCHEMA_VERSION,
        "fqcheck_version": __version__,
        "title": results.title,
        "aircraft": results.aircraft,
        "purpose": results.purpose,
        "data_date": results.data_date,
        "spec": {"path": results.spec_path, "sha256": results.spec_sha256},
        "inputs": [{"path": f.path, "sha256": f.sha256} for f in results.inputs],
        "datasets": {
            k: {
                "kind": d.kind,
                "source": d.source,
                "condition": jsonable(dict(d.condition)),
                "duration_s": None if d.duration_s is None else round_sig(d.duration_s),
                "sample_rate_hz": None if d.sample_rate_hz is None else round_sig(d.sample_rate_hz),
            }
            for k, d in results.datasets.items()
        },
        "responses": {k: _response(fr) for k, fr in results.responses.items()},
        "fits": {k: _fit(f, results) for k, f in results.fits.items()},
        "checks": [_check(v) for v in results.checks],
        "comparisons": [_comparison(c) for c in results.comparisons],
        "findings": [
            {"subject": f.subject, "code": f.code, "severity": f.severity, "message": f.message}
            for f in results.findings
        ],
        "timing_checks": [_timing(t) for t in results.timing],
        "convention": _convention(results.convention),
        "boundaries": [_boundary(b) for b in all_boundaries(results)],
        "versions": software_versions(results),
        "run": dict(results.provenance),
        "claim": [{"id": i, "outcome": o} for i, o in results.claim_outcomes],
        "verdict": results.verdict,
    }


def dumps_results(results: Results) -> str:
    """results.json text: strict JSON, 1-space indent, UTF-8 characters kept, trailing newline."""
    doc = results_to_json(results)
    return json.dumps(doc, indent=1, ensure_ascii=False, allow_nan=False) + "\n"
