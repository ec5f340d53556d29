"""The report's sentences mended for a reader: symbols for raw keys, one dash, one ±.

The stages write their reasons as plain ASCII sentences (``zeta_sp``, ``+/-``, ``0.3-10``,
`` `delay: 0.02` ``); ``mend`` turns them into the report's typography without changing a
number: value names into symbols (``ζ_sp``), ``+/-`` and ``+-`` into ``±``, numeric ranges
into en dashes, backticks dropped, and the placeholder syntax of a missing-boundary hint
(``bandwidth.<CAT>.level_<n>.region``) into the keys the spec would take. ``brief``
shortens the recurring phrasings of the verdicts for the first page.
"""

from __future__ import annotations

import re

from fqcheck.report.names import QUANTITIES

#: Value names replaced by their symbols in running text (longest first, whole words).
_SYMBOLS = {n: QUANTITIES[n][0] for n in QUANTITIES if "_" in n or n in ("tau", "cap")}
_SYMBOLS.update({"omega": "ω", "zeta": "ζ", "rho": "ρ"})
_NAMES = sorted(_SYMBOLS, key=len, reverse=True)
_NAME_RE = re.compile(r"(?<![\w.<])(" + "|".join(map(re.escape, _NAMES)) + r")(?![\w>]|\.\w)")
_RANGE_RE = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?)-(\d+(?:\.\d+)?)(?=\s*(?:rad/s|Hz|s\b|dB|deg|%"
                       r"|\)|,|;|$))")
_LEVELS_RE = re.compile(r"\bLevel (\d)[-–](\d)\b")


_E_RE = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?)e([+-]?\d+)\b")
_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _times_ten(m: re.Match[str]) -> str:
    """"7.692e-05" -> "7.692×10⁻⁵" (the report never prints e-notation)."""
    return f"{m.group(1)}×10{str(int(m.group(2))).translate(_SUP)}"


def mend(text: str, category: str = "") -> str:
    """``text`` in the report's typography (numbers unchanged)."""
    if not text:
        return text
    s = text.replace("+/-", "±").replace("+-", "±").replace("`", "")
    s = s.replace(">=", "≥").replace("<=", "≤").replace("^2", "²")
    s = re.sub(r"\bpi\b", "π", s)
    s = re.sub(r"(?<=\d )sigma\b", "σ", s)  # "+1 sigma", "2 sigma"
    s = re.sub(r"\bw_min\b", "ω_min", s)
    s = re.sub(r"\bdphi\b", "Δφ", s)
    s = re.sub(r"\bdG\b", "ΔG", s)
    if category:
        s = s.replace("<CAT>", category)
    s = s.replace(".level_<n>.", ".level_1/2/3.")
    s = re.sub(r"supply polygons (\S+?)\.?(?=$|\s)",
               r"supply them in the spec under settings.boundaries (keys \1)", s)
    s = _LEVELS_RE.sub(r"Levels \1–\2", s)
    s = _RANGE_RE.sub(r"\1–\2", s)
    s = re.sub(r"(?<=[\s(])-(?=\d)", "−", s)  # a true minus sign
    s = _NAME_RE.sub(lambda m: _SYMBOLS[m.group(1)], s)
    s = re.sub(r"(\d)x\b", r"\1×", s)
    s = _E_RE.sub(_times_ten, s)
    return s


_BRIEF = (
    (re.compile(r", for the random error to clear the envelopes"), ""),
    (re.compile(r"The (\d+ %) band of the difference crosses"), r"the \1 band crosses"),
    (re.compile(r"between (\d[\d.]*) and (\d[\d.]*) rad/s"), r"at \1–\2 rad/s"),
    (re.compile(r"\((\d+) % of the envelope on the estimate\)"),
     r"(estimate: \1 % of the envelope)"),
    (re.compile(r" \(a sweep with more input there, or a required band without it\)"), ""),
    (re.compile(r"; (\d+ %): (Levels? [\d–-]+) over the confidence region of [^.;]+"),
     r" (\1: \2)"),
    (re.compile(r"^not evaluated: "), ""),
    # the spread test: the numbers it decides on, not the pairs' names again
    (re.compile(r"^The \S+ vs \S+ difference has cost ([\d.]+) \((\d+ %): ([\d.]+)-([\d.]+)\) "
                r"over [^,]+, ([\d.]+)x the smallest difference between flight conditions "
                r"\([^)]*\); allowed ([\d.]+)x: "),
     r"the difference costs \1 (\2: \3–\4), \5× the smallest between flight conditions "
     r"(allowed \6×): "),
    (re.compile(r", to narrow the cost bounds"), ""),
    (re.compile(r"^the estimate itself lies outside"), "the estimate lies outside"),
)


def brief(text: str, category: str = "") -> str:
    """A verdict's reason shortened for the first page (the full sentence is in the body)."""
    s = text
    for pattern, repl in _BRIEF:
        s = pattern.sub(repl, s)
    return mend(s, category).strip()


def sentence(text: str) -> str:
    """``text`` as a sentence without its final full stop (the template adds it)."""
    text = text.strip().replace(".;", ";").replace(".,", ",").rstrip(".")
    return text[:1].upper() + text[1:]


def record_factor(resolve: str) -> tuple[float, int] | None:
    """(record-length factor, sweeps factor) from a resolve sentence ("about 12.9x the
    record length (or 13x the sweeps)"), the largest when several are named."""
    found = re.findall(r"about ([\d.]+)x the record length \(or (\d+)x the sweeps\)", resolve)
    if not found:
        return None
    factor, sweeps = max(((float(a), int(b)) for a, b in found), key=lambda p: p[0])
    return factor, sweeps
