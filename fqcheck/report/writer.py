"""write_report: results.json, report.html and report.pdf into one directory."""

from __future__ import annotations

from pathlib import Path

from fqcheck.errors import ReportError
from fqcheck.report.html import render_html
from fqcheck.report.json_out import dumps_results
from fqcheck.report.pdf import render_pdf
from fqcheck.report.results import Results


def write_report(results: Results, out_dir: Path) -> None:
    """Write ``results.json``, ``report.html`` and ``report.pdf`` into ``out_dir``
    (which must exist; the caller swaps it into place atomically)."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise ReportError(f"output directory {out_dir} does not exist", key="out")
    text = dumps_results(results)
    html = render_html(results)
    pdf = render_pdf(html)
    try:
        (out_dir / "results.json").write_bytes(text.encode("utf-8"))
        (out_dir / "report.html").write_bytes(html.encode("utf-8"))
        (out_dir / "report.pdf").write_bytes(pdf)
    except OSError as exc:
        raise ReportError(f"cannot write the report into {out_dir}: {exc}", key="out") from exc
