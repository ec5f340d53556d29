"""A frequency response in other units: H scales by the output's factor over the input's.

    H' = H * f_out / f_in,   f = factor from the response's units to the new ones

(``fqcheck.data.units.factor``, pint with angles as a dimension).  Phase, coherence and the
normalised random error do not change.  A conversion between different dimensions, or from
units not stated, is refused (DataError).
"""

from __future__ import annotations

import dataclasses

from fqcheck.data import units as units_
from fqcheck.errors import DataError
from fqcheck.freqresp.response import FrequencyResponse


def gain_units(fr: FrequencyResponse) -> str:
    """Units of |H|: '(deg/s)/lbf'; '' when either side's units are not stated."""
    return units_.ratio(fr.output_units, fr.input_units)


def convert(fr: FrequencyResponse, input_units: str, output_units: str) -> FrequencyResponse:
    """``fr`` with its input in ``input_units`` and its output in ``output_units``."""
    factors = []
    for side, have, want in (("input", fr.input_units, input_units),
                             ("output", fr.output_units, output_units)):
        if have == want:
            factors.append(1.0)
            continue
        if not have or not want:
            raise DataError(f"response {fr.name!r}: its {side} units are "
                            f"{have or 'not stated'}, cannot be converted to "
                            f"{want or 'units not stated'}", key=f"{side}_units",
                            hint="state the units of every channel a comparison uses")
        try:
            factors.append(units_.factor(have, want))
        except units_.UnitsError as exc:
            channel = fr.input if side == "input" else fr.output
            raise DataError(f"response {fr.name!r} ({side} {channel}): {exc.message}",
                            key=f"{side}_units") from None
    f_in, f_out = factors
    if f_in == 1.0 and f_out == 1.0:
        return dataclasses.replace(fr, input_units=input_units, output_units=output_units)
    return dataclasses.replace(fr, H=fr.H * (f_out / f_in), input_units=input_units,
                               output_units=output_units)


def with_units(fr: FrequencyResponse, input_units: str, output_units: str) -> FrequencyResponse:
    """``fr`` labelled with units (no conversion): for a model whose units are stated."""
    return dataclasses.replace(fr, input_units=input_units, output_units=output_units)


__all__ = ["convert", "gain_units", "with_units"]
