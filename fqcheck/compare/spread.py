"""Is the A-vs-B difference small against the spread between flight conditions?

The seed judges the 717 column redesign "minimal compared to those between flight
conditions for the same aircraft". Measured with its cost (Eq. 3) applied to differences,

    C = sum_i dG_i^2 + K sum_i dphi_i^2      (20 log-spaced points over the band)

the claim is C_AB <= f min C_spread. Each cost is bounded over the simultaneous confidence
band of its difference at the 20 points (:meth:`ResponseRatio.band`): the upper bound
takes each term at the band's edge farther from zero, the lower bound at the edge nearer
to it (zero when the band holds zero). Pass when upper(C_AB) <= f lower(min C_spread), fail when
lower(C_AB) > f upper(min C_spread), else inconclusive.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fqcheck.compare.comparison import Component
from fqcheck.compare.ratio import ResponseRatio, response_ratio
from fqcheck.criteria.confidence import FAIL, INCONCLUSIVE, PASS
from fqcheck.freqresp.response import FrequencyResponse

K_SEED = 0.02
N_POINTS = 20


@dataclass(frozen=True)
class CostBounds:
    estimate: float
    low: float
    high: float


def _interp(pts: np.ndarray, omega: np.ndarray, values: np.ndarray) -> np.ndarray:
    return np.interp(np.log(pts), np.log(omega), values)


def cost_bounds(r: ResponseRatio, band: tuple[float, float], confidence: float
                ) -> CostBounds | None:
    """The seed cost of a difference over ``band`` and its bounds over the difference's
    simultaneous confidence band; None when the difference does not cover the band (its
    coherent points must reach each end of the band within one 10 % step)."""
    w = r.omega
    if w.size < 2 or w[0] > band[0] * 1.1 or w[-1] < band[1] / 1.1:
        return None
    pts = np.geomspace(max(band[0], w[0]), min(band[1], w[-1]), N_POINTS)

    def at(values: np.ndarray | None, default: float) -> np.ndarray | None:
        return None if values is None else _interp(pts, w, np.nan_to_num(values, nan=default))

    dg, dp = _interp(pts, w, r.gain_db), _interp(pts, w, r.phase_deg)
    sub = ResponseRatio(pts, dg, dp, None, None, None, at(r.coherence_baseline, 0.0),
                        at(r.coherence_candidate, 0.0), at(r.eps_baseline, np.inf),
                        at(r.eps_candidate, np.inf))
    b = sub.band(confidence)
    far_g = np.maximum(np.abs(b.gain_low_db), np.abs(b.gain_high_db))
    near_g = np.where((b.gain_low_db <= 0) & (b.gain_high_db >= 0), 0.0,
                      np.minimum(np.abs(b.gain_low_db), np.abs(b.gain_high_db)))
    far_p = np.abs(dp) + b.phase_half_deg
    near_p = np.maximum(np.abs(dp) - b.phase_half_deg, 0.0)
    return CostBounds(float(np.sum(dg**2) + K_SEED * np.sum(dp**2)),
                      float(np.sum(near_g**2) + K_SEED * np.sum(near_p**2)),
                      float(np.sum(far_g**2) + K_SEED * np.sum(far_p**2)))


def spread_component(
    pair: ResponseRatio,
    baseline_id: str,
    candidate_id: str,
    spread: Sequence[tuple[str, FrequencyResponse]],
    baseline_response: FrequencyResponse,
    band: tuple[float, float],
    fraction: float,
    coherence_threshold: float,
    confidence: float,
) -> tuple[Component | None, dict[str, object]]:
    """The spread part of the claim (None when no other flight condition is named)."""
    details: dict[str, object] = {}
    ab = cost_bounds(pair, band, confidence)
    if ab is not None:
        details["difference_cost"] = ab.estimate
        details["difference_cost_bounds"] = [ab.low, ab.high]
    details["cost_band"] = list(band)
    if not spread:
        if ab is not None:
            return Component("spread", PASS, (
                f"The difference has cost {ab.estimate:.2f} over {band[0]:.2f}-{band[1]:.2f} "
                f"rad/s ({100 * confidence:g} %: {ab.low:.2f}-{ab.high:.2f}; no other flight "
                "conditions named for the spread test)."), decides=False), details
        return None, details
    sides = [(baseline_id, baseline_response), *spread]
    costs: list[tuple[str, str, CostBounds]] = []
    for i in range(len(sides)):
        for j in range(i + 1, len(sides)):
            r = response_ratio(sides[i][1], sides[j][1], coherence_threshold=coherence_threshold,
                               band=band)
            cb = cost_bounds(r, band, confidence)
            if cb is not None:
                costs.append((sides[i][0], sides[j][0], cb))
    if ab is None or not costs:
        what = ("the difference" if ab is None else "the spread between flight conditions")
        return Component("spread", INCONCLUSIVE, (
            f"The spread test cannot be made: {what} does not cover {band[0]:.2f}-"
            f"{band[1]:.2f} rad/s coherently."),
            "coherent data over the whole band on every side"), details
    a, b, smallest = min(costs, key=lambda t: t[2].estimate)
    low_spread = min(cb.low for _, _, cb in costs)
    high_spread = min(cb.high for _, _, cb in costs)
    details["spread_cost_min"] = smallest.estimate
    details["spread_cost_min_bounds"] = [low_spread, high_spread]
    details["spread_pair"] = [a, b]
    if ab.high <= fraction * low_spread:
        outcome = PASS
    elif ab.low > fraction * high_spread:
        outcome = FAIL
    else:
        outcome = INCONCLUSIVE
    ratio = ab.estimate / smallest.estimate if smallest.estimate > 0 else math.inf
    pct = f"{100 * confidence:g} %"
    sentence = (
        f"The {baseline_id} vs {candidate_id} difference has cost {ab.estimate:.2f} ({pct}: "
        f"{ab.low:.2f}-{ab.high:.2f}) over {band[0]:.2f}-{band[1]:.2f} rad/s, {ratio:.2f}x "
        f"the smallest difference between flight conditions ({a} vs {b}, cost "
        f"{smallest.estimate:.2f}, {pct}: {low_spread:.2f}-{high_spread:.2f}); allowed "
        f"{fraction:g}x: " + {PASS: "shown minimal against the spread.",
                              FAIL: "shown larger than allowed.",
                              INCONCLUSIVE: "not shown either way."}[outcome])
    resolve = ("more data on every side, to narrow the cost bounds" if outcome == INCONCLUSIVE
               else "")
    return Component("spread", outcome, sentence, resolve), details
