"""Stage 5, compare: the comparisons between data sets."""

from __future__ import annotations

from fqcheck import compare, criteria
from fqcheck.compare.transparency import Side, Tolerances
from fqcheck.errors import SpecError
from fqcheck.pipeline.campaign import Campaign
from fqcheck.pipeline.checks import check


def compare_all(c: Campaign) -> tuple[compare.Comparison, ...]:
    return tuple(_compare(c, i) for i in range(len(c.spec.comparisons)))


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
