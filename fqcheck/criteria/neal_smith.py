"""Neal-Smith: pilot-in-the-loop closure of pitch attitude (Neal and Smith, AFFDL-TR-70-74;
the procedure as NASA-CR-179654 pp. 3-7 and the NASA Dryden NealSmith.m give it).

Pilot  Y_p = K_p e^(-tau_pilot s) (T_L s + 1) / (T_I s + 1), tau_pilot = 0.3 s (Dryden
default; Abzug and Larrabee; NASA-CR-179654);
aircraft theta/F from the pitch LOES, (q/F)/s with
q/F = K (s + 1/T_theta2) e^(-tau s) / (s^2 + 2 zeta_sp omega_sp s + omega_sp^2),
or from a frequency response when no LOES is given. Closed loop T = Y_p G / (1 + Y_p G).

Requirements: phase of T = -90 deg at w_BW, droop min |T| >= -3 dB for w <= w_BW; among
the pilots that meet both, the one with the least resonance max |T| is taken. Outputs:
pilot compensation angle((j w_BW T_L + 1)/(j w_BW T_I + 1)) (deg) and resonance (dB).

Pilot family (a modelling choice, documented): the compensation is pure lead (T_I = 0,
T_L = tan(phi)/w_BW) or pure lag (T_L = 0, T_I = tan(-phi)/w_BW) for a compensation angle
phi in (-85, 85) deg; for each phi the -90 deg condition fixes K_p: with L = K_p L0 and
T = -j r, L = -j r / (1 + j r), i.e. arg L = -180 + atan(1/r), |L| = r / sqrt(1 + r^2).

w_BW (3.0 rad/s, Categories A and C) and the Level regions are data (set
``neal-smith-dryden``; the regions are tagged unverified, so a check on them is advisory);
``Options.neal_smith_omega_bw`` overrides w_BW.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from fqcheck.criteria._common import (
    as_number,
    base_from,
    boundaries_for,
    finish,
    level_name,
    level_uncertainty,
    missing,
    not_evaluated,
    polygon_regions,
    region_levels,
)
from fqcheck.criteria._levels import alternative_outcomes
from fqcheck.criteria.boundaries import BoundarySet
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BEYOND_LEVEL_3, BoundaryRef, Verdict

ID = "neal_smith"
TITLE = "Neal-Smith pilot-loop closure (pilot compensation, closed-loop resonance)"
REFERENCES = (
    "Neal and Smith, AFFDL-TR-70-74 (1970), pilot-loop closure",
    "Level regions of the NASA Dryden NealSmithCrit.m (unverified)",
)
PREFIXES = ("neal_smith",)
AXES = ("compensation_deg", "resonance_db")
PARAMS = ("zeta_sp", "omega_sp", "inv_T_theta2", "tau")
DROOP_DB = -3.0
PHI_MAX_DEG = 85.0


@dataclass(frozen=True)
class PilotClosure:
    """The Neal-Smith closure: compensation (deg), resonance (dB), droop (dB), pilot."""

    compensation_deg: float
    resonance_db: float
    droop_db: float
    K_p: float
    T_L: float
    T_I: float


def loes_attitude(omega: np.ndarray, v: Mapping[str, float]) -> np.ndarray:
    """theta/F = (q/F)/s of the short-period LOES (K = 1 if absent)."""
    s = 1j * omega
    K = v.get("K", 1.0)
    q = (K * (s + v["inv_T_theta2"]) * np.exp(-v["tau"] * s)
         / (s**2 + 2 * v["zeta_sp"] * v["omega_sp"] * s + v["omega_sp"] ** 2))
    return np.asarray(q / s)


def _closures(phi_deg: np.ndarray, omega: np.ndarray, G: np.ndarray, G_bw: complex,
              w_bw: float, pilot_delay: float) -> tuple[np.ndarray, ...]:
    """Vectorised over phi: (K_p, resonance dB, droop dB, feasible)."""
    phi = np.radians(phi_deg)[:, None]
    tl = np.where(phi > 0, np.tan(phi) / w_bw, 0.0)
    ti = np.where(phi < 0, np.tan(-phi) / w_bw, 0.0)

    def pilot(w: np.ndarray | float) -> np.ndarray:
        s = 1j * np.asarray(w)
        return np.asarray(np.exp(-pilot_delay * s) * (tl * s + 1) / (ti * s + 1))

    L0_bw = (pilot(w_bw) * G_bw)[:, 0]
    psi = np.degrees(np.angle(L0_bw))  # (-180, 180]; the target is in (-180, -90)
    feasible = (psi > -180.0 + 1e-9) & (psi < -90.0 - 1e-9)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = 1.0 / np.tan(np.radians(psi + 180.0))
        K_p = np.where(feasible, r / np.sqrt(1 + r**2) / np.abs(L0_bw), np.nan)
    L = K_p[:, None] * pilot(omega) * G[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        T_db = 20 * np.log10(np.abs(L / (1 + L)))
    low = omega <= w_bw * (1 + 1e-12)
    droop = np.min(np.where(low[None, :], T_db, np.inf), axis=1)
    resonance = np.max(T_db, axis=1)
    ok = feasible & (droop >= DROOP_DB - 1e-9)
    return K_p, resonance, droop, ok, tl[:, 0], ti[:, 0]


def pilot_closure(omega: np.ndarray, G: np.ndarray, G_bw: complex, w_bw: float,
                  pilot_delay: float = 0.3) -> PilotClosure | None:
    """The least-resonance pilot meeting the -90 deg and droop requirements, or None."""
    phis = np.linspace(-PHI_MAX_DEG, PHI_MAX_DEG, 341)
    _, res, _, ok, _, _ = _closures(phis, omega, G, G_bw, w_bw, pilot_delay)
    if not np.any(ok):
        return None
    i = int(np.argmin(np.where(ok, res, np.inf)))
    lo, hi = phis[max(i - 1, 0)], phis[min(i + 1, len(phis) - 1)]

    def f(p: float) -> float:
        _, rr, _, okk, _, _ = _closures(np.array([p]), omega, G, G_bw, w_bw, pilot_delay)
        return float(rr[0]) if okk[0] else 1e6

    best = phis[i]
    if hi > lo:
        from scipy.optimize import minimize_scalar  # here: `fqcheck validate` loads no scipy

        opt = minimize_scalar(f, bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-3})
        if opt.fun < f(best):
            best = float(opt.x)
    K_p, res, droop, ok, tl, ti = _closures(np.array([best]), omega, G, G_bw, w_bw,
                                            pilot_delay)
    return PilotClosure(float(best), float(res[0]), float(droop[0]), float(K_p[0]),
                        float(tl[0]), float(ti[0]))


def _omega_bw(options: Options, bset: BoundarySet) -> tuple[float | None, BoundaryRef | None]:
    if options.neal_smith_omega_bw is not None:
        return float(options.neal_smith_omega_bw), None
    c, k = options.category, options.aircraft_class
    ref = bset.get(f"neal_smith.{c}.{k}.omega_bw", f"neal_smith.{c}.omega_bw",
                   "neal_smith.omega_bw")
    return (as_number(ref), ref) if ref is not None else (None, None)


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries_for(options, boundaries)
    w_bw, bw_ref = _omega_bw(options, bset)
    if w_bw is None:
        return not_evaluated(
            id, ID, inputs, options,
            f"no Neal-Smith bandwidth frequency for Category {options.category}: set "
            "Options.neal_smith_omega_bw or supply neal_smith.<CAT>.omega_bw.")
    regions = polygon_regions(bset, "neal_smith", options)
    if not regions:
        return not_evaluated(id, ID, inputs, options,
                             "the boundary set has no Neal-Smith Level regions.")
    use_loes = not missing(inputs, PARAMS)
    base = base_from(inputs, PARAMS) if use_loes else {}
    if use_loes:
        omega, G_all = np.zeros(0), np.zeros(0, complex)
    elif inputs.response is not None:
        data = inputs.response
        keep = np.ones(len(data.omega), bool) if data.coherence is None else (
            data.coherence >= options.coherence_threshold)
        omega = data.omega[keep]
        G_all = data.attitude()[keep]
        if len(omega) < 2 or not (omega[0] <= w_bw <= omega[-1]):
            return not_evaluated(id, ID, inputs, options,
                                 f"the coherent response does not span w_BW = {w_bw:g} rad/s.")
    else:
        return not_evaluated(id, ID, inputs, options,
                             f"Neal-Smith needs the pitch LOES ({', '.join(PARAMS)}) or a "
                             "frequency response; missing: "
                             f"{', '.join(missing(inputs, PARAMS))}.")

    def closure(v: Mapping[str, float], wb: float = w_bw) -> PilotClosure | None:
        if use_loes:
            w = np.logspace(math.log10(wb) - 2.5, math.log10(wb) + 1.5, 1500)
            G = loes_attitude(w, v)
            G_bw = complex(loes_attitude(np.array([wb]), v)[0])
        else:
            w, G = omega, G_all
            if not (w[0] <= wb <= w[-1]):
                return None
            lw = np.log(w)
            G_bw = complex(np.interp(math.log(wb), lw, np.abs(G)) * np.exp(
                1j * np.interp(math.log(wb), lw, np.unwrap(np.angle(G)))))
        return pilot_closure(w, G, G_bw, wb, options.pilot_delay_s)

    levels = region_levels(regions, AXES)

    def level_at(c: PilotClosure | None) -> int:
        return BEYOND_LEVEL_3 if c is None else levels.level(
            {AXES[0]: c.compensation_deg, AXES[1]: c.resonance_db})

    v0 = {k: v for k, (v, _) in base.items()}
    nominal = closure(v0)
    if nominal is None:
        return not_evaluated(id, ID, inputs, options,
                             f"no pilot lead/lag within +/-{PHI_MAX_DEG:g} deg gives -90 deg "
                             f"closed-loop phase at w_BW = {w_bw:g} rad/s with droop no worse "
                             "than -3 dB.", boundaries=tuple(regions.values()))
    x, y = nominal.compensation_deg, nominal.resonance_db
    point = {AXES[0]: x, AXES[1]: y}
    level = level_at(nominal)

    def level_of(v: Mapping[str, float]) -> int:
        return level_at(closure(v))

    uncertain, _ = level_uncertainty(base, level_of, level) if base else (None, [])
    margin, munits, per = levels.margin(point, options.required_level,
                                        {AXES[0]: "deg", AXES[1]: "dB"})
    refs = levels.refs() + ((bw_ref,) if bw_ref else ())
    req = options.required_level

    def outcome(name: str, alt: BoundaryRef) -> tuple[int | None, bool]:
        if bw_ref is not None and name == bw_ref.name:
            lv = level_at(closure(v0, as_number(alt)))
        else:
            lv = levels.substituted(name, alt).level(point)
        return lv, lv <= req

    alternatives = alternative_outcomes(refs, outcome, (level, level <= req))
    deciding = levels.deciding(point, level) + ([bw_ref] if bw_ref else [])
    reason = f"{level_name(level)} (required: Level {options.required_level})"
    v = Verdict(
        id=id, criterion=ID, subject=inputs.subject, subject_kind=inputs.subject_kind,
        values={"compensation_deg": x, "resonance_db": y, "droop_db": nominal.droop_db,
                "omega_bw": w_bw, "K_p": nominal.K_p, "T_L": nominal.T_L, "T_I": nominal.T_I},
        passed=level <= options.required_level, level=level,
        required_level=options.required_level, margin=margin,
        margin_units=munits if margin is not None else "",
        boundaries=refs, level_uncertain=uncertain, reason=reason,
        details={"label": inputs.label, "x": x, "y": y, "margins": per,
                 "source": "loes" if use_loes else "response",
                 "pilot_delay_s": options.pilot_delay_s},
    )
    return finish(v, deciding, options, alternatives)
