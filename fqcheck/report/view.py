"""Results -> the view model: everything the report template shows, numbered, as plain values.

The view model is built here, in Python, so figure and table numbers are fixed before
the template runs and the text can refer to them ("Figure 3"). Values are formatted
here (``fmt``: significant digits kept); every string from the spec or the data stays
plain text for the template to escape.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Iterable, Mapping
from datetime import UTC, date, datetime
from typing import Any

from markupsafe import Markup

from fqcheck import __version__
from fqcheck.compare.comparison import Comparison
from fqcheck.criteria.verdict import Verdict
from fqcheck.loes.result import FitResult
from fqcheck.report import environment, plots, summary
from fqcheck.report.formatting import fmt, fmt_value
from fqcheck.report.json_out import all_boundaries, muad_inside
from fqcheck.report.numbering import Counter, Figures, Numbered
from fqcheck.report.results import Results, TimingCheckResult
from fqcheck.report.summary import level_text, status_of
from fqcheck.report.templating import STYLESHEET, template_text
from fqcheck.report.versions import software_versions

FALLBACK_EPOCH = datetime(1980, 1, 1, tzinfo=UTC)  # the ZIP/"reproducible builds" epoch


def _figure(counter: Figures, caption: str, make: Callable[[], Any]) -> Numbered:
    return counter.add(caption, make)


def document_datetime(results: Results) -> datetime:
    """The date stamped into the report's metadata: ``SOURCE_DATE_EPOCH`` when set
    (reproducible-builds convention), else the data date, else 1980-01-01 UTC."""
    epoch = environment.source_date_epoch()
    if epoch is not None:
        return datetime.fromtimestamp(epoch, tz=UTC)
    try:
        d = date.fromisoformat(results.data_date.strip()[:10])
        return datetime(d.year, d.month, d.day, tzinfo=UTC)
    except ValueError:
        return FALLBACK_EPOCH


def _check_row(i: int, v: Verdict, envelopes: plots.Envelopes | None) -> dict[str, Any]:
    status = status_of(v)
    if not v.evaluated:
        why = v.reason or "the check could not be computed"
    elif v.outcome_reason:
        req = f"{level_text(v.required_level)} required; " if v.required_level else ""
        why = req + v.outcome_reason
    elif v.level is not None:
        req = f"; {level_text(v.required_level)} required" if v.required_level else ""
        why = f"{level_text(v.level)}{req}"
    else:
        why = v.reason or ("within the boundary" if v.passed else "outside the boundary")
    why = _sentence(why)
    margin = ""
    if v.margin is not None:
        margin = f"{summary.sig(v.margin, 3)} {v.margin_units}".strip()
    env_arrays = None
    if envelopes is not None:
        env_fn = envelopes

        def env_arrays(w: Any) -> dict[str, Any]:
            return plots.envelope_arrays(env_fn, w)

    rows = summary.boundary_rows(v)
    return {
        "no": i,
        "id": v.id,
        "anchor": f"check-{i}",
        "criterion": v.criterion,
        "title": summary.criterion_title(v.criterion),
        "subject": v.subject,
        "subject_kind": v.subject_kind,
        "short_title": summary.criterion_title(v.criterion, short=True),
        "key": summary.key_numbers(v, env_arrays) if v.evaluated else "",
        "key_full": summary.key_numbers(v, env_arrays, both=True) if v.evaluated else "",
        "values_text": summary.values_text(v),
        "level": level_text(v.level),
        "required": level_text(v.required_level),
        "level_cell": summary.level_cell(v),
        "status": status,
        "mark": summary.STATUS_MARK[status],
        "css": status.lower().replace(" ", "-"),
        "required_item": v.required,
        "why": why,
        "resolve": _sentence(v.resolve) if v.resolve else "",
        "reason": _sentence(v.reason),
        "margin": margin,
        "boundaries": rows,
        "n_unverified": sum(1 for r in rows if r["unverified"]),
    }


def _sentence(text: str) -> str:
    """``text`` as a sentence without its final full stop (the template adds it):
    first letter capitalised, ``.;`` joins mended."""
    text = text.strip().replace(".;", ";").replace(".,", ",").rstrip(".")
    return text[:1].upper() + text[1:]


def _param_rows(fit: FitResult) -> list[dict[str, str]]:
    rows = []
    for name, p in fit.params.items():
        if p.fixed:
            status = "fixed"
        elif p.at_bound:
            status = "at bound"
        else:
            status = "free"
        if p.fixed:
            bounds = "–"
        elif math.isinf(p.min) and math.isinf(p.max):
            bounds = "none"
        else:
            bounds = f"{summary.sig(p.min, 3)} … {summary.sig(p.max, 3)}"
        if p.fixed and p.source:  # where the value comes from, in the wrapping column
            status = f"fixed from {p.source}"
        rows.append({
            "name": name,
            "value": fmt(p.value) + (" (fixed)" if p.fixed and not p.source else ""),
            "units": p.units,
            "stderr": "–" if p.fixed and not (p.source and math.isfinite(p.stderr))
            else fmt(p.stderr, 2),
            "bounds": bounds,
            "status": status,
            "flag": "at-bound" if p.at_bound else ("fixed" if p.fixed else ""),
        })
    return rows


def _loes_tables(results: Results, tables: Counter) -> list[dict[str, Any]]:
    """One table per LOES form, rows = fits, columns = parameters then cost (seed Table 1)."""
    by_form: dict[str, list[FitResult]] = {}
    for fit in results.fits.values():
        by_form.setdefault(fit.form, []).append(fit)
    out = []
    for form, fits in by_form.items():
        names: list[str] = []
        for f in fits:
            names += [n for n in f.params if n not in names]
        seen: dict[str, set[str]] = {}
        for f in fits:
            for n, par in f.params.items():
                seen.setdefault(n, set()).add(par.units)
        # a column's units in its head when every fit of the table has the same ones
        units = {n: u.pop() for n, u in seen.items() if len(u) == 1 and next(iter(u))}
        rows = []
        for f in fits:
            cells = []
            for n in names:
                p = f.params.get(n)
                cells.append("" if p is None else fmt(p.value) + ("†" if p.fixed else "")
                             + ("‡" if p.at_bound else ""))
            rows.append({"fit": f.name, "anchor": f"fit-{_slug(f.name)}", "cells": cells,
                         "cost": fmt(f.cost, 3), "rating": f.rating})
        heads = [n + (f", {units[n]}" if n in units else "") for n in names]
        out.append({"table": tables.next(f"LOES results, form {form}"), "heads": heads,
                    "rows": rows, "form": form})
    return out


def _slug(s: str) -> str:
    """An HTML id fragment: ASCII alphanumerics kept, everything else hex-escaped."""
    return "".join(c if c.isascii() and c.isalnum() else f"_{ord(c):x}" for c in s)


STDERR_NOTES = {
    "random error": (
        "Std. error: 1 σ of the measured response's random error (from its coherence, so "
        "leakage that lowers the coherence is in it; correlation between neighbouring "
        "frequencies included) propagated through the fit; value ± 1.96 std. errors is the "
        "95 % interval. The estimator's known biases (taper slope, spectral smoothing) are "
        "corrected in the value, not added here; the LOES mismatch is not in it."),
    "residual variance": (
        "Std. error: 1 σ from the fit's residual scatter (no random error is known for this "
        "response, e.g. a model): it measures the mismatch, not a measurement error."),
}


def _fit_view(
    fit: FitResult, results: Results, figures: Figures, tables: Counter,
    checks: Iterable[dict[str, Any]], envelopes: plots.Envelopes | None,
) -> dict[str, Any]:
    lo, hi = fit.range
    bode = _figure(
        figures,
        f"LOES fit {fit.name} (form {fit.form}): measured frequency response (solid) and "
        f"LOES (dashed), coherence below; fit range {fmt(lo, 3)}–{fmt(hi, 3)} rad/s shaded, "
        f"points with coherence below {fmt(fit.coherence_threshold, 2)} marked ×.",
        lambda: plots.bode_figure(fit, results.responses),
    )
    have_env = envelopes is not None
    mismatch = _figure(
        figures,
        f"HOS/LOES mismatch of {fit.name} at the {fit.convention.n_points} cost points (○) "
        "and on the coherent measured grid (line)"
        + (", with the MUAD envelopes (dash-dot)." if have_env
           else "; MUAD envelopes not available in this installation."),
        lambda: plots.mismatch_figure(fit, results.responses, envelopes),
    )
    inside = muad_inside(results, fit.name)
    return {
        "id": fit.name,
        "anchor": f"fit-{_slug(fit.name)}",
        "form": fit.form,
        "responses": ", ".join(fit.responses),
        "range": f"{fmt(lo, 3)}–{fmt(hi, 3)} rad/s",
        "cost": fmt(fit.cost, 3),
        "rating": fit.rating,
        "converged": fit.converged,
        "message": _sentence(fit.message),
        "n_starts": fit.n_starts,
        "n_best_basin": fit.n_best_basin,
        "ill_posed": fit.ill_posed,
        "warnings": [_sentence(w) for w in fit.warnings],
        "per_response": [{"response": r.response, "cost": fmt(r.cost, 3)}
                         for r in fit.per_response],
        "params": _param_rows(fit),
        "stderr_note": STDERR_NOTES.get(fit.stderr_basis, ""),
        "table": tables.next(f"Parameters of {fit.name}"),
        "bode": bode,
        "mismatch": mismatch,
        "muad": {True: "inside", False: "outside", None: "not checked"}[inside],
        "checks": list(checks),
        "correlation": [
            (a, b, fmt(fit.correlation[i, j], 2))
            for i, a in enumerate(fit.correlation_names)
            for j, b in enumerate(fit.correlation_names)
            if j > i and abs(fit.correlation[i, j]) >= 0.9
            and not any(a in w and b in w and "correlat" in w for w in fit.warnings)
        ] if fit.correlation.shape == (len(fit.correlation_names),) * 2 else [],
    }


def _comparison_view(
    c: Comparison, i: int, results: Results, figures: Figures, tables: Counter,
    envelopes: plots.Envelopes | None,
) -> dict[str, Any]:
    def side(name: str) -> tuple[Any, FitResult | None]:
        fit = results.fits.get(name)
        rid = fit.responses[0] if fit is not None and fit.responses else name
        return results.responses.get(rid), fit

    (b_fr, b_fit), (c_fr, c_fit) = side(c.baseline), side(c.candidate)
    overlay = _figure(
        figures,
        f"Comparison {c.id}: {c.baseline} (baseline, solid, ○) and {c.candidate} "
        "(candidate, dashed, □); LOES dotted where the side is a fit.",
        lambda: plots.comparison_bode_figure(c, b_fr, c_fr, b_fit, c_fit),
    )
    ratio = _figure(
        figures,
        f"Comparison {c.id}: candidate/baseline gain ratio and phase difference on the common "
        "coherent grid" + (" with the MUAD envelopes (dash-dot); this use of the envelopes "
                           "is not validated [seed]." if envelopes is not None else "."),
        lambda: plots.ratio_figure(c, envelopes),
    )
    return {
        "criteria_overlays": _criteria_overlays(c, results, figures),
        "id": c.id,
        "anchor": f"cmp-{i}",
        "kind": c.kind.replace("_", " "),
        "baseline": c.baseline,
        "candidate": c.candidate,
        "verdict": c.verdict.upper(),
        "css": c.verdict,
        "required_item": c.required,
        "reasons": list(c.reasons),
        "resolve": _sentence(c.resolve) if c.resolve else "",
        "key_reason": _key_reason(c),
        "mark": summary.STATUS_MARK[c.verdict.upper()],
        "inside_muad": {True: "shown inside", False: "not shown inside",
                        None: "not assessed"}[c.inside_muad],
        "overlay": overlay,
        "ratio": ratio,
        "table": tables.next(f"Parameter differences, {c.id}") if c.param_differences else None,
        "diffs": [
            {"name": d.name, "baseline": fmt(d.baseline), "candidate": fmt(d.candidate),
             "difference": fmt(d.difference, 3), "resolvable": fmt(d.resolvable, 2),
             "significant": "yes" if d.significant else "no",
             "tolerance": "–" if d.tolerance is None else fmt(d.tolerance, 3),
             "outcome": d.outcome or "reported"}
            for d in c.param_differences
        ],
    }


def _criteria_overlays(c: Comparison, results: Results, figures: Figures) -> list[Numbered]:
    """The criteria charts of the checks on the two sides of a comparison, baseline and
    candidate labelled as such (``Comparison.details["overlay"]`` names the checks)."""
    overlay = c.details.get("overlay")
    if not isinstance(overlay, Mapping):
        return []
    try:
        from fqcheck.report import criteria_charts
    except ImportError:
        return []
    by_id = {v.id: v for v in results.checks}
    out = []
    for criterion, fn_name, caption in CRITERIA_CHARTS:
        points: list[Verdict] = []
        for role in ("baseline", "candidate"):
            side = overlay.get(role)
            if not isinstance(side, Mapping):
                continue
            for check_id in side.get("checks", ()):
                v = by_id.get(check_id)
                if v is not None and v.criterion == criterion and v.evaluated:
                    label = f"{side.get('id', check_id)} ({role})"
                    points.append(dataclasses.replace(v, details={**v.details, "label": label}))
        make = getattr(criteria_charts, fn_name, None)
        if len(points) < 2 or not callable(make):
            continue
        out.append(figures.add(f"Comparison {c.id}, baseline against candidate. {caption}",
                               functools.partial(make, points), optional=True))
    return out


def _key_reason(c: Comparison) -> str:
    """The finding a comparison's verdict rests on: the sentence of the first deciding
    part with the comparison's outcome (for a pass, the first deciding part)."""
    deciding = [p for p in c.components if p.decides]
    for p in deciding:
        if p.outcome == c.verdict:
            return p.summary or p.sentence
    for r in c.reasons:
        if not r.startswith("Claim:"):
            return r
    return c.reasons[0] if c.reasons else ""


