"""Figures drawn while the PDF is laid out: the bytes equal those of the plain render."""

from __future__ import annotations

import functools

import pytest

from fqcheck.errors import RenderingBugError
from fqcheck.report import criteria_charts, parallel, plots
from fqcheck.report.html import render_html
from fqcheck.report.pdf import render_pdf
from fqcheck.report.results import Results
from fqcheck.report.writer import render_documents


@pytest.mark.parametrize("jobs", ["2", "1"])
def test_deferred_documents_equal_plain_render(results: Results, html: str, pdf_bytes: bytes,
                                               jobs: str, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("FQCHECK_JOBS", jobs)  # 1: each figure drawn here when asked for
    deferred_html, deferred_pdf = render_documents(results)
    assert deferred_html == html
    assert deferred_pdf == pdf_bytes


def test_pending_svgs_in_any_order_equal_render_svgs(results: Results) -> None:
    fits = list(results.fits.values())
    jobs: list[parallel.Job] = [
        (f"fig{i}", functools.partial(plots.bode_figure, f, results.responses))
        for i, f in enumerate(fits[:2], 1)
    ]
    jobs.append(("figbad", functools.partial(divmod, 1, 0)))
    expected = parallel.render_svgs(jobs, processes=1)
    pending = parallel.start_svgs(jobs, processes=3)  # two workers beside this process
    try:
        got = [pending.get(i) for i in (2, 1, 0)][::-1]
    finally:
        pending.close()
    assert got[:2] == expected[:2] and all(isinstance(s, str) for s in got[:2])
    assert isinstance(got[2], ZeroDivisionError)


def _broken(*_: object) -> None:
    raise ValueError("no chart today")


def test_failed_optional_figure_falls_back_to_the_plain_render(
        results: Results, monkeypatch: pytest.MonkeyPatch) -> None:
    # patched before the fork: the figure processes inherit it
    monkeypatch.setattr(criteria_charts, "cap_chart", _broken)
    plain_html = render_html(results)
    assert "The cap chart could not be drawn" in plain_html
    deferred_html, deferred_pdf = render_documents(results)
    assert deferred_html == plain_html  # the chart dropped, the rest renumbered
    assert deferred_pdf == render_pdf(plain_html)


def test_failed_figure_is_a_rendering_bug(results: Results,
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(plots, "fit_figure", _broken)
    with pytest.raises(RenderingBugError, match="could not be drawn"):
        render_documents(results)
