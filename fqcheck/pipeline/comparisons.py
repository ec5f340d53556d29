"""Stage 5, compare: the comparisons between data sets."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

from fqcheck import compare, criteria, freqresp, loes
from fqcheck.compare.transparency import Side, Tolerances
from fqcheck.errors import DataError
from fqcheck.pipeline.campaign import tell
from fqcheck.spec import Spec


def compare_all(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
                fits: Mapping[str, loes.FitResult], checks: tuple[criteria.Verdict, ...]
                ) -> tuple[compare.Comparison, ...]:
    """Every comparison of the spec, in order, with the verdicts of the checks stage."""
    out = []
    for i, cmp in enumerate(spec.comparisons):
        tell("compare", cmp.id, i, len(spec.comparisons))
        out.append(_compare(spec, responses, fits, checks, i))
    return tuple(out)


def _side(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
          fits: Mapping[str, loes.FitResult], checks: tuple[criteria.Verdict, ...], ref: str,
          with_checks: bool = True) -> Side:
    """A comparison side: the fit (all its responses) or the response ``ref``, with the
    verdicts of the checks that name it (for criteria side by side and chart overlays)."""
    mine = tuple(v for v, chk in zip(checks, spec.checks, strict=True)
                 if chk.subject == ref) if with_checks else ()
    if ref in fits:
        fit = fits[ref]
        return Side(ref, responses[fit.responses[0]], fit,
                    responses=tuple(responses[r] for r in fit.responses), checks=mine)
    return Side(ref, responses[ref], checks=mine)


def _compare(spec: Spec, responses: Mapping[str, freqresp.FrequencyResponse],
             fits: Mapping[str, loes.FitResult], checks: tuple[criteria.Verdict, ...],
             index: int) -> compare.Comparison:
    cmp = spec.comparisons[index]
    t = cmp.tolerances
    tol = Tolerances(band=t.band, required_band=t.required_band,
                     coherence_threshold=spec.settings.coherence_threshold,
                     require_muad=t.require_muad, spread_fraction=t.spread_fraction,
                     param_rel=t.param_rel, param_abs=t.param_abs,
                     criteria_rel=t.criteria_rel, allow_level_change=t.allow_level_change)
    def side(ref: str, with_checks: bool = True) -> Side:
        return _side(spec, responses, fits, checks, ref, with_checks)

    try:
        result = compare.compare(
            id=cmp.id, kind=cmp.kind, baseline=side(cmp.baseline),
            candidate=side(cmp.candidate),
            spread=[side(s, with_checks=False) for s in cmp.spread or ()],
            tolerances=tol, confidence=spec.settings.confidence)
    except DataError as err:  # units of different quantities: bad input, located
        key = f"comparisons[{index}].{err.key or 'candidate'}"
        raise spec.error(err.message, key, err.hint, DataError) from err
    return dataclasses.replace(result, required=True if cmp.required is None else cmp.required)
