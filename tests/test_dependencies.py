"""The dependency policy of docs/dependencies.md, checked on pyproject.toml and the two
constraints files: every runtime dependency has a lower and an upper bound, the lower
ends are what constraints-min.txt pins, and constraints.txt lies inside every range."""

from __future__ import annotations

import tomllib
from pathlib import Path

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
PROJECT = PYPROJECT["project"]
RUNTIME = [Requirement(r) for r in PROJECT["dependencies"]]
EXTRAS = [Requirement(r) for k in ("hdf5", "parquet", "dask")
          for r in PROJECT["optional-dependencies"][k]]


def pins(name: str) -> dict[str, Version]:
    out: dict[str, Version] = {}
    for line in (ROOT / name).read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            req = Requirement(line)
            (spec,) = req.specifier
            assert spec.operator == "==", line
            out[canonicalize_name(req.name)] = Version(spec.version)
    return out


def test_every_dependency_has_a_lower_and_an_upper_bound() -> None:
    for req in RUNTIME + EXTRAS:
        ops = {s.operator for s in req.specifier}
        assert ">=" in ops and "<" in ops, f"{req}: needs >=lower,<upper"


def test_constraints_min_pins_the_lower_ends() -> None:
    low = pins("constraints-min.txt")
    for req in RUNTIME + EXTRAS:
        (lower,) = [Version(s.version) for s in req.specifier if s.operator == ">="]
        assert low[canonicalize_name(req.name)] == lower, req


def test_constraints_lie_inside_every_range() -> None:
    exact = pins("constraints.txt")
    for req in RUNTIME + EXTRAS:
        version = exact[canonicalize_name(req.name)]
        assert req.specifier.contains(version), f"{req.name} {version} outside {req}"


def test_no_dependency_the_policy_dropped() -> None:
    names = {canonicalize_name(r.name) for r in RUNTIME + EXTRAS}
    assert "finufft" not in names  # docs/dependencies.md: dropped in December 2026
    assert not {"h5py", "pyarrow"} & {canonicalize_name(r.name) for r in RUNTIME}
