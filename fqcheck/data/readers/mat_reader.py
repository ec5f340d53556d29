"""MATLAB .mat: v4/v5/v7 through ``scipy.io.loadmat``, v7.3 (HDF5) through h5py.

Variables by name; ``name[:, k]`` is column k (0-based) of a matrix, e.g.
SIDPAC's ``fdata[:, 5]``; ``s.f`` is field ``f`` of struct ``s``.  v7.3 files
store arrays transposed (MATLAB is column-major); they are transposed back, so
both versions address the same MATLAB matrix the same way.  A v7.3 file is HDF5 and
follows the HDF5 reader's rules: no external links, external storage or virtual
datasets unless allowed, declared sizes checked before reading.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from fqcheck.data.readers._common import (
    missing,
    one_line,
    optional_module,
    split_address,
    to_vector,
)
from fqcheck.data.readers.hdf5_reader import check_dataset, lookup, read_vector
from fqcheck.errors import DataError

_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def is_hdf5(path: Path) -> bool:
    """The HDF5 signature at offset 0, 512, 1024, ... (HDF5 File Format Specification,
    superblock; MATLAB v7.3 files put it at 512, after their text header)."""
    with open(path, "rb") as f:
        offset = 0
        while True:
            f.seek(offset)
            head = f.read(8)
            if len(head) < 8:
                return False
            if head == _HDF5_SIGNATURE:
                return True
            offset = 512 if offset == 0 else 2 * offset


class MatTable:
    def __init__(self, path: Path, allow_external: bool = False) -> None:
        self.path = path
        self.allow_external = allow_external
        self._h5: Any = None
        self._vars: dict[str, Any] = {}
        if is_hdf5(path):
            self._h5py: Any = optional_module("h5py", "hdf5", path, "MATLAB v7.3 files")
            try:
                self._h5 = self._h5py.File(path, "r")
            except OSError as exc:
                raise DataError(f"cannot open the MATLAB v7.3 file: {one_line(exc)}",
                                file=path) from None
            return
        from scipy.io import loadmat

        try:
            self._vars = {k: v for k, v in loadmat(path, simplify_cells=True).items()
                          if not k.startswith("__")}
        except Exception as exc:  # scipy raises ValueError, TypeError, MatReadError, ...
            raise DataError(f"not a readable MATLAB .mat file ({one_line(exc)})",
                            file=path) from None

    def names(self) -> list[str]:
        if self._h5 is not None:
            out: list[str] = []

            def add(n: str, obj: object) -> None:
                if isinstance(obj, self._h5py.Dataset) and not n.startswith("#"):
                    out.append(n.replace("/", "."))

            self._h5.visititems(add)
            return out
        return list(self._vars)

    def get(self, variable: str) -> np.ndarray:
        name, col = split_address(variable)
        if self._h5 is not None:
            key = name.replace(".", "/")
            try:
                obj = lookup(self._h5py, self._h5, key, self.path, self.allow_external,
                             what="variable")
            except DataError:
                raise
            except Exception as exc:
                raise DataError(f"cannot open variable {name!r} ({one_line(exc)})",
                                file=self.path) from None
            if not isinstance(obj, self._h5py.Dataset):
                raise missing(self.path, "variable", name, self.names())
            check_dataset(obj, name, self.path, self.allow_external)
            return read_vector(obj, name, variable, self.path, col, transposed=True)
        node: Any = self._vars
        for part in name.split("."):
            if not isinstance(node, dict) or part not in node:
                raise missing(self.path, "variable", name, self.names())
            node = node[part]
        return to_vector(self.path, variable, np.asarray(node), col)

    def close(self) -> None:
        if self._h5 is not None:
            self._h5.close()
