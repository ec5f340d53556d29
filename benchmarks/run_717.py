"""Wall time, CPU time and peak memory of the main job, ``fqcheck run specs/717_column.yaml``.

Prints the wall and CPU seconds of each stage (import, load, identification, fitting,
criteria and comparisons, results.json, and the report: figures drawn in forked
processes while this one lays out the PDF) and, as the baseline
measured in the same process, the bare import time of scipy, matplotlib and
weasyprint (the product goal: the whole run within 3x that baseline). CPU seconds
include the forked figure processes (``os.times`` children). Peak memory is the
process's maximum resident set size (goal: under 400 MB).

It also prints two floors, to say how far the goal is from what this machine allows:

* the PDF renderer on the same HTML with every figure replaced by an empty box of
  its size (the text layout alone: WeasyPrint's share that no figure work removes);
* the wall time if every CPU second after the import ran perfectly in parallel on the
  usable cores: import + CPU(after import) / cores.

    python benchmarks/run_717.py [SPEC]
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
    spec_path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "specs" / "717_column.yaml"
    baseline = bare_import_s()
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
