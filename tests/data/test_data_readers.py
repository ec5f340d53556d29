"""Readers round-trip every format; bad files give DataErrors that name what is wrong."""

from __future__ import annotations

import sys
from pathlib import Path

import h5py
import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import scipy.io

from fqcheck.data.readers import read_table
from fqcheck.errors import DataError

T = np.arange(10) / 20.0
Q = np.sin(T)
M = np.column_stack([T, Q, 2 * Q])  # 10x3 matrix, column 1 is Q


def test_csv_round_trip(tmp_path: Path) -> None:
    p = tmp_path / "d.csv"
    p.write_text("# exported by a test\ntime,q\n" +
                 "".join(f"{float(t)!r},{float(q)!r}\n" for t, q in zip(T, Q, strict=True)))
    out = read_table(p, variables=["time", "q"])
    np.testing.assert_array_equal(out["time"], T)
    np.testing.assert_array_equal(out["q"], Q)


def test_csv_semicolon(tmp_path: Path) -> None:
    p = tmp_path / "d.csv"
    p.write_text("time;q\n0;1.5\n0.1;2.5\n")
    np.testing.assert_array_equal(read_table(p, variables=["q"])["q"], [1.5, 2.5])


def test_mat_v5_round_trip_and_column_addressing(tmp_path: Path) -> None:
    p = tmp_path / "d.mat"
    scipy.io.savemat(p, {"t": T.reshape(-1, 1), "q": Q, "fdata": M, "s": {"f": 2 * Q}})
    out = read_table(p, variables=["t", "q", "fdata[:, 1]", "s.f"])
    np.testing.assert_array_equal(out["t"], T)
    np.testing.assert_array_equal(out["q"], Q)
    np.testing.assert_array_equal(out["fdata[:, 1]"], Q)
    np.testing.assert_array_equal(out["s.f"], 2 * Q)


def test_mat_v73_is_transposed_back(tmp_path: Path) -> None:
    # MATLAB -v7.3: an HDF5 file with a 512-byte header; arrays stored column-major,
    # i.e. an n x m MATLAB matrix appears as an m x n HDF5 dataset.
    p = tmp_path / "d73.mat"
    with h5py.File(p, "w", userblock_size=512) as f:
        f["fdata"] = M.T
        f["t"] = T.reshape(1, -1)
    with open(p, "r+b") as fh:
        fh.write(b"MATLAB 7.3 MAT-file, written by a test".ljust(116))
    out = read_table(p, variables=["fdata[:, 1]", "t"])
    np.testing.assert_array_equal(out["fdata[:, 1]"], Q)
    np.testing.assert_array_equal(out["t"], T)


def test_hdf5_round_trip(tmp_path: Path) -> None:
    p = tmp_path / "d.h5"
    with h5py.File(p, "w") as f:
        f["flight/time"] = T
        f["flight/m"] = M
    out = read_table(p, variables=["/flight/time", "flight/m[:, 2]"])
    np.testing.assert_array_equal(out["/flight/time"], T)
    np.testing.assert_array_equal(out["flight/m[:, 2]"], 2 * Q)
    with pytest.raises(DataError, match="no dataset 'flight/tme'") as exc:
        read_table(p, variables=["flight/tme"])
    assert exc.value.hint == "did you mean 'flight/time'?"


def test_parquet_round_trip_and_nulls(tmp_path: Path) -> None:
    p = tmp_path / "d.parquet"
    pq.write_table(pa.table({"time": T, "q": Q, "n": pa.array([1, None] + [3] * 8),
                             "s": ["a"] * 10}), p)
    out = read_table(p, variables=["time", "q"])
    np.testing.assert_array_equal(out["q"], Q)
    with pytest.raises(DataError, match=r"null.*data row 2"):
        read_table(p, variables=["n"])
    with pytest.raises(DataError, match="not numbers"):
        read_table(p, variables=["s"])
    with pytest.raises(DataError, match="no column 'tim'") as exc:
        read_table(p, variables=["tim"])
    assert exc.value.hint == "did you mean 'time'?"


