"""load_time_history: a data file -> checked, scaled, delay-corrected TimeHistory.

Checks, in this order (each failure one DataError naming the sample and time):

1. every named column exists and all have the same length (>= 2 samples);
2. time is finite and strictly increasing (a decrease or a repeated stamp names
   the sample index and time);
3. uniform sampling: every step within ``STEP_TOLERANCE`` (5 %) of the median step
   (a larger step is a dropout/gap, reported with where and how many samples
   are missing); the rate is (n - 1) / (t_last - t_first);
4. a declared ``sample_rate_hz`` agrees with that rate within ``RATE_TOLERANCE`` (1 %);
5. segments lie inside the usable record and hold >= 2 samples each (a sample
   belongs to [t0, t1] if its stamp is within 5 % of a step of it);
6. every value a segment uses is finite (NaN/Inf names the channel and first time).

Sensor delay: a channel with ``delay`` d is shifted earlier, y(t) = x(t + d), by
linear interpolation between samples.  Samples for which t + d falls outside the
record do not exist, so the *usable* record is
[t_first + max(0, -min d), t_last - max(0, max d)]: without segments the record is
trimmed to it; a segment that leaves it is an error (never extrapolated or padded).

Output time base: the ideal grid t_0 + k / rate, continuous across the
concatenated segments (t_0 = time of the first kept sample); ``segments`` holds
the half-open index ranges of the pieces in the concatenated record.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from fqcheck.data import units as units_
from fqcheck.data.readers.table import open_table
from fqcheck.data.timehistory import Channel, TimeHistory
from fqcheck.errors import DataError

STEP_TOLERANCE = 0.05
RATE_TOLERANCE = 0.01


@dataclass(frozen=True)
class ChannelSpec:
    """Where a channel comes from: ``values = scale * column``, shifted earlier by ``delay`` s."""

    column: str
    units: str = ""
    scale: float = 1.0
    delay: float = 0.0


def _channel(name: str, c: Any) -> ChannelSpec:
    if isinstance(c, ChannelSpec):
        return c
    if isinstance(c, Mapping):
        get = c.get
    else:
        def get(k: str, default: Any = None) -> Any:
            return getattr(c, k, default)
    column = get("column")
    if not isinstance(column, str) or not column:
        raise DataError("a channel needs a column name", key=f"channels.{name}.column")
    return ChannelSpec(column, str(get("units", "") or ""), float(get("scale", 1.0)),
                       float(get("delay", 0.0)))


def _fmt(t: float) -> str:
    return f"{t:.6g}"


def load_time_history(
    path: str | Path,
    *,
    name: str,
    time: str | None = "time",
    channels: Mapping[str, Any],
    segments: Sequence[Sequence[float]] | None = None,
    sample_rate_hz: float | None = None,
    format: str | None = None,
    condition: Mapping[str, object] | None = None,
    allow_external: bool = False,
    canonical_units: Mapping[str, str] | None = None,
) -> TimeHistory:
    """Read, check and assemble one dataset.  ``channels`` maps a channel name to a
    ChannelSpec or anything with ``column, units, scale, delay`` (attributes or keys).
    ``time=None`` builds the time base from ``sample_rate_hz`` (t = k / rate).
    Every channel with stated ``units`` is converted to the canonical units of its
    dimension (``fqcheck.data.units.to_canonical``; ``canonical_units`` overrides the
    default set, {kind: units}); ``Channel.units`` are then the canonical units.
    Errors are DataErrors with ``file`` the data file and ``key`` relative to the
    dataset (``time``, ``channels.q.column``, ``channels.q.units``, ``segments[1]``,
    ``sample_rate_hz``).
    ``allow_external``: see ``open_table``."""
    p = Path(path)
    specs = {n: _channel(n, c) for n, c in channels.items()}
    if not specs:
        raise DataError("no channels to read", file=p, key="channels")
    converted: dict[str, tuple[str, float]] = {}
    for n, c in specs.items():
        try:
            converted[n] = units_.to_canonical(c.units, canonical_units)
        except units_.UnitsError as exc:
            raise DataError(exc.message, file=p, key=f"channels.{n}.units",
                            hint=exc.hint) from None
    raw: dict[str, np.ndarray] = {}
    with open_table(p, format, allow_external=allow_external) as table:
        if time is not None:
            try:
                t = table.get(time)
            except DataError as e:
                raise e.located(key="time") from None
        for n, c in specs.items():
            try:
                raw[n] = table.get(c.column)
            except DataError as e:
                raise e.located(key=f"channels.{n}.column") from None

    if time is None:
        if sample_rate_hz is None or not sample_rate_hz > 0:
            raise DataError("without a time column, sample_rate_hz is needed", file=p,
                            key="sample_rate_hz")
        n0 = len(next(iter(raw.values())))
        t = np.arange(n0) / float(sample_rate_hz)
    for n, x in raw.items():
        if len(x) != len(t):
            raise DataError(f"channel {n!r} has {len(x)} samples, time has {len(t)}", file=p,
                            key=f"channels.{n}.column")
    rate = _check_time(p, t, "time" if time is not None else "sample_rate_hz")
    if sample_rate_hz is not None and abs(rate - sample_rate_hz) > RATE_TOLERANCE * sample_rate_hz:
        raise DataError(f"declared {_fmt(sample_rate_hz)} Hz, but the time stamps give "
                        f"{_fmt(rate)} Hz", file=p, key="sample_rate_hz")
    dt = 1.0 / rate

    delays = [c.delay for c in specs.values()]
    for n, c in specs.items():
        if not math.isfinite(c.delay) or abs(c.delay) >= (t[-1] - t[0]) / 2:
            raise DataError(f"delay {c.delay!r} s is not a plausible sensor delay for a "
                            f"{_fmt(t[-1] - t[0])} s record", file=p, key=f"channels.{n}.delay")
        if not math.isfinite(c.scale) or c.scale == 0:
            raise DataError(f"scale {c.scale!r} must be finite and non-zero", file=p,
                            key=f"channels.{n}.scale")
    lo = t[0] + max(0.0, -min(delays))
    hi = t[-1] - max(0.0, max(delays))
    tol = STEP_TOLERANCE * dt  # stamps may sit this far off the ideal grid
    usable = f"{_fmt(lo)} to {_fmt(hi)} s"
    if max(abs(d) for d in delays) > 0:
        usable += " after removing the channel delays"
    ranges: list[tuple[int, int]] = []
    if segments is None:
        a = int(np.searchsorted(t, lo - 1e-9 * dt, side="left"))
        b = int(np.searchsorted(t, hi + 1e-9 * dt, side="right"))
        ranges.append((a, b))
        if b - a < 2:
            raise DataError(f"the usable record ({usable}) holds fewer than 2 samples",
                            file=p, key="segments")
    else:
        for i, seg in enumerate(segments):
            t0, t1 = float(seg[0]), float(seg[1])
            if not t0 < t1:
                raise DataError(f"segment [{_fmt(t0)}, {_fmt(t1)}] needs t0 < t1", file=p,
                                key=f"segments[{i}]")
            if t0 < lo - tol or t1 > hi + tol:
                raise DataError(f"segment [{_fmt(t0)}, {_fmt(t1)}] s is not inside the "
                                f"usable record ({usable})", file=p, key=f"segments[{i}]")
            a = int(np.searchsorted(t, max(t0, lo) - tol, side="left"))
            b = int(np.searchsorted(t, min(t1, hi) + tol, side="right"))
            if b - a < 2:
                raise DataError(f"segment [{_fmt(t0)}, {_fmt(t1)}] s holds {max(b - a, 0)} "
                                "sample(s); at least 2 are needed", file=p,
                                key=f"segments[{i}]")
            ranges.append((a, b))

    out: dict[str, Channel] = {}
    for n, c in specs.items():
        x = raw[n]
        _check_finite(p, n, x, t, ranges, c.delay, rate)
        shifted = np.interp(t + c.delay, t, x) if c.delay else x
        unit, to_unit = converted[n]
        values = np.concatenate([shifted[a:b] for a, b in ranges]) * (c.scale * to_unit)
        out[n] = Channel(n, values, units=unit, delay_s=c.delay, recorded_units=c.units)

    lengths = [b - a for a, b in ranges]
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(int)
    total = int(offsets[-1])
    time_s = t[ranges[0][0]] + np.arange(total) * dt
    return TimeHistory(
        name=name, time_s=time_s, sample_rate_hz=rate, channels=out,
        segments=tuple((int(offsets[i]), int(offsets[i + 1])) for i in range(len(ranges))),
        source=str(p), condition=dict(condition or {}),
    )


def _check_time(p: Path, t: np.ndarray, key: str) -> float:
    n = len(t)
    if n < 2:
        raise DataError(f"the record has {n} sample(s); at least 2 are needed", file=p, key=key)
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        i = int(bad[0])
        raise DataError(f"time stamp at sample {i} is {float(t[i])!r} (not finite)", file=p,
                        key=key)
    d = np.diff(t)
    bad = np.flatnonzero(d <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        what = "repeats" if d[i - 1] == 0 else "goes back"
        raise DataError(f"time {what} at sample {i}: t = {_fmt(t[i])} s after "
                        f"{_fmt(t[i - 1])} s (time must be strictly increasing)", file=p, key=key)
    step = float(np.median(d))
    off = np.flatnonzero(np.abs(d - step) > STEP_TOLERANCE * step)
    if off.size:
        i = int(off[0])
        ratio = d[i] / step
        if ratio > 1.5:
            lost = round(ratio) - 1
            raise DataError(f"gap in the time stamps after sample {i} (t = {_fmt(t[i])} s): "
                            f"step {_fmt(d[i])} s, about {lost} sample(s) missing "
                            f"(median step {_fmt(step)} s)", file=p, key=key,
                            hint="choose segments that avoid the dropout")
        raise DataError(f"non-uniform sampling at sample {i + 1} (t = {_fmt(t[i + 1])} s): "
                        f"step {_fmt(d[i])} s vs median {_fmt(step)} s (tolerance "
                        f"{STEP_TOLERANCE:.0%})", file=p, key=key)
    return float((n - 1) / (t[-1] - t[0]))


def _check_finite(p: Path, name: str, x: np.ndarray, t: np.ndarray,
                  ranges: Sequence[tuple[int, int]], delay: float, rate: float) -> None:
    """Finite over every raw sample a segment uses (widened by the delay shift)."""
    used = np.zeros(len(x), dtype=bool)
    k = math.ceil(abs(delay) * rate) + 1 if delay else 0
    for a, b in ranges:
        if delay > 0:
            used[a:min(len(x), b + k)] = True
        else:
            used[max(0, a - k):b] = True
    bad = np.flatnonzero(used & ~np.isfinite(x))
    if bad.size:
        i = int(bad[0])
        raise DataError(f"channel {name!r} is {float(x[i])!r} (not finite) at sample {i}, "
                        f"t = {_fmt(t[i])} s", file=p, key=f"channels.{name}.column",
                        hint="choose segments that avoid it")
