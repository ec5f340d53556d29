"""A difference (gain dB, phase deg) against the MUAD envelopes, allowing for its random error.

At each frequency the exceedance of each envelope is

    e_upper = x - E_upper(omega),   e_lower = E_lower(omega) - x    (x = gain dB or phase deg)

A point is *outside* an envelope when e > n_sigma * sigma (sigma the 1-sigma random
error of x; unknown counts as 0): it leaves the envelope by more than the data can
resolve. A point with 0 < e <= n_sigma * sigma is *unresolved* (outside on the
estimate, inside within its random error). Bands are contiguous runs of at least
``min_points`` grid points, so one stray point is reported but is not a band.
The envelopes are MIL-STD-1797A's MUAD (criteria.md s3); their use for differences
between two data sets is not validated (seed, "Model Following Appraisal").
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fqcheck.compare.ratio import contiguous_bands
from fqcheck.criteria.muad import muad_envelopes

ENVELOPE_NAMES = ("upper gain", "lower gain", "upper phase", "lower phase")


@dataclass(frozen=True)
class EnvelopeTest:
    """The outcome of a difference against the MUAD envelopes."""

    omega: np.ndarray
    inside: bool  # no band outside any envelope by more than the random error
    worst_fraction: float  # largest |x| / |envelope| on the estimate (1 = on the envelope)
    worst_what: str  # "gain" or "phase"
    worst_value: float
    worst_omega: float
    accurate_bands: list[tuple[float, float]]  # rad/s, inside every envelope (within noise)
    outside_bands: dict[str, list[tuple[float, float]]]  # envelope name -> bands
    raw_outside_bands: dict[str, list[tuple[float, float]]]  # on the estimate, noise ignored
    raw_accurate_bands: list[tuple[float, float]]  # inside every envelope on the estimate
    n_outside_raw: int  # points outside on the estimate (ignoring the random error)
    n_unresolved: int  # of those, points inside within n_sigma random error
    n_isolated: int  # points outside beyond the random error but not part of a band
    state: list[str] = field(default_factory=list)  # per point: inside/unresolved/<envelope>

    def sentence(self) -> str:
        """One sentence (no final full stop) saying where the difference lies."""
        val = (f"{self.worst_value:+.2f} dB" if self.worst_what == "gain"
               else f"{self.worst_value:+.1f} deg")
        lo, hi = float(self.omega[0]), float(self.omega[-1])
        largest = (f"largest: {self.worst_what} {val} at {self.worst_omega:.2f} rad/s, "
                   f"{100 * self.worst_fraction:.0f} % of the envelope")
        if self.inside:
            s = (f"the difference lies inside the MUAD envelopes from {lo:.2f} to {hi:.2f} "
                 f"rad/s ({largest})")
            if self.raw_outside_bands:
                s += "; on the estimate it leaves " + "; ".join(
                    f"the {name} envelope {bands_text(b)}"
                    for name, b in self.raw_outside_bands.items())
                s += ", by less than its 2-sigma random error"
            elif self.n_outside_raw:
                s += (f"; {self.n_outside_raw} single point(s) outside on the estimate "
                      "(no band)")
            return s
        parts = [f"the {name} envelope {bands_text(b)}"
                 for name, b in self.outside_bands.items() if b]
        return ("the difference leaves " + "; ".join(parts)
                + f" by more than its random error ({largest})")


def bands_text(bands: list[tuple[float, float]]) -> str:
    """'from 0.30 to 2.50 rad/s and from 6.1 to 9.0 rad/s'."""
    return " and ".join(f"from {_num(a)} to {_num(b)} rad/s" for a, b in bands)


def _num(x: float) -> str:
    return f"{x:.2f}" if x < 10 else f"{x:.1f}"


def envelope_test(
    omega: np.ndarray,
    gain_db: np.ndarray,
    phase_deg: np.ndarray,
    gain_sigma_db: np.ndarray | None = None,
    phase_sigma_deg: np.ndarray | None = None,
    *,
    n_sigma: float = 2.0,
    min_points: int = 2,
) -> EnvelopeTest:
    """Test a difference against the MUAD envelopes (see the module docstring)."""
    w = np.asarray(omega, dtype=float)
    up_g, lo_g, up_p, lo_p = muad_envelopes(w)
    n = w.size

    def allow(sig: np.ndarray | None) -> np.ndarray:
        if sig is None:
            return np.zeros(n)
        a = np.asarray(sig, dtype=float)
        return n_sigma * np.where(np.isfinite(a), a, 0.0)

    ag, ap = allow(gain_sigma_db), allow(phase_sigma_deg)
    exceed = {
        "upper gain": gain_db - up_g, "lower gain": lo_g - gain_db,
        "upper phase": phase_deg - up_p, "lower phase": lo_p - phase_deg,
    }
    allowance = {"upper gain": ag, "lower gain": ag, "upper phase": ap, "lower phase": ap}
    raw = np.zeros(n, dtype=bool)
    beyond = {k: exceed[k] > allowance[k] for k in ENVELOPE_NAMES}
    for k in ENVELOPE_NAMES:
        raw |= exceed[k] > 0
    any_beyond = np.zeros(n, dtype=bool)
    for k in ENVELOPE_NAMES:
        any_beyond |= beyond[k]
    outside_bands = {k: contiguous_bands(w, beyond[k], min_points=min_points)
                     for k in ENVELOPE_NAMES}
    raw_bands = {k: contiguous_bands(w, exceed[k] > 0, min_points=min_points)
                 for k in ENVELOPE_NAMES}
    raw_in_band = np.zeros(n, dtype=bool)
    for k in ENVELOPE_NAMES:
        for a, b in raw_bands[k]:
            raw_in_band |= (w >= a) & (w <= b)
    in_band = np.zeros(n, dtype=bool)
    for k in ENVELOPE_NAMES:
        for a, b in outside_bands[k]:
            in_band |= (w >= a) & (w <= b)
    accurate = ~in_band
    state = []
    for i in range(n):
        hit = [k for k in ENVELOPE_NAMES if beyond[k][i]]
        state.append(hit[0] if hit else ("unresolved" if raw[i] else "inside"))

    frac_g = np.where(gain_db >= 0, gain_db / up_g, gain_db / lo_g)
    frac_p = np.where(phase_deg >= 0, phase_deg / up_p, phase_deg / lo_p)
    frac = np.maximum(frac_g, frac_p)
    i = int(np.argmax(frac)) if n else 0
    what = "gain" if n and frac_g[i] >= frac_p[i] else "phase"
    return EnvelopeTest(
        omega=w,
        inside=not any(outside_bands.values()) if n else False,
        worst_fraction=float(frac[i]) if n else float("nan"),
        worst_what=what,
        worst_value=float(gain_db[i] if what == "gain" else phase_deg[i]) if n else float("nan"),
        worst_omega=float(w[i]) if n else float("nan"),
        accurate_bands=contiguous_bands(w, accurate, min_points=min_points),
        outside_bands={k: v for k, v in outside_bands.items() if v},
        raw_outside_bands={k: v for k, v in raw_bands.items() if v},
        raw_accurate_bands=contiguous_bands(w, ~raw_in_band, min_points=min_points),
        n_outside_raw=int(np.sum(raw)),
        n_unresolved=int(np.sum(raw & ~any_beyond)),
        n_isolated=int(np.sum(any_beyond & ~in_band)),
        state=state,
    )
