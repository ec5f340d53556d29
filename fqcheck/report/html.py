"""Results -> stand-alone HTML report (jinja2, autoescape on, StrictUndefined).

The view model is built here, in Python, so figure and table numbers are fixed
before the template runs and the text can refer to them ("Figure 3"). Every
string from the spec or the data reaches the page escaped; only the SVG that
``plots`` generated and the packaged CSS are inserted as markup.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from datetime import UTC, date, datetime
from importlib import resources
from pathlib import Path
from typing import Any

import jinja2
from markupsafe import Markup

from fqcheck import __version__
from fqcheck.compare.comparison import Comparison
from fqcheck.criteria.verdict import BEYOND_LEVEL_3, Verdict
from fqcheck.errors import ReportError
from fqcheck.loes.result import FitResult
from fqcheck.report import plots
from fqcheck.report.json_out import all_boundaries, jsonable, muad_inside
from fqcheck.report.results import Results
from fqcheck.report.versions import software_versions

TEMPLATE = "report.html.j2"
STYLESHEET = "report.css"
FALLBACK_EPOCH = datetime(1980, 1, 1, tzinfo=UTC)  # the ZIP/"reproducible builds" epoch


# --- templates -------------------------------------------------------------------------


def template_text(name: str) -> str:
    """A packaged template resource (``fqcheck._templates``; the source tree's
    ``templates/`` when running from a checkout that is not installed)."""
    try:
        return resources.files("fqcheck._templates").joinpath(name).read_text("utf-8")
    except (ModuleNotFoundError, FileNotFoundError):
        pass
    local = Path(__file__).resolve().parents[2] / "templates" / name
    try:
        return local.read_text("utf-8")
    except OSError as exc:
        raise ReportError(f"report template {name!r} not found", key="templates") from exc


def environment() -> jinja2.Environment:
    """Autoescape for every template, undefined names are errors."""
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(template_text),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["num"] = fmt
    return env


# --- formatting ------------------------------------------------------------------------


def fmt(x: object, sig: int = 4) -> str:
    """A number for a table: ``sig`` significant digits, "–" for None/NaN, ±inf spelled out."""
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    try:
        v = float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(v):
        return "–"
    if math.isinf(v):
        return "∞" if v > 0 else "−∞"
    if v == 0:
        return "0"
    if 1e-4 <= abs(v) < 1e6:
        digits = max(sig - 1 - math.floor(math.log10(abs(v))), 0)
        s = f"{round(v, digits):.{digits}f}"
    else:
        s = f"{v:.{sig - 1}e}"
    return s.replace("-", "−")


def fmt_value(value: object) -> str:
    """A boundary value (number, range, polygon, text) in one line."""
    v = jsonable(value)
    if isinstance(v, list):
        return "[" + ", ".join(fmt_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return ", ".join(f"{k}: {fmt_value(x)}" for k, x in v.items())
    return fmt(v) if isinstance(v, int | float) else str(v)


def level_text(level: int | None) -> str:
    if level is None:
        return "–"
    return "worse than Level 3" if level >= BEYOND_LEVEL_3 else f"Level {level}"


def status_of(v: Verdict) -> str:
    if not v.evaluated:
        return "NOT EVALUATED"
    return "PASS" if v.passed else "FAIL"


def document_datetime(results: Results) -> datetime:
    """The date stamped into the report's metadata: ``SOURCE_DATE_EPOCH`` when set
    (reproducible-builds convention), else the data date, else 1980-01-01 UTC."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if epoch:
        try:
            return datetime.fromtimestamp(int(epoch), tz=UTC)
        except (ValueError, OverflowError, OSError) as exc:
            raise ReportError(
                f"SOURCE_DATE_EPOCH={epoch!r} is not a Unix time", key="SOURCE_DATE_EPOCH"
            ) from exc
    try:
        d = date.fromisoformat(results.data_date.strip()[:10])
        return datetime(d.year, d.month, d.day, tzinfo=UTC)
    except ValueError:
        return FALLBACK_EPOCH


# --- numbering -------------------------------------------------------------------------


@dataclass
class Numbered:
    kind: str  # "Figure" or "Table"
    number: int
    anchor: str
    caption: str
    src: str = ""  # data: URI of the SVG

    @property
    def ref(self) -> str:
        return f"{self.kind} {self.number}"


