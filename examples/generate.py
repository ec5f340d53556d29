#!/usr/bin/env python3
"""Simulator of piloted frequency sweeps: the example campaigns and their truth.

    python examples/generate.py [campaign ...] [--out DIR]

writes, for each campaign, ``DIR/<campaign>/*.csv`` (the flight-test records),
``truth.yaml`` (the generating truth, machine-readable) and ``README.md`` (the
same truth as tables). ``DIR`` defaults to this folder; with no campaign named,
all are written. The output is reproducible byte for byte (fixed seed per
record, fixed number formats).

How a record is made (details in each campaign README):

1. The pilot: a column force built from half-cycles (trim, two long
   low-frequency cycles with small inputs, then rising frequency with
   period-to-period jitter, amplitude drift, pull/push asymmetry, skewed
   reversals, occasional holds; return to trim) plus a small low-pass hand
   remnant. See :func:`pilot_sweep` and :func:`render_half_cycles`.
2. Continuous linear dynamics, simulated at ``INTERNAL_HZ`` (1 kHz) with
   ``scipy.signal.lsim(..., interp=True)``: exact for an input that is
   piecewise linear between the 1 ms samples (first-order hold). Pure delays
   are whole numbers of 1 ms samples, applied as exact shifts.
3. Turbulence: a Dryden vertical gust (MIL-F-8785C form) filtered from white
   noise, entering the airframe as a gust angle of attack on the aerodynamic
   terms (not the kinematic ones), started from its stationary distribution.
4. Sensors: delay, white noise, quantisation, then sampling (every n-th 1 ms
   sample, no anti-alias filter) at 50 Hz (10 Hz for the MD-11 databus).

This script imports numpy, scipy, pyyaml and fqcheck's TransferFunctionModel
only; the truth it documents is computed here, independently of fqcheck.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from scipy import linalg, optimize, signal

HERE = Path(__file__).resolve().parent
if str(HERE.parent) not in sys.path:  # run as a script from a checkout
    sys.path.insert(0, str(HERE.parent))

from fqcheck.data.models import TransferFunctionModel  # noqa: E402

G = 9.80665  # m/s^2
FT = 0.3048  # m per ft
LB_PER_KG = 2.20462
DEG = 180.0 / math.pi
INTERNAL_HZ = 1000
SIG_DIGITS = 6


# --------------------------------------------------------------------------- models


@dataclass(frozen=True)
class FeelSystem:
    """Column feel system, position per force.

    delta/F = K_s w^2 e^(-T s) / (s^2 + 2 zeta w s + w^2)   [in/lb]

    K_s is the static gain (in/lb). Seed Eq. 6 writes K e^(-T s)/(...), so its
    K = K_s w^2 (``eq6_K``).
    """

    static_gain_in_per_lb: float
    omega: float
    zeta: float
    delay_s: float = 0.0

    @property
    def eq6_K(self) -> float:
        return self.static_gain_in_per_lb * self.omega**2

    def model(self) -> TransferFunctionModel:
        w = self.omega
        return TransferFunctionModel(
            (self.eq6_K,), (1.0, 2 * self.zeta * w, w * w), self.delay_s
        )


@dataclass(frozen=True)
class Airframe:
    """Design targets of a linear longitudinal airframe (stability axes, level flight).

    States x = [u (m/s), alpha (rad), q (rad/s), theta (rad)], input delta (the
    column in inches, or the elevator in deg), gust angle of attack alpha_g (rad):

        u'     = X_u u + X_a (alpha + alpha_g) - g theta
        alpha' = (Z_u u + Z_a (alpha + alpha_g) + Z_d delta) / V + q
        q'     = M_a (alpha + alpha_g) + M_q q + M_d delta
        theta' = q
        nz     = -(Z_u u + Z_a (alpha + alpha_g) + Z_d delta) / g   (incremental, g, up)

    with delta delayed by ``delay_s``. The derivatives are solved in closed form
    (:func:`derivatives`) so that the modes are exactly (omega_ph, zeta_ph) and
    (omega_sp, zeta_sp), and 1/T_theta2 is exact for Z_d = 0; X_a fixes
    1/T_theta1. M_d gives ``nz_per_unit`` g per input unit in the short-period
    quasi-steady state; Z_d = lever_m * M_d (tail lift, lever = k_y^2 / l_t).
    """

    V_tas_mps: float
    omega_sp: float
    zeta_sp: float
    inv_T_theta2: float
    omega_ph: float
    zeta_ph: float
    X_alpha: float  # m/s^2 per rad
    nz_per_unit: float  # g per input unit (short-period quasi-steady)
    delay_s: float = 0.0
    lever_m: float = 0.0

    def derivatives(self) -> dict[str, float]:
        return derivatives(self)


def _theta_zero_product(it1: float, it2: float) -> tuple[float, float]:
    return it1 + it2, it1 * it2


def derivatives(a: Airframe) -> dict[str, float]:
    """Derivatives with exact modes and exact 1/T_theta2 (also with tail lift Z_d).

    Z_d moves only the zeros, so the closed form of :func:`_derivatives` is
    re-solved with a corrected design 1/T_theta2 (fixed-point iteration) until
    the q/delta zero equals ``inv_T_theta2``.
    """
    it2 = a.inv_T_theta2
    d = _derivatives(a, it2)
    for _ in range(60):
        if not a.lever_m:
            break
        got = _theta2_zero(a, d)
        if abs(got - a.inv_T_theta2) < 1e-13:
            break
        it2 += a.inv_T_theta2 - got
        d = _derivatives(a, it2)
    return d


def _theta2_zero(a: Airframe, d: dict[str, float]) -> float:
    """1/T_theta2: minus the more negative zero of theta/delta, tail lift included."""
    V = a.V_tas_mps
    Xu, Xa, zu, za = d["X_u"], d["X_alpha"], d["Z_u"] / V, d["Z_alpha"] / V
    Md, zd = d["M_delta"], d["Z_delta"] / V
    # theta/delta numerator (Cramer's rule): Md (s - Xu)(s - za) - Md Xa zu + Ma zd (s - Xu)
    Ma = d["M_alpha"]
    num = np.polyadd(Md * np.polymul([1.0, -Xu], [1.0, -za]), [-Md * Xa * zu])
    num = np.polyadd(num, Ma * zd * np.array([1.0, -Xu]))
    r = np.roots(num)
    return float(-np.min(r.real))


def _derivatives(a: Airframe, it2_design: float) -> dict[str, float]:
    """Dimensional derivatives that give the airframe's design modes exactly.

    Characteristic polynomial s^4 + c3 s^3 + c2 s^2 + c1 s + c0 of the model in
    :class:`Airframe` (with Z_d = 0, theta zeros s^2 + a s + b):

        c3 = a - M_q,  c2 = -M_a - M_q a + b,  c1 = M_a X_u - M_q b,  c0 = M_a g z_u

    with z_u = Z_u / V, X_u + z_a = -a, X_u z_a - X_a z_u = b. Given the modes and
    1/T_theta2, 1/T_theta1 is found (brentq) so that X_a takes its design value.
    """
    c = np.polymul(
        [1.0, 2 * a.zeta_ph * a.omega_ph, a.omega_ph**2],
        [1.0, 2 * a.zeta_sp * a.omega_sp, a.omega_sp**2],
    )
    c3, c2, c1, c0 = c[1:]
    V = a.V_tas_mps

    def solve(it1: float) -> dict[str, float]:
        sa, pb = _theta_zero_product(it1, it2_design)
        Mq = sa - c3
        Ma = -c2 - Mq * sa + pb
        Xu = (c1 + Mq * pb) / Ma
        zu = c0 / (Ma * G)
        za = -sa - Xu
        Xa = (Xu * za - pb) / zu
        return {"X_u": Xu, "X_alpha": Xa, "Z_u": zu * V, "Z_alpha": za * V, "M_alpha": Ma,
                "M_q": Mq, "inv_T_theta1_design": it1}

    it1 = optimize.brentq(lambda x: solve(x)["X_alpha"] - a.X_alpha, 1e-5, 0.6, xtol=1e-14)
    d = solve(it1)
    d["M_delta"] = a.nz_per_unit * G * a.omega_sp**2 / (V * a.inv_T_theta2)
    d["Z_delta"] = a.lever_m * d["M_delta"]
    return d


AIRFRAME_OUTPUTS = ("q", "theta", "alpha", "nz", "V_tas")  # deg/s, deg, deg, g, m/s


def airframe_ss(a: Airframe) -> signal.StateSpace:
    """State space, inputs [delta, alpha_g (rad)], outputs AIRFRAME_OUTPUTS (incremental).

    The alpha output is the vane angle: body alpha plus the gust angle.
    """
    d = derivatives(a)
    V = a.V_tas_mps
    Xu, Xa, Zu, Za = d["X_u"], d["X_alpha"], d["Z_u"], d["Z_alpha"]
    Ma, Mq, Md, Zd = d["M_alpha"], d["M_q"], d["M_delta"], d["Z_delta"]
    A = np.array([
        [Xu, Xa, 0.0, -G],
        [Zu / V, Za / V, 1.0, 0.0],
        [0.0, Ma, Mq, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ])
    B = np.array([[0.0, Xa], [Zd / V, Za / V], [Md, Ma], [0.0, 0.0]])
    C = np.array([
        [0.0, 0.0, DEG, 0.0],
        [0.0, 0.0, 0.0, DEG],
        [0.0, DEG, 0.0, 0.0],
        [-Zu / G, -Za / G, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
    ])
    D = np.array([[0.0, 0.0], [0.0, 0.0], [0.0, DEG], [-Zd / G, -Za / G], [0.0, 0.0]])
    return signal.StateSpace(A, B, C, D)


def channel_tf(ss: signal.StateSpace, output: int, inp: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Transfer function (num, den) of one output of a state space, leading zeros trimmed."""
    num, den = signal.ss2tf(ss.A, ss.B, ss.C, ss.D, input=inp)
    n = np.asarray(num[output], dtype=float)
    n[np.abs(n) < 1e-12 * max(1.0, float(np.max(np.abs(n))))] = 0.0
    n = np.trim_zeros(n, "f")
    return n, np.asarray(den, dtype=float)


def second_order(root: complex) -> tuple[float, float]:
    """(omega, zeta) of a complex root of s^2 + 2 zeta omega s + omega^2."""
    w = abs(root)
    return float(w), float(-root.real / w)


