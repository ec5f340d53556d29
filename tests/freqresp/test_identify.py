"""Top-level entry: identify a TimeHistory, grids, models as responses."""

from __future__ import annotations

import time

import numpy as np
import pytest
from freqresp_signals import random_input

from fqcheck.data.models import TransferFunctionModel
from fqcheck.data.timehistory import Channel, TimeHistory
from fqcheck.errors import DataError
from fqcheck.freqresp import default_band, identify, log_grid, model_response


def test_log_grid_has_30_points_per_decade() -> None:
    g = log_grid(0.1, 10.0)
    assert len(g) == 61 and g[0] == pytest.approx(0.1) and g[-1] == pytest.approx(10.0)
    np.testing.assert_allclose(np.diff(np.log10(g)), 1 / 30)
    with pytest.raises(DataError):
        log_grid(1.0, 0.5)


def test_default_band_is_limited_by_record_and_nyquist() -> None:
    assert default_band(50.0, 300.0) == pytest.approx((4 * np.pi / 150.0, 50.0))
    assert default_band(10.0, 2000.0) == pytest.approx((0.05, 0.5 * np.pi * 10.0))


def test_model_response_has_unit_coherence_and_no_error() -> None:
    m = TransferFunctionModel((1.0, 2.0), (1.0, 3.0, 2.0), 0.1)
    omega = log_grid(0.1, 10.0)
    fr = model_response(m, omega, name="m")
    s = 1j * omega
    np.testing.assert_allclose(fr.H, (s + 2) / ((s + 1) * (s + 2)) * np.exp(-0.1 * s))
    assert fr.source == "model" and np.all(fr.coherence == 1) and np.all(fr.random_error == 0)


def test_identify_a_300_s_50_hz_record_quickly() -> None:
    fs, n = 50.0, 15000
    t = np.arange(n) / fs
    u = random_input(n, fs, 8.0, 41)
    model = TransferFunctionModel((2.0, 1.4), (1.0, 1.8, 2.25), 0.1)
    y = model.simulate(t, u) + 0.01 * np.random.default_rng(42).standard_normal(n)
    th = TimeHistory(
        "flt",
        t,
        fs,
        {"de": Channel("de", u, "deg"), "q": Channel("q", y, "deg/s")},
        segments=((0, 7500), (7500, 15000)),
    )
    identify(th, "de", "q")  # warm-up
    t0 = time.perf_counter()
    fr = identify(th, "de", "q")
    elapsed = time.perf_counter() - t0
    print(
        f"\nidentify: {len(fr.omega)} points, windows {fr.method['windows_s']} s, {elapsed:.3f} s"
    )
    # about 0.3 s on an idle 2-core machine; the bound leaves room for a loaded CI
    assert elapsed < 3.0
    assert fr.output_units == "deg/s" and fr.name == "q/de"
    sel = (fr.omega > 0.3) & (fr.omega < 20)
    ratio = fr.H[sel] / model.evaluate(fr.omega[sel])
    assert np.abs(20 * np.log10(np.abs(ratio))).max() < 0.5
    with pytest.raises(DataError) as e:
        identify(th, "de", "nz")
    assert e.value.key == "output" and "'nz'" in str(e.value)
