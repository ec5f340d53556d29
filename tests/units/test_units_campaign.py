"""Units in a campaign: a record in rad/s against the same aircraft in deg/s.

Truth: both records are one known system (tests/units/records.py) flown twice; only the
unit q is written in differs.  With the units stated the comparison is transparent (pass)
and both fits give the same gain K in (deg/s)/lbf; with the units left out the 35.2 dB
(20 log10 57.3) between them is a difference the comparison shows (fail).  Comparing q
against a channel of another quantity is bad input (exit 2, file:line:key).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fqcheck import pipeline
from fqcheck.cli import main
from tests.units.records import NUM, SEGMENTS, write_record

SPEC = """\
fqcheck: 1
title: One aircraft, two units
datasets:
  deg:
    file: ../data/deg.csv
    channels:
      F: {{column: force, units: lbf}}
      q: {{column: q, units: {deg_units}}}
    segments: {segments}
  rad:
    file: ../data/rad.csv
    channels:
      F: {{column: force, units: {rad_force_units}}}
      q: {{column: q, units: {rad_units}}}
    segments: {segments}
responses:
  q_deg: {{dataset: deg, input: F, output: q}}
  q_rad: {{dataset: rad, input: F, output: q}}
fits:
  q_deg: {{response: q_deg, form: pitch_rate_sp, range: [0.3, 10]}}
  q_rad: {{response: q_rad, form: pitch_rate_sp, range: [0.3, 10]}}
comparisons:
  - {{id: same_aircraft, kind: redesign_transparency, baseline: q_deg, candidate: q_rad}}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("units") / "campaign"
    write_record(root / "data" / "deg.csv", seed=1, q_units="deg/s")
    write_record(root / "data" / "rad.csv", seed=2, q_units="rad/s", force_units="N")
    (root / "specs").mkdir()
    return root


def _spec(root: Path, name: str, **units: str) -> Path:
    text = SPEC.format(segments=SEGMENTS, **{"deg_units": "deg/s", "rad_units": "rad/s",
                                             "rad_force_units": "N", **units})
    p = root / "specs" / f"{name}.yaml"
    p.write_text(text)
    return p


def test_rad_s_against_deg_s_is_transparent(campaign: Path) -> None:
    res = pipeline.run(pipeline.load(_spec(campaign, "stated")))
    rr = res.responses["q_rad"]
    assert (rr.input_units, rr.output_units) == ("lbf", "deg/s")  # canonical, as q_deg
    k_true = NUM[0]  # (deg/s)/lbf, the high-frequency gain of the system
    for fid in ("q_deg", "q_rad"):
        k = res.fits[fid].params["K"]
        assert k.value == pytest.approx(k_true, rel=0.03), (fid, k)  # a unit slip: x57 or x4.4
        assert k.units == "(deg/s)/lbf/s"
    cmp = res.comparisons[0]
    assert cmp.verdict == "pass", cmp.reasons
    # the ratio's gain is about 0 dB where a unit slip would show 35.2 dB
    assert np.max(np.abs(cmp.ratio_gain_db)) < 0.5


def test_units_not_stated_show_the_unit_slip(campaign: Path) -> None:
    text = _spec(campaign, "unstated").read_text()
    for u in ("{column: force, units: lbf}", "{column: force, units: N}",
              "{column: q, units: deg/s}", "{column: q, units: rad/s}"):
        text = text.replace(u, u.split(",")[0] + "}")
    p = campaign / "specs" / "unstated.yaml"
    p.write_text(text)
    res = pipeline.run(pipeline.load(p))
    cmp = res.comparisons[0]
    assert cmp.verdict == "fail"
    # q in rad/s and F in N against deg/s and lbf: 20 log10(0.01745 / 4.448) = -48.1 dB
    expected = 20 * np.log10(np.pi / 180 / 4.4482216152605)
    assert np.median(cmp.ratio_gain_db) == pytest.approx(expected, abs=0.3)
    assert any("units not stated" in n for n in cmp.reasons)


def test_different_quantities_are_refused(campaign: Path, capsys: pytest.CaptureFixture[str]
                                          ) -> None:
    p = _spec(campaign, "wrong", rad_units="g")
    for args in (["validate", str(p)], ["run", str(p), "--out", str(campaign / "out")]):
        assert main(args) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0
        assert "wrong.yaml:" in err and "comparisons[0].candidate" in err
        assert "different quantities" in err and "[angle] / [time]" in err
    assert not (campaign / "out").exists()


def test_the_run_refuses_different_quantities_the_spec_cannot_see() -> None:
    """compare() itself (the library path) converts and refuses."""
    from fqcheck import compare, freqresp
    from fqcheck.data.models import TransferFunctionModel
    from fqcheck.errors import DataError
    from fqcheck.freqresp import units as fr_units

    w = np.logspace(-1, 1, 40)
    m = TransferFunctionModel((1.0,), (1.0, 1.0), 0.0)
    a = fr_units.with_units(freqresp.model_response(m, w, name="a"), "lbf", "deg/s")
    b = fr_units.convert(fr_units.with_units(freqresp.model_response(m, w, name="b"),
                                             "lbf", "deg/s"), "N", "rad/s")
    c = fr_units.with_units(freqresp.model_response(m, w, name="c"), "lbf", "g")
    same = compare.compare(id="x", kind="model_validation", baseline=compare.Side("a", a),
                           candidate=compare.Side("b", b))
    assert np.max(np.abs(same.ratio_gain_db)) < 1e-12  # converted back: the same system
    assert any("converted from" in r for r in same.reasons)
    with pytest.raises(DataError, match="different quantities"):
        compare.compare(id="y", kind="model_validation", baseline=compare.Side("a", a),
                        candidate=compare.Side("c", c))


def test_a_bad_unit_names_file_line_key_and_a_suggestion(campaign: Path,
                                                         capsys: pytest.CaptureFixture[str]
                                                         ) -> None:
    p = _spec(campaign, "typo", rad_units="dgree/s")
    assert main(["validate", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert "typo.yaml:14: datasets.rad.channels.q.units: unknown unit 'dgree'" in err
    assert "did you mean 'degree'" in err
