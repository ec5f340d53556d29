"""Record helpers: delay removal, filters divided out, resampling, time offsets."""

from __future__ import annotations

import numpy as np
import pytest
from freqresp_signals import random_input

from fqcheck.data.models import TransferFunctionModel
from fqcheck.errors import DataError
from fqcheck.freqresp import (
    composite,
    estimate_time_offset,
    filtered,
    log_grid,
    lowpass,
    model_response,
    remove_delay,
    resample_to,
)

FS = 50.0


def test_remove_delay_restores_the_delay_free_model() -> None:
    omega = log_grid(0.1, 30.0)
    with_delay = model_response(TransferFunctionModel((3.0,), (1.0, 3.0), 0.08), omega)
    without = model_response(TransferFunctionModel((3.0,), (1.0, 3.0)), omega)
    np.testing.assert_allclose(remove_delay(with_delay, 0.08).H, without.H, rtol=1e-12)
    assert remove_delay(with_delay, 0.08).method["delay_removed_s"] == 0.08


def test_filter_response_is_divided_out() -> None:
    n = 10000
    t = np.arange(n) / FS
    u = random_input(n, FS, 10.0, 21)
    model = TransferFunctionModel((5.0,), (1.0, 5.0))
    y = model.simulate(t, u)
    filt = lowpass(3.0, FS, order=4)
    omega = log_grid(0.5, 12.0)
    fr_filt = composite(u, filt.apply(y), FS, omega, [20.0, 40.0])
    corrected = filtered(fr_filt, filt, applied_to="output")
    ratio = corrected.H / model.evaluate(omega)
    raw = fr_filt.H / model.evaluate(omega)
    assert np.abs(np.degrees(np.angle(raw))).max() > 30.0  # the filter's lag is large ...
    assert np.abs(np.degrees(np.angle(ratio))).max() < 1.5  # ... and it is gone
    assert np.abs(20 * np.log10(np.abs(ratio))).max() < 0.1


def test_resample_to_a_higher_and_a_lower_rate() -> None:
    t10 = np.arange(0, 20, 0.1)
    x10 = np.sin(2 * np.pi * 0.5 * t10)
    t50 = np.arange(0, 19.9, 0.02)
    np.testing.assert_allclose(resample_to(t10, x10, t50), np.sin(np.pi * t50), atol=2e-3)
    # down from 100 Hz to 10 Hz: a 0.5 Hz sine passes, a 20 Hz one (would alias) is removed
    t100 = np.arange(0, 20, 0.01)
    x100 = np.sin(np.pi * t100) + 0.5 * np.sin(2 * np.pi * 20 * t100)
    t_new = np.arange(2, 18, 0.1)
    np.testing.assert_allclose(resample_to(t100, x100, t_new), np.sin(np.pi * t_new), atol=5e-3)
    with pytest.raises(DataError) as e:
        resample_to(t10, x10, np.array([25.0]))
    assert e.value.key == "new_time_s"


def test_time_offset_from_the_phase_slope() -> None:
    n = 15000
    t = np.arange(n) / FS
    u = random_input(n, FS, 10.0, 22)
    model = TransferFunctionModel((4.0,), (1.0, 1.6, 4.0))
    y = model.simulate(t, u)
    y_late = np.interp(t - 0.033, t, y, left=0.0)  # an unremoved 33 ms skew
    omega = log_grid(0.5, 15.0)
    fr = composite(u, y_late, FS, omega)
    tau = estimate_time_offset(fr, model_response(model, omega), (1.0, 10.0))
    assert tau == pytest.approx(0.033, abs=1.5e-3)
