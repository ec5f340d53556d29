"""CLI habits: help with examples and exit codes, a light `validate`, the schema editors use."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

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
    with pytest.raises(SystemExit) as info:
        cli.main([*command, "--help"])
    assert info.value.code == 0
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


def test_json_schema_names_its_dialect_and_the_committed_copy_is_current() -> None:
    schema = json_schema()
    assert schema["$schema"] == JSON_SCHEMA_DIALECT
    committed = json.loads((ROOT / SCHEMA_FILE).read_text(encoding="utf-8"))
    assert committed == schema, f"regenerate it: fqcheck schema > {SCHEMA_FILE}"


def test_every_example_spec_has_the_editor_modeline() -> None:
    specs = sorted((ROOT / "specs").glob("*.yaml"))
    assert specs
    for p in specs:
        first = p.read_text(encoding="utf-8").splitlines()[0]
        assert first == MODELINE, p.name
    assert (ROOT / "specs" / MODELINE.split("=", 1)[1]).resolve() == (ROOT / SCHEMA_FILE)
