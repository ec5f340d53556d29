"""write_report: results.json, report.html and report.pdf into one directory.

The figures are drawn in forked processes while this process lays out the PDF
(``numbering.Figures(deferred=True)``, ``pdf.DeferredSVG``): the layout asks for each figure
when it reaches it. If a figure fails to draw, the report is rendered again without
deferral, which drops an optional figure and renumbers the rest, or raises for any
other. Either way the bytes are those of ``render_pdf(render_html(results))``.
"""

from __future__ import annotations

import functools
from pathlib import Path

from fqcheck.errors import ReportError
from fqcheck.report.html import render_html, render_template
from fqcheck.report.json_out import dumps_results
from fqcheck.report.numbering import FIGURE_SCHEME, Figures
from fqcheck.report.pdf import FigureUnavailableError, render_pdf
from fqcheck.report.results import Results
from fqcheck.report.view import view_model


def render_documents(results: Results) -> tuple[str, bytes]:
    """The stand-alone HTML page and the PDF of a run's results."""
    figures = Figures(deferred=True)
    try:
        model = view_model(results, figures=figures)
        pdf_page = render_template(model)  # figures by URL: FIGURE_SCHEME + anchor
        final: list[str] = []

        def standalone() -> str:
            if not figures.finish():
                raise FigureUnavailableError
            final.append(render_template(model))
            return final[0]

        images = {FIGURE_SCHEME + item.anchor: functools.partial(figures.svg, item.anchor)
                  for item in figures.items}
        try:
            pdf = render_pdf(pdf_page, images=images, identify=standalone)
            return final[0], pdf
        except FigureUnavailableError:
            pass
    finally:
        figures.close()
    html = render_html(results)
    return html, render_pdf(html)


def write_report(results: Results, out_dir: Path) -> None:
    """Write ``results.json``, ``report.html`` and ``report.pdf`` into ``out_dir``
    (which must exist; the caller swaps it into place atomically)."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise ReportError(f"output directory {out_dir} does not exist", key="out")
    text = dumps_results(results)
    html, pdf = render_documents(results)
    try:
        (out_dir / "results.json").write_bytes(text.encode("utf-8"))
        (out_dir / "report.html").write_bytes(html.encode("utf-8"))
        (out_dir / "report.pdf").write_bytes(pdf)
    except OSError as exc:
        raise ReportError(f"cannot write the report into {out_dir}: {exc}", key="out") from exc
