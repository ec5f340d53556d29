"""LOES parameter differences between two fits, judged at a stated confidence.

For each parameter the two fits share and at least one fitted freely, the difference
d = p_candidate - p_baseline has sigma^2 = se_b^2 + se_c^2 (independent fits; a fixed
parameter contributes nothing). All differences get simultaneous intervals d +/- c sigma
(c: Sidak over the parameters, :mod:`fqcheck.criteria.confidence`):

- with a tolerance (``param_rel`` x |baseline| or ``param_abs``): an equivalence test,
  pass when the interval lies inside +/- tolerance, fail when wholly outside it;
- without one: ``model_validation`` fails on a difference the interval shows to be
  nonzero ("the model does not reproduce it"); the other kinds report it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from fqcheck.compare.comparison import Component, ParamDifference
from fqcheck.criteria.confidence import (
    FAIL,
    INCONCLUSIVE,
    PASS,
    combine,
    interval_claims,
    more_data_text,
    sidak_multiplier,
)
from fqcheck.loes.result import FitResult

Allowance = Callable[[str, float], float | None]


def parameter_differences(baseline: FitResult, candidate: FitResult, confidence: float,
                          allowance: Allowance | None = None) -> tuple[ParamDifference, ...]:
    """The shared parameters' differences with simultaneous intervals and, where
    ``allowance(name, baseline_value)`` gives a tolerance, its equivalence outcome."""
    rows = []
    for name, pb in baseline.params.items():
        pc = candidate.params.get(name)
        if pc is None or (pb.fixed and pc.fixed):
            continue
        se = [p.stderr for p in (pb, pc) if not p.fixed]
        sigma = float(np.sqrt(np.sum(np.square(se)))) if se else math.nan
        rows.append((name, pb.value, pc.value, sigma))
    c = sidak_multiplier(confidence, max(len(rows), 1))
    tolerances = {name: (allowance(name, b) if allowance else None) for name, b, _, _ in rows}
    judged = [r for r in rows if tolerances[r[0]] is not None]
    claims = {cl.name: cl for cl in interval_claims(
        [r[0] for r in judged], [r[2] - r[1] for r in judged], [r[3] for r in judged],
        [float(tolerances[r[0]] or 0.0) for r in judged], confidence, n_intervals=len(rows))}
    out = []
    for name, b, cand, sigma in rows:
        half = c * sigma if math.isfinite(sigma) else math.nan
        diff = cand - b
        significant = bool(math.isfinite(half) and abs(diff) > half)
        cl = claims.get(name)
        out.append(ParamDifference(name, b, cand, diff, half, significant, sigma,
                                   tolerances[name], cl.outcome if cl else ""))
    return tuple(out)


def parameters_component(kind: str, diffs: Sequence[ParamDifference], confidence: float
                         ) -> Component | None:
    """The parameters' part of the claim (None when the fits share no free parameter)."""
    if not diffs:
        return None
    pct = f"{100 * confidence:g} %"
    toleranced = [d for d in diffs if d.tolerance is not None]
    parts = []
    for d in diffs:
        rel = f"{100 * d.difference / d.baseline:+.1f} %" if d.baseline else "-"
        ci = (f"{d.difference:+.4g} +/- {d.resolvable:.2g}" if math.isfinite(d.resolvable)
              else f"{d.difference:+.4g} (error not known)")
        tail = ""
        if d.tolerance is not None:
            tail = {PASS: f", within the +/-{d.tolerance:.3g} allowed",
                    FAIL: f", beyond the +/-{d.tolerance:.3g} allowed",
                    INCONCLUSIVE: f", not shown within the +/-{d.tolerance:.3g} allowed"
                    }[d.outcome]
        elif d.significant:
            tail = ", a difference the data show"
        parts.append(f"{d.name} {d.baseline:.4g} vs {d.candidate:.4g} ({rel}; {ci}{tail})")
    listing = "; ".join(parts)
    if toleranced:
        outcome = combine([d.outcome for d in toleranced])
        resolve = ""
        if outcome == INCONCLUSIVE:
            worst = max((d for d in toleranced if d.outcome == INCONCLUSIVE),
                        key=lambda d: _factor(d))
            more = more_data_text(_factor(worst))
            resolve = (f"{more}, for {worst.name}'s interval to fit inside its tolerance"
                       if more else f"{worst.name}'s estimate lies beyond its tolerance: "
                                    "more data would most likely show a difference")
        return Component("parameters", outcome,
                         f"Parameter differences at {pct} (simultaneous): {listing}.", resolve)
    shown = [d for d in diffs if d.significant]
    if kind == "model_validation":
        outcome = FAIL if shown else PASS
        verdict = (f"the model does not reproduce {', '.join(d.name for d in shown)}" if shown
                   else "no difference the data show")
        return Component("parameters", outcome,
                         f"Parameter differences at {pct} (simultaneous): {listing}; "
                         f"{verdict}.", decides=bool(shown))
    return Component("parameters", PASS if not shown else INCONCLUSIVE,
                     f"Parameter differences at {pct} (simultaneous, no tolerance set: "
                     f"reported only): {listing}.", decides=False)


def _factor(d: ParamDifference) -> float:
    """More data for the interval d +/- c sigma to fit inside the tolerance."""
    margin = (d.tolerance or 0.0) - abs(d.difference)
    if not (margin > 0 and math.isfinite(d.resolvable)):
        return math.inf
    return max(1.0, (d.resolvable / margin) ** 2)
