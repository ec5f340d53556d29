"""Display names, units and the one rounding rule per quantity.

Every key the report prints goes through here: condition keys (``altitude_ft`` ->
"Altitude, ft"), LOES parameters (``inv_T_theta2`` -> "1/T_θ2, rad/s"), criterion values
(``phase_2w180_deg`` -> "phase at 2ω_180, deg"). A number is written by the rule of its
quantity (``number``): significant figures with trailing zeros kept, or fixed decimals
for dB, degrees and percent, never in e-notation (``7.7×10⁻⁵``); a value with its
standard error is rounded to the error's second significant digit (``value_pm``).
"""

from __future__ import annotations

import math
import re

#: Condition keys a spec commonly uses (any other key: ``condition_label``'s rules).
CONDITION_NAMES = {
    "config": "Configuration",
    "configuration": "Configuration",
    "altitude_ft": "Altitude, ft",
    "altitude_m": "Altitude, m",
    "V_tas_mps": "TAS, m/s",
    "V_cas_kts": "CAS, kt",
    "V_kts": "Speed, kt",
    "V_ias_kts": "IAS, kt",
    "mach": "Mach",
    "weight_lb": "Weight, lb",
    "weight_kg": "Mass, kg",
    "cg_percent_mac": "CG, % MAC",
    "n_alpha": "n/α, g/rad",
    "flaps": "Flaps",
    "gear": "Gear",
}

#: Condition keys that identify the test point rather than the flight condition.
TEST_POINT_KEYS = {
    "flight": "Flight", "test_point": "Test point", "test_card": "Test card",
    "card": "Test card", "date": "Date", "time": "Time", "pilot": "Pilot",
    "tail": "Tail number", "tail_number": "Tail number", "run": "Run", "record": "Record",
}

_UNIT_SUFFIXES = (
    ("_percent_mac", "% MAC"), ("_percent", "%"), ("_ft", "ft"), ("_m", "m"), ("_mps", "m/s"),
    ("_kts", "kt"), ("_kt", "kt"), ("_lb", "lb"), ("_kg", "kg"), ("_deg", "deg"),
    ("_rad", "rad"), ("_s", "s"), ("_hz", "Hz"), ("_db", "dB"), ("_g", "g"), ("_rps", "rad/s"),
)

_GREEK = {"alpha": "α", "beta": "β", "theta": "θ", "zeta": "ζ", "omega": "ω", "tau": "τ",
          "phi": "φ", "delta": "δ", "gamma": "γ", "sigma": "σ"}


def _pretty_symbol(stem: str) -> str:
    """``omega_sp`` -> "ω_sp", ``inv_T_theta2`` -> "1/T_θ2"."""
    inv = stem.startswith("inv_")
    if inv:
        stem = stem[4:]
    parts = stem.split("_")
    out = []
    for p in parts:
        m = re.fullmatch(r"([a-z]+)(\d*)", p)
        if m and m.group(1) in _GREEK:
            out.append(_GREEK[m.group(1)] + m.group(2))
        else:
            out.append(p)
    text = out[0] + ("_" + "".join(out[1:]) if len(out) > 1 else "")
    return ("1/" + text) if inv else text


def condition_label(key: str) -> str:
    """A condition key as a column head with its units: ``altitude_ft`` -> "Altitude, ft"."""
    if key in CONDITION_NAMES:
        return CONDITION_NAMES[key]
    if key in TEST_POINT_KEYS:
        return TEST_POINT_KEYS[key]
    for suffix, units in _UNIT_SUFFIXES:
        if key.endswith(suffix) and len(key) > len(suffix):
            stem = key[: -len(suffix)]
            return f"{_words(stem)}, {units}"
    return _words(key)


def _words(stem: str) -> str:
    if any(p in _GREEK for p in stem.split("_")):
        return _pretty_symbol(stem)
    text = stem.replace("_", " ")
    return text[:1].upper() + text[1:]


