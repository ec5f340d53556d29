"""A-vs-B comparisons of frequency responses and LOES fits, one argument for every kind.

The argument (seed, "Boeing 717 / Control Column Redesign", "MD-10/MD-11 Same Type
Rating", "MD-11 / Model Validation", "TIFS / Model Following Appraisal"):

1. the ratio candidate/baseline (gain dB, phase deg) on a common grid, only where both
   responses are coherent, for every response channel the two sides share;
2. whether that ratio lies inside the MUAD envelopes (MIL-STD-1797A), allowing for its
   random error (``fqcheck.compare.envelope``); their use for differences between two
   data sets is not validated, as the seed says;
3. whether the difference is small compared with the spread between flight conditions
   of the same aircraft ("minimal compared to those between flight conditions"),
   measured with the seed's cost (Eq. 3) applied to differences;
4. LOES parameter and criteria differences against what the data can resolve
   (2 sigma of the difference, sigma^2 = se_a^2 + se_b^2), and criterion Levels.

The kinds differ in their claim and in what decides it:

- ``redesign_transparency``, ``same_type_rating``: "no perceptible difference": the
  ratio stays inside MUAD, the difference is minimal against the spread (when named),
  no criterion Level changes, and no resolvable parameter/criterion difference exceeds
  the spec's tolerances (without tolerances, such differences are reported only);
- ``model_validation``: "the model's response matches flight": inside MUAD, and no
  parameter difference the data resolve, unless a tolerance allows it;
- ``model_following``: "the simulator follows the model": the error (candidate/baseline)
  stays inside MUAD over ``required_band``; the reasons state the bands (rad/s) where
  following is accurate and where the error leaves which envelope.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields

import numpy as np

from fqcheck.compare.comparison import Comparison, ParamDifference
from fqcheck.compare.criteria_diff import CriterionDifference, criteria_differences, describe
from fqcheck.compare.envelope import EnvelopeTest, bands_text, envelope_test
from fqcheck.compare.ratio import ResponseRatio, response_ratio, seed_cost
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


def _is_number(v: object) -> bool:
    """A finite int or float (a bool, a string or NaN/inf is not a tolerance)."""
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _per_param(value: object, key: str) -> float | dict[str, float] | None:
    if value is None:
        return None
    if isinstance(value, Mapping):
        for k, v in value.items():
            if not _is_number(v) or v < 0:
                raise ValueError(f"{key}.{k} must be a finite number >= 0, got {v!r}")
        return {str(k): float(v) for k, v in value.items()}
    if not _is_number(value) or value < 0:  # type: ignore[operator]
        raise ValueError(f"{key} must be a finite number >= 0 or a mapping parameter -> "
                         f"number, got {value!r}")
    return float(value)  # type: ignore[arg-type]


def _band(value: object, key: str) -> tuple[float, float] | None:
    if value is None:
        return None
    if not isinstance(value, list | tuple) or len(value) != 2 or not all(
            _is_number(v) for v in value):
        raise ValueError(f"{key} must be [low, high] in rad/s (two numbers), got {value!r}")
    lo, hi = float(value[0]), float(value[1])
    if not 0 < lo < hi:
        raise ValueError(f"{key} must satisfy 0 < low < high")
    return lo, hi


@dataclass(frozen=True)
class Tolerances:
    """What a comparison's claim allows; a spec may set each (docs/spec.md, comparisons).

    band: frequencies (rad/s) over which the MUAD and cost tests apply; None means the
        MUAD band 0.1-10 rad/s narrowed to the fit ranges of the two sides (where the
        analyst has said the data are good), or 0.1-10 rad/s for bare responses.
    coherence_threshold: points where either response is below it are not compared.
    require_muad: a difference leaving the MUAD envelopes fails the claim.
    muad_sigma: a point leaves an envelope only by more than this many sigma of the
        difference's random error.
    muad_min_points: the fewest adjacent grid points that make a band outside an envelope.
    spread_fraction: the A-vs-B cost may be at most this fraction of the smallest cost
        between two flight conditions named in ``spread``.
    param_rel / param_abs: a resolvable parameter difference larger than this fraction
        of the baseline value / this absolute amount fails the claim (a number for every
        parameter or a mapping parameter -> number). Without either, resolvable
        differences are reported only, except for model_validation where they fail.
    criteria_rel: a resolvable criterion value difference larger than this fraction of
        the baseline value fails the claim (None: reported only).
    allow_level_change: a criterion Level differing between the sides does not fail.
    required_band: model_following: the band (rad/s) in which following must be accurate;
        None: the whole compared band.
    """

    band: tuple[float, float] | None = None
    coherence_threshold: float = 0.6
    require_muad: bool = True
    muad_sigma: float = 2.0
    muad_min_points: int = 2
    spread_fraction: float = 0.25
    param_rel: float | Mapping[str, float] | None = None
    param_abs: float | Mapping[str, float] | None = None
    criteria_rel: float | None = None
    allow_level_change: bool = False
    required_band: tuple[float, float] | None = None

    @classmethod
    def from_mapping(cls, values: Mapping[str, object], coherence_threshold: float) -> Tolerances:
        """Tolerances from a spec mapping; ValueError/TypeError name the bad key."""
        known = {f.name for f in fields(cls)}
        bad = sorted(set(values) - known)
        if bad:
            raise ValueError(f"unknown tolerance {bad[0]!r}")
        kwargs: dict[str, object] = {"coherence_threshold": coherence_threshold}
        kwargs.update(values)
        for key in ("band", "required_band"):
            kwargs[key] = _band(kwargs.get(key), key)
        for key in ("param_rel", "param_abs"):
            kwargs[key] = _per_param(kwargs.get(key), key)
        for key in ("coherence_threshold", "muad_sigma", "spread_fraction", "criteria_rel"):
            v = kwargs.get(key)
            if v is not None and (not _is_number(v) or v < 0):  # type: ignore[operator]
                raise ValueError(f"{key} must be a finite number >= 0, got {v!r}")
        for key in ("require_muad", "allow_level_change"):
            if not isinstance(kwargs.get(key, True), bool):
                raise ValueError(f"{key} must be true or false")
        mp = kwargs.get("muad_min_points", 2)
        if isinstance(mp, bool) or not isinstance(mp, int) or mp < 1:
            raise ValueError("muad_min_points must be an integer >= 1")
        return cls(**kwargs)  # type: ignore[arg-type]

    def param_allowance(self, name: str, baseline: float) -> float | None:
        """The largest difference of ``name`` this comparison allows (None: no tolerance)."""
        allowed: list[float] = []
        for tol, scale in ((self.param_rel, abs(baseline)), (self.param_abs, 1.0)):
            v = tol.get(name) if isinstance(tol, Mapping) else tol
            if v is not None:
                allowed.append(float(v) * scale)
        return max(allowed) if allowed else None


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


def _cap(s: str) -> str:
    return s[0].upper() + s[1:] if s else s


@dataclass
class _Channel:
    baseline: FrequencyResponse
    candidate: FrequencyResponse
    ratio: ResponseRatio
    test: EnvelopeTest | None

    @property
    def label(self) -> str:
        return f"{self.candidate.name}/{self.baseline.name}"


def _channel_details(ch: _Channel) -> dict[str, object]:
    t = ch.test
    r = ch.ratio
    resolved = None
    if r.gain_sigma_db is not None and r.omega.size:
        gs = np.where(np.isfinite(r.gain_sigma_db), r.gain_sigma_db, 0.0)
        ps = np.where(np.isfinite(r.phase_sigma_deg), r.phase_sigma_deg, 0.0)  # type: ignore[arg-type]
        resolved = int(np.sum((np.abs(r.gain_db) > 2 * gs) | (np.abs(r.phase_deg) > 2 * ps)))
    return {
        "baseline_response": ch.baseline.name,
        "candidate_response": ch.candidate.name,
        "n_points": int(r.omega.size),
        "omega_range": [float(r.omega[0]), float(r.omega[-1])] if r.omega.size else [],
        "inside_muad": None if t is None else t.inside,
        "muad_worst_fraction": None if t is None else t.worst_fraction,
        "accurate_bands": [] if t is None else [list(b) for b in t.accurate_bands],
        "outside_bands": {} if t is None else {k: [list(b) for b in v]
                                               for k, v in t.outside_bands.items()},
        "accurate_bands_estimate": [] if t is None else [list(b) for b in t.raw_accurate_bands],
        "outside_bands_estimate": {} if t is None else {k: [list(b) for b in v]
                                                        for k, v in t.raw_outside_bands.items()},
        "n_points_difference_resolved": resolved,
    }


def _following_sentence(ch: _Channel, required: tuple[float, float] | None) -> tuple[str, bool]:
    """'Channel q_tifs/q_model: following is accurate from ...; the error exceeds ...', ok.

    Following is judged on the estimate (a band where the error leaves an envelope is
    not called accurate even when the excursion is within the random error); the
    sentence also says where the excursion exceeds the random error.
    """
    t = ch.test
    assert t is not None
    acc = t.raw_accurate_bands
    s = f"Channel {ch.label}: following is accurate " + (bands_text(acc) if acc else "nowhere")
    for name, bands in t.raw_outside_bands.items():
        s += f"; the error exceeds the {name} envelope {bands_text(bands)}"
        beyond = t.outside_bands.get(name)
        s += (f" (by more than its 2-sigma random error {bands_text(beyond)})" if beyond else
              " (within its 2-sigma random error)")
    w0, w1 = float(t.omega[0]), float(t.omega[-1])
    s += f" (common coherent band {w0:.2f}-{w1:.2f} rad/s)"
    if required is None:
        return s + ".", not t.raw_outside_bands
    lo, hi = required
    # the grid need not hold the band's end points exactly: allow one 10 % step
    lo_c, hi_c = max(lo, w0), min(hi, w1)
    if w0 > lo * 1.1 or w1 < hi / 1.1:
        return s + (f"; the data do not cover the required band {lo:g}-{hi:g} rad/s "
                    "coherently."), False
    ok = any(a <= lo_c * 1.0001 and b >= hi_c * 0.9999 for a, b in acc)
    return s + (f"; the required band {lo:g}-{hi:g} rad/s is "
                + ("inside the envelopes." if ok else "not inside the envelopes throughout.")), ok


def compare(
    *,
    id: str,
    kind: str,
    baseline: Side,
    candidate: Side,
    spread: Sequence[Side] = (),
    tolerances: Tolerances | None = None,
) -> Comparison:
    """Make the A-vs-B argument of ``kind`` and return it with a verdict and its reasons."""
    if kind not in KINDS:
        raise ValueError(f"unknown comparison kind {kind!r}; known: {', '.join(KINDS)}")
    tol = tolerances or Tolerances()
    wanted = tol.band if tol.band is not None else _default_band(baseline, candidate)
    reasons: list[str] = []
    ok = True
    details: dict[str, object] = {
        "claim": CLAIMS[kind], "band": list(wanted), "muad_note": MUAD_NOTE,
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
        r = response_ratio(rb, rc, coherence_threshold=tol.coherence_threshold, band=wanted)
        test = None
        if _band_of(r.omega, wanted) is not None:
            test = envelope_test(r.omega, r.gain_db, r.phase_deg, r.gain_sigma_db,
                                 r.phase_sigma_deg, n_sigma=tol.muad_sigma,
                                 min_points=tol.muad_min_points)
        channels.append(_Channel(rb, rc, r, test))
    details["channels"] = [_channel_details(ch) for ch in channels]
    main = channels[0]
    ratio = main.ratio
    band = _band_of(ratio.omega, wanted)
    if band is None:
        reasons.append(
            f"No common coherent band: {baseline.id} and {candidate.id} are not both coherent "
            f"(gamma^2 >= {tol.coherence_threshold:g}) over any useful part of "
            f"{wanted[0]:g}-{wanted[1]:g} rad/s, so nothing can be claimed."
        )
        return Comparison(id, kind, baseline.id, candidate.id, "fail", tuple(reasons),
                          ratio.omega, ratio.gain_db, ratio.phase_deg, None, (), details)

    # 1-2: ratio against MUAD, every channel
    inside_all = True
    for ch in channels:
        if ch.test is None:
            reasons.append(f"{ch.label}: no common coherent band, not compared.")
            inside_all = False
            if tol.require_muad:
                ok = False
            continue
        if kind == "model_following":
            sentence, ch_ok = _following_sentence(ch, tol.required_band)
            reasons.append(sentence)
            inside_all &= ch.test.inside
            ok &= ch_ok
            continue
        prefix = f"Channel {ch.label}: " if n_ch > 1 else ""
        reasons.append(prefix + (ch.test.sentence() if prefix else _cap(ch.test.sentence())) + ".")
        inside_all &= ch.test.inside
        if tol.require_muad and not ch.test.inside:
            ok = False
    assert main.test is not None
    details["muad_worst_fraction"] = main.test.worst_fraction
    details["accurate_bands"] = [list(b) for b in main.test.accurate_bands]
    details["outside_bands"] = {k: [list(b) for b in v] for k, v in main.test.outside_bands.items()}

    # 3: the spread between flight conditions
    cost_ab = seed_cost(ratio.gain_db, ratio.phase_deg, ratio.omega, band)
    details["difference_cost"] = cost_ab
    details["cost_band"] = list(band)
    ok &= _spread_test(baseline, candidate, spread, tol, band, cost_ab, reasons, details)

    # 4: parameters and criteria against what the data resolve
    diffs: tuple[ParamDifference, ...] = ()
    if baseline.fit is not None and candidate.fit is not None:
        diffs = parameter_differences(baseline.fit, candidate.fit)
        ok &= _param_test(kind, diffs, tol, reasons)
    crit = criteria_differences(baseline.checks, candidate.checks, baseline.fit, candidate.fit)
    details["criteria"] = [d.as_dict() for d in crit]
    ok &= _criteria_test(crit, tol, baseline.id, candidate.id, reasons)

    verdict = "pass" if ok else "fail"
    claim = CLAIMS[kind]
    reasons.insert(0, f"Claim: {claim} ({candidate.id} against {baseline.id}): "
                      + ("it holds." if ok else "it does not hold."))
    if kind in ("redesign_transparency", "same_type_rating"):
        details["summary"] = ("no perceptible difference" if ok else
                              "a perceptible or resolvable difference beyond the tolerances")
    reasons.append(MUAD_NOTE)
    return Comparison(id, kind, baseline.id, candidate.id, verdict, tuple(reasons),
                      ratio.omega, ratio.gain_db, ratio.phase_deg, inside_all, diffs, details)


def _spread_test(baseline: Side, candidate: Side, spread: Sequence[Side], tol: Tolerances,
                 band: tuple[float, float], cost_ab: float, reasons: list[str],
                 details: dict[str, object]) -> bool:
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
        small = bool(frac <= tol.spread_fraction)
        reasons.append(
            f"The {baseline.id} vs {candidate.id} difference (cost {cost_ab:.2f} over "
            f"{band[0]:.2f}-{band[1]:.2f} rad/s) is {frac:.2f}x the smallest difference between "
            f"flight conditions ({a} vs {b}, cost {c_min:.2f}); "
            + ("it is minimal compared with the spread between flight conditions."
               if small else f"that is more than the {tol.spread_fraction:g}x allowed.")
        )
        return small
    if spread:
        reasons.append("The spread between flight conditions could not be measured (no "
                       "common coherent band covering the comparison band).")
    elif np.isfinite(cost_ab):
        reasons.append(f"The difference has cost {cost_ab:.2f} over {band[0]:.2f}-"
                       f"{band[1]:.2f} rad/s (no other flight conditions named for the "
                       "spread test).")
    return True


def _param_test(kind: str, diffs: Sequence[ParamDifference], tol: Tolerances,
                reasons: list[str]) -> bool:
    ok = True
    for d in diffs:
        if not d.significant:
            continue
        rel = d.difference / d.baseline if d.baseline else float("inf")
        allowed = tol.param_allowance(d.name, d.baseline)
        if allowed is None:
            too_big = kind == "model_validation"
            tail = (", which the model does not reproduce." if too_big else
                    " (no tolerance set: reported only).")
        else:
            too_big = abs(d.difference) > allowed
            tail = (f", beyond the {allowed:.3g} allowed." if too_big else
                    f", within the {allowed:.3g} allowed.")
        reasons.append(
            f"Parameter {d.name} moved from {d.baseline:.4g} to {d.candidate:.4g} "
            f"({100 * rel:+.1f} %), more than the data resolve (+/-{d.resolvable:.2g})" + tail
        )
        ok &= not too_big
    if diffs and not any(d.significant for d in diffs):
        moved = max(diffs, key=lambda d: abs(d.difference) / d.resolvable
                    if d.resolvable and math.isfinite(d.resolvable) else 0.0)
        reasons.append("No LOES parameter difference exceeds what the data can resolve "
                       f"(2 sigma); the largest relative to it is {moved.name} "
                       f"{moved.baseline:.4g} vs {moved.candidate:.4g} "
                       f"(+/-{moved.resolvable:.2g}).")
    return ok


def _criteria_test(crit: Sequence[CriterionDifference], tol: Tolerances, baseline: str,
                   candidate: str, reasons: list[str]) -> bool:
    ok = True
    for d in crit:
        reasons.append(describe(d, baseline, candidate))
        if d.level_changed and not tol.allow_level_change:
            ok = False
        if tol.criteria_rel is not None:
            for v in d.moved:
                if abs(v.relative) > tol.criteria_rel:
                    reasons.append(f"Criterion {d.criterion}: {v.name} changed by "
                                   f"{100 * v.relative:+.1f} %, beyond the "
                                   f"{100 * tol.criteria_rel:g} % allowed.")
                    ok = False
    return ok