@pytest.mark.parametrize(("content", "message"), [
    (b"", "empty"),
    (b"# just a comment\n\n", "empty"),
    (b"time,q\n", "no data rows"),
    (b"time,q\n0,1\n0.1\n", "line 3 has 1 fields, the header has 2"),
    (b"time,q\n0,1\n0.1,abc\n", "data row 2 (line 3), column 'q': 'abc' is not a number"),
    (b"time,q\n0,1\n0.1,\n", "data row 2 (line 3), column 'q': an empty cell"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "binary"),
    (b"time,q,q\n0,1,2\n", "appears twice"),
    (b"time,\xff\xfe\n", "not a UTF-8"),
])
def test_bad_csv(tmp_path: Path, content: bytes, message: str) -> None:
    p = tmp_path / "bad.csv"
    p.write_bytes(content)
    with pytest.raises(DataError) as exc:
        read_table(p, variables=["q"])
    assert message in str(exc.value)
    assert exc.value.file == str(p) and "\n" not in str(exc.value)


def test_missing_column_did_you_mean(tmp_path: Path) -> None:
    p = tmp_path / "d.csv"
    p.write_text("time,pitch_rate\n0,1\n")
    with pytest.raises(DataError, match="no column 'pitch_rat'") as exc:
        read_table(p, variables=["pitch_rat"])
    assert exc.value.hint == "did you mean 'pitch_rate'?"


def test_matrix_without_column_and_out_of_range(tmp_path: Path) -> None:
    p = tmp_path / "d.mat"
    scipy.io.savemat(p, {"fdata": M, "c": np.array([1 + 2j, 3j])})
    with pytest.raises(DataError, match=r"10x3 matrix") as exc:
        read_table(p, variables=["fdata"])
    assert "fdata[:, k]" in str(exc.value.hint)
    with pytest.raises(DataError, match="column 3 out of range"):
        read_table(p, variables=["fdata[:, 3]"])
    with pytest.raises(DataError, match="complex"):
        read_table(p, variables=["c"])


@pytest.mark.parametrize("suffix", [".mat", ".h5", ".parquet"])
def test_garbage_binary_files(tmp_path: Path, suffix: str) -> None:
    p = tmp_path / f"junk{suffix}"
    p.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(DataError) as exc:
        read_table(p, variables=["q"])
    assert exc.value.file == str(p) and "\n" not in str(exc.value)


def test_missing_file_and_unknown_format(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="not found") as exc:
        read_table(tmp_path / "none.csv", variables=["q"])
    assert exc.value.key == "file"
    with pytest.raises(DataError, match="extension") as exc:
        read_table(tmp_path / "d.xlsx", variables=["q"])
    assert exc.value.key == "format"


def test_a_missing_extra_is_named(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Without h5py / pyarrow (``pip install fqcheck`` has neither) the formats that need
    them say which extra to install; MATLAB v5 still reads with scipy alone."""
    h5 = tmp_path / "d.h5"
    with h5py.File(h5, "w") as f:
        f["t"] = T
    v73 = tmp_path / "d73.mat"
    with h5py.File(v73, "w", userblock_size=512) as f:
        f["t"] = T.reshape(1, -1)
    pqt = tmp_path / "d.parquet"
    pq.write_table(pa.table({"t": T}), pqt)
    v5 = tmp_path / "d5.mat"
    scipy.io.savemat(v5, {"t": T})
    for name in ("h5py", "pyarrow", "pyarrow.parquet"):
        monkeypatch.setitem(sys.modules, name, None)  # import raises ImportError
    for path, extra in ((h5, "hdf5"), (v73, "hdf5"), (pqt, "parquet")):
        with pytest.raises(DataError, match="not installed") as exc:
            read_table(path, variables=["t"])
        assert exc.value.hint == f"pip install 'fqcheck[{extra}]'"
        assert exc.value.key == "file" and exc.value.file == str(path)
    np.testing.assert_array_equal(read_table(v5, variables=["t"])["t"], T)
