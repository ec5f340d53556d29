"""Timing checks (spec ``timing_checks``) through ``pipeline.run`` against known skews.

The records are analytic multisines (sums of sines of known frequency, amplitude and
phase), so a delayed copy and a derivative are exact at any time stamp:

* y = u(t - 0.07) + noise, relation ``same``: offset 0.07 s;
* q = d(theta)/dt at t - 0.05 + noise, relation ``derivative``, and the same with a
  reference transfer function s e^{-0.05 s}: offsets 0.05 s and 0;
* theta against the integral of that q (relation ``integral``): offset -0.05 s;
* y0 = u + noise: offset 0 (no warning);
* a ``simulate`` dataset, u through 1 e^{-0.04 s}: offset 0.04 s, no channel to declare on;
* declaring the suggested ``delay`` on the output takes the warning away;
* the wrong relation (``same`` for q against theta, or for a sign-reversed copy) shows in
  the phase intercept: +90 deg (a derivative too many), -90 deg, 180 deg.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import pipeline
from fqcheck.report.html import render_html
from fqcheck.report.json_out import results_to_json

RATE_HZ = 50.0
DURATION_S = 120.0
BAND = [0.5, 10.0]  # rad/s


def multisine(seed: int, n: int = 150) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(omega rad/s, amplitude, phase rad) of a flat multisine over 0.3-30 rad/s."""
    rng = np.random.default_rng(seed)
    w = np.logspace(np.log10(0.3), np.log10(30.0), n) * rng.uniform(0.98, 1.02, n)
    return w, np.full(n, 1.0 / np.sqrt(n)), rng.uniform(0, 2 * np.pi, n)


def value(s: tuple[np.ndarray, np.ndarray, np.ndarray], t: np.ndarray) -> np.ndarray:
    w, a, p = s
    return np.asarray(np.sin(np.outer(t, w) + p) @ a)


def rate(s: tuple[np.ndarray, np.ndarray, np.ndarray], t: np.ndarray) -> np.ndarray:
    w, a, p = s
    return np.asarray(np.cos(np.outer(t, w) + p) @ (a * w))


def campaign(tmp_path: Path, timing_checks: list[dict], delays: dict[str, float] | None = None
             ) -> Path:
    t = np.arange(int(DURATION_S * RATE_HZ)) / RATE_HZ
    rng = np.random.default_rng(7)
    us = multisine(1)
    w, a, p = multisine(2)
    ths = (w, a / w, p)  # theta falls as 1/omega, so q = d(theta)/dt is flat like u
    u = value(us, t)
    noise = 0.2 * np.std(u)
    cols = {
        "time": t, "u": u,
        "y": value(us, t - 0.07) + noise * rng.standard_normal(len(t)),
        "y0": u + noise * rng.standard_normal(len(t)),
        "yneg": -u + noise * rng.standard_normal(len(t)),
        "theta": value(ths, t),
        "q": rate(ths, t - 0.05) + 0.2 * np.std(rate(ths, t)) * rng.standard_normal(len(t)),
    }
    (tmp_path / "data").mkdir(exist_ok=True)
    (tmp_path / "specs").mkdir(exist_ok=True)
    names = list(cols)
    np.savetxt(tmp_path / "data" / "rec.csv", np.column_stack([cols[n] for n in names]),
               delimiter=",", header=",".join(names), comments="", fmt="%.12g")
    channels = {n: {"column": n, "delay": (delays or {}).get(n, 0.0)} for n in names[1:]}
    spec = {"fqcheck": 1, "title": "timing checks",
            "datasets": {
                "rec": {"file": "../data/rec.csv", "channels": channels},
                "sim": {"simulate": {"model": {"num": [1.0], "den": [1.0], "delay": 0.04},
                                     "input": {"dataset": "rec", "channel": "u"},
                                     "output": "ysim"}}},
            "timing_checks": timing_checks}
    path = tmp_path / "specs" / "campaign.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def run_all(path: Path) -> tuple[dict, dict, dict, str]:
    """(results.json timing_checks by id, time_offset findings by subject, timing_relation
    findings by subject, the report's HTML)."""
    results = pipeline.run(pipeline.load(path))
    doc = results_to_json(results)
    return ({t["id"]: t for t in doc["timing_checks"]},
            {f["subject"]: f for f in doc["findings"] if f["code"] == "time_offset"},
            {f["subject"]: f for f in doc["findings"] if f["code"] == "timing_relation"},
            render_html(results))


