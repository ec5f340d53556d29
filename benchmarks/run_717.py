"""Wall time and peak memory of the main job, ``fqcheck run specs/717_column.yaml``.

Prints the time of each stage (import, load, identification, fitting, criteria and
comparisons, rendering) and, as the baseline measured in the same process, the
bare import time of scipy, matplotlib and weasyprint (the product goal: the whole
run within 3x that baseline). Peak memory is the process's maximum resident set
size (goal: under 400 MB).

    python benchmarks/run_717.py [SPEC]
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def bare_import_s() -> float:
    """Import time of scipy.signal/optimize, matplotlib.pyplot and weasyprint in a fresh
    interpreter (best of three)."""
    code = "import scipy.signal, scipy.optimize, matplotlib; matplotlib.use('Agg'); " \
           "import matplotlib.pyplot, weasyprint"
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    spec_path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "specs" / "717_column.yaml"
    baseline = bare_import_s()
    t0 = time.perf_counter()
    from fqcheck import pipeline
    from fqcheck.report import write_report

    t_import = time.perf_counter() - t0
    stages: dict[str, float] = {}

    def timed(name: str, fn, *args):  # type: ignore[no-untyped-def]
        t = time.perf_counter()
        out = fn(*args)
        stages[name] = time.perf_counter() - t
        return out

    spec = timed("load spec", pipeline.load, spec_path)
    c = pipeline._Campaign(spec, {}, {}, {}, {}, {}, [])
    inputs = timed("read data", pipeline._load_datasets, c)
    timed("phugoid", pipeline._identify_phugoids, c)
    timed("identification", pipeline._identify_responses, c)
    timed("fitting", pipeline._fit_all, c)
    timed("data-quality findings", pipeline._quality_findings, c)
    checks = timed("criteria", pipeline._check_all, c)
    comparisons = timed("comparisons", pipeline._compare_all, c)
    results = pipeline._results(c, inputs, checks, comparisons)
    with tempfile.TemporaryDirectory() as out:
        timed("rendering", write_report, results, Path(out))
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

    total = t_import + sum(stages.values())
    print(f"fqcheck run {spec_path.name}: {len(results.responses)} responses, "
          f"{len(results.fits)} fits, {len(results.checks)} checks, "
          f"{len(results.comparisons)} comparisons")
    print(f"{'stage':34s} {'s':>8s}")
    print(f"{'import fqcheck':34s} {t_import:8.2f}")
    for name, s in stages.items():
        print(f"{name:34s} {s:8.2f}")
    print(f"{'total':34s} {total:8.2f}")
    print(f"baseline: bare import of scipy, matplotlib, weasyprint {baseline:.2f} s; "
          f"total / baseline = {total / baseline:.2f} (goal <= 3)")
    print(f"peak memory {peak_mb:.0f} MB (goal < 400 MB)")


if __name__ == "__main__":
    main()
