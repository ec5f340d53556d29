"""fqcheck's own errors: the only exceptions a user should ever see.

Every error carries where it happened (file, line, key) so the CLI can print
one line an engineer can act on, e.g.::

    specs/717_column.yaml:12: datasets.orig_cruise.channels.q.column: no column 'qq' in
    orig_cruise.csv (hint: did you mean 'q'?)

The CLI maps every ``FqcheckError`` to exit code 2 (bad input); anything else
escaping is a bug.
"""

from __future__ import annotations

from pathlib import Path


class FqcheckError(Exception):
    """Base class. ``file``/``line``/``key`` locate the cause; ``hint`` suggests a fix."""

    def __init__(
        self,
        message: str,
        *,
        file: str | Path | None = None,
        line: int | None = None,
        key: str | None = None,
        hint: str | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = str(file) if file is not None else None
        self.line = line
        self.key = key
        self.hint = hint

    def located(
        self, *, file: str | Path | None = None, line: int | None = None, key: str | None = None
    ) -> FqcheckError:
        """Fill in location fields that are still unknown; returns self for re-raising."""
        if self.file is None and file is not None:
            self.file = str(file)
        if self.line is None and line is not None:
            self.line = line
        if self.key is None and key is not None:
            self.key = key
        return self

    def __str__(self) -> str:
        where = ""
        if self.file is not None:
            where = self.file + (f":{self.line}" if self.line is not None else "") + ": "
        elif self.line is not None:
            where = f"line {self.line}: "
        key = f"{self.key}: " if self.key else ""
        hint = f" (hint: {self.hint})" if self.hint else ""
        return f"{where}{key}{self.message}{hint}"


class SpecError(FqcheckError):
    """The campaign spec is malformed or refers to something that does not exist."""


class DataError(FqcheckError):
    """A data file is missing, unreadable or fails a check (time base, finiteness, columns)."""


class FitError(FqcheckError):
    """A fit cannot be set up (unknown form or parameter, range outside the data).

    An optimizer that runs and fails to converge is *not* a FitError: it is a
    FitResult with ``converged=False`` and a reason, shown in the report.
    """


class ReportError(FqcheckError):
    """The report cannot be written where the user asked (output directory not writable,
    a bad SOURCE_DATE_EPOCH)."""


class RenderingBugError(RuntimeError):
    """A report template or figure of fqcheck itself failed: a bug or a broken
    installation, not bad input (the CLI exits 3 for it, not 2)."""
