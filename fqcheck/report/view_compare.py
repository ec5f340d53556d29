"""View of the comparisons: the claim and its verdict, the findings it rests on, the
parameter differences with units, one figure (the two sides overlaid beside their ratio
with the claim's confidence band) and the criteria points of the two sides."""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Mapping
from typing import Any

import numpy as np

from fqcheck.compare.comparison import Comparison
from fqcheck.criteria.verdict import Verdict
from fqcheck.loes.result import FitResult
from fqcheck.report import names, plots
from fqcheck.report.numbering import Counter, Figures, Numbered
from fqcheck.report.results import Results
from fqcheck.report.summary import STATUS_MARK
from fqcheck.report.view_checks import CRITERIA_CHARTS, WHISKERS
from fqcheck.report.view_fits import param_units
from fqcheck.report.words import brief, mend, sentence

MUAD_NOTE_START = "The MUAD envelopes were defined"


def key_reason(c: Comparison) -> str:
    """The finding a comparison's verdict rests on: the first deciding part with the
    comparison's outcome (for a pass, the first deciding part)."""
    for p in c.components:
        if p.decides and p.outcome == c.verdict:
            return p.summary or p.sentence
    for r in c.reasons:
        if not r.startswith("Claim:"):
            return r
    return c.reasons[0] if c.reasons else ""


def _band(c: Comparison) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    if c.claim_band is None or c.claim_omega is None:
        return None
    b = c.claim_band
    return (np.asarray(c.claim_omega), np.asarray(b.gain_low_db), np.asarray(b.gain_high_db),
            np.asarray(b.phase_half_deg))


def _coherence_min(*fits: FitResult | None) -> float:
    """The coherence threshold of the sides' fits (0.6 for two responses)."""
    return max([f.coherence_threshold for f in fits if f is not None] or [0.6])


def comparison_view(c: Comparison, i: int, results: Results, figures: Figures,
                    tables: Counter, envelopes: plots.Envelopes | None,
                    labels: Mapping[str, str]) -> dict[str, Any]:
    from fqcheck.report import compare_plots

    def side(name: str) -> tuple[Any, FitResult | None]:
        fit = results.fits.get(name)
        rid = fit.responses[0] if fit is not None and fit.responses else name
        return results.responses.get(rid), fit

    (b_fr, b_fit), (c_fr, c_fit) = side(c.baseline), side(c.candidate)
    pct = f"{100 * c.confidence:g} %"
    figure = figures.add(
        f"Comparison {c.id}. Left: {c.baseline} (baseline, solid, ○) and {c.candidate} "
        "(candidate, dashed, □), each side's LOES dotted where it is a fit; the compared band "
        "shaded, points of low coherence ×. Right: candidate/baseline gain ratio and phase "
        f"difference Δφ on the common coherent grid with the {pct} simultaneous confidence band "
        "the claim was tested on (shaded)"
        + (" and the MUAD envelopes (dash-dot)." if envelopes is not None else "."),
        functools.partial(compare_plots.comparison_figure, c, b_fr, c_fr, b_fit, c_fit,
                          envelopes, _band(c), _coherence_min(b_fit, c_fit)))
    # the parameter differences that only report (no tolerance) are the table below
    reported_only = {p.sentence for p in c.components
                     if p.name == "parameters" and not p.decides and c.param_differences}
    reasons = [sentence(mend(r)) for r in c.reasons
               if not r.startswith("Claim:") and not r.startswith(MUAD_NOTE_START)
               and r not in reported_only]
    claim = next((r for r in c.reasons if r.startswith("Claim:")), "")
    diffs = []
    for d in c.param_differences:
        fit = c_fit or b_fit
        units = param_units(fit, d.name, results) if fit is not None and d.name in \
            fit.params else names.quantity_info(d.name)[1]
        diff, pm = names.value_pm(d.difference, d.resolvable)
        diffs.append({
            "name": names.symbol(d.name), "units": units,
            "baseline": names.fixed(d.baseline, ("sig", 4)),
            "candidate": names.fixed(d.candidate, ("sig", 4)),
            "difference": diff, "resolvable": pm,
            "significant": "yes" if d.significant else "no",
            "tolerance": "–" if d.tolerance is None else names.fixed(d.tolerance, ("sig", 3)),
            "outcome": d.outcome or "reported"})
    return {
        "criteria_overlays": criteria_overlays(c, results, figures, labels),
        "id": c.id, "anchor": f"cmp-{i}", "kind": c.kind.replace("_", " "),
        "baseline": c.baseline, "candidate": c.candidate, "verdict": c.verdict.upper(),
        "css": c.verdict, "required_item": c.required, "claim": sentence(mend(claim)),
        "reasons": reasons, "resolve": sentence(brief(c.resolve)) if c.resolve else "",
        "key_reason": sentence(brief(key_reason(c))),
        "mark": STATUS_MARK[c.verdict.upper()],
        "inside_muad": {True: "shown inside", False: "not shown inside",
                        None: "not assessed against"}[c.inside_muad],
        "figure": figure,
        "table": tables.next(f"Parameter differences, {c.id} (candidate − baseline)")
        if diffs else None,
        "diffs": diffs,
    }


def criteria_overlays(c: Comparison, results: Results, figures: Figures,
                      labels: Mapping[str, str]) -> list[Numbered]:
    """The criteria charts of the checks on the two sides of a comparison, each point
    labelled with its role, subject and data set (``Comparison.details["overlay"]``)."""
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
                    label = f"{role}: {labels.get(v.id) or side.get('id', check_id)}"
                    points.append(dataclasses.replace(v, details={**v.details, "label": label}))
        make = getattr(criteria_charts, fn_name, None)
        if len(points) < 2 or not callable(make):
            continue
        out.append(figures.add(f"Comparison {c.id}, baseline against candidate. {caption} "
                               f"{WHISKERS}", functools.partial(make, points), optional=True))
    return out
