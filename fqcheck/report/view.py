"""Results -> the view model: everything the report template shows, numbered, as plain values.

The view model is built here, in Python, so figure and table numbers are fixed before
the template runs and the text can refer to them ("Figure 3"). Values are formatted
here (``names``: one rounding rule per quantity, display names and units for every key);
every string from the spec or the data stays plain text for the template to escape.
The parts: ``executive`` (page 1), ``view_checks``, ``view_fits``, ``view_compare``.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from datetime import datetime
from typing import Any

from markupsafe import Markup

from fqcheck import __version__
from fqcheck.report import executive, names, plots, provenance, summary
from fqcheck.report.json_out import all_boundaries, muad_inside
from fqcheck.report.numbering import Counter, Figures, Numbered
from fqcheck.report.records import RecordTrace
from fqcheck.report.results import Results, TimingCheckResult
from fqcheck.report.templating import STYLESHEET, template_text
from fqcheck.report.versions import software_versions
from fqcheck.report.view_checks import boundary_index, check_row, criteria_chart_views
from fqcheck.report.view_compare import comparison_view
from fqcheck.report.view_fits import condition_text, condition_value, fit_view, loes_tables, slug
from fqcheck.report.words import mend

#: Records per time-history figure (rows of one page).
RECORDS_PER_FIGURE = 6


def document_datetime(results: Results) -> datetime:
    """The report's date: ``SOURCE_DATE_EPOCH`` when set, else the run's start time."""
    return provenance.document_datetime(results.provenance)


def _timing_row(t: TimingCheckResult) -> dict[str, str]:
    o = t.offset
    return {"id": t.id, "dataset": t.dataset, "pair": f"{t.output} against {t.input}",
            "relation": t.relation,
            "band": f"{names.fixed(o.band[0], ('sig', 3))}–{names.fixed(o.band[1], ('sig', 3))}",
            "offset_ms": "{} ± {}".format(*names.value_pm(1e3 * o.offset_s, 1e3 * o.stderr_s)),
            "tolerance_ms": names.fixed(1e3 * t.tolerance_s, ("sig", 3)),
            "points": str(o.n_points), "phase0": names.fixed(o.phase0_deg, ("dec", 0)),
            "gain_ratio": names.fixed(o.gain_ratio, ("sig", 3)),
            "status": "beyond tolerance" if t.exceeds else "within tolerance"}


def _conditions(results: Results) -> tuple[list[str], list[str], list[dict[str, Any]]]:
    """Column heads of the test-point identification and of the flight condition, and one
    row per data set."""
    keys: list[str] = []
    for d in results.datasets.values():
        keys += [k for k in d.condition if k not in keys]
    ident = [k for k in keys if k in names.TEST_POINT_KEYS]
    cond = [k for k in keys if k not in names.TEST_POINT_KEYS]
    rows = []
    for d in results.datasets.values():
        rows.append({
            "id": d.id, "kind": d.kind, "source": d.source,
            "ident": [condition_value(d.condition[k]) if k in d.condition else "" for k in ident],
            "cells": [condition_value(d.condition[k]) if k in d.condition else "" for k in cond],
            "duration": names.fixed(d.duration_s, ("sig", 4)) if d.duration_s else "–",
            "rate": names.fixed(d.sample_rate_hz, ("sig", 3)) if d.sample_rate_hz else "–"})
    return ([names.condition_label(k) for k in ident], [names.condition_label(k) for k in cond],
            rows)


def _record_figures(results: Results, figures: Figures) -> list[Numbered]:
    from fqcheck.report import timeplots

    recs: Sequence[RecordTrace] = [r for r in results.records.values() if r.channels]
    out = []
    for k in range(0, len(recs), RECORDS_PER_FIGURE):
        chunk = list(recs[k:k + RECORDS_PER_FIGURE])
        clipped = [f"{c.name} of {r.dataset}" for r in chunk for c in r.channels if c.clipped]
        caption = ("Time histories as identified: " + ", ".join(r.dataset for r in chunk)
                   + ". Inputs first; the segments concatenated on one time base, alternate "
                   "segments tinted, their joins dotted. "
                   + ("Clipped (flat at an extreme value), in red with a bar above the panel: "
                      + ", ".join(clipped) + "." if clipped else "No channel is clipped."))
        out.append(figures.add(caption, functools.partial(timeplots.time_history_figure, chunk),
                               optional=True))
    return out


def _labels(results: Results) -> dict[str, str]:
    """Check id -> "subject (data set, configuration)": how a point names itself on a chart."""
    out = {}
    for v in results.checks:
        ds = results.fit_datasets.get(v.subject) or results.response_datasets.get(v.subject, "")
        d = results.datasets.get(ds)
        cfg = ""
        if d is not None:
            cfg = str(d.condition.get("config", d.condition.get("configuration", "")))
        extra = ", ".join(dict.fromkeys(x for x in (ds if ds != v.subject else "", cfg) if x))
        out[v.id] = f"{v.subject} ({extra})" if extra else v.subject
    return out


def _counts(results: Results, rows: Sequence[dict[str, Any]]) -> dict[str, int]:
    outcomes = [o for _, o in results.claim_outcomes]
    st = [r["status"] for r in rows]
    c_pass = sum(c.verdict == "pass" for c in results.comparisons)
    c_fail = sum(c.verdict == "fail" for c in results.comparisons)
    return {"checks": len(rows), "pass": st.count("PASS"), "fail": st.count("FAIL"),
            "inconclusive": st.count("INCONCLUSIVE"), "not_evaluated": st.count("NOT EVALUATED"),
            "advisory": st.count("ADVISORY"), "comparisons": len(results.comparisons),
            "cmp_pass": c_pass, "cmp_fail": c_fail,
            "cmp_inconclusive": len(results.comparisons) - c_pass - c_fail,
            "fits": len(results.fits), "required": len(outcomes),
            "req_pass": outcomes.count("pass"), "req_fail": outcomes.count("fail"),
            "req_inconclusive": outcomes.count("inconclusive"),
            "informational": len(rows) + len(results.comparisons) - len(outcomes)}


def _settings_line(results: Results) -> str:
    """"MIL-STD-1797A, Category B, Class III" from the checks' boundary sets and details."""
    docs = sorted({b.document for v in results.checks for b in v.boundaries if b.document})
    cats = sorted({str(v.details["category"]) for v in results.checks
                   if v.details.get("category")})
    parts = list(docs) + ([f"Category {', '.join(cats)}"] if cats else [])
    return ", ".join(parts)


