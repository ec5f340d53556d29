"""Criteria points side by side: the checks of the baseline next to those of the candidate.

For each criterion evaluated on both sides the shared numeric values are paired, with
the difference and what the data can resolve (2 sigma of the difference). The
uncertainty of a value is known when it is a LOES parameter (its stderr) or one of the
products of parameters below (first-order propagation of the fits' stderrs,
sigma_rel^2 = sum (p_i sigma_i / x_i)^2 for x = prod x_i^p_i):

    cap = omega_sp^2 / (n/alpha),  n/alpha = (V/g) (1/T_theta2)    (MIL-STD-1797A)
    omega_sp_T_theta2 = omega_sp / (1/T_theta2)

otherwise it is reported as not known (NaN).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from fqcheck.criteria.verdict import Verdict
from fqcheck.loes.result import FitResult

# value name -> {LOES parameter: power}
DERIVED = {
    "cap": {"omega_sp": 2.0, "inv_T_theta2": -1.0},
    "omega_sp_T_theta2": {"omega_sp": 1.0, "inv_T_theta2": -1.0},
}
SKIP_VALUES = {"n_points", "n_outside", "band_low", "band_high", "omega_min", "omega_max",
               "gain_limited"}  # bookkeeping, not criterion points


@dataclass(frozen=True)
class ValueDifference:
    name: str
    baseline: float
    candidate: float
    difference: float
    resolvable: float  # 2 sigma of the difference; NaN when not known
    significant: bool | None  # None when the uncertainty is not known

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
            "values": [
                {"name": v.name, "baseline": v.baseline, "candidate": v.candidate,
                 "difference": v.difference, "resolvable": v.resolvable,
                 "significant": v.significant}
                for v in self.values
            ],
        }


def _sigma(fit: FitResult | None, name: str, value: float) -> float:
    """1-sigma of a criterion value from the fit's stderrs (NaN when not known)."""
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
) -> tuple[CriterionDifference, ...]:
    """Pair the evaluated checks of the two sides by criterion (first of each kind)."""
    cand: dict[str, Verdict] = {}
    for v in candidate_checks:
        if v.evaluated:
            cand.setdefault(v.criterion, v)
    out: list[CriterionDifference] = []
    seen: set[str] = set()
    for b in baseline_checks:
        c = cand.get(b.criterion)
        if c is None or not b.evaluated or b.criterion in seen:
            continue
        seen.add(b.criterion)
        values = []
        pass_fail_only = b.level is None and c.level is None  # e.g. MUAD: excursions are noise
        for name, xb in ({} if pass_fail_only else b.values).items():
            xc = c.values.get(name)
            if name in SKIP_VALUES or name.endswith("_omega") or xc is None:
                continue
            if not (math.isfinite(xb) and math.isfinite(xc)) or (xb == 0 and xc == 0):
                continue
            sb, sc = _sigma(baseline_fit, name, xb), _sigma(candidate_fit, name, xc)
            res = 2.0 * math.hypot(sb, sc)
            sig = None if not math.isfinite(res) else abs(xc - xb) > res
            values.append(ValueDifference(name, xb, xc, xc - xb, res, sig))
        out.append(CriterionDifference(b.criterion, b.id, c.id, tuple(values), b.level,
                                       c.level, b.passed, c.passed))
    return tuple(out)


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
        lv = ("passes on both" if d.baseline_pass and d.candidate_pass else
              f"{'passes' if d.baseline_pass else 'fails'} on {baseline}, "
              f"{'passes' if d.candidate_pass else 'fails'} on {candidate}")
    elif d.level_changed:
        lv = (f"the Level changed from {d.baseline_level} ({baseline}) to "
              f"{d.candidate_level} ({candidate})")
    else:
        lv = f"Level {d.baseline_level} on both (unchanged)"
    if not parts:
        return f"Criterion {d.criterion} ({baseline} vs {candidate}): {lv}."
    return f"Criterion {head} ({baseline} vs {candidate}): {'; '.join(parts)}; {lv}."
