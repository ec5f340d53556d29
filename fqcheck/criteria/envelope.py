"""An envelope claim: a difference (gain dB, phase deg) inside the MUAD envelopes over a band.

The difference x(omega) is known at the coherent grid points of the required band with
a simultaneous confidence band (:mod:`fqcheck.criteria.bands`: the F-distribution
confidence circles of the frequency responses, Bonferroni over every point). Then

    fail           at some point the band lies wholly outside an envelope
    pass           every point of the required band has coherent data and the band lies
                   inside all four envelopes at every point
    inconclusive   otherwise: a part of the required band without coherent data, or a
                   band that straddles an envelope somewhere

No point is ignored: a single point outside is enough to fail, a single incoherent point
in the required band enough to withhold a pass. The envelopes are MIL-STD-1797A's MUAD
(:func:`fqcheck.criteria.muad.muad_envelopes`); their use for differences between two data
sets is not validated (seed, "Model Following Appraisal").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fqcheck.criteria.bands import DifferenceBand
from fqcheck.criteria.confidence import FAIL, INCONCLUSIVE, PASS, more_data_text

ENVELOPE_NAMES = ("upper gain", "lower gain", "upper phase", "lower phase")
_TOL = 1e-9


def runs(omega: np.ndarray, mask: np.ndarray) -> list[tuple[float, float]]:
    """[(first, last) omega] of every run of True in ``mask`` (a single point is a run)."""
    out: list[tuple[float, float]] = []
    m = np.asarray(mask, dtype=bool)
    i = 0
    while i < m.size:
        if not m[i]:
            i += 1
            continue
        j = i
        while j + 1 < m.size and m[j + 1]:
            j += 1
        out.append((float(omega[i]), float(omega[j])))
        i = j + 1
    return out


def bands_text(bands: list[tuple[float, float]]) -> str:
    """'from 0.30 to 2.50 rad/s and at 6.1 rad/s'."""
    return " and ".join(f"at {_num(a)} rad/s" if a == b else f"from {_num(a)} to {_num(b)} rad/s"
                        for a, b in bands)


def _num(x: float) -> str:
    return f"{x:.2f}" if x < 10 else f"{x:.1f}"


def uncovered_parts(grid_omega: np.ndarray, tested: np.ndarray,
                    band: tuple[float, float]) -> list[tuple[float, float]]:
    """The parts of ``band`` (rad/s) the tested points do not cover: runs of grid points
    without coherent data, and the band's ends beyond the grid (one 10 % step allowed)."""
    grid = np.asarray(grid_omega, dtype=float)
    lo, hi = band
    inside = grid[(grid >= lo * (1 - 1e-12)) & (grid <= hi * (1 + 1e-12))]
    have = np.isin(inside, np.asarray(tested, dtype=float))
    out = runs(inside, ~have)
    if inside.size == 0:
        return [band]
    if inside[0] > lo * 1.1:
        if out and out[0][0] == inside[0]:
            out[0] = (lo, out[0][1])  # one part: the band's end and the first grid points
        else:
            out.insert(0, (lo, float(inside[0])))
    if inside[-1] < hi / 1.1:
        if out and out[-1][1] == inside[-1]:
            out[-1] = (out[-1][0], hi)
        else:
            out.append((float(inside[-1]), hi))
    return out


