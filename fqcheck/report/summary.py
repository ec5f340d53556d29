"""The words and numbers of the report's summary and check sections.

A check is summarised by its one or two key numbers with units (``key_numbers``),
its boundaries by a compact table of the ones it used (``boundary_rows``): values
as ranges (``≤ 0.1 s``), polynomials and polygons spelled out, an unverified
boundary flagged. Pure functions of the result types; no template, no matplotlib.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from fqcheck.criteria.verdict import BEYOND_LEVEL_3, BoundaryRef, Verdict
from fqcheck.report.names import special_text, times_ten_exponent

#: Short human titles of the registered criteria (the registry's titles are longer).
CRITERION_TITLES = {
    "muad": "MUAD envelopes (HOS/LOES mismatch)",
    "equivalent_time_delay": "Equivalent time delay",
    "cap": "CAP and short-period damping",
    "zeta_sp": "Short-period damping",
    "omega_sp": "Short-period frequency",
    "omega_sp_T_theta2": "ω_sp T_θ2, ζ_sp and delay",
    "bandwidth": "Pitch attitude bandwidth",
    "phase_rate": "Gibson phase rate",
    "dropback": "Gibson dropback",
    "neal_smith": "Neal-Smith",
    "dutch_roll": "Dutch roll",
    "roll_mode": "Roll-mode time constant",
    "spiral": "Spiral stability",
}

#: Shorter still, for the one-line rows of the summary table.
SUMMARY_TITLES = {
    "muad": "MUAD envelopes",
    "equivalent_time_delay": "Equivalent delay",
    "cap": "CAP",
    "omega_sp_T_theta2": "ω_sp T_θ2",
    "bandwidth": "Bandwidth",
}

#: (symbol, units) of value names, as criteria and fits use them.
QUANTITIES: dict[str, tuple[str, str]] = {
    "tau": ("τ_e", "s"),
    "tau_p": ("τ_p", "s"),
    "cap": ("CAP", "1/(g s²)"),
    "zeta_sp": ("ζ_sp", ""),
    "omega_sp": ("ω_sp", "rad/s"),
    "n_alpha": ("n/α", "g/rad"),
    "omega_bw": ("ω_BW", "rad/s"),
    "omega_bw_phase": ("ω_BW,phase", "rad/s"),
    "omega_bw_gain": ("ω_BW,gain", "rad/s"),
    "omega_180": ("ω_180", "rad/s"),
    "f_180_hz": ("f_180", "Hz"),
    "phase_rate_deg_per_hz": ("phase rate", "deg/Hz"),
    "db_over_qss": ("DB/q_ss", "s"),
    "qm_over_qss": ("q_m/q_ss", ""),
    "compensation_deg": ("pilot compensation", "deg"),
    "resonance_db": ("resonance", "dB"),
    "zeta_d": ("ζ_d", ""),
    "zeta_omega_d": ("ζ_d ω_d", "rad/s"),
    "omega_d": ("ω_d", "rad/s"),
    "T_R": ("T_R", "s"),
    "time_to_double": ("T_2", "s"),
    "omega_sp_T_theta2": ("ω_sp T_θ2", ""),
}

#: The one or two values that summarise a check, by criterion.
KEY_VALUES: dict[str, tuple[str, ...]] = {
    "equivalent_time_delay": ("tau",),
    "cap": ("cap", "zeta_sp"),
    "zeta_sp": ("zeta_sp",),
    "omega_sp": ("omega_sp",),
    "omega_sp_T_theta2": ("omega_sp_T_theta2", "tau"),
    "bandwidth": ("omega_bw", "tau_p"),
    "phase_rate": ("phase_rate_deg_per_hz", "f_180_hz"),
    "dropback": ("db_over_qss", "qm_over_qss"),
    "neal_smith": ("compensation_deg", "resonance_db"),
    "dutch_roll": ("zeta_d", "omega_d"),
    "roll_mode": ("T_R",),
    "spiral": ("time_to_double",),
}

MUAD_KEYS = ("upper_gain_db", "lower_gain_db", "upper_phase_deg", "lower_phase_deg")

EnvelopeArrays = Callable[[np.ndarray], Mapping[str, np.ndarray]]


def sig(x: object, digits: int = 3, *, strip_zeros: bool = True) -> str:
    """``x`` to ``digits`` significant digits (``0.08``, ``20.4``, ``1.23×10⁷``; with
    ``strip_zeros`` False ``0.08000``, as table columns want), a true minus sign, "–" for
    None/NaN, ±∞ spelled out."""
    special = special_text(x)
    if special is not None:
        return special
    v = float(x)  # type: ignore[arg-type]
    if v == 0:
        return "0"
    if 1e-4 <= abs(v) < 1e6:
        decimals = max(digits - 1 - math.floor(math.log10(abs(v))), 0)
        s = f"{round(v, decimals):.{decimals}f}"
        if strip_zeros and "." in s:
            s = s.rstrip("0").rstrip(".")
    else:  # the report never prints e-notation: 1.23×10⁷, 1×10⁻⁵
        mant, exp = f"{v:.{digits - 1}e}".split("e")
        if strip_zeros and "." in mant:
            mant = mant.rstrip("0").rstrip(".")
        s = f"{mant}×10{times_ten_exponent(int(exp))}"
    return s.replace("-", "−")


def quantity(name: str, value: object, digits: int = 3) -> str:
    """``τ_e = 0.0802 s``: the symbol, the value and the units of a named value."""
    symbol, units = QUANTITIES.get(name, (name, _guess_units(name)))
    text = f"{symbol} = {sig(value, digits)}"
    return f"{text} {units}" if units else text


def _guess_units(name: str) -> str:
    for suffix, units in (("_db", "dB"), ("_deg", "deg"), ("_hz", "Hz"), ("_s", "s"),
                          ("_omega", "rad/s")):
        if name.endswith(suffix):
            return units
    return "rad/s" if name.startswith("omega") else ""


def level_text(level: int | None) -> str:
    if level is None:
        return "–"
    return "worse than Level 3" if level >= BEYOND_LEVEL_3 else f"Level {level}"


def status_of(v: Verdict) -> str:
    """PASS, FAIL or INCONCLUSIVE at the stated confidence; NOT EVALUATED when the check
    could not be computed (an inconclusive outcome with its reason)."""
    if not v.evaluated:
        return "NOT EVALUATED"
    if v.advisory:  # rests on an unverified boundary: shown, never counted
        return "ADVISORY"
    return v.result.upper()


#: The shape that goes with each verdict word, so a grey print still tells them apart.
STATUS_MARK = {"PASS": "✓", "FAIL": "✗", "INCONCLUSIVE": "?", "NOT EVALUATED": "–",
               "ADVISORY": "◇"}


def criterion_title(criterion: str, short: bool = False) -> str:
    if short and criterion in SUMMARY_TITLES:
        return SUMMARY_TITLES[criterion]
    if criterion in CRITERION_TITLES:
        return CRITERION_TITLES[criterion]
    return criterion.replace("_", " ")


# --- key numbers -----------------------------------------------------------------------


def envelope_use(
    omega: ArrayLike, dgain_db: ArrayLike, dphase_deg: ArrayLike, envelopes: EnvelopeArrays,
) -> dict[str, float]:
    """The largest share of the MUAD envelope the mismatch uses, gain and phase:
    ``max_i d_i / e_i`` with ``e_i`` the envelope on the side of ``d_i`` (upper for
    d >= 0, lower for d < 0); 1 = on the envelope. Also the frequency and the
    mismatch at that point."""
    w = np.asarray(omega, dtype=float)
    env = envelopes(w)
    out: dict[str, float] = {}
    for kind, d, upper, lower in (
        ("gain", np.asarray(dgain_db, float), env["upper_gain_db"], env["lower_gain_db"]),
        ("phase", np.asarray(dphase_deg, float), env["upper_phase_deg"], env["lower_phase_deg"]),
    ):
        e = np.where(d >= 0, np.asarray(upper, float), np.asarray(lower, float))
        with np.errstate(divide="ignore", invalid="ignore"):
            use = np.where(np.abs(e) > 1e-9, d / e, np.inf)
        use = np.where(np.isfinite(d), use, -np.inf)
        if w.size == 0 or not np.any(np.isfinite(use)):
            continue
        i = int(np.argmax(np.where(np.isfinite(use), use, -np.inf)))
        out[f"{kind}_use"] = float(use[i])
        out[f"{kind}_omega"] = float(w[i])
        out[f"{kind}_value"] = float(d[i])
    return out


def _muad_use_text(use: Mapping[str, float], kind: str) -> str:
    value = use[kind + "_value"]
    amount = f"{value:+.2f} dB" if kind == "gain" else f"{value:+.1f}°"
    return (f"{kind} {amount.replace('-', '−')} at {sig(use[kind + '_omega'], 3)} rad/s, "
            f"{100 * use[kind + '_use']:.0f} % of envelope")


def muad_key_numbers(v: Verdict, envelopes: EnvelopeArrays | None, both: bool = False) -> str:
    """The mismatch point that uses the largest share of its envelope (``max. gain −0.84 dB
    at 2.03 rad/s, 63 % of envelope``; gain and phase with ``both``) or, failing, how many
    points lie outside and by how much."""
    val = v.values
    if not v.passed and val.get("n_outside"):
        return (f"{int(val['n_outside'])} of {int(val.get('n_points', 0))} points outside; "
                f"worst {sig(val['worst_gain_excursion_db'], 2)} dB "
                f"(at {sig(val['worst_gain_excursion_omega'], 3)} rad/s) and "
                f"{sig(val['worst_phase_excursion_deg'], 2)}° "
                f"(at {sig(val['worst_phase_excursion_omega'], 3)} rad/s) beyond")
    d = v.details
    if envelopes is not None and all(k in d for k in ("omega", "dgain_db", "dphase_deg")):
        use = envelope_use(d["omega"], d["dgain_db"], d["dphase_deg"],  # type: ignore[arg-type]
                           envelopes)
        kinds = [k for k in ("gain", "phase") if f"{k}_use" in use]
        if kinds:
            if not both:
                kinds = [max(kinds, key=lambda k: use[k + "_use"])]
            return "max. " + "; ".join(_muad_use_text(use, k) for k in kinds)
    if "worst_gain_excursion_db" in val:
        return (f"{sig(-val['worst_gain_excursion_db'], 2)} dB and "
                f"{sig(-val['worst_phase_excursion_deg'], 2)}° inside the envelopes at the "
                "closest points")
    return ""


def key_numbers(v: Verdict, envelopes: EnvelopeArrays | None = None, both: bool = False) -> str:
    """The one or two numbers that summarise ``v``, with units (``both``: MUAD gain and
    phase, not only the one nearer its envelope)."""
    if v.criterion == "muad":
        return muad_key_numbers(v, envelopes, both)
    names = [n for n in KEY_VALUES.get(v.criterion, ()) if n in v.values]
    if not names:
        names = [n for n, x in v.values.items() if isinstance(x, int | float)][:2]
    return ", ".join(quantity(n, v.values[n]) for n in names)


def values_text(v: Verdict) -> str:
    """Every value of a check with its symbol and units, for the detail section."""
    if v.criterion == "muad":
        val = v.values
        need = ("worst_gain_excursion_db", "worst_phase_excursion_deg", "n_points")
        if all(k in val for k in need):
            return (f"closest approach to the envelopes {sig(-val['worst_gain_excursion_db'], 3)}"
                    f" dB (gain, at {sig(val.get('worst_gain_excursion_omega'), 3)} rad/s) and "
                    f"{sig(-val['worst_phase_excursion_deg'], 3)}° (phase, at "
                    f"{sig(val.get('worst_phase_excursion_omega'), 3)} rad/s) inside; "
                    f"{int(val.get('n_outside', 0))} of {int(val['n_points'])} points outside "
                    f"over {sig(val.get('band_low'), 3)}–{sig(val.get('band_high'), 3)} rad/s")
    return ", ".join(quantity(n, x) for n, x in v.values.items()
                     if isinstance(x, int | float) and not isinstance(x, bool))


def _level_short(level: int) -> str:
    return "worse than 3" if level >= BEYOND_LEVEL_3 else str(level)


def level_cell(v: Verdict) -> str:
    """``1 / 1`` (on the estimate / required) for a Level criterion, with the range over
    the confidence region when it differs (``1 (95 %: 1–2) / 1``); "–" otherwise."""
    if v.level is None:
        return "–"
    got = _level_short(v.level)
    req = "–" if v.required_level is None else str(v.required_level)
    if v.level_range is not None and v.level_range[0] != v.level_range[1]:
        conf = f"{100 * v.confidence:g} %: " if v.confidence else ""
        got += f" ({conf}{_level_short(v.level_range[0])}–{_level_short(v.level_range[1])})"
    return f"{got} / {req}"


# --- boundaries ------------------------------------------------------------------------


def boundary_value(ref: BoundaryRef) -> str:
    """A boundary value for a table: ranges as ``≤ 0.1 s`` / ``0.085–3.6``, polynomials as
    ``[1, 27.1, 1.84]``, polygons by their vertex count (listed in Appendix B)."""
    units = "" if ref.units in ("", "-") else f" {ref.units}"
    value: Any = ref.value
    last = ref.name.rsplit(".", 1)[-1]
    if isinstance(value, list | tuple):
        items = list(value)
        if items and all(isinstance(p, list | tuple) for p in items):
            return f"polygon of {len(items)} vertices ({ref.units or 'x, y'})"
        if len(items) == 2 and last not in ("num", "den"):
            lo, hi = items
            if lo is None and hi is None:
                return "any"
            if lo is None:
                return f"≤ {sig(hi, 4)}{units}"
            if hi is None:
                return f"≥ {sig(lo, 4)}{units}"
            return f"{sig(lo, 4)} – {sig(hi, 4)}{units}"
        return "[" + ", ".join(sig(x, 4) for x in items) + "]" + units
    if isinstance(value, int | float) and not isinstance(value, bool):
        return f"{sig(value, 4)}{units}"
    return f"{value}{units}"


def boundary_value_full(ref: BoundaryRef) -> str:
    """As ``boundary_value`` but polygons with every vertex (Appendix B)."""
    value: Any = ref.value
    if isinstance(value, list | tuple) and value and all(isinstance(p, list | tuple)
                                                         for p in value):
        pts = " ".join(f"({sig(p[0], 4)}, {sig(p[1], 4)})" for p in value)
        return f"{pts} ({ref.units})" if ref.units else pts
    return boundary_value(ref)


def short_name(ref: BoundaryRef, criterion: str) -> str:
    """The boundary name without its criterion prefix: ``level_1.tau``."""
    prefix = criterion + "."
    return ref.name[len(prefix):] if ref.name.startswith(prefix) else ref.name


def boundary_row(ref: BoundaryRef, criterion: str = "", full: bool = False) -> dict[str, str]:
    return {
        "set": ref.set,
        "name": short_name(ref, criterion) if criterion else ref.name,
        "value": boundary_value_full(ref) if full else boundary_value(ref),
        "source": ref.source + (f" ({ref.note})" if ref.note else ""),
        "confidence": ref.confidence,
        "unverified": "yes" if ref.confidence == "unverified" else "",
    }


def boundary_rows(v: Verdict) -> list[dict[str, str]]:
    """The boundaries ``v`` used, names without the criterion prefix. Consecutive parts
    of one boundary (same stem, source and tag, e.g. an envelope's ``num`` and ``den``)
    share a row: ``upper_gain`` | ``num [3.16, 31.6, 22.8]; den [1, 27.1, 1.84]``."""
    rows: list[dict[str, str]] = []
    last_key: tuple[str, str, str, str] | None = None
    for b in v.boundaries:
        name = short_name(b, v.criterion)
        stem, _, part = name.rpartition(".")
        key = (b.set, stem, b.source, b.confidence)
        row = boundary_row(b, v.criterion)
        if stem and rows and key == last_key:
            prev = rows[-1]
            if not prev.get("merged"):
                first = prev["name"].rpartition(".")[2]
                prev["value"] = f"{first} {prev['value']}"
                prev["name"] = stem
                prev["merged"] = "yes"
            prev["value"] += f"; {part} {row['value']}"
        else:
            rows.append(row)
        last_key = key
    return rows


def grouped_boundaries(refs: Iterable[BoundaryRef]) -> list[dict[str, Any]]:
    """Appendix B: the boundaries once each, grouped by boundary set (first-seen order)."""
    groups: dict[str, list[dict[str, str]]] = {}
    seen: set[tuple[str, str, str]] = set()
    for b in refs:
        key = (b.set, b.name, boundary_value_full(b))
        if key in seen:
            continue
        seen.add(key)
        groups.setdefault(b.set, []).append(boundary_row(b, full=True))
    return [{"set": s, "rows": rows} for s, rows in groups.items()]
