"""Units across a comparison: both sides in the baseline's units, or refused.

Before a comparison, every response channel of the candidate (and of each spread side) is
brought to the units of the baseline's channel it is compared with
(``fqcheck.freqresp.units.convert``: H times f_out / f_in, pint factors with angles as a
dimension).  A pair of different dimensions (deg/s against g) is refused with a DataError
naming both.  A side whose fit was made in other units is refused too: a fit's gain K
belongs to the units it was fitted in (in a campaign every response is in the canonical
set already, so this happens only to library users).  Where a side's units are not stated
the channels are compared as given, and a note says so.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

from fqcheck.data import units as units_
from fqcheck.errors import DataError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.units import convert, gain_units

if TYPE_CHECKING:
    from fqcheck.compare.transparency import Side


def _pair(rb: FrequencyResponse, rc: FrequencyResponse, side: Side, notes: list[str],
          key: str) -> FrequencyResponse:
    """``rc`` in ``rb``'s units (a note when either side's units are not stated)."""
    if (rb.input_units, rb.output_units) == (rc.input_units, rc.output_units):
        if not (rb.input_units and rb.output_units):
            notes.append(f"{rc.name}/{rb.name}: units not stated "
                         f"({'both sides' if not gain_units(rc) else rb.name}); compared "
                         "as given")
        return rc
    for which, a, b in (("input", rb.input_units, rc.input_units),
                        ("output", rb.output_units, rc.output_units)):
        if not (a and b):
            if a != b:
                notes.append(f"{rc.name}/{rb.name}: {which} units not stated on "
                             f"{rb.name if not a else rc.name}; compared as given")
            continue
        ua, ub = units_.parse(a), units_.parse(b)
        if ua.dimension != ub.dimension:
            raise DataError(
                f"{side.id}: {which} {rc.input if which == 'input' else rc.output} of "
                f"{rc.name!r} is in {b} ({units_.describe_dimension(ub)}), "
                f"{rb.name!r} in {a} ({units_.describe_dimension(ua)}): different "
                "quantities cannot be compared", key=key,
                hint="compare responses of the same input and output quantities")
    if not all((rb.input_units, rb.output_units, rc.input_units, rc.output_units)):
        return rc
    if side.fit is not None:
        raise DataError(
            f"{side.id}: fit {side.fit.name!r} was made in {gain_units(rc)}, the baseline is "
            f"in {gain_units(rb)}; a fit's gain belongs to its units", key=key,
            hint="convert the responses (fqcheck.freqresp.units.convert) before fitting")
    notes.append(f"{rc.name}: converted from {gain_units(rc)} to {gain_units(rb)}")
    return convert(rc, rb.input_units, rb.output_units)


def harmonise(baseline: Side, other: Side, notes: list[str], key: str = "candidate") -> Side:
    """``other`` with every channel in the units of ``baseline``'s channel of that index;
    ``key`` (``candidate``, ``spread[i]``) locates a refusal."""
    n = min(len(baseline.channels), len(other.channels))
    converted = [_pair(baseline.channels[i], other.channels[i], other, notes, key)
                 for i in range(n)]
    converted += list(other.channels[n:])
    if all(a is b for a, b in zip(converted, other.channels, strict=True)):
        return other
    return dataclasses.replace(other, response=converted[0],
                               responses=tuple(converted) if other.responses else ())


__all__ = ["harmonise"]
