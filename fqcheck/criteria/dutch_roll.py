"""Dutch roll: minimum zeta_d, zeta_d omega_d and omega_d per Level, flight phase, category
and class (MIL-F-8785C 3.3.1.1 Table VI; MIL-STD-1797A App. A 4.6.1.1 Table XL), from the
lateral LOES zeta_d, omega_d.

Table VI's footnotes, as data (``dutch_roll.phi_beta.threshold``,
``dutch_roll.level_n.phi_beta_coefficient``, ``dutch_roll.III.zeta_d_cap``):

- when omega_d^2 |phi/beta|_d > 20 (rad/s)^2 the zeta_d omega_d minimum of Level n rises by
  k_n (omega_d^2 |phi/beta|_d - 20), k = 0.014, 0.009, 0.005; ``phi_beta_d`` (|phi/beta|_d,
  rad/rad) is an input; without it the rise is not applied and the reason says up to which
  |phi/beta|_d the Level holds;
- the governing damping is the larger required zeta_d, except that Class III never needs
  more than zeta_d = 0.7: its zeta_d omega_d minimum is min(minimum, 0.7 omega_d).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

from fqcheck.criteria._common import (
    LevelSet,
    Limit,
    Quantity,
    as_number,
    as_range,
    base_from,
    boundaries_for,
    class_chain,
    keys_for,
    missing,
    not_evaluated,
    range_verdict,
)
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BoundaryRef, Verdict

ID = "dutch_roll"
TITLE = "Dutch roll damping and frequency (zeta_d, zeta_d omega_d, omega_d)"
REFERENCES = ("MIL-F-8785C 3.3.1.1, Table VI and its footnotes",
              "MIL-STD-1797A App. A 4.6.1.1, Table XL")
PREFIXES = ("dutch_roll",)


def _number(bset: BoundarySet, options: Options, tail: str) -> tuple[float, BoundaryRef] | None:
    ref = bset.get(*keys_for(ID, options, tail))
    return None if ref is None else (as_number(ref), ref)


def _raised(ref: BoundaryRef, lo: float, why: str) -> BoundaryRef:
    """The zeta_d omega_d minimum ``ref`` moved to ``lo`` at this point, saying why."""
    note = f"{ref.note}; " if ref.note else ""
    return replace(ref, value=(lo, as_range(ref)[1]), note=f"{note}{why}")


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    miss = missing(inputs, ["zeta_d", "omega_d"])
    if miss:
        return not_evaluated(id, ID, inputs, options,
                             f"the lateral LOES parameter(s) {', '.join(miss)} are missing.")
    names = ["zeta_d", "omega_d"] + ([] if missing(inputs, ["phi_beta_d"]) else ["phi_beta_d"])
    threshold = _number(bset, options, "phi_beta.threshold")
    coeffs = {n: _number(bset, options, f"level_{n}.phi_beta_coefficient") for n in (1, 2, 3)}
    cap = _number(bset, options, "zeta_d_cap") if "III" in class_chain(
        options.aircraft_class) else None

    def quantities(v: Mapping[str, float]) -> dict[str, float]:
        out = {"zeta_d": v["zeta_d"], "omega_d": v["omega_d"],
               "zeta_omega_d": v["zeta_d"] * v["omega_d"]}
        if "phi_beta_d" in v:
            out["phi_beta_d"] = v["phi_beta_d"]
            out["omega_d2_phi_beta"] = v["omega_d"] ** 2 * v["phi_beta_d"]
        return out

    def adjust(levels: LevelSet, q: Mapping[str, float]) -> LevelSet:
        new: dict[int, tuple[Limit, ...]] = {}
        for n, lims in levels.levels.items():
            out = []
            for lim in lims:
                ref = lim.ref
                if lim.quantities == ("zeta_omega_d",):
                    lo = as_range(ref)[0] or 0.0
                    excess = q.get("omega_d2_phi_beta", 0.0) - (threshold[0] if threshold
                                                                else math.inf)
                    if excess > 0 and coeffs[n] is not None:
                        lo += coeffs[n][0] * excess  # type: ignore[index]
                        ref = _raised(ref, lo, f"raised by {coeffs[n][0]:g} x (omega_d^2 "  # type: ignore[index]
                                      f"|phi/beta|_d - 20) = {lo:.4g} rad/s (Table VI footnote)")
                    if cap is not None and lo > cap[0] * q["omega_d"]:
                        ref = _raised(ref, cap[0] * q["omega_d"],
                                      f"Class III needs no more than zeta_d {cap[0]:g}: "
                                      f"{cap[0]:g} omega_d = {cap[0] * q['omega_d']:.4g} rad/s")
                out.append(Limit(ref, lim.quantities))
            new[n] = tuple(out)
        return LevelSet(new)

    base = base_from(inputs, names)
    w = inputs.value("omega_d") or math.nan
    extra: dict[str, object] = {}
    if "phi_beta_d" not in names and threshold is not None and w > 0:
        limit = threshold[0] / w**2
        extra["phi_beta_d_assumed_max"] = limit
        extra["note"] = (f"|phi/beta|_d not given: the Table VI footnote raise of the zeta_d "
                         f"omega_d minimum is not applied; the Level holds for |phi/beta|_d "
                         f"<= {limit:.3g} (omega_d^2 |phi/beta|_d <= 20 (rad/s)^2)")
    v = range_verdict(
        id=id, criterion=ID, inputs=inputs, options=options, bset=bset, prefix=ID,
        base=base, quantities=quantities,
        checked=[Quantity("zeta_d", "-"), Quantity("zeta_omega_d", "rad/s"),
                 Quantity("omega_d", "rad/s")],
        adjust=adjust, extra_details=extra,
    )
    if v.evaluated and "note" in extra:
        return replace(v, reason=f"{v.reason.rstrip('.')}; {extra['note']}.")
    return v
