"""The human-like pilot: sweep plans, half-cycles, the record timeline and hand remnant."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import signal

from .constants import INTERNAL_HZ


@dataclass(frozen=True)
class SweepPlan:
    """How a pilot flies one frequency sweep (column force in lb).

    Two long cycles at ``low_period_s``, then cycles whose nominal frequency
    rises by ``ratio_low`` per cycle up to ``omega_knee`` and by ``ratio_high``
    per cycle up to ``omega_end``, then ``top_cycles`` more at ``omega_end``.
    Amplitude: ``amp_low`` up to ``omega_start``, log-linear to ``amp_mid`` at
    ``mid_band[0]``, held to ``mid_band[1]``, log-linear to ``amp_high`` at
    ``omega_end``.
    """

    low_period_s: float = 17.0
    n_low_cycles: int = 2
    omega_start: float = 0.5
    omega_knee: float = 8.0
    omega_end: float = 12.0
    ratio_low: float = 1.2
    ratio_high: float = 1.08
    top_cycles: int = 0
    amp_low: float = 3.0
    amp_mid: float = 10.0
    amp_high: float = 12.0
    mid_band: tuple[float, float] = (1.5, 5.0)
    jitter: float = 0.08  # sd of the relative frequency error of each half-cycle
    drift: float = 0.12  # sd of the amplitude random walk (AR(1), per half-cycle)
    pull_push: float = 1.12  # pull half-cycles larger than push half-cycles
    skew: float = 0.15  # sd of the reversal skew exponent (log)
    pause_prob: float = 0.08  # chance of a short hold after a half-cycle below pause_below
    pause_below: float = 3.0
    pause_s: tuple[float, float] = (0.3, 1.2)

    def amplitude(self, omega: float) -> float:
        lo, hi = self.mid_band

        def loglin(w: float, w0: float, a0: float, w1: float, a1: float) -> float:
            f = (math.log(w) - math.log(w0)) / (math.log(w1) - math.log(w0))
            return math.exp(math.log(a0) + f * (math.log(a1) - math.log(a0)))

        if omega <= self.omega_start:
            return self.amp_low
        if omega < lo:
            return loglin(omega, self.omega_start, self.amp_low, lo, self.amp_mid)
        if omega <= hi:
            return self.amp_mid
        return loglin(min(omega, self.omega_end), hi, self.amp_mid, self.omega_end, self.amp_high)

    def nominal_frequencies(self) -> list[float]:
        """Nominal frequency (rad/s) of every full cycle of the sweep."""
        w = [2 * math.pi / self.low_period_s] * self.n_low_cycles
        f = self.omega_start
        while f < self.omega_end:
            w.append(f)
            f *= self.ratio_low if f < self.omega_knee else self.ratio_high
        w.extend([self.omega_end] * (self.top_cycles + 1))
        return w


@dataclass(frozen=True)
class HalfCycle:
    duration_s: float
    amplitude: float  # signed peak force, lb (0 for a hold)
    skew: float = 1.0  # shape sin(pi tau^skew), tau in [0, 1]


def pilot_sweep(plan: SweepPlan, rng: np.random.Generator) -> list[HalfCycle]:
    """Half-cycles of one piloted sweep, starting with a pull."""
    out: list[HalfCycle] = []
    drift = 0.0
    sign = 1.0
    for w in plan.nominal_frequencies():
        for _ in range(2):
            w_k = w * math.exp(plan.jitter * rng.standard_normal())
            drift = 0.7 * drift + plan.drift * rng.standard_normal()
            amp = plan.amplitude(w) * math.exp(drift) * (plan.pull_push if sign > 0 else 1.0)
            out.append(HalfCycle(math.pi / w_k, sign * amp,
                                 math.exp(plan.skew * rng.standard_normal())))
            sign = -sign
            if w < plan.pause_below and rng.random() < plan.pause_prob:
                out.append(HalfCycle(float(rng.uniform(*plan.pause_s)), 0.0))
    return out


def pull_and_release(force_lb: float, hold_s: float, ramp_s: float = 1.0,
                     release_s: float = 0.3) -> list[HalfCycle]:
    """A phugoid excitation: ramp to a steady pull, hold, release (then hands off)."""

    # rendered as: rising quarter-sine, hold, falling quarter-sine
    return [HalfCycle(ramp_s, force_lb, -1.0), HalfCycle(hold_s, force_lb, -2.0),
            HalfCycle(release_s, force_lb, -3.0)]


def render_half_cycles(cycles: Sequence[HalfCycle], t0: float, time_s: np.ndarray) -> np.ndarray:
    """Force time history (lb) of ``cycles`` starting at ``t0`` on the grid ``time_s``."""
    f = np.zeros_like(time_s)
    start = t0
    for c in cycles:
        end = start + c.duration_s
        i0, i1 = np.searchsorted(time_s, [start, end])
        tau = (time_s[i0:i1] - start) / c.duration_s
        if c.skew == -1.0:  # ramp up
            f[i0:i1] = c.amplitude * np.sin(0.5 * math.pi * tau)
        elif c.skew == -2.0:  # hold
            f[i0:i1] = c.amplitude
        elif c.skew == -3.0:  # release
            f[i0:i1] = c.amplitude * np.cos(0.5 * math.pi * tau)
        elif c.amplitude:
            f[i0:i1] = c.amplitude * np.sin(math.pi * tau**c.skew)
        start = end
    return f


def total_duration(cycles: Sequence[HalfCycle]) -> float:
    return float(sum(c.duration_s for c in cycles))


def lowpass_noise(rng: np.random.Generator, n: int, sd: float, omega: float) -> np.ndarray:
    """Stationary first-order low-pass noise (corner ``omega`` rad/s), standard deviation ``sd``."""
    h = 1.0 / INTERNAL_HZ
    a = math.exp(-omega * h)
    e = rng.standard_normal(n) * sd * math.sqrt(1 - a * a)
    zi = np.array([a * sd * rng.standard_normal()])
    y, _ = signal.lfilter([1.0], [1.0, -a], e, zi=zi)
    return np.asarray(y)


@dataclass(frozen=True)
class Trim:
    """Hands on, no input: trim (or the pause between sweeps)."""

    duration_s: float


@dataclass(frozen=True)
class Sweep:
    plan: SweepPlan
    label: str = "sweep"


@dataclass(frozen=True)
class PullRelease:
    """Phugoid excitation: pull ``force_lb`` for ``hold_s``, release, hands off ``free_s``."""

    force_lb: float
    hold_s: float
    free_s: float
    label: str = "pull_release"


Event = Trim | Sweep | PullRelease


def render_timeline(timeline: Sequence[Event], rng: np.random.Generator
                    ) -> tuple[np.ndarray, np.ndarray, list[dict[str, object]]]:
    """Internal time grid, pilot force (lb, no remnant) and the event table."""
    pieces: list[tuple[float, list[HalfCycle]]] = []
    events: list[dict[str, object]] = []
    t = 0.0
    for ev in timeline:
        if isinstance(ev, Trim):
            events.append({"event": "trim", "start_s": t, "end_s": t + ev.duration_s})
            t += ev.duration_s
        elif isinstance(ev, Sweep):
            cyc = pilot_sweep(ev.plan, rng)
            d = total_duration(cyc)
            w = ev.plan.nominal_frequencies()
            events.append({"event": ev.label, "start_s": t, "end_s": t + d,
                           "omega_min": min(w), "omega_max": max(w), "half_cycles": len(cyc)})
            pieces.append((t, cyc))
            t += d
        else:
            cyc = pull_and_release(ev.force_lb, ev.hold_s)
            d = total_duration(cyc)
            events.append({"event": ev.label, "start_s": t, "release_s": t + d,
                           "end_s": t + d + ev.free_s, "force_lb": ev.force_lb})
            pieces.append((t, cyc))
            t += d + ev.free_s
    n = math.floor(t * INTERNAL_HZ + 1e-9) + 1
    time_s = np.arange(n) / INTERNAL_HZ
    force = np.zeros(n)
    for t0, cyc in pieces:
        force += render_half_cycles(cyc, t0, time_s)
    for e in events:
        for k in ("start_s", "end_s", "release_s"):
            if k in e:
                e[k] = round(float(e[k]), 3)  # type: ignore[arg-type]
    return time_s, force, events
