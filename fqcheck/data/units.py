"""Units of measurement: parsed and converted with pint, angles kept as a dimension.

Every channel's ``units`` text is parsed by pint's default registry (``pint.UnitRegistry``,
the definitions pint ships).  Two flight-test spellings are read as engineers mean them,
before pint sees the text: ``g`` is the standard acceleration of gravity (load factor;
write ``gram`` for grams) and ``lb`` is the pound-force (write ``pound`` for mass).

pint treats the radian as dimensionless, so to pint ``deg/s`` and ``Hz`` are the same
dimension.  Here the *dimension* of a unit is pint's dimensionality plus the power of the
radian in its root units, so ``deg/s`` (angle / time) and ``Hz`` (1 / time) differ and a
conversion between them is refused.

The canonical set (``canonical``): every channel is converted to the canonical unit of its
dimension before identification, so a campaign's responses are all in one set of units and
a comparison between records in rad/s and in deg/s compares like with like.  The default
set is the flying-qualities one of the seed paper and MIL-STD-1797A (``DEFAULT_CANONICAL``:
deg, deg/s, in, lbf, g, ...); ``overrides`` ({kind: units}) replace entries.  A dimension
outside the set is converted to SI base units with angles in degrees.
"""

from __future__ import annotations

import difflib
import functools
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from fqcheck.errors import DataError

# Flight-test spellings read before pint: identifier -> pint expression.
ALIASES = {"g": "standard_gravity", "lb": "force_pound", "lbs": "force_pound"}
DIMENSIONLESS = ("1", "dimensionless")

DEFAULT_CANONICAL: Mapping[str, str] = {
    "angle": "deg",
    "angular_rate": "deg/s",
    "angular_acceleration": "deg/s**2",
    "time": "s",
    "frequency": "Hz",
    "length": "in",
    "velocity": "ft/s",
    "acceleration": "g",
    "force": "lbf",
    "moment": "in*lbf",
    "dimensionless": "1",
}

_IDENT = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
Dimension = tuple[tuple[str, float], ...]


# pint probes these optional integrations when it is imported; fqcheck uses none of them,
# and dask alone (installed with fqcheck[dask]) costs about 0.3 s, a third of `validate`.
_PINT_PROBES = ("dask", "xarray", "babel", "uncertainties", "mip")


@functools.cache
def registry() -> Any:
    """pint's default unit registry (built once per process; about 0.15 s CPU)."""
    import sys

    hidden = [m for m in _PINT_PROBES if m not in sys.modules]
    for m in hidden:
        sys.modules[m] = None  # type: ignore[assignment]  # import of m fails: pint skips it
    try:
        import pint
    finally:
        for m in hidden:
            if sys.modules.get(m, 0) is None:
                del sys.modules[m]
    return pint.UnitRegistry()


def _pint_text(text: str) -> str:
    return _IDENT.sub(lambda m: ALIASES.get(m.group(0), m.group(0)), text)


