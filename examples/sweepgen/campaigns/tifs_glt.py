"""TIFS GLT model following (tifs_glt): model computer, in-flight simulator, MUAD."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import signal

from fqcheck.data.models import TransferFunctionModel

from ..atmosphere import dryden_w
from ..constants import DEG, INTERNAL_HZ
from ..models import FeelSystem
from ..pilot import Sweep, SweepPlan, Trim, lowpass_noise, render_timeline
from ..records import Built, Campaign
from ..sensors import Sensor, measure, sensor_truth
from ..simulation import simulate_tf
from ..standards import muad_upper_gain_db
from ..tables import columns_table, md_table, segments_rows
from ..truth import eq4_response, equivalent_fit, tf_dict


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
    # FeelSystem is a frozen dataclass: one shared default instance is safe
    feel: FeelSystem = FeelSystem(static_gain_in_per_lb=0.12, omega=16.0, zeta=0.6)  # noqa: RUF009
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
        "sensors": sensor_truth(sensors), "events": events,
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


TIFS_GLT = Campaign("tifs_glt", "TIFS GLT model following (example data)", INTRO_TIFS,
                    records_tifs, build_tifs, tifs_tables)  # type: ignore[arg-type]
