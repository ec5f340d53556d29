"""View of the checks: one compact block each, boundaries by reference to Appendix A.

A check reads as one line of key numbers with their uncertainty, the Level or outcome
and the margin, then the reason, what would resolve it, every value with its symbol and
units, and the Appendix A entries of the boundaries it used (``A3–A6``). Every boundary
is printed once, in Appendix A (``boundary_index``), grouped by boundary set with the set's
document and edition.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.report import names, summary
from fqcheck.report.numbering import Figures, Numbered
from fqcheck.report.results import Results
from fqcheck.report.summary import level_text, status_of
from fqcheck.report.words import mend, sentence

BoundaryKey = tuple[str, str, str]


def _key(b: BoundaryRef) -> BoundaryKey:
    return (b.set, b.name, summary.boundary_value_full(b))


def boundary_index(refs: Iterable[BoundaryRef]) -> tuple[list[dict[str, Any]],
                                                          dict[BoundaryKey, int]]:
    """Appendix A: the boundaries once each, grouped by set, numbered A1, A2, ... in order;
    and the number of each boundary by (set, name, value)."""
    groups: dict[str, dict[str, Any]] = {}
    index: dict[BoundaryKey, int] = {}
    n = 0
    for b in refs:
        key = _key(b)
        if key in index:
            continue
        n += 1
        index[key] = n
        g = groups.setdefault(b.set, {"set": b.set, "document": "", "rows": []})
        if b.document and not g["document"]:
            g["document"] = b.document + (f" ({b.edition})" if b.edition else "")
        row = summary.boundary_row(b, full=True)
        row["value"] = mend(row["value"])
        row["no"] = f"A{n}"
        row["anchor"] = f"bnd-{n}"
        row["name"] = row["name"].replace("_", "_\u200b")  # break after underscores only
        row["ref"] = b.ref
        row["alternatives"] = "; ".join(
            f"{a.variant}: {summary.boundary_value_full(a)} ({a.source}, {a.confidence})"
            for a in b.alternatives)
        g["rows"].append(row)
    return list(groups.values()), index


def _runs(numbers: Sequence[int]) -> list[tuple[int, int]]:
    out: list[tuple[int, int]] = []
    for n in sorted(set(numbers)):
        if out and n == out[-1][1] + 1:
            out[-1] = (out[-1][0], n)
        else:
            out.append((n, n))
    return out


def boundary_refs(v: Verdict, index: Mapping[BoundaryKey, int]) -> list[dict[str, str]]:
    """The Appendix A entries ``v`` used, consecutive ones as a range: A3–A6."""
    numbers = [index[_key(b)] for b in v.boundaries if _key(b) in index]
    return [{"text": f"A{a}" if a == b else f"A{a}–A{b}", "anchor": f"bnd-{a}"}
            for a, b in _runs(numbers)]


def _stderrs(v: Verdict) -> Mapping[str, float]:
    se = v.details.get("value_stderrs") or v.details.get("stderrs") or {}
    return se if isinstance(se, Mapping) else {}


def key_line(v: Verdict, envelopes: Callable[[np.ndarray], Mapping[str, np.ndarray]] | None,
             both: bool = False) -> str:
    """The one or two numbers that summarise ``v``, with units and, where known, their
    standard error: ``τ_e = 0.0797 ± 0.0012 s``."""
    if not v.evaluated:
        return ""
    if v.criterion == "muad":
        return mend(summary.muad_key_numbers(v, envelopes, both))
    keys = [n for n in summary.KEY_VALUES.get(v.criterion, ()) if n in v.values]
    if not keys:
        keys = [n for n, x in v.values.items() if isinstance(x, int | float)][:2]
    se = _stderrs(v)
    parts = []
    for n in keys:
        x = float(v.values[n])
        s = se.get(n)
        units = names.quantity_info(n)[1]
        if s is not None and math.isfinite(float(s)) and float(s) > 0:
            val, err = names.value_pm(x, float(s))
            parts.append(f"{names.symbol(n)} = {val} ± {err}" + (f" {units}" if units else ""))
        else:
            parts.append(names.statement(n, x))
    return ", ".join(parts)


def values_line(v: Verdict) -> str:
    """Every value of ``v`` with its symbol and units."""
    if v.criterion == "muad":
        text = summary.values_text(v)
        if not text.startswith("worst_"):
            return mend(text)
    return ", ".join(names.statement(n, x) for n, x in v.values.items()
                     if isinstance(x, int | float) and not isinstance(x, bool))


def margin_text(v: Verdict) -> str:
    """"0.258 in ζ_sp" / "1.28 dB in gain mismatch": the margin to the nearest boundary
    on the estimate, in the quantity it is measured in."""
    if v.margin is None or not math.isfinite(v.margin):
        return ""
    per = v.details.get("margins")
    if isinstance(per, Mapping) and len(per) > 1:  # a region: the move along each axis
        parts = [f"{names.with_units(q, m)} in {names.symbol(q)}" for q, m in per.items()
                 if isinstance(m, int | float) and math.isfinite(m)]
        if len(parts) > 1:
            return " or ".join(parts) + " (moving one value at a time)"
    m = re.fullmatch(r"\s*(.*?)\s*\((.*)\)\s*", v.margin_units or "")
    units, what = (m.group(1), m.group(2)) if m else (v.margin_units, "")
    units = "" if units in ("-", "–") else units
    what_name = what.strip()
    rule = names.quantity_info(what_name)[2] if what_name in names.QUANTITIES else ("sig", 3)
    text = names.fixed(v.margin, rule) + (f" {units}" if units else "")
    return text + (f" in {mend(what_name)}" if what_name else "")


def level_line(v: Verdict) -> str:
    """"Level 1 (95 %: Levels 1–2); Level 1 required"."""
    if v.level is None:
        return ""
    text = level_text(v.level)
    if v.level_range is not None and v.confidence:
        lo, hi = v.level_range
        span = f"Level {lo}" if lo == hi else f"Levels {lo}–{hi}"
        if hi >= 4:
            span = span.replace(f"{hi}", "worse than 3") if lo != hi else "worse than Level 3"
        text += f" ({100 * v.confidence:g} %: {span})"
    if v.required_level:
        text += f"; {level_text(v.required_level)} required"
    return text


def check_row(i: int, v: Verdict, envelopes: Callable[[np.ndarray], Any] | None,
              index: Mapping[BoundaryKey, int]) -> dict[str, Any]:
    status = status_of(v)
    cat = str(v.details.get("category", ""))
    if not v.evaluated:
        why = v.reason or "the check could not be computed"
    else:
        why = v.outcome_reason or v.reason or (
            "within the boundary" if v.passed else "outside the boundary")
    reason = mend(v.reason, cat) if v.reason and v.reason != why else ""
    if re.match(r"Level \d \(required: Level \d\)\.?$", v.reason or ""):
        reason = ""  # the Level line says it
    level = level_line(v)
    if v.level is not None and v.outcome_reason and "Level" in v.outcome_reason:
        level = ""  # the outcome's reason states the Levels
    n_unverified = sum(1 for b in v.boundaries if b.unverified)
    return {
        "no": i, "id": v.id, "anchor": f"check-{i}", "criterion": v.criterion,
        "title": summary.criterion_title(v.criterion),
        "short_title": summary.criterion_title(v.criterion, short=True),
        "subject": v.subject, "subject_kind": v.subject_kind, "subject_anchor": "",
        "key": key_line(v, envelopes), "key_full": key_line(v, envelopes, both=True),
        "values_text": values_line(v), "level": level,
        "level_cell": summary.level_cell(v), "status": status,
        "mark": summary.STATUS_MARK[status], "css": status.lower().replace(" ", "-"),
        "required_item": v.required, "why": sentence(mend(why, cat)),
        "resolve": sentence(mend(v.resolve, cat)) if v.resolve and v.evaluated else "",
        "reason": sentence(reason) if reason else "", "margin": margin_text(v),
        "refs": boundary_refs(v, index), "n_unverified": n_unverified,
        "alternatives": [
            f"{a.boundary} read as {a.variant} ({summary.boundary_value_full(_alt_ref(a))}, "
            f"{a.source}) would give " + (level_text(a.level) if a.level is not None else
                                          ("a pass" if a.passed else "a fail"))
            for a in v.alternatives],
    }


def _alt_ref(a: Any) -> BoundaryRef:
    return BoundaryRef(set="", name=a.boundary, value=a.value, source=a.source,
                       confidence=a.confidence)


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

WHISKERS = ("Whiskers: the value's range over the simultaneous confidence band of the "
            "response, or ± z σ (marginal, at the stated confidence) of a LOES-based value.")


def criteria_chart_views(results: Results, figures: Figures,
                         labels: Mapping[str, str]) -> list[tuple[str, Numbered]]:
    """The charts of the evaluated checks, points labelled with their subject and data set
    (``labels``: check id -> label); a chart that fails to draw is dropped and named."""
    import dataclasses

    try:
        from fqcheck.report import criteria_charts
    except ImportError:
        return []
    out: list[tuple[str, Numbered]] = []
    for criterion, fn_name, caption in CRITERIA_CHARTS:
        verdicts = [dataclasses.replace(v, details={**v.details, "label": labels.get(v.id, "")
                                                    or v.details.get("label") or v.subject})
                    for v in results.checks if v.criterion == criterion and v.evaluated]
        make = getattr(criteria_charts, fn_name, None)
        if not verdicts or not callable(make):
            continue
        draw = functools.partial(make, verdicts)
        out.append((criterion, figures.add(f"{caption} {WHISKERS}", draw, optional=True)))
    return out
