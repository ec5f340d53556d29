"""Criteria points side by side: the checks of the baseline next to those of the candidate.

For each criterion evaluated on both sides the shared numeric values are paired, with
the difference and what the data can resolve (the half-width of its simultaneous
confidence interval, c sigma). The
uncertainty of a value is known when it is a LOES parameter (its stderr) or one of the
products of parameters below (first-order propagation of the fits' stderrs,
sigma_rel^2 = sum (p_i sigma_i / x_i)^2 for x = prod x_i^p_i):

    cap = omega_sp^2 / (n/alpha),  n/alpha = (V/g) (1/T_theta2)    (MIL-STD-1797A)
    n_alpha = (V/g) (1/T_theta2)                                    (V exact)
    omega_sp_T_theta2 = omega_sp / (1/T_theta2)

otherwise it is reported as not known (NaN).

"No criterion Level changes" is judged on each side's Level range over its confidence
region (``Verdict.level_range``): shown when both ranges are the same single Level, shown
false when the ranges do not overlap, inconclusive otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from fqcheck.compare.comparison import Component
from fqcheck.criteria.assess import level_range_text
from fqcheck.criteria.confidence import (
    FAIL,
    INCONCLUSIVE,
    PASS,
    combine,
    interval_claims,
    sidak_multiplier,
)
from fqcheck.criteria.verdict import Verdict
from fqcheck.loes.result import FitResult

# value name -> {LOES parameter: power}
DERIVED = {
    "cap": {"omega_sp": 2.0, "inv_T_theta2": -1.0},
    "n_alpha": {"inv_T_theta2": 1.0},
    "omega_sp_T_theta2": {"omega_sp": 1.0, "inv_T_theta2": -1.0},
}
# criteria that judge a LOES fit's quality, not the aircraft: reported, never in the claim
FIT_QUALITY = {"muad"}
SKIP_VALUES = {"n_points", "n_outside", "band_low", "band_high", "omega_min", "omega_max",
               "gain_limited"}  # bookkeeping, not criterion points


@dataclass(frozen=True)
class ValueDifference:
    name: str
    baseline: float
    candidate: float
    difference: float
    resolvable: float  # c sigma of the difference (simultaneous); NaN when not known
    significant: bool | None  # None when the uncertainty is not known
    sigma: float = math.nan

    @property
    def relative(self) -> float:
        return self.difference / abs(self.baseline) if self.baseline else math.inf


@dataclass(frozen=True)
class CriterionDifference:
    criterion: str
    baseline_check: str
    candidate_check: str
    values: tuple[ValueDifference, ...]
    baseline_level: int | None
    candidate_level: int | None
    baseline_pass: bool
    candidate_pass: bool
    baseline_range: tuple[int, int] | None = None  # Level range over the confidence region
    candidate_range: tuple[int, int] | None = None
    baseline_outcome: str = ""
    candidate_outcome: str = ""

    def level_claim(self) -> str:
        """Is the Level unchanged? pass / fail / inconclusive (see the module docstring)."""
        if self.baseline_level is None and self.candidate_level is None:
            pair = {self.baseline_outcome, self.candidate_outcome}
            if pair <= {PASS, FAIL} and len(pair) == 1:
                return PASS
            if pair == {PASS, FAIL}:
                return FAIL
            return INCONCLUSIVE
        a, b = self.baseline_range, self.candidate_range
        if a is None or b is None:
            return INCONCLUSIVE
        if a[0] == a[1] == b[0] == b[1]:
            return PASS
        if a[1] < b[0] or b[1] < a[0]:
            return FAIL
        return INCONCLUSIVE

    @property
    def level_changed(self) -> bool:
        return self.baseline_level != self.candidate_level

    @property
    def moved(self) -> tuple[ValueDifference, ...]:
        """The values that moved by more than the data resolve."""
        return tuple(v for v in self.values if v.significant)

    def as_dict(self) -> dict[str, object]:
        return {
            "criterion": self.criterion,
            "baseline_check": self.baseline_check,
            "candidate_check": self.candidate_check,
            "baseline_level": self.baseline_level,
            "candidate_level": self.candidate_level,
            "level_changed": self.level_changed,
            "baseline_pass": self.baseline_pass,
            "candidate_pass": self.candidate_pass,
            "baseline_level_range": list(self.baseline_range) if self.baseline_range else None,
            "candidate_level_range": (list(self.candidate_range) if self.candidate_range
                                      else None),
            "level_claim": self.level_claim(),
            "values": [
                {"name": v.name, "baseline": v.baseline, "candidate": v.candidate,
                 "difference": v.difference, "resolvable": v.resolvable,
                 "significant": v.significant}
                for v in self.values
            ],
        }


def _sigma(fit: FitResult | None, name: str, value: float, verdict: Verdict | None = None
           ) -> float:
    """1-sigma of a criterion value: the verdict's own (``details['value_stderrs']``: a
    criterion of a frequency response, from its confidence band) or propagated from the
    fit's stderrs (NaN when not known)."""
    own = verdict.details.get("value_stderrs") if verdict is not None else None
    if fit is None and isinstance(own, Mapping) and name in own:
        s = float(own[name])
        return s if math.isfinite(s) else math.nan
    if fit is None:
        return math.nan
    if name in fit.params:
        p = fit.params[name]
        return 0.0 if p.fixed else p.stderr
    terms = DERIVED.get(name)
    if terms is None or any(t not in fit.params for t in terms):
        return math.nan
    rel2 = 0.0
    for t, power in terms.items():
        p = fit.params[t]
        if p.fixed:
            continue
        if not (math.isfinite(p.stderr) and p.value):
            return math.nan
        rel2 += (power * p.stderr / p.value) ** 2
    return abs(value) * math.sqrt(rel2)


