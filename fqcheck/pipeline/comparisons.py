"""Stage 5, compare: the comparisons between data sets."""

from __future__ import annotations

import dataclasses

from fqcheck import compare, criteria
from fqcheck.compare.transparency import Side, Tolerances
from fqcheck.pipeline.campaign import Campaign
from fqcheck.pipeline.checks import check


def compare_all(c: Campaign) -> tuple[compare.Comparison, ...]:
    out = []
    for i, cmp in enumerate(c.spec.comparisons):
        c.progress("compare", cmp.id, i, len(c.spec.comparisons))
        out.append(_compare(c, i))
    return tuple(out)


def _side(c: Campaign, ref: str, with_checks: bool = True) -> Side:
    """A comparison side: the fit (all its responses) or the response ``ref``, with the
    verdicts of the checks that name it (for criteria side by side and chart overlays)."""
    checks = _checks_of(c, ref) if with_checks else ()
    if ref in c.fits:
        fit = c.fits[ref]
        return Side(ref, c.responses[fit.responses[0]], fit,
                    responses=tuple(c.responses[r] for r in fit.responses), checks=checks)
    return Side(ref, c.responses[ref], checks=checks)


def _checks_of(c: Campaign, ref: str) -> tuple[criteria.Verdict, ...]:
    """The verdicts of the checks on ``ref`` (re-evaluated: deterministic and cheap)."""
    return tuple(check(c, i) for i, chk in enumerate(c.spec.checks) if chk.subject == ref)


def _compare(c: Campaign, index: int) -> compare.Comparison:
    spec = c.spec
    cmp = spec.comparisons[index]
    t = cmp.tolerances
    tol = Tolerances(band=t.band, required_band=t.required_band,
                     coherence_threshold=spec.settings.coherence_threshold,
                     require_muad=t.require_muad, spread_fraction=t.spread_fraction,
                     param_rel=t.param_rel, param_abs=t.param_abs,
                     criteria_rel=t.criteria_rel, allow_level_change=t.allow_level_change)
    result = compare.compare(
        id=cmp.id, kind=cmp.kind, baseline=_side(c, cmp.baseline),
        candidate=_side(c, cmp.candidate),
        spread=[_side(c, s, with_checks=False) for s in cmp.spread or ()],
        tolerances=tol, confidence=spec.settings.confidence)
    return dataclasses.replace(result, required=True if cmp.required is None else cmp.required)
