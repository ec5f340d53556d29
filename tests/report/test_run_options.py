"""``fqcheck run --format`` and the progress display: what is written, what is shown."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from fqcheck import cli
from fqcheck.progress import ProgressDisplay

ROOT = Path(__file__).resolve().parents[2]
QUICK = ROOT / "specs" / "717_quick_look.yaml"


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_is_quiet_off_a_terminal_and_with_quiet() -> None:
    plain = io.StringIO()
    p = ProgressDisplay(plain, delay_s=0.0)
    p("fit", "q_cruise", 0, 3)
    p.close()
    assert plain.getvalue() == "" and not p.enabled
    tty = _Tty()
    q = ProgressDisplay(tty, quiet=True, delay_s=0.0)
    q("fit", "q_cruise", 0, 3)
    q.close()
    assert tty.getvalue() == ""


def test_progress_on_a_terminal_shows_stage_item_and_count() -> None:
    tty = _Tty()
    with ProgressDisplay(tty, delay_s=0.0) as p:
        p("identify", "q_orig_climb", 4, 12)
    out = tty.getvalue()
    assert "identifying responses: q_orig_climb" in out and "4/12" in out


def test_progress_waits_a_second_before_drawing() -> None:
    tty = _Tty()
    with ProgressDisplay(tty, delay_s=3600.0) as p:
        p("fit", "a", 0, 1)
    assert tty.getvalue() == "" and p.updates == 0


def test_bad_format_is_bad_input(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = cli.main(["run", str(QUICK), "--format", "pdf,docx", "--out", str(tmp_path / "r")])
    assert code == cli.EXIT_BAD_INPUT
    assert "--format 'pdf,docx'" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_format_json_writes_the_numbers_only(capsys: pytest.CaptureFixture[str],
                                            tmp_path: Path) -> None:
    out = tmp_path / "r"
    code = cli.main(["run", str(QUICK), "--format", "json", "--quiet", "--out", str(out)])
    assert code in (cli.EXIT_PASS, cli.EXIT_FAIL)
    assert sorted(p.name for p in out.iterdir()) == [".fqcheck-report", "results.json"]
    doc = json.loads((out / "results.json").read_text("utf-8"))
    assert doc["verdict"] in ("pass", "fail", "inconclusive") and doc["fits"]
    assert "progress" not in json.dumps(doc)
    assert doc["run"]["started"].endswith("Z")
    line = capsys.readouterr().out
    assert f"results in {out}/results.json" in line
