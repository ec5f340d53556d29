"""Frequency-response stage: TimeHistory -> FrequencyResponse.

``identify(history, input, output)`` is the verb; the pieces are plain-argument
functions (numpy arrays in, FrequencyResponse out): :func:`spectra`,
:func:`estimate` (one window), :func:`composite` (several windows),
:func:`conditioned` (two correlated inputs), the record helpers of
:mod:`fqcheck.freqresp.records` and the data-quality :func:`findings`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fqcheck.data.models import TransferFunctionModel
from fqcheck.data.timehistory import TimeHistory
from fqcheck.errors import DataError
from fqcheck.freqresp.blas import one_blas_thread
from fqcheck.freqresp.composite import composite, default_windows
from fqcheck.freqresp.estimate import estimate, phase_error_deg, random_error
from fqcheck.freqresp.grid import merge_points
from fqcheck.freqresp.lpm import lpm
from fqcheck.freqresp.miso import ConditionedResponses, conditioned
from fqcheck.freqresp.quality import findings
from fqcheck.freqresp.records import (
    DigitalFilter,
    TimeOffset,
    estimate_time_offset,
    filtered,
    fit_time_offset,
    lowpass,
    remove_delay,
    resample_to,
)
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.spectra import Spectra, dft, spectra

__all__ = [
    "ConditionedResponses",
    "DigitalFilter",
    "FrequencyResponse",
    "Spectra",
    "TimeOffset",
    "composite",
    "conditioned",
    "default_band",
    "default_windows",
    "dft",
    "estimate",
    "estimate_time_offset",
    "filtered",
    "findings",
    "fit_time_offset",
    "identify",
    "log_grid",
    "lowpass",
    "lpm",
    "merge_points",
    "model_response",
    "phase_error_deg",
    "random_error",
    "remove_delay",
    "resample_to",
    "spectra",
]

POINTS_PER_DECADE = 30


def log_grid(omega_min: float, omega_max: float, n: int | None = None) -> np.ndarray:
    """Log-spaced grid from ``omega_min`` to ``omega_max`` rad/s (both included).

    ``n`` points; default about 30 points per decade.
    """
    if not (0 < omega_min < omega_max) or not np.isfinite(omega_max):
        raise DataError(
            f"need 0 < omega_min < omega_max, got {omega_min} and {omega_max}", key="omega"
        )
    if n is None:
        n = int(np.ceil(POINTS_PER_DECADE * np.log10(omega_max / omega_min))) + 1
    if n < 2:
        raise DataError(f"a grid needs at least 2 points, got n={n}", key="omega")
    grid = np.logspace(np.log10(omega_min), np.log10(omega_max), int(n))
    # logspace rounds its ends (numpy 1.26 gives 0.09999999999999999 for 0.1); a grid point
    # meant to sit on a band edge must not fall outside it
    grid[0], grid[-1] = omega_min, omega_max
    return np.asarray(grid)


def default_band(
    sample_rate_hz: float, record_s: float, longest_segment_s: float | None = None
) -> tuple[float, float]:
    """Default band: 0.05 to 50 rad/s, limited by the record and by Nyquist.

    Low end: max(0.05, 2 * 2 pi / T_max) with T_max = min(record_s / 2, longest segment)
    (the longest default window holds 2 periods). High end: min(50, omega_N / 2) with
    omega_N = pi * sample_rate_hz.
    """
    seg = record_s if longest_segment_s is None else longest_segment_s
    t_max = min(record_s / 2.0, seg)
    lo = max(0.05, 4.0 * np.pi / t_max)
    hi = min(50.0, 0.5 * np.pi * sample_rate_hz)
    if lo >= hi:
        raise DataError(
            f"a {record_s:.1f} s record at {sample_rate_hz} Hz supports no band "
            f"(lowest {lo:.3g} rad/s, highest {hi:.3g} rad/s)",
            key="omega",
        )
    return float(lo), float(hi)


def identify(
    history: TimeHistory,
    input: str,
    output: str,
    omega: np.ndarray | None = None,
    windows_s: Sequence[float] | None = None,
    overlap: float = 0.8,
    name: str = "",
    method: str = "composite",
    include: np.ndarray | Sequence[float] | None = None,
) -> FrequencyResponse:
    """Frequency response of channel ``output`` to channel ``input`` of ``history``.

    ``method="composite"`` (default): the multi-window H1 composite, windows
    ``windows_s`` (default :func:`default_windows`) laid inside ``history.segments``
    (never across a join), mean removed in every window. ``method="lpm"``: the Local
    Polynomial Method on each segment's DFT (:func:`lpm`; ``windows_s`` and ``overlap``
    do not apply). ``omega`` defaults to :func:`log_grid` over :func:`default_band`.
    ``include``: frequencies merged into the grid (``grid.merge_points``), e.g. a fit's
    ``loes.cost_frequencies``, so that the fit uses the estimate there as ``fqcheck run``
    does.
    """
    if method not in ("composite", "lpm"):
        raise DataError(f"method must be 'composite' or 'lpm', got {method!r}", key="method")
    for key, ch in (("input", input), ("output", output)):
        if ch not in history.channels:
            raise DataError(
                f"no channel {ch!r} in dataset {history.name!r} "
                f"(channels: {', '.join(sorted(history.channels))})",
                key=key,
            )
    segs = history.segments
    fs = history.sample_rate_hz
    longest = max(b - a for a, b in segs) / fs
    if omega is None:
        omega = log_grid(*default_band(fs, history.duration_s, longest))
    omega = merge_points(np.asarray(omega, dtype=float),
                         None if include is None else np.asarray(include, dtype=float))
    with one_blas_thread():  # the same estimate on any machine (freqresp.blas)
        if method == "lpm":
            fr = lpm(
                history[input],
                history[output],
                fs,
                np.asarray(omega, dtype=float),
                segments=segs,
                name=name or f"{output}/{input}",
                input=input,
                output=output,
            )
        else:
            fr = composite(
                history[input],
                history[output],
                fs,
                np.asarray(omega, dtype=float),
                windows_s,
                overlap,
                segments=segs,
                name=name or f"{output}/{input}",
                input=input,
                output=output,
            )
    record = dict(fr.method)
    record["dataset"] = history.name
    return FrequencyResponse(
        name=fr.name,
        input=input,
        output=output,
        omega=fr.omega,
        H=fr.H,
        coherence=fr.coherence,
        random_error=fr.random_error,
        input_units=history.units(input),
        output_units=history.units(output),
        source="measured",
        method=record,
    )


def model_response(
    model: TransferFunctionModel,
    omega: np.ndarray,
    name: str = "",
    input: str = "u",
    output: str = "y",
) -> FrequencyResponse:
    """The analytic response H(j omega) = num/den * exp(-j omega delay) of ``model``.

    Coherence 1 and random error 0 everywhere; ``source="model"``.
    """
    omega = np.asarray(omega, dtype=float)
    H = model.evaluate(omega)
    if not np.all(np.isfinite(H)):
        raise DataError("the model has a pole on the frequency grid", key="model")
    return FrequencyResponse(
        name=name,
        input=input,
        output=output,
        omega=omega,
        H=H,
        coherence=np.ones(len(omega)),
        random_error=np.zeros(len(omega)),
        source="model",
        method={"num": list(model.num), "den": list(model.den), "delay_s": model.delay_s},
    )