def claim_items(results: Results) -> list[dict[str, str]]:
    """The required checks and comparisons that did not pass, one sentence why each and
    what would resolve it: the first page's reasons for a fail or an inconclusive."""
    out = []
    for v in results.checks:
        status = status_of(v)
        if v.in_claim and status != "PASS":
            why = v.outcome_reason or v.reason
            out.append({"id": v.id, "status": status, "css": status.lower().replace(" ", "-"),
                        "mark": summary.STATUS_MARK[status], "why": _sentence(why),
                        "resolve": _sentence(v.resolve) if v.resolve else ""})
    for c in results.comparisons:
        if c.required and c.verdict != "pass":
            out.append({"id": c.id, "status": c.verdict.upper(), "css": c.verdict,
                        "mark": summary.STATUS_MARK[c.verdict.upper()],
                        "why": _sentence(_key_reason(c)),
                        "resolve": _sentence(c.resolve) if c.resolve else ""})
    return out


#: (criterion, function of ``fqcheck.report.criteria_charts``, caption)
CRITERIA_CHARTS = (
    ("cap", "cap_chart", "Control anticipation parameter against short-period damping, "
     "with the Level boxes of the boundaries the verdicts used."),
    ("cap", "omega_sp_n_alpha_chart", "Short-period frequency against n/α, with the "
     "constant-CAP lines of the Level boundaries."),
    ("bandwidth", "bandwidth_chart", "Bandwidth criterion: phase delay against bandwidth, "
     "with the Level regions the verdicts used."),
    ("dropback", "dropback_chart", "Gibson dropback: q_m/q_ss against DB/q_ss, with the "
     "satisfactory region."),
    ("neal_smith", "neal_smith_chart", "Neal-Smith: closed-loop resonance against pilot "
     "compensation, with the Level regions."),
    ("phase_rate", "phase_rate_chart", "Gibson phase rate at the −180° crossover, with the "
     "PIO line."),
)


