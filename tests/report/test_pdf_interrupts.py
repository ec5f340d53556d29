"""A Ctrl-C while WeasyPrint draws an SVG figure is an interrupt, not a report without it.

WeasyPrint's SVG drawing catches BaseException (it logs "Failed to render SVG image" and
goes on), so a KeyboardInterrupt raised there was swallowed and the run finished, exit 0,
with a figure missing (seen once in the random-delay interrupt test under load).
"""

from __future__ import annotations

import base64
import logging
import os
import signal
import time

import pytest
import weasyprint.svg

from fqcheck.report.pdf import render_pdf

SVG = ('<svg xmlns="http://www.w3.org/2000/svg" width="40pt" height="20pt">'
       '<rect width="40" height="20" fill="#000"/></svg>')
HTML = ('<html><body><p>figure</p><img src="data:image/svg+xml;base64,'
        + base64.b64encode(SVG.encode()).decode() + '"></body></html>')


def test_sigint_inside_an_svg_draw_raises_after_weasyprint_returns(
        monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture) -> None:
    def interrupted_draw(self: object, *args: object, **kwargs: object) -> None:
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(2)  # the handler raises KeyboardInterrupt in here; WeasyPrint eats it

    monkeypatch.setattr(weasyprint.svg.SVG, "draw", interrupted_draw)
    with caplog.at_level(logging.DEBUG, logger="weasyprint"), \
            pytest.raises(KeyboardInterrupt):
        render_pdf(HTML)
    assert not any("Failed to render SVG" in r.getMessage() for r in caplog.records)


def test_without_an_interrupt_the_figure_is_drawn(caplog: pytest.LogCaptureFixture) -> None:
    with caplog.at_level(logging.WARNING, logger="weasyprint"):
        pdf = render_pdf(HTML)
    assert pdf.startswith(b"%PDF")
    assert not any("Failed to render" in r.getMessage() for r in caplog.records)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
