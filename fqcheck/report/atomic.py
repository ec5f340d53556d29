"""Atomic replacement of a report directory.

A run writes everything into a fresh temporary directory beside the target and
swaps it into place at the very end, so a run that is killed or fails at any
point leaves the previous report complete. On Linux the swap is one
``renameat2(RENAME_EXCHANGE)`` system call (both directories always exist); elsewhere it
falls back to two renames, whose only window leaves the previous report intact
as ``<dir>.previous``.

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
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from fqcheck.errors import ReportError

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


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


def _check_writable(out_dir: Path) -> Path:
    parent = out_dir.resolve().parent
    probe = parent
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir():
        raise ReportError(
            f"cannot write the report: {probe} is a file, not a directory",
            file=str(out_dir),
            key="--out",
            hint="choose another directory with --out",
        )
    if not os.access(probe, os.W_OK | os.X_OK):
        raise ReportError(
            f"cannot write the report: {probe} is not writable",
            file=str(out_dir),
            key="--out",
            hint="choose another directory with --out",
        )
    if out_dir.exists() and not out_dir.is_dir():
        raise ReportError(f"{out_dir} exists and is not a directory", file=str(out_dir),
                          key="--out")
    return parent


def check_output_dir(out_dir: Path) -> None:
    """Raise ReportError now (before any work) if ``out_dir`` cannot be written."""
    _check_writable(out_dir)


@contextlib.contextmanager
def atomic_directory(out_dir: Path) -> Iterator[Path]:
    """Yield a temporary directory; on normal exit it replaces ``out_dir`` atomically.

    On an exception the temporary directory is removed and ``out_dir`` is untouched.
    """
    parent = _check_writable(out_dir)
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f"{_tmp_prefix(out_dir)}{os.getpid()}-",
                                    dir=parent))
    except OSError as exc:
        raise ReportError(f"cannot create the report directory: {exc.strerror}",
                          file=str(out_dir), key="--out") from None
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    os.chmod(tmp, 0o755)
    target = out_dir.resolve()
    if target.exists():
        if not _exchange(tmp, target):
            previous = target.with_name(target.name + ".previous")
            shutil.rmtree(previous, ignore_errors=True)
            os.rename(target, previous)
            os.rename(tmp, target)
            tmp = previous
        shutil.rmtree(tmp, ignore_errors=True)  # now holds the old report
    else:
        os.rename(tmp, target)
    _remove_stale(parent, out_dir)


def _tmp_prefix(out_dir: Path) -> str:
    return f".{out_dir.name}.tmp-"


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
