"""A-vs-B comparisons of frequency responses and LOES fits.

The argument each comparison makes (seed, "Boeing 717 / Control Column
Redesign" and "MD-10/MD-11 Same Type Rating"):

1. the ratio candidate/baseline (gain dB, phase deg) on a common grid, only
   where both responses are coherent;
2. whether that ratio lies inside the MUAD envelopes (MIL-STD-1797A; their use
   for A-vs-B differences is not validated, as the seed says);
3. whether the difference is small compared with the spread between flight
   conditions of the same aircraft ("minimal compared to those between flight
   conditions"), measured with the seed's cost (Eq. 3) applied to differences;
4. LOES parameter differences against what the data can resolve
   (2 sigma of the difference, sigma^2 = se_a^2 + se_b^2).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from fqcheck.compare.comparison import Comparison, ParamDifference
from fqcheck.compare.ratio import response_ratio, seed_cost
from fqcheck.criteria.muad import muad_envelopes
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import FitResult

MUAD_BAND = (0.1, 10.0)  # rad/s, where the MUAD envelopes are defined (MIL-STD-1797A)
MUAD_NOTE = (
    "The MUAD envelopes bound unnoticeable LOES mismatch; their use for differences "
    "between two data sets is not validated (seed)."
)


@dataclass(frozen=True)
class Side:
    """One side of a comparison: a response and, when the spec named a fit, that fit."""

    id: str
    response: FrequencyResponse
    fit: FitResult | None = None


@dataclass(frozen=True)
class Tolerances:
    """What the claim "no perceptible difference" allows; a spec may set each.

    band: frequencies (rad/s) over which the MUAD and cost tests apply; None means
        the MUAD band 0.1-10 rad/s narrowed to the fit ranges of the two sides (where
        the analyst has said the data are good), or to 0.1-10 rad/s for bare responses.
    spread_fraction: the A-vs-B cost may be at most this fraction of the smallest
        cost between two flight conditions of the baseline (cost is a sum of
        squares, so 0.25 means half the RMS difference).
    param_rel: a significant parameter difference larger than this fraction of the
        baseline value fails the claim (None: parameter differences inform only).
    """

    band: tuple[float, float] | None = None
    coherence_threshold: float = 0.6
    spread_fraction: float = 0.25
    param_rel: float | None = None
    require_muad: bool = True

    @classmethod
    def from_mapping(cls, values: Mapping[str, object], coherence_threshold: float) -> Tolerances:
        kwargs: dict[str, object] = {"coherence_threshold": coherence_threshold}
        kwargs.update(values)
        if "band" in kwargs:
            band = kwargs["band"]
            if not isinstance(band, list | tuple) or len(band) != 2:
                raise ValueError("band must be [low, high] in rad/s")
            kwargs["band"] = (float(band[0]), float(band[1]))
        return cls(**kwargs)  # type: ignore[arg-type]


def _muad_test(omega: np.ndarray, gain_db: np.ndarray, phase_deg: np.ndarray
               ) -> tuple[bool, float, str]:
    """(inside, worst fraction of the envelope used, sentence)."""
    up_g, lo_g, up_p, lo_p = muad_envelopes(omega)
    frac_g = np.where(gain_db >= 0, gain_db / up_g, gain_db / lo_g)
    frac_p = np.where(phase_deg >= 0, phase_deg / up_p, phase_deg / lo_p)
    frac = np.maximum(frac_g, frac_p)
    i = int(np.argmax(frac))
    worst = float(frac[i])
    what = "gain" if frac_g[i] >= frac_p[i] else "phase"
    val = f"{gain_db[i]:+.2f} dB" if what == "gain" else f"{phase_deg[i]:+.1f} deg"
    inside = bool(np.all(frac <= 1.0))
    if inside:
        s = (f"the difference lies inside the MUAD envelopes from {omega[0]:.2f} to "
             f"{omega[-1]:.2f} rad/s (largest: {what} {val} at {omega[i]:.2f} rad/s, "
             f"{100 * worst:.0f} % of the envelope)")
    else:
        out = omega[frac > 1.0]
        s = (f"the difference leaves the MUAD envelopes between {out[0]:.2f} and "
             f"{out[-1]:.2f} rad/s (worst: {what} {val} at {omega[i]:.2f} rad/s, "
             f"{100 * worst:.0f} % of the envelope)")
    return inside, worst, s


def parameter_differences(baseline: FitResult, candidate: FitResult) -> tuple[ParamDifference, ...]:
    """Differences of the parameters the two fits share and at least one fitted freely."""
    out = []
    for name, pb in baseline.params.items():
        pc = candidate.params.get(name)
        if pc is None or (pb.fixed and pc.fixed):
            continue
        se = [p.stderr for p in (pb, pc) if not p.fixed]
        resolvable = 2.0 * float(np.sqrt(np.sum(np.square(se)))) if se else float("nan")
        diff = pc.value - pb.value
        significant = bool(np.isfinite(resolvable) and abs(diff) > resolvable)
        out.append(ParamDifference(name, pb.value, pc.value, diff, resolvable, significant))
    return tuple(out)


def _band_of(ratio_omega: np.ndarray, band: tuple[float, float]) -> tuple[float, float] | None:
    if ratio_omega.size < 2:
        return None
    lo, hi = max(band[0], float(ratio_omega[0])), min(band[1], float(ratio_omega[-1]))
    return (lo, hi) if hi > lo * 1.5 else None


def _default_band(baseline: Side, candidate: Side) -> tuple[float, float]:
    lo, hi = MUAD_BAND
    for side in (baseline, candidate):
        if side.fit is not None:
            lo, hi = max(lo, side.fit.range[0]), min(hi, side.fit.range[1])
    return (lo, hi) if hi > lo else MUAD_BAND


def compare(
    *,
    id: str,
    kind: str,
    baseline: Side,
    candidate: Side,
    spread: Sequence[Side] = (),
    tolerances: Tolerances | None = None,
) -> Comparison:
    """Make the A-vs-B argument and return it with a verdict and its reasons.

    The claim is "no difference a pilot would perceive" (redesign transparency,
    same type rating) or "the model matches the flight data" (model validation);
    the tests are the same, the wording of the reasons follows ``kind``.
    """
    tol = tolerances or Tolerances()
    wanted = tol.band if tol.band is not None else _default_band(baseline, candidate)
    ratio = response_ratio(baseline.response, candidate.response,
                           coherence_threshold=tol.coherence_threshold, band=wanted)
    reasons: list[str] = []
    ok = True
    details: dict[str, object] = {"band": list(wanted), "muad_note": MUAD_NOTE}
    band = _band_of(ratio.omega, wanted)
    if band is None:
        reasons.append(
            f"no common coherent band: {baseline.id} and {candidate.id} are not both coherent "
            f"(gamma^2 >= {tol.coherence_threshold:g}) over any useful part of "
            f"{wanted[0]:g}-{wanted[1]:g} rad/s, so nothing can be claimed"
        )
        return Comparison(id, kind, baseline.id, candidate.id, "fail", tuple(reasons),
                          ratio.omega, ratio.gain_db, ratio.phase_deg, None, (), details)

    inside, worst, sentence = _muad_test(ratio.omega, ratio.gain_db, ratio.phase_deg)
    details["muad_worst_fraction"] = worst
    reasons.append(sentence[0].upper() + sentence[1:] + ".")
    if tol.require_muad and not inside:
        ok = False

    cost_ab = seed_cost(ratio.gain_db, ratio.phase_deg, ratio.omega, band)
    details["difference_cost"] = cost_ab
    details["cost_band"] = list(band)
    spread_costs: list[tuple[str, str, float]] = []
    sides = [baseline, *spread]
    for i in range(len(sides)):
        for j in range(i + 1, len(sides)):
            r = response_ratio(sides[i].response, sides[j].response,
                               coherence_threshold=tol.coherence_threshold, band=band)
            c = seed_cost(r.gain_db, r.phase_deg, r.omega, band)
            if np.isfinite(c):
                spread_costs.append((sides[i].id, sides[j].id, c))
    if spread_costs:
        a, b, c_min = min(spread_costs, key=lambda t: t[2])
        details["spread_cost_min"] = c_min
        details["spread_pair"] = [a, b]
        frac = cost_ab / c_min if c_min > 0 else float("inf")
        small = frac <= tol.spread_fraction
        reasons.append(
            f"The {baseline.id} vs {candidate.id} difference (cost {cost_ab:.2f} over "
            f"{band[0]:.2f}-{band[1]:.2f} rad/s) is {frac:.2f}x the smallest difference between "
            f"flight conditions ({a} vs {b}, cost {c_min:.2f}); "
            + ("it is minimal compared with the spread between flight conditions."
               if small else f"that is more than the {tol.spread_fraction:g}x allowed.")
        )
        if not small:
            ok = False
    elif np.isfinite(cost_ab):
        reasons.append(f"The difference has cost {cost_ab:.2f} over {band[0]:.2f}-"
                       f"{band[1]:.2f} rad/s (no other flight conditions named for the "
                       "spread test).")

    diffs: tuple[ParamDifference, ...] = ()
    if baseline.fit is not None and candidate.fit is not None:
        diffs = parameter_differences(baseline.fit, candidate.fit)
        for d in diffs:
            if not d.significant:
                continue
            rel = d.difference / d.baseline if d.baseline else float("inf")
            too_big = tol.param_rel is not None and abs(rel) > tol.param_rel
            reasons.append(
                f"{d.name} moved from {d.baseline:.4g} to {d.candidate:.4g} ({100 * rel:+.1f} %), "
                f"more than the data resolve (+/-{d.resolvable:.2g})"
                + (f", beyond the {100 * (tol.param_rel or 0):g} % allowed." if too_big else ".")
            )
            if too_big:
                ok = False
        if not any(d.significant for d in diffs):
            reasons.append("No LOES parameter difference exceeds what the data can resolve "
                           "(2 sigma).")
    reasons.append(MUAD_NOTE)
    return Comparison(id, kind, baseline.id, candidate.id, "pass" if ok else "fail",
                      tuple(reasons), ratio.omega, ratio.gain_db, ratio.phase_deg, inside,
                      diffs, details)
