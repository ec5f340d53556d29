"""The progress display of ``fqcheck run`` on stderr: stage, item and count.

``ProgressDisplay`` is the pipeline's progress callback (``pipeline.run_to(...,
progress=display)``: stage, item, done, total). It draws a rich progress bar on stderr once
the run has taken ``delay_s`` (1 s), so a quick run prints nothing extra; it never draws
when stderr is not a terminal or with ``--quiet``, and it removes itself when the run ends
(the one-line summary on stdout stays). Nothing of it reaches results.json or the report.
rich is imported only when the display is drawn.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import IO, Any

#: Stage names as the pipeline and the report writer report them, in words.
STAGES = {
    "read": "reading data", "identify": "identifying responses", "fit": "fitting LOES",
    "check": "evaluating criteria", "compare": "comparing", "write": "writing results",
    "figures": "drawing figures", "layout": "laying out the PDF",
}


class ProgressDisplay:
    """Callable ``(stage, item, done, total)``; a context manager that ends the display."""

    def __init__(self, stream: IO[str] | None = None, *, quiet: bool = False,
                 delay_s: float = 1.0) -> None:
        self.stream = sys.stderr if stream is None else stream
        isatty = getattr(self.stream, "isatty", None)
        self.enabled = not quiet and bool(isatty and isatty())
        self.delay_s = delay_s
        self.t0 = time.monotonic()
        self._progress: Any = None
        self._task: Any = None
        self.updates = 0

    def __call__(self, stage: str, item: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self._progress is None:
            if time.monotonic() - self.t0 < self.delay_s:
                return
            self._start()
        self.updates += 1
        words = STAGES.get(stage, stage)
        self._progress.update(self._task, description=f"{words}: {item}",
                              completed=done, total=max(total, 1))

    def _start(self) -> None:
        from rich.console import Console
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            SpinnerColumn,
            TextColumn,
            TimeElapsedColumn,
        )

        console = Console(file=self.stream, force_terminal=True, highlight=False)
        self._progress = Progress(SpinnerColumn(), TextColumn("{task.description}"),
                                  BarColumn(bar_width=24), MofNCompleteColumn(),
                                  TimeElapsedColumn(), console=console, transient=True)
        self._task = self._progress.add_task("fqcheck", total=1)
        self._progress.start()

    def close(self) -> None:
        if self._progress is not None:
            self._progress.stop()
            self._progress = None

    def __enter__(self) -> ProgressDisplay:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
