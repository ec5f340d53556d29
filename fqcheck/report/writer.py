"""write_report: results.json, report.html and report.pdf into one directory.

The figures are drawn in forked processes while this process lays out the PDF
(``numbering.Figures(deferred=True)``, ``pdf.DeferredSVG``): the layout asks for each figure
when it reaches it. If a figure fails to draw, the report is rendered again without
deferral, which drops an optional figure and renumbers the rest, or raises for any
other. Either way the bytes are those of ``render_pdf(render_html(results))``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Collection
from pathlib import Path

from fqcheck.errors import ReportError
from fqcheck.report.json_out import dumps_results
from fqcheck.report.results import Results

Progress = Callable[[str, str, int, int], None]
FORMATS = ("pdf", "html", "json")


def render_documents(results: Results, progress: Progress | None = None) -> tuple[str, bytes]:
    """The stand-alone HTML page and the PDF of a run's results (``progress``: told
    ("layout", figure, k, n) as the layout reaches each figure)."""
    # the renderers load here: a run that writes only results.json never imports them
    from fqcheck.report.html import render_html, render_template
    from fqcheck.report.numbering import FIGURE_SCHEME, Figures
    from fqcheck.report.pdf import FigureUnavailableError, render_pdf
    from fqcheck.report.view import view_model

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

        n = len(figures.items)
        done: list[str] = []

        def wait(anchor: str) -> str | None:
            if progress is not None and anchor not in done:
                done.append(anchor)
                progress("layout", f"figure {len(done)} of {n}", len(done), n)
            return figures.svg(anchor)

        images = {FIGURE_SCHEME + item.anchor: functools.partial(wait, item.anchor)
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


def write_report(results: Results, out_dir: Path, formats: Collection[str] = FORMATS,
                 progress: Progress | None = None) -> None:
    """Write ``formats`` of ``results.json``, ``report.html`` and ``report.pdf`` into
    ``out_dir`` (which must exist; the caller swaps it into place atomically). Only the
    renderers a format needs are loaded: ``json`` alone draws nothing."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise ReportError(f"output directory {out_dir} does not exist", key="out")
    unknown = sorted(set(formats) - set(FORMATS))
    if unknown:
        raise ReportError(f"unknown report format {', '.join(unknown)} (known: "
                          f"{', '.join(FORMATS)})", key="format")
    files: dict[str, bytes] = {}
    if "json" in formats:
        if progress is not None:
            progress("write", "results.json", 0, 1)
        files["results.json"] = dumps_results(results).encode("utf-8")
    if "pdf" in formats:
        if progress is not None:
            progress("figures", "drawing", 0, 1)
        html, pdf = render_documents(results, progress)
        files["report.pdf"] = pdf
        if "html" in formats:
            files["report.html"] = html.encode("utf-8")
    elif "html" in formats:
        from fqcheck.report.html import render_html

        if progress is not None:
            progress("figures", "drawing", 0, 1)
        files["report.html"] = render_html(results).encode("utf-8")
    try:
        for name in ("results.json", "report.html", "report.pdf"):
            if name in files:
                (out_dir / name).write_bytes(files[name])
    except OSError as exc:
        raise ReportError(f"cannot write the report into {out_dir}: {exc}", key="out") from exc
