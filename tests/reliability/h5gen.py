"""HDF5 and MATLAB v7.3 files for the untrusted-input tests, from ``csvgen.sweep_table``.

``write_h5(path, recipe)``: the sweep's ``time``, ``force`` and ``pos`` as datasets, then
one change to ``pos`` named by ``recipe["kind"]``:

- ``good``: none;
- ``external_link``: ``pos`` is an external link to ``recipe["target"]`` (a file path, as
  HDF5 stores it) at ``/pos``;
- ``external_storage``: ``pos`` keeps its bytes in the raw file ``recipe["target"]``;
- ``virtual``: ``pos`` is a virtual dataset mapped from ``recipe["target"]`` at ``/pos``;
- ``huge_shape``: ``pos`` declares 2^40 values (none written: HDF5 would make them up);
- ``huge_matrix``: ``pos`` is a 2^31 x 4 matrix (read as ``pos[:, 1]``);
- ``corrupt_chunk``: ``pos`` is gzip-chunked and one chunk's bytes are overwritten.

``mat73: true`` writes a MATLAB v7.3 file instead (a 512-byte user block, then HDF5).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from reliability.csvgen import sweep_table


def write_h5(path: Path, recipe: Mapping[str, Any]) -> Path:
    kind = recipe.get("kind", "good")
    table = sweep_table()
    pos = table["pos"]
    path.parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(path, "w", userblock_size=512 if recipe.get("mat73") else 0) as f:
        f["time"], f["force"] = table["time"], table["force"]
        target = str(recipe.get("target", ""))
        if kind == "good":
            f["pos"] = pos
        elif kind == "external_link":
            f["pos"] = h5py.ExternalLink(target, "/pos")
        elif kind == "external_storage":
            f.create_dataset("pos", shape=pos.shape, dtype="<f8",
                             external=[(target, 0, h5py.h5f.UNLIMITED)])
        elif kind == "virtual":
            layout = h5py.VirtualLayout(shape=pos.shape, dtype="f8")
            layout[:] = h5py.VirtualSource(target, "pos", shape=pos.shape)
            f.create_virtual_dataset("pos", layout)
        elif kind == "huge_shape":
            f.create_dataset("pos", shape=(2**40,), dtype="f8", chunks=(1024,))
        elif kind == "huge_matrix":
            f.create_dataset("pos", shape=(2**31, 4), dtype="f8", chunks=(1024, 4))
        elif kind == "corrupt_chunk":
            f.create_dataset("pos", data=pos, chunks=(256,), compression="gzip")
        else:
            raise ValueError(f"unknown HDF5 recipe {kind!r}")
    if recipe.get("mat73"):  # MATLAB's text header in the user block
        with open(path, "r+b") as fb:
            fb.write(b"MATLAB 7.3 MAT-file, written by the fqcheck tests".ljust(116))
    if kind == "corrupt_chunk":
        with h5py.File(path, "r") as f:
            info = f["pos"].id.get_chunk_info(3)
        data = bytearray(path.read_bytes())
        data[info.byte_offset + 2: info.byte_offset + info.size] = b"\xff" * (info.size - 2)
        path.write_bytes(bytes(data))
    return path


def raw_floats(path: Path, values: np.ndarray) -> Path:
    """``values`` as raw little-endian float64 bytes (external storage for a dataset)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    np.asarray(values, dtype="<f8").tofile(path)
    return path
