"""MD-11 campaigns: bare airframe from databus data, MD-11 vs MD-10 same type rating."""

from __future__ import annotations

from ..atmosphere import TurbulenceSpec
from ..models import Airframe, ControlSystem, FeelSystem
from ..pilot import PullRelease, Sweep, Trim
from ..records import Campaign, PilotedRecord, build_piloted
from ..sensors import Sensor
from ..tables import piloted_tables
from .boeing717 import flight_timeline, sensors_717, sweep_plan_717


def records_md11_bare() -> list[object]:
    air = Airframe(V_tas_mps=165.0, omega_sp=1.25, zeta_sp=0.45, inv_T_theta2=0.85,
                   omega_ph=0.085, zeta_ph=0.06, X_alpha=7.0, nz_per_unit=0.06, delay_s=0.0,
                   lever_m=4.0)
    plan = sweep_plan_717(83.0, omega_end=10.0, top_cycles=3)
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
            timeline=flight_timeline(sweep_plan_717(70.0, 12.0, 4), 70.0, 130.0),
            turbulence=TurbulenceSpec(0.4),
            sensors=sensors_717(4.5, 4.5, 1.0, 0.0, False, 140.0),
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
Each file follows the seed's procedure: a sweep, the phugoid pull-and-release
(a 0.2 g pull held 4 s, hands off for about two phugoid cycles), the repeat
sweep; nz (c.g. accelerometer) and the alpha vane are recorded, so the phugoid
and 1/T_theta2 (simultaneous q and nz fit) come from each aircraft's own data.
"""


MD11_MD10 = Campaign("md11_md10_str", "MD-11 with LASE vs MD-10, same type rating (example data)",
                     INTRO_MD11_MD10, records_md11_md10,
                     build_piloted, piloted_tables)  # type: ignore[arg-type]


MD11_BARE = Campaign("md11_bare_airframe", "MD-11 bare airframe from databus data (example data)",
                     INTRO_MD11_BARE, records_md11_bare,
                     build_piloted, piloted_tables)  # type: ignore[arg-type]
