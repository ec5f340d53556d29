"""Data-quality findings: each rule fires on the defect it names, and only then."""

from __future__ import annotations

import numpy as np
from freqresp_signals import sweep

from fqcheck.data.findings import Finding
from fqcheck.data.models import TransferFunctionModel
from fqcheck.data.timehistory import Channel, TimeHistory
from fqcheck.freqresp import findings, identify, log_grid

FS = 20.0


def _history(u: np.ndarray, y: np.ndarray, fs: float = FS) -> TimeHistory:
    t = np.arange(len(u)) / fs
    return TimeHistory("d", t, fs, {"u": Channel("u", u, "in"), "q": Channel("q", y, "deg/s")})


def _trimmed_sweep(duration_s: float, omega_lo: float, omega_hi: float) -> np.ndarray:
    """A sweep with 3 s of trim before and after (as flown)."""
    pad = np.zeros(int(3 * FS))
    return np.concatenate([pad, sweep(duration_s - 6, FS, omega_lo, omega_hi), pad])


def _codes(fs: list[Finding]) -> dict[str, Finding]:
    return {f.code: f for f in fs}


def test_clean_sweep_gives_only_the_record_length_info() -> None:
    n = int(95 * FS)
    u = _trimmed_sweep(95, 0.3, 6.0)
    y = TransferFunctionModel((2.0,), (1.0, 2.0)).simulate(np.arange(n) / FS, u)
    th = _history(u, y)
    fr = identify(th, "u", "q", omega=log_grid(0.4, 5.0))
    out = findings(th, fr, fit_range=(0.4, 5.0))
    assert [f.code for f in out] == ["record_length"]
    assert out[0].severity == "info"
    assert "the 95 s record identifies down to 0.331 rad/s" in out[0].message


def test_each_defect_is_named() -> None:
    n = int(95 * FS)
    t = np.arange(n) / FS
    u = _trimmed_sweep(95, 0.3, 3.0)  # no content above 3 rad/s
    y = TransferFunctionModel((2.0,), (1.0, 2.0)).simulate(t, u)
    y = y + 0.6 * np.std(y) * t / t[-1] * 2  # trim drift
    y = np.clip(y, -10, 0.8 * y.max())  # clipped output
    th = _history(u, y)
    fr = identify(th, "u", "q", omega=log_grid(0.1, 15.0))
    out = _codes(findings(th, fr, fit_range=(0.1, 15.0)))
    assert out["record_length"].severity == "warning"
    assert "fit range starts at 0.1 rad/s" in out["record_length"].message
    assert "sample_rate" in out  # 20 Hz: Nyquist / 5 = 12.6 rad/s < 15 rad/s
    assert "input_content" in out and "rad/s" in out["input_content"].message
    assert "clipping" in out and "channel q" in out["clipping"].message
    assert "trim_drift" in out and "channel q" in out["trim_drift"].message
    assert "coherence" in out
