"""How long `fqcheck validate` takes: wall and CPU time per run, against Python itself.

    python benchmarks/validate_speed.py [--runs 5] [--spec specs/717_column.yaml]

Each command runs in a fresh interpreter (as a user types it); CPU time is the child's
user + system time (resource.getrusage), which a shared machine inflates less than the
wall time.  Baselines in the same process: `python -c pass` (interpreter start) and
`python -c "import yaml, pydantic, numpy"` (what any spec reading needs).
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed(cmd: list[str]) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--spec", default="specs/717_column.yaml")
    args = ap.parse_args()
    cmds = {
        "python -c pass": [sys.executable, "-c", "pass"],
        "import yaml, pydantic, numpy": [sys.executable, "-c", "import yaml, pydantic, numpy"],
        f"fqcheck validate {args.spec}": [sys.executable, "-m", "fqcheck.cli", "validate",
                                          args.spec],
    }
    rows = {}
    for name, cmd in cmds.items():
        runs = [timed(cmd) for _ in range(args.runs)]
        rows[name] = ([w for w, _ in runs], [c for _, c in runs])
    base_cpu = statistics.median(rows["python -c pass"][1])
    print(f"{'command':44s} {'wall s (runs)':>34s} {'CPU s median':>13s} {'x start':>8s}")
    for name, (walls, cpus) in rows.items():
        cpu = statistics.median(cpus)
        print(f"{name:44s} {' '.join(f'{w:.2f}' for w in walls):>34s} {cpu:13.3f} "
              f"{cpu / base_cpu:8.1f}")


if __name__ == "__main__":
    main()
