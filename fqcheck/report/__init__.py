"""Report stage: Results -> results.json, HTML (jinja2), PDF (weasyprint), plots.

Public API::

    write_report(results, out_dir)   # results.json, report.html, report.pdf
    results_to_json(results) -> dict
    render_html(results) -> str

The heavy modules (matplotlib, jinja2, weasyprint) load on first use, so
importing ``fqcheck.report.results`` stays cheap for the rest of the package.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fqcheck.report.results import Results

__all__ = ["render_html", "results_to_json", "write_report"]


def write_report(results: Results, out_dir: Path) -> None:
    """Write ``results.json``, ``report.html`` and ``report.pdf`` into ``out_dir``."""
    from fqcheck.report.writer import write_report as _write

    _write(results, out_dir)


def results_to_json(results: Results) -> dict[str, Any]:
    """The results.json document as a dict (see docs/results.md)."""
    from fqcheck.report.json_out import results_to_json as _to_json

    return _to_json(results)


def render_html(results: Results) -> str:
    """The stand-alone HTML report."""
    from fqcheck.report.html import render_html as _render

    return _render(results)
