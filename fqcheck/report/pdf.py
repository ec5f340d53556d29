"""HTML -> PDF with WeasyPrint: A4, vector figures, bookmarks, reproducible bytes.

Safe rendering: ``SafeURLFetcher`` loads only ``data:`` URIs and the packaged
template resources (``fqcheck-template:NAME``); a file, http or any other URL
in the document is refused (WeasyPrint then logs a warning and leaves the
resource out), so neither the network nor the local file system is reached.

Reproducible: the PDF's dates come from the HTML's ``dcterms.created`` /
``dcterms.modified`` metadata (``html.document_datetime``: SOURCE_DATE_EPOCH,
else the data date, else 1980-01-01), the file identifier is derived from the
HTML, and WeasyPrint 70 names font subsets by a hash of their content; the
XMP packet (the one place WeasyPrint draws a random uuid) is not written.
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
from collections.abc import Iterator
from datetime import UTC, datetime
from typing import Any

from weasyprint import HTML
from weasyprint.urls import URLFetcher, URLFetcherResponse

from fqcheck.errors import ReportError

TEMPLATE_SCHEME = "fqcheck-template:"


class SafeURLFetcher(URLFetcher):
    """Fetch ``data:`` URIs and packaged templates; refuse everything else."""

    def __init__(self) -> None:
        super().__init__(allowed_protocols=("data",), allow_redirects=False)

    def fetch(self, url: str, headers: Any = None) -> URLFetcherResponse:
        if url.startswith(TEMPLATE_SCHEME):
            from fqcheck.report.html import template_text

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


def render_pdf(html: str) -> bytes:
    """The PDF of a report HTML page, identical bytes for identical HTML."""
    identifier = hashlib.sha256(html.encode("utf-8")).hexdigest()[:32].encode("ascii")
    logger = logging.getLogger("weasyprint")
    try:
        doc = HTML(string=html, base_url=None, url_fetcher=SafeURLFetcher())
        with _source_date_epoch(document_epoch(html)):
            out = doc.write_pdf(pdf_identifier=identifier, uncompressed_pdf=False)
    except ReportError:
        raise
    except Exception as exc:  # WeasyPrint raises assorted errors on broken input
        logger.debug("weasyprint failed", exc_info=True)
        raise ReportError(f"PDF rendering failed: {exc}", key="report.pdf") from exc
    if not isinstance(out, bytes):
        raise ReportError("PDF rendering returned no document", key="report.pdf")
    return out
