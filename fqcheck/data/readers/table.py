"""read_table / open_table: one interface over CSV, MATLAB .mat, HDF5 and Parquet."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from fqcheck.data.readers._common import Table, one_line
from fqcheck.errors import DataError

FORMATS = ("csv", "mat", "hdf5", "parquet")
EXTENSIONS = {".csv": "csv", ".mat": "mat", ".h5": "hdf5", ".hdf5": "hdf5", ".he5": "hdf5",
              ".parquet": "parquet", ".pq": "parquet"}
# format -> (module, class); a reader's module is imported when its format is first read,
# so a CSV campaign never loads h5py or pyarrow (~0.1 s of start-up)
_TABLES: dict[str, tuple[str, str]] = {
    "csv": ("csv_reader", "CsvTable"), "mat": ("mat_reader", "MatTable"),
    "hdf5": ("hdf5_reader", "Hdf5Table"), "parquet": ("parquet_reader", "ParquetTable")}


def _table_class(fmt: str) -> Callable[[Path, bool], Table]:
    module, name = _TABLES[fmt]
    cls: Callable[[Path, bool], Table] = getattr(
        importlib.import_module(f"fqcheck.data.readers.{module}"), name)
    return cls


def detect_format(path: str | Path, format: str | None = None) -> str:
    """``format`` if given, else from the extension (.csv .mat .h5/.hdf5 .parquet)."""
    p = Path(path)
    if format is not None:
        if format not in FORMATS:
            raise DataError(f"unknown format {format!r}; one of {', '.join(FORMATS)}",
                            file=p, key="format")
        return format
    fmt = EXTENSIONS.get(p.suffix.lower())
    if fmt is None:
        raise DataError(f"cannot tell the format from the extension {p.suffix!r}", file=p,
                        key="format", hint="give format: csv|mat|hdf5|parquet")
    return fmt


def reader_libraries(path: str | Path, format: str | None = None) -> tuple[str, ...]:
    """The distributions that read ``path`` (provenance): h5py for HDF5 and MATLAB v7.3,
    pyarrow for Parquet, scipy for MATLAB v4-v7, none beyond numpy for CSV."""
    fmt = detect_format(path, format)
    if fmt == "hdf5":
        return ("h5py",)
    if fmt == "parquet":
        return ("pyarrow",)
    if fmt == "mat":
        from fqcheck.data.readers.mat_reader import is_hdf5

        return ("h5py",) if Path(path).is_file() and is_hdf5(Path(path)) else ("scipy",)
    return ()


@contextmanager
def open_table(path: str | Path, format: str | None = None, *,
               allow_external: bool = False) -> Iterator[Table]:
    """Open a data file for reading variables one by one (``table.get(name)``).

    ``allow_external``: an HDF5 (or MATLAB v7.3) file may make the reader read other files
    (external links, external storage, virtual datasets); refused unless True."""
    p = Path(path)
    fmt = detect_format(p, format)
    try:
        exists, is_dir = p.exists(), p.is_dir()
    except OSError as exc:  # a name longer than the file system allows ...
        raise DataError(f"cannot use the data file ({one_line(exc.strerror or exc)})", file=p,
                        key="file") from None
    if not exists:
        raise DataError("data file not found", file=p, key="file")
    if is_dir:
        raise DataError("is a directory, not a data file", file=p, key="file")
    try:
        table: Table = _table_class(fmt)(p, allow_external)
    except DataError as err:  # the file opened but is not what its format says
        raise err.located(file=p, key="file") from None
    except PermissionError:
        raise DataError("permission denied reading the data file", file=p, key="file") from None
    except OSError as exc:
        raise DataError(f"cannot read the data file ({one_line(exc)})", file=p,
                        key="file") from None
    try:
        yield table
    finally:
        table.close()


def read_table(path: str | Path, format: str | None = None, *,
               variables: Sequence[str], allow_external: bool = False
               ) -> Mapping[str, np.ndarray]:
    """The named variables of a data file as 1-D float arrays, {name: values}.

    Names are CSV/Parquet column names, MATLAB variable names (``fdata[:, 5]`` for a
    column, 0-based; ``s.f`` for a struct field) or HDF5 dataset paths.
    """
    with open_table(path, format, allow_external=allow_external) as table:
        return {v: table.get(v) for v in dict.fromkeys(variables)}