def criteria_differences(
    baseline_checks: Sequence[Verdict],
    candidate_checks: Sequence[Verdict],
    baseline_fit: FitResult | None = None,
    candidate_fit: FitResult | None = None,
    confidence: float = 0.95,
) -> tuple[CriterionDifference, ...]:
    """Pair the evaluated checks of the two sides by criterion (first of each kind); the
    value intervals are simultaneous over every value of every pair."""
    cand: dict[str, Verdict] = {}
    for v in candidate_checks:
        if v.evaluated:
            cand.setdefault(v.criterion, v)
    pairs: list[tuple[Verdict, Verdict, list[tuple[str, float, float, float]]]] = []
    seen: set[str] = set()
    for b in baseline_checks:
        c = cand.get(b.criterion)
        if c is None or not b.evaluated or b.criterion in seen:
            continue
        seen.add(b.criterion)
        rows = []
        pass_fail_only = b.level is None and c.level is None  # e.g. MUAD: excursions are noise
        for name, xb in ({} if pass_fail_only else b.values).items():
            xc = c.values.get(name)
            if name in SKIP_VALUES or name.endswith("_omega") or xc is None:
                continue
            if not (math.isfinite(xb) and math.isfinite(xc)) or (xb == 0 and xc == 0):
                continue
            sb = _sigma(baseline_fit, name, xb, b)
            sc = _sigma(candidate_fit, name, xc, c)
            rows.append((name, xb, xc, math.hypot(sb, sc)))
        pairs.append((b, c, rows))
    n_values = sum(len(rows) for _, _, rows in pairs)
    mult = sidak_multiplier(confidence, max(n_values, 1))
    out: list[CriterionDifference] = []
    for b, c, rows in pairs:
        values = []
        for name, xb, xc, sigma in rows:
            res = mult * sigma
            sig = None if not math.isfinite(res) else abs(xc - xb) > res
            values.append(ValueDifference(name, xb, xc, xc - xb, res, sig, sigma))
        out.append(CriterionDifference(b.criterion, b.id, c.id, tuple(values), b.level,
                                       c.level, b.passed, c.passed, b.level_range,
                                       c.level_range, b.outcome, c.outcome))
    return tuple(out)