def eq4_truth(a: Airframe) -> dict[str, float]:
    """Seed Eq. 4 parameters of q/delta and Eq. 5 zeros of nz/delta, exact from the model."""
    ss = airframe_ss(a)
    poles = np.linalg.eigvals(ss.A)
    poles = poles[np.argsort(np.abs(poles))]
    w_ph, z_ph = second_order(poles[0])
    w_sp, z_sp = second_order(poles[2])
    qn, _ = channel_tf(ss, 0)
    qz = np.roots(qn)
    qz = np.sort(qz[np.abs(qz) > 1e-9].real)[::-1]  # drop the zero at s = 0
    nn, _ = channel_tf(ss, 3)
    nz_zeros = np.roots(nn)
    V = a.V_tas_mps
    it2 = float(-qz[1])
    n_alpha = V / G * it2
    d = derivatives(a)
    out = {
        "K_q": float(qn[0]),
        "omega_ph": w_ph, "zeta_ph": z_ph,
        "omega_sp": w_sp, "zeta_sp": z_sp,
        "inv_T_theta1": float(-qz[0]), "inv_T_theta2": it2,
        "tau_s": a.delay_s,
        "n_alpha_g_per_rad": n_alpha,
        "CAP": w_sp**2 / n_alpha,
        "omega_sp_T_theta2": w_sp / it2,
        "K_nz": float(nn[0]),
        "inv_T_nz": sorted(float(-z.real) for z in nz_zeros),
        "nz_zeros_imag": sorted(float(abs(z.imag)) for z in nz_zeros),
    }
    out.update({f"deriv_{k}": float(v) for k, v in d.items()})
    return out


def dryden_w(sigma_mps: float, L_m: float, V_mps: float) -> signal.StateSpace:
    """Dryden vertical gust w_g (m/s) from unit white noise:

        H(s) = k (1 + sqrt(3) T s) / (1 + T s)^2,   T = L/V

    k is set so the stationary variance of w_g is sigma^2 when the filter is
    driven by discrete white noise of variance INTERNAL_HZ (unit two-sided PSD).
    """
    T = L_m / V_mps
    ss = signal.tf2ss([math.sqrt(3) * T, 1.0], [T * T, 2 * T, 1.0])
    A, B, C, D = (np.asarray(m, dtype=float) for m in ss)
    P = linalg.solve_continuous_lyapunov(A, -B @ B.T)
    var = float((C @ P @ C.T)[0, 0])
    k = sigma_mps / math.sqrt(var)
    return signal.StateSpace(A, B, k * C, k * D)


# --------------------------------------------------------------------------- the pilot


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


# --------------------------------------------------------------------------- simulation


def delay_samples(delay_s: float) -> int:
    n = round(delay_s * INTERNAL_HZ)
    if abs(n - delay_s * INTERNAL_HZ) > 1e-9:
        raise ValueError(f"delay_s={delay_s} is not a whole number of 1/{INTERNAL_HZ} s")
    return n


def shift(y: np.ndarray, delay_s: float) -> np.ndarray:
    """y(t - delay), holding the first value before the record starts."""
    n = delay_samples(delay_s)
    if n == 0:
        return y.copy()
    return np.concatenate([np.full(n, y[0]), y[:-n]])


