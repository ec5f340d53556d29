"""Record traces: a recorded time history thinned for the report's figures.

A record of 50 Hz x 250 s has 12 500 samples per channel; a figure a few centimetres wide
shows at most a few hundred. ``trace`` keeps, per bin of samples, the smallest and the
largest value in their time order (min/max decimation: every peak and every flat run
survives, so clipping stays visible), the segment boundaries of the concatenated record,
and the runs where a channel sits flat at its extreme value (the rule of the ``clipping``
finding, :func:`fqcheck.freqresp.quality.flat_extreme_runs`).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fqcheck.data.timehistory import TimeHistory
from fqcheck.freqresp.quality import CLIPPING_MIN_S, flat_extreme_runs

#: Points kept per channel: two per bin (min and max).
MAX_POINTS = 300


@dataclass(frozen=True)
class ChannelTrace:
    """One channel, thinned: ``time_s`` and ``values`` (min/max per bin, in time order);
    ``clipped``: (t0, t1) s of each run flat at an extreme value (empty unless the runs add
    up to the clipping finding's 0.2 s); ``role``: "input" or "output"."""

    name: str
    units: str
    role: str
    time_s: np.ndarray
    values: np.ndarray
    clipped: tuple[tuple[float, float], ...] = ()


@dataclass(frozen=True)
class RecordTrace:
    """A dataset's time histories as used for identification: the segments concatenated
    on one time base (``segments_s``: their (t0, t1) there; ``file_segments_s``: as the
    spec states them in the file's time, when it does)."""

    dataset: str
    sample_rate_hz: float
    duration_s: float
    segments_s: tuple[tuple[float, float], ...]
    channels: tuple[ChannelTrace, ...]
    file_segments_s: tuple[tuple[float, float], ...] = ()


def decimate_minmax(t: np.ndarray, x: np.ndarray, max_points: int = MAX_POINTS,
                    ) -> tuple[np.ndarray, np.ndarray]:
    """(t, x) with at most ``max_points`` points: per bin of consecutive samples its
    minimum and maximum, each at its own time, in time order. Short inputs are returned
    as they are."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    n = x.size
    if n <= max_points:
        return t.copy(), x.copy()
    n_bins = max(1, max_points // 2)
    edges = np.linspace(0, n, n_bins + 1).astype(int)
    idx: list[int] = []
    for a, b in itertools.pairwise(edges):
        if b <= a:
            continue
        seg = x[a:b]
        i, j = a + int(np.argmin(seg)), a + int(np.argmax(seg))
        idx.extend(sorted({i, j}))
    keep = np.asarray(idx, dtype=int)
    return t[keep], x[keep]


def trace(history: TimeHistory, inputs: Sequence[str], outputs: Sequence[str],
          file_segments_s: Sequence[Sequence[float]] = (),
          max_points: int = MAX_POINTS) -> RecordTrace:
    """The channels ``inputs`` then ``outputs`` of ``history`` (each once, those present),
    thinned to ``max_points``, with segment boundaries and clipped runs in seconds."""
    t = history.time_s
    fs = history.sample_rate_hz
    names: list[tuple[str, str]] = []
    for role, group in (("input", inputs), ("output", outputs)):
        for name in group:
            if name in history.channels and all(name != n for n, _ in names):
                names.append((name, role))
    channels = []
    for name, role in names:
        x = history[name]
        runs = flat_extreme_runs(x, fs)
        total = sum(b - a for a, b in runs) / fs
        clipped = tuple((float(t[a]), float(t[b - 1])) for a, b in runs) \
            if total >= CLIPPING_MIN_S else ()
        td, xd = decimate_minmax(t, x, max_points)
        td.setflags(write=False)
        xd.setflags(write=False)
        channels.append(ChannelTrace(name, history.units(name), role, td, xd, clipped))
    segments = tuple((float(t[a]), float(t[b - 1])) for a, b in history.segments)
    return RecordTrace(history.name, fs, history.duration_s, segments, tuple(channels),
                       tuple((float(s[0]), float(s[1])) for s in file_segments_s))
