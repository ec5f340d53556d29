"""Safe YAML: tags refused, duplicates refused, lines recorded."""

from __future__ import annotations

from pathlib import Path

import pytest

from fqcheck.errors import SpecError
from fqcheck.spec import load_spec
from fqcheck.spec.yamlload import load_yaml


def test_lines_of_keys_and_items() -> None:
    data, lines = load_yaml("a: 1\nb:\n  - x\n  - {c: 2}\nd: {e: [1, 2e-3]}\n")
    assert data == {"a": 1, "b": ["x", {"c": 2}], "d": {"e": [1, 0.002]}}
    assert lines[("a",)] == 1 and lines[("b", 0)] == 3 and lines[("b", 1, "c")] == 4
    assert lines[("d", "e", 1)] == 5


def test_dates_and_boolean_words_stay_strings_as_keys() -> None:
    data, _ = load_yaml("when: 2024-03-01\non: 1\nno: 2\n")
    assert data == {"when": "2024-03-01", "on": 1, "no": 2}


def test_merge_key_explicit_wins() -> None:
    data, lines = load_yaml("x: &x {p: 1, q: 2}\ny:\n  <<: *x\n  q: 3\n")
    assert data["y"] == {"p": 1, "q": 3}
    assert lines[("y", "q")] == 4


@pytest.mark.parametrize("tag", ["!!python/object/apply:os.system", "!!python/name:os.system",
                                 "!!binary", "!custom"])
def test_python_tags_are_refused_and_not_executed(tmp_path: Path, tag: str) -> None:
    marker = tmp_path / "pwned"
    spec = tmp_path / "s.yaml"
    spec.write_text(f"fqcheck: 1\ntitle: x\nevil: {tag} ['touch {marker}']\n")
    with pytest.raises(SpecError) as exc:
        load_spec(spec)
    assert not marker.exists()
    assert exc.value.file == str(spec) and exc.value.line == 3 and exc.value.key == "evil"
    assert "not allowed" in str(exc.value)


def test_duplicate_key(tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text("fqcheck: 1\ntitle: a\ntitle: b\n")
    with pytest.raises(SpecError) as exc:
        load_spec(spec)
    assert (exc.value.line, exc.value.key) == (3, "title")
    assert "first given on line 2" in str(exc.value)


@pytest.mark.parametrize(("text", "line"), [
    ("fqcheck: 1\ntitle: [a,\n", 3),          # unclosed flow sequence: at end of stream
    ("fqcheck: 1\n\ttitle: x\n", 2),           # tab indentation
    ("fqcheck: 1\ntitle: x\n  bad: 1\n", 3),   # bad indentation
])
def test_syntax_errors_name_file_and_line(tmp_path: Path, text: str, line: int) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    with pytest.raises(SpecError) as exc:
        load_spec(spec)
    assert exc.value.file == str(spec) and exc.value.line == line
    assert "YAML syntax error" in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("text", ["", "   \n# only a comment\n"])
def test_empty_file(tmp_path: Path, text: str) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    with pytest.raises(SpecError, match="empty") as exc:
        load_spec(spec)
    assert exc.value.file == str(spec) and exc.value.line == 1


def test_top_level_list_and_binary_and_missing(tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text("- a\n- b\n")
    with pytest.raises(SpecError, match="must be a mapping"):
        load_spec(spec)
    spec.write_bytes(b"fqcheck: 1\n\x00\x01\x02")
    with pytest.raises(SpecError, match="NUL") as exc:
        load_spec(spec)
    assert exc.value.line == 2
    with pytest.raises(SpecError, match="not found"):
        load_spec(tmp_path / "nope.yaml")


def test_alias_explosion_is_an_error() -> None:
    text = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
    for i in range(1, 8):
        prev = chr(ord("a") + i - 1)
        cur = chr(ord("a") + i)
        text += f"{cur}: &{cur} [" + ", ".join([f"*{prev}"] * 10) + "]\n"
    with pytest.raises(SpecError, match="more than"):
        load_yaml(text, "s.yaml")
