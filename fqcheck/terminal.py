"""What the CLI says on the terminal: one line per message, nothing from a spec able to
drive the terminal (control and bidirectional characters escaped), and warnings and log
records as single ``fqcheck: warning:`` lines, each said once."""

from __future__ import annotations

import logging
import sys
import unicodedata
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

# control, surrogate, private-use, unassigned, line and paragraph separator characters
_ESCAPED = {"Cc", "Cs", "Co", "Cn", "Zl", "Zp"}


def safe(text: object) -> str:
    """``text`` on one line, its control and bidirectional-formatting characters escaped
    (``\\x1b``, ``\\u202e``), so nothing from a spec can drive the terminal."""
    out = []
    for ch in str(text):
        cat = unicodedata.category(ch)
        if cat in _ESCAPED or (cat == "Cf" and ch != "\u200d"):  # keep the emoji joiner
            code = ord(ch)
            out.append(f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")
        else:
            out.append(ch)
    return "".join(out)


def say(line: str, stream: Any = None) -> None:
    """Print one line; characters the stream cannot encode are shown as escapes."""
    stream = stream if stream is not None else sys.stdout
    text = safe(line)
    encoding = getattr(stream, "encoding", None) or "utf-8"
    try:
        text.encode(encoding)
    except (UnicodeEncodeError, LookupError):
        text = text.encode("ascii", "backslashreplace").decode("ascii")
    print(text, file=stream, flush=True)


class Messages:
    """Warnings and log records as single ``fqcheck: warning:`` lines, each said once."""

    def __init__(self) -> None:
        self.said: set[str] = set()

    def warn(self, text: str) -> None:
        line = "fqcheck: warning: " + " ".join(str(text).split())
        if line not in self.said:
            self.said.add(line)
            say(line, sys.stderr)

    def showwarning(self, message: Warning | str, category: type[Warning], filename: str,
                    lineno: int, file: Any = None, line: str | None = None) -> None:
        self.warn(f"{message} ({category.__name__}, {Path(filename).name}:{lineno})")

    @contextmanager
    def installed(self) -> Iterator[None]:
        previous = warnings.showwarning
        warnings.showwarning = self.showwarning
        handler = LogHandler(self)
        root = logging.getLogger()
        root.addHandler(handler)
        try:
            yield
        finally:
            root.removeHandler(handler)
            warnings.showwarning = previous


class LogHandler(logging.Handler):
    def __init__(self, messages: Messages) -> None:
        super().__init__(logging.WARNING)
        self.messages = messages

    def emit(self, record: logging.LogRecord) -> None:
        try:
            self.messages.warn(f"{record.name}: {record.getMessage()}")
        except Exception:  # a log message that cannot be formatted is not worth a crash
            self.handleError(record)
