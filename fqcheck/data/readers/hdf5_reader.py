"""HDF5 through h5py: variables are dataset paths (``flight/q`` or ``/flight/q``),
``path[:, k]`` is column k (0-based) of a 2-D dataset (no transposition).

Links are followed by hand, never by HDF5: a hard or soft link inside the file is
followed; an external link (to another file), a dataset with external storage (its
bytes in another file) or a virtual dataset (mapped from other files) is refused
unless ``allow_external`` (the spec's ``allow_outside_paths``): the bytes read must be
those of the file the spec names. A dataset's declared size and type are checked before
anything is read (``_common.MAX_SAMPLES``).
"""

from __future__ import annotations

import posixpath
from pathlib import Path
from typing import Any

import numpy as np

from fqcheck.data.readers._common import (
    check_numeric,
    check_size,
    missing,
    one_line,
    optional_module,
    split_address,
    to_vector,
)
from fqcheck.errors import DataError

_MAX_SOFT_LINKS = 16
_OUTSIDE_HINT = ("copy the data into the file, or set 'allow_outside_paths: true' if the "
                 "other file is meant to be read")


def lookup(h5: Any, f: Any, name: str, path: Path, allow_external: bool,
           what: str = "dataset") -> Any:
    """The object at ``name`` in the open file ``f`` (h5py module ``h5``), links followed by
    hand: None if there is none; a DataError for an external link unless allowed."""
    target = posixpath.normpath("/" + name.strip("/")) if name.strip("/") else "/"
    for _ in range(_MAX_SOFT_LINKS):
        obj = f["/"]
        done = "/"
        redirect = None
        for part in [p for p in target.split("/") if p]:
            if not isinstance(obj, h5.Group):
                return None
            link = obj.get(part, getlink=True)
            if link is None:
                return None
            here = posixpath.join(done, part)
            if isinstance(link, h5.ExternalLink):
                if not allow_external:
                    raise DataError(f"{what} {name!r}: {here} is an external link to "
                                    f"{link.filename!r}; reading another file is refused",
                                    file=path, hint=_OUTSIDE_HINT)
                obj = obj[part]
            elif isinstance(link, h5.SoftLink):
                rest = target[len(here):].lstrip("/")
                dest = link.path if link.path.startswith("/") else posixpath.join(done,
                                                                                  link.path)
                redirect = posixpath.normpath(posixpath.join(dest, rest))
                break
            else:
                obj = obj[part]
            done = here
        if redirect is None:
            return obj
        target = redirect
    raise DataError(f"{what} {name!r}: more than {_MAX_SOFT_LINKS} soft links (a loop?)",
                    file=path)


def check_dataset(ds: Any, name: str, path: Path, allow_external: bool) -> None:
    """Refuse a dataset whose bytes live in other files (unless allowed) or that is not
    numbers; its size is checked by the caller against what it reads."""
    if not allow_external:
        if ds.is_virtual:
            sources = sorted({m.file_name for m in ds.virtual_sources()})
            raise DataError(f"dataset {name!r} is a virtual dataset mapped from "
                            f"{', '.join(repr(s) for s in sources[:3])}; reading other files "
                            "is refused", file=path, hint=_OUTSIDE_HINT)
        if ds.external:
            files = sorted({str(e[0]) for e in ds.external})
            raise DataError(f"dataset {name!r} keeps its data in the external file(s) "
                            f"{', '.join(repr(s) for s in files[:3])}; reading other files is "
                            "refused", file=path, hint=_OUTSIDE_HINT)
    check_numeric(path, name, ds.dtype)


def read_vector(ds: Any, name: str, variable: str, path: Path, col: int | None,
                transposed: bool = False) -> np.ndarray:
    """Read a vector, or column ``col`` of a matrix (row ``col`` of the stored array if
    ``transposed``), checking the declared size first and reading only what is needed."""
    shape = tuple(int(n) for n in ds.shape)
    if transposed:
        shape = shape[::-1]
    try:
        if col is not None and len(shape) == 2:
            check_size(path, variable, shape[0])
            if not 0 <= col < shape[1]:
                raise DataError(f"column {col} out of range: {name!r} has {shape[1]} columns "
                                f"(0-based: 0 to {shape[1] - 1})", file=path)
            arr = np.asarray(ds[col, :] if transposed else ds[:, col])[:, None]
            return to_vector(path, variable, arr, 0)
        check_size(path, variable, int(np.prod(shape, dtype=float)))
        arr = np.asarray(ds[()])
    except DataError:
        raise
    except Exception as exc:  # h5py raises OSError, ValueError, TypeError ... on bad files
        raise DataError(f"cannot read dataset {name!r} ({one_line(exc)})", file=path) from None
    if transposed and arr.ndim >= 2:
        arr = arr.T
    return to_vector(path, variable, arr, col)


class Hdf5Table:
    def __init__(self, path: Path, allow_external: bool = False) -> None:
        self.path = path
        self.allow_external = allow_external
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
        try:
            obj = lookup(self._h5, self._f, name, self.path, self.allow_external)
        except DataError:
            raise
        except Exception as exc:
            raise DataError(f"cannot open dataset {name!r} ({one_line(exc)})",
                            file=self.path) from None
        if not isinstance(obj, self._h5.Dataset):
            raise missing(self.path, "dataset", name, self.names())
        check_dataset(obj, name, self.path, self.allow_external)
        return read_vector(obj, name, variable, self.path, col)

    def close(self) -> None:
        self._f.close()
