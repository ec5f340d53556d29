"""Shared pieces of the readers: the table interface, column addressing, suggestions."""

from __future__ import annotations

import difflib
import importlib
import re
from collections.abc import Iterable
from pathlib import Path
from types import ModuleType
from typing import Protocol

import numpy as np

from fqcheck.errors import DataError

# "fdata[:, 5]": column 5 (0-based) of the matrix fdata
COLUMN_RE = re.compile(r"^(?P<name>.+?)\s*\[\s*:\s*,\s*(?P<col>-?\d+)\s*\]$")

#: The most samples a variable may hold (5.5 h at 1 kHz); a file declaring more is refused
#: before anything is read (an HDF5 dataset can declare terabytes it does not hold).
MAX_SAMPLES = 20_000_000


class Table(Protocol):
    """An opened data file: variable names and 1-D float arrays by name."""

    path: Path

    def names(self) -> list[str]: ...

    def get(self, variable: str) -> np.ndarray: ...

    def close(self) -> None: ...


def optional_module(name: str, extra: str, path: Path, what: str) -> ModuleType:
    """Import the optional dependency ``name`` (installed by ``pip install 'fqcheck[extra]'``)
    or raise a DataError naming the extra to install."""
    try:
        return importlib.import_module(name)
    except ImportError:
        raise DataError(
            f"reading {what} needs the optional package {name}, which is not installed",
            file=path,
            key="file",
            hint=f"pip install 'fqcheck[{extra}]'",
        ) from None


def one_line(text: object) -> str:
    return " ".join(str(text).split())


def suggest(name: str, valid: Iterable[str]) -> str | None:
    valid = list(valid)
    close = difflib.get_close_matches(name, valid, n=1, cutoff=0.6)
    if close:
        return f"did you mean {close[0]!r}?"
    if valid:
        shown = ", ".join(valid[:15]) + (", ..." if len(valid) > 15 else "")
        return f"available: {shown}"
    return None


def check_size(path: Path, variable: str, n_values: int) -> None:
    """A DataError if a variable would read more than MAX_SAMPLES values."""
    if n_values > MAX_SAMPLES:
        raise DataError(f"variable {variable!r} declares {n_values} values; fqcheck reads at "
                        f"most {MAX_SAMPLES:,} per variable", file=path)


def check_numeric(path: Path, variable: str, dtype: np.dtype) -> None:
    """A DataError unless ``dtype`` is real numbers (checked before reading the data)."""
    if dtype.kind not in "biuf":
        kind = "complex" if dtype.kind == "c" else f"non-numeric ({dtype})"
        raise DataError(f"variable {variable!r} is {kind}, not real numbers", file=path)


def missing(path: Path, what: str, name: str, valid: Iterable[str]) -> DataError:
    return DataError(f"no {what} {name!r}", file=path, hint=suggest(name, valid))


def split_address(variable: str) -> tuple[str, int | None]:
    """'fdata[:, 5]' -> ('fdata', 5); 'q' -> ('q', None)."""
    m = COLUMN_RE.match(variable)
    if m is None:
        return variable, None
    return m.group("name"), int(m.group("col"))


def to_vector(path: Path, variable: str, arr: np.ndarray, col: int | None) -> np.ndarray:
    """A numeric array as a 1-D float vector; ``col`` picks a column of a matrix (0-based)."""
    check_numeric(path, variable, arr.dtype)
    check_size(path, variable, int(arr.shape[0]) if col is not None and arr.ndim == 2
               else int(arr.size))
    arr = np.asarray(arr, dtype=float)
    if col is not None:
        if arr.ndim != 2:
            raise DataError(f"variable {variable!r} has shape {arr.shape}; [:, k] needs a "
                            "matrix", file=path)
        if not 0 <= col < arr.shape[1]:
            raise DataError(f"column {col} out of range: {variable.split('[')[0].strip()!r} "
                            f"has {arr.shape[1]} columns (0-based: 0 to {arr.shape[1] - 1})",
                            file=path)
        return arr[:, col].copy()
    squeezed = np.squeeze(arr)
    if squeezed.ndim == 1:
        return squeezed.copy()
    if squeezed.ndim == 0:
        raise DataError(f"variable {variable!r} is a scalar, not a time history", file=path)
    shape = "x".join(str(n) for n in arr.shape)
    raise DataError(f"variable {variable!r} is a {shape} matrix, not a vector", file=path,
                    hint=f"address a column as {variable}[:, k] (k 0-based)")
