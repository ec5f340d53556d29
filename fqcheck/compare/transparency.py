"""A-vs-B comparisons of frequency responses and LOES fits, one argument for every kind.

The argument (seed, "Boeing 717 / Control Column Redesign", "MD-10/MD-11 Same Type
Rating", "MD-11 / Model Validation", "TIFS / Model Following Appraisal"), each part
judged at the stated confidence by the one rule of :mod:`fqcheck.criteria.confidence`
(pass: the data show it; fail: they show it false; inconclusive: neither):

1. the ratio candidate/baseline (gain dB, phase deg) on the baseline's grid, for every
   response channel the two sides share, inside the MUAD envelopes (MIL-STD-1797A) over
   the required band: its simultaneous confidence band must lie inside the envelopes at
   every frequency, and every frequency of the band must have coherent data on both
   sides (:mod:`fqcheck.criteria.envelope`); the envelopes' use for differences between
   two data sets is not validated, as the seed says;
2. the difference small compared with the spread between flight conditions of the same
   aircraft ("minimal compared to those between flight conditions"), with the seed's
   cost applied to differences (:mod:`fqcheck.compare.spread`);
3. LOES parameter differences against the spec's tolerances, by equivalence tests
   (:mod:`fqcheck.compare.parameters`);
4. criterion Levels unchanged, on each side's Level range over its confidence region,
   and criterion values within ``criteria_rel`` (:mod:`fqcheck.compare.criteria_diff`).

The comparison passes when every part that decides passes, fails when one fails, and is
inconclusive otherwise; what would resolve it is said. The kinds differ in their claim:

- ``redesign_transparency``, ``same_type_rating``: "no perceptible difference": parts 1-4;
- ``model_validation``: "the model's response matches its reference": parts 1, 3 and 4,
  and without tolerances a parameter difference the data show fails it;
- ``model_following``: "the simulator follows the model": part 1 over ``required_band``
  (the reasons give the bands where following is accurate and where the error leaves
  which envelope, over the whole compared band).

The required band defaults to the MUAD band 0.1-10 rad/s narrowed to the two sides' fit
ranges (where the analyst has said the data are good), 0.1-10 rad/s for bare responses.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from fqcheck.compare.comparison import Comparison, Component, ParamDifference
from fqcheck.compare.criteria_diff import criteria_component, criteria_differences
from fqcheck.compare.parameters import parameter_differences, parameters_component
from fqcheck.compare.ratio import ResponseRatio, response_ratio
from fqcheck.compare.spread import spread_component
from fqcheck.compare.units import harmonise
from fqcheck.criteria.confidence import (
    DEFAULT_CONFIDENCE,
    FAIL,
    INCONCLUSIVE,
    PASS,
    check_confidence,
    combine,
)
from fqcheck.criteria.envelope import EnvelopeClaim, bands_text, envelope_claim, runs
from fqcheck.criteria.muad import muad_envelopes
from fqcheck.criteria.verdict import Verdict
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import FitResult

KINDS = ("redesign_transparency", "same_type_rating", "model_validation", "model_following")
MUAD_BAND = (0.1, 10.0)  # rad/s, where the MUAD envelopes are defined (MIL-STD-1797A)
MUAD_NOTE = (
    "The MUAD envelopes bound unnoticeable LOES mismatch; their use for differences "
    "between two data sets is not validated (seed)."
)
CLAIMS = {
    "redesign_transparency": "no perceptible difference",
    "same_type_rating": "no perceptible difference",
    "model_validation": "the model matches its reference (flight data or design)",
    "model_following": "the simulator follows the model",
}
HEADLINE = {PASS: "shown", FAIL: "shown false", INCONCLUSIVE: "not shown (inconclusive)"}


@dataclass(frozen=True)
class Side:
    """One side of a comparison: a response and, when the spec named a fit, that fit.

    ``responses`` are every response of the side in order (a simultaneous fit has
    several; empty means just ``response``); ``checks`` are the criteria verdicts of the
    checks that name this side's fit or response.
    """

    id: str
    response: FrequencyResponse
    fit: FitResult | None = None
    responses: tuple[FrequencyResponse, ...] = ()
    checks: tuple[Verdict, ...] = ()

    @property
    def channels(self) -> tuple[FrequencyResponse, ...]:
        return self.responses or (self.response,)


@dataclass(frozen=True)
class Tolerances:
    """What a comparison's claim allows; a spec sets each (docs/spec.md, comparisons).

    band: the compared (required) band, rad/s; None: the MUAD band 0.1-10 rad/s narrowed
        to the two sides' fit ranges (0.1-10 rad/s for bare responses).
    required_band: model_following only: where following must be shown accurate; None:
        the whole compared band.
    coherence_threshold: points where either response is below it have no coherent data.
    require_muad: the envelope part decides the claim (False: reported only).
    spread_fraction: the A-vs-B cost may be at most this fraction of the smallest cost
        between two flight conditions named in ``spread``.
    param_rel / param_abs: a parameter difference may be at most this fraction of the
        baseline value / this absolute amount (a number for every parameter or a mapping
        parameter -> number).
    criteria_rel: a criterion value may move by at most this fraction of the baseline's.
    allow_level_change: a criterion Level changing between the sides does not fail.
    """

    band: tuple[float, float] | None = None
    required_band: tuple[float, float] | None = None
    coherence_threshold: float = 0.6
    require_muad: bool = True
    spread_fraction: float = 0.25
    param_rel: float | Mapping[str, float] | None = None
    param_abs: float | Mapping[str, float] | None = None
    criteria_rel: float | None = None
    allow_level_change: bool = False

    def param_allowance(self, name: str, baseline: float) -> float | None:
        """The largest difference of ``name`` this comparison allows (None: no tolerance)."""
        allowed: list[float] = []
        for tol, scale in ((self.param_rel, abs(baseline)), (self.param_abs, 1.0)):
            v = tol.get(name) if isinstance(tol, Mapping) else tol
            if v is not None:
                allowed.append(float(v) * scale)
        return max(allowed) if allowed else None


def _default_band(baseline: Side, candidate: Side) -> tuple[float, float]:
    lo, hi = MUAD_BAND
    for side in (baseline, candidate):
        if side.fit is not None:
            lo, hi = max(lo, side.fit.range[0]), min(hi, side.fit.range[1])
    return (lo, hi) if hi > lo else MUAD_BAND


def _cap(s: str) -> str:
    return s[0].upper() + s[1:] if s else s


@dataclass
class _Channel:
    baseline: FrequencyResponse
    candidate: FrequencyResponse
    ratio: ResponseRatio
    claim: EnvelopeClaim  # over the required band
    whole: EnvelopeClaim  # over the whole compared band (model following's bands)

    @property
    def label(self) -> str:
        return f"{self.candidate.name}/{self.baseline.name}"


def _claim(r: ResponseRatio, band: tuple[float, float], confidence: float) -> EnvelopeClaim:
    lo, hi = band
    inside = (r.omega >= lo * (1 - 1e-12)) & (r.omega <= hi * (1 + 1e-12))
    # the band's simultaneity is over the points tested: those of the required band
    sub = ResponseRatio(r.omega[inside], r.gain_db[inside], r.phase_deg[inside], None, None,
                        None, *(None if a is None else a[inside] for a in (
                            r.coherence_baseline, r.coherence_candidate, r.eps_baseline,
                            r.eps_candidate)))
    return envelope_claim(sub.omega, sub.gain_db, sub.phase_deg, sub.band(confidence),
                          muad_envelopes(sub.omega), required_band=band,
                          grid_omega=r.grid_omega, confidence=confidence)


def _channel_details(ch: _Channel) -> dict[str, object]:
    t, r = ch.claim, ch.ratio
    return {
        "baseline_response": ch.baseline.name,
        "candidate_response": ch.candidate.name,
        "n_points": int(r.omega.size),
        "omega_range": [float(r.omega[0]), float(r.omega[-1])] if r.omega.size else [],
        "outcome": t.outcome,
        "inside_muad": t.outcome == PASS,
        "muad_worst_fraction": t.worst_fraction,
        "uncovered_bands": [list(b) for b in t.uncovered],
        "outside_bands": {k: [list(b) for b in v] for k, v in t.outside.items()},
        "straddling_bands": {k: [list(b) for b in v] for k, v in t.straddling.items()},
        "outside_bands_estimate": {k: [list(b) for b in v]
                                   for k, v in t.estimate_outside.items()},
        "accurate_bands": [list(b) for b in _accurate(ch.whole)],
    }


def _accurate(t: EnvelopeClaim) -> list[tuple[float, float]]:
    """Bands where the confidence band lies inside every envelope (model following)."""
    return runs(t.omega, np.array([s == "inside" for s in t.state], dtype=bool))


def _envelope_component(ch: _Channel, kind: str, n_channels: int, require: bool,
                        ) -> Component:
    prefix = f"Channel {ch.label}: " if n_channels > 1 or kind == "model_following" else ""
    if kind == "model_following":
        acc = _accurate(ch.whole)
        lo, hi = ch.claim.required_band
        s = (f"{prefix}following is shown accurate " + (bands_text(acc) if acc else "nowhere")
             + f" over the compared band; over the required band {lo:g}-{hi:g} rad/s "
             + ch.claim.sentence())
        for name, bands in ch.whole.estimate_outside.items():
            s += f"; on the estimate the error exceeds the {name} envelope {bands_text(bands)}"
        return Component(f"MUAD {ch.label}", ch.claim.outcome, s + ".", ch.claim.resolve(),
                         decides=require, summary=_cap(ch.claim.summary()) + ".")
    return Component(f"MUAD {ch.label}", ch.claim.outcome,
                     prefix + _cap(ch.claim.sentence()) + ".", ch.claim.resolve(),
                     decides=require, summary=_cap(ch.claim.summary()) + ".")


def compare(
    *,
    id: str,
    kind: str,
    baseline: Side,
    candidate: Side,
    spread: Sequence[Side] = (),
    tolerances: Tolerances | None = None,
    confidence: float = DEFAULT_CONFIDENCE,
) -> Comparison:
    """Make the A-vs-B argument of ``kind``; its verdict and reasons at ``confidence``."""
    if kind not in KINDS:
        raise ValueError(f"unknown comparison kind {kind!r}; known: {', '.join(KINDS)}")
    confidence = check_confidence(confidence)
    unit_notes: list[str] = []
    candidate = harmonise(baseline, candidate, unit_notes)
    spread = [harmonise(baseline, s, unit_notes, f"spread[{i}]") for i, s in enumerate(spread)]
    tol = tolerances or Tolerances()
    compared = tol.band if tol.band is not None else _default_band(baseline, candidate)
    required = (tol.required_band if kind == "model_following" and tol.required_band
                else compared)
    details: dict[str, object] = {
        "claim": CLAIMS[kind], "band": list(compared), "required_band": list(required),
        "confidence": confidence, "muad_note": MUAD_NOTE,
        "overlay": {
            "baseline": {"id": baseline.id, "checks": [v.id for v in baseline.checks],
                         "responses": [r.name for r in baseline.channels]},
            "candidate": {"id": candidate.id, "checks": [v.id for v in candidate.checks],
                          "responses": [r.name for r in candidate.channels]},
        },
    }
    n_ch = min(len(baseline.channels), len(candidate.channels))
    channels: list[_Channel] = []
    for i in range(n_ch):
        rb, rc = baseline.channels[i], candidate.channels[i]
        r = response_ratio(rb, rc, coherence_threshold=tol.coherence_threshold, band=compared)
        channels.append(_Channel(rb, rc, r, _claim(r, required, confidence),
                                 _claim(r, compared, confidence)))
    details["channels"] = [_channel_details(ch) for ch in channels]
    main = channels[0]
    details["muad_worst_fraction"] = main.claim.worst_fraction

    parts: list[Component] = [_envelope_component(ch, kind, n_ch, tol.require_muad)
                              for ch in channels]
    diffs: tuple[ParamDifference, ...] = ()
    if kind != "model_following":
        comp, spread_details = spread_component(
            main.ratio, baseline.id, candidate.id, [(s.id, s.response) for s in spread],
            baseline.response, required, tol.spread_fraction, tol.coherence_threshold,
            confidence)
        details.update(spread_details)
        if comp is not None and kind == "model_validation":
            comp = Component(comp.name, comp.outcome, comp.sentence, comp.resolve, False)
        if comp is not None:
            parts.append(comp)
        if baseline.fit is not None and candidate.fit is not None:
            diffs = parameter_differences(baseline.fit, candidate.fit, confidence,
                                          tol.param_allowance)
            pc = parameters_component(kind, diffs, confidence)
            if pc is not None:
                parts.append(pc)
        crit = criteria_differences(baseline.checks, candidate.checks, baseline.fit,
                                    candidate.fit, confidence)
        details["criteria"] = [d.as_dict() for d in crit]
        n_values = sum(len(d.values) for d in crit)
        parts += [criteria_component(d, baseline.id, candidate.id, tol.allow_level_change,
                                     tol.criteria_rel, confidence, n_values) for d in crit]

    deciding = [p for p in parts if p.decides]
    verdict = combine([p.outcome for p in deciding]) if deciding else INCONCLUSIVE
    claim = CLAIMS[kind]
    pct = f"{100 * confidence:g} %"
    head = (f"Claim: {claim} ({candidate.id} against {baseline.id}), at {pct}: "
            f"{HEADLINE[verdict]}.")
    deciders = [p for p in deciding if p.outcome == verdict] if verdict != PASS else []
    if deciders:
        head += " Decided by: " + "; ".join(p.name for p in deciders) + "."
    resolve = "; ".join(f"{p.name}: {p.resolve}" for p in deciding
                        if p.outcome == INCONCLUSIVE and p.resolve)
    reasons = [head, *(p.sentence for p in parts), *(f"Units: {n}." for n in unit_notes),
               MUAD_NOTE]
    if kind in ("redesign_transparency", "same_type_rating"):
        details["summary"] = {PASS: "no perceptible difference (shown)",
                              FAIL: "a difference beyond the claim (shown)",
                              INCONCLUSIVE: "the data cannot show whether there is a "
                                            "perceptible difference"}[verdict]
    details["components"] = [{"name": p.name, "outcome": p.outcome, "decides": p.decides}
                             for p in parts]
    ratio = main.ratio
    return Comparison(id, kind, baseline.id, candidate.id, verdict, tuple(reasons),
                      ratio.omega, ratio.gain_db, ratio.phase_deg,
                      main.claim.outcome == PASS, tuple(diffs), details, tuple(parts),
                      confidence, True, resolve, ratio.gain_sigma_db, ratio.phase_sigma_deg,
                      claim_omega=main.claim.omega, claim_band=main.claim.band)
