"""results.json names every package that made the numbers: the numeric stack, the spec's
parser and schema, the renderers with their native text libraries, and exactly the
readers the campaign's files needed (h5py for HDF5 and MATLAB v7.3, scipy for v5)."""

from __future__ import annotations

from importlib import metadata
from pathlib import Path

import h5py
import numpy as np
import scipy.io
import yaml

from fqcheck import pipeline
from fqcheck.report.versions import software_versions


def _campaign(tmp_path: Path, files: dict[str, str]) -> Path:
    t = np.arange(0, 60, 0.02)
    u = np.sin(0.5 * t * (1 + t / 20))
    y = np.convolve(u, np.full(5, 0.2))[: len(t)]
    (tmp_path / "data").mkdir(parents=True)
    datasets = {}
    for ds_id, name in files.items():
        path = tmp_path / "data" / name
        if name.endswith(".csv"):
            np.savetxt(path, np.column_stack([t, u, y]), delimiter=",", header="t,u,y",
                       comments="")
        elif name.endswith(".h5"):
            with h5py.File(path, "w") as f:
                f["t"], f["u"], f["y"] = t, u, y
        else:
            scipy.io.savemat(path, {"t": t, "u": u, "y": y})
        datasets[ds_id] = {"file": f"../data/{name}", "time": "t",
                           "channels": {"u": {"column": "u"}, "y": {"column": "y"}}}
    spec = {"fqcheck": 1, "title": "provenance", "datasets": datasets,
            "responses": {f"r_{d}": {"dataset": d, "input": "u", "output": "y"}
                          for d in datasets}}
    (tmp_path / "specs").mkdir()
    path = tmp_path / "specs" / "c.yaml"
    path.write_text(yaml.safe_dump(spec))
    return path


def test_versions_name_the_stack_and_only_the_readers_used(tmp_path: Path) -> None:
    csv_only = pipeline.run(pipeline.load(_campaign(tmp_path / "a", {"a": "a.csv"})))
    versions = software_versions(csv_only)
    for key, dist in (("numpy", "numpy"), ("scipy", "scipy"), ("pydantic", "pydantic"),
                      ("pyyaml", "PyYAML"), ("matplotlib", "matplotlib"),
                      ("weasyprint", "weasyprint")):
        assert versions[key] == metadata.version(dist), key
    assert versions["pango"][0].isdigit() and versions["harfbuzz"][0].isdigit()
    assert "h5py" not in versions and "pyarrow" not in versions
    mixed = pipeline.run(pipeline.load(_campaign(tmp_path / "b", {"h": "h.h5", "m": "m.mat"})))
    assert mixed.versions["h5py"] == metadata.version("h5py")
    assert mixed.versions["scipy"] == metadata.version("scipy")  # the v5 .mat reader
