"""MUAD: maximum unnoticeable added dynamics (MIL-STD-1797A App. A; Wood & Hodgkinson).

The HOS/LOES mismatch (gain dB, phase deg) must lie inside four envelopes over the overlap
of ``options.muad_band`` (default 0.1-10 rad/s, the LOES matching band of MIL-STD-1797A)
and the data; as the NASA Dryden LoesBound.m codes them:

    upper gain   |(3.16 s^2 + 31.61 s + 22.79) / (s^2 + 27.14 s + 1.84)|
    lower gain   |(0.095 s^2 + 9.92 s + 2.15) / (s^2 + 11.6 s + 4.95)|
    upper phase  arg[(68.89 s^2 + 1100.12 s - 275.22) / (s^2 + 39.94 s + 9.99)]
    lower phase  arg[(475.32 s^2 + 184100 s + 29460) / (s^2 + 11.66 s + 0.039)]

at s = j w; only the gain of the gain envelopes and the phase of the phase envelopes are
used. The coefficients are data (boundary set ``muad``) and can be replaced; a set may add
a delay factor e^(c s) to a phase envelope as ``muad.<upper|lower>_phase.exponent_s`` = c
(fqcheck shipped c = +0.0059 / -0.0072 s until no source was found for them). A pass/fail
criterion: Verdict.level is None.
"""

from __future__ import annotations

import math

import numpy as np

from fqcheck.criteria._common import as_number, finish, not_evaluated
from fqcheck.criteria._levels import alternative_outcomes
from fqcheck.criteria.boundaries import BoundarySet, load_boundaries
from fqcheck.criteria.inputs import CriterionInputs, Options
from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.errors import SpecError

ID = "muad"
TITLE = "MUAD envelopes on the HOS/LOES mismatch"
REFERENCES = ("MIL-STD-1797A App. A, MUAD envelopes (Wood and Hodgkinson; NASA Dryden "
              "LoesBound.m)",)
PREFIXES = ("muad",)
ENVELOPES = ("upper_gain", "lower_gain", "upper_phase", "lower_phase")


def _poly(ref: BoundaryRef) -> np.ndarray:
    v = ref.value
    if not (isinstance(v, tuple) and v and all(isinstance(c, float) for c in v)):
        raise SpecError(f"expected polynomial coefficients, got {v!r}", key=ref.name)
    return np.asarray(v, dtype=float)


def _refs(bset: BoundarySet) -> dict[str, BoundaryRef]:
    out = {}
    for env in ENVELOPES:
        for part in ("num", "den"):
            key = f"muad.{env}.{part}"
            ref = bset.get(key)
            if ref is None:
                raise SpecError("missing MUAD envelope coefficients", key=key)
            out[key] = ref
    for env in ("upper_phase", "lower_phase"):
        key = f"muad.{env}.exponent_s"
        ref = bset.get(key)
        if ref is not None:
            out[key] = ref
    return out


def _envelopes(omega: np.ndarray, refs: dict[str, BoundaryRef]) -> tuple[np.ndarray, ...]:
    s = 1j * np.asarray(omega, dtype=float)

    def tf(env: str) -> tuple[np.ndarray, np.ndarray]:
        return (np.polyval(_poly(refs[f"muad.{env}.num"]), s),
                np.polyval(_poly(refs[f"muad.{env}.den"]), s))

    out: list[np.ndarray] = []
    for env in ("upper_gain", "lower_gain"):
        n, d = tf(env)
        out.append(20.0 * np.log10(np.abs(n) / np.abs(d)))
    for env in ("upper_phase", "lower_phase"):
        n, d = tf(env)
        # for w > 0 every factor has a positive imaginary part, so each angle lies in
        # (0, 180) deg and the difference is on the envelope's own branch
        ph = np.degrees(np.angle(n) - np.angle(d))
        ref = refs.get(f"muad.{env}.exponent_s")
        if ref is not None:
            ph = ph + np.degrees(as_number(ref) * np.asarray(omega, dtype=float))
        out.append(ph)
    return tuple(out)


