"""Data-quality findings behind a frequency response: one actionable sentence each.

Codes (``Finding.code``) and rules:

* ``record_length``: the lowest frequency the record supports, w_min = 10 pi / T_rec
  (seed Eq. 1, after Tischler: T_rec >= 5 periods of the lowest frequency); a warning
  when the fit range (or the grid) starts below it.
* ``input_content``: bands where the input autospectrum is more than ``content_db``
  (default 20 dB) below its peak within the band of interest AND the coherence is
  below ``coherence_threshold`` (at least two adjacent grid points: a single point is
  the sweep's spectral ripple). A weak but coherent input is no finding: a sweep's
  force spectrum falls with frequency, and the response there is still identified.
* ``coherence``: bands where the coherence is below ``coherence_threshold`` (0.6).
* ``sample_rate``: the highest frequency of interest against omega_N / 5
  (omega_N = pi * sample rate); fqcheck's rule of thumb, i.e. sampling at least ten
  times the highest frequency of interest so that sampling and anti-alias filter
  effects on the phase stay small (cf. Tischler & Remple, 2nd ed., Ch. 5).
* ``clipping``: flat runs at a channel's extreme value (at least 0.2 s in total of runs
  of >= max(3 samples, 0.1 s) within 1e-6 of the range of the extreme).
* ``trim_drift``: per segment, the mean of the last 1 s (the trim after the sweep) minus
  the mean of the first 1 s (the trim before it), at most 10 % of the segment each,
  against the sweep amplitude sqrt(2) * std; a warning above 20 %.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fqcheck.data.findings import Finding
from fqcheck.data.timehistory import TimeHistory
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.freqresp.spectra import spectra


def _bands(omega: np.ndarray, mask: np.ndarray) -> list[tuple[float, float]]:
    """Contiguous runs of ``mask`` as (first, last) frequencies."""
    out: list[tuple[float, float]] = []
    i = 0
    n = len(mask)
    while i < n:
        if mask[i]:
            j = i
            while j + 1 < n and mask[j + 1]:
                j += 1
            out.append((float(omega[i]), float(omega[j])))
            i = j + 1
        else:
            i += 1
    return out


def _fmt(w: float) -> str:
    return f"{w:.3g}"


def _band_text(bands: Sequence[tuple[float, float]]) -> str:
    return (
        ", ".join(f"{_fmt(a)}" if a == b else f"{_fmt(a)}-{_fmt(b)}" for a, b in bands) + " rad/s"
    )


#: The clipping finding's threshold: runs flat at an extreme value adding up to this, s.
CLIPPING_MIN_S = 0.2


def flat_extreme_runs(values: np.ndarray, fs: float) -> list[tuple[int, int]]:
    """Half-open index ranges [a, b) where ``values`` sit within 1e-6 of the range at
    their maximum or minimum for at least max(3 samples, 0.1 s) (the clipping rule)."""
    x = np.asarray(values, dtype=float)
    rng = float(np.ptp(x)) if x.size else 0.0
    if rng == 0.0:
        return [(0, len(x))] if len(x) else []
    min_run = max(3, int(np.ceil(0.1 * fs)))
    out: list[tuple[int, int]] = []
    for ext in (x.max(), x.min()):
        at = np.abs(x - ext) <= 1e-6 * rng
        edges = np.diff(np.concatenate([[0], at.astype(int), [0]]))
        starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        out += [(int(a), int(b)) for a, b in zip(starts, stops, strict=True) if b - a >= min_run]
    return sorted(out)


def _flat_extreme_s(values: np.ndarray, fs: float) -> float:
    return sum(b - a for a, b in flat_extreme_runs(values, fs)) / fs


def findings(
    history: TimeHistory,
    fr: FrequencyResponse,
    fit_range: tuple[float, float] | None = None,
    coherence_threshold: float = 0.6,
    *,
    content_db: float = 20.0,
    drift_fraction: float = 0.2,
) -> list[Finding]:
    """Data-quality findings for ``fr`` identified from ``history`` (see the module rules)."""
    subject = fr.name or f"{fr.output}/{fr.input}"
    out: list[Finding] = []
    fs = history.sample_rate_hz
    lo, hi = fit_range if fit_range is not None else (float(fr.omega[0]), float(fr.omega[-1]))
    what = "the fit range" if fit_range is not None else "the response"
    in_band = (fr.omega >= lo) & (fr.omega <= hi)

    t_rec = history.duration_s
    w_min = 10.0 * np.pi / t_rec
    n_seg = len(history.segments)
    rec = f"the {t_rec:.0f} s record" + (f" ({n_seg} segments)" if n_seg > 1 else "")
    if lo < w_min:
        out.append(
            Finding(
                subject,
                "record_length",
                "warning",
                f"{rec} identifies down to {_fmt(w_min)} rad/s (T = 10 pi / w_min); {what} starts "
                f"at {_fmt(lo)} rad/s: start it at {_fmt(w_min)} rad/s or record "
                f"{10 * np.pi / lo:.0f} s of sweeps",
            )
        )
    else:
        out.append(
            Finding(
                subject,
                "record_length",
                "info",
                f"{rec} identifies down to {_fmt(w_min)} rad/s; {what} starts at {_fmt(lo)} rad/s",
            )
        )

    w_nyq = np.pi * fs
    if hi > w_nyq / 5.0:
        out.append(
            Finding(
                subject,
                "sample_rate",
                "warning",
                f"{fs:g} Hz sampling (Nyquist {w_nyq:.3g} rad/s) is low for {what} up to "
                f"{_fmt(hi)} rad/s: keep the upper end below {_fmt(w_nyq / 5)} rad/s "
                f"(Nyquist/5) or record at {10 * hi / (2 * np.pi):.0f} Hz or more",
            )
        )

    if fr.input in history.channels and in_band.sum() >= 2:
        u = history[fr.input]
        raw = fr.method.get("windows_s", [])
        windows = [float(w) for w in raw] if isinstance(raw, (list, tuple)) else []
        longest = max(b - a for a, b in history.segments) / fs
        t_win = min(max(windows) if windows else longest / 2.0, longest)
        omega = fr.omega[in_band]
        guu = spectra([u], fs, omega, t_win, 0.8, segments=history.segments).G[0, 0].real
        with np.errstate(divide="ignore"):
            level = 10.0 * np.log10(guu / guu.max())
        weak = (level < -content_db) & (fr.coherence[in_band] < coherence_threshold)
        # an isolated grid point is spectral ripple of the sweep, not a missing band
        weak = weak & (np.roll(weak, 1) | np.roll(weak, -1))
        if weak.any():
            out.append(
                Finding(
                    subject,
                    "input_content",
                    "warning",
                    f"the input {fr.input} is more than {content_db:g} dB below its peak and "
                    f"the coherence below {coherence_threshold:g} at "
                    f"{_band_text(_bands(omega, weak))}: excite these frequencies more or "
                    f"narrow {what}",
                )
            )

    low = in_band & (fr.coherence < coherence_threshold)
    if low.any():
        out.append(
            Finding(
                subject,
                "coherence",
                "warning",
                f"coherence is below {coherence_threshold:g} at "
                f"{_band_text(_bands(fr.omega, low))}: exclude these frequencies from {what} "
                f"or repeat the sweep there",
            )
        )

    for ch in (fr.input, fr.output):
        if ch not in history.channels:
            continue
        flat = _flat_extreme_s(history[ch], fs)
        if flat >= CLIPPING_MIN_S:
            out.append(
                Finding(
                    subject,
                    "clipping",
                    "warning",
                    f"channel {ch} sits flat at its extreme value for {flat:.1f} s: it is "
                    f"probably clipped or saturated; check the sensor range or use smaller inputs",
                )
            )
        x = history[ch]
        unit_text = f" {history.units(ch)}" if history.units(ch) else ""
        for k, (a, b) in enumerate(history.segments, start=1):
            seg = x[a:b]
            n_edge = max(2, min(int(1.0 * fs), (b - a) // 10))
            amp = np.sqrt(2.0) * float(np.std(seg))
            if amp == 0.0:
                continue
            shift = float(seg[-n_edge:].mean() - seg[:n_edge].mean())
            if abs(shift) > drift_fraction * amp:
                where = f" of segment {k}" if len(history.segments) > 1 else ""
                out.append(
                    Finding(
                        subject,
                        "trim_drift",
                        "warning",
                        f"channel {ch} drifts by {shift:+.3g}{unit_text} between the start "
                        f"and the end{where} ({100 * abs(shift) / amp:.0f} % of its sweep "
                        f"amplitude): the aircraft left trim; re-trim or shorten the record",
                    )
                )
    return out
