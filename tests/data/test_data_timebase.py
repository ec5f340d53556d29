"""load_time_history: time-base checks, segments, delay, scale, SIDPAC data."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fqcheck.data.readers import ChannelSpec, load_time_history
from fqcheck.errors import DataError
from tests.sidpac import sidpac_file


def write_csv(path: Path, t: np.ndarray, **cols: np.ndarray) -> Path:
    names = ["time", *cols]
    rows = [",".join(repr(float(v)) for v in r) for r in zip(t, *cols.values(), strict=True)]
    path.write_text(",".join(names) + "\n" + "\n".join(rows) + "\n")
    return path


def ramp(tmp_path: Path, n: int = 101, rate: float = 50.0) -> Path:
    t = np.arange(n) / rate
    return write_csv(tmp_path / "r.csv", t, x=t.copy(), y=2 * t)


def test_scale_delay_and_segments(tmp_path: Path) -> None:
    p = ramp(tmp_path)  # x = t, y = 2 t, 0 .. 2 s at 50 Hz
    th = load_time_history(
        p, name="r", time="time",
        channels={"x": ChannelSpec("x", "deg", scale=3.0, delay=0.03),
                  "y": {"column": "y", "units": "m"}},
        segments=[[0.2, 0.5], [1.0, 1.2]], sample_rate_hz=50)
    assert th.sample_rate_hz == pytest.approx(50.0)
    # [0.2, 0.5] holds samples 10..25 (16), [1.0, 1.2] samples 50..60 (11)
    assert th.segments == ((0, 16), (16, 27))
    t_used = np.concatenate([np.arange(10, 26), np.arange(50, 61)]) / 50.0
    # shifted earlier by 0.03 s: x(t + 0.03) = t + 0.03, a half-sample delay interpolated exactly
    np.testing.assert_allclose(th["x"], 3.0 * (t_used + 0.03), atol=1e-12)
    # y in m is converted to the canonical length unit, in (1 in = 0.0254 m exactly)
    np.testing.assert_allclose(th["y"], 2 * t_used / 0.0254, rtol=1e-14)
    assert th.units("y") == "in" and th.channels["y"].recorded_units == "m"
    assert th.channels["x"].delay_s == 0.03 and th.units("x") == "deg"
    # continuous time base across the joint
    np.testing.assert_allclose(np.diff(th.time_s), 0.02, atol=1e-12)
    assert th.time_s[0] == pytest.approx(0.2)


def test_without_segments_the_delay_trims_the_end(tmp_path: Path) -> None:
    th = load_time_history(ramp(tmp_path), name="r",
                           channels={"x": {"column": "x", "delay": 0.05}})
    # 101 samples 0..2 s; the last 0.05 s (2.5 samples) have no x(t + 0.05): 98 remain
    assert len(th.time_s) == 98 and th.time_s[-1] == pytest.approx(1.94)
    np.testing.assert_allclose(th["x"], th.time_s + 0.05, atol=1e-12)


def test_time_decreasing_and_duplicated(tmp_path: Path) -> None:
    t = np.arange(20) / 10.0
    t[7] = t[6]
    p = write_csv(tmp_path / "d.csv", t, x=t)
    with pytest.raises(DataError, match=r"time repeats at sample 7: t = 0.6 s") as exc:
        load_time_history(p, name="d", channels={"x": {"column": "x"}})
    assert exc.value.key == "time" and exc.value.file == str(p)
    t = np.arange(20) / 10.0
    t[12] = 1.05
    p = write_csv(tmp_path / "d.csv", t, x=t)
    with pytest.raises(DataError, match=r"time goes back at sample 12: t = 1.05 s after 1.1 s"):
        load_time_history(p, name="d", channels={"x": {"column": "x"}})


def test_gap_and_jitter(tmp_path: Path) -> None:
    t = np.delete(np.arange(100) / 50.0, [40, 41, 42])  # three samples dropped after t = 0.78
    p = write_csv(tmp_path / "g.csv", t, x=t)
    with pytest.raises(DataError, match=r"gap .* sample 39 \(t = 0.78 s\).* about 3 sample"):
        load_time_history(p, name="g", channels={"x": {"column": "x"}})
    t = np.arange(100) / 50.0
    t[30] += 0.004  # 20 % of a step
    p = write_csv(tmp_path / "j.csv", t, x=t)
    with pytest.raises(DataError, match="non-uniform sampling at sample 30"):
        load_time_history(p, name="j", channels={"x": {"column": "x"}})
    t = np.arange(100) / 50.0 + np.where(np.arange(100) % 2, 0.0004, 0.0)  # 2 % jitter: accepted
    p = write_csv(tmp_path / "ok.csv", t, x=t)
    assert load_time_history(p, name="ok", channels={"x": {"column": "x"}}).sample_rate_hz == \
        pytest.approx(50.0, rel=1e-3)


def test_declared_rate_mismatch(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="declared 100 Hz, but the time stamps give 50 Hz") as e:
        load_time_history(ramp(tmp_path), name="r", channels={"x": {"column": "x"}},
                          sample_rate_hz=100)
    assert e.value.key == "sample_rate_hz"


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_named_by_channel_and_time(tmp_path: Path, bad: float) -> None:
    t = np.arange(100) / 50.0
    y = t.copy()
    y[60] = bad
    p = write_csv(tmp_path / "n.csv", t, x=t, y=y)
    with pytest.raises(DataError, match=r"channel 'y' is .* at sample 60, t = 1.2 s") as exc:
        load_time_history(p, name="n", channels={"x": {"column": "x"}, "y": {"column": "y"}})
    assert exc.value.key == "channels.y.column"
    # a segment that avoids the bad sample is fine
    th = load_time_history(p, name="n", channels={"y": {"column": "y"}}, segments=[[0, 1.0]])
    assert len(th.time_s) == 51


def test_segments_outside_or_empty(tmp_path: Path) -> None:
    p = ramp(tmp_path)
    with pytest.raises(DataError, match="not inside the usable record") as exc:
        load_time_history(p, name="r", channels={"x": {"column": "x"}},
                          segments=[[0, 1], [1.5, 3]])
    assert exc.value.key == "segments[1]"
    for seg, n in (([0.505, 0.515], 0), ([0.5, 0.515], 1)):
        with pytest.raises(DataError, match=f"holds {n} sample") as exc:
            load_time_history(p, name="r", channels={"x": {"column": "x"}},
                              segments=[[0, 0.2], seg])
        assert exc.value.key == "segments[1]"


def test_missing_column_key_and_length_mismatch(tmp_path: Path) -> None:
    p = ramp(tmp_path)
    with pytest.raises(DataError, match="no column 'xx'") as exc:
        load_time_history(p, name="r", channels={"q": {"column": "xx"}})
    assert exc.value.key == "channels.q.column" and exc.value.hint == "did you mean 'x'?"
    with pytest.raises(DataError) as exc:
        load_time_history(p, name="r", time="tme", channels={"q": {"column": "x"}})
    assert exc.value.key == "time"


def test_time_from_rate(tmp_path: Path) -> None:
    th = load_time_history(ramp(tmp_path), name="r", time=None, sample_rate_hz=25.0,
                           channels={"x": {"column": "x"}})
    assert th.time_s[-1] == pytest.approx(100 / 25.0)


def test_sidpac_fdoe() -> None:
    th = load_time_history(sidpac_file("fdoe_example.mat"), name="fdoe", time="t",
                           channels={"u": {"column": "u", "units": "cm"},
                                     "q": {"column": "z", "units": "deg/s"}})
    # README: 32 Hz, 163.75 s, 5241 samples
    assert len(th.time_s) == 5241
    assert th.sample_rate_hz == pytest.approx(32.0, rel=1e-9)
    assert th.time_s[-1] - th.time_s[0] == pytest.approx(163.75)


def test_sidpac_twin_otter_fdata_columns() -> None:
    th = load_time_history(sidpac_file("totter_lon_020213f1_018.mat"), name="totter",
                           time="t", channels={"q": {"column": "fdata[:, 5]"},
                                               "de": {"column": "fdata[:, 13]"}})
    # README: 50 Hz, 8 s, fdata 401 x 90
    assert len(th.time_s) == 401 and th.sample_rate_hz == pytest.approx(50.0, rel=1e-6)