def view_model(results: Results, envelopes: plots.Envelopes | None = None,
               figures: Figures | None = None) -> dict[str, Any]:
    """Everything the template shows, numbered, as plain values (``figures``: a
    ``Figures(deferred=True)`` to draw them while the caller goes on)."""
    env_fn = envelopes if envelopes is not None else plots.default_envelopes()
    figures = figures if figures is not None else Figures()
    tables = Counter("Table", "tab")
    bgroups, bindex = boundary_index(all_boundaries(results))
    env_arrays = None
    if env_fn is not None:
        env_keep = env_fn

        def env_arrays(w: Any) -> Any:
            return plots.envelope_arrays(env_keep, w)

    rows = [check_row(i, v, env_arrays, bindex) for i, v in enumerate(results.checks, 1)]
    by_subject: dict[str, list[dict[str, Any]]] = {}
    for v, row in zip(results.checks, rows, strict=True):
        by_subject.setdefault(v.subject, []).append(row)
    labels = _labels(results)

    conditions_table = tables.next("Test points: data sets and flight conditions")
    summary_table = tables.next("Every check")
    cmp_summary_table = tables.next("Every comparison") if results.comparisons else None
    record_figures = _record_figures(results, figures)
    findings_table = tables.next("Data-quality findings (near-identical ones merged)")
    timing_table = tables.next("Timing checks") if results.timing else None
    loes = loes_tables(results, tables)  # numbered in document order: Section 3 opens with them

    groups: list[dict[str, Any]] = []
    placed: set[str] = set()
    for ds_id, ds in results.datasets.items():
        fit_ids = [f for f, d in results.fit_datasets.items() if d == ds_id and f in results.fits]
        if fit_ids:
            groups.append({"id": ds_id, "anchor": f"ds-{slug(ds_id)}",
                           "condition": condition_text(ds.condition), "kind": ds.kind,
                           "fits": fit_ids})
            placed.update(fit_ids)
    rest = [f for f in results.fits if f not in placed]
    if rest:
        groups.append({"id": "", "anchor": "ds-other", "condition": "", "kind": "", "fits": rest})
    for g in groups:
        g["fits"] = [fit_view(results.fits[f], results, figures, tables, by_subject.get(f, []),
                              env_fn, muad_inside(results, f)) for f in g["fits"]]
    fit_anchor = {f["id"]: f["anchor"] for g in groups for f in g["fits"]}
    for row in rows:
        row["subject_anchor"] = fit_anchor.get(row["subject"], "")
    response_checks = [r for v, r in zip(results.checks, rows, strict=True)
                       if v.subject not in results.fits]
    chart_items = criteria_chart_views(results, figures, labels)
    comparisons = [comparison_view(c, i, results, figures, tables, env_fn, labels)
                   for i, c in enumerate(results.comparisons, 1)]
    failed = {id(item): exc for item, exc in figures.render()}
    for cv in comparisons:
        cv["criteria_overlays"] = [f for f in cv["criteria_overlays"] if id(f) not in failed]
    charts = [item for _, item in chart_items if id(item) not in failed]
    chart_notes = [f"The {crit} chart could not be drawn: {failed[id(item)]!r}."
                   for crit, item in chart_items if id(item) in failed]
    record_figures = [f for f in record_figures if id(f) not in failed]
    boundaries_table = tables.next("Every boundary used, once, with its source and tag")
    inputs_table = tables.next("Input files")
    versions_table = tables.next("Software behind the numbers and the document")

    items = executive.claim_items(results)
    for it in items:
        it["anchor"] = next((r["anchor"] for r in rows if r["id"] == it["id"]), "") or next(
            (cv["anchor"] for cv in comparisons if cv["id"] == it["id"]), "")
    confidence = next((v.confidence for v in results.checks if v.confidence), None) or next(
        (c.confidence for c in results.comparisons), 0.95)
    when = document_datetime(results)
    prov = results.provenance
    ident_heads, cond_heads, conditions = _conditions(results)
    return {
        "title": results.title, "aircraft": results.aircraft, "purpose": results.purpose,
        "data_date": results.data_date, "fqcheck_version": __version__,
        "document_date": when.strftime(provenance.ISO),
        "report_date": when.strftime("%Y-%m-%d %H:%M UTC"),
        "date_fixed": provenance.source_date_epoch() is not None,
        "spec_path": results.spec_path, "spec_sha256": results.spec_sha256,
        "spec_text": results.spec_text,
        "spec_commit": provenance.commit_text(prov, "spec"),
        "fqcheck_commit": provenance.commit_text(prov, "fqcheck"),
        "settings_line": _settings_line(results),
        "verdict": results.verdict.upper(), "verdict_css": results.verdict,
        "verdict_mark": summary.STATUS_MARK[results.verdict.upper()],
        "counts": _counts(results, rows), "confidence_pct": f"{100 * confidence:g}\u00a0%",
        "claim_items": items, "claim_rows": executive.merged_rows(items),
        "quality_warnings": executive.quality_warnings(results, items),
        "refly": executive.refly(results, items),
        "open_items": executive.open_items(results),
        "ident_heads": ident_heads, "cond_heads": cond_heads, "conditions": conditions,
        "conditions_table": conditions_table, "summary_table": summary_table,
        "cmp_summary_table": cmp_summary_table, "checks": rows,
        "response_checks": response_checks, "loes_tables": loes, "groups": groups,
        "charts": charts, "chart_notes": chart_notes, "comparisons": comparisons,
        "record_figures": record_figures,
        "findings": executive.merge_findings(
            (f.severity, f.code, f.subject, f.message) for f in results.findings),
        "findings_table": findings_table, "timing_table": timing_table,
        "timing": [_timing_row(t) for t in results.timing],
        "boundary_groups": bgroups, "boundaries_table": boundaries_table,
        "convention": mend(results.convention.describe()), "convention_obj": results.convention,
        "inputs": [{"path": f.path, "sha256": f.sha256} for f in results.inputs],
        "inputs_table": inputs_table, "versions": software_versions(results),
        "versions_table": versions_table,
        "css": Markup(template_text(STYLESHEET)),
    }
