"""Boeing 717 original certification (717_certification): expected levels per condition."""

from __future__ import annotations

from ..atmosphere import TurbulenceSpec
from ..records import Built, Campaign, PilotedRecord, build_piloted
from ..standards import cap_level, damping_level, delay_level
from ..tables import md_table, piloted_tables
from .boeing717 import (
    FEEL_717_ORIG,
    PHUGOID_FREE_S,
    condition_717,
    flight_timeline,
    sensors_717,
    sweep_plan_717,
)


def records_717_certification() -> list[PilotedRecord]:
    recs = []
    for i, cname in enumerate(("climb", "cruise", "approach", "landing")):
        cond, air, fg, alpha0, sw = condition_717(cname, "orig")
        plan = sweep_plan_717(fg, omega_end=12.0, top_cycles=4)
        turb = TurbulenceSpec(sw, 457.2 if cname == "landing" else 533.4)
        recs.append(PilotedRecord(
            name=cname, seed=7100 + i, condition=cond, feel=FEEL_717_ORIG, airframe=air,
            timeline=flight_timeline(plan, fg, PHUGOID_FREE_S[cname]),
            turbulence=turb,
            sensors=sensors_717(alpha0, alpha0, 0.6 if cname == "cruise" else 1.1, 0.020, True,
                                 air.V_tas_mps),
            notes="original certification, flying-qualities sweeps (0.37-12 rad/s nominal)",
        ))
    return recs


def expected_levels(category: str, a: dict[str, float], tau: float) -> dict[str, int]:
    """Levels of the exact truth against the standards' numbers (``standards``): CAP and
    zeta_sp of the airframe, the equivalent delay ``tau`` of the end-to-end q/col_force (the
    pilot's input: feel system and airframe delay together)."""
    return {"CAP": cap_level(a["CAP"], category),
            "zeta_sp": damping_level(a["zeta_sp"], category),
            "equivalent_delay": delay_level(tau)}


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
             "CAP and zeta_sp limits for the flight-phase category (B: climb, cruise; C: "
             "approach, landing; MIL-F-8785C Table IV and Figs. 2-3) and equivalent delay "
             "L1 <= 0.10 s, L2 <= 0.20 s, L3 <= 0.25 s (MIL-STD-1797A 4.2.1.2), as the "
             "generator writes them down in `examples/sweepgen/standards.py` (with their "
             "sources; not fqcheck's boundary files). "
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
- The seed's procedure in every file: a flying-qualities sweep (0.37 to
  12 rad/s nominal, a few extra cycles at the top), the phugoid pull-and-release
  (a 0.2 g pull held 4 s, then hands off for about two phugoid cycles), the
  repeat sweep. nz (c.g. accelerometer), the alpha vane and V_tas are recorded:
  the phugoid comes from the free response after the release, 1/T_theta2 from
  the simultaneous q and nz fit (Eqs. 4 and 5).
- n/alpha = (V/g)(1/T_theta2) with V = V_tas of the condition; CAP =
  omega_sp^2/(n/alpha).
"""


CERTIFICATION = Campaign("717_certification",
                         "Boeing 717 original certification sweeps (example data)",
                         INTRO_717_CERT, records_717_certification,
                         build_piloted, certification_tables)  # type: ignore[arg-type]
