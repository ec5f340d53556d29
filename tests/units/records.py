"""Two records of one aircraft for the units tests (independent of ``examples/``).

A pilot-like force sweep (four logarithmic sweeps 0.03-2 Hz, 100 s each, at 50 Hz) drives

    q(s) / F(s) = 0.9 (s + 0.8) / (s^2 + 2 0.55 2.2 s + 2.2^2)  deg/s per lbf,

simulated exactly (``scipy.signal.lsim``) with a little seeded sensor noise on q.  The
record can be written with q in deg/s or in rad/s (the same motion, another unit), and
the force in lbf or N.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy import signal

NUM = (0.9, 0.9 * 0.8)
DEN = (1.0, 2 * 0.55 * 2.2, 2.2**2)
RATE_HZ = 50.0
SWEEP_S = 100.0
GAP_S = 5.0
N_SWEEPS = 4


def sweep_record(seed: int, gap_s: float = GAP_S) -> dict[str, np.ndarray]:
    """{time, force_lbf, q_deg_s}: the sweeps with ``gap_s`` of rest before, between and
    after them, q with noise."""
    t_sweep = np.arange(round(SWEEP_S * RATE_HZ)) / RATE_HZ
    f0, f1 = 0.03, 2.0
    sweep = 10.0 * signal.chirp(t_sweep, f0, SWEEP_S, f1, method="logarithmic", phi=-90)
    rest = np.zeros(round(gap_s * RATE_HZ))
    force = np.concatenate([rest, *([sweep, rest] * N_SWEEPS)])
    t = np.arange(force.size) / RATE_HZ
    _, q, _ = signal.lsim(signal.lti(NUM, DEN), force, t)
    q = np.asarray(q) + np.random.default_rng(seed).normal(0.0, 0.01, t.size)
    return {"time": t, "force_lbf": force, "q_deg_s": q}


def segments(gap_s: float = GAP_S) -> list[list[float]]:
    """[t0, t1] of every sweep, s."""
    return [[gap_s + k * (gap_s + SWEEP_S), (k + 1) * (gap_s + SWEEP_S) - 0.02]
            for k in range(N_SWEEPS)]


SEGMENTS = segments()


def write_record(path: Path, seed: int, q_units: str = "deg/s", force_units: str = "lbf") -> Path:
    """The record as CSV with q in ``q_units`` (deg/s or rad/s), force in lbf or N."""
    r = sweep_record(seed)
    q = r["q_deg_s"] * (np.pi / 180.0 if q_units == "rad/s" else 1.0)
    force = r["force_lbf"] * (4.4482216152605 if force_units == "N" else 1.0)
    rows = ["time,force,q"] + [f"{a:.17g},{b:.17g},{c:.17g}" for a, b, c in zip(r["time"], force, q,
                                                                         strict=True)]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(rows) + "\n")
    return path
