"""TU Delft SIMONA (simona): the control column and the motion-system delay."""

from __future__ import annotations

from ..models import FeelSystem
from ..pilot import Sweep, SweepPlan, Trim
from ..records import (
    Built,
    Campaign,
    ColumnRecord,
    MotionRecord,
    build_column,
    build_motion,
)
from ..sensors import Sensor
from ..tables import md_table, segments_rows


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


SIMONA = Campaign("simona", "TU Delft SIMONA: control column and motion system (example data)",
                  INTRO_SIMONA, records_simona,
                  lambda r: build_column(r) if isinstance(r, ColumnRecord)  # type: ignore[arg-type]
                  else build_motion(r), simona_tables)  # type: ignore[arg-type]
