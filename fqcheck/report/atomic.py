"""Atomic replacement of a report directory, and the rule that keeps it from destroying.

**What may be replaced.** ``--out`` is replaced only when it does not exist, is empty, or
holds an fqcheck report and nothing else: the marker file ``MARKER`` (which every report
directory gets) and the report's own files. A report written before the marker existed
(the three report files and a ``results.json`` that starts as fqcheck writes it) counts
too. Anything else in the directory (flight data, specs, notes, a file system root) is
an error naming ``--out`` and what is there, before any work is done, and again just
before the swap.

**How.** A run writes everything into a fresh temporary directory beside the target and
swaps it into place at the very end, so a run that is killed or fails at any point
leaves the previous report complete. On Linux the swap is one
``renameat2(RENAME_EXCHANGE)`` system call (both directories always exist); elsewhere it
falls back to two renames, whose only window leaves the previous report intact as
``<dir>.previous``. SIGINT is held back during the swap itself, so an interrupt lands
either before it (the previous report is intact) or after it (``committed`` says so).

The temporary directory is ``.<dir>.tmp-<pid>-<random>`` (hidden). A run killed before
or during the swap can leave one behind (holding the unfinished new report, or the old
one being deleted); the next successful run into the same directory removes every such
directory whose process is gone.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import os
import re
import shutil
import signal
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

from fqcheck.errors import ReportError

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2

#: The file that marks a directory as an fqcheck report (fqcheck may replace it).
MARKER = ".fqcheck-report"
MARKER_TEXT = ("This directory holds a report written by fqcheck. `fqcheck run` replaces it "
               "as a whole:\nkeep nothing else here.\n")
#: The files a report directory holds besides the marker (``.fqcheck-run.json``: what a
#: programme's report depends on, ``fqcheck.programme``).
REPORT_FILES = ("report.pdf", "report.html", "results.json", ".fqcheck-run.json")
_LEGACY_JSON = re.compile(rb'^\{\s*"schema_version": \d+,\s*"fqcheck_version": "')
_HINT = "give --out a new or empty directory, or the directory of an earlier fqcheck report"

#: Report directories (resolved) this process has swapped into place.
committed: set[Path] = set()


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two existing paths; False when the platform cannot."""
    libc_name = ctypes.util.find_library("c")
    if not libc_name:
        return False
    try:
        libc = ctypes.CDLL(libc_name, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_uint]
    rc = renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    return rc == 0


def _error(out_dir: Path, message: str, hint: str | None = _HINT) -> ReportError:
    return ReportError(message, file=str(out_dir), key="--out", hint=hint)


def resolved(out_dir: Path) -> Path:
    """``out_dir`` with every link resolved; a ReportError for a link loop or a name the
    file system refuses."""
    try:
        return out_dir.resolve()
    except RuntimeError:  # Python 3.11: "Symlink loop from ..."
        raise _error(out_dir, "cannot use the report directory: a loop of symbolic links",
                     "choose another directory with --out") from None
    except OSError as exc:
        raise _error(out_dir, f"cannot use the report directory: {exc.strerror or exc}",
                     "choose another directory with --out") from None


def _listing(names: list[str]) -> str:
    shown = sorted(names)[:4]
    more = len(names) - len(shown)
    return ", ".join(repr(n) for n in shown) + (f" and {more} more" if more else "")


def holds_report(out_dir: Path) -> bool:
    """True if ``out_dir`` is a directory holding an fqcheck report and nothing else."""
    try:
        names = os.listdir(out_dir)
    except OSError:
        return False
    return bool(names) and _is_report(out_dir, names)


def _is_report(out_dir: Path, names: list[str]) -> bool:
    if set(names) - {MARKER, *REPORT_FILES}:
        return False
    if MARKER in names:
        return (out_dir / MARKER).is_file()
    try:  # written before the marker existed: results.json as fqcheck starts it
        with open(out_dir / "results.json", "rb") as f:
            return bool(_LEGACY_JSON.match(f.read(256)))
    except OSError:
        return False


