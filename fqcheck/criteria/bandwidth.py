"""Bandwidth and phase delay of pitch attitude theta/F, straight from a frequency response.

Definitions (Hoh; MIL-STD-1797A App. A 4.2.1.2 (D); the Dryden BandwidthEst.m and
NASA-CR-179654 pp. 8-9 give the same):

- w_180: the lowest frequency where the phase of theta/F is -180 deg;
- w_BW,phase: where the phase is -135 deg (phase margin 45 deg);
- w_BW,gain: below w_180, where the gain is 6 dB above the gain at w_180 (gain margin 6 dB);
- w_BW: rate-response types the lesser of the two, attitude-command types the phase
  bandwidth (no source found for the attitude rule; it is the option's documented choice);
  gain-limited (w_BW,gain < w_BW,phase) is a PIO warning;
- tau_p = -(phi(2 w_180) + 180) / (57.3 * 2 w_180) [s], phase in deg, w in rad/s, with the
  exact 180/pi for 57.3 (0.007 % apart), so that the Gibson phase rate between w_180 and
  2 w_180 is exactly 720 tau_p deg/Hz. Note: for theta/F = K e^(-tau s)/s this gives
  tau_p = tau/2 (the phase falls 90 deg between w_180 = pi/(2 tau) and 2 w_180).

theta/F = (q/F)/(j w) when the response is of pitch rate. Only points with coherence
>= ``options.coherence_threshold`` (default 0.6) are used; the phase is unwrapped over them
(first point on the branch (-270, 90] deg) and every crossing is interpolated linearly in
log w. Level regions in the (w_BW, tau_p) plane: Category A only, the NASA Dryden
toolbox's curves (set ``bandwidth-dryden``, tagged unverified, so a check on them is
advisory); supply your own polygons for a real check or for Categories B and C.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fqcheck.criteria._common import (
    boundaries_for,
    finish,
    level_alternatives,
    level_name,
    not_evaluated,
    polygon_level,
    polygon_regions,
    region_levels,
)
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, FrequencyData, Options
from fqcheck.criteria.verdict import BoundaryRef, Verdict

ID = "bandwidth"
TITLE = "Pitch attitude bandwidth and phase delay (w_BW, tau_p), gain-limited PIO flag"
REFERENCES = (
    "MIL-STD-1797A App. A 4.2.1.2 (D) (definitions)",
    "Hoh and Hodgkinson, AGARD-CP-333 (Category A regions, NASA Dryden digitisation)",
)
PREFIXES = ("bandwidth",)
__all__ = ["bandwidth_parameters", "evaluate", "level_regions", "polygon_level"]
DEG_PER_RAD = 180.0 / math.pi


@dataclass(frozen=True)
class AttitudeResponse:
    """theta/F on the coherent points: omega (rad/s), gain (dB), unwrapped phase (deg)."""

    omega: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray


def attitude_response(data: FrequencyData, threshold: float) -> AttitudeResponse:
    """theta/F on the points with coherence >= threshold, phase unwrapped over them."""
    keep = np.isfinite(data.H) & (np.abs(data.H) > 0)
    if data.coherence is not None:
        keep &= data.coherence >= threshold
    w = data.omega[keep]
    H = data.attitude()[keep]
    ph = np.degrees(np.unwrap(np.angle(H))) if len(H) else np.zeros(0)
    if len(ph):
        ph = ph - 360.0 * math.floor((ph[0] + 270.0) / 360.0)  # first point in [-270, 90)
    return AttitudeResponse(w, 20.0 * np.log10(np.abs(H)), ph)


def _first_crossing(logw: np.ndarray, y: np.ndarray, level: float) -> float:
    """The lowest log-frequency where y reaches ``level`` (linear in log w), NaN if never."""
    for i in range(len(y) - 1):
        a, b = y[i] - level, y[i + 1] - level
        if a == 0.0:
            return float(logw[i])
        if a * b < 0.0:
            t = a / (a - b)
            return float(logw[i] + t * (logw[i + 1] - logw[i]))
    if len(y) and y[-1] == level:
        return float(logw[-1])
    return math.nan


def _interp(logw: np.ndarray, y: np.ndarray, x: float) -> float:
    if not len(logw) or x < logw[0] - 1e-12 or x > logw[-1] + 1e-12:
        return math.nan
    return float(np.interp(x, logw, y))


@dataclass(frozen=True)
class BandwidthParameters:
    """The bandwidth-criterion numbers; NaN where not defined, ``reason`` says why."""

    omega_180: float
    omega_bw_phase: float
    omega_bw_gain: float
    gain_180_db: float
    phase_2w180_deg: float
    tau_p: float
    phase_rate_deg_per_hz: float
    omega_min: float
    omega_max: float
    reason: str = ""


def bandwidth_parameters(data: FrequencyData, threshold: float = 0.6) -> BandwidthParameters:
    """w_180, w_BW,phase, w_BW,gain, tau_p and phase rate of theta/F (see module doc)."""
    r = attitude_response(data, threshold)
    nan = math.nan
    if len(r.omega) < 2:
        return BandwidthParameters(nan, nan, nan, nan, nan, nan, nan, nan, nan,
                                   reason=f"fewer than 2 points with coherence >= {threshold:g}.")
    logw = np.log(r.omega)
    wmin, wmax = float(r.omega[0]), float(r.omega[-1])
    l180 = _first_crossing(logw, r.phase_deg, -180.0)
    l135 = _first_crossing(logw, r.phase_deg, -135.0)
    w135 = math.exp(l135) if math.isfinite(l135) else nan
    if not math.isfinite(l180):
        return BandwidthParameters(
            nan, w135, nan, nan, nan, nan, nan, wmin, wmax,
            reason=(f"the phase of theta/F does not cross -180 deg within the coherent data "
                    f"({wmin:.3g}-{wmax:.3g} rad/s, phase {r.phase_deg.max():.0f} to "
                    f"{r.phase_deg.min():.0f} deg)."))
    w180 = math.exp(l180)
    g180 = _interp(logw, r.gain_db, l180)
    # gain bandwidth: search down from w_180 for the gain g180 + 6 dB
    below = r.omega < w180
    lw = np.append(logw[below], l180)[::-1]
    g = np.append(r.gain_db[below], g180)[::-1]
    lgain = _first_crossing(lw, g, g180 + 6.0)
    wgain = math.exp(lgain) if math.isfinite(lgain) else nan
    phi2 = _interp(logw, r.phase_deg, l180 + math.log(2.0))
    reason = ""
    if math.isfinite(phi2):
        tau_p = -(phi2 + 180.0) / (DEG_PER_RAD * 2.0 * w180)
        # Gibson average phase rate between w_180 and 2 w_180, deg/Hz
        rate = -(phi2 + 180.0) / (w180 / (2.0 * math.pi))
    else:
        tau_p = rate = nan
        reason = (f"2 w_180 = {2 * w180:.3g} rad/s lies beyond the coherent data "
                  f"(up to {wmax:.3g} rad/s): no phase delay.")
    if not math.isfinite(wgain) and not reason:
        reason = (f"the gain never reaches 6 dB above its value at w_180 between "
                  f"{wmin:.3g} rad/s and w_180: no gain bandwidth.")
    return BandwidthParameters(w180, w135, wgain, g180, phi2, tau_p, rate, wmin, wmax, reason)


def level_regions(bset: BoundarySet, options: Options) -> dict[int, BoundaryRef]:
    """The (w_BW, tau_p) Level polygons for the category: {level: BoundaryRef}."""
    return polygon_regions(bset, "bandwidth", options)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    if inputs.response is None:
        return not_evaluated(id, ID, inputs, options,
                             "bandwidth needs a frequency response (q/F or theta/F); none given.")
    bp = bandwidth_parameters(inputs.response, options.coherence_threshold)
    values = {k: float(v) for k, v in bp.__dict__.items() if k != "reason"}
    values = {k: v for k, v in values.items() if math.isfinite(v)}
    if not math.isfinite(bp.omega_180) or not math.isfinite(bp.tau_p):
        return not_evaluated(id, ID, inputs, options, bp.reason, values=values)
    if options.response_type == "attitude":
        w_bw = bp.omega_bw_phase
    else:
        if not math.isfinite(bp.omega_bw_gain):
            return not_evaluated(id, ID, inputs, options, bp.reason, values=values)
        w_bw = min(bp.omega_bw_phase, bp.omega_bw_gain)
    if not math.isfinite(w_bw):
        return not_evaluated(id, ID, inputs, options,
                             "the phase of theta/F does not reach -135 deg in the data.",
                             values=values)
    gain_limited = math.isfinite(bp.omega_bw_gain) and bp.omega_bw_gain < bp.omega_bw_phase
    values.update(omega_bw=w_bw, gain_limited=1.0 if gain_limited else 0.0)
    regions = level_regions(bset, options)
    details: dict[str, object] = {
        "label": inputs.label, "category": options.category,
        "response_type": options.response_type,
        "coherence_threshold": options.coherence_threshold,
        "x": w_bw, "y": bp.tau_p,
    }
    warnings = []
    if gain_limited:
        warnings.append(
            f"gain-limited: w_BW,gain {bp.omega_bw_gain:.3g} < w_BW,phase "
            f"{bp.omega_bw_phase:.3g} rad/s (PIO warning)")
    details["warnings"] = warnings
    if not regions:
        return not_evaluated(
            id, ID, inputs, options,
            f"the boundary set has no bandwidth Level regions for Category {options.category} "
            "(none found in any source); supply polygons bandwidth.<CAT>.level_<n>.region.",
            values=values, details=details)
    levels = region_levels(regions, ("omega_bw", "tau_p"))
    point = {"omega_bw": w_bw, "tau_p": bp.tau_p}
    level = levels.level(point)
    margin, munits, per = levels.margin(point, options.required_level,
                                        {"omega_bw": "rad/s", "tau_p": "s"})
    if per:
        details["margins"] = per
    reason = f"{level_name(level)} (required: Level {options.required_level})"
    if warnings:
        reason += "; " + "; ".join(warnings)
    v = Verdict(
        id=id, criterion=ID, subject=inputs.subject, subject_kind=inputs.subject_kind,
        values=values, passed=level <= options.required_level, level=level,
        required_level=options.required_level, margin=margin,
        margin_units=munits if margin is not None else "",
        boundaries=levels.refs(), level_uncertain=None, reason=reason, details=details,
    )
    return finish(v, levels.deciding(point, level), options,
                  level_alternatives(levels, point, options.required_level, level))