def _criteria_chart_views(results: Results, figures: Figures) -> list[tuple[str, Numbered]]:
    """The charts ``fqcheck.report.criteria_charts`` draws for the evaluated checks (drawn
    with the other figures; one that fails is dropped and named in the text)."""
    try:
        from fqcheck.report import criteria_charts
    except ImportError:
        return []
    out: list[tuple[str, Numbered]] = []
    for criterion, fn_name, caption in CRITERIA_CHARTS:
        verdicts = [v for v in results.checks if v.criterion == criterion and v.evaluated]
        make = getattr(criteria_charts, fn_name, None)
        if not verdicts or not callable(make):
            continue
        draw = functools.partial(make, verdicts)
        out.append((criterion, figures.add(caption, draw, optional=True)))
    return out


def _timing_row(t: TimingCheckResult) -> dict[str, str]:
    o = t.offset
    return {"id": t.id, "dataset": t.dataset, "pair": f"{t.output} vs {t.input}",
            "relation": t.relation, "band": f"{fmt(o.band[0], 3)}-{fmt(o.band[1], 3)}",
            "offset_ms": f"{1e3 * o.offset_s:+.1f} ± {1e3 * o.stderr_s:.1f}",
            "tolerance_ms": fmt(1e3 * t.tolerance_s, 3), "points": str(o.n_points),
            "phase0": f"{o.phase0_deg:+.0f}", "gain_ratio": fmt(o.gain_ratio, 3),
            "status": "beyond tolerance" if t.exceeds else "within tolerance"}


