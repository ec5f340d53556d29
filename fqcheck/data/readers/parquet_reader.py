"""Parquet through pyarrow: numeric columns by name; a null cell is an error."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from fqcheck.data.readers._common import check_size, missing, one_line, optional_module
from fqcheck.errors import DataError


class ParquetTable:
    def __init__(self, path: Path, allow_external: bool = False) -> None:
        self.path = path
        pa: Any = optional_module("pyarrow", "parquet", path, "Parquet files")
        pq: Any = optional_module("pyarrow.parquet", "parquet", path, "Parquet files")
        self._pa = pa
        try:
            self._file = pq.ParquetFile(path)
        except (pa.ArrowException, OSError) as exc:
            raise DataError(f"not a readable Parquet file ({one_line(exc)})", file=path) from None
        self._names = list(self._file.schema_arrow.names)
        self._rows = int(self._file.metadata.num_rows)

    def names(self) -> list[str]:
        return list(self._names)

    def get(self, variable: str) -> np.ndarray:
        pa = self._pa
        if variable not in self._names:
            raise missing(self.path, "column", variable, self._names)
        check_size(self.path, variable, self._rows)
        try:
            col = self._file.read(columns=[variable]).column(0)
        except (pa.ArrowException, OSError) as exc:
            raise DataError(f"cannot read column {variable!r} ({one_line(exc)})",
                            file=self.path) from None
        typ = col.type
        if not (pa.types.is_integer(typ) or pa.types.is_floating(typ) or
                pa.types.is_boolean(typ)):
            raise DataError(f"column {variable!r} has type {typ}, not numbers", file=self.path)
        if col.null_count:
            first = int(np.flatnonzero(col.is_null().to_numpy(zero_copy_only=False))[0])
            raise DataError(f"column {variable!r} has {col.null_count} empty (null) cell(s), "
                            f"the first in data row {first + 1}", file=self.path)
        return np.asarray(col.to_numpy(zero_copy_only=False), dtype=float)

    def close(self) -> None:
        pass
