"""Render time of the report stage (not a timed test).

    python benchmarks/report_render.py [N_CONDITIONS | SPEC.yaml] [--repeat R]

A number: the synthetic campaign of tests/report (3 fits per condition; default 4).
A spec: that campaign run through the pipeline first (e.g. specs/717_column.yaml).
Prints, best of R renders, the CPU seconds (this process and the figure processes it
forked) and wall seconds of results.json, HTML (figures) and PDF one after the other,
then of ``render_documents`` (figures drawn while the PDF is laid out: what a run does)
with its ratio to the plain HTML + PDF in the same process, the figure and page count,
and the SVG node count that the PDF renderer walks. ``FQCHECK_JOBS=1`` draws the
figures serially.
"""

from __future__ import annotations

import base64
import io
import os
import re
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "report"))

import pypdf
from synthetic import make_results

from fqcheck.report.html import render_html
from fqcheck.report.json_out import dumps_results
from fqcheck.report.pdf import render_pdf
from fqcheck.report.results import Results
from fqcheck.report.writer import render_documents


def _clock() -> tuple[float, float]:
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system, time.perf_counter()


def _results(arg: str) -> Results:
    if arg.endswith((".yaml", ".yml")):
        from fqcheck import pipeline

        return pipeline.run(pipeline.load(Path(arg)))
    return make_results(n_conditions=int(arg))


def _svg_nodes(html: str) -> int:
    srcs = re.findall(r"data:image/svg\+xml;base64,([A-Za-z0-9+/=]+)", html)
    return sum(sum(1 for _ in ET.fromstring(base64.b64decode(s)).iter()) for s in srcs)


def main() -> None:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    repeat = 3
    if "--repeat" in sys.argv:
        repeat = int(sys.argv[sys.argv.index("--repeat") + 1])
        args = [a for a in args if a != str(repeat)]
    results = _results(args[0] if args else "4")
    render_pdf(render_html(make_results(n_conditions=1)))  # warm-up: fonts, imports
    best: dict[str, tuple[float, float]] = {}
    html, pdf = "", b""
    for _ in range(repeat):
        stamps = [_clock()]
        dumps_results(results)
        stamps.append(_clock())
        html = render_html(results)
        stamps.append(_clock())
        pdf = render_pdf(html)
        stamps.append(_clock())
        render_documents(results)
        stamps.append(_clock())
        for name, a, b in zip(("json", "html", "pdf", "overlapped"), stamps, stamps[1:],
                              strict=False):
            cpu, wall = b[0] - a[0], b[1] - a[1]
            old = best.get(name, (float("inf"), float("inf")))
            best[name] = (min(old[0], cpu), min(old[1], wall))
    for name, (cpu, wall) in best.items():
        print(f"{name:10s} cpu {cpu:6.2f} s  wall {wall:6.2f} s")
    plain = best["html"][1] + best["pdf"][1]
    print(f"overlapped / plain (html + pdf) wall: {best['overlapped'][1] / plain:.2f}")
    cpu = sum(c for n, (c, _) in best.items() if n != "overlapped")
    wall = sum(w for n, (_, w) in best.items() if n != "overlapped")
    n_fig = html.count("data:image/svg+xml;base64,")
    n_pages = len(pypdf.PdfReader(io.BytesIO(pdf)).pages)
    print(f"total cpu {cpu:.2f} s, wall {wall:.2f} s (best of {repeat}): {len(results.fits)} fits, "
          f"{len(results.comparisons)} comparisons, {n_fig} figures ({_svg_nodes(html)} SVG "
          f"nodes), {n_pages} pages, {len(pdf) / 1e6:.2f} MB PDF")


if __name__ == "__main__":
    main()