def view_model(results: Results, envelopes: plots.Envelopes | None = None,
               figures: Figures | None = None) -> dict[str, Any]:
    """Everything the template shows, numbered, as plain values (``figures``: a
    ``Figures(deferred=True)`` to draw them while the caller goes on)."""
    env_fn = envelopes if envelopes is not None else plots.default_envelopes()
    figures = figures if figures is not None else Figures()
    tables = Counter("Table", "tab")
    rows = [_check_row(i, v, env_fn) for i, v in enumerate(results.checks, 1)]
    by_subject: dict[str, list[dict[str, Any]]] = {}
    for v, row in zip(results.checks, rows, strict=True):
        by_subject.setdefault(v.subject, []).append(row)
    conditions_table = tables.next("Flight conditions and data sets")
    summary_table = tables.next("Summary of checks")
    cmp_summary_table = tables.next("Summary of comparisons") if results.comparisons else None
    loes_tables = _loes_tables(results, tables)

    cond_keys: list[str] = []
    for d in results.datasets.values():
        cond_keys += [k for k in d.condition if k not in cond_keys]
    conditions = [
        {"id": d.id, "kind": d.kind, "source": d.source,
         "cells": [fmt_value(d.condition[k]) if k in d.condition else "" for k in cond_keys],
         "duration": fmt(d.duration_s, 4), "rate": fmt(d.sample_rate_hz, 4)}
        for d in results.datasets.values()
    ]

    groups: list[dict[str, Any]] = []
    placed: set[str] = set()
    for ds_id, ds in results.datasets.items():
        fit_ids = [f for f, d in results.fit_datasets.items() if d == ds_id and f in results.fits]
        if not fit_ids:
            continue
        cond = ", ".join(f"{k} {fmt_value(v)}" for k, v in ds.condition.items())
        groups.append({"id": ds_id, "anchor": f"ds-{_slug(ds_id)}", "condition": cond,
                       "kind": ds.kind, "fits": fit_ids})
        placed.update(fit_ids)
    rest = [f for f in results.fits if f not in placed]
    if rest:
        groups.append({"id": "", "anchor": "ds-other", "condition": "", "kind": "", "fits": rest})
    for g in groups:
        g["fits"] = [
            _fit_view(results.fits[f], results, figures, tables, by_subject.get(f, []), env_fn)
            for f in g["fits"]
        ]
    fit_anchor = {f["id"]: f["anchor"] for g in groups for f in g["fits"]}
    for row in rows:
        row["subject_anchor"] = fit_anchor.get(row["subject"], "")

    response_checks = [r for v, r in zip(results.checks, rows, strict=True)
                       if v.subject not in results.fits]
    chart_items = _criteria_chart_views(results, figures)
    comparisons = [_comparison_view(c, i, results, figures, tables, env_fn)
                   for i, c in enumerate(results.comparisons, 1)]
    failed = {id(item): exc for item, exc in figures.render()}
    for cv in comparisons:
        cv["criteria_overlays"] = [f for f in cv["criteria_overlays"] if id(f) not in failed]
    charts = [item for _, item in chart_items if id(item) not in failed]
    chart_notes = [f"The {crit} chart could not be drawn: {failed[id(item)]!r}."
                   for crit, item in chart_items if id(item) in failed]
    timing_table = tables.next("Timing checks") if results.timing else None
    boundaries_table = tables.next("Every boundary used, with its source and confidence")
    inputs_table = tables.next("Input files")
    versions_table = tables.next("Software versions")

    n_pass = sum(r["status"] == "PASS" for r in rows)
    n_fail = sum(r["status"] == "FAIL" for r in rows)
    n_inc = sum(r["status"] == "INCONCLUSIVE" for r in rows)
    n_ne = sum(r["status"] == "NOT EVALUATED" for r in rows)
    n_adv = sum(r["status"] == "ADVISORY" for r in rows)
    c_pass = sum(c.verdict == "pass" for c in results.comparisons)
    c_fail = sum(c.verdict == "fail" for c in results.comparisons)
    outcomes = [o for _, o in results.claim_outcomes]
    confidence = next((v.confidence for v in results.checks if v.confidence), None) or next(
        (c.confidence for c in results.comparisons), 0.95)
    when = document_datetime(results)
    return {
        "title": results.title,
        "aircraft": results.aircraft,
        "purpose": results.purpose,
        "data_date": results.data_date,
        "fqcheck_version": __version__,
        "document_date": when.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "spec_path": results.spec_path,
        "spec_sha256": results.spec_sha256,
        "spec_text": results.spec_text,
        "verdict": results.verdict.upper(),
        "verdict_css": results.verdict,
        "counts": {"checks": len(rows), "pass": n_pass, "fail": n_fail, "inconclusive": n_inc,
                   "not_evaluated": n_ne, "advisory": n_adv,
                   "comparisons": len(results.comparisons),
                   "cmp_pass": c_pass, "cmp_fail": c_fail,
                   "cmp_inconclusive": len(results.comparisons) - c_pass - c_fail,
                   "fits": len(results.fits), "required": len(outcomes),
                   "req_pass": outcomes.count("pass"), "req_fail": outcomes.count("fail"),
                   "req_inconclusive": outcomes.count("inconclusive"),
                   "informational": len(rows) + len(results.comparisons) - len(outcomes)},
        "confidence_pct": f"{100 * confidence:g} %",
        "claim_items": claim_items(results),
        "verdict_mark": summary.STATUS_MARK[results.verdict.upper()],
        "cond_keys": cond_keys,
        "conditions": conditions,
        "conditions_table": conditions_table,
        "summary_table": summary_table,
        "cmp_summary_table": cmp_summary_table,
        "checks": rows,
        "response_checks": response_checks,
        "loes_tables": loes_tables,
        "groups": groups,
        "charts": charts,
        "chart_notes": chart_notes,
        "comparisons": comparisons,
        "findings": [{"severity": f.severity, "subject": f.subject, "code": f.code,
                      "message": f.message} for f in results.findings],
        "timing_table": timing_table,
        "timing": [_timing_row(t) for t in results.timing],
        "boundary_groups": summary.grouped_boundaries(all_boundaries(results)),
        "boundaries_table": boundaries_table,
        "convention": results.convention.describe(),
        "convention_obj": results.convention,
        "inputs": [{"path": f.path, "sha256": f.sha256} for f in results.inputs],
        "inputs_table": inputs_table,
        "versions": software_versions(results),
        "versions_table": versions_table,
        "css": Markup(template_text(STYLESHEET)),
    }
