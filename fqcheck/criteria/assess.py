"""What the data show about a check: its outcome at the stated confidence.

``assess(criterion, inputs, options, boundaries, id, confidence)`` evaluates the criterion on
the point estimate (:func:`fqcheck.criteria.registry.evaluate`) and then over the confidence
region of what it was computed from (:mod:`fqcheck.criteria.confidence`):

- ``muad``: the mismatch against the envelopes with the measured response's random error,
  over the fit's range (:func:`fqcheck.criteria.envelope.envelope_claim`);
- a criterion of LOES parameters: re-evaluated over the confidence ellipsoid of the
  parameters it depends on (those whose change by one standard error changes its values),
  with the fit's correlations;
- a criterion of a frequency response (bandwidth, phase rate; Neal-Smith without a LOES):
  re-evaluated on the four extreme curves of the response's simultaneous confidence band
  (gain and phase shifted by +/- c sigma at every coherent frequency). This bounds the
  criterion when it is monotone in such shifts; it is not a search over every curve
  inside the band (docs/statistics.md).

The point-estimate Level stays in ``level``; the outcome, the Level range over the region,
one sentence why and what would resolve an inconclusive outcome are added to the Verdict.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from fqcheck.criteria._common import level_name
from fqcheck.criteria.bands import ratio_band, relative_radius
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.confidence import (
    FAIL,
    INCONCLUSIVE,
    PASS,
    level_region_claim,
    more_data_factor,
    more_data_text,
    pass_fail_region_claim,
    region_radius,
    sidak_multiplier,
)
from fqcheck.criteria.envelope import envelope_claim
from fqcheck.criteria.inputs import CriterionInputs, FrequencyData, Mismatch, Options
from fqcheck.criteria.muad import muad_envelopes
from fqcheck.criteria.registry import evaluate
from fqcheck.criteria.verdict import BEYOND_LEVEL_3, Verdict


def _pct(confidence: float) -> str:
    return f"{100 * confidence:g} %"


def level_range_text(best: int, worst: int) -> str:
    """'Level 1', 'Level 1-2', 'Level 2 to worse than Level 3'."""
    if best == worst:
        return level_name(best).replace("beyond Level 3", "worse than Level 3")
    hi = "worse than Level 3" if worst == BEYOND_LEVEL_3 else str(worst)
    if worst == BEYOND_LEVEL_3:
        return f"Level {best} to {hi}"
    return f"Level {best}-{hi}"


def assess(
    criterion: str,
    inputs: CriterionInputs,
    options: Options,
    boundaries: BoundarySet | None,
    id: str,
    confidence: float,
) -> Verdict:
    """The criterion's Verdict with its outcome at ``confidence`` (module docstring)."""
    nominal = evaluate(criterion, inputs, options, boundaries, id)
    if not nominal.evaluated:
        return dataclasses.replace(
            nominal, outcome=INCONCLUSIVE, confidence=confidence,
            outcome_reason=f"not evaluated: {nominal.reason}",
            resolve="the inputs the criterion needs (see the reason)")
    if criterion == "muad":
        return _muad(nominal, inputs, options, boundaries, confidence)
    dependent = _dependent_parameters(criterion, inputs, options, boundaries, id, nominal)
    if dependent:
        return _over_parameters(nominal, dependent, criterion, inputs, options, boundaries, id,
                                confidence)
    if inputs.response is not None:
        return _over_response(nominal, criterion, inputs, options, boundaries, id, confidence)
    return _decided(nominal, confidence, nominal.level, nominal.level,
                    "its inputs carry no uncertainty (fixed values or an exact model)")


def _score(v: Verdict) -> int | bool | None:
    """The Level (or pass/fail) of a re-evaluation; None when it could not be evaluated."""
    if not v.evaluated:
        return None
    return v.level if v.level is not None else bool(v.passed)


def _decided(nominal: Verdict, confidence: float, best: int | None, worst: int | None,
             why: str) -> Verdict:
    """A verdict whose region is a single outcome: the nominal one."""
    if nominal.level is not None:
        assert best is not None and worst is not None
        required = nominal.required_level or 1
        outcome = PASS if worst <= required else FAIL if best > required else INCONCLUSIVE
        text = level_range_text(best, worst)
        return dataclasses.replace(
            nominal, outcome=outcome, confidence=confidence, level_range=(best, worst),
            outcome_reason=f"{text}; {why}.")
    outcome = PASS if nominal.passed else FAIL
    return dataclasses.replace(nominal, outcome=outcome, confidence=confidence,
                               outcome_reason=f"{'inside' if nominal.passed else 'outside'}; "
                                              f"{why}.")