class Counter:
    def __init__(self, kind: str, prefix: str) -> None:
        self.kind, self.prefix, self.n = kind, prefix, 0

    def next(self, caption: str) -> Numbered:
        self.n += 1
        return Numbered(self.kind, self.n, f"{self.prefix}{self.n}", caption)


def _figure(counter: Counter, caption: str, make: Callable[[], Any]) -> Numbered:
    item = counter.next(caption)
    fig = make()
    item.src = plots.to_data_uri(plots.to_svg(fig, item.anchor))
    return item


# --- view model ------------------------------------------------------------------------


def _values_text(values: Mapping[str, float]) -> str:
    return ", ".join(f"{k} = {fmt(v)}" for k, v in values.items())


def _check_row(i: int, v: Verdict) -> dict[str, Any]:
    status = status_of(v)
    if not v.evaluated:
        why = v.reason or "the check could not be computed"
    elif v.level is not None:
        req = f"; {level_text(v.required_level)} required" if v.required_level else ""
        unc = " (Level uncertain within the fit's standard errors)" if v.level_uncertain else ""
        why = f"{level_text(v.level)}{req}{unc}"
    else:
        why = v.reason or ("within the boundary" if v.passed else "outside the boundary")
    margin = "" if v.margin is None else f"{fmt(v.margin)} {v.margin_units}".strip()
    return {
        "no": i,
        "id": v.id,
        "anchor": f"check-{i}",
        "criterion": v.criterion,
        "subject": v.subject,
        "subject_kind": v.subject_kind,
        "values_text": _values_text(v.values),
        "level": level_text(v.level),
        "required": level_text(v.required_level),
        "status": status,
        "css": status.lower().replace(" ", "-"),
        "why": why,
        "reason": v.reason,
        "margin": margin,
        "boundaries": [
            {"name": f"{b.set}: {b.name}", "value": fmt_value(b.value), "units": b.units,
             "source": b.source, "confidence": b.confidence, "note": b.note}
            for b in v.boundaries
        ],
    }


