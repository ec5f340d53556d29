"""HDF5 through h5py: variables are dataset paths (``flight/q`` or ``/flight/q``),
``path[:, k]`` is column k (0-based) of a 2-D dataset (no transposition)."""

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
from fqcheck.errors import DataError


class Hdf5Table:
    def __init__(self, path: Path) -> None:
        self.path = path
        self._h5: Any = optional_module("h5py", "hdf5", path, "HDF5 files")
        try:
            self._f = self._h5.File(path, "r")
        except OSError as exc:
            raise DataError(f"not a readable HDF5 file ({one_line(exc)})", file=path) from None

    def names(self) -> list[str]:
        out: list[str] = []
        self._f.visititems(lambda n, o: out.append(n) if isinstance(o, self._h5.Dataset) else None)
        return out

    def get(self, variable: str) -> np.ndarray:
        name, col = split_address(variable)
        obj = self._f.get(name.lstrip("/") or "/")
        if not isinstance(obj, self._h5.Dataset):
            raise missing(self.path, "dataset", name, self.names())
        try:
            arr = np.asarray(obj[()])
        except (OSError, TypeError, ValueError) as exc:
            raise DataError(f"cannot read dataset {name!r} ({one_line(exc)})",
                            file=self.path) from None
        return to_vector(self.path, variable, arr, col)

    def close(self) -> None:
        self._f.close()