def muad_envelopes(
    omega: np.ndarray, boundaries: BoundarySet | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(upper_gain_db, lower_gain_db, upper_phase_deg, lower_phase_deg) at omega (rad/s)."""
    bset = boundaries or load_boundaries("muad")
    ug, lg, up, lp = _envelopes(np.atleast_1d(np.asarray(omega, dtype=float)), _refs(bset))
    return ug, lg, up, lp


def evaluate(
    inputs: CriterionInputs,
    options: Options | None = None,
    boundaries: BoundarySet | None = None,
    id: str = ID,
) -> Verdict:
    options = options or Options()
    bset = boundaries or load_boundaries("muad")
    mm = inputs.mismatch
    if mm is None:
        return not_evaluated(id, ID, inputs, options,
                             "MUAD needs the HOS/LOES mismatch arrays (omega, dgain_db, "
                             "dphase_deg); none were given.")
    refs = _refs(bset)
    lo, hi = options.muad_band
    finite = np.isfinite(mm.omega) & np.isfinite(mm.dgain_db) & np.isfinite(mm.dphase_deg)
    sel = finite & (mm.omega >= lo * (1 - 1e-12)) & (mm.omega <= hi * (1 + 1e-12))
    if not np.any(sel):
        dlo = float(np.nanmin(mm.omega)) if len(mm.omega) else math.nan
        dhi = float(np.nanmax(mm.omega)) if len(mm.omega) else math.nan
        return not_evaluated(
            id, ID, inputs, options,
            f"the mismatch data ({dlo:.3g}-{dhi:.3g} rad/s) do not overlap the MUAD band "
            f"{lo:g}-{hi:g} rad/s.",
            boundaries=tuple(refs.values()),
        )
    w = mm.omega[sel]
    dg, dp = mm.dgain_db[sel], mm.dphase_deg[sel]

    def excursions(r: dict[str, BoundaryRef]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(gain, phase excursion beyond an envelope, + = outside; outside) per point."""
        ug, lg, up, lp = _envelopes(w, r)
        g = np.maximum(dg - ug, lg - dg)
        p = np.maximum(dp - up, lp - dp)
        return g, p, (g > 1e-9) | (p > 1e-9)

    g_exc, p_exc, outside = excursions(refs)
    passed = not bool(np.any(outside))

    def outcome(name: str, alt: BoundaryRef) -> tuple[int | None, bool]:
        return None, not bool(np.any(excursions({**refs, name: alt})[2]))

    alternatives = alternative_outcomes(refs.values(), outcome, (None, passed))
    ig, ip = int(np.argmax(g_exc)), int(np.argmax(p_exc))
    gain_margin, phase_margin = float(-g_exc[ig]), float(-p_exc[ip])
    # the verdict's margin: the tighter of the two, each normalised by a typical envelope width
    if gain_margin / 3.0 <= phase_margin / 30.0:
        margin, units = gain_margin, "dB (gain mismatch)"
    else:
        margin, units = phase_margin, "deg (phase mismatch)"
    values = {
        "worst_gain_excursion_db": float(g_exc[ig]),
        "worst_gain_excursion_omega": float(w[ig]),
        "worst_phase_excursion_deg": float(p_exc[ip]),
        "worst_phase_excursion_omega": float(w[ip]),
        "n_points": float(len(w)),
        "n_outside": float(np.count_nonzero(outside)),
        "band_low": float(w.min()),
        "band_high": float(w.max()),
    }
    span = f"{w.min():.3g}-{w.max():.3g} rad/s"
    if passed:
        reason = f"the mismatch lies inside the MUAD envelopes over {span}."
    else:
        reason = (f"{int(np.count_nonzero(outside))} of {len(w)} points over {span} lie outside "
                  f"the MUAD envelopes (worst gain {g_exc[ig]:+.2f} dB at {w[ig]:.3g} rad/s, "
                  f"worst phase {p_exc[ip]:+.2f} deg at {w[ip]:.3g} rad/s; + = outside).")
    if w.min() > lo * (1 + 1e-9) or w.max() < hi * (1 - 1e-9):
        reason += f" The data cover only {span} of the {lo:g}-{hi:g} rad/s band."
    v = Verdict(
        id=id, criterion=ID, subject=inputs.subject, subject_kind=inputs.subject_kind,
        values=values, passed=passed, level=None, required_level=None,
        margin=margin, margin_units=units, boundaries=tuple(refs.values()),
        level_uncertain=None, reason=reason,
        details={
            "label": inputs.label,
            "omega": w.tolist(), "dgain_db": dg.tolist(), "dphase_deg": dp.tolist(),
            "omega_outside": w[outside].tolist(),
            "gain_margin_db": gain_margin, "phase_margin_deg": phase_margin,
            "note": "use of MUAD on model-following or A-vs-B differences is not validated "
                    "[seed]",
        },
    )
    return finish(v, list(refs.values()), options, alternatives)
