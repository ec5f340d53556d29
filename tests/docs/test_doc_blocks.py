"""The code in the docs runs: every ```python block of docs/*.md and README.md is executed.

Blocks of one file share a namespace and run in order, from the repository root.  A block
not meant to run (a signature listing, shell commands) says so on its fence:
```` ```python norun ````; a shell block (bash, sh, console) must be marked too, so that
nothing is left unchecked by accident.  YAML blocks that are whole specs (``fqcheck: 1``)
are validated as specs (data files not required).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from fqcheck import api

ROOT = Path(__file__).resolve().parents[2]
DOCS = [*sorted((ROOT / "docs").glob("*.md")), ROOT / "README.md"]
FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```\s*$", re.M | re.S)
SHELL = {"bash", "sh", "shell", "console", "zsh"}


def blocks(path: Path) -> list[tuple[int, list[str], str]]:
    """(line, info words, code) of every fenced block."""
    text = path.read_text(encoding="utf-8")
    return [(text[: m.start()].count("\n") + 1, m.group(1).split(), m.group(2))
            for m in FENCE.finditer(text)]


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_python_blocks_run(doc: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    ns: dict[str, object] = {"__name__": f"doc_{doc.stem}"}
    for line, info, code in blocks(doc):
        if not info or info[0] != "python" or "norun" in info:
            continue
        try:
            exec(compile(code, f"{doc.name}:{line}", "exec"), ns)
        except Exception as exc:
            raise AssertionError(f"{doc.name}:{line}: the block fails: "
                                 f"{type(exc).__name__}: {exc}") from exc


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_blocks_that_do_not_run_say_so(doc: Path) -> None:
    for line, info, _ in blocks(doc):
        if info and info[0] in SHELL:
            assert "norun" in info, f"{doc.name}:{line}: mark the shell block 'norun'"


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_yaml_specs_in_the_docs_validate(doc: Path, tmp_path: Path) -> None:
    for line, info, code in blocks(doc):
        if not info or info[0] != "yaml" or "norun" in info:
            continue
        data = yaml.safe_load(code)
        if isinstance(data, dict) and "fqcheck" in data:
            p = tmp_path / "specs" / f"{doc.stem}_{line}.yaml"
            p.parent.mkdir(exist_ok=True)
            p.write_text(code)
            try:
                api.load(p, check_files=False)
            except Exception as exc:
                raise AssertionError(f"{doc.name}:{line}: {exc}") from exc
