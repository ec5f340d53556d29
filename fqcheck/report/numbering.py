"""Figures and tables numbered before the template runs, so the text can refer to them.

``Figures`` also holds the drawing of the figures: all at once in a process pool
(``render``), or started and handed out as the PDF layout asks (``deferred=True``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from fqcheck.errors import RenderingBugError
from fqcheck.report import parallel, plots


@dataclass
class Numbered:
    kind: str  # "Figure" or "Table"
    number: int
    anchor: str
    caption: str
    src: str = ""  # data: URI of the SVG

    @property
    def ref(self) -> str:
        return f"{self.kind} {self.number}"


class Counter:
    def __init__(self, kind: str, prefix: str) -> None:
        self.kind, self.prefix, self.n = kind, prefix, 0

    def next(self, caption: str) -> Numbered:
        self.n += 1
        return Numbered(self.kind, self.n, f"{self.prefix}{self.n}", caption)


#: URL of a figure whose SVG is still being drawn (the PDF renderer takes it from its image
#: cache, ``pdf.DeferredSVG``; it never reaches a URL fetcher or the HTML file).
FIGURE_SCHEME = "fqcheck-figure:"


class Figures(Counter):
    """Numbered figures whose drawing is deferred: ``render`` draws them all at once
    (in parallel, ``fqcheck.report.parallel``) and fills in their ``src``.

    ``deferred=True``: ``render`` only starts the drawing and gives every figure the URL
    ``FIGURE_SCHEME + anchor``, numbered as if every figure will draw; ``finish`` waits,
    and fills in the data URIs if they all drew (else the caller renders again, serially:
    a dropped figure renumbers the rest).
    """

    def __init__(self, deferred: bool = False) -> None:
        super().__init__("Figure", "fig")
        self.jobs: list[tuple[Numbered, Callable[[], Any], bool]] = []
        self.deferred = deferred
        self.pending: parallel.PendingSVGs | None = None
        self.items: list[Numbered] = []  # the deferred figures, in job order

    def add(self, caption: str, make: Callable[[], Any], optional: bool = False) -> Numbered:
        """A figure drawn by ``make()``; an ``optional`` one that fails to draw is dropped
        (and named in ``failed``), any other failure is a ReportError."""
        item = self.next(caption)
        self.jobs.append((item, make, optional))
        return item

    def render(self) -> list[tuple[Numbered, BaseException]]:
        """Draw every figure, drop the optional ones that failed, number the rest in order."""
        if self.deferred:
            self.pending = parallel.start_svgs([(item.anchor, make) for item, make, _ in self.jobs])
            self.items = [item for item, _, _ in self.jobs]
            for number, item in enumerate(self.items, 1):
                item.number = number
                item.src = FIGURE_SCHEME + item.anchor
            self.jobs = []
            return []
        outcomes = parallel.render_svgs([(item.anchor, make) for item, make, _ in self.jobs])
        failed: list[tuple[Numbered, BaseException]] = []
        number = 0
        for (item, _, optional), out in zip(self.jobs, outcomes, strict=True):
            if isinstance(out, BaseException):
                if not optional:
                    raise RenderingBugError(f"figure {item.anchor} ({item.caption[:60]}…) could "
                                       f"not be drawn: {out!r}") from out
                failed.append((item, out))
                continue
            number += 1
            item.number = number
            item.src = plots.to_data_uri(out)
        self.jobs = []
        return failed

    def svg(self, anchor: str) -> str | None:
        """A deferred figure's SVG (waits for it); None if it failed to draw."""
        assert self.pending is not None, "svg() is for deferred figures after render()"
        for i, item in enumerate(self.items):
            if item.anchor == anchor:
                out = self.pending.get(i)
                return None if isinstance(out, BaseException) else out
        raise KeyError(anchor)

    def finish(self) -> bool:
        """Wait for every deferred figure; True (and data URIs filled in) if all drew."""
        assert self.pending is not None, "finish() is for deferred figures after render()"
        outcomes = self.pending.all()
        if any(isinstance(out, BaseException) for out in outcomes):
            return False
        for item, out in zip(self.items, outcomes, strict=True):
            assert isinstance(out, str)
            item.src = plots.to_data_uri(out)
        return True

    def close(self) -> None:
        if self.pending is not None:
            self.pending.close()
