"""CSV: one header row of column names, then numbers.

Delimiter: ',' (else ';' or a tab if the header has no comma).  Leading lines
starting with '#' are comments.  Cells are parsed with Python's ``float`` (so
``nan``/``inf`` are read, and rejected later by the time-history checks).  A file of more
than ``MAX_CSV_BYTES``, a field longer than the csv module's limit (128 KiB) or more than
``MAX_SAMPLES`` rows is refused.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from fqcheck.data.readers._common import MAX_SAMPLES, missing
from fqcheck.errors import DataError

MAX_CSV_BYTES = 2 << 30


class CsvTable:
    def __init__(self, path: Path, allow_external: bool = False) -> None:
        self.path = path
        size = path.stat().st_size
        with open(path, "rb") as f:  # bounded: /proc and device files report size 0
            raw = f.read(MAX_CSV_BYTES + 1) if size <= MAX_CSV_BYTES else b""
        if size > MAX_CSV_BYTES or len(raw) > MAX_CSV_BYTES:
            raise DataError(f"the CSV file is more than {MAX_CSV_BYTES:,} bytes; fqcheck "
                            "reads no more", file=path, hint="store a record this large as "
                            "HDF5 or Parquet")
        if b"\x00" in raw[:65536]:
            raise DataError("not a CSV text file (binary content: NUL bytes)", file=path)
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise DataError(f"not a UTF-8 CSV text file (bad byte at offset {exc.start})",
                            file=path) from None
        lines = text.splitlines()
        first = 0
        while first < len(lines) and (not lines[first].strip() or
                                      lines[first].lstrip().startswith("#")):
            first += 1
        if first >= len(lines):
            raise DataError("the CSV file is empty (no header row)", file=path)
        header_line = lines[first]
        delim = "," if "," in header_line else (";" if ";" in header_line else
                                                 ("\t" if "\t" in header_line else ","))
        if len(lines) - first - 1 > MAX_SAMPLES:
            raise DataError(f"the CSV file has {len(lines) - first - 1:,} rows; fqcheck reads "
                            f"at most {MAX_SAMPLES:,}", file=path)
        reader = csv.reader(lines[first:], delimiter=delim)
        try:
            rows = list(reader)
        except csv.Error as exc:  # e.g. a field over csv.field_size_limit() (128 KiB)
            raise DataError(f"line {first + reader.line_num}: {exc}", file=path) from None
        header = [h.strip() for h in rows[0]]
        self._header_lineno = first + 1
        seen: set[str] = set()
        for i, h in enumerate(header):
            if not h:
                raise DataError(f"header column {i + 1} has no name (line {first + 1})",
                                file=path)
            if h in seen:
                raise DataError(f"column name {h!r} appears twice in the header "
                                f"(line {first + 1})", file=path)
            seen.add(h)
        self._header = header
        # (file line number, cells); blank lines are skipped
        self._rows: list[tuple[int, list[str]]] = []
        for k, cells in enumerate(rows[1:], start=first + 2):
            if not cells or all(not c.strip() for c in cells):
                continue
            if len(cells) != len(header):
                raise DataError(f"line {k} has {len(cells)} fields, the header has "
                                f"{len(header)} (ragged row)", file=path)
            self._rows.append((k, cells))
        if not self._rows:
            raise DataError("the CSV file has a header but no data rows", file=path)

    def names(self) -> list[str]:
        return list(self._header)

    def get(self, variable: str) -> np.ndarray:
        if variable not in self._header:
            raise missing(self.path, "column", variable, self._header)
        j = self._header.index(variable)
        cells = [row[j] for _, row in self._rows]
        try:
            return np.array(cells, dtype=float)
        except ValueError:
            pass
        for n, (lineno, row) in enumerate(self._rows):
            try:
                float(row[j])
            except ValueError:
                what = "an empty cell" if not row[j].strip() else f"{row[j].strip()[:40]!r}"
                raise DataError(f"data row {n + 1} (line {lineno}), column {variable!r}: "
                                f"{what} is not a number", file=self.path) from None
        raise AssertionError("unreachable")  # pragma: no cover

    def close(self) -> None:
        pass
