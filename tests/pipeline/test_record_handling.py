"""Record handling and multi-input conditioning through ``pipeline.run``.

Every record is built from analytic multisines (a sum of sines of known frequency, amplitude
and phase), so a delayed or scaled copy is exact at any time stamp and the truth is the
generating relation:

* a 20 Hz channel y = 2 u(t - 0.1) logged with its own stamps in a 50 Hz file
  (``channels.y.time``) resampled onto 50 Hz: H = 2 e^{-j omega 0.1};
* y = lowpass(2 u(t - 0.1)) (the data system's 4th-order Butterworth at 5 Hz) with
  ``filter_removed``: H = 2 e^{-j omega 0.1} again, and without it H differs by the filter;
* y = 1.5 u1(t - 0.05) + u2 with u2 = 0.8 u1(t - 0.2) + w: ``conditioned_on: u2`` gives
  G1 = 1.5 e^{-j omega 0.05}; plain H1 of y/u1 is biased by G_12 / G_11 (asserted too).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import pipeline
from fqcheck.errors import FqcheckError
from fqcheck.freqresp import lowpass

RATE_HZ = 50.0
DURATION_S = 120.0
BAND = (1.0, 20.0)  # rad/s, where the comparisons are made


def multisine(seed: int, n: int = 200) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(omega rad/s, amplitude, phase rad) of a flat multisine over 0.3-40 rad/s."""
    rng = np.random.default_rng(seed)
    w = np.logspace(np.log10(0.3), np.log10(40.0), n) * rng.uniform(0.98, 1.02, n)
    return w, np.full(n, 1.0 / np.sqrt(n)), rng.uniform(0, 2 * np.pi, n)


def evaluate(sines: tuple[np.ndarray, np.ndarray, np.ndarray], t: np.ndarray) -> np.ndarray:
    w, a, p = sines
    return np.asarray(np.sin(np.outer(t, w) + p) @ a)


def write_campaign(tmp_path: Path, columns: dict[str, np.ndarray], spec: dict) -> Path:
    (tmp_path / "data").mkdir()
    (tmp_path / "specs").mkdir()
    names = list(columns)
    rows = np.column_stack([columns[n] for n in names])
    np.savetxt(tmp_path / "data" / "rec.csv", rows, delimiter=",", header=",".join(names),
               comments="", fmt="%.12g")
    path = tmp_path / "specs" / "campaign.yaml"
    path.write_text(yaml.safe_dump({"fqcheck": 1, "title": "record handling", **spec}))
    return path


def run(path: Path) -> dict:
    return dict(pipeline.run(pipeline.load(path)).responses)


def in_band(fr, min_coherence: float = 0.9) -> np.ndarray:
    return (fr.omega >= BAND[0]) & (fr.omega <= BAND[1]) & (fr.coherence >= min_coherence)


def phase_err_deg(H: np.ndarray, truth: np.ndarray) -> np.ndarray:
    return np.abs(np.degrees(np.angle(H / truth)))


def gain_err_db(H: np.ndarray, truth: np.ndarray) -> np.ndarray:
    return np.abs(20 * np.log10(np.abs(H / truth)))