# --- MUAD -------------------------------------------------------------------------------


def _muad(nominal: Verdict, inputs: CriterionInputs, options: Options,
          boundaries: BoundarySet | None, confidence: float) -> Verdict:
    mm = inputs.mismatch
    assert mm is not None
    lo, hi = options.muad_band
    w = mm.omega
    grid = mm.grid_omega if mm.grid_omega is not None and mm.grid_omega.size else w
    # the required band: the MUAD band within the grid the mismatch was taken on (for a
    # fit, its range); a grid point without a coherent point withholds the pass
    band = (max(lo, float(np.min(grid))), min(hi, float(np.max(grid))))
    inside = (w >= band[0] * (1 - 1e-12)) & (w <= band[1] * (1 + 1e-12))
    n = max(int(np.count_nonzero(inside)), 1)
    if mm.random_error is None or mm.coherence is None:
        rho = np.zeros(w.size)
    else:
        rho = relative_radius(mm.coherence, mm.random_error, (1.0 - confidence) / n)
    claim = envelope_claim(
        w, mm.dgain_db, mm.dphase_deg, ratio_band(mm.dgain_db, np.zeros(w.size), rho),
        muad_envelopes(w, boundaries if boundaries is not None and _has_muad(boundaries)
                       else None),
        required_band=band, grid_omega=mm.grid_omega, confidence=confidence)
    summary = claim.summary()
    return dataclasses.replace(
        nominal, outcome=claim.outcome, confidence=confidence,
        outcome_reason=summary[0].upper() + summary[1:] + ".",
        resolve=claim.resolve(),
        details={**nominal.details, "claim_sentence": claim.sentence(),
                 "claim_band": list(band),
                 "band_gain_low_db": _finite_list(claim.band.gain_low_db),
                 "band_gain_high_db": _finite_list(claim.band.gain_high_db),
                 "band_phase_half_deg": _finite_list(claim.band.phase_half_deg)})


def _finite_list(a: np.ndarray) -> list[float | None]:
    return [float(x) if np.isfinite(x) else None for x in np.asarray(a, dtype=float)]


def _has_muad(bset: BoundarySet) -> bool:
    return bset.get("muad.upper_gain.num") is not None


# --- parameters -------------------------------------------------------------------------


def _covariance(inputs: CriterionInputs, names: list[str]) -> np.ndarray:
    """The covariance of ``names``: from ``inputs.param_covariance`` or the stderrs."""
    if inputs.param_covariance is not None:
        order, matrix = inputs.param_covariance
        idx = [order.index(n) for n in names]
        return np.asarray(matrix, dtype=float)[np.ix_(idx, idx)]
    return np.diag([inputs.stderr(n) ** 2 for n in names])


def _variance(inputs: CriterionInputs, name: str) -> float:
    if inputs.param_covariance is not None and name in inputs.param_covariance[0]:
        i = inputs.param_covariance[0].index(name)
        return float(np.asarray(inputs.param_covariance[1])[i, i])
    s = inputs.stderr(name)
    return s * s


def _pairs(inputs: CriterionInputs) -> dict[str, tuple[float, float]]:
    """{name: (value, stderr)} of the inputs' parameters."""
    return {k: (float(inputs.value(k)), inputs.stderr(k))  # type: ignore[arg-type]
            for k in inputs.params}


def _with_params(inputs: CriterionInputs, values: dict[str, float]) -> CriterionInputs:
    params = {k: (values.get(k, v), s) for k, (v, s) in _pairs(inputs).items()}
    return dataclasses.replace(inputs, params=params)


def _dependent_parameters(criterion: str, inputs: CriterionInputs, options: Options,
                          boundaries: BoundarySet | None, id: str, nominal: Verdict
                          ) -> list[str]:
    """The parameters whose change by one standard error (or 1 %) changes the values."""
    out = []
    for name, (value, stderr) in _pairs(inputs).items():
        var = _variance(inputs, name)
        if var == 0.0:
            continue  # fixed: exact
        step = stderr if math.isfinite(stderr) and stderr > 0 else 0.01 * max(abs(value), 1e-3)
        moved = evaluate(criterion, _with_params(inputs, {name: value + step}), options,
                         boundaries, id)
        if dict(moved.values) != dict(nominal.values) or moved.evaluated != nominal.evaluated:
            out.append(name)
    return out


