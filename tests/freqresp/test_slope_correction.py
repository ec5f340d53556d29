"""The taper-slope correction of windowed H1 on sweeps (``composite(..., slope_correction)``).

A tapered window of a system with memory is not the system applied to the tapered input:
w (g * u) = g * (w u) + (s g) * (w' u) + ..., so Y_w = G X_w + j G' X_w' + ... A sweep puts
each frequency at one time; where that is on the taper's slope (the top of the band sits at
the end of every sweep, where every window's taper falls) H1 reads G + j G' <X_w' X_w*> /
<|X_w|^2>: a phase error d ln|G|/d omega x w'/w and a gain error (group delay) x w'/w. The
correction regresses Y_w on X_w and X_w' per frequency (the output conditioned on the
slope-tapered input). Truth: the analytic response of the simulated system.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from fqcheck.errors import DataError
from fqcheck.freqresp import composite, log_grid, spectra
from fqcheck.freqresp.conditioning import slope_corrected
from tests.freqresp.freqresp_signals import sweep

FS = 50.0
DELAY_SAMPLES = 10  # 0.2 s


def _system(omega: np.ndarray) -> np.ndarray:
    s = 1j * omega
    return np.asarray(2.0 * (s + 0.7) / (s * s + 1.65 * s + 2.25) * np.exp(-0.2 * s))


def _record() -> tuple[np.ndarray, np.ndarray]:
    """Two noise-free 100 s exponential sweeps 0.3-12 rad/s, each ending at its segment's end."""
    u1 = sweep(100.0, FS, 0.3, 12.0)
    u = np.concatenate([u1, u1[::-1] * 0.0, u1])  # sweep, rest, sweep (rest is quiet)
    t = np.arange(len(u)) / FS
    ud = np.concatenate([np.zeros(DELAY_SAMPLES), u[:-DELAY_SAMPLES]])
    _, y, _ = signal.lsim(([2.0, 1.4], [1.0, 1.65, 2.25]), ud, t)
    return u, np.asarray(y)


def test_slope_correction_removes_the_sweep_bias_at_the_top_of_the_band():
    u, y = _record()
    n = round(100.0 * FS)
    segs = [(0, n), (2 * n, 3 * n)]
    omega = log_grid(3.0, 10.0)  # the last seconds of each sweep (below: resolution bias)
    truth = _system(omega)
    errs = {}
    for corr in (False, True):
        fr = composite(u, y, FS, omega, [7.0, 14.0, 28.0], segments=segs, slope_correction=corr)
        r = fr.H / truth
        errs[corr] = (np.max(np.abs(20 * np.log10(np.abs(r)))),
                      np.max(np.abs(np.degrees(np.angle(r)))))
        assert fr.method["slope_correction"] is corr
    # uncorrected: the mechanism's size (several deg and tenths of a dB)
    assert errs[False][1] > 2.0 and errs[False][0] > 0.3
    # corrected: several times smaller
    assert errs[True][1] < 0.5 and errs[True][0] < 0.06
    assert errs[True][1] < errs[False][1] / 4 and errs[True][0] < errs[False][0] / 5


def test_slope_channels_are_the_input_under_the_tapers_derivatives():
    """spectra(..., slope_of=0) appends channel 0 tapered by dw/dt and d^2w/dt^2. For a
    stationary random input the first is uncorrelated with the input on average
    (int w w' = 0) and the second measures the Hann kernel's second moment:
    -<X_w'' conj(X_w)> / <|X_w|^2> = int w'^2 / int w^2 = 4 pi^2 / (3 T^2)."""
    rng = np.random.default_rng(3)
    u = rng.standard_normal(60000)
    omega = log_grid(0.5, 20.0)
    sp = spectra([u, u], FS, omega, 20.0, slope_of=0)
    assert sp.G.shape[:2] == (4, 4)
    ratio = np.abs(sp.G[0, 2]) / np.sqrt(sp.G[0, 0].real * sp.G[2, 2].real)
    assert np.median(ratio) < 0.25
    np.testing.assert_allclose(sp.G[:2, :2], spectra([u, u], FS, omega, 20.0).G, rtol=1e-12)
    m2 = slope_corrected([sp])[0].taper_second_moment
    assert m2 is not None
    assert np.median(m2) == pytest.approx(4 * np.pi**2 / (3 * 20.0**2), rel=0.1)
    with pytest.raises(DataError, match="slope_of"):
        spectra([u, u], FS, omega, 20.0, slope_of=5)
