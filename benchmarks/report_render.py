"""Render time of the report stage for a synthetic campaign (not a timed test).

    python benchmarks/report_render.py [n_conditions]   # 3 fits per condition

Prints CPU and wall seconds of results.json, HTML (figures) and PDF.
"""

from __future__ import annotations

import itertools
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "report"))

from synthetic import make_results

from fqcheck.report.html import render_html
from fqcheck.report.json_out import dumps_results
from fqcheck.report.pdf import render_pdf


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 4
    results = make_results(n_conditions=n)
    render_pdf(render_html(make_results(n_conditions=1)))  # warm-up: fonts, imports
    stamps = [(time.process_time(), time.perf_counter())]
    dumps_results(results)
    stamps.append((time.process_time(), time.perf_counter()))
    html = render_html(results)
    stamps.append((time.process_time(), time.perf_counter()))
    pdf = render_pdf(html)
    stamps.append((time.process_time(), time.perf_counter()))
    for name, (a, b) in zip(("json", "html", "pdf"), itertools.pairwise(stamps), strict=True):
        print(f"{name:5s} cpu {b[0] - a[0]:6.2f} s  wall {b[1] - a[1]:6.2f} s")
    cpu, wall = stamps[-1][0] - stamps[0][0], stamps[-1][1] - stamps[0][1]
    print(f"total cpu {cpu:.2f} s, wall {wall:.2f} s: {len(results.fits)} fits, "
          f"{len(results.comparisons)} comparisons, {len(pdf) / 1e6:.2f} MB PDF")


if __name__ == "__main__":
    main()
