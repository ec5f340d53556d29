"""Wall time, CPU time and peak memory of the main job, ``fqcheck run specs/717_column.yaml``.

First, side by side in fresh interpreters (``--runs N``, default 3): the bare import of
scipy, matplotlib and weasyprint (the baseline: best of three), the whole ``fqcheck run``
(all three formats) and ``fqcheck run --format json`` (the numbers only), each as wall
seconds and CPU seconds (the child's user + system, with the figure processes it forked),
their ratios to the baseline (goals: whole run <= 3x, json <= 1.5x) and the run's peak
resident memory (goal < 400 MB). On a machine shared with other work the wall ratio
is noisy; the CPU ratio is what the run itself costs.

Then, in this process, the wall and CPU seconds of each stage (import, load,
identification, fitting, criteria and comparisons, results.json, and the report: figures
drawn in forked processes while this one lays out the PDF) and, as the baseline
measured in the same process, the bare import time of scipy, matplotlib and
weasyprint (the product goal: the whole run within 3x that baseline). CPU seconds
include the forked figure processes (``os.times`` children). Peak memory is the
process's maximum resident set size (goal: under 400 MB).

It also prints two floors, to say how far the goal is from what this machine allows:

* the PDF renderer on the same HTML with every figure replaced by an empty box of
  its size (the text layout alone: WeasyPrint's share that no figure work removes);
* the wall time if every CPU second after the import ran perfectly in parallel on the
  usable cores: import + CPU(after import) / cores.

    python benchmarks/run_717.py [SPEC] [--runs N]
"""

from __future__ import annotations

import base64
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


BARE_IMPORT = ("import scipy.signal, scipy.optimize, matplotlib; matplotlib.use('Agg'); "
               "import matplotlib.pyplot, weasyprint")


def child(args: list[str]) -> tuple[float, float, float]:
    """(wall s, CPU s, peak RSS MB) of one fresh interpreter running ``args``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, *args], check=False, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, after.ru_maxrss / 1024.0


def bare_import_s() -> tuple[float, float]:
    """(wall, CPU) of importing scipy.signal/optimize, matplotlib.pyplot and weasyprint in
    a fresh interpreter, best of three."""
    runs = [child(["-c", BARE_IMPORT])[:2] for _ in range(3)]
    return min(w for w, _ in runs), min(c for _, c in runs)


def side_by_side(spec_path: Path, runs: int) -> None:
    """The whole run and the json-only run against the bare import, ``runs`` times."""
    code = "import sys; from fqcheck.cli import main; sys.exit(main(sys.argv[1:]))"
    print(f"side by side, fresh interpreters, {runs} runs (machine shared: wall is noisy, "
          "CPU is the run's own cost)")
    print(f"{'run':>4s} {'baseline s':>10s} {'whole run s':>11s} {'ratio':>6s} "
          f"{'CPU ratio':>9s} {'json s':>7s} {'ratio':>6s} {'CPU ratio':>9s} {'peak MB':>8s}")
    for k in range(runs):
        base_wall, base_cpu = bare_import_s()
        with tempfile.TemporaryDirectory() as tmp:
            # --no-cache: every run computes every stage (the stage cache would make the
            # second and later runs read the responses and fits)
            wall, cpu, peak = child(["-c", code, "run", str(spec_path), "--quiet", "--no-cache",
                                     "--out", str(Path(tmp, "all"))])
            j_wall, j_cpu, _ = child(["-c", code, "run", str(spec_path), "--quiet", "--no-cache",
                                      "--format", "json", "--out", str(Path(tmp, "json"))])
        print(f"{k + 1:4d} {base_wall:10.2f} {wall:11.2f} {wall / base_wall:6.2f} "
              f"{cpu / base_cpu:9.2f} {j_wall:7.2f} {j_wall / base_wall:6.2f} "
              f"{j_cpu / base_cpu:9.2f} {peak:8.0f}")
    print("goals: whole run <= 3x the bare import, --format json <= 1.5x, peak < 400 MB\n")


def cpu_s() -> float:
    """CPU seconds of this process and of the children it has waited for."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


_IMG = re.compile(r'<img src="data:image/svg\+xml;base64,([A-Za-z0-9+/=]+)"[^>]*>')


