"""Provenance a signature can rest on: when the run was made, and from which commits.

``run_provenance(spec_path)`` is taken when a run starts: the time (UTC), and for the
spec's git repository and fqcheck's own source tree (an editable install) the commit and
whether the work tree differs from it (``git status --porcelain --untracked-files=no``;
"dirty": a tracked file is modified). No git, or not a repository: those keys are absent.

``document_datetime`` is the date printed on the report and stamped into the PDF/HTML
metadata: ``SOURCE_DATE_EPOCH`` when set (the reproducible-builds convention: identical
bytes from identical inputs), else the run's start. Under ``SOURCE_DATE_EPOCH`` the run
time recorded is that date too, so results.json is reproducible as well.
"""

from __future__ import annotations

import subprocess
from collections.abc import Mapping
from datetime import UTC, datetime
from pathlib import Path

from fqcheck.report import environment

ISO = "%Y-%m-%dT%H:%M:%SZ"


def source_date_epoch() -> datetime | None:
    """``SOURCE_DATE_EPOCH`` as a UTC datetime, None when unset; a bad value is bad input
    (``report.environment``)."""
    epoch = environment.source_date_epoch()
    return None if epoch is None else datetime.fromtimestamp(epoch, tz=UTC)


def _git(cwd: Path, *args: str) -> str | None:
    try:
        out = subprocess.run(["git", "-C", str(cwd), *args], capture_output=True, text=True,
                             timeout=5, check=False, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 else None


def git_state(path: Path) -> dict[str, str]:
    """{"commit", "dirty", "file_modified"} of the git work tree holding ``path``
    (``file_modified``: ``path`` itself differs from the commit or is untracked); {}
    outside a repository."""
    path = Path(path).resolve()
    where = path if path.is_dir() else path.parent
    commit = _git(where, "rev-parse", "HEAD")
    if not commit:
        return {}
    status = _git(where, "status", "--porcelain", "--untracked-files=no")
    out = {"commit": commit, "dirty": "yes" if status else "no"}
    if path.is_file():
        own = _git(where, "status", "--porcelain", "--", path.name)
        out["file_modified"] = "yes" if own else "no"
    return out


def run_provenance(spec_path: Path) -> dict[str, str]:
    """The run's start time and the git state of the spec and of fqcheck's source."""
    when = source_date_epoch() or datetime.now(UTC).replace(microsecond=0)
    out = {"started": when.strftime(ISO)}
    for prefix, path in (("spec", Path(spec_path)), ("fqcheck", Path(__file__).parents[1])):
        for key, value in git_state(path).items():
            if prefix == "fqcheck" and key == "file_modified":
                continue
            out[f"{prefix}_{key}"] = value
    return out


def document_datetime(provenance: Mapping[str, str]) -> datetime:
    """``SOURCE_DATE_EPOCH`` when set, else the run's start, else now (UTC)."""
    fixed = source_date_epoch()
    if fixed is not None:
        return fixed
    started = provenance.get("started", "")
    try:
        return datetime.strptime(started, ISO).replace(tzinfo=UTC)
    except ValueError:
        return datetime.now(UTC).replace(microsecond=0)


def commit_text(provenance: Mapping[str, str], prefix: str) -> str:
    """``3f2c1a9b0d1e (dirty)`` or "" when not in a repository."""
    commit = provenance.get(f"{prefix}_commit", "")
    if not commit:
        return ""
    flags = []
    if provenance.get(f"{prefix}_dirty") == "yes":
        flags.append("work tree modified")
    if provenance.get(f"{prefix}_file_modified") == "yes":
        flags.append("this file modified or untracked")
    return commit[:12] + (f" ({'; '.join(flags)})" if flags else "")
