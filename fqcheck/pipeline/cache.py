"""A content-addressed cache of the expensive stage results (frequency responses, fits).

An entry's key is the SHA-256 of everything its result depends on: fqcheck's version and
the SHA-256 of its own source (so a changed fqcheck, released or not, never reads an
older build's entries), the stage, the bytes of the time histories (or responses) it reads
and the spec's parameters that affect it, serialised canonically (``key``). The result
is stored pickled in ``DIR/<2 hex>/<64 hex>.pkl`` behind a header of a magic string and
the SHA-256 of the payload:

- a write goes to a temporary file in the same directory and is moved into place with
  ``os.replace`` (atomic on POSIX and Windows): a concurrent reader sees the old entry,
  the new one or none, never a part;
- a read checks the magic and the digest: a torn or corrupted entry (a killed run, a full
  disk, a hand edit) is a miss, removed and recomputed;
- two runs computing the same entry write the same bytes; the last replace wins.

The default directory is ``$FQCHECK_CACHE_DIR``, else ``$XDG_CACHE_HOME/fqcheck``, else
``~/.cache/fqcheck``. A cached result is the result the stage would compute: the test
suite runs campaigns with and without the cache and compares results.json byte for byte.
The cache holds pickles of fqcheck's own objects: point it only at a directory you own.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import os
import pickle
import tempfile
import warnings
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from fqcheck import __version__

MAGIC = b"fqcheck-cache-1\n"
T = TypeVar("T")


def default_directory() -> Path:
    """``$FQCHECK_CACHE_DIR``, else ``$XDG_CACHE_HOME/fqcheck``, else ``~/.cache/fqcheck``."""
    explicit = os.environ.get("FQCHECK_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME")
    return Path(base) / "fqcheck" if base else Path.home() / ".cache" / "fqcheck"


def array_digest(*arrays: np.ndarray) -> str:
    """SHA-256 of arrays' dtypes, shapes and bytes (C order)."""
    h = hashlib.sha256()
    for a in arrays:
        arr = np.ascontiguousarray(a)
        h.update(f"{arr.dtype.str}{arr.shape}".encode())
        h.update(arr.tobytes())
    return h.hexdigest()


def _canonical(obj: Any) -> Any:
    if isinstance(obj, Mapping):
        return {str(k): _canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if isinstance(obj, list | tuple):
        return [_canonical(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return {"array": array_digest(obj)}
    if isinstance(obj, float):
        return repr(obj)  # every bit, and NaN/inf as text
    if isinstance(obj, int | str | bool) or obj is None:
        return obj
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"cannot key the cache on a {type(obj).__name__}")


@functools.cache
def code_version() -> str:
    """fqcheck's version and the SHA-256 of every module of the installed package."""
    root = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        h.update(path.relative_to(root).as_posix().encode())
        h.update(path.read_bytes())
    return f"{__version__}+{h.hexdigest()[:16]}"


def key(stage: str, parts: Mapping[str, Any]) -> str:
    """The entry key of ``stage`` for ``parts`` (with fqcheck's code version)."""
    doc = {"fqcheck": code_version(), "stage": stage, "parts": _canonical(parts)}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


class StageCache:
    """Stage results by key in ``directory``; ``None`` turns the cache off (every
    ``get_or_compute`` computes). Counts hits and misses for the progress display."""

    def __init__(self, directory: Path | None) -> None:
        self.directory = directory
        self.hits = 0
        self.misses = 0

    def _path(self, k: str) -> Path:
        assert self.directory is not None
        return self.directory / k[:2] / f"{k}.pkl"

    def get(self, k: str) -> object | None:
        """The stored result of key ``k``, or None (absent, torn or corrupt)."""
        if self.directory is None:
            return None
        path = self._path(k)
        try:
            blob = path.read_bytes()
        except OSError:
            return None
        head, digest, payload = blob[: len(MAGIC)], blob[len(MAGIC): len(MAGIC) + 32], \
            blob[len(MAGIC) + 32:]
        if head != MAGIC or hashlib.sha256(payload).digest() != digest:
            self._discard(path)
            return None
        try:
            return pickle.loads(payload)
        except Exception:  # an entry of another build's classes: a miss
            self._discard(path)
            return None

    def put(self, k: str, value: object) -> None:
        """Store ``value`` under ``k`` atomically; a failure to write is not an error (the
        result is in hand; the next run computes it again)."""
        if self.directory is None:
            return
        path = self._path(k)
        try:
            payload = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".pkl")
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(MAGIC + hashlib.sha256(payload).digest() + payload)
                os.replace(tmp, path)
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
        except (OSError, pickle.PicklingError, TypeError, AttributeError):
            return

    def get_or_compute(self, stage: str, parts: Mapping[str, Any],
                       compute: Callable[[], T],
                       keep: Callable[[T], bool] | None = None) -> T:
        """The cached result of ``stage`` for ``parts``, or ``compute()``, then stored
        unless ``keep`` says no (a failed fit is computed again next time)."""
        if self.directory is None:
            return compute()
        k = key(stage, parts)
        hit = self.get(k)
        if hit is not None:
            self.hits += 1
            return hit  # type: ignore[return-value]
        self.misses += 1
        with recorded_warnings() as caught:
            value = compute()
        for w in caught:  # passed on, for the stage to report (pipeline.run)
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
        # a result that warned is computed again each time, with its warning; a failed fit too
        if not caught and (keep is None or keep(value)):
            self.put(k, value)
        return value

    @staticmethod
    def _discard(path: Path) -> None:
        with contextlib.suppress(OSError):
            path.unlink()


NO_CACHE = StageCache(None)


@contextlib.contextmanager
def recorded_warnings() -> Iterator[list[warnings.WarningMessage]]:
    """The warnings raised in the block, every RuntimeWarning and UserWarning each time
    (the stages report them as findings: ``pipeline.run``)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RuntimeWarning)
        warnings.simplefilter("always", UserWarning)
        yield caught