def criteria_component(d: CriterionDifference, baseline: str, candidate: str,
                       allow_level_change: bool, criteria_rel: float | None,
                       confidence: float, n_values: int) -> Component:
    """The part of a comparison's claim that this criterion carries: its Level does not
    change (unless ``allow_level_change``) and, with ``criteria_rel``, no value moves by
    more than that fraction (equivalence tests, simultaneous over ``n_values``)."""
    outcomes = []
    sentence = describe(d, baseline, candidate)
    if not allow_level_change and d.criterion not in FIT_QUALITY:
        outcomes.append(d.level_claim())
    resolve = ""
    if criteria_rel is not None and d.values:
        claims = interval_claims([v.name for v in d.values], [v.difference for v in d.values],
                                 [v.sigma for v in d.values],
                                 [criteria_rel * abs(v.baseline) for v in d.values],
                                 confidence, n_intervals=max(n_values, 1))
        outcomes.append(combine([cl.outcome for cl in claims]))
        bad = [cl for cl in claims if cl.outcome != PASS]
        if bad:
            sentence += " Values " + "; ".join(
                f"{cl.name} {cl.estimate:+.4g} +/- {cl.multiplier * cl.sigma:.2g} against "
                f"+/-{cl.tolerance:.3g} ({cl.outcome})" for cl in bad) + "."
    outcome = combine(outcomes) if outcomes else d.level_claim()
    if outcome == INCONCLUSIVE:
        if not allow_level_change and d.level_claim() == INCONCLUSIVE:
            resolve = (f"more data on both sides, for each side's {d.criterion} Level to be "
                       "known at the stated confidence")
        else:
            resolve = (f"more data on both sides, for the {d.criterion} values to be shown "
                       f"within {100 * (criteria_rel or 0):g} %")
    return Component(f"criterion {d.criterion}", outcome, sentence, resolve,
                     decides=bool(outcomes))


def describe(d: CriterionDifference, baseline: str, candidate: str) -> str:
    """One sentence: the criterion's values side by side, what moved, the Levels."""
    parts = []
    for v in d.values:
        res = ("uncertainty not known" if v.significant is None else
               ("more than the data resolve" if v.significant else "within what the data "
                "resolve") + f", +/-{v.resolvable:.2g}")
        parts.append(f"{v.name} {v.baseline:.4g} vs {v.candidate:.4g} "
                     f"({100 * v.relative:+.1f} %, {res})")
    moved = d.moved
    if moved or d.level_changed:
        head = f"{d.criterion} moved"
    elif all(v.significant is None for v in d.values):
        head = f"{d.criterion} (uncertainty of its values not known)"
    else:
        head = f"{d.criterion} did not move beyond what the data resolve"
    if d.baseline_level is None and d.candidate_level is None:
        lv = (f"{d.baseline_outcome or ('pass' if d.baseline_pass else 'fail')} on {baseline}, "
              f"{d.candidate_outcome or ('pass' if d.candidate_pass else 'fail')} on "
              f"{candidate} at the stated confidence")
        if d.criterion in FIT_QUALITY:
            lv += " (the fits' quality: reported, not part of the claim)"
    else:
        rb = level_range_text(*d.baseline_range) if d.baseline_range else "not known"
        rc = level_range_text(*d.candidate_range) if d.candidate_range else "not known"
        claim = d.level_claim()
        lv = (f"Level {d.baseline_level} ({baseline}) and {d.candidate_level} ({candidate}) on "
              f"the estimates; at the stated confidence {rb} and {rc}: "
              + {PASS: "the Level is the same", FAIL: "the Level changed",
                 INCONCLUSIVE: "the data cannot show the Level unchanged"}[claim])
    if not parts:
        return f"Criterion {d.criterion} ({baseline} vs {candidate}): {lv}."
    return f"Criterion {head} ({baseline} vs {candidate}): {'; '.join(parts)}; {lv}."