def _over_parameters(nominal: Verdict, names: list[str], criterion: str,
                     inputs: CriterionInputs, options: Options,
                     boundaries: BoundarySet | None, id: str, confidence: float) -> Verdict:
    unknown = [n for n in names if not math.isfinite(_variance(inputs, n))]
    if unknown:
        return dataclasses.replace(
            nominal, outcome=INCONCLUSIVE, confidence=confidence,
            level_range=None,
            outcome_reason=(f"{level_name(nominal.level)} on the estimate, but the standard "
                            f"error of {', '.join(unknown)} is not known, so no confidence "
                            "region can be formed."),
            resolve="a fit whose parameters are all identifiable (see its warnings)")
    center = np.array([inputs.value(n) for n in names], dtype=float)
    cov = _covariance(inputs, names)

    def score_at(x: np.ndarray) -> int | bool | None:
        v = evaluate(criterion, _with_params(inputs, dict(zip(names, x.tolist(), strict=True))),
                     options, boundaries, id)
        return _score(v)

    unknown_seen = False

    def level_of(x: np.ndarray) -> int:
        nonlocal unknown_seen
        s = score_at(x)
        if s is None:
            unknown_seen = True
            return -1  # sorted out below
        return int(s)

    if nominal.level is not None:
        required = nominal.required_level or 1
        region = level_region_claim(level_of, center, cov, required, confidence)
        known_best, known_worst = region.best, region.worst
        best = int(known_best) if known_best != -1 else int(nominal.level)
        worst = int(known_worst)
        outcome = region.outcome
        if unknown_seen:
            best = int(min(x for x in (best, nominal.level) if x != -1))
            outcome = INCONCLUSIVE if outcome == PASS else outcome
            if best <= required and outcome == FAIL:
                outcome = INCONCLUSIVE
        text = level_range_text(best, max(worst, best))
        why = (f"{level_name(nominal.level)} on the estimate; {_pct(confidence)}: {text} "
               f"over the confidence region of {', '.join(names)}")
        if unknown_seen:
            why += " (the criterion cannot be evaluated in part of the region)"
        resolve = ""
        if outcome == INCONCLUSIVE:
            resolve = _parameter_resolve(nominal, names, inputs, confidence)
        return dataclasses.replace(
            nominal, outcome=outcome, confidence=confidence,
            level_range=(best, max(worst, best)), outcome_reason=why + ".", resolve=resolve)

    def passes(x: np.ndarray) -> bool:
        s = score_at(x)
        return bool(s) if s is not None else False

    region_pf = pass_fail_region_claim(passes, center, cov, confidence)
    why = (f"{'inside' if nominal.passed else 'outside'} on the estimate; "
           f"{_pct(confidence)}: " + {PASS: "inside over the whole confidence region",
                                      FAIL: "outside over the whole confidence region",
                                      INCONCLUSIVE: "the confidence region straddles the "
                                                    "boundary"}[region_pf.outcome]
           + f" of {', '.join(names)}")
    return dataclasses.replace(
        nominal, outcome=region_pf.outcome, confidence=confidence, outcome_reason=why + ".",
        resolve=(_parameter_resolve(nominal, names, inputs, confidence)
                 if region_pf.outcome == INCONCLUSIVE else ""))


def _parameter_resolve(nominal: Verdict, names: list[str], inputs: CriterionInputs,
                       confidence: float) -> str:
    """More data, from the margin of the estimate to the required Level's boundary."""
    margin = nominal.margin
    if margin is None or not math.isfinite(margin):
        return "more data (a longer record or more sweeps) to shrink the confidence region"
    if margin <= 0:
        return ("the estimate itself lies outside the required boundary: more data would "
                "most likely show a fail")
    quantity = nominal.margin_units.split("(")[-1].rstrip(")").strip() or names[0]
    sigma = _value_sigma(nominal, quantity, inputs)
    if sigma is None:
        return "more data (a longer record or more sweeps) to shrink the confidence region"
    c = region_radius(confidence, len(names))
    factor = more_data_factor(sigma, c, margin)
    text = more_data_text(factor)
    return f"{text}, for the confidence region to clear the boundary" if text else ""


def _value_sigma(nominal: Verdict, quantity: str, inputs: CriterionInputs) -> float | None:
    stderrs = nominal.details.get("value_stderrs") or nominal.details.get("stderrs") or {}
    if isinstance(stderrs, dict) and quantity in stderrs:
        s = float(stderrs[quantity])
        return s if math.isfinite(s) and s > 0 else None
    s = inputs.stderr(quantity)
    return s if math.isfinite(s) and s > 0 else None


# --- responses --------------------------------------------------------------------------