def test_channel_at_another_rate_is_resampled(tmp_path: Path) -> None:
    t = np.arange(int(DURATION_S * RATE_HZ)) / RATE_HZ
    u_sines = multisine(1)
    t20 = np.arange(int(DURATION_S * 20.0)) / 20.0
    # the 20 Hz samples logged in the 50 Hz row nearest their stamp, NaN elsewhere
    rows = np.round(t20 * RATE_HZ).astype(int)
    assert len(np.unique(rows)) == len(rows)
    t_y = np.full(len(t), np.nan)
    y = np.full(len(t), np.nan)
    t_y[rows] = t20
    y[rows] = 2.0 * evaluate(u_sines, t20 - 0.1)
    resp = {"dataset": "flt", "input": "u", "windows": [10.0, 20.0]}
    spec = {
        "datasets": {"flt": {
            "file": "../data/rec.csv",
            "channels": {"u": {"column": "u"}, "y": {"column": "y", "time": "t_y"},
                         "y50": {"column": "y50"}},
            # two segments: the file times of the second are rebuilt after the join
            "segments": [[1.0, 55.0], [60.0, 118.0]],
        }},
        "responses": {"r": {**resp, "output": "y"}, "r50": {**resp, "output": "y50"}},
    }
    cols = {"time": t, "u": evaluate(u_sines, t), "t_y": t_y, "y": y,
            "y50": 2.0 * evaluate(u_sines, t - 0.1)}
    frs = run(write_campaign(tmp_path, cols, spec))
    fr, direct = frs["r"], frs["r50"]
    sel = in_band(fr)
    assert sel.sum() > 30
    truth = 2.0 * np.exp(-1j * fr.omega[sel] * 0.1)
    # against the analytic relation, within the estimator's own delay bias (about 2 deg
    # for 0.1 s in 10-20 s windows, the same with the channel sampled at 50 Hz) ...
    assert gain_err_db(fr.H[sel], truth).max() < 0.1
    assert phase_err_deg(fr.H[sel], truth).max() < 3.0
    # ... and against the same relation sampled at 50 Hz: what resampling adds
    # (cubic spline of 20 Hz samples: < 0.05 dB, < 0.3 deg up to 20 rad/s)
    assert gain_err_db(fr.H[sel], direct.H[sel]).max() < 0.05
    assert phase_err_deg(fr.H[sel], direct.H[sel]).max() < 0.3


def test_channel_own_time_must_cover_the_record(tmp_path: Path) -> None:
    t = np.arange(int(60 * RATE_HZ)) / RATE_HZ
    t_y = np.where(t < 30, t, np.nan)  # the channel stops half way
    spec = {
        "datasets": {"flt": {"file": "../data/rec.csv", "channels": {
            "u": {"column": "u"}, "y": {"column": "y", "time": "t_y"}}}},
        "responses": {"r": {"dataset": "flt", "input": "u", "output": "y"}},
    }
    path = write_campaign(tmp_path, {"time": t, "u": np.sin(t), "t_y": t_y, "y": np.sin(t)},
                          spec)
    with pytest.raises(FqcheckError) as exc:
        run(path)
    assert exc.value.key == "datasets.flt.channels.y.time"
    assert "outside the record" in exc.value.message
    assert exc.value.line is not None


def test_filter_removed(tmp_path: Path) -> None:
    t = np.arange(int(DURATION_S * RATE_HZ)) / RATE_HZ
    u_sines = multisine(2)
    filt = lowpass(5.0, RATE_HZ, 4)
    y_raw = 2.0 * evaluate(u_sines, t - 0.1)
    base = {"dataset": "flt", "input": "u", "output": "y", "windows": [10.0, 20.0]}
    spec = {
        "datasets": {"flt": {"file": "../data/rec.csv", "channels": {
            "u": {"column": "u"}, "y": {"column": "y"}, "y_raw": {"column": "y_raw"}},
            "segments": [[2.0, 119.0]]}},
        "responses": {
            "removed": {**base, "filter_removed": {"kind": "lowpass", "cutoff_hz": 5.0,
                                                   "order": 4, "applied_to": "output"}},
            "kept": base,
            "raw": {**base, "output": "y_raw"},
        },
    }
    cols = {"time": t, "u": evaluate(u_sines, t), "y": filt.apply(y_raw), "y_raw": y_raw}
    frs = run(write_campaign(tmp_path, cols, spec))
    removed, kept, raw = frs["removed"], frs["kept"], frs["raw"]
    sel = in_band(removed)
    assert sel.sum() > 30
    truth = 2.0 * np.exp(-1j * removed.omega[sel] * 0.1)
    assert gain_err_db(removed.H[sel], truth).max() < 0.1
    assert phase_err_deg(removed.H[sel], truth).max() < 3.0
    assert removed.method["filter_on"] == "output"
    # the filtered record with the filter divided out is the unfiltered record's response
    # (the filter's own group delay, ~0.1 s, adds a little window delay bias: ~1 deg)
    assert gain_err_db(removed.H[sel], raw.H[sel]).max() < 0.05
    # without removal the filter's lag is there (Butterworth 4 at 5 Hz: ~38 deg at 20 rad/s)
    lag = np.degrees(np.angle(filt.response(removed.omega[sel])))
    assert lag.min() < -30.0
    assert np.abs(np.degrees(np.angle(kept.H[sel] / raw.H[sel])) - lag).max() < 1.5


