"""CLI habits: help with examples and exit codes, a light `validate`, the schema editors use."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pydantic
import pytest

from fqcheck import cli
from fqcheck.spec import json_schema
from fqcheck.spec.loader import JSON_SCHEMA_DIALECT, SCHEMA_FILE

ROOT = Path(__file__).resolve().parents[2]
MODELINE = "# yaml-language-server: $schema=../docs/fqcheck-spec.schema.json"


@pytest.mark.parametrize("command", [[], ["run"], ["validate"], ["init"], ["schema"],
                                     ["criteria"]])
def test_help_gives_examples_and_exit_codes(command: list[str],
                                            capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main([*command, "--help"]) == 0  # main returns argparse's exit code
    out = capsys.readouterr().out
    assert "examples:" in out and "exit codes:" in out
    assert "  0  " in out and "  3  a bug in fqcheck" in out
    assert ":func:" not in out and "``" not in out  # no raw docstring markup


def test_validate_imports_no_numeric_or_report_stack() -> None:
    """`fqcheck validate` loads the spec stage and the registries, not scipy's numeric
    subpackages, matplotlib, weasyprint or jinja2 (what made it take seconds).  (pint
    probes for the bare scipy package, 30 ms; its subpackages are the cost.)"""
    heavy = ["scipy.signal", "scipy.optimize", "scipy.stats", "scipy.interpolate",
             "matplotlib", "weasyprint", "jinja2", "control"]
    code = ("import sys; from fqcheck.cli import main; "
            f"rc = main(['validate', {str(ROOT / 'specs' / '717_column.yaml')!r}]); "
            f"print(sorted(set(sys.modules) & set({heavy!r}))); sys.exit(rc)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip().splitlines()[-1] == "[]", out


def _same_meaning(schema: Any) -> Any:
    """The schema with what pydantic releases write differently for the same constraint
    made one way: 2.6 wraps a lone ``$ref`` in ``allOf``, 2.14 adds the default
    ``additionalProperties: true`` and a ``type`` beside a ``const`` (0.0 == 0 already)."""
    if isinstance(schema, list):
        return [_same_meaning(v) for v in schema]
    if not isinstance(schema, dict):
        return schema
    out = {k: _same_meaning(v) for k, v in schema.items()}
    all_of = out.get("allOf")
    if isinstance(all_of, list) and len(all_of) == 1 and set(all_of[0]) == {"$ref"}:
        del out["allOf"]
        out["$ref"] = all_of[0]["$ref"]
    if out.get("additionalProperties") is True:
        del out["additionalProperties"]
    if "const" in out and "type" in out:
        del out["type"]
    return out


# What older pydantic releases leave out of a schema the newest one writes: the key
# constraints of a bounded mapping (propertyNames) and the bounds of a constrained item
# type inside a union (ge/le/gt/lt). Left out, the schema is looser, never different.
_NEWER_ONLY = ("propertyNames", "ge", "le", "gt", "lt")


def _without(schema: Any, keys: tuple[str, ...]) -> Any:
    if isinstance(schema, list):
        return [_without(v, keys) for v in schema]
    if isinstance(schema, dict):
        return {k: _without(v, keys) for k, v in schema.items() if k not in keys}
    return schema


def test_json_schema_names_its_dialect_and_the_committed_copy_is_current() -> None:
    """The committed schema is written with the pinned pydantic (constraints.txt): there it
    must be current to the meaning; with another release, current but for what that
    release does not write (``_NEWER_ONLY``)."""
    schema = json_schema()
    assert schema["$schema"] == JSON_SCHEMA_DIALECT
    committed = json.loads((ROOT / SCHEMA_FILE).read_text(encoding="utf-8"))
    pinned = next(line.split("==", 1)[1].strip() for line in
                  (ROOT / "constraints.txt").read_text().splitlines()
                  if line.lower().startswith("pydantic=="))
    if pinned == pydantic.VERSION:
        assert _same_meaning(committed) == _same_meaning(schema), (
            f"regenerate it: fqcheck schema > {SCHEMA_FILE}")
    else:
        assert (_without(_same_meaning(committed), _NEWER_ONLY)
                == _without(_same_meaning(schema), _NEWER_ONLY)), (
            f"regenerate it with pydantic {pinned}: fqcheck schema > {SCHEMA_FILE}")


def test_schema_normalisation_keeps_constraints() -> None:
    """The normalisation above must not hide a changed constraint."""
    a = {"properties": {"x": {"allOf": [{"$ref": "#/$defs/A"}], "minimum": 0.0}}}
    assert _same_meaning(a) == _same_meaning({"properties": {"x": {"$ref": "#/$defs/A",
                                                                   "minimum": 0}}})
    assert _same_meaning(a) != _same_meaning({"properties": {"x": {"$ref": "#/$defs/A",
                                                                   "minimum": 1}}})
    assert _same_meaning({"additionalProperties": False}) != _same_meaning({})


def test_every_example_spec_has_the_editor_modeline() -> None:
    specs = sorted((ROOT / "specs").glob("*.yaml"))
    assert specs
    for p in specs:
        first = p.read_text(encoding="utf-8").splitlines()[0]
        assert first == MODELINE, p.name
    assert (ROOT / "specs" / MODELINE.split("=", 1)[1]).resolve() == (ROOT / SCHEMA_FILE)
