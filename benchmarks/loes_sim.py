"""The simulator behind ``loes_accuracy.py``: piloted sweeps of known airframes.

Independent of fqcheck's estimator: it uses numpy, scipy and the example generator's
pilot, turbulence and sensor pieces (``examples/sweepgen``: ``pilot``, ``atmosphere``,
``simulation.shift``), never ``fqcheck.freqresp`` or ``fqcheck.loes``.

A record: the pilot's sweeps (``sweepgen.pilot``, with hand remnant) are the command u
(deg); a flight control system (``Case.fcs``: actuator, lead-lag, or none) gives the
elevator; a short-period airframe (two states, alpha and q, exact
q/delta = M_d (s + 1/T_theta2) / (s^2 + 2 zeta omega s + omega^2)) with a pure delay
(whole 1 ms samples) gives q (deg/s). A Dryden vertical gust (``sweepgen.atmosphere``)
enters as a gust angle of attack on the aerodynamic terms; its q response and white
sensor noise are added at the levels of the case (fractions of the std of the clean q
over the sweeps). Continuous dynamics at 1 kHz with first-order-hold ``lsim``, then
every 20th sample (50 Hz). The input is recorded without noise.

The truth the benchmark judges against: for a case whose system *is* of the
``pitch_rate_sp`` form, its parameters; for a high-order case, the seed Eq. 3
equivalent (K = 0.02, 20 log points over the fit range) of the exact response, fitted
here with ``scipy.optimize.least_squares`` (``sweepgen.truth.equivalent_fit``). The
output disturbance's two-sided PSD is known exactly (``noise_psd``) for the
Cramer-Rao bound.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import signal

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "examples"))

from sweepgen.atmosphere import dryden_w
from sweepgen.pilot import Sweep, SweepPlan, Trim, lowpass_noise, render_timeline
from sweepgen.simulation import shift
from sweepgen.truth import equivalent_fit

INTERNAL_HZ = 1000
SAMPLE_HZ = 50
DEG = 180.0 / math.pi
PARAMS = ("K", "inv_T_theta2", "zeta_sp", "omega_sp", "tau")


@dataclass(frozen=True)
class Case:
    """One benchmark case: an airframe, its control system, the record, the levels."""

    name: str
    omega_sp: float
    zeta_sp: float
    inv_T_theta2: float
    delay_s: float
    K: float = 2.0  # M_delta x 1: q (deg/s) per elevator deg at high frequency
    actuator: tuple[float, float] | None = None  # (omega, zeta) second order, rad/s
    lead_lag: tuple[float, float] | None = None  # (zero, pole) rad/s: (s+z)/(s+p) p/z
    fit_range: tuple[float, float] = (0.5, 10.0)
    turbulence: float = 0.10  # std of the gust q response / std of the clean q
    noise: float = 0.10  # std of the white sensor noise / std of the clean q
    n_sweeps: int = 2
    trim_s: float = 2.0  # trim kept either side of a sweep in the analysed segments
    V_mps: float = 120.0
    plan: SweepPlan = field(default_factory=lambda: SweepPlan(amp_low=0.3, amp_mid=1.0,
                                                              amp_high=1.2))

    @property
    def high_order(self) -> bool:
        return self.actuator is not None or self.lead_lag is not None

    # --- exact transfer functions -------------------------------------------------------
    def airframe_ss(self) -> signal.StateSpace:
        """x = [alpha (rad), q (rad/s)], inputs [delta (rad), alpha_g (rad)], output q deg/s."""
        it2, w, z = self.inv_T_theta2, self.omega_sp, self.zeta_sp
        za = -it2  # Z_alpha / V
        mq = -2.0 * z * w + it2
        ma = -it2 * mq - w * w
        if mq >= 0:
            raise ValueError(f"case {self.name}: M_q = {mq:g} >= 0 "
                             "(need 2 zeta omega > 1/T_theta2)")
        A = np.array([[za, 1.0], [ma, mq]])
        B = np.array([[0.0, za], [self.K, ma]])
        C = np.array([[0.0, DEG]])
        D = np.zeros((1, 2))
        return signal.StateSpace(A, B, C, D)

    def fcs_tf(self) -> tuple[np.ndarray, np.ndarray]:
        num, den = np.array([1.0]), np.array([1.0])
        if self.actuator is not None:
            wa, za = self.actuator
            num, den = np.polymul(num, [wa * wa]), np.polymul(den, [1.0, 2 * za * wa, wa * wa])
        if self.lead_lag is not None:
            zr, pl = self.lead_lag
            num, den = np.polymul(num, [pl / zr, pl]), np.polymul(den, [1.0, pl])
        return num, den

    def q_over_u(self, omega: np.ndarray) -> np.ndarray:
        """Exact q (deg/s) / u (deg) including the delay."""
        s = 1j * np.asarray(omega, float)
        num, den = self.fcs_tf()
        sp = (self.K * (s + self.inv_T_theta2)
              / (s * s + 2 * self.zeta_sp * self.omega_sp * s + self.omega_sp**2))
        return np.asarray(sp * np.polyval(num, s) / np.polyval(den, s)
                          * np.exp(-self.delay_s * s))

    def gust_tf(self, omega: np.ndarray) -> np.ndarray:
        """q (deg/s) per unit-PSD white noise into the Dryden filter (turbulence scale 1)."""
        s = 1j * np.asarray(omega, float)
        ss = self.airframe_ss()
        n, d = signal.ss2tf(ss.A, ss.B, ss.C, ss.D, input=1)
        dr = dryden_w(1.0, 533.4, self.V_mps)
        dn, dd = signal.ss2tf(dr.A, dr.B, dr.C, dr.D)
        return np.asarray(np.polyval(n[0], s) / np.polyval(d, s)
                          * np.polyval(dn[0], s) / np.polyval(dd, s) / self.V_mps)

    def truth(self) -> dict[str, float]:
        """The LOES parameters the benchmark judges against (module docstring)."""
        exact = {"K": self.K, "inv_T_theta2": self.inv_T_theta2, "zeta_sp": self.zeta_sp,
                 "omega_sp": self.omega_sp, "tau": self.delay_s}
        if not self.high_order:
            return exact
        return loes_equivalent(self.q_over_u, self.fit_range, exact)


def pitch_rate_sp(omega: np.ndarray, x: np.ndarray) -> np.ndarray:
    """K (s + 1/T_theta2) e^(-tau s) / (s^2 + 2 zeta omega s + omega^2), x in PARAMS order."""
    s = 1j * np.asarray(omega, float)
    K, it2, z, w, tau = x
    return np.asarray(K * (s + it2) * np.exp(-tau * s) / (s * s + 2 * z * w * s + w * w))


def loes_equivalent(h, fit_range: tuple[float, float], start: dict[str, float]
                    ) -> dict[str, float]:
    """Seed Eq. 3 equivalent of the exact response ``h`` (scipy least_squares)."""
    x0 = [start[p] for p in PARAMS]
    x0[-1] += 0.03
    out = equivalent_fit(h, pitch_rate_sp, x0, fit_range, list(PARAMS))
    out.pop("cost")
    return out


# --- records -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Record:
    time_s: np.ndarray  # 50 Hz
    u: np.ndarray  # command, deg
    q: np.ndarray  # measured pitch rate, deg/s
    segments: tuple[tuple[int, int], ...]  # sample ranges of the sweeps
    noise_sd: float  # deg/s, white, per sample
    turb_scale: float  # multiplier of the unit-PSD gust response


def timeline(case: Case) -> tuple[object, ...]:
    ev: list[object] = [Trim(3.0)]
    for k in range(case.n_sweeps):
        ev += [Sweep(case.plan, f"sweep_{k + 1}"), Trim(8.0 if k + 1 < case.n_sweeps else 3.0)]
    return tuple(ev)


def _lsim(sys: tuple[np.ndarray, ...], u: np.ndarray) -> np.ndarray:
    """Response from rest of a continuous single-input single-output system (A, B, C, D) or
    (num, den) to ``u`` sampled at 1 kHz, exact for an input linear between the samples
    (first-order hold, as ``scipy.signal.lsim(..., interp=True)``): the FOH discretisation
    run as second-order sections (``sosfilt``, fast)."""
    d = signal.cont2discrete(sys, 1.0 / INTERNAL_HZ, method="foh")
    if len(d) == 5:  # (A, B, C, D, dt)
        z, p, k = signal.ss2zpk(*d[:4])
    else:  # (num, den, dt)
        z, p, k = signal.tf2zpk(np.ravel(d[0]), d[1])
    return np.asarray(signal.sosfilt(signal.zpk2sos(z, p, k), u))


def simulate(case: Case, seed: int, noise_seed: int | None = None) -> Record:
    """One record; ``noise_seed`` (default: ``seed``'s stream) draws turbulence and sensor
    noise separately, so that one pilot input can be flown in many atmospheres."""
    rng = np.random.default_rng(seed)
    time_s, force, events = render_timeline(timeline(case), rng)  # type: ignore[arg-type]
    u = force + lowpass_noise(rng, len(time_s), 0.02 * case.plan.amp_mid, 12.0)
    num, den = case.fcs_tf()
    t = time_s - time_s[0]
    delta = u if not case.high_order else _lsim((num, den), u)
    ss = case.airframe_ss()
    q_clean = _lsim((ss.A, ss.B[:, :1], ss.C, ss.D[:, :1]),
                    shift(np.asarray(delta), case.delay_s) / DEG)
    # gust: unit-PSD white noise -> Dryden (sigma 1 m/s) -> alpha_g = w_g / V -> q
    if noise_seed is not None:
        rng = np.random.default_rng([seed, noise_seed])
    dr = dryden_w(1.0, 533.4, case.V_mps)
    white = rng.standard_normal(len(t)) * math.sqrt(INTERNAL_HZ)
    wg = _lsim((dr.A, dr.B, dr.C, dr.D), white)
    q_gust = _lsim((ss.A, ss.B[:, 1:], ss.C, ss.D[:, 1:]), wg / case.V_mps)
    step = INTERNAL_HZ // SAMPLE_HZ
    sweeps = [e for e in events if str(e["event"]).startswith("sweep")]
    segs = tuple((math.floor(float(str(e["start_s"])) * SAMPLE_HZ),
                  math.ceil(float(str(e["end_s"])) * SAMPLE_HZ) + 1) for e in sweeps)
    qc = np.asarray(q_clean)[::step]
    qg = np.asarray(q_gust)[::step]
    inside = np.concatenate([np.arange(a, min(b, len(qc))) for a, b in segs])
    ref = float(np.std(qc[inside]))
    turb_scale = case.turbulence * ref / float(np.std(qg[inside]))
    noise_sd = case.noise * ref
    q = qc + turb_scale * qg + noise_sd * rng.standard_normal(len(qc))
    segs = tuple((a, min(b, len(qc))) for a, b in segs)
    return Record(time_s[::step], np.asarray(u)[::step], q, segs, noise_sd, turb_scale)


def noise_psd(case: Case, rec: Record, omega: np.ndarray) -> np.ndarray:
    """Two-sided discrete-time PSD S_v (per sample, E|V_k|^2 = N S_v) of the output
    disturbance at ``omega`` rad/s: fs |G_gust|^2 scale^2 + sigma_noise^2."""
    return np.asarray(SAMPLE_HZ * rec.turb_scale**2 * np.abs(case.gust_tf(omega)) ** 2
                      + rec.noise_sd**2)