def test_conditioned_on_a_correlated_input(tmp_path: Path) -> None:
    t = np.arange(int(DURATION_S * RATE_HZ)) / RATE_HZ
    s1, sw = multisine(3), multisine(4)
    u1 = evaluate(s1, t)
    u2 = 0.8 * evaluate(s1, t - 0.2) + 0.6 * evaluate(sw, t)
    y = 1.5 * evaluate(s1, t - 0.05) + u2
    base = {"dataset": "flt", "input": "u1", "output": "y", "windows": [20.0]}
    spec = {
        "datasets": {"flt": {"file": "../data/rec.csv", "channels": {
            "u1": {"column": "u1"}, "u2": {"column": "u2"}, "y": {"column": "y"}}}},
        "responses": {"cond": {**base, "conditioned_on": "u2"}, "plain": base,
                      # the composite conditioning: default windows, and two given ones
                      "cond_default": {"dataset": "flt", "input": "u1", "output": "y",
                                       "conditioned_on": "u2"},
                      "plain_default": {"dataset": "flt", "input": "u1", "output": "y"},
                      "cond_two": {**base, "windows": [10.0, 20.0], "conditioned_on": "u2"}},
    }
    path = write_campaign(tmp_path, {"time": t, "u1": u1, "u2": u2, "y": y}, spec)
    frs = run(path)
    cond, plain = frs["cond"], frs["plain"]
    sel = in_band(cond, 0.8)
    assert sel.sum() > 30
    w = cond.omega[sel]
    g1 = 1.5 * np.exp(-1j * w * 0.05)
    assert gain_err_db(cond.H[sel], g1).max() < 0.5
    assert phase_err_deg(cond.H[sel], g1).max() < 3.0
    assert cond.method["conditioned_on"] == "u2"
    # plain H1 = G1 + G2 G_12/G_11 = G1 + 0.8 e^{-j w 0.2}: everywhere far from G1
    biased = g1 + 0.8 * np.exp(-1j * w * 0.2)
    psel = np.isin(plain.omega, w)
    assert np.abs(plain.H[psel] / g1 - 1).min() > 0.3
    assert np.median(np.abs(plain.H[psel] / biased - 1)) < 0.1
    # noise-free: the partial coherence is 1; for plain H1 the independent part of u2 is
    # output noise, so the ordinary coherence is below 1
    assert cond.coherence[sel].min() > 0.99
    assert plain.coherence[psel].min() < 0.98
    # composite conditioning: the composite's default windows, the same accuracy
    comp, two = frs["cond_default"], frs["cond_two"]
    assert comp.method["windows_s"] == frs["plain_default"].method["windows_s"]
    assert len(comp.method["windows_s"]) >= 3
    assert two.method["windows_s"] == [10.0, 20.0]
    for fr in (comp, two):
        s = in_band(fr, 0.8)
        assert s.sum() > 30
        truth = 1.5 * np.exp(-1j * fr.omega[s] * 0.05)
        print(f"\n{fr.name} {fr.method['windows_s']}: {gain_err_db(fr.H[s], truth).max():.3f} dB, "
              f"{phase_err_deg(fr.H[s], truth).max():.3f} deg")
        assert gain_err_db(fr.H[s], truth).max() < 0.5
        assert phase_err_deg(fr.H[s], truth).max() < 3.0
        assert fr.coherence[s].min() > 0.99
