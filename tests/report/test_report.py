"""HTML and PDF: content, escaping, safe fetching, reproducible bytes."""

from __future__ import annotations

import base64
import io
import logging
import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pypdf
import pytest
from synthetic import HOSTILE, STARTED, muad_envelopes

from fqcheck.errors import ReportError
from fqcheck.report import write_report
from fqcheck.report.html import render_html
from fqcheck.report.json_out import dumps_results
from fqcheck.report.pdf import SafeURLFetcher, render_pdf
from fqcheck.report.results import Results
from fqcheck.report.summary import criterion_title
from fqcheck.report.templating import template_text
from fqcheck.report.view import document_datetime


def _pdf_text(pdf: bytes) -> tuple[pypdf.PdfReader, str]:
    reader = pypdf.PdfReader(io.BytesIO(pdf))
    text = "\n".join(page.extract_text() or "" for page in reader.pages)
    return reader, text


def _squash(s: str) -> str:
    return re.sub(r"\s+", "", s)


class _Tags(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.tags: list[tuple[str, dict[str, str | None]]] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append((tag, dict(attrs)))


def _tags(html: str) -> list[tuple[str, dict[str, str | None]]]:
    p = _Tags()
    p.feed(html)
    return p.tags


def test_pdf_byte_identical_across_renders(results: Results, html: str, pdf_bytes: bytes) -> None:
    html2 = render_html(results)
    assert html2 == html
    assert render_pdf(html2) == pdf_bytes


def test_pdf_sections_verdicts_and_provenance(results: Results, pdf_bytes: bytes) -> None:
    _, text = _pdf_text(pdf_bytes)
    for title in ("1 Results at a glance", "2 Records and data quality", "3 LOES fits",
                  "4 Criteria charts and checks on responses", "5 Comparisons",
                  "Appendix A Boundaries", "Appendix B Method and uncertainty",
                  "Appendix C Provenance", "Appendix D The spec as run"):
        assert title in text, title
    flat = " ".join(text.split())
    expected = {"pass": "✓ PASS", "fail": "✗ FAIL", "inconclusive": "? INCONCLUSIVE"}
    for i, v in enumerate(results.checks, 1):
        title = criterion_title(v.criterion, short=v.subject in results.fits)
        word = expected[v.result] if v.evaluated else "– NOT EVALUATED"
        on = "" if v.subject in results.fits else f" on {v.subject}"
        assert f"{word} {title}{on} check {i}, {v.id}" in flat, v.id
    for k, c in enumerate(results.comparisons, 1):
        assert f"5.{k} {c.id} {expected[c.verdict]}" in flat  # its heading, the figure first
        assert f"The redesign transparency of {c.candidate} (candidate) against " \
               f"{c.baseline} (baseline)" in flat
    assert ". ." not in flat
    squashed = _squash(text)
    assert results.spec_sha256 in squashed
    for f in results.inputs:
        assert f.sha256 in squashed
    n_pass = sum(v.result == "pass" for v in results.checks)
    assert n_pass == 2  # per condition: 2 MUAD pass; delay fails, CAP inconclusive, bandwidth n/e
    assert "Level 2 on the estimate (95 %: Level 2)" in flat


def test_pdf_metadata_and_bookmarks(results: Results, pdf_bytes: bytes) -> None:
    reader, _ = _pdf_text(pdf_bytes)
    meta = reader.metadata
    assert meta is not None
    assert meta.title == results.title
    assert meta.author == "fqcheck"
    assert "Flying-qualities" in (meta.subject or "")
    assert meta["/CreationDate"].startswith("D:20240601120000")  # the run's start
    outline = [o.title for o in reader.outline if not isinstance(o, list)]
    assert outline[0] == "Executive summary"
    assert "1 Results at a glance" in outline and "Appendix C Provenance" in outline
    box = reader.pages[0].mediabox
    assert (round(float(box.width) * 25.4 / 72), round(float(box.height) * 25.4 / 72)) == (210, 297)


def test_document_date_from_source_date_epoch(results: Results,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")  # 2023-11-14T22:13:20Z
    assert document_datetime(results).strftime("%Y-%m-%dT%H:%M:%SZ") == "2023-11-14T22:13:20Z"
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "yesterday")
    with pytest.raises(ReportError, match="SOURCE_DATE_EPOCH"):
        document_datetime(results)
    monkeypatch.delenv("SOURCE_DATE_EPOCH")
    assert document_datetime(results).strftime("%Y-%m-%dT%H:%M:%SZ") == STARTED


def test_criteria_charts_and_default_muad_envelopes(results: Results) -> None:
    from fqcheck.criteria.muad import muad_envelopes as criteria_envelopes
    from fqcheck.report import plots

    assert plots.default_envelopes() is criteria_envelopes
    html = render_html(results)  # envelopes from fqcheck.criteria.muad
    assert "Control anticipation parameter against short-period damping" in html
    assert "chart could not be drawn" not in html
    fit = next(iter(results.fits.values()))
    fig = plots.mismatch_figure(fit, results.responses)
    upper = next(ln for ln in fig.axes[0].lines if ln.get_label() == "MUAD envelope")
    w, g = (a.astype(float) for a in upper.get_data())
    i = int(abs(w - 1.0).argmin())
    # reference/criteria.md section 3: upper gain envelope +2.74 dB at 1 rad/s
    assert abs(w[i] - 1.0) < 0.03 and abs(g[i] - 2.74) < 0.05


def test_mismatch_and_bode_plot_the_fit(results: Results) -> None:
    import numpy as np

    from fqcheck.report import plots

    fit = next(iter(results.fits.values()))
    fig = plots.mismatch_figure(fit, results.responses, muad_envelopes)
    pts = next(ln for ln in fig.axes[0].lines if ln.get_label() == "cost points")
    rf = fit.per_response[0]
    np.testing.assert_allclose(pts.get_ydata(), rf.measured_gain_db - rf.loes_gain_db)
    fig = plots.bode_figure(fit, results.responses)
    loes = next(ln for ln in fig.axes[0].lines if ln.get_label() == "LOES")
    w, g = (np.asarray(a, float) for a in loes.get_data())
    v = {k: p.value for k, p in fit.params.items()}  # seed Eq. 6 with the fitted values
    s = 1j * w
    h = v["K"] * np.exp(-v["tau"] * s) / (s**2 + 2 * v["zeta"] * v["omega"] * s + v["omega"] ** 2)
    np.testing.assert_allclose(g, 20 * np.log10(np.abs(h)), rtol=1e-12)
    again = plots.bode_figure(fit, results.responses)
    a, b = plots.to_svg(fig, "figA"), plots.to_svg(again, "figA")
    assert a == b and "Date" not in a


def test_parameter_table_marks_fixed_and_at_bound(html: str) -> None:
    # T_theta2 of the q fits is fixed at 1.4 s: its value, no error, "fixed"
    assert re.search(r'<td class="id">T_θ2</td><td class="num">1.400</td><td class="num">–</td>'
                     r'<td class="units">s</td><td class="small">–</td><td>fixed</td>', html)
    assert re.search(r'<tr class="at-bound"><td class="id">τ_e</td>', html)
    assert "<td>at bound</td>" in html


def test_figures_are_vector_data_uris_and_numbered(html: str) -> None:
    imgs = [a for t, a in _tags(html) if t == "img"]
    assert imgs, "no figures"
    for n, attrs in enumerate(imgs, 1):
        src = attrs["src"] or ""
        assert src.startswith("data:image/svg+xml;base64,")
        root = ET.fromstring(base64.b64decode(src.split(",", 1)[1]))
        assert root.tag == "{http://www.w3.org/2000/svg}svg"
        assert attrs["alt"] == f"Figure {n}"
    assert "http://" not in re.sub(r'xmlns(:\w+)?="http://[^"]+"', "", html.split("</style>")[1]
                                   .split("data:image")[0])


def test_hostile_strings_render_as_text(hostile_results: Results) -> None:
    html = render_html(hostile_results, envelopes=muad_envelopes)
    tags = _tags(html)
    assert not [t for t, _ in tags if t == "script"]
    assert all((a.get("src") or "").startswith("data:") for t, a in tags if t == "img")
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "{{ 7*7 }}" in html
    assert "&amp;amp;" in html  # escaped once, not interpreted
    for t, a in tags:
        if t == "img":  # the SVG figures carry the ids as escaped text and still parse
            ET.fromstring(base64.b64decode((a["src"] or "").split(",", 1)[1]))
    reader, text = _pdf_text(render_pdf(html))
    assert reader.metadata is not None and reader.metadata.title == HOSTILE
    flat = " ".join(text.split())
    assert "<script>alert(1)</script>" in flat
    assert '<img src="file:///etc/passwd">' in flat
    assert "{{ 7*7 }}" in flat


@pytest.mark.parametrize("url", [
    "file:///etc/passwd", "http://example.com/x.png", "https://example.com/a.css",
    "ftp://example.com/x", "fqcheck-template:../pyproject.toml", "/etc/passwd",
])
def test_url_fetcher_refuses(url: str) -> None:
    with pytest.raises(ReportError, match="refused"):
        SafeURLFetcher().fetch(url)


def test_url_fetcher_allows_data_and_own_templates() -> None:
    fetcher = SafeURLFetcher()
    assert fetcher.fetch("data:text/plain;base64,aGk=").read() == b"hi"
    css = fetcher.fetch("fqcheck-template:report.css")
    assert css.read().decode("utf-8") == template_text("report.css")


def test_raw_file_image_is_not_loaded(caplog: pytest.LogCaptureFixture) -> None:
    page = ('<html><head><title>t</title><link rel="stylesheet" href="http://example.com/a.css">'
            '</head><body><img src="file:///etc/passwd"><p>text</p></body></html>')
    with caplog.at_level(logging.WARNING, logger="weasyprint"):
        pdf = render_pdf(page)
    assert b"/Subtype /Image" not in pdf and b"/Subtype/Image" not in pdf
    refused = [r.getMessage() for r in caplog.records if "refused" in r.getMessage()]
    assert len(refused) == 2


def test_write_report_writes_three_files(results: Results, html: str, tmp_path: Path) -> None:
    write_report(results, tmp_path)
    assert (tmp_path / "report.html").read_text("utf-8") == html
    assert (tmp_path / "results.json").read_text("utf-8") == dumps_results(results)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.html", "report.pdf",
                                                          "results.json"]
    assert (tmp_path / "report.pdf").read_bytes().startswith(b"%PDF-")
    with pytest.raises(ReportError, match="does not exist"):
        write_report(results, tmp_path / "missing")
