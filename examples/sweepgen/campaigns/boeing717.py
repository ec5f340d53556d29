"""Boeing 717 campaigns: control column redesign (717_column) and the quick look."""

from __future__ import annotations

from ..atmosphere import TurbulenceSpec
from ..models import Airframe, FeelSystem
from ..pilot import PullRelease, Sweep, SweepPlan, Trim
from ..records import Campaign, PilotedRecord, build_piloted
from ..sensors import Sensor
from ..tables import piloted_tables


def condition_717(name: str, variant: str
                  ) -> tuple[dict[str, object], Airframe, float, float, float]:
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


def sensors_717(alpha0: float, theta0: float, col0: float, q_delay: float,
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


# Hands-off time after the release of the pull (s): about 1.5 to 2 phugoid cycles, as a
# flight-test card would ask for them at each condition (the cruise phugoid is the slowest).
PHUGOID_FREE_S = {"climb": 140.0, "cruise": 200.0, "approach": 90.0, "landing": 80.0}


def flight_timeline(plan: SweepPlan, force_per_g: float, free_s: float
                    ) -> tuple[Trim | Sweep | PullRelease, ...]:
    """The seed's procedure: a sweep, the phugoid pull-and-release, the repeat sweep.

    The pull is 0.2 g worth of force (0.2 x F/g lb) held 4 s, then hands off for
    ``free_s`` s; the repeat sweep starts when the hands-off time is over.
    """
    return (Trim(4.0), Sweep(plan, "sweep_1"), Trim(5.0),
            PullRelease(round(0.2 * force_per_g, 1), 4.0, free_s, "pull_release"),
            Sweep(plan, "sweep_2"), Trim(6.0))


def sweep_plan_717(force_per_g: float, omega_end: float, top_cycles: int) -> SweepPlan:
    k = force_per_g / 60.0  # the pilot aims at the same load factor: inputs scale with F/g
    return SweepPlan(omega_end=omega_end, top_cycles=top_cycles, amp_low=3.0 * k,
                     amp_mid=10.0 * k, amp_high=16.0 * k)


FEEL_717_ORIG = FeelSystem(static_gain_in_per_lb=0.100, omega=20.4, zeta=0.41, delay_s=0.004)
FEEL_717_NEW = FeelSystem(static_gain_in_per_lb=0.097, omega=19.8, zeta=0.43, delay_s=0.004)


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
- The seed's procedure in every file: a sweep, the phugoid pull-and-release
  (a 0.2 g pull held 4 s, then hands off for about two phugoid cycles), the
  repeat sweep. Both sweeps are flown the same way, 0.37 to 38 rad/s nominal,
  with extra cycles at the top ("special attention was paid to the high
  frequencies"): the column fit (Eq. 6, 0.3-30 rad/s) and the end-to-end fits
  (0.1-10 rad/s) can use the same data. The phugoid is in the free response
  after the release; nz (c.g. accelerometer) and the alpha vane are recorded
  for the simultaneous q and nz fit (seed Eqs. 4 and 5) that identifies
  1/T_theta2.
"""


def records_717_column() -> list[PilotedRecord]:
    recs = []
    for i, cname in enumerate(("climb", "cruise", "approach")):
        for j, variant in enumerate(("orig", "new")):
            cond, air, fg, alpha0, sw = condition_717(cname, variant)
            plan = sweep_plan_717(fg, omega_end=38.0, top_cycles=6)
            feel = FEEL_717_ORIG if variant == "orig" else FEEL_717_NEW
            q_delay = 0.020 if variant == "orig" else 0.012
            recs.append(PilotedRecord(
                name=f"{variant}_{cname}", seed=7170 + 10 * i + j, condition=cond, feel=feel,
                airframe=air,
                timeline=flight_timeline(plan, fg, PHUGOID_FREE_S[cname]),
                turbulence=TurbulenceSpec(sw),
                sensors=sensors_717(alpha0, alpha0, 0.6 if cname == "cruise" else 1.1, q_delay,
                                     False, air.V_tas_mps),
                notes=("original column, original-certification aircraft" if variant == "orig"
                       else "redesigned column, pre-delivery production aircraft"),
            ))
    return recs


COLUMN = Campaign("717_column", "Boeing 717 control column redesign (example data)",
                  INTRO_717_COLUMN, records_717_column,
                  build_piloted, piloted_tables)  # type: ignore[arg-type]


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
    cond, air, fg, alpha0, _ = condition_717("cruise", "orig")
    plan = SweepPlan(low_period_s=12.0, n_low_cycles=1, omega_start=0.6, omega_end=10.0,
                     ratio_low=1.3, ratio_high=1.15, amp_low=4.0 * fg / 60.0,
                     amp_mid=14.0 * fg / 60.0, amp_high=12.0 * fg / 60.0)
    sensors = sensors_717(alpha0, alpha0, 0.6, 0.020, False, air.V_tas_mps)
    sensors["col_force"] = Sensor(0.15, 0.05, full_scale=16.0)
    return [PilotedRecord(
        name="cruise_short", seed=7300, condition=cond, feel=FEEL_717_ORIG, airframe=air,
        timeline=(Trim(3.0), Sweep(plan, "sweep_1"), Trim(3.0)),
        turbulence=TurbulenceSpec(1.8), sensors=sensors,
        notes="one short sweep in moderate turbulence; col_force transducer range +/- 16 lb",
    )]


QUICK_LOOK = Campaign("717_quick_look",
                      "Boeing 717 quick look at a short, clipped sweep (example data)",
                      INTRO_717_QUICK_LOOK, records_717_quick_look,
                      build_piloted, piloted_tables)  # type: ignore[arg-type]
