"""MATLAB .mat: v4/v5/v7 through ``scipy.io.loadmat``, v7.3 (HDF5) through h5py.

Variables by name; ``name[:, k]`` is column k (0-based) of a matrix, e.g.
SIDPAC's ``fdata[:, 5]``; ``s.f`` is field ``f`` of struct ``s``.  v7.3 files
store arrays transposed (MATLAB is column-major); they are transposed back, so
both versions address the same MATLAB matrix the same way.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import h5py
import numpy as np

from fqcheck.data.readers._common import missing, one_line, split_address, to_vector
from fqcheck.errors import DataError


class MatTable:
    def __init__(self, path: Path) -> None:
        self.path = path
        self._h5: h5py.File | None = None
        self._vars: dict[str, Any] = {}
        if h5py.is_hdf5(str(path)):
            try:
                self._h5 = h5py.File(path, "r")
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
                if isinstance(obj, h5py.Dataset) and not n.startswith("#"):
                    out.append(n.replace("/", "."))

            self._h5.visititems(add)
            return out
        return list(self._vars)

    def get(self, variable: str) -> np.ndarray:
        name, col = split_address(variable)
        if self._h5 is not None:
            key = name.replace(".", "/")
            obj = self._h5.get(key)
            if not isinstance(obj, h5py.Dataset):
                raise missing(self.path, "variable", name, self.names())
            arr = np.asarray(obj[()])
            if arr.ndim >= 2:
                arr = arr.T
            return to_vector(self.path, variable, arr, col)
        node: Any = self._vars
        for part in name.split("."):
            if not isinstance(node, dict) or part not in node:
                raise missing(self.path, "variable", name, self.names())
            node = node[part]
        return to_vector(self.path, variable, np.asarray(node), col)

    def close(self) -> None:
        if self._h5 is not None:
            self._h5.close()