def _param_rows(fit: FitResult) -> list[dict[str, str]]:
    rows = []
    for name, p in fit.params.items():
        if p.fixed:
            status = "fixed"
        elif p.at_bound:
            status = "at bound"
        else:
            status = "free"
        bounds = "–" if p.fixed else f"{fmt(p.min)} … {fmt(p.max)}"
        rows.append({
            "name": name,
            "value": fmt(p.value) + (" (fixed)" if p.fixed else ""),
            "units": p.units,
            "stderr": "–" if p.fixed else fmt(p.stderr, 2),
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
        units = {n: p.units for f in fits for n, p in f.params.items() if p.units}
        rows = []
        for f in fits:
            cells = []
            for n in names:
                p = f.params.get(n)
                cells.append("" if p is None else fmt(p.value) + (" (fixed)" if p.fixed else "")
                             + (" (at bound)" if p.at_bound else ""))
            rows.append({"fit": f.name, "anchor": f"fit-{_slug(f.name)}", "cells": cells,
                         "cost": fmt(f.cost, 3), "rating": f.rating})
        heads = [n + (f", {units[n]}" if n in units else "") for n in names]
        out.append({"table": tables.next(f"LOES results, form {form}"), "heads": heads,
                    "rows": rows, "form": form})
    return out


def _slug(s: str) -> str:
    """An HTML id fragment: ASCII alphanumerics kept, everything else hex-escaped."""
    return "".join(c if c.isascii() and c.isalnum() else f"_{ord(c):x}" for c in s)


def _fit_view(
    fit: FitResult, results: Results, figures: Counter, tables: Counter,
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
        "message": fit.message,
        "n_starts": fit.n_starts,
        "n_best_basin": fit.n_best_basin,
        "ill_posed": fit.ill_posed,
        "warnings": list(fit.warnings),
        "per_response": [{"response": r.response, "cost": fmt(r.cost, 3)}
                         for r in fit.per_response],
        "params": _param_rows(fit),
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
        ] if fit.correlation.shape == (len(fit.correlation_names),) * 2 else [],
    }


def _comparison_view(
    c: Comparison, i: int, results: Results, figures: Counter, tables: Counter,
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
        "id": c.id,
        "anchor": f"cmp-{i}",
        "kind": c.kind.replace("_", " "),
        "baseline": c.baseline,
        "candidate": c.candidate,
        "verdict": c.verdict.upper(),
        "css": "pass" if c.verdict == "pass" else "fail",
        "reasons": list(c.reasons),
        "inside_muad": {True: "inside", False: "outside", None: "not assessed"}[c.inside_muad],
        "overlay": overlay,
        "ratio": ratio,
        "table": tables.next(f"Parameter differences, {c.id}") if c.param_differences else None,
        "diffs": [
            {"name": d.name, "baseline": fmt(d.baseline), "candidate": fmt(d.candidate),
             "difference": fmt(d.difference, 3), "resolvable": fmt(d.resolvable, 2),
             "significant": "yes" if d.significant else "no"}
            for d in c.param_differences
        ],
    }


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


def _criteria_chart_views(results: Results, figures: Counter) -> tuple[list[Numbered], list[str]]:
    """The charts ``fqcheck.report.criteria_charts`` draws for the evaluated checks, and a
    sentence for each chart that could not be drawn (the report is still written)."""
    try:
        from fqcheck.report import criteria_charts
    except ImportError:
        return [], []
    out: list[Numbered] = []
    notes: list[str] = []
    for criterion, fn_name, caption in CRITERIA_CHARTS:
        verdicts = [v for v in results.checks if v.criterion == criterion and v.evaluated]
        make = getattr(criteria_charts, fn_name, None)
        if not verdicts or not callable(make):
            continue
        try:
            fig = make(verdicts)
        except (KeyError, ValueError, TypeError, IndexError) as exc:
            notes.append(f"The {criterion} chart could not be drawn: {exc!r}.")
            continue
        item = figures.next(caption)
        item.src = plots.to_data_uri(plots.to_svg(fig, item.anchor))
        out.append(item)
    return out, notes


def view_model(results: Results, envelopes: plots.Envelopes | None = None) -> dict[str, Any]:
    """Everything the template shows, numbered, as plain values."""
    env_fn = envelopes if envelopes is not None else plots.default_envelopes()
    figures, tables = Counter("Figure", "fig"), Counter("Table", "tab")
    rows = [_check_row(i, v) for i, v in enumerate(results.checks, 1)]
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
    charts, chart_notes = _criteria_chart_views(results, figures)
    comparisons = [_comparison_view(c, i, results, figures, tables, env_fn)
                   for i, c in enumerate(results.comparisons, 1)]
    boundaries_table = tables.next("Every boundary used, with its source and confidence")
    inputs_table = tables.next("Input files")
    versions_table = tables.next("Software versions")

    n_pass = sum(r["status"] == "PASS" for r in rows)
    n_fail = sum(r["status"] == "FAIL" for r in rows)
    n_ne = sum(r["status"] == "NOT EVALUATED" for r in rows)
    c_pass = sum(c.verdict == "pass" for c in results.comparisons)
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
        "counts": {"checks": len(rows), "pass": n_pass, "fail": n_fail, "not_evaluated": n_ne,
                   "comparisons": len(results.comparisons), "cmp_pass": c_pass,
                   "cmp_fail": len(results.comparisons) - c_pass, "fits": len(results.fits)},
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
        "boundaries": [
            {"set": b.set, "name": b.name, "value": fmt_value(b.value), "units": b.units,
             "source": b.source, "confidence": b.confidence, "note": b.note}
            for b in all_boundaries(results)
        ],
        "boundaries_table": boundaries_table,
        "convention": results.convention.describe(),
        "convention_obj": results.convention,
        "inputs": [{"path": f.path, "sha256": f.sha256} for f in results.inputs],
        "inputs_table": inputs_table,
        "versions": software_versions(results),
        "versions_table": versions_table,
        "css": Markup(template_text(STYLESHEET)),
    }


def render_html(results: Results, envelopes: plots.Envelopes | None = None) -> str:
    """The stand-alone report: one HTML file, CSS and SVG figures inline, no external link."""
    try:
        template = environment().get_template(TEMPLATE)
        return template.render(**view_model(results, envelopes))
    except jinja2.TemplateError as exc:
        raise ReportError(f"report template failed: {exc}", key=TEMPLATE) from exc
