"""Record definitions and their builders (simulated columns, events, truth); a campaign."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from fqcheck.data.models import TransferFunctionModel

from .atmosphere import TurbulenceSpec
from .constants import INTERNAL_HZ
from .models import (
    AIRFRAME_OUTPUTS,
    Airframe,
    ControlSystem,
    FeelSystem,
    airframe_ss,
    channel_tf,
    eq4_truth,
)
from .pilot import Event, lowpass_noise, render_timeline
from .sensors import Sensor, measure, sensor_truth
from .simulation import simulate_airframe, simulate_tf
from .truth import bandwidth, eq4_response, equivalent_fit, tf_dict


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
             "sensors": sensor_truth(rec.sensors), "events": events,
             "transfer_functions": {"col_pos/col_force": tf_dict(fm.num, fm.den, fm.delay_s)}}
    return Built(cols, events, truth, clean)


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
             "sensors": sensor_truth(r.sensors), "events": events,
             "transfer_functions": {"q_platform/q_command": tf_dict(pm.num, pm.den,
                                                                    pm.delay_s)}}
    return Built(cols, events, truth, clean)


@dataclass(frozen=True)
class Campaign:
    name: str
    title: str
    intro: str  # Markdown: what the campaign shows and how to use it
    records: Callable[[], list[object]]
    build: Callable[[object], Built]
    tables: Callable[[list[object], list[Built]], str]