def simulate_tf(model: TransferFunctionModel, time_s: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Response from rest of a rational transfer function times a whole-sample delay."""
    _, y, _ = signal.lsim(signal.lti(list(model.num), list(model.den)), shift(u, model.delay_s),
                          time_s - time_s[0], interp=True)
    return np.asarray(y, dtype=float)


def simulate_airframe(a: Airframe, time_s: np.ndarray, delta: np.ndarray,
                      gust: TurbulenceSpec, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Airframe (plus Dryden filter) driven by the delayed input and white noise.

    Returns incremental outputs AIRFRAME_OUTPUTS and the gust angle 'alpha_g' (deg).
    """
    ac = airframe_ss(a)
    dr = dryden_w(gust.sigma_w_mps, gust.L_w_m, a.V_tas_mps)
    V = a.V_tas_mps
    n_a, n_d = ac.A.shape[0], dr.A.shape[0]
    # augmented: x = [airframe, dryden]; alpha_g = w_g / V = (C_d x_d + D_d e) / V
    A = np.block([[ac.A, ac.B[:, 1:2] @ dr.C / V], [np.zeros((n_d, n_a)), dr.A]])
    B = np.block([[ac.B[:, 0:1], ac.B[:, 1:2] @ dr.D / V], [np.zeros((n_d, 1)), dr.B]])
    C = np.block([[ac.C, ac.D[:, 1:2] @ dr.C / V], [np.zeros((1, n_a)), dr.C * DEG / V]])
    D = np.block([[ac.D[:, 0:1], ac.D[:, 1:2] @ dr.D / V], [np.zeros((1, 1)), dr.D * DEG / V]])
    P = linalg.solve_continuous_lyapunov(dr.A, -dr.B @ dr.B.T)
    x0 = np.zeros(n_a + n_d)
    x0[n_a:] = np.linalg.cholesky(P + 1e-15 * np.eye(n_d)) @ rng.standard_normal(n_d)
    white = rng.standard_normal(len(time_s)) * math.sqrt(INTERNAL_HZ)
    u = np.column_stack([shift(delta, a.delay_s), white])
    _, y, _ = signal.lsim(signal.StateSpace(A, B, C, D), u, time_s - time_s[0], X0=x0,
                          interp=True)
    names = (*AIRFRAME_OUTPUTS, "alpha_g")
    return {n: np.asarray(y[:, i], dtype=float) for i, n in enumerate(names)}


@dataclass(frozen=True)
class TurbulenceSpec:
    sigma_w_mps: float
    L_w_m: float = 533.4  # 1750 ft, MIL-F-8785C Dryden above 2000 ft


@dataclass(frozen=True)
class Sensor:
    """Measurement: value(t - delay) + N(0, noise_sd^2), rounded to lsb, plus offset,
    limited to ``full_scale`` (a transducer or databus word range: +/- that value)."""

    noise_sd: float
    lsb: float = 0.0
    delay_s: float = 0.0
    offset: float = 0.0
    full_scale: float | None = None


def measure(y: np.ndarray, s: Sensor, rng: np.random.Generator, step: int) -> np.ndarray:
    """Sample the 1 kHz signal every ``step`` samples through the sensor."""
    v = shift(y, s.delay_s)[::step] + s.offset
    v = v + s.noise_sd * rng.standard_normal(len(v))
    if s.lsb:
        v = np.round(v / s.lsb) * s.lsb
    if s.full_scale is not None:
        v = np.clip(v, -s.full_scale, s.full_scale)
    return v


# --------------------------------------------------------------------------- truth helpers


def seed_cost(h_ref: np.ndarray, h_fit: np.ndarray) -> np.ndarray:
    """Residuals of seed Eq. 3: gain (dB) and sqrt(0.02) x phase (deg), unwrapped."""
    g = 20 * np.log10(np.abs(h_ref)) - 20 * np.log10(np.abs(h_fit))
    p = np.unwrap(np.angle(h_ref)) - np.unwrap(np.angle(h_fit))
    p = np.degrees(p)
    p -= 360.0 * np.round(np.mean(p) / 360.0)
    return np.concatenate([g, math.sqrt(0.02) * p])


def equivalent_fit(h_ref: Callable[[np.ndarray], np.ndarray],
                   form: Callable[[np.ndarray, np.ndarray], np.ndarray],
                   x0: Sequence[float], omega_range: tuple[float, float],
                   names: Sequence[str]) -> dict[str, float]:
    """LOES-equivalent parameters of an analytic response (seed Eq. 3, 20 log points)."""
    w = np.logspace(math.log10(omega_range[0]), math.log10(omega_range[1]), 20)
    hr = h_ref(w)
    sol = optimize.least_squares(lambda x: seed_cost(hr, form(w, x)), np.asarray(x0, float),
                                 xtol=1e-13, ftol=1e-13, gtol=1e-13)
    out = {n: float(v) for n, v in zip(names, sol.x, strict=True)}
    out["cost"] = float(np.sum(sol.fun**2))
    return out


def eq4_response(w: np.ndarray, K: float, w_ph: float, z_ph: float, w_sp: float, z_sp: float,
                 it1: float, it2: float, tau: float) -> np.ndarray:
    s = 1j * w
    return (K * s * (s + it1) * (s + it2) * np.exp(-tau * s)
            / ((s * s + 2 * z_ph * w_ph * s + w_ph**2) * (s * s + 2 * z_sp * w_sp * s + w_sp**2)))


def bandwidth(h: Callable[[np.ndarray], np.ndarray]) -> dict[str, float | None]:
    """Bandwidth and phase delay of a pitch-attitude response (phase -135/-180 deg).

    omega_BW_phase where phase = -135 deg; omega_180 where phase = -180 deg;
    omega_BW_gain where the gain is 6 dB above the gain at omega_180;
    tau_p = -(phase(2 omega_180) + 180) / (57.3 * 2 omega_180).
    """
    w = np.logspace(-2, 2, 40001)
    hw = h(w)
    ph = np.degrees(np.unwrap(np.angle(hw)))
    ph -= 360.0 * np.round(ph[0] / 360.0)  # attitude responses start near 0 deg at low frequency
    gain = 20 * np.log10(np.abs(hw))

    def crossing(y: np.ndarray, level: float) -> float | None:
        idx = np.nonzero((y[:-1] - level) * (y[1:] - level) <= 0)[0]
        if not len(idx):
            return None
        i = int(idx[0])
        return float(np.interp(level, [y[i + 1], y[i]], [w[i + 1], w[i]]))

    w180 = crossing(ph, -180.0)
    w135 = crossing(ph, -135.0)
    if w180 is None:  # e.g. a bare airframe without delay: phase never reaches -180 deg
        return {"omega_180": None, "omega_BW_phase": w135, "omega_BW_gain": None,
                "tau_p_s": None}
    g180 = float(np.interp(w180, w, gain))
    # gain bandwidth: the lowest frequency above which gain stays < g180 + 6 dB
    above = np.nonzero(gain >= g180 + 6.0)[0]
    wg = float(w[above[-1]]) if len(above) else float("nan")
    p2 = float(np.interp(2 * w180, w, ph))
    return {"omega_180": w180, "omega_BW_phase": w135, "omega_BW_gain": wg,
            "tau_p_s": -(p2 + 180.0) / (57.3 * 2 * w180)}


def tf_dict(num: Sequence[float], den: Sequence[float], delay: float) -> dict[str, object]:
    return {"num": [sig(v) for v in num], "den": [sig(v) for v in den], "delay_s": sig(delay)}


def sig(v: float, digits: int = 10) -> float:
    """A float rounded to ``digits`` significant digits (for YAML output)."""
    v = float(v)
    if v == 0 or not math.isfinite(v):
        return v
    return float(f"{v:.{digits}g}")


def rounded(obj: object, digits: int = 10) -> object:
    if isinstance(obj, float):
        return sig(obj, digits)
    if isinstance(obj, dict):
        return {k: rounded(v, digits) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [rounded(v, digits) for v in obj]
    return obj


# --------------------------------------------------------------------------- writer


def write_csv(path: Path, columns: dict[str, np.ndarray], time_decimals: int) -> None:
    """CSV with a header row; time with fixed decimals, other values SIG_DIGITS significant."""
    names = list(columns)
    t = columns[names[0]]
    lines = [",".join(names)]
    rest = [columns[n] for n in names[1:]]
    tf = f"{{:.{time_decimals}f}}"
    vf = f"{{:.{SIG_DIGITS}g}}"
    for i in range(len(t)):
        lines.append(",".join([tf.format(t[i])] + [vf.format(c[i] + 0.0) for c in rest]))
    path.write_text("\n".join(lines) + "\n", encoding="ascii")


# --------------------------------------------------------------------------- records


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


@dataclass(frozen=True)
class ControlSystem:
    """Column position (in) to elevator (deg): gearing e^(-T s) omega_a / (s + omega_a)."""

    gearing_deg_per_in: float
    omega_act: float
    delay_s: float = 0.0

    def model(self) -> TransferFunctionModel:
        return TransferFunctionModel((self.gearing_deg_per_in * self.omega_act,),
                                     (1.0, self.omega_act), self.delay_s)


@dataclass(frozen=True)
class PilotedRecord:
    """One flight-test record: a pilot flying ``timeline`` at one condition."""

    name: str
    seed: int
    condition: dict[str, object]
    feel: FeelSystem
    airframe: Airframe
    timeline: tuple[Event, ...]
    turbulence: TurbulenceSpec
    sensors: dict[str, Sensor]  # output column -> sensor, in output order after time
    sample_hz: int = 50
    remnant_lb: float = 0.25  # sd of the pilot's low-pass hand remnant
    remnant_omega: float = 12.0
    control: ControlSystem | None = None  # None: the airframe input is the column position
    pitch_damper: float = 0.0  # column-equivalent units per rad/s of q (documentation only)
    notes: str = ""


@dataclass
class Built:
    """A simulated record: the CSV columns, the event times and the truth."""

    columns: dict[str, np.ndarray]
    events: list[dict[str, object]]
    truth: dict[str, object]
    clean: dict[str, np.ndarray] = field(default_factory=dict)  # 1 kHz, noise-free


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


def build_piloted(rec: PilotedRecord) -> Built:
    """Simulate one piloted record (see the module docstring)."""
    rng = np.random.default_rng(rec.seed)
    time_s, force, events = render_timeline(rec.timeline, rng)
    force = force + lowpass_noise(rng, len(time_s), rec.remnant_lb, rec.remnant_omega)
    col_pos = simulate_tf(rec.feel.model(), time_s, force)
    delta = col_pos if rec.control is None else simulate_tf(rec.control.model(), time_s, col_pos)
    out = simulate_airframe(rec.airframe, time_s, delta, rec.turbulence, rng)
    clean = {"col_force": force, "col_pos": col_pos, **out}
    if rec.control is not None:
        clean["elevator"] = delta
    step = INTERNAL_HZ // rec.sample_hz
    cols: dict[str, np.ndarray] = {"time": time_s[::step]}
    for name, sensor in rec.sensors.items():
        cols[name] = measure(clean[name], sensor, rng, step)
    return Built(cols, events, piloted_truth(rec, events), clean)


def piloted_truth(rec: PilotedRecord, events: list[dict[str, object]]) -> dict[str, object]:
    """Everything that generated the record, with the exact transfer functions."""
    a = rec.airframe
    ss = airframe_ss(a)
    eq4 = eq4_truth(a)
    feel = rec.feel.model()
    tfs: dict[str, object] = {"col_pos/col_force": tf_dict(feel.num, feel.den, feel.delay_s)}
    inp = "col_pos" if rec.control is None else "elevator"
    for i, name in enumerate(AIRFRAME_OUTPUTS):
        num, den = channel_tf(ss, i)
        tfs[f"{name}/{inp}"] = tf_dict(num, den, a.delay_s)
    if rec.control is not None:
        cm = rec.control.model()
        tfs["elevator/col_pos"] = tf_dict(cm.num, cm.den, cm.delay_s)
    # end-to-end from the force: product of the chain
    chain = [feel] + ([] if rec.control is None else [rec.control.model()])
    for name in ("q", "theta", "nz"):
        num, den = channel_tf(ss, AIRFRAME_OUTPUTS.index(name))
        delay = a.delay_s
        for m in chain:
            num = np.polymul(num, m.num)
            den = np.polymul(den, m.den)
            delay += m.delay_s
        tfs[f"{name}/col_force"] = tf_dict(num, den, delay)

    def h(key: str) -> Callable[[np.ndarray], np.ndarray]:
        d = tfs[key]
        assert isinstance(d, dict)
        m = TransferFunctionModel(tuple(d["num"]), tuple(d["den"]), float(d["delay_s"]))
        return m.evaluate

    fixed = (eq4["omega_ph"], eq4["zeta_ph"], eq4["inv_T_theta1"], eq4["inv_T_theta2"])

    def eq4_free(w: np.ndarray, x: np.ndarray) -> np.ndarray:
        return eq4_response(w, x[0], fixed[0], fixed[1], x[1], x[2], fixed[2], fixed[3], x[3])

    e2e = equivalent_fit(h("q/col_force"), eq4_free,
                         [eq4["K_q"] * rec.feel.static_gain_in_per_lb, eq4["omega_sp"],
                          eq4["zeta_sp"], a.delay_s + 0.04], (0.1, 10.0),
                         ["K_q", "omega_sp", "zeta_sp", "tau_s"])
    airframe_truth = {k: v for k, v in eq4.items() if not k.startswith("deriv_")}
    derivs = {k[6:]: v for k, v in eq4.items() if k.startswith("deriv_")}
    if rec.pitch_damper:
        derivs["M_q_bare"] = derivs["M_q"] + derivs["M_delta"] * rec.pitch_damper
    truth: dict[str, object] = {
        "seed": rec.seed,
        "sample_hz": rec.sample_hz,
        "condition": dict(rec.condition),
        "feel": {"static_gain_in_per_lb": rec.feel.static_gain_in_per_lb,
                 "eq6_K": rec.feel.eq6_K, "omega": rec.feel.omega, "zeta": rec.feel.zeta,
                 "delay_s": rec.feel.delay_s},
        "airframe_input": inp,
        "airframe": airframe_truth,
        "derivatives": derivs,
        "end_to_end_q_col_force_equivalent": {
            **e2e, "convention": "seed Eq. 3 (K=0.02, 20 log points, 0.1-10 rad/s) on the "
            "exact q/col_force; phugoid and 1/T_theta1,2 fixed at the airframe values"},
        "bandwidth_theta_col_force": bandwidth(h("theta/col_force")),
        f"bandwidth_theta_{inp}": bandwidth(h(f"theta/{inp}")),
        "turbulence": {"model": "Dryden vertical gust w_g entering as alpha_g = w_g/V",
                       "sigma_w_mps": rec.turbulence.sigma_w_mps, "L_w_m": rec.turbulence.L_w_m},
        "pilot_remnant": {"sd_lb": rec.remnant_lb, "omega": rec.remnant_omega},
        "sensors": {n: {"noise_sd": s.noise_sd, "lsb": s.lsb, "delay_s": s.delay_s,
                        "offset": s.offset} for n, s in rec.sensors.items()},
        "events": events,
        "transfer_functions": tfs,
    }
    if rec.control is not None:
        truth["control_system"] = {"gearing_deg_per_in": rec.control.gearing_deg_per_in,
                                   "omega_act": rec.control.omega_act,
                                   "delay_s": rec.control.delay_s}
    if rec.pitch_damper:
        truth["pitch_damper_in_per_rad_s"] = rec.pitch_damper
    if rec.notes:
        truth["notes"] = rec.notes
    return truth


# --------------------------------------------------------------------------- the 717

UNITS = {"time": "s", "col_force": "lb", "col_pos": "in", "q": "deg/s", "theta": "deg",
         "nz": "g", "alpha": "deg", "V_tas": "m/s", "elevator": "deg",
         "q_model": "deg/s", "q_tifs": "deg/s", "q_command": "deg/s", "q_platform": "deg/s"}

COLUMN_DOC = {
    "time": "time from the start of the record",
    "col_force": "control column force, pull positive (the pilot's input)",
    "col_pos": "control column position, aft positive, absolute (trim offset included)",
    "q": "pitch rate, nose up positive",
    "theta": "pitch attitude, absolute (trim attitude included)",
    "nz": "normal load factor at the c.g., total (1 g in trimmed flight)",
    "alpha": "angle-of-attack vane (body alpha plus the gust angle), absolute",
    "V_tas": "true airspeed, absolute",
    "elevator": "elevator position, trailing edge up positive (a pull is positive)",
    "q_model": "pitch rate computed by the model computer",
    "q_tifs": "pitch rate of the in-flight simulator",
    "q_command": "pitch rate command to the motion platform",
    "q_platform": "pitch rate of the motion platform",
}


def _717_condition(name: str, variant: str) -> tuple[dict[str, object], Airframe, float, float,
                                                         float]:
    """(condition, airframe, force per g lb/g, alpha trim deg, gust sigma m/s) of a 717 record.

    ``variant`` 'orig' is the original-certification aircraft, 'new' the
    redesigned-column aircraft: weight, speed and c.g. close but not equal, so its
    modes differ by a percent or two.
    """
    base = {
        # alt ft, V m/s, weight lb, config, F/g lb/g, w_sp, z_sp, 1/T_th2, w_ph, z_ph,
        # X_alpha m/s^2/rad, tau s, alpha trim deg, sigma_w m/s
        "climb": (15000, 150.0, 110000, "clean, climb power", 60.0, 1.90, 0.55, 0.95, 0.090, 0.060,
                  7.0, 0.030, 3.2, 0.4),
        "cruise": (31000, 230.0, 105000, "clean, cruise", 75.0, 2.00, 0.27, 0.72, 0.055, 0.040,
                   8.0, 0.030, 2.4, 0.3),
        "approach": (6000, 85.0, 100000, "flaps 18, gear up", 45.0, 1.45, 0.62, 0.85, 0.160, 0.080,
                     5.0, 0.035, 5.5, 0.5),
        "landing": (1500, 72.0, 98000, "flaps 40, gear down", 40.0, 1.20, 0.68, 0.78, 0.190, 0.100,
                    4.0, 0.100, 6.5, 0.6),
    }[name]
    alt, V, W, cfg, fg, wsp, zsp, it2, wph, zph, xa, tau, alpha0, sw = base
    cg = 22.0
    if variant == "new":  # the redesign aircraft: lighter, a little faster, c.g. further aft
        W, V, cg = W - 3500, V + 2.0, 26.0
        wsp, zsp, it2, fg = wsp * 0.985, zsp + 0.01, it2 * 0.985, fg * 0.98
    cond = {"config": name, "configuration": cfg, "altitude_ft": alt, "V_tas_mps": V,
            "weight_lb": W, "cg_percent_mac": cg,
            "category": "B" if name in ("climb", "cruise") else "C"}
    air = Airframe(V_tas_mps=V, omega_sp=wsp, zeta_sp=zsp, inv_T_theta2=it2, omega_ph=wph,
                   zeta_ph=zph, X_alpha=xa, nz_per_unit=1.0 / (fg * 0.100), delay_s=tau,
                   lever_m=3.5)
    return cond, air, fg, alpha0, sw


def _717_sensors(alpha0: float, theta0: float, col0: float, q_delay: float,
                 with_v: bool, V: float) -> dict[str, Sensor]:
    s = {
        "col_force": Sensor(0.15, 0.05),
        "col_pos": Sensor(0.004, 0.002, offset=col0),
        "q": Sensor(0.03, 0.005, delay_s=q_delay),
        "theta": Sensor(0.01, 0.005, delay_s=q_delay, offset=theta0),
        "nz": Sensor(0.003, 0.001, offset=1.0),
        "alpha": Sensor(0.05, 0.02, offset=alpha0),
    }
    if with_v:
        s["V_tas"] = Sensor(0.15, 0.05, offset=V)
    return s


def _717_sweep_plan(force_per_g: float, omega_end: float, top_cycles: int) -> SweepPlan:
    k = force_per_g / 60.0  # the pilot aims at the same load factor: inputs scale with F/g
    return SweepPlan(omega_end=omega_end, top_cycles=top_cycles, amp_low=3.0 * k,
                     amp_mid=10.0 * k, amp_high=16.0 * k)


FEEL_717_ORIG = FeelSystem(static_gain_in_per_lb=0.100, omega=20.4, zeta=0.41, delay_s=0.004)
FEEL_717_NEW = FeelSystem(static_gain_in_per_lb=0.097, omega=19.8, zeta=0.43, delay_s=0.004)


def records_717_column() -> list[PilotedRecord]:
    recs = []
    for i, cname in enumerate(("climb", "cruise", "approach")):
        for j, variant in enumerate(("orig", "new")):
            cond, air, fg, alpha0, sw = _717_condition(cname, variant)
            plan = _717_sweep_plan(fg, omega_end=38.0, top_cycles=6)
            feel = FEEL_717_ORIG if variant == "orig" else FEEL_717_NEW
            q_delay = 0.020 if variant == "orig" else 0.012
            recs.append(PilotedRecord(
                name=f"{variant}_{cname}", seed=7170 + 10 * i + j, condition=cond, feel=feel,
                airframe=air,
                timeline=(Trim(4.0), Sweep(plan, "sweep_1"), Trim(12.0), Sweep(plan, "sweep_2"),
                          Trim(6.0)),
                turbulence=TurbulenceSpec(sw),
                sensors=_717_sensors(alpha0, alpha0, 0.6 if cname == "cruise" else 1.1, q_delay,
                                     False, air.V_tas_mps),
                notes=("original column, original-certification aircraft" if variant == "orig"
                       else "redesigned column, pre-delivery production aircraft"),
            ))
    return recs


INTRO_717_QUICK_LOOK = """
A quick look at a test point that should be re-flown (the data-quality findings
of `specs/717_quick_look.yaml`): the original 717 at the cruise condition of
`../717_column/`, but one short sweep only (the pilot was interrupted), flown in
moderate turbulence, with a column-force transducer whose range (+/- 16 lb) the
pilot's larger mid-frequency inputs exceed. A correct analysis reports that the
record is too short for a fit range starting at 0.1 rad/s, that `col_force` is
clipped, and where the coherence is low; the fit itself is then not to be trusted.
"""


def records_717_quick_look() -> list[PilotedRecord]:
    cond, air, fg, alpha0, _ = _717_condition("cruise", "orig")
    plan = SweepPlan(low_period_s=12.0, n_low_cycles=1, omega_start=0.6, omega_end=10.0,
                     ratio_low=1.3, ratio_high=1.15, amp_low=4.0 * fg / 60.0,
                     amp_mid=14.0 * fg / 60.0, amp_high=12.0 * fg / 60.0)
    sensors = _717_sensors(alpha0, alpha0, 0.6, 0.020, False, air.V_tas_mps)
    sensors["col_force"] = Sensor(0.15, 0.05, full_scale=16.0)
    return [PilotedRecord(
        name="cruise_short", seed=7300, condition=cond, feel=FEEL_717_ORIG, airframe=air,
        timeline=(Trim(3.0), Sweep(plan, "sweep_1"), Trim(3.0)),
        turbulence=TurbulenceSpec(1.8), sensors=sensors,
        notes="one short sweep in moderate turbulence; col_force transducer range +/- 16 lb",
    )]


def records_717_certification() -> list[PilotedRecord]:
    recs = []
    for i, cname in enumerate(("climb", "cruise", "approach", "landing")):
        cond, air, fg, alpha0, sw = _717_condition(cname, "orig")
        plan = _717_sweep_plan(fg, omega_end=12.0, top_cycles=4)
        turb = TurbulenceSpec(sw, 457.2 if cname == "landing" else 533.4)
        recs.append(PilotedRecord(
            name=cname, seed=7100 + i, condition=cond, feel=FEEL_717_ORIG, airframe=air,
            timeline=(Trim(4.0), Sweep(plan, "sweep_1"), Trim(12.0), Sweep(plan, "sweep_2"),
                      Trim(6.0)),
            turbulence=turb,
            sensors=_717_sensors(alpha0, alpha0, 0.6 if cname == "cruise" else 1.1, 0.020, True,
                                 air.V_tas_mps),
            notes="original certification, flying-qualities sweeps (0.37-12 rad/s nominal)",
        ))
    return recs


# Level boundaries of docs criteria table (MIL-F-8785C / MIL-STD-1797A; see
# /work/shared/reference/criteria.md section 4), used only to document expectations.
CAP_LEVELS = {"B": ((0.085, 3.6), (0.038, 10.0)), "C": ((0.16, 3.6), (0.05, 10.0))}
ZETA_LEVELS = {"B": ((0.30, 2.0), (0.20, 2.0)), "C": ((0.35, 1.30), (0.25, 2.0))}
DELAY_LEVELS = (0.10, 0.20, 0.25)


def level_in(v: float, boxes: Sequence[tuple[float, float]]) -> int:
    for i, (lo, hi) in enumerate(boxes):
        if lo <= v <= hi:
            return i + 1
    return len(boxes) + 1


def expected_levels(category: str, a: dict[str, float], tau: float) -> dict[str, int]:
    """Levels of the exact truth against the common military boundaries: CAP and zeta_sp
    of the airframe, the equivalent delay ``tau`` of the end-to-end q/col_force (the
    pilot's input: feel system and airframe delay together)."""
    return {"CAP": level_in(a["CAP"], CAP_LEVELS[category]),
            "zeta_sp": level_in(a["zeta_sp"], ZETA_LEVELS[category]),
            "equivalent_delay": next((i + 1 for i, b in enumerate(DELAY_LEVELS) if tau <= b), 4)}


def certification_tables(recs: list[object], built: list[Built]) -> str:
    rows = []
    for r, b in zip(recs, built, strict=True):
        assert isinstance(r, PilotedRecord)
        a = b.truth["airframe"]
        assert isinstance(a, dict)
        cat = str(r.condition["category"])
        e2e = b.truth["end_to_end_q_col_force_equivalent"]
        assert isinstance(e2e, dict)
        lv = expected_levels(cat, a, float(e2e["tau_s"]))
        b.truth["expected_levels"] = {"category": cat, **lv}
        rows.append([f"`{r.name}.csv`", cat, a["CAP"], lv["CAP"], a["zeta_sp"], lv["zeta_sp"],
                     e2e["tau_s"], lv["equivalent_delay"]])
    extra = ["## Expected levels (truth against the usual boundaries)\n",
             "CAP and zeta_sp boxes for the flight-phase category (B: climb, cruise; C: approach, "
             "landing) and equivalent delay L1 <= 0.10 s, L2 <= 0.20 s, L3 <= 0.25 s "
             "(MIL-F-8785C / MIL-STD-1797A values as in the project's criteria reference). "
             "Chosen so that the checks differ: cruise damping is Level 2, the landing delay "
             "(tab-driven elevator at low dynamic pressure) is Level 2, everything else Level 1.\n",
             md_table(("file", "category", "CAP", "level", "zeta_sp", "level",
                       "end-to-end tau s", "level"),
                      rows), ""]
    return piloted_tables(recs, built) + "\n" + "\n".join(extra)


INTRO_717_CERT = """
Boeing 717 original certification (seed: "Original Certification"): a
dedicated, fully instrumented flight-test aircraft, all data synchronised
(known IRU lag corrected by the analyst) and at 50 Hz, sweeps in four
conditions representative of climb, cruise, approach and landing. The
717 has an aeroboosted tab-driven elevator without augmentation: its q/col_pos
response is the airframe plus a transport delay. Use Eqs. 4 and 5 on
q/col_pos and nz/col_pos (0.1-10 rad/s) for CAP, n/alpha and zeta_sp, the
end-to-end q/col_force for the equivalent delay the pilot sees (feel system
included), and theta/col_force for bandwidth and phase delay.

- Same airframe and original column as the `orig_*` records of
  `../717_column/` (other realisations: seeds, pilot, turbulence).
- q and theta lag 0.020 s (IRU); every other channel is synchronous.
- Two flying-qualities sweeps per file (0.37 to 12 rad/s nominal, a few extra
  cycles at the top), separated by 12 s of trim.
- n/alpha = (V/g)(1/T_theta2) with V = V_tas of the condition; CAP =
  omega_sp^2/(n/alpha).
"""


# --------------------------------------------------------------------------- SIMONA and TIFS


@dataclass(frozen=True)
class ColumnRecord:
    """Piloted sweeps of a control column alone (simulator cockpit, no aircraft response)."""

    name: str
    seed: int
    feel: FeelSystem
    timeline: tuple[Event, ...]
    sensors: dict[str, Sensor]
    sample_hz: int = 50
    remnant_lb: float = 0.25
    remnant_omega: float = 12.0


def build_column(rec: ColumnRecord) -> Built:
    rng = np.random.default_rng(rec.seed)
    time_s, force, events = render_timeline(rec.timeline, rng)
    force = force + lowpass_noise(rng, len(time_s), rec.remnant_lb, rec.remnant_omega)
    clean = {"col_force": force, "col_pos": simulate_tf(rec.feel.model(), time_s, force)}
    step = INTERNAL_HZ // rec.sample_hz
    cols = {"time": time_s[::step]}
    cols.update({n: measure(clean[n], s, rng, step) for n, s in rec.sensors.items()})
    fm = rec.feel.model()
    truth = {"seed": rec.seed, "sample_hz": rec.sample_hz,
             "feel": {"static_gain_in_per_lb": rec.feel.static_gain_in_per_lb,
                      "eq6_K": rec.feel.eq6_K, "omega": rec.feel.omega, "zeta": rec.feel.zeta,
                      "delay_s": rec.feel.delay_s},
             "pilot_remnant": {"sd_lb": rec.remnant_lb, "omega": rec.remnant_omega},
             "sensors": _sensor_truth(rec.sensors), "events": events,
             "transfer_functions": {"col_pos/col_force": tf_dict(fm.num, fm.den, fm.delay_s)}}
    return Built(cols, events, truth, clean)


def _sensor_truth(sensors: dict[str, Sensor]) -> dict[str, object]:
    return {n: {"noise_sd": s.noise_sd, "lsb": s.lsb, "delay_s": s.delay_s, "offset": s.offset}
            for n, s in sensors.items()}


@dataclass(frozen=True)
class MotionRecord:
    """Computer-generated sweeps of a motion platform: q_platform/q_command.

    q_command: an exponential sine sweep omega0 -> omega1 over ``sweep_s``
    (repeated ``repeats`` times, ``gap_s`` apart), amplitude A min(1, omega/0.5)
    deg/s (bounded attitude), 2 s cosine tapers. Platform: pure delay times a
    well-damped second order far above the band (its lag is a small part of the
    equivalent delay).
    """

    name: str
    seed: int
    omega0: float
    omega1: float
    sweep_s: float
    repeats: int
    gap_s: float
    amplitude_deg_s: float
    delay_s: float
    omega_platform: float
    zeta_platform: float
    sensors: dict[str, Sensor]
    sample_hz: int = 50

    def platform(self) -> TransferFunctionModel:
        w = self.omega_platform
        return TransferFunctionModel((w * w,), (1.0, 2 * self.zeta_platform * w, w * w),
                                     self.delay_s)


def computer_sweep(r: MotionRecord, time_s: np.ndarray, t0: float) -> np.ndarray:
    """Exponential sweep: omega(t) = omega0 (omega1/omega0)^(t/T), exactly repeatable."""
    T = r.sweep_s
    tau = time_s - t0
    inside = (tau >= 0) & (tau <= T)
    k = math.log(r.omega1 / r.omega0)
    phase = r.omega0 * T / k * (np.exp(k * tau / T) - 1.0)
    omega = r.omega0 * np.exp(k * tau / T)
    taper = np.clip(np.minimum(tau, T - tau) / 2.0, 0.0, 1.0)
    taper = 0.5 - 0.5 * np.cos(math.pi * taper)
    y = r.amplitude_deg_s * np.minimum(1.0, omega / 0.5) * taper * np.sin(phase)
    return np.where(inside, y, 0.0)


def build_motion(r: MotionRecord) -> Built:
    rng = np.random.default_rng(r.seed)
    total = 5.0 + r.repeats * r.sweep_s + (r.repeats - 1) * r.gap_s + 5.0
    time_s = np.arange(round(total * INTERNAL_HZ) + 1) / INTERNAL_HZ
    cmd = np.zeros_like(time_s)
    events = []
    for i in range(r.repeats):
        t0 = 5.0 + i * (r.sweep_s + r.gap_s)
        cmd += computer_sweep(r, time_s, t0)
        events.append({"event": f"sweep_{i + 1}", "start_s": t0, "end_s": t0 + r.sweep_s,
                       "omega_min": r.omega0, "omega_max": r.omega1})
    pm = r.platform()
    clean = {"q_command": cmd, "q_platform": simulate_tf(pm, time_s, cmd)}
    step = INTERNAL_HZ // r.sample_hz
    cols = {"time": time_s[::step]}
    cols.update({n: measure(clean[n], s, rng, step) for n, s in r.sensors.items()})
    eq = equivalent_fit(pm.evaluate, lambda w, x: np.exp(-x[0] * 1j * w), [0.01], (0.3, 10.0),
                        ["tau_s"])
    truth = {"seed": r.seed, "sample_hz": r.sample_hz,
             "command": {"kind": "exponential sine sweep (computer generated)",
                         "omega0": r.omega0, "omega1": r.omega1, "sweep_s": r.sweep_s,
                         "amplitude_deg_s": r.amplitude_deg_s,
                         "amplitude_law": "A min(1, omega/0.5), 2 s cosine tapers"},
             "platform": {"delay_s": r.delay_s, "omega": r.omega_platform,
                          "zeta": r.zeta_platform},
             "equivalent_delay": {**eq, "convention": "first over first with pole and zero "
                                  "fixed at 100 rad/s (= 1), gain 1, only the delay free; seed "
                                  "Eq. 3 cost, 20 log points, 0.3-10 rad/s"},
             "sensors": _sensor_truth(r.sensors), "events": events,
             "transfer_functions": {"q_platform/q_command": tf_dict(pm.num, pm.den,
                                                                    pm.delay_s)}}
    return Built(cols, events, truth, clean)


def records_simona() -> list[object]:
    col_plan = SweepPlan(omega_end=38.0, top_cycles=8, amp_low=2.0, amp_mid=6.0, amp_high=10.0)
    return [
        ColumnRecord("column_sweeps", 5100,
                     FeelSystem(static_gain_in_per_lb=0.080, omega=20.4, zeta=0.41),
                     (Trim(4.0), Sweep(col_plan, "sweep_1"), Trim(10.0), Sweep(col_plan, "sweep_2"),
                      Trim(4.0)),
                     {"col_force": Sensor(0.05, 0.01), "col_pos": Sensor(0.002, 0.001)}),
        MotionRecord("motion_pitch", 5101, omega0=0.1, omega1=12.0, sweep_s=240.0, repeats=2,
                     gap_s=10.0, amplitude_deg_s=2.0, delay_s=0.008, omega_platform=350.0,
                     zeta_platform=0.7,
                     sensors={"q_command": Sensor(0.0, 0.0001),
                              "q_platform": Sensor(0.02, 0.001)}),
    ]


def simona_tables(recs: list[object], built: list[Built]) -> str:
    col, mot = recs
    bc, bm = built
    assert isinstance(col, ColumnRecord) and isinstance(mot, MotionRecord)
    eq = bm.truth["equivalent_delay"]
    assert isinstance(eq, dict)
    parts = ["## Files and columns\n",
             md_table(("file", "columns (units)", "sample Hz", "length s", "seed"),
                      [["`column_sweeps.csv`", "time (s), col_force (lb), col_pos (in)", 50,
                        f"{bc.columns['time'][-1]:.2f}", col.seed],
                       ["`motion_pitch.csv`", "time (s), q_command (deg/s), q_platform (deg/s)",
                        50, f"{bm.columns['time'][-1]:.2f}", mot.seed]]), "",
             "## Segments (seconds)\n",
             md_table(("file", "event", "start s", "end s", "content"),
                      segments_rows(col.name, bc) + segments_rows(mot.name, bm)), "",
             "## Truth: control column (piloted sweeps)\n",
             "col_pos/col_force = K_s w^2 e^(-T s)/(s^2 + 2 zeta w s + w^2), exactly seed Eq. 6 "
             "(K = K_s w^2): a correct fit over 0.3-30 rad/s returns these values; its cost comes "
             "only from estimation error (the seed reports 0.6 on real data).\n",
             md_table(("K_s in/lb", "Eq. 6 K", "omega rad/s", "zeta", "T s"),
                      [[col.feel.static_gain_in_per_lb, col.feel.eq6_K, col.feel.omega,
                        col.feel.zeta, col.feel.delay_s]]), "",
             "## Truth: motion system (computer-generated sweeps)\n",
             "q_platform/q_command = e^(-T s) w^2/(s^2 + 2 zeta w s + w^2): negligible dynamics "
             "below 10 rad/s (gain within 0.01 dB); the second order adds about 2 zeta/w = "
             f"{2 * mot.zeta_platform / mot.omega_platform:.4f} s of lag. Equivalent delay "
             "(seed form: first over first, pole and zero fixed at 100 rad/s, only the delay "
             "free, 0.3-10 rad/s):\n",
             md_table(("T s", "omega rad/s", "zeta", "equivalent delay s", "cost"),
                      [[mot.delay_s, mot.omega_platform, mot.zeta_platform, eq["tau_s"],
                        eq["cost"]]]), "",
             "## Sensors (noise sd / quantisation step / delay s)\n",
             md_table(("file", "channel", "noise", "lsb", "delay s"),
                      [[f"`{r.name}.csv`", n, s.noise_sd, s.lsb, s.delay_s]
                       for r in (col, mot) for n, s in r.sensors.items()]), ""]
    return "\n".join(parts)


INTRO_SIMONA = """
TU Delft SIMONA Research Simulator (seed: "Identification of Feel System
Dynamics" and "Identification of Motion System Time Delays").

- `column_sweeps.csv`: two piloted sweeps of the control column (the pilot of
  the other campaigns, sweeping 0.37 to 38 rad/s nominal with extra cycles at
  the top). Truth: the seed's identified column, omega 20.4 rad/s, zeta 0.41,
  as an exact Eq. 6 (seed cost 0.6).
- `motion_pitch.csv`: computer-generated pitch-rate commands (this one IS a
  signal generator, as in the seed: clean and repeatable), two identical
  exponential sweeps 0.1 to 12 rad/s of 240 s each, and the platform's measured
  pitch rate. Truth: an equivalent delay of about 0.012 s (seed: 0.012 s, cost
  0.5) from a pure 8 ms delay plus a 350 rad/s platform lag.
"""


def records_tifs() -> list[object]:
    return [TifsRecord("glt_sweeps", 3100)]


@dataclass(frozen=True)
class TifsRecord:
    """GLT model computer and TIFS response, piloted sweeps of the evaluation column.

    q_model = GLT_impl(s) col_pos, recorded ``async_s`` late (data asynchronisation);
    q_tifs = M(s) q_model_true + residual turbulence + noise, with the model-following
    dynamics M(s) = (1 + T_lead s)/(1 + T_lag s) w_a^2/(s^2 + 2 z_a w_a s + w_a^2).
    """

    name: str
    seed: int
    design: tuple[float, float, float] = (1.225, 0.70, 0.125)  # omega_sp, zeta_sp, tau
    implemented: tuple[float, float, float] = (1.220, 0.71, 0.125)
    K_q: float = 3.75  # (deg/s)/in
    omega_ph: float = 0.10
    zeta_ph: float = 0.08
    inv_T_theta1: float = 0.04
    inv_T_theta2: float = 0.60
    async_s: float = 0.025
    T_lead: float = 0.265
    T_lag: float = 0.0587
    omega_a: float = 11.35
    zeta_a: float = 1.074
    V_tas_mps: float = 80.0
    sigma_w_mps: float = 0.5
    feel: FeelSystem = FeelSystem(static_gain_in_per_lb=0.12, omega=16.0, zeta=0.6)
    sample_hz: int = 50

    def glt(self, which: str) -> TransferFunctionModel:
        w, z, tau = self.design if which == "design" else self.implemented
        num = self.K_q * np.polymul([1.0, 0.0], np.polymul([1.0, self.inv_T_theta1],
                                                             [1.0, self.inv_T_theta2]))
        den = np.polymul([1.0, 2 * self.zeta_ph * self.omega_ph, self.omega_ph**2],
                         [1.0, 2 * z * w, w * w])
        return TransferFunctionModel(tuple(num), tuple(den), tau)

    def following(self) -> TransferFunctionModel:
        wa = self.omega_a
        num = np.polymul([self.T_lead, 1.0], [wa * wa])
        den = np.polymul([self.T_lag, 1.0], [1.0, 2 * self.zeta_a * wa, wa * wa])
        return TransferFunctionModel(tuple(num), tuple(den), 0.0)


def _compose(a: TransferFunctionModel, b: TransferFunctionModel) -> TransferFunctionModel:
    return TransferFunctionModel(tuple(np.polymul(a.num, b.num)), tuple(np.polymul(a.den, b.den)),
                                 a.delay_s + b.delay_s)


def muad_upper_gain_db(w: np.ndarray) -> np.ndarray:
    """MUAD upper gain envelope (MIL-STD-1797A), dB."""
    s = 1j * w
    return 20 * np.log10(np.abs((3.16 * s**2 + 31.61 * s + 22.79) / (s**2 + 27.14 * s + 1.84)))


def build_tifs(r: TifsRecord) -> Built:
    rng = np.random.default_rng(r.seed)
    plan = SweepPlan(omega_end=12.0, top_cycles=4, amp_low=2.0, amp_mid=6.0, amp_high=8.0)
    timeline = (Trim(4.0), Sweep(plan, "sweep_1"), Trim(12.0), Sweep(plan, "sweep_2"), Trim(6.0))
    time_s, force, events = render_timeline(timeline, rng)
    force = force + lowpass_noise(rng, len(time_s), 0.2, 12.0)
    col = simulate_tf(r.feel.model(), time_s, force)
    q_model = simulate_tf(r.glt("implemented"), time_s, col)
    q_follow = simulate_tf(r.following(), time_s, q_model)
    # residual turbulence: Dryden w_g/V through q/alpha_g = M_a s/(s^2 + 2 0.7 1.3 s + 1.3^2)
    dr = dryden_w(r.sigma_w_mps, 533.4, r.V_tas_mps)
    white = rng.standard_normal(len(time_s)) * math.sqrt(INTERNAL_HZ)
    _, wg, _ = signal.lsim(dr, white, time_s)
    gust_tf = TransferFunctionModel((-1.5 * DEG, 0.0), (1.0, 2 * 0.7 * 1.3, 1.3**2))
    q_gust = simulate_tf(gust_tf, time_s, np.asarray(wg) / r.V_tas_mps)
    clean = {"col_force": force, "col_pos": col, "q_model": q_model, "q_tifs": q_follow + q_gust}
    sensors = {"col_force": Sensor(0.15, 0.05), "col_pos": Sensor(0.004, 0.002),
               "q_model": Sensor(0.0, 0.001, delay_s=r.async_s), "q_tifs": Sensor(0.06, 0.01)}
    step = INTERNAL_HZ // r.sample_hz
    cols = {"time": time_s[::step]}
    cols.update({n: measure(clean[n], s, rng, step) for n, s in sensors.items()})

    fixed = (r.omega_ph, r.zeta_ph, r.inv_T_theta1, r.inv_T_theta2)

    def free(w: np.ndarray, x: np.ndarray) -> np.ndarray:
        return eq4_response(w, x[0], fixed[0], fixed[1], x[1], x[2], fixed[2], fixed[3], x[3])

    names = ["K_q", "omega_sp", "zeta_sp", "tau_s"]
    model_rec = TransferFunctionModel(r.glt("implemented").num, r.glt("implemented").den,
                                      r.implemented[2] + r.async_s)
    tifs_tf = _compose(r.glt("implemented"), r.following())
    eq_model = equivalent_fit(model_rec.evaluate, free, [r.K_q, 1.2, 0.7, 0.15], (0.1, 10.0),
                              names)
    eq_tifs = equivalent_fit(tifs_tf.evaluate, free, [r.K_q, 1.3, 0.8, 0.2], (0.1, 10.0), names)
    w = np.linspace(0.1, 10.0, 2000)
    m_db = 20 * np.log10(np.abs(r.following().evaluate(w)))
    over = w[m_db > muad_upper_gain_db(w)]
    d, im = r.glt("design"), r.glt("implemented")
    truth = {
        "seed": r.seed, "sample_hz": r.sample_hz,
        "condition": {"config": "GLT, approach", "V_tas_mps": r.V_tas_mps},
        "feel": {"static_gain_in_per_lb": r.feel.static_gain_in_per_lb, "eq6_K": r.feel.eq6_K,
                 "omega": r.feel.omega, "zeta": r.feel.zeta, "delay_s": r.feel.delay_s},
        "design": {"K_q": r.K_q, "omega_ph": r.omega_ph, "zeta_ph": r.zeta_ph,
                   "inv_T_theta1": r.inv_T_theta1, "inv_T_theta2": r.inv_T_theta2,
                   "omega_sp": r.design[0], "zeta_sp": r.design[1], "tau_s": r.design[2]},
        "model_computer": {"omega_sp": r.implemented[0], "zeta_sp": r.implemented[1],
                           "tau_s": r.implemented[2], "recording_async_s": r.async_s,
                           "note": "implemented short period differs slightly from the design; "
                                   "the q_model channel is recorded 0.025 s late"},
        "q_model_equivalent": {**eq_model, "expected_seed": [1.220, 0.71, 0.150, 2]},
        "q_tifs_equivalent": {**eq_tifs, "expected_seed": [1.360, 0.81, 0.200, 14]},
        "fit_convention": "Eq. 4, phugoid and both zeros fixed at the design, K, omega_sp, "
                          "zeta_sp, tau free; seed Eq. 3 cost on the exact response, 0.1-10 rad/s",
        "model_following": {"T_lead_s": r.T_lead, "T_lag_s": r.T_lag, "omega_a": r.omega_a,
                            "zeta_a": r.zeta_a,
                            "gain_db_at": {str(x): float(20 * np.log10(abs(
                                r.following().evaluate(np.array([x]))[0])))
                                for x in (1.0, 2.5, 3.5, 5.0, 6.0, 10.0)},
                            "above_muad_upper_gain_rad_s": [float(over.min()), float(over.max())]},
        "turbulence": {"sigma_w_mps": r.sigma_w_mps, "L_w_m": 533.4,
                       "q_per_alpha_g": "M_a s/(s^2 + 1.82 s + 1.69), M_a = -1.5 1/s^2"},
        "sensors": _sensor_truth(sensors), "events": events,
        "transfer_functions": {
            "col_pos/col_force": tf_dict(r.feel.model().num, r.feel.model().den, 0.0),
            "q_design/col_pos": tf_dict(d.num, d.den, d.delay_s),
            "q_model/col_pos (as recorded)": tf_dict(model_rec.num, model_rec.den,
                                                     model_rec.delay_s),
            "q_model/col_pos (model computer)": tf_dict(im.num, im.den, im.delay_s),
            "q_tifs/q_model (model computer)": tf_dict(r.following().num, r.following().den, 0.0),
            "q_tifs/col_pos": tf_dict(tifs_tf.num, tifs_tf.den, tifs_tf.delay_s)},
    }
    return Built(cols, events, truth, clean)


def tifs_tables(recs: list[object], built: list[Built]) -> str:
    r, b = recs[0], built[0]
    assert isinstance(r, TifsRecord)
    t = b.truth
    em, et, mf = t["q_model_equivalent"], t["q_tifs_equivalent"], t["model_following"]
    assert isinstance(em, dict) and isinstance(et, dict) and isinstance(mf, dict)
    parts = ["## File and columns\n", columns_table(b), "",
             f"`glt_sweeps.csv`: 50 Hz, {b.columns['time'][-1]:.2f} s, seed {r.seed}.\n",
             "## Segments (seconds)\n",
             md_table(("file", "event", "start s", "end s", "content"),
                      segments_rows(r.name, b)), "",
             "## Truth\n",
             "Eq. 4 with the design constants: K_q = "
             f"{r.K_q} (deg/s)/in, omega_ph = {r.omega_ph}, zeta_ph = {r.zeta_ph}, 1/T_theta1 = "
             f"{r.inv_T_theta1}, 1/T_theta2 = {r.inv_T_theta2} rad/s. Equivalent values: "
             "phugoid and zeros fixed at the design, K, omega_sp, zeta_sp, tau free, seed Eq. 3 "
             "on the exact responses, 0.1-10 rad/s.\n",
             md_table(("dynamics", "omega_sp", "zeta_sp", "tau s", "cost", "seed Table 1"),
                      [["design", r.design[0], r.design[1], r.design[2], "-",
                        "1.225 / 0.7 / 0.125"],
                       ["model computer", r.implemented[0], r.implemented[1], r.implemented[2],
                        "-", "-"],
                       ["q_model as recorded (+0.025 s async)", em["omega_sp"], em["zeta_sp"],
                        em["tau_s"], em["cost"], "1.220 / 0.71 / 0.150, cost 2"],
                       ["q_tifs", et["omega_sp"], et["zeta_sp"], et["tau_s"], et["cost"],
                        "1.360 / 0.81 / 0.200, cost 14"]]), "",
             "Model following q_tifs/q_model = (1 + T_lead s)/(1 + T_lag s) w_a^2/(s^2 + "
             f"2 z_a w_a s + w_a^2) with T_lead = {r.T_lead} s, T_lag = {r.T_lag} s, "
             f"w_a = {r.omega_a} rad/s, z_a = {r.zeta_a}: the TIFS lead. Its gain "
             f"exceeds the MUAD upper gain envelope from {mf['above_muad_upper_gain_rad_s'][0]:.2f}"
             f" to {mf['above_muad_upper_gain_rad_s'][1]:.2f} rad/s; gain (dB) at 1, 2.5, 3.5, "
             "5, 6, 10 rad/s: "
             + ", ".join(f"{v:.2f}" for v in mf["gain_db_at"].values()) + ". Compare the "
             "error q_tifs/q_model computed from the data only after removing the 0.025 s "
             "asynchronisation of q_model (else it adds 0.025 s of lead).\n",
             "## Noise\n",
             f"q_model: computed signal, quantised to 0.001 deg/s, no noise. q_tifs: residual "
             f"turbulence (Dryden sigma_w {r.sigma_w_mps} m/s at {r.V_tas_mps} m/s through "
             "M_a s/(s^2 + 1.82 s + 1.69), M_a = -1.5) and 0.06 deg/s sensor noise. Column: feel "
             f"system omega {r.feel.omega}, zeta {r.feel.zeta}, {r.feel.static_gain_in_per_lb} "
             "in/lb; force noise 0.15 lb, position noise 0.004 in.\n"]
    return "\n".join(parts)


INTRO_TIFS = """
GLT experiment on the USAF/Calspan Total In-Flight Simulator (seed: "TIFS
Experiments", Table 1, Figs. 2-4). The evaluation pilot sweeps the column;
the model computer computes the Generic Large Transport's pitch rate, the
TIFS follows it. Analyse q_model/col_pos and q_tifs/col_pos with Eq. 4,
phugoid and zeros fixed at the design, omega_sp, zeta_sp and tau free; and
the model-following error q_tifs/q_model against the MUAD envelopes.

- Design: omega_sp 1.225 rad/s, zeta_sp 0.70, tau 0.125 s (seed Table 1);
  phugoid and zeros are this example's design constants.
- The model computer implements omega_sp 1.220, zeta_sp 0.71 (a small
  implementation discrepancy) and its channel is recorded 0.025 s late (data
  asynchronisation), so a correct analysis of q_model finds about
  1.220 / 0.71 / 0.150 s, as the seed did.
- The TIFS response includes model-following lead/lag and real air: its
  equivalent system is about 1.36 / 0.81 / 0.200 s; the following error is
  small to 2.5 rad/s and exceeds the MUAD upper gain limit from about 3 to 7
  rad/s (seed: 3.5 to 6; exact band in the table below).
"""


# --------------------------------------------------------------------------- MD-11 / MD-10


def records_md11_bare() -> list[object]:
    air = Airframe(V_tas_mps=165.0, omega_sp=1.25, zeta_sp=0.45, inv_T_theta2=0.85,
                   omega_ph=0.085, zeta_ph=0.06, X_alpha=7.0, nz_per_unit=0.06, delay_s=0.0,
                   lever_m=4.0)
    plan = _717_sweep_plan(83.0, omega_end=10.0, top_cycles=3)
    sensors = {"col_force": Sensor(1.2, 0.25), "elevator": Sensor(0.03, 0.05),
               "q": Sensor(0.05, 0.02), "theta": Sensor(0.02, 0.01, offset=4.0),
               "nz": Sensor(0.004, 0.002, offset=1.0), "V_tas": Sensor(0.2, 0.1, offset=165.0)}
    return [PilotedRecord(
        name="sweeps_and_phugoid", seed=1100,
        condition={"config": "cruise-climb, clean", "configuration": "clean, aft c.g.",
                   "altitude_ft": 15000, "V_tas_mps": 165.0, "weight_lb": 480000,
                   "cg_percent_mac": 32.0, "category": "B"},
        feel=FeelSystem(static_gain_in_per_lb=0.080, omega=18.0, zeta=0.50),
        airframe=air,
        timeline=(Trim(5.0), Sweep(plan, "sweep_1"), Trim(5.0),
                  PullRelease(12.0, 4.0, 150.0, "pull_release"), Sweep(plan, "sweep_2"),
                  Trim(5.0)),
        turbulence=TurbulenceSpec(0.3), sensors=sensors, sample_hz=10,
        control=ControlSystem(gearing_deg_per_in=2.5, omega_act=25.0, delay_s=0.060),
        notes="production MD-11 before delivery, databus data only, 10 Hz, synchronised",
    )]


def records_md11_md10() -> list[object]:
    out = []
    for i, (name, wsp, zsp, it2, tau, W, cg, k) in enumerate((
            ("md11_lase", 1.28, 0.60, 0.79, 0.105, 430000, 32.0, 2.0),
            ("md10", 1.30, 0.62, 0.80, 0.100, 400000, 25.0, 0.0))):
        air = Airframe(V_tas_mps=140.0, omega_sp=wsp, zeta_sp=zsp, inv_T_theta2=it2,
                       omega_ph=0.10, zeta_ph=0.07, X_alpha=6.0, nz_per_unit=1.0 / (70.0 * 0.08),
                       delay_s=tau, lever_m=4.0)
        out.append(PilotedRecord(
            name=name, seed=1110 + i,
            condition={"config": "approach, flaps 15", "configuration": "flaps 15, gear up",
                       "altitude_ft": 10000, "V_tas_mps": 140.0, "weight_lb": W,
                       "cg_percent_mac": cg, "category": "C"},
            feel=FeelSystem(static_gain_in_per_lb=0.080, omega=18.0, zeta=0.50, delay_s=0.004),
            airframe=air,
            timeline=(Trim(4.0), Sweep(_717_sweep_plan(70.0, 12.0, 4), "sweep_1"), Trim(12.0),
                      Sweep(_717_sweep_plan(70.0, 12.0, 4), "sweep_2"), Trim(6.0)),
            turbulence=TurbulenceSpec(0.4),
            sensors=_717_sensors(4.5, 4.5, 1.0, 0.0, False, 140.0),
            pitch_damper=k,
            notes=("MD-11 with LASE (low-gain pitch-rate feedback) at its aft c.g.; the record is "
                   "the closed loop; M_q_bare is the airframe without LASE" if k else
                   "MD-10 (DC-10 converted), dedicated flight-test aircraft"),
        ))
    return out


INTRO_MD11_BARE = """
MD-11 model validation for LASE development (seed: "Model Validation"): a
production MD-11 before delivery, standard databus data only (elevator
position, a noisy column force, IRU outputs), all at 10 Hz. One file, as the
seed flew it: a sweep, a phugoid pull-and-release, a repeat sweep.

- Bare airframe: q/elevator and nz/elevator are exactly Eqs. 4 and 5 with no
  delay (the control system's 0.06 s and its 25 rad/s actuator lie between the
  column and the elevator, not in the airframe). Fit them simultaneously with
  the phugoid fixed from the pull-and-release and the delay fixed at 0; the
  data are synchronised.
- Phugoid: after the release (hands off, the elevator returns to trim) the
  free response is the airframe phugoid; its truth omega_ph and zeta_ph are in
  the airframe table below.
- Flight vs simulation: drive the truth transfer functions
  (`truth.yaml`, `q/elevator`, `nz/elevator`) with the recorded elevator.
- The elevator is positive trailing edge up here, so a pull is positive on
  every channel.
"""

INTRO_MD11_MD10 = """
MD-10 / MD-11 same type rating (seed: "MD-10/MD-11 Same Type Rating"): an
MD-11 with LASE at its aft c.g. and an MD-10 at the same flight condition.
"Almost identical flying qualities": the two end-to-end responses differ by a
couple of percent in omega_sp, 0.02 in zeta_sp and 5 ms of delay. The MD-11
record is the closed loop with LASE; the LASE gain and the bare MD-11 pitch
damping are listed for information. Fully instrumented, 50 Hz, synchronous.
"""


# --------------------------------------------------------------------------- campaigns


@dataclass(frozen=True)
class Campaign:
    name: str
    title: str
    intro: str  # Markdown: what the campaign shows and how to use it
    records: Callable[[], list[object]]
    build: Callable[[object], Built]
    tables: Callable[[list[object], list[Built]], str]


def fmt(v: object, digits: int = 4) -> str:
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def md_table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(fmt(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def columns_table(built: Built) -> str:
    rows = [(f"`{n}`", UNITS[n], COLUMN_DOC[n]) for n in built.columns]
    return md_table(("column", "units", "meaning"), rows)


def segments_rows(name: str, b: Built) -> list[list[object]]:
    rows = []
    for e in b.events:
        if e["event"] == "trim":
            continue
        extra = ""
        if "omega_min" in e:
            extra = f"{fmt(e['omega_min'], 3)} to {fmt(e['omega_max'], 3)} rad/s nominal"
        if "release_s" in e:
            extra = f"release at {e['release_s']} s, {e['force_lb']} lb pull"
        rows.append([f"`{name}.csv`", e["event"], f"{e['start_s']:.2f}", f"{e['end_s']:.2f}",
                     extra])
    return rows


def piloted_tables(recs: list[object], built: list[Built]) -> str:
    """The truth of piloted records as Markdown tables."""
    R = [r for r in recs if isinstance(r, PilotedRecord)]
    parts = ["## Columns\n", columns_table(built[0]), ""]
    parts += ["## Records and flight conditions\n", md_table(
        ("file", "condition", "configuration", "altitude ft", "V_tas m/s", "weight lb",
         "c.g. %MAC", "sample Hz", "length s", "seed"),
        [[f"`{r.name}.csv`", r.condition["config"], r.condition.get("configuration", ""),
          r.condition["altitude_ft"], r.condition["V_tas_mps"], r.condition.get("weight_lb", ""),
          r.condition.get("cg_percent_mac", ""), r.sample_hz,
          f"{b.columns['time'][-1]:.2f}", r.seed] for r, b in zip(R, built, strict=True)]), ""]
    parts += ["## Segments (seconds from the start of the file)\n",
              "Input active from start to end; the pilot is at trim between the events. "
              "A sweep segment for analysis may extend 2-5 s either side into trim.\n",
              md_table(("file", "event", "start s", "end s", "content"),
                       [row for r, b in zip(R, built, strict=True)
                        for row in segments_rows(r.name, b)]), ""]
    parts += ["## Feel system truth: col_pos/col_force\n",
              "delta/F = K_s w^2 e^(-T s) / (s^2 + 2 zeta w s + w^2); seed Eq. 6's K = K_s w^2.\n",
              md_table(("file", "K_s in/lb", "Eq. 6 K", "omega rad/s", "zeta", "T s"),
                       [[f"`{r.name}.csv`", r.feel.static_gain_in_per_lb, r.feel.eq6_K,
                         r.feel.omega, r.feel.zeta, r.feel.delay_s] for r in R]), ""]
    inp = "col_pos" if R[0].control is None else "elevator"
    unit = "in" if inp == "col_pos" else "deg"
    a_rows = []
    for r, b in zip(R, built, strict=True):
        a = b.truth["airframe"]
        assert isinstance(a, dict)
        a_rows.append([f"`{r.name}.csv`", a["K_q"], a["omega_ph"], a["zeta_ph"], a["inv_T_theta1"],
                       a["inv_T_theta2"], a["omega_sp"], a["zeta_sp"], a["tau_s"],
                       a["n_alpha_g_per_rad"], a["CAP"], a["omega_sp_T_theta2"]])
    parts += [f"## Aircraft truth: q/{inp} (seed Eq. 4, exact)\n",
              f"q/{inp} = K_q s (s + 1/T_theta1)(s + 1/T_theta2) e^(-tau s) / "
              "([s^2 + 2 zeta_ph w_ph s + w_ph^2][s^2 + 2 zeta_sp w_sp s + w_sp^2]); "
              f"K_q in (deg/s)/{unit}. The equivalent delay is tau (pure delay, the rational part "
              "is exactly fourth order). n/alpha = (V/g)(1/T_theta2) in g/rad, "
              "CAP = w_sp^2/(n/alpha) in 1/s^2.\n",
              md_table(("file", "K_q", "w_ph", "zeta_ph", "1/T_th1", "1/T_th2", "w_sp", "zeta_sp",
                        "tau s", "n/alpha", "CAP", "w_sp T_th2"), a_rows), ""]
    n_rows = []
    for r, b in zip(R, built, strict=True):
        a = b.truth["airframe"]
        assert isinstance(a, dict)
        z = ", ".join(f"{v:.4g}" for v in a["inv_T_nz"])
        n_rows.append([f"`{r.name}.csv`", a["K_nz"], z])
    parts += [f"## Aircraft truth: nz/{inp} (seed Eq. 5, exact)\n",
              f"nz/{inp} = K_nz prod(s + 1/T_nz,i) e^(-tau s) / (same denominator), nz at the c.g. "
              "(tail lift gives the direct term and a right-half-plane zero, 1/T_nz < 0; "
              "a zero at s = 0 because a held input leaves 1 g flight after the phugoid).\n",
              md_table(("file", f"K_nz g/{unit}", "1/T_nz,i (rad/s)"), n_rows), ""]
    e_rows = []
    for r, b in zip(R, built, strict=True):
        e = b.truth["end_to_end_q_col_force_equivalent"]
        bw = b.truth["bandwidth_theta_col_force"]
        assert isinstance(e, dict) and isinstance(bw, dict)
        e_rows.append([f"`{r.name}.csv`", e["K_q"], e["omega_sp"], e["zeta_sp"], e["tau_s"],
                       e["cost"], bw["omega_BW_phase"], bw["omega_BW_gain"], bw["omega_180"],
                       bw["tau_p_s"]])
    parts += ["## End-to-end truth: q/col_force and theta/col_force\n",
              "q/col_force = (q/" + inp + ")(" + inp + "/col_force), exact in `truth.yaml`. "
              "Equivalent Eq. 4 parameters: best fit of the exact response, seed Eq. 3 cost "
              "(K = 0.02, 20 log-spaced points, 0.1-10 rad/s), phugoid and 1/T_theta1,2 fixed "
              "at the airframe values. Bandwidth from the exact theta/col_force (phase -135 deg; "
              "gain 6 dB above the gain at -180 deg; tau_p from the phase at 2 w_180).\n",
              md_table(("file", "K (deg/s)/lb", "w_sp", "zeta_sp", "tau s", "cost",
                        "w_BW,phase", "w_BW,gain", "w_180", "tau_p s"), e_rows), ""]
    s_rows = []
    for r in R:
        s = r.sensors
        s_rows.append([f"`{r.name}.csv`", r.turbulence.sigma_w_mps, r.turbulence.L_w_m,
                       r.remnant_lb]
                      + [f"{s[c].noise_sd:g} / {s[c].lsb:g} / {s[c].delay_s:g}" if c in s else "-"
                         for c in ("col_force", "col_pos", "elevator", "q", "theta", "nz",
                                   "alpha")])
    parts += ["## Noise, turbulence and sensor delays\n",
              "Dryden vertical gust (sigma_w, L_w) entering as alpha_g = w_g/V; pilot remnant: "
              "first-order low-pass noise on the true force (part of the input, it is measured). "
              "Sensor cells: noise sd / quantisation step / delay s. A sensor delay is a known "
              "synchronisation offset: correct it (e.g. the spec's channel `delay`) before "
              "fitting equivalent delays.\n",
              md_table(("file", "sigma_w m/s", "L_w m", "remnant lb", "col_force lb", "col_pos in",
                        "elevator deg", "q deg/s", "theta deg", "nz g", "alpha deg"), s_rows), ""]
    o_rows = [[f"`{r.name}.csv`"] + [fmt(r.sensors[c].offset) if c in r.sensors else "-"
                                     for c in ("col_pos", "theta", "nz", "alpha", "V_tas")]
              for r in R]
    parts += ["## Trim offsets in the recorded columns\n",
              "The simulation is incremental about trim; these constants are added to the "
              "measured columns.\n",
              md_table(("file", "col_pos in", "theta deg", "nz g", "alpha deg", "V_tas m/s"),
                       o_rows), ""]
    d_rows = []
    for r, b in zip(R, built, strict=True):
        d = b.truth["derivatives"]
        assert isinstance(d, dict)
        d_rows.append([f"`{r.name}.csv`"] + [d[k] for k in ("X_u", "X_alpha", "Z_u", "Z_alpha",
                                                             "M_alpha", "M_q", "M_delta",
                                                             "Z_delta")])
    parts += ["## Dimensional derivatives of the simulated airframe\n",
              "State space in stability axes (u m/s, alpha rad, q rad/s, theta rad), level "
              f"flight; input {inp} ({unit}) delayed by tau; see `Airframe` in "
              "`examples/generate.py`.\n",
              md_table(("file", "X_u 1/s", "X_alpha m/s^2", "Z_u 1/s", "Z_alpha m/s^2",
                        "M_alpha 1/s^2", "M_q 1/s", f"M_delta 1/(s^2 {unit})",
                        f"Z_delta m/(s^2 {unit})"), d_rows), ""]
    return "\n".join(parts)


METHOD = """## How the data were made

`python examples/generate.py {name}` regenerates every file of this folder byte
for byte (fixed seed per record; numbers written with 6 significant digits,
time with fixed decimals).

- Pilot: column force made of half-cycles: a few seconds of trim, two long
  low-frequency cycles (period 17 s nominal) with small inputs (large ones would
  drive the phugoid off trim), then cycles whose nominal frequency rises 20 % per
  cycle up to 8 rad/s and 8 % per cycle above, each half-cycle with a random
  frequency error (sd 8 %), an AR(1) amplitude drift (sd 12 %), pulls 12 % larger
  than pushes, a skewed shape sin(pi tau^p) (log p sd 0.15), and occasional
  holds of 0.3-1.2 s below 3 rad/s; amplitude rises from the low-frequency to the
  mid-frequency level and further towards the top frequency; then trim. A
  first-order low-pass hand remnant (12 rad/s) is added to the true force.
- Dynamics: continuous linear models simulated at 1 kHz with
  `scipy.signal.lsim(interp=True)` (exact for inputs linear between samples);
  pure delays are whole 1 ms shifts. The feel system is driven by the true
  force, the aircraft by the true column position delayed by tau.
- Turbulence: Dryden vertical gust (MIL-F-8785C filter form, scaled to the
  stated sigma, started from its stationary distribution) entering as a gust
  angle of attack on the aerodynamic terms (X_alpha, Z_alpha, M_alpha) and the
  vane; it is not in any input channel, so it lowers coherence like real air.
- Sensors: delay, white noise, quantisation, then sampling of the 1 kHz signal
  (no anti-alias filter), plus the trim offsets.
- Truth: every parameter below is computed from the simulated state space
  itself (eigenvalues, transfer-function zeros), not copied from the design
  targets; `truth.yaml` also holds each exact transfer function (num/den in
  descending powers of s, delay_s).
"""


def write_campaign(c: Campaign, out_dir: Path) -> list[Path]:
    """Simulate and write one campaign: CSVs, truth.yaml, README.md."""
    d = out_dir / c.name
    d.mkdir(parents=True, exist_ok=True)
    recs = c.records()
    built = [c.build(r) for r in recs]
    readme = (f"# {c.title}\n\n{c.intro.strip()}\n\n{c.tables(recs, built)}\n"
              f"{METHOD.format(name=c.name)}")  # tables may add derived truth: first
    written = []
    truth: dict[str, object] = {"campaign": c.name, "title": c.title,
                                "generator": "examples/generate.py", "records": {}}
    for r, b in zip(recs, built, strict=True):
        name = r.name  # type: ignore[attr-defined]
        hz = r.sample_hz  # type: ignore[attr-defined]
        p = d / f"{name}.csv"
        write_csv(p, b.columns, time_decimals(hz))
        written.append(p)
        truth["records"][name] = {"file": f"{name}.csv",  # type: ignore[index]
                                  "columns": {k: UNITS[k] for k in b.columns}, **b.truth}
    tp = d / "truth.yaml"
    tp.write_text(yaml.safe_dump(rounded(truth, 10), sort_keys=False, width=100),
                  encoding="utf-8")
    rp = d / "README.md"
    rp.write_text(readme, encoding="utf-8")
    return [*written, tp, rp]


INTRO_717_COLUMN = """
Boeing 717 control column redesign (seed: "Control Column Redesign"): the
original column (original-certification aircraft) and the redesigned column
(a pre-delivery production aircraft), each swept in three of the four
certification conditions: climb, cruise, approach. The claim to test is
transparency: the redesigned column's feel system and the end-to-end response
differ from the original ones much less than the conditions differ from each
other, and well inside the MUAD envelopes.

- Feel system: the original column borrows the seed's SIMONA column
  (omega 20.4 rad/s, zeta 0.41; the seed publishes no 717 values), static gain
  0.100 in/lb, 4 ms delay. The redesigned column: omega 19.8, zeta 0.43,
  0.097 in/lb, 4 ms (a redistributed bob weight).
- The two aircraft flew close, not equal, conditions: the new-column aircraft
  3500 lb lighter, 2 m/s faster, c.g. 26 % instead of 22 % MAC; its short-period
  frequency and 1/T_theta2 are 1.5 % lower, its damping 0.01 higher, its force
  per g 2 % lower.
- Different instrumentation: the IRU channels q and theta lag by 0.020 s on the
  original aircraft and 0.012 s on the new one (known synchronisation offsets,
  to be corrected before fitting delays); all other channels are synchronous.
- Two sweeps per file for redundancy (the seed concatenates them), both flown
  the same way, 0.37 to 38 rad/s nominal, with extra cycles at the top
  ("special attention was paid to the high frequencies"): the column fit
  (Eq. 6, 0.3-30 rad/s) and the end-to-end fits (0.1-10 rad/s) can use the
  same segments.
"""


def build_record(campaign: str, record: str) -> tuple[object, Built]:
    """Simulate one record of a campaign (for tests): (its definition, the result)."""
    c = campaigns()[campaign]
    for r in c.records():
        if r.name == record:  # type: ignore[attr-defined]
            return r, c.build(r)
    raise KeyError(f"record {record!r} not in campaign {campaign!r}")


def time_decimals(sample_hz: int) -> int:
    return 2 if sample_hz >= 20 else 1


def campaigns() -> dict[str, Campaign]:
    return {c.name: c for c in (
        Campaign("717_column", "Boeing 717 control column redesign (example data)",
                 INTRO_717_COLUMN, records_717_column,
                 build_piloted, piloted_tables),  # type: ignore[arg-type]
        Campaign("717_certification", "Boeing 717 original certification sweeps (example data)",
                 INTRO_717_CERT, records_717_certification,
                 build_piloted, certification_tables),  # type: ignore[arg-type]
        Campaign("717_quick_look", "Boeing 717 quick look at a short, clipped sweep (example data)",
                 INTRO_717_QUICK_LOOK, records_717_quick_look,
                 build_piloted, piloted_tables),  # type: ignore[arg-type]
        Campaign("simona", "TU Delft SIMONA: control column and motion system (example data)",
                 INTRO_SIMONA, records_simona,
                 lambda r: build_column(r) if isinstance(r, ColumnRecord)  # type: ignore[arg-type]
                 else build_motion(r), simona_tables),  # type: ignore[arg-type]
        Campaign("tifs_glt", "TIFS GLT model following (example data)", INTRO_TIFS, records_tifs,
                 build_tifs, tifs_tables),  # type: ignore[arg-type]
        Campaign("md11_md10_str", "MD-11 with LASE vs MD-10, same type rating (example data)",
                 INTRO_MD11_MD10, records_md11_md10,
                 build_piloted, piloted_tables),  # type: ignore[arg-type]
        Campaign("md11_bare_airframe", "MD-11 bare airframe from databus data (example data)",
                 INTRO_MD11_BARE, records_md11_bare,
                 build_piloted, piloted_tables),  # type: ignore[arg-type]
    )}


def main(argv: Sequence[str] | None = None) -> int:
    all_c = campaigns()
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    p.add_argument("campaign", nargs="*", help=f"any of {', '.join(all_c)} (default: all)")
    p.add_argument("--out", type=Path, default=HERE, help="output folder (default: examples/)")
    a = p.parse_args(argv)
    names = a.campaign or list(all_c)
    for n in names:
        if n not in all_c:
            p.error(f"unknown campaign {n!r}; choose from {', '.join(all_c)}")
    for n in names:
        for f in write_campaign(all_c[n], a.out):
            print(f"wrote {f} ({f.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
