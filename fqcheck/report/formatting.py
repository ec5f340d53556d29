"""Numbers and boundary values as the report prints them."""

from __future__ import annotations

from fqcheck.report import summary
from fqcheck.report.json_out import jsonable


def fmt(x: object, sig: int = 4) -> str:
    """A number for a table: ``sig`` significant digits kept (trailing zeros too), integers
    as they are, "–" for None/NaN, ±∞ spelled out."""
    if isinstance(x, int) and not isinstance(x, bool):
        return str(x)
    return summary.sig(x, sig, strip_zeros=False)


def fmt_value(value: object) -> str:
    """A boundary value (number, range, polygon, text) in one line."""
    v = jsonable(value)
    if isinstance(v, list):
        return "[" + ", ".join(fmt_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return ", ".join(f"{k}: {fmt_value(x)}" for k, x in v.items())
    return fmt(v) if isinstance(v, int | float) else str(v)