def without_figures(html: str) -> str:
    """The report HTML with each SVG figure replaced by an empty box of its size."""
    def box(m: re.Match[str]) -> str:
        svg = base64.b64decode(m.group(1)).decode("utf-8")
        w = re.search(r'width="([\d.]+)pt"', svg)
        h = re.search(r'height="([\d.]+)pt"', svg)
        assert w is not None and h is not None
        return f'<div style="width:{w.group(1)}pt;height:{h.group(1)}pt"></div>'
    return _IMG.sub(box, html)


def main() -> None:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    runs = 3
    if "--runs" in sys.argv:
        runs = int(sys.argv[sys.argv.index("--runs") + 1])
        args = [a for a in args if a != str(runs)]
    spec_path = Path(args[0]) if args else ROOT / "specs" / "717_column.yaml"
    if runs:
        side_by_side(spec_path, runs)
    baseline, _ = bare_import_s()
    c0, t0 = cpu_s(), time.perf_counter()
    from fqcheck import pipeline
    from fqcheck.report.json_out import dumps_results
    from fqcheck.report.pdf import render_pdf
    from fqcheck.report.writer import render_documents

    t_import, c_import = time.perf_counter() - t0, cpu_s() - c0
    stages: dict[str, tuple[float, float]] = {}

    def timed(name: str, fn, *args):  # type: ignore[no-untyped-def]
        c, t = cpu_s(), time.perf_counter()
        out = fn(*args)
        stages[name] = (time.perf_counter() - t, cpu_s() - c)
        return out

    spec = timed("load spec", pipeline.load, spec_path)
    data = timed("read data", pipeline.datasets.load, spec)
    phugoids = timed("phugoid", pipeline.datasets.identify_phugoids, spec, data)
    frs = timed("identification", pipeline.responses.identify, spec, data)
    fitted = timed("fitting", pipeline.fits.fit, spec, frs, phugoids)
    findings = timed("data-quality findings", pipeline.responses.quality_findings, spec, data,
                     frs)
    checks = timed("criteria", pipeline.checks.check_all, spec, frs, fitted)
    timing, timing_findings = timed("timing checks", pipeline.timing.check_timing, spec, data)
    comparisons = timed("comparisons", pipeline.comparisons.compare_all, spec, frs, fitted,
                        checks)
    results = pipeline.campaign.freeze(spec, data, frs, fitted, findings + timing_findings,
                                       timing, checks, comparisons)
    timed("render: results.json", dumps_results, results)
    html, _ = timed("render: figures, HTML and PDF", render_documents, results)
    with tempfile.TemporaryDirectory() as out:
        Path(out, "report.html").write_text(html, "utf-8")  # the write itself, for honesty
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

    text_only = without_figures(html)
    t = time.perf_counter()
    render_pdf(text_only)
    t_text = time.perf_counter() - t

    total = t_import + sum(w for w, _ in stages.values())
    cpu_after = sum(cp for _, cp in stages.values())
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    floor = t_import + cpu_after / cores
    print(f"fqcheck run {spec_path.name}: {len(results.responses)} responses, "
          f"{len(results.fits)} fits, {len(results.checks)} checks, "
          f"{len(results.comparisons)} comparisons")
    print(f"{'stage':34s} {'wall s':>8s} {'CPU s':>8s}")
    print(f"{'import fqcheck':34s} {t_import:8.2f} {c_import:8.2f}")
    for name, (w, cp) in stages.items():
        print(f"{name:34s} {w:8.2f} {cp:8.2f}")
    print(f"{'total':34s} {total:8.2f} {c_import + cpu_after:8.2f}")
    print(f"baseline: bare import of scipy, matplotlib, weasyprint {baseline:.2f} s; "
          f"total / baseline = {total / baseline:.2f} (goal <= 3)")
    print(f"floor 1: PDF of the same HTML without its figures {t_text:.2f} s "
          f"= {t_text / baseline:.2f} x baseline")
    print(f"floor 2: import + CPU after import / {cores} cores = {floor:.2f} s "
          f"= {floor / baseline:.2f} x baseline")
    print(f"peak memory {peak_mb:.0f} MB (goal < 400 MB)")


if __name__ == "__main__":
    main()
