"""Cost against size: a programme of test points, a warm re-run, and long records.

Run: ``python benchmarks/scale.py`` (about 10 min on 2 cores; ``--points 20`` for a quick
look; ``--skip-long`` without the long-record part).

1. **Throughput.** A programme of ``--points`` test points (default 100) in ``--campaigns``
   campaigns (default 10): each test point a piloted sweep of the 717 column flown by the
   example generator's pilot (``examples/sweepgen``: pilot, feel system, sensors), its
   frequency response, an Eq. 6 LOES fit and a MUAD check. ``fqcheck run DIR --jobs 1``
   against ``--jobs 2``, both cold (no cache): the ratio of throughputs (goal >= 1.7 on
   two cores).
2. **Warm re-run.** After ``--jobs 2`` with the cache, one fit range is edited in one
   campaign and the programme is run again: the other campaigns are up to date, the
   edited one reads its other fits from the cache. Warm / cold wall time (goal <= 0.4).
3. **Long records.** One record at 200 Hz from 2 minutes to 2 hours (a repeated sweep
   through a second-order system with sensor noise), identified by ``freqresp.identify``
   with its default windows and band, each size in a fresh process: wall time and peak
   resident memory (goal: under 2 GB at 2 hours, growing no faster than linearly).

The machine is shared; the throughput figure is a ratio of runs made one after the other
in this process's children.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml
from scipy import signal

ROOT = Path(__file__).resolve().parents[1]
for _p in (ROOT, ROOT / "examples"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

from sweepgen.constants import INTERNAL_HZ  # noqa: E402
from sweepgen.models import FeelSystem  # noqa: E402
from sweepgen.pilot import Sweep, SweepPlan, Trim, lowpass_noise, render_timeline  # noqa: E402
from sweepgen.sensors import Sensor, measure  # noqa: E402

FS_HZ = 50
PLAN = SweepPlan(omega_end=38.0, top_cycles=6, amp_low=3.75, amp_mid=12.5, amp_high=20.0)


def fly_column(path: Path, seed: int) -> None:
    """One test point: a sweep of a column whose frequency and damping vary a little."""
    rng = np.random.default_rng(seed)
    feel = FeelSystem(static_gain_in_per_lb=0.1, omega=float(rng.uniform(18, 22)),
                      zeta=float(rng.uniform(0.38, 0.45)), delay_s=0.004)
    t, force, events = render_timeline((Trim(3.0), Sweep(PLAN, "sweep"), Trim(3.0)), rng)
    force = force + lowpass_noise(rng, len(t), 0.25, 12.0)
    m = feel.model()
    b, a, _ = signal.cont2discrete((m.num, m.den), 1.0 / INTERNAL_HZ, method="foh")
    n = round(m.delay_s * INTERNAL_HZ)
    col = signal.lfilter(np.ravel(b), np.ravel(a), np.concatenate([np.zeros(n), force[:-n]]))
    step = INTERNAL_HZ // FS_HZ
    cols = [t[::step], measure(force, Sensor(0.15, 0.05), rng, step),
            measure(col, Sensor(0.004, 0.002), rng, step)]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header="time,col_force,col_pos",
               comments="", fmt="%.6g")
    del events


def make_programme(root: Path, points: int, campaigns: int) -> Path:
    """``campaigns`` specs sharing ``points`` test points, under ``root/specs``."""
    (root / "data").mkdir(parents=True)
    (root / "specs").mkdir()
    per = math.ceil(points / campaigns)
    k = 0
    for c in range(campaigns):
        doc: dict[str, object] = {"fqcheck": 1, "title": f"column test points, batch {c + 1}",
                                  "datasets": {}, "responses": {}, "fits": {}, "checks": []}
        for _ in range(per):
            if k >= points:
                break
            name = f"tp{k:03d}"
            fly_column(root / "data" / f"{name}.csv", seed=1000 + k)
            doc["datasets"][name] = {  # type: ignore[index]
                "file": f"../data/{name}.csv", "time": "time",
                "channels": {"Fcc": {"column": "col_force", "units": "lb"},
                             "dcc": {"column": "col_pos", "units": "in"}}}
            doc["responses"][name] = {"dataset": name, "input": "Fcc",  # type: ignore[index]
                                      "output": "dcc"}
            doc["fits"][name] = {"response": name, "form": "second_order",  # type: ignore[index]
                                 "range": [0.3, 30]}
            doc["checks"].append({"criterion": "muad", "fit": name})  # type: ignore[attr-defined]
            k += 1
        (root / "specs" / f"batch{c + 1:02d}.yaml").write_text(yaml.safe_dump(doc,
                                                                               sort_keys=False))
    return root / "specs"


def fqcheck_run(specs: Path, out: Path, *extra: str) -> float:
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "fqcheck.cli", "run", str(specs), "--out",
                        str(out), *extra], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise SystemExit(f"fqcheck run failed ({r.returncode}): {r.stderr}")
    return time.perf_counter() - t0


LONG_SCRIPT = """
import json, resource, sys, time
import numpy as np
from scipy import signal
from fqcheck import freqresp
from fqcheck.data.timehistory import Channel, TimeHistory
minutes = float(sys.argv[1]); fs = 200.0
n = int(minutes * 60 * fs)
t = np.arange(n) / fs
period = 120.0
tt = np.mod(t, period)
u = np.sin(0.3 * period / np.log(60) * (np.exp(tt / period * np.log(60)) - 1))
b, a, _ = signal.cont2discrete(([400.0], [1.0, 16.0, 400.0]), 1 / fs, method="foh")
y = signal.lfilter(np.ravel(b), np.ravel(a), u)
rng = np.random.default_rng(1)
y = y + rng.normal(0, 0.01, n)
h = TimeHistory("long", t, fs, {"u": Channel("u", u), "y": Channel("y", y)})
del t, u, y, tt
t0 = time.perf_counter()
fr = freqresp.identify(h, "u", "y")
wall = time.perf_counter() - t0
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
print(json.dumps({"minutes": minutes, "samples": n, "wall_s": wall, "peak_mb": peak,
                  "points": int(fr.omega.size), "windows_s": fr.method["windows_s"]}))
