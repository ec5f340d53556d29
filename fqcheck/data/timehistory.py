"""TimeHistory: the frozen result of the data stage."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np


@dataclass(frozen=True)
class Channel:
    """One recorded signal, already scaled to ``units`` and corrected for sensor delay.

    ``units`` are the canonical units the values are in (``fqcheck.data.units``; "" when
    the spec did not state them), ``recorded_units`` those the file holds them in.
    """

    name: str
    values: np.ndarray
    units: str = ""
    delay_s: float = 0.0  # sensor/synchronisation delay that was removed from this channel
    recorded_units: str = ""

    def __post_init__(self) -> None:
        arr = np.asarray(self.values, dtype=float)
        arr.setflags(write=False)
        object.__setattr__(self, "values", arr)


@dataclass(frozen=True)
class TimeHistory:
    """Uniformly sampled time histories of one dataset (one test condition).

    ``time_s`` is strictly increasing with step ``1 / sample_rate_hz``.
    ``segments`` are the half-open sample-index ranges ``[start, stop)`` of the
    sweeps that were concatenated into this record (one range if none were).
    """

    name: str
    time_s: np.ndarray
    sample_rate_hz: float
    channels: Mapping[str, Channel]
    segments: tuple[tuple[int, int], ...] = ()
    source: str = ""
    condition: Mapping[str, object] = field(default_factory=dict)

    def __post_init__(self) -> None:
        t = np.asarray(self.time_s, dtype=float)
        t.setflags(write=False)
        object.__setattr__(self, "time_s", t)
        object.__setattr__(self, "channels", MappingProxyType(dict(self.channels)))
        object.__setattr__(self, "condition", MappingProxyType(dict(self.condition)))
        if not self.segments:
            object.__setattr__(self, "segments", ((0, len(t)),))

    @property
    def duration_s(self) -> float:
        """Total record length, the sum of the segment lengths."""
        return float(sum(b - a for a, b in self.segments) / self.sample_rate_hz)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name].values

    def units(self, name: str) -> str:
        return self.channels[name].units
