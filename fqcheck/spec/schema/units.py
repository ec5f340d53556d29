"""Units in the spec: a channel's ``units`` text and the campaign's canonical set.

``UnitsText`` is read by pint (``fqcheck.data.units.parse``) when the spec is validated, so
``units: banana`` is an error at its line with a did-you-mean hint; ``""`` (or leaving the
key out) is *units not stated*.  ``CanonicalUnits`` is ``settings.units``: {kind: units}
entries that replace the default canonical set (``fqcheck.data.units.DEFAULT_CANONICAL``).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, Strict, StringConstraints
from pydantic_core import PydanticCustomError

from fqcheck.data import units as units_
from fqcheck.spec.schema.base import MAX_TEXT_CHARS


def _check_units(text: str) -> str:
    try:
        units_.parse(text)
    except units_.UnitsError as exc:
        raise PydanticCustomError("units_error", "{message}",
                                  {"message": exc.message, "hint": exc.hint or ""}) from None
    return text


def _check_canonical(value: dict[str, str]) -> dict[str, str]:
    for kind, text in value.items():
        try:
            units_.kinds({kind: text})
        except units_.UnitsError as exc:
            raise PydanticCustomError("units_error", "{message}",
                                      {"message": f"{kind}: {exc.message}",
                                       "hint": exc.hint or ""}) from None
    return value


UnitsText = Annotated[str, Strict(), StringConstraints(max_length=MAX_TEXT_CHARS),
                      AfterValidator(_check_units)]
CanonicalUnits = Annotated[dict[str, Annotated[str, Strict()]], AfterValidator(_check_canonical)]

__all__ = ["CanonicalUnits", "UnitsText"]