@dataclass(frozen=True)
class EnvelopeClaim:
    """The outcome of a difference against the MUAD envelopes over a required band."""

    outcome: str
    confidence: float
    required_band: tuple[float, float]
    omega: np.ndarray  # the points tested (coherent, inside the required band)
    gain_db: np.ndarray
    phase_deg: np.ndarray
    band: DifferenceBand  # the simultaneous confidence band at those points
    uncovered: list[tuple[float, float]]  # parts of the band without coherent data
    outside: dict[str, list[tuple[float, float]]]  # the band wholly outside an envelope
    straddling: dict[str, list[tuple[float, float]]]  # the band across an envelope
    estimate_outside: dict[str, list[tuple[float, float]]]  # the estimate itself outside
    worst_fraction: float  # largest |x| / |envelope| on the estimate (1: on the envelope)
    worst_what: str
    worst_value: float
    worst_omega: float
    factor: float  # more data needed to resolve the straddling points (inf: cannot)
    state: list[str] = field(default_factory=list)  # per point: inside / straddles / <env>

    @property
    def inside(self) -> bool:
        return self.outcome == PASS

    def sentence(self) -> str:
        """One sentence (no full stop) saying what the data show."""
        pct = f"{100 * self.worst_fraction:.0f} %" if math.isfinite(self.worst_fraction) else "-"
        if self.omega.size == 0:
            return (f"no coherent data in the required band {self.required_band[0]:g}-"
                    f"{self.required_band[1]:g} rad/s")
        val = (f"{self.worst_value:+.2f} dB" if self.worst_what == "gain"
               else f"{self.worst_value:+.1f} deg")
        largest = (f"largest on the estimate: {self.worst_what} {val} at "
                   f"{self.worst_omega:.2f} rad/s, {pct} of the envelope")
        conf = f"{100 * self.confidence:g} %"
        lo, hi = self.required_band
        if self.outcome == FAIL:
            parts = [f"the {name} envelope {bands_text(b)}" for name, b in self.outside.items()]
            return (f"the difference's {conf} confidence band lies wholly outside "
                    + "; ".join(parts) + f" ({largest})")
        if self.outcome == PASS:
            w_lo, w_hi = float(self.omega.min()), float(self.omega.max())
            over = (f"{lo:g}-{hi:g} rad/s" if w_lo <= lo * (1 + 1e-9) and w_hi >= hi * (1 - 1e-9)
                    else f"{w_lo:.3g}-{w_hi:.3g} rad/s, the part of the required {lo:g}-{hi:g} "
                    "rad/s the data's frequency grid covers")
            return (f"the difference's {conf} confidence band lies inside the MUAD envelopes "
                    f"throughout {over} ({largest})")
        why = []
        if self.uncovered:
            why.append(f"no coherent data {bands_text(self.uncovered)}")
        for name, b in self.straddling.items():
            why.append(f"the {conf} band straddles the {name} envelope {bands_text(b)}")
        return ("inconclusive over " + f"{lo:g}-{hi:g} rad/s: " + "; ".join(why)
                + f" ({largest})")

    def summary(self) -> str:
        """The sentence in brief (no full stop): which envelopes, over which span."""
        if self.omega.size == 0 or self.outcome == PASS:
            return self.sentence()
        pct = f"{100 * self.confidence:g} %"
        worst = (f"{100 * self.worst_fraction:.0f} % of the envelope on the estimate"
                 if math.isfinite(self.worst_fraction) else "")

        def span(groups: dict[str, list[tuple[float, float]]]) -> str:
            lo = min(b[0] for bands in groups.values() for b in bands)
            hi = max(b[1] for bands in groups.values() for b in bands)
            names = ", ".join(groups)
            return f"the {names} envelope{'s' if len(groups) > 1 else ''} " + (
                f"at {_num(lo)} rad/s" if lo == hi else f"between {_num(lo)} and {_num(hi)} rad/s")

        if self.outcome == FAIL:
            return f"the {pct} band of the difference lies outside {span(self.outside)} ({worst})"
        parts = []
        if self.straddling:
            parts.append(f"the {pct} band of the difference crosses {span(self.straddling)}")
        if self.uncovered:
            parts.append(f"no coherent data {bands_text(self.uncovered)}")
        return "; ".join(parts) + (f" ({worst})" if worst else "")

    def resolve(self) -> str:
        """What would resolve an inconclusive claim (empty otherwise)."""
        if self.outcome != INCONCLUSIVE:
            return ""
        out = []
        if self.uncovered:
            out.append(f"coherent data {bands_text(self.uncovered)} (a sweep with more input "
                       "there, or a required band without it)")
        if self.straddling:
            if self.estimate_outside:
                out.append("the estimate itself lies outside "
                           + "; ".join(f"the {n} envelope {bands_text(b)}"
                                       for n, b in self.estimate_outside.items())
                           + ": more data would most likely show a difference")
            else:
                more = more_data_text(self.factor)
                if more:
                    out.append(f"{more}, for the random error to clear the envelopes")
                elif not np.isfinite(self.factor):
                    out.append("more data: the random error is too large to bound")
        return "; ".join(out)


