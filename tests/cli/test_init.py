"""`fqcheck init RECORD`: a starter spec from a data file, which validates as written.

Truth: a record made here (tests/units/records.py): four sweeps of known start and end,
units in the header for some columns.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import cli
from tests.units.records import segments, sweep_record

GAP_S = 10.0  # rests between the sweeps, as flown


def _record(path: Path) -> Path:
    r = sweep_record(seed=3, gap_s=GAP_S)
    lines = ["time,force [lbf],q (deg/s),pos,odd [blorp]"]
    lines += [f"{t:.2f},{f:.6g},{q:.6g},{0.1 * f:.6g},1" for t, f, q in
              zip(r["time"], r["force_lbf"], r["q_deg_s"], strict=True)]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
    return path


def test_init_writes_a_spec_that_validates(tmp_path: Path, capsys: pytest.CaptureFixture[str]
                                           ) -> None:
    rec = _record(tmp_path / "campaign" / "data" / "flight_007.csv")
    out = tmp_path / "campaign" / "specs" / "flight_007.yaml"
    out.parent.mkdir()
    assert cli.main(["init", str(rec), "--out", str(out)]) == 0
    text = out.read_text()
    doc = yaml.safe_load(text)
    ds = doc["datasets"]["flight_007"]
    assert ds["file"] == "../data/flight_007.csv" and ds["time"] == "time"
    assert ds["sample_rate_hz"] == 50
    ch = ds["channels"]
    assert ch["force"] == {"column": "force [lbf]", "units": "lbf"}
    assert ch["q"] == {"column": "q (deg/s)", "units": "deg/s"}
    assert ch["pos"] == {"column": "pos"} and ch["odd"] == {"column": "odd [blorp]"}
    assert "TODO units: the header says 'blorp'" in text and "TODO units (e.g." in text
    found = np.array(ds["segments"])
    assert found.shape == (4, 2)
    # within half the 4 s RMS window of the truth at both ends
    np.testing.assert_allclose(found, np.array(segments(GAP_S)), atol=2.0)
    assert "allow_outside_paths" not in doc
    capsys.readouterr()
    assert cli.main(["validate", str(out)]) == 0


def test_init_refuses_to_overwrite_and_prints_with_dash(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]
                                                        ) -> None:
    rec = _record(tmp_path / "data" / "r.csv")
    out = tmp_path / "r.yaml"
    out.write_text("mine\n")
    assert cli.main(["init", str(rec), "--out", str(out)]) == 2
    assert out.read_text() == "mine\n"
    assert "exists; not replaced" in capsys.readouterr().err
    assert cli.main(["init", str(rec), "--out", str(out), "--force"]) == 0
    assert out.read_text().startswith("# yaml-language-server:")
    capsys.readouterr()
    assert cli.main(["init", str(rec), "--out", "-"]) == 0
    assert "datasets:" in capsys.readouterr().out


def test_init_of_a_missing_record_is_bad_input(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["init", str(tmp_path / "nope.csv")]) == 2
    assert "nope.csv: no such data file" in capsys.readouterr().err