class UnitsError(ValueError):
    """A units text pint cannot read, or a conversion between different dimensions;
    ``hint`` suggests a fix (did you mean ...)."""

    def __init__(self, message: str, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint


def _suggest(name: str) -> str | None:
    ureg = registry()
    names = [*ALIASES, *(n for n in ureg._units if len(n) > 1 or n.isalpha())]
    close = difflib.get_close_matches(name, names, n=2, cutoff=0.7)
    close = list(dict.fromkeys(close))
    if close:
        return "did you mean " + " or ".join(repr(c) for c in close) + "?"
    return None


@dataclass(frozen=True)
class Units:
    """A parsed units text: ``text`` as written, ``dimension`` (pint's with the angle)."""

    text: str
    dimension: Dimension

    @property
    def stated(self) -> bool:
        return bool(self.text)


NOT_STATED = Units("", ())


@functools.lru_cache(maxsize=512)
def parse(text: str) -> Units:
    """Parse a units text; ``""`` is *not stated*.  UnitsError names what pint could not
    read, with a did-you-mean hint, and refuses offset units (degC) and scaled texts."""
    text = text.strip()
    if not text:
        return NOT_STATED
    ureg = registry()
    import pint

    try:
        unit = ureg.parse_units(_pint_text(text))
    except pint.UndefinedUnitError as exc:
        bad = sorted(exc.unit_names) if isinstance(exc.unit_names, list | tuple | set) else [
            str(exc.unit_names)]
        name = bad[0] if bad else text
        raise UnitsError(f"unknown unit {name!r} in {text!r}",
                         _suggest(name) or "units are pint expressions such as deg/s, lbf, "
                         "in, g, rad, N*m, 1") from None
    except Exception as exc:  # pint's parser raises assorted errors for malformed text
        raise UnitsError(f"cannot read units {text!r} ({type(exc).__name__})",
                         "write a pint expression such as deg/s, lbf, in/s**2 or 1") from None
    probe = ureg.Quantity(1.0, unit)
    try:
        root = probe.to_root_units()
        linear = math.isclose(ureg.Quantity(2.0, unit).to_root_units().magnitude,
                              2.0 * root.magnitude, rel_tol=1e-12)
    except pint.PintError:
        linear = False
    if not linear:
        raise UnitsError(f"units {text!r} have an offset (a temperature scale); a channel's "
                         "values must convert by a factor", "use kelvin or delta_degC")
    dims = dict(unit.dimensionality)
    angle = dict(root.units._units).get("radian", 0)
    if angle:
        dims["[angle]"] = angle
    return Units(text, tuple(sorted((k, float(v)) for k, v in dims.items() if v)))


def describe_dimension(units: Units) -> str:
    """'[angle] / [time]' style text of a dimension ('dimensionless' for none)."""
    if not units.dimension:
        return "dimensionless"
    num = [f"{k}" + (f"^{v:g}" if v != 1 else "") for k, v in units.dimension if v > 0]
    den = [f"{k}" + (f"^{-v:g}" if v != -1 else "") for k, v in units.dimension if v < 0]
    out = " * ".join(num) or "1"
    return out + ("".join(f" / {d}" for d in den))


def factor(from_units: str, to_units: str) -> float:
    """x [to_units] = factor * x [from_units]; UnitsError for different dimensions."""
    a, b = parse(from_units), parse(to_units)
    if a.dimension != b.dimension:
        raise UnitsError(f"{from_units!r} ({describe_dimension(a)}) cannot be converted to "
                         f"{to_units!r} ({describe_dimension(b)}): different dimensions")
    if a.text == b.text:
        return 1.0
    ureg = registry()
    q = ureg.Quantity(1.0, ureg.parse_units(_pint_text(a.text)))
    return float(q.to(ureg.parse_units(_pint_text(b.text))).magnitude)


def kinds(overrides: Mapping[str, str] | None = None) -> dict[str, str]:
    """The canonical set: ``DEFAULT_CANONICAL`` with ``overrides`` ({kind: units}) applied;
    UnitsError when a kind is unknown or an override is not of its kind's dimension."""
    out = dict(DEFAULT_CANONICAL)
    for kind, text in (overrides or {}).items():
        if kind not in out:
            close = difflib.get_close_matches(kind, list(out), n=1)
            raise UnitsError(f"unknown kind of quantity {kind!r}",
                             f"did you mean {close[0]!r}?" if close else
                             "kinds: " + ", ".join(out))
        want, got = parse(out[kind]), parse(text)
        if want.dimension != got.dimension:
            raise UnitsError(f"{text!r} ({describe_dimension(got)}) is not a unit of {kind} "
                             f"({describe_dimension(want)})")
        out[kind] = text
    return out


def canonical(units: str, overrides: Mapping[str, str] | None = None) -> str:
    """The canonical units of ``units``' dimension ('' for units not stated)."""
    u = parse(units)
    if not u.stated:
        return ""
    return _canonical(u.dimension, tuple(sorted((overrides or {}).items())))


@functools.lru_cache(maxsize=256)
def _canonical(dimension: Dimension, overrides: tuple[tuple[str, str], ...]) -> str:
    for text in kinds(dict(overrides)).values():
        if parse(text).dimension == dimension:
            return text
    # outside the set: SI base units, angles in degrees
    parts = []
    for dim, power in dimension:
        base = {"[angle]": "deg", "[length]": "m", "[mass]": "kg", "[time]": "s",
                "[current]": "A", "[temperature]": "K", "[substance]": "mol",
                "[luminosity]": "cd"}.get(dim)
        if base is None:  # a dimension pint added (e.g. [currency]): keep the units
            return ""
        parts.append(base if power == 1 else f"{base}**{power:g}")
    return "*".join(parts) or "1"


def to_canonical(units: str, overrides: Mapping[str, str] | None = None) -> tuple[str, float]:
    """(canonical units, factor): values in ``units`` times factor are in the canonical
    units.  Units not stated stay so (factor 1)."""
    target = canonical(units, overrides)
    if not target:
        return units.strip(), 1.0
    return target, factor(units, target)


def ratio(output_units: str, input_units: str) -> str:
    """Units of a gain output/input, e.g. '(deg/s)/lbf'; '' when either is not stated."""
    if not (output_units and input_units):
        return ""
    if output_units == input_units or (output_units in DIMENSIONLESS
                                       and input_units in DIMENSIONLESS):
        return "1"
    if input_units in DIMENSIONLESS:
        return output_units
    out = f"({output_units})" if re.search(r"[/*]", output_units) else output_units
    inp = f"({input_units})" if re.search(r"[/*]", input_units) else input_units
    return f"{'1' if output_units in DIMENSIONLESS else out}/{inp}"


def times_power_of_seconds(units: str, power: int) -> str:
    """``units`` times s^power (the units of a LOES gain K: the response's gain units times
    s^(den order - num order)); '' when ``units`` is ''."""
    if not units or power == 0:
        return units
    return f"{units}*s^{power}" if units != "1" else f"s^{power}"


def check(text: str, key: str = "units") -> Units:
    """``parse`` raising a DataError at ``key`` (for the readers)."""
    try:
        return parse(text)
    except UnitsError as exc:
        raise DataError(exc.message, key=key, hint=exc.hint) from None


__all__ = ["ALIASES", "DEFAULT_CANONICAL", "NOT_STATED", "Units", "UnitsError", "canonical",
           "check", "describe_dimension", "factor", "kinds", "parse", "ratio", "registry",
           "times_power_of_seconds", "to_canonical"]