def _shifted(data: FrequencyData, rho: np.ndarray, gain_sign: float, phase_sign: float
             ) -> FrequencyData:
    """The response moved to an edge of its confidence circles: |H| (1 +/- rho) and
    arg H +/- asin(rho); a radius of 1 or more leaves the gain 60 dB off and the phase
    a quarter turn off (the point can show nothing)."""
    r = np.minimum(np.nan_to_num(rho, nan=1.0, posinf=1.0), 1.0)
    scale = 1.0 + r if gain_sign > 0 else np.maximum(1.0 - r, 1e-3)
    H = np.asarray(data.H) * scale * np.exp(1j * phase_sign * np.arcsin(r))
    return dataclasses.replace(data, H=H)


def _over_response(nominal: Verdict, criterion: str, inputs: CriterionInputs,
                   options: Options, boundaries: BoundarySet | None, id: str,
                   confidence: float) -> Verdict:
    data = inputs.response
    assert data is not None
    if data.random_error is None or not np.any(np.isfinite(data.random_error)):
        return dataclasses.replace(
            nominal, outcome=INCONCLUSIVE, confidence=confidence,
            outcome_reason=(f"{level_name(nominal.level)} on the estimate; the response's "
                            "random error is not known, so no confidence band can be formed."),
            resolve="a measured response with its random error")
    if np.all(np.nan_to_num(data.random_error, nan=1.0) == 0.0):
        return _decided(nominal, confidence, nominal.level, nominal.level,
                        "the response is exact (a model)")
    coherent = (np.ones(len(data.omega), bool) if data.coherence is None
                else data.coherence >= options.coherence_threshold)
    n = max(int(np.count_nonzero(coherent)), 1)
    coh = np.ones(len(data.omega)) if data.coherence is None else data.coherence
    rho = relative_radius(coh, data.random_error, (1.0 - confidence) / n)
    scores: list[int | bool | None] = [_score(nominal)]
    spans: dict[str, list[float]] = {k: [float(x)] for k, x in nominal.values.items()
                                     if isinstance(x, int | float) and math.isfinite(x)}
    for gs in (1.0, -1.0):
        for ps in (1.0, -1.0):
            moved = dataclasses.replace(inputs, response=_shifted(data, rho, gs, ps))
            shifted = evaluate(criterion, moved, options, boundaries, id)
            scores.append(_score(shifted))
            for k, x in shifted.values.items():
                if k in spans and isinstance(x, int | float) and math.isfinite(x):
                    spans[k].append(float(x))
    known = [s for s in scores if s is not None]
    partial = len(known) < len(scores)
    band = f"the {_pct(confidence)} simultaneous band of the response"
    # the values' ranges over the band's extreme curves, and the 1-sigma they imply
    # (the half-range over the two-sided normal quantile of the same simultaneous level)
    c = sidak_multiplier(confidence, n)
    ranges = {k: (min(v), max(v)) for k, v in spans.items()}
    details = {**nominal.details, "value_ranges": {k: list(r) for k, r in ranges.items()},
               "value_stderrs": {k: (r[1] - r[0]) / (2.0 * c) for k, r in ranges.items()}}
    if nominal.level is not None:
        required = nominal.required_level or 1
        best, worst = int(min(known)), int(max(known))
        outcome = PASS if worst <= required and not partial else (
            FAIL if best > required else INCONCLUSIVE)
        text = level_range_text(best, worst)
        why = (f"{level_name(nominal.level)} on the estimate; {_pct(confidence)}: {text} over "
               f"{band}")
        return dataclasses.replace(
            nominal, outcome=outcome, confidence=confidence, level_range=(best, worst),
            outcome_reason=why + ("; not evaluable on part of it." if partial else "."),
            resolve="more data (a longer record or more sweeps) to narrow the response's band"
            if outcome == INCONCLUSIVE else "", details=details)
    results = [bool(s) for s in known]
    outcome = PASS if all(results) and not partial else FAIL if not any(results) else (
        INCONCLUSIVE)
    return dataclasses.replace(
        nominal, outcome=outcome, confidence=confidence, details=details,
        outcome_reason=f"{'inside' if nominal.passed else 'outside'} on the estimate; "
                       f"{outcome} over {band}.")


def mismatch_with_errors(omega: np.ndarray, dgain_db: np.ndarray, dphase_deg: np.ndarray,
                         coherence: np.ndarray, random_error: np.ndarray,
                         grid_omega: np.ndarray) -> Mismatch:
    """A Mismatch whose errors are those of the measured response (its coherence and eps_r
    at each point, for the confidence circles of :mod:`fqcheck.criteria.bands`); the LOES
    curve's own uncertainty is not included (docs/statistics.md)."""
    return Mismatch(omega, dgain_db, dphase_deg, coherence, random_error, grid_omega)
