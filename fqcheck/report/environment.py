"""The environment variables the report reads, parsed in one place: the CLI checks them
before any work (a bad one is exit 2 naming it), the report uses them.

- ``SOURCE_DATE_EPOCH``: the date stamped into the report (reproducible-builds
  convention): whole seconds since 1970-01-01 UTC, 0 to 253402300799 (9999-12-31).
- ``FQCHECK_JOBS``: processes for identification, fits and the report's figures (1 =
  serial, in this process), a whole number >= 1.
"""

from __future__ import annotations

import os
import re

from fqcheck.errors import ReportError

MAX_EPOCH = 253_402_300_799  # 9999-12-31T23:59:59Z, the last second datetime can hold
MAX_JOBS = 1024


def source_date_epoch() -> int | None:
    """``SOURCE_DATE_EPOCH`` as an int, None when unset or empty."""
    raw = os.environ.get("SOURCE_DATE_EPOCH", "")
    if not raw.strip():
        return None
    text = raw.strip()
    if not re.fullmatch(r"[0-9]{1,12}", text) or int(text) > MAX_EPOCH:
        raise ReportError(f"{raw[:40]!r} is not a Unix time (whole seconds "
                          f"since 1970-01-01 UTC, 0 to {MAX_EPOCH})", key="SOURCE_DATE_EPOCH",
                          hint="unset it, or give e.g. 1700000000")
    return int(text)


def jobs() -> int | None:
    """``FQCHECK_JOBS`` as an int, None when unset or empty."""
    raw = os.environ.get("FQCHECK_JOBS", "").strip()
    if not raw:
        return None
    if not re.fullmatch(r"[0-9]{1,6}", raw):
        raise ReportError(f"{raw[:40]!r} is not a whole number", key="FQCHECK_JOBS")
    n = int(raw)
    if not 1 <= n <= MAX_JOBS:
        raise ReportError(f"{raw!r} must be 1 to {MAX_JOBS}", key="FQCHECK_JOBS")
    return n


def check() -> None:
    """Raise ReportError for a malformed variable (the CLI calls this before any work)."""
    source_date_epoch()
    jobs()
