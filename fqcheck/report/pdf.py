"""HTML -> PDF with WeasyPrint: A4, vector figures, bookmarks, reproducible bytes.

Safe rendering: ``SafeURLFetcher`` loads only ``data:`` URIs and the packaged
template resources (``fqcheck-template:NAME``); a file, http or any other URL
in the document is refused (WeasyPrint then logs a warning and leaves the
resource out), so neither the network nor the local file system is reached.

Reproducible: the PDF's dates come from the HTML's ``dcterms.created`` /
``dcterms.modified`` metadata (``view.document_datetime``: SOURCE_DATE_EPOCH,
else the data date, else 1980-01-01), the file identifier is derived from the
HTML, and WeasyPrint 70 names font subsets by a hash of their content; the
XMP packet (the one place WeasyPrint draws a random uuid) is not written.

Figures drawn elsewhere: ``render_pdf(html, images=...)`` puts image objects into
WeasyPrint's image cache by URL (its ``cache`` option), so a figure can still be
being drawn while the page is laid out (``DeferredSVG``: the first use waits for its
SVG and then acts as the image WeasyPrint makes of the same SVG as a ``data:`` URI;
the bytes are those of the plain render, tested).
Interrupts: WeasyPrint's SVG drawing catches BaseException, so a Ctrl-C landing there
would be logged as "Failed to render SVG image" and the report written without that
figure. ``_interrupts_kept`` notes a SIGINT during rendering and raises KeyboardInterrupt
once WeasyPrint returns (its log line about the lost figure dropped).
fontTools stamps every font subset's ``head.modified`` with the current time
unless SOURCE_DATE_EPOCH is set, so it is set to the document date while
the PDF is written (and restored afterwards).
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
import re
import signal
import threading
from collections.abc import Callable, Iterator, Mapping
from datetime import UTC, datetime
from types import FrameType
from typing import Any
from xml.etree import ElementTree

from weasyprint import HTML
from weasyprint.images import SVGImage
from weasyprint.text.fonts import FontConfiguration
from weasyprint.urls import URLFetcher, URLFetcherResponse

from fqcheck.errors import ReportError
from fqcheck.report import svg

TEMPLATE_SCHEME = "fqcheck-template:"


class SafeURLFetcher(URLFetcher):
    """Fetch ``data:`` URIs and packaged templates; refuse everything else."""

    def __init__(self) -> None:
        super().__init__(allowed_protocols=("data",), allow_redirects=False)

    def fetch(self, url: str, headers: Any = None) -> URLFetcherResponse:
        if url.startswith(TEMPLATE_SCHEME):
            from fqcheck.report.templating import template_text

            name = url[len(TEMPLATE_SCHEME) :]
            if "/" in name or "\\" in name or name.startswith("."):
                raise ReportError(f"refused template resource {name!r}", key="url")
            content_type = "text/css" if name.endswith(".css") else "text/plain"
            return URLFetcherResponse(url, template_text(name), {"Content-Type": content_type})
        if url.startswith("data:"):
            return super().fetch(url, headers)
        raise ReportError(
            f"refused to fetch {url!r}: a report loads only data: URIs and its own templates",
            key="url",
        )


_MODIFIED = re.compile(r'<meta name="dcterms\.modified" content="([0-9T:Z-]+)">')
FALLBACK_EPOCH_S = 315532800  # 1980-01-01T00:00:00Z


def document_epoch(html: str) -> int:
    """Unix time of the page's ``dcterms.modified`` meta; 1980-01-01 without one."""
    m = _MODIFIED.search(html)
    if m is None:
        return FALLBACK_EPOCH_S
    try:
        when = datetime.strptime(m.group(1), "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=UTC)
    except ValueError:
        return FALLBACK_EPOCH_S
    return int(when.timestamp())


@contextlib.contextmanager
def _source_date_epoch(epoch: int) -> Iterator[None]:
    previous = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = str(epoch)
    try:
        yield
    finally:
        if previous is None:
            del os.environ["SOURCE_DATE_EPOCH"]
        else:
            os.environ["SOURCE_DATE_EPOCH"] = previous


class FigureUnavailableError(Exception):
    """A deferred figure did not draw: the caller renders again without deferral."""


class _SVGContext:
    """What an SVG image's text asks of WeasyPrint's layout context: the fonts, the
    hyphenation dictionaries; a report figure embeds no other image."""

    def __init__(self, font_config: FontConfiguration) -> None:
        self.font_config = font_config
        self.dictionaries: dict[Any, Any] = {}

    def get_image_from_uri(self, **_: Any) -> None:
        return None


class DeferredSVG:
    """An SVG figure for WeasyPrint's image cache whose text arrives later.

    ``svg_text()`` waits for the SVG (None: it failed to draw). The image is then the
    one WeasyPrint builds for ``<img src="data:image/svg+xml;base64,...">``: the same
    tree, base URL and fetcher, and the document's font configuration (the one thing
    its SVG text takes from the layout context).
    """

    def __init__(self, svg_text: Callable[[], str | None], url_fetcher: URLFetcher,
                 font_config: FontConfiguration) -> None:
        self._svg_text = svg_text
        self._url_fetcher = url_fetcher
        self._context = _SVGContext(font_config)
        self._image: SVGImage | None = None

    def _loaded(self) -> SVGImage:
        if self._image is None:
            text = self._svg_text()
            if text is None:
                raise FigureUnavailableError
            tree = ElementTree.fromstring(text.encode("utf-8"))
            self._image = SVGImage(tree, svg.to_data_uri(text), self._url_fetcher,
                                   self._context)
        return self._image

    def get_intrinsic_size(self, image_resolution: float, font_size: float) -> Any:
        return self._loaded().get_intrinsic_size(image_resolution, font_size)

    def draw(self, stream: Any, concrete_width: float, concrete_height: float,
             style: Any) -> None:
        self._loaded().draw(stream, concrete_width, concrete_height, style)


class _DropLostFigure(logging.Filter):
    """Drops WeasyPrint's record of a figure it lost to an interrupt it swallowed."""

    def __init__(self, hit: list[bool]) -> None:
        super().__init__()
        self.hit = hit

    def filter(self, record: logging.LogRecord) -> bool:
        return not (self.hit and record.getMessage().startswith("Failed to render SVG"))


@contextlib.contextmanager
def _interrupts_kept() -> Iterator[None]:
    """Run the block with SIGINT noted (then handled as before); if the block completes
    although a SIGINT arrived (a library swallowed the KeyboardInterrupt), raise it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    hit: list[bool] = []
    previous = signal.getsignal(signal.SIGINT)

    def noted(signum: int, frame: FrameType | None) -> None:
        hit.append(True)
        if callable(previous):
            previous(signum, frame)
        elif previous != signal.SIG_IGN:
            raise KeyboardInterrupt

    logger = logging.getLogger("weasyprint")
    drop = _DropLostFigure(hit)
    signal.signal(signal.SIGINT, noted)
    logger.addFilter(drop)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        logger.removeFilter(drop)
    if hit:
        raise KeyboardInterrupt


def render_pdf(
    html: str,
    images: Mapping[str, Callable[[], str | None]] | None = None,
    identify: Callable[[], str] | None = None,
) -> bytes:
    """The PDF of a report HTML page, identical bytes for identical HTML.

    ``images``: URL -> a function that waits for that figure's SVG text (``DeferredSVG``).
    ``identify``: called after layout, returns the HTML whose hash names the PDF and
    whose date dates it (default ``html``): the stand-alone page, when ``html`` itself
    refers to deferred figures by URL.
    """
    logger = logging.getLogger("weasyprint")
    fetcher = SafeURLFetcher()
    fonts = FontConfiguration()
    cache: dict[str, Any] = {url: DeferredSVG(get, fetcher, fonts)
                             for url, get in (images or {}).items()}
    try:
        doc = HTML(string=html, base_url=None, url_fetcher=fetcher)
        with _source_date_epoch(document_epoch(html)), _interrupts_kept():
            document = doc.render(font_config=fonts, uncompressed_pdf=False, cache=cache)
        final = identify() if identify is not None else html
        identifier = hashlib.sha256(final.encode("utf-8")).hexdigest()[:32].encode("ascii")
        with _source_date_epoch(document_epoch(final)), _interrupts_kept():
            out = document.write_pdf(pdf_identifier=identifier, uncompressed_pdf=False)
    except (ReportError, FigureUnavailableError):
        raise
    except Exception as exc:  # WeasyPrint raises assorted errors on broken input
        logger.debug("weasyprint failed", exc_info=True)
        raise ReportError(f"PDF rendering failed: {exc}", key="report.pdf") from exc
    if not isinstance(out, bytes):
        raise ReportError("PDF rendering returned no document", key="report.pdf")
    return out