def run(path: Path) -> tuple[dict, dict]:
    """(results.json timing_checks by id, time_offset findings by subject)."""
    timing, findings, _, _ = run_all(path)
    return timing, findings


CHECKS = [
    {"id": "y_u", "dataset": "rec", "input": "u", "output": "y", "band": BAND,
     "tolerance_s": 0.01},
    {"id": "q_theta", "dataset": "rec", "input": "theta", "output": "q",
     "relation": "derivative", "band": BAND},
    {"id": "q_theta_tf", "dataset": "rec", "input": "theta", "output": "q",
     "relation": {"num": [1.0, 0.0], "den": [1.0], "delay": 0.05}, "band": BAND},
    {"id": "y0_u", "dataset": "rec", "input": "u", "output": "y0", "band": BAND},
    {"id": "theta_q", "dataset": "rec", "input": "q", "output": "theta", "relation": "integral",
     "band": BAND},
    {"id": "sim", "dataset": "sim", "input": "u", "output": "ysim", "band": BAND},
    {"id": "q_theta_same", "dataset": "rec", "input": "theta", "output": "q", "band": BAND},
    {"id": "theta_q_same", "dataset": "rec", "input": "q", "output": "theta", "band": BAND},
    {"id": "yneg_u", "dataset": "rec", "input": "u", "output": "yneg", "band": BAND},
]


@pytest.fixture(scope="module")
def skewed_all(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, dict, dict, str]:
    return run_all(campaign(tmp_path_factory.mktemp("timing"), CHECKS))


@pytest.fixture(scope="module")
def skewed(skewed_all: tuple[dict, dict, dict, str]) -> tuple[dict, dict]:
    return skewed_all[0], skewed_all[1]


def test_a_delayed_copy(skewed: tuple[dict, dict]) -> None:
    timing, findings = skewed
    y = timing["y_u"]
    assert y["offset_s"] == pytest.approx(0.07, abs=0.004)
    assert abs(y["offset_s"] - 0.07) < 3 * y["stderr_s"] + 1e-3  # window delay bias < 1 ms
    assert 2e-4 < y["stderr_s"] < 4e-3
    assert y["relation"] == "same" and y["band"] == BAND and y["tolerance_s"] == 0.01
    assert y["exceeds"] is True
    assert y["suggested_delay_s"] == pytest.approx(y["offset_s"])
    assert y["gain_ratio"] == pytest.approx(1.0, abs=0.03)
    assert y["phase0_deg"] == pytest.approx(0.0, abs=3.0)
    assert y["n_points"] == len(y["omega"]) == len(y["phase_deg"]) > 20
    f = findings["y_u"]
    assert f["severity"] == "warning"
    assert f["message"].startswith(f"y lags u by {y['offset_s']:.4f} +- {y['stderr_s']:.4f} s")
    assert "over 0.5-10 rad/s" in f["message"]
    assert (f"declare `delay: {y['suggested_delay_s']:.4f}` on channel y or "
            f"`delay: {-y['offset_s']:.4f}` on channel u, whichever channel is mistimed"
            in f["message"])
    assert y["input_delay_s"] == 0.0
    assert y["suggested_input_delay_s"] == pytest.approx(-y["offset_s"])


def test_a_derivative_relation(skewed: tuple[dict, dict]) -> None:
    timing, findings = skewed
    q = timing["q_theta"]
    assert q["offset_s"] == pytest.approx(0.05, abs=0.004)
    assert abs(q["offset_s"] - 0.05) < 3 * q["stderr_s"] + 1e-3
    assert q["relation"] == "derivative"
    assert findings["q_theta"]["severity"] == "warning"
    assert findings["q_theta"]["message"].startswith("q lags d(theta)/dt by 0.0")
    # the known delay in the reference transfer function leaves no offset
    tf = timing["q_theta_tf"]
    assert tf["offset_s"] == pytest.approx(q["offset_s"] - 0.05, abs=1e-9)
    assert abs(tf["offset_s"]) < 2 * tf["stderr_s"]
    assert findings["q_theta_tf"]["severity"] == "info"