#: LOES parameters and criterion values: (symbol, units, rule); units "" = dimensionless.
#: rule: ("sig", n) significant figures or ("dec", n) decimals.
QUANTITIES: dict[str, tuple[str, str, tuple[str, int]]] = {
    "tau": ("τ_e", "s", ("sig", 3)),
    "tau_p": ("τ_p", "s", ("sig", 3)),
    "cap": ("CAP", "1/(g s²)", ("sig", 3)),
    "zeta_sp": ("ζ_sp", "", ("sig", 3)),
    "zeta_ph": ("ζ_ph", "", ("sig", 3)),
    "zeta": ("ζ", "", ("sig", 3)),
    "omega_sp": ("ω_sp", "rad/s", ("sig", 3)),
    "omega_ph": ("ω_ph", "rad/s", ("sig", 3)),
    "omega": ("ω", "rad/s", ("sig", 3)),
    "n_alpha": ("n/α", "g/rad", ("sig", 3)),
    "omega_bw": ("ω_BW", "rad/s", ("sig", 3)),
    "omega_bw_phase": ("ω_BW,phase", "rad/s", ("sig", 3)),
    "omega_bw_gain": ("ω_BW,gain", "rad/s", ("sig", 3)),
    "omega_180": ("ω_180", "rad/s", ("sig", 3)),
    "f_180_hz": ("f_180", "Hz", ("sig", 3)),
    "gain_180_db": ("gain at ω_180", "dB", ("dec", 2)),
    "phase_2w180_deg": ("phase at 2ω_180", "deg", ("dec", 1)),
    "phase_rate_deg_per_hz": ("phase rate", "deg/Hz", ("sig", 3)),
    "db_over_qss": ("DB/q_ss", "s", ("sig", 3)),
    "qm_over_qss": ("q_m/q_ss", "", ("sig", 3)),
    "compensation_deg": ("pilot compensation", "deg", ("dec", 1)),
    "resonance_db": ("closed-loop resonance", "dB", ("dec", 2)),
    "zeta_d": ("ζ_d", "", ("sig", 3)),
    "zeta_omega_d": ("ζ_d ω_d", "rad/s", ("sig", 3)),
    "omega_d": ("ω_d", "rad/s", ("sig", 3)),
    "T_R": ("T_R", "s", ("sig", 3)),
    "time_to_double": ("T_2", "s", ("sig", 3)),
    "omega_sp_T_theta2": ("ω_sp T_θ2", "", ("sig", 3)),
    "inv_T_theta1": ("1/T_θ1", "rad/s", ("sig", 3)),
    "inv_T_theta2": ("1/T_θ2", "rad/s", ("sig", 3)),
    "inv_T_h1": ("1/T_h1", "rad/s", ("sig", 3)),
    "inv_T_S": ("1/T_S", "rad/s", ("sig", 3)),
    "inv_T_R": ("1/T_R", "rad/s", ("sig", 3)),
    "gain_limited": ("gain-limited", "", ("bool", 0)),
    "n_points": ("points", "", ("int", 0)),
    "n_outside": ("points outside", "", ("int", 0)),
    "band_low": ("band from", "rad/s", ("sig", 3)),
    "band_high": ("band to", "rad/s", ("sig", 3)),
    "worst_gain_excursion_db": ("closest gain approach", "dB", ("dec", 2)),
    "worst_phase_excursion_deg": ("closest phase approach", "deg", ("dec", 1)),
    "worst_gain_excursion_omega": ("at", "rad/s", ("sig", 3)),
    "worst_phase_excursion_omega": ("at", "rad/s", ("sig", 3)),
    "cost": ("cost", "", ("sig", 3)),
}

_SUFFIX_RULES = (("_db", "dB", ("dec", 2)), ("_deg", "deg", ("dec", 1)),
                 ("_hz", "Hz", ("sig", 3)), ("_s", "s", ("sig", 3)),
                 ("_omega", "rad/s", ("sig", 3)), ("_percent", "%", ("dec", 0)))


def quantity_info(name: str) -> tuple[str, str, tuple[str, int]]:
    """(symbol, units, rounding rule) of a parameter or criterion value name; a parameter
    of one response of a simultaneous fit ('qx_climb.inv_T_theta1') reads
    '1/T_θ1 (qx_climb)'."""
    if name in QUANTITIES:
        return QUANTITIES[name]
    response, dot, own = name.partition(".")
    if dot and response and own:
        sym, units, rule = quantity_info(own)
        return f"{sym} ({response})", units, rule
    for suffix, units, rule in _SUFFIX_RULES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return _pretty_symbol(name[: -len(suffix)]), units, rule
    if name.startswith("omega"):
        return _pretty_symbol(name), "rad/s", ("sig", 3)
    if name.startswith("inv_"):
        return _pretty_symbol(name), "rad/s", ("sig", 3)
    return _pretty_symbol(name), "", ("sig", 3)


def symbol(name: str) -> str:
    return quantity_info(name)[0]