def envelope_claim(
    omega: np.ndarray,
    gain_db: np.ndarray,
    phase_deg: np.ndarray,
    band: DifferenceBand,
    envelopes: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    *,
    required_band: tuple[float, float],
    grid_omega: np.ndarray | None = None,
    confidence: float,
) -> EnvelopeClaim:
    """Judge a difference, with its simultaneous confidence ``band``, against envelopes
    ``(upper_gain_db, lower_gain_db, upper_phase_deg, lower_phase_deg)`` at ``omega``
    (see the module docstring).

    ``omega`` holds the coherent points; those inside ``required_band`` are tested.
    ``grid_omega`` is the whole grid they came from (default: ``omega``), so the band's
    parts without coherent data are found.
    """
    w = np.asarray(omega, dtype=float)
    lo, hi = required_band
    sel = (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))
    w = w[sel]
    g = np.asarray(gain_db, dtype=float)[sel]
    p = np.asarray(phase_deg, dtype=float)[sel]
    b = band.select(sel)
    n = w.size
    ug, lg, up, lp = (np.asarray(e, dtype=float)[sel] for e in envelopes)
    grid = w if grid_omega is None else np.asarray(grid_omega, dtype=float)
    uncovered = uncovered_parts(grid, w, required_band)

    # per envelope: the estimate, the band's edge nearer to the envelope side and the far
    # edge, all as excursions beyond the envelope (positive: outside)
    p_lo, p_hi = p - b.phase_half_deg, p + b.phase_half_deg
    exc = {"upper gain": (g - ug, b.gain_low_db - ug, b.gain_high_db - ug),
           "lower gain": (lg - g, lg - b.gain_high_db, lg - b.gain_low_db),
           "upper phase": (p - up, p_lo - up, p_hi - up),
           "lower phase": (lp - p, lp - p_hi, lp - p_lo)}
    outside_mask, straddle_mask, est_out_mask = {}, {}, {}
    with np.errstate(invalid="ignore"):
        for name in ENVELOPE_NAMES:
            est, near, far = exc[name]
            outside_mask[name] = near > _TOL
            straddle_mask[name] = ~(far <= _TOL) & ~outside_mask[name]
            est_out_mask[name] = est > _TOL
    any_out = np.zeros(n, dtype=bool)
    any_straddle = np.zeros(n, dtype=bool)
    for name in ENVELOPE_NAMES:
        any_out |= outside_mask[name]
        any_straddle |= straddle_mask[name]
    if n == 0:
        outcome = INCONCLUSIVE
    elif any_out.any():
        outcome = FAIL
    elif any_straddle.any() or uncovered:
        outcome = INCONCLUSIVE
    else:
        outcome = PASS

    # more data: the band's half-width falls as 1/sqrt(averages); for it to clear the
    # envelope the record must grow by (half-width / margin)^2 at the worst point
    factor = 1.0
    for name in ENVELOPE_NAMES:
        est, _, far = exc[name]
        for j in np.flatnonzero(straddle_mask[name]):
            margin, width = float(-est[j]), float(far[j] - est[j])
            factor = max(factor, (width / margin) ** 2 if margin > 0 else np.inf)

    with np.errstate(divide="ignore", invalid="ignore"):
        frac_g = np.where(g >= 0, g / ug, g / lg)
        frac_p = np.where(p >= 0, p / up, p / lp)
    frac = np.maximum(frac_g, frac_p) if n else np.zeros(0)
    i = int(np.nanargmax(frac)) if n and np.any(np.isfinite(frac)) else 0
    what = "gain" if n and frac_g[i] >= frac_p[i] else "phase"
    state = []
    for k in range(n):
        hit = [name for name in ENVELOPE_NAMES if outside_mask[name][k]]
        state.append(hit[0] if hit else ("straddles" if any_straddle[k] else "inside"))

    def bands(masks: dict[str, np.ndarray]) -> dict[str, list[tuple[float, float]]]:
        return {k: runs(w, m) for k, m in masks.items() if m.any()}

    return EnvelopeClaim(
        outcome=outcome, confidence=confidence, required_band=required_band,
        omega=w, gain_db=g, phase_deg=p, band=b,
        uncovered=uncovered, outside=bands(outside_mask), straddling=bands(straddle_mask),
        estimate_outside=bands(est_out_mask),
        worst_fraction=float(frac[i]) if n else math.nan, worst_what=what,
        worst_value=float(g[i] if what == "gain" else p[i]) if n else math.nan,
        worst_omega=float(w[i]) if n else math.nan,
        factor=factor if outcome == INCONCLUSIVE and any_straddle.any() else 1.0,
        state=state,
    )
