"""A small piloted-sweep-like CSV for reliability tests (independent of ``examples/``).

A linear chirp force (0.05 -> 5 Hz) drives a known second-order feel system,

    pos(s) / force(s) = K w^2 / (s^2 + 2 zeta w s + w^2),  K = 0.1 in/lb, w = 20 rad/s, zeta = 0.4,

simulated exactly (``scipy.signal.lsim``), with a little seeded noise on ``pos``.  The
corruption helpers turn the good table into the bad files the corpus needs.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from scipy import signal

GAIN_IN_PER_LB = 0.1
OMEGA_RAD_S = 20.0
ZETA = 0.4


def sweep_table(rate_hz: float = 50.0, duration_s: float = 60.0, seed: int = 0,
                noise: float = 1e-3) -> dict[str, np.ndarray]:
    """{time, force, pos}: the chirp through the feel system, ``rate_hz`` samples/s."""
    n = round(duration_s * rate_hz) + 1
    t = np.arange(n) / rate_hz
    f0, f1 = 0.05, 5.0
    force = 10.0 * np.sin(2 * np.pi * (f0 * t + 0.5 * (f1 - f0) / duration_s * t**2))
    w = OMEGA_RAD_S
    sys = signal.lti([GAIN_IN_PER_LB * w**2], [1.0, 2 * ZETA * w, w**2])
    _, pos, _ = signal.lsim(sys, force, t)
    pos = pos + np.random.default_rng(seed).normal(0.0, noise, n)
    return {"time": t, "force": force, "pos": np.asarray(pos)}


def _rows(table: Mapping[str, np.ndarray]) -> list[list[str]]:
    cols = list(table)
    n = len(table[cols[0]])
    return [[repr(float(table[c][i])) for c in cols] for i in range(n)]


def corrupted_csv(recipe: Mapping[str, Any] | None = None) -> str:
    """CSV text of ``sweep_table`` after the corruptions named in ``recipe``.

    Keys (all optional): ``rate_hz``, ``duration_s``; ``drop_column``: name;
    ``rename_column``: [old, new]; ``set``: [{column, t, value (a string written verbatim)}];
    ``delete_rows``: [t0, t1] (a dropout); ``swap_rows_at``: t (time goes back);
    ``repeat_row_at``: t (a duplicated stamp); ``truncate_row_at``: t (a ragged row);
    ``header_only``: true; ``jitter``: relative std of the time stamps;
    ``replace_with_noise``: column (white noise unrelated to the input, same rms);
    ``long_field``: {column, t, chars} (a cell of ``chars`` digits, e.g. over the csv
    module's 128 KiB field limit).
    """
    r = dict(recipe or {})
    table = sweep_table(r.get("rate_hz", 50.0), r.get("duration_s", 60.0))
    if "jitter" in r:
        t = table["time"]
        dt = 1.0 / r.get("rate_hz", 50.0)
        table["time"] = t + np.random.default_rng(1).normal(0, r["jitter"] * dt, t.size)
    if "replace_with_noise" in r:
        col = r["replace_with_noise"]
        x = table[col]
        table[col] = np.random.default_rng(2).normal(0.0, float(np.std(x)), x.size)
    if "rename_column" in r:
        old, new = r["rename_column"]
        table = {(new if k == old else k): v for k, v in table.items()}
    if "drop_column" in r:
        table.pop(r["drop_column"])
    cols = list(table)
    rows = _rows(table)
    t = table["time"] if "time" in table else np.arange(len(rows)) / 50.0

    def index(time_s: float) -> int:
        return int(np.argmin(np.abs(t - time_s)))

    for s in r.get("set", ()):
        rows[index(s["t"])][cols.index(s["column"])] = str(s["value"])
    if "long_field" in r:
        lf = r["long_field"]
        rows[index(lf["t"])][cols.index(lf["column"])] = "1" * int(lf["chars"])
    if "truncate_row_at" in r:
        rows[index(r["truncate_row_at"])] = rows[index(r["truncate_row_at"])][:-1]
    if "swap_rows_at" in r and len(rows) >= 2:
        i = min(index(r["swap_rows_at"]), len(rows) - 2)
        rows[i], rows[i + 1] = rows[i + 1], rows[i]
    if "repeat_row_at" in r:
        i = index(r["repeat_row_at"])
        rows.insert(i + 1, list(rows[i]))
    if "delete_rows" in r:
        a, b = index(r["delete_rows"][0]), index(r["delete_rows"][1])
        del rows[a:b]
    if r.get("header_only"):
        rows = []
    return "\n".join([",".join(cols)] + [",".join(row) for row in rows]) + "\n"


def write_csv(path: Path, recipe: Mapping[str, Any] | None = None) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(corrupted_csv(recipe))
    return path