"""


def long_records(sizes_min: list[float]) -> list[dict[str, float]]:
    out = []
    for m in sizes_min:
        r = subprocess.run([sys.executable, "-c", LONG_SCRIPT, str(m)], capture_output=True,
                           text=True, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
        if r.returncode:
            raise SystemExit(r.stderr)
        out.append(json.loads(r.stdout.strip().splitlines()[-1]))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=100)
    ap.add_argument("--campaigns", type=int, default=10)
    ap.add_argument("--skip-long", action="store_true")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="fqcheck-scale-"))
    try:
        t0 = time.perf_counter()
        specs = make_programme(work, args.points, args.campaigns)
        print(f"programme: {args.points} test points in {args.campaigns} campaigns "
              f"(generated in {time.perf_counter() - t0:.0f} s)")
        serial = fqcheck_run(specs, work / "serial", "--jobs", "1", "--no-cache")
        pool = fqcheck_run(specs, work / "pool", "--jobs", "2", "--no-cache")
        print(f"1. throughput: serial {serial:.1f} s, --jobs 2 {pool:.1f} s: "
              f"{serial / pool:.2f}x (goal >= 1.7)")
        cache = work / "cache"
        cold = fqcheck_run(specs, work / "cached", "--jobs", "2", "--cache", str(cache))
        first = sorted(specs.glob("*.yaml"))[0]
        doc = yaml.safe_load(first.read_text())
        fid = next(iter(doc["fits"]))
        doc["fits"][fid]["range"] = [0.4, 30]  # the one-line edit
        first.write_text(yaml.safe_dump(doc, sort_keys=False))
        warm = fqcheck_run(specs, work / "cached", "--jobs", "2", "--cache", str(cache))
        index = json.loads((work / "cached" / "index.json").read_text())
        rerun = [c for c in index["campaigns"] if not c["up_to_date"]]
        hits = sum(c["cache_hits"] for c in rerun)
        misses = sum(c["cache_misses"] for c in rerun)
        print(f"2. warm re-run after a fit-range edit: cold {cold:.1f} s, warm {warm:.1f} s: "
              f"{warm / cold:.2f}x (goal <= 0.4); {len(rerun)} campaign re-run, cache "
              f"{hits} hits / {misses} misses in it")
        if not args.skip_long:
            rows = long_records([2, 8, 30, 120])
            print("3. one record at 200 Hz, freqresp.identify with its defaults:")
            print(f"   {'minutes':>8s} {'samples':>9s} {'wall s':>8s} {'s/min':>7s} "
                  f"{'peak MB':>8s} {'points':>6s}  windows s")
            for r in rows:
                print(f"   {r['minutes']:8.0f} {r['samples']:9d} {r['wall_s']:8.2f} "
                      f"{r['wall_s'] / r['minutes']:7.3f} {r['peak_mb']:8.0f} "
                      f"{r['points']:6d}  {r['windows_s']}")
            big = rows[-1]
            print(f"   2 h: {big['peak_mb']:.0f} MB peak (goal < 2048); time per minute of "
                  f"record {rows[0]['wall_s'] / rows[0]['minutes']:.3f} s at 2 min, "
                  f"{big['wall_s'] / big['minutes']:.3f} s at 2 h")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