def head(name: str, units: str | None = None) -> str:
    """A table head: "ω_sp, rad/s"; ``units`` overrides the known units."""
    sym, known, _ = quantity_info(name)
    u = known if units is None else units
    return f"{sym}, {u}" if u else sym


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _sig(v: float, digits: int) -> str:
    if v == 0:
        return "0"
    exp = math.floor(math.log10(abs(v)))
    if -4 <= exp < 6:
        decimals = max(digits - 1 - exp, 0)
        text = f"{v:.{decimals}f}"
        # rounding may add a digit (9.996 -> 10.00): drop one decimal then
        if decimals and len(text.replace("-", "").replace(".", "").lstrip("0")) > digits:
            text = f"{v:.{decimals - 1}f}"
        return text
    mant = v / 10.0 ** exp
    return f"{mant:.{digits - 1}f}×10{times_ten_exponent(exp)}"


def times_ten_exponent(exp: int) -> str:
    """The exponent of a power of ten as superscript digits ("⁻⁵")."""
    return str(exp).translate(_SUPERSCRIPT)


def special_text(x: object) -> str | None:
    """The text of a value that is not a finite number ("–" for None and NaN, yes/no, ±∞
    spelled out, a non-number as written); None for a finite number."""
    if x is None or isinstance(x, bool):
        return "–" if x is None else ("yes" if x else "no")
    try:
        v = float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(v):
        return "–"
    if math.isinf(v):
        return "∞" if v > 0 else "−∞"
    return None


def fixed(x: object, rule: tuple[str, int]) -> str:
    """``x`` by ``rule``: ("sig", n), ("dec", n) or ("int", 0); a true minus sign, "–" for
    None/NaN, ∞ spelled out."""
    special = special_text(x)
    if special is not None:
        return special
    v = float(x)  # type: ignore[arg-type]
    kind, n = rule
    if kind == "bool":
        return "yes" if v else "no"
    if kind == "int":
        text = f"{round(v):d}"
    elif kind == "dec":
        text = f"{v:.{n}f}"
        if float(text) == 0:
            text = f"{0:.{n}f}"
    else:
        text = _sig(v, n)
    return text.replace("-", "−")


def number(name: str, value: object) -> str:
    """``value`` of quantity ``name`` by that quantity's rule (no units)."""
    return fixed(value, quantity_info(name)[2])


def with_units(name: str, value: object, units: str | None = None) -> str:
    """"0.0797 s", "−0.75 dB"; dimensionless: the number alone."""
    u = quantity_info(name)[1] if units is None else units
    text = number(name, value)
    return f"{text} {u}" if u and text != "–" else text


def statement(name: str, value: object, units: str | None = None) -> str:
    """"τ_e = 0.0797 s"; a yes/no quantity as "gain-limited: no"."""
    if quantity_info(name)[2][0] == "bool":
        return f"{symbol(name)}: {number(name, value)}"
    return f"{symbol(name)} = {with_units(name, value, units)}"


def value_pm(value: float, stderr: float | None) -> tuple[str, str]:
    """(value, stderr) rounded together: the stderr to two significant digits and the
    value to the same decimal place (``0.0797``, ``0.0012``); an error below the value's
    sixth digit: six significant digits and the error as a power of ten (``0.700000``,
    ``1.5×10⁻¹⁶``); without a finite stderr, the value to four significant digits and "–"."""
    if stderr is None or not math.isfinite(stderr) or stderr <= 0 or not math.isfinite(value):
        return fixed(value, ("sig", 4)), "–"
    exp = math.floor(math.log10(stderr))
    decimals = max(1 - exp, 0)
    if decimals > 8 or stderr < 1e-5 * abs(value):
        # an error below the value's sixth digit (a fit to an exact model): six
        # significant digits and the error as a power of ten, not 17 decimals
        return fixed(value, ("sig", 6)), fixed(stderr, ("sig", 2))
    if exp >= 1:  # an error of tens: round both to integers
        return fixed(round(value), ("int", 0)), fixed(round(stderr, 1 - exp), ("int", 0))
    return (f"{value:.{decimals}f}".replace("-", "−"), f"{stderr:.{decimals}f}")


def units_text(units: str) -> str:
    """Units as printed: powers as superscripts and products as a middle dot
    ('in/lbf/s^2' -> 'in/lbf/s²', 'g*s' -> 'g·s')."""
    out = re.sub(r"\^\(?(-?[0-9]+)\)?", lambda m: m.group(1).translate(_SUPERSCRIPT), units)
    return out.replace("*", "·")


def k_units(response_units: str, relative_degree: int) -> str:
    """The units of a LOES gain K (the coefficient of the highest power of s in the
    numerator): the response's units times (rad/s)^r, r = deg(den) - deg(num)."""
    base = response_units or "response units"
    if relative_degree == 0:
        return base
    power = "" if relative_degree == 1 else str(relative_degree).translate(_SUPERSCRIPT)
    return f"{base}·(rad/s){power}"