def test_an_integral_relation(skewed: tuple[dict, dict]) -> None:
    timing, findings = skewed
    th = timing["theta_q"]
    assert th["offset_s"] == pytest.approx(-0.05, abs=0.004)
    assert abs(th["offset_s"] + 0.05) < 3 * th["stderr_s"] + 1e-3
    assert findings["theta_q"]["message"].startswith("theta leads the integral of q by 0.0")


def test_a_simulated_dataset(skewed: tuple[dict, dict]) -> None:
    timing, findings = skewed
    sim = timing["sim"]
    assert sim["offset_s"] == pytest.approx(0.04, abs=0.002)  # noise-free: the window bias
    assert sim["output_delay_s"] is None and sim["suggested_delay_s"] is None
    assert findings["sim"]["message"].endswith(": find the skew between u and ysim")


def test_no_offset_gives_no_warning(skewed: tuple[dict, dict]) -> None:
    timing, findings = skewed
    z = timing["y0_u"]
    assert abs(z["offset_s"]) < 2 * z["stderr_s"]
    assert z["exceeds"] is False
    assert findings["y0_u"]["severity"] == "info"
    assert "consistent with no offset" in findings["y0_u"]["message"]


def test_declaring_the_suggested_delay_removes_the_warning(tmp_path: Path,
                                                          skewed: tuple[dict, dict]) -> None:
    before = skewed[0]
    # a first guess already declared on q: the finding asks for the total
    path = campaign(tmp_path, CHECKS[:2], delays={"y": before["y_u"]["suggested_delay_s"],
                                                  "q": 0.02})
    timing, findings = run(path)
    assert abs(timing["y_u"]["offset_s"]) < 2 * timing["y_u"]["stderr_s"]
    assert findings["y_u"]["severity"] == "info"
    q = timing["q_theta"]
    assert q["output_delay_s"] == 0.02
    assert q["offset_s"] == pytest.approx(0.03, abs=0.004)
    assert q["suggested_delay_s"] == pytest.approx(0.02 + q["offset_s"])
    assert q["suggested_delay_s"] == pytest.approx(before["q_theta"]["offset_s"], abs=1e-3)
    assert "on channel q (now 0.02) or" in findings["q_theta"]["message"]


def test_the_wrong_relation_shows_in_the_phase_intercept(
        skewed_all: tuple[dict, dict, dict, str]) -> None:
    timing, _, relation, _ = skewed_all
    # q = d(theta)/dt: declared "same", H/H_ref = j omega e^{-0.05 s}: +90 deg
    assert timing["q_theta_same"]["phase0_deg"] % 360 == pytest.approx(90.0, abs=5.0)
    assert timing["q_theta_same"]["offset_s"] == pytest.approx(0.05, abs=0.004)
    f = relation["q_theta_same"]
    assert f["severity"] == "warning" and "+90 deg" in f["message"]
    assert "looks like the derivative" in f["message"]
    f = relation["theta_q_same"]
    assert f["severity"] == "warning" and "-90 deg" in f["message"]
    assert "looks like the integral" in f["message"]
    f = relation["yneg_u"]
    assert f["severity"] == "info" and "opposite signs" in f["message"]
    assert abs(timing["yneg_u"]["offset_s"]) < 2 * timing["yneg_u"]["stderr_s"]
    # the right relations raise nothing
    for ok in ("y_u", "q_theta", "q_theta_tf", "y0_u", "theta_q", "sim"):
        assert ok not in relation


def test_the_report_tabulates_the_timing_checks(skewed_all: tuple[dict, dict, dict, str]
                                                ) -> None:
    timing, _, _, html = skewed_all
    table = html.split('class="data timing fixed"')[1].split("</table>")[0]
    assert "Timing checks" in table
    assert table.count("<tr>") == 2 + len(CHECKS)  # header, one per check, the footnote
    y = timing["y_u"]
    row = table.split('<td class="id">y_u</td>')[1].split("</tr>")[0]
    from fqcheck.report.names import value_pm

    assert "{} ± {}".format(*value_pm(1e3 * y["offset_s"], 1e3 * y["stderr_s"])) in row
    assert "y against u (rec)" in row and "beyond tolerance" in row