def check_replaceable(out_dir: Path) -> None:
    """ReportError unless ``out_dir`` is absent, empty or an fqcheck report (module rule)."""
    target = resolved(out_dir)
    try:
        if not target.exists():
            return
        if not target.is_dir():
            raise _error(out_dir, f"{out_dir} exists and is not a directory")
        names = os.listdir(target)
    except OSError as exc:
        raise _error(out_dir, f"cannot use the report directory: {exc.strerror or exc}",
                     "choose another directory with --out") from None
    if target == target.parent:
        raise _error(out_dir, f"{target} is the root of the file system; fqcheck does not "
                     "replace it")
    if not names or _is_report(target, names):
        return
    foreign = [n for n in names if n not in (MARKER, *REPORT_FILES)] or names
    raise _error(out_dir, f"{out_dir} holds {_listing(foreign)}, which fqcheck did not "
                 "write; it replaces only an empty directory or its own report (marked by "
                 f"{MARKER})")


def _check_writable(out_dir: Path) -> Path:
    parent = resolved(out_dir).parent
    try:
        probe = parent
        while not probe.exists():
            probe = probe.parent
        is_dir = probe.is_dir()
        writable = os.access(probe, os.W_OK | os.X_OK)
    except OSError as exc:  # e.g. a name longer than the file system allows
        raise _error(out_dir, f"cannot use the report directory: {exc.strerror or exc}",
                     "choose another directory with --out") from None
    if not is_dir:
        raise _error(out_dir, f"cannot write the report: {probe} is a file, not a directory",
                     "choose another directory with --out")
    if not writable:
        raise _error(out_dir, f"cannot write the report: {probe} is not writable",
                     "choose another directory with --out")
    check_replaceable(out_dir)
    return parent


def check_output_dir(out_dir: Path) -> None:
    """Raise ReportError now (before any work) if ``out_dir`` cannot be written or may not
    be replaced."""
    _check_writable(out_dir)


@contextlib.contextmanager
def _sigint_held() -> Iterator[None]:
    """Hold SIGINT back (it is delivered when the block ends), where the platform can."""
    can = hasattr(signal, "pthread_sigmask") and threading.current_thread() is \
        threading.main_thread()
    if can:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        if can:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextlib.contextmanager
def atomic_directory(out_dir: Path) -> Iterator[Path]:
    """Yield a temporary directory (holding the marker); on normal exit it replaces
    ``out_dir`` atomically.

    On an exception the temporary directory is removed and ``out_dir`` is untouched.
    """
    parent = _check_writable(out_dir)
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f"{_tmp_prefix(out_dir)}{os.getpid()}-",
                                    dir=parent))
    except OSError as exc:
        raise _error(out_dir, f"cannot create the report directory: {exc.strerror}",
                     None) from None
    try:
        (tmp / MARKER).write_text(MARKER_TEXT, encoding="utf-8")
        yield tmp
        os.chmod(tmp, 0o755)
        check_replaceable(out_dir)  # again: files may have appeared during the run
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    target = resolved(out_dir)
    with _sigint_held():
        if target.exists():
            if not _exchange(tmp, target):
                previous = target.with_name(target.name + ".previous")
                shutil.rmtree(previous, ignore_errors=True)
                os.rename(target, previous)
                os.rename(tmp, target)
                tmp = previous
        else:
            os.rename(tmp, target)
            tmp = Path()
        committed.add(target)
    if tmp != Path():
        shutil.rmtree(tmp, ignore_errors=True)  # now holds the old report
    _remove_stale(parent, out_dir)


def _tmp_prefix(out_dir: Path) -> str:
    return f".{resolved(out_dir).name}.tmp-"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def _remove_stale(parent: Path, out_dir: Path) -> None:
    """Remove temporary report directories left by killed runs (their pid is gone)."""
    prefix = _tmp_prefix(out_dir)
    for entry in parent.iterdir():
        if not entry.name.startswith(prefix) or not entry.is_dir() or entry.is_symlink():
            continue
        pid_text = entry.name[len(prefix):].split("-", 1)[0]
        if pid_text.isdigit() and int(pid_text) != os.getpid() and _alive(int(pid_text)):
            continue  # a run still writing
        shutil.rmtree(entry, ignore_errors=True)
