"""specs/717_quick_look.yaml: a short, clipped sweep flown in turbulence.

Truth (examples/717_quick_look/README.md, truth.yaml): one 58 s sweep, so by the
seed's Eq. 1 the record identifies down to 10 pi / T ~ 0.5 rad/s, not the 0.1 rad/s
the fit range asks for; the col_force transducer clips at +/- 16 lb; the Dryden
gust (sigma_w 1.8 m/s) lowers the coherence. Each defect must be a finding in the
report, and the fit must not be rated good. q and theta are both logged 0.02 s late but
the spec declares q's delay only: the timing check q vs d(theta)/dt finds the skew.
"""

from __future__ import annotations

import html
from pathlib import Path

import numpy as np
import pytest

from fqcheck import pipeline
from fqcheck.report import render_html
from fqcheck.report.results import Results
from fqcheck.report.words import mend
from tests.campaigns.campaign_helpers import truth

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "specs" / "717_quick_look.yaml"
DATA = ROOT / "examples" / "717_quick_look" / "cruise_short.csv"


@pytest.fixture(scope="module")
def results() -> Results:
    return pipeline.run(pipeline.load(SPEC))


@pytest.fixture(scope="module")
def report_text(results: Results) -> str:
    return html.unescape(render_html(results))


def _finding(results: Results, code: str) -> str:
    found = [f for f in results.findings if f.code == code]
    assert len(found) == 1, [f.code for f in results.findings]
    assert found[0].severity == "warning"
    return found[0].message


def test_record_too_short_for_the_fit_range(results: Results, report_text: str) -> None:
    msg = _finding(results, "record_length")
    duration = results.datasets["cruise"].duration_s
    assert duration is not None
    w_min = 10 * np.pi / duration  # seed Eq. 1
    assert f"identifies down to {w_min:.3g} rad/s" in msg
    assert "fit range starts at 0.1 rad/s" in msg
    assert mend(msg) in report_text  # as printed: the report's typography, same numbers


def test_clipped_force_transducer(results: Results, report_text: str) -> None:
    msg = _finding(results, "clipping")
    assert "channel Fcc" in msg
    force = np.genfromtxt(DATA, delimiter=",", names=True)["col_force"]
    assert np.max(np.abs(force)) == pytest.approx(16.0)  # the generator's full scale
    assert mend(msg) in report_text  # as printed: the report's typography, same numbers


def test_low_coherence_band(results: Results, report_text: str) -> None:
    msg = _finding(results, "coherence")
    fr = results.responses["q_cruise"]
    low = fr.omega[(fr.coherence < 0.6) & (fr.omega >= 0.1) & (fr.omega <= 10)]
    assert low.size > 0
    assert f"{low[0]:.3g}" in msg
    assert mend(msg) in report_text  # as printed: the report's typography, same numbers


def test_the_fit_says_the_data_do_not_resolve_it(results: Results, report_text: str) -> None:
    """Nothing is fixed (no pull-and-release, no other result to take a value from): in a
    58 s record the phugoid (0.055 rad/s) and 1/T_theta1 (0.009 rad/s) are out of reach.
    A low cost does not make the fit trustworthy; the fit must say that its parameters are
    not identifiable (singular Jacobian, infinite standard errors, zeros on their bounds,
    an unstable phugoid) and the report must show it."""
    fit = results.fits["q_cruise"]
    assert not any(p.fixed for p in fit.params.values())
    text = " ".join(fit.warnings)
    assert "not identifiable" in text
    assert all(not np.isfinite(p.stderr) for p in fit.params.values())
    assert any(p.at_bound for p in fit.params.values())
    truth_ph = truth("717_quick_look")["records"]["cruise_short"]["airframe"]["omega_ph"]
    assert abs(fit.params["omega_ph"].value / truth_ph - 1) > 1.0  # not the phugoid
    for w in fit.warnings:  # as sentences (the first letter capitalised), as printed
        assert mend(w)[1:].rstrip(".") in report_text


def test_undeclared_theta_delay_is_found(results: Results, report_text: str) -> None:
    sensors = truth("717_quick_look")["records"]["cruise_short"]["sensors"]
    declared = {"q": 0.02, "theta": 0.0}  # as in the spec
    # q - d(theta)/dt: each channel's remaining lag after its declared delay
    skew = (sensors["q"]["delay_s"] - declared["q"]) - (
        sensors["theta"]["delay_s"] - declared["theta"])
    assert skew == pytest.approx(-0.02)
    (t,) = results.timing
    o = t.offset
    assert o.offset_s == pytest.approx(skew, abs=max(3 * o.stderr_s, 0.002))
    assert 5e-4 < o.stderr_s < 0.008
    assert t.exceeds
    msg = _finding(results, "time_offset")
    assert msg.startswith("q leads d(theta)/dt by 0.0")
    assert f"`delay: {t.suggested_input_delay_s:.4f}` on channel theta" in msg
    assert t.suggested_input_delay_s == pytest.approx(sensors["theta"]["delay_s"],
                                                      abs=max(3 * o.stderr_s, 0.002))
    assert mend(msg) in report_text  # as printed: the report's typography, same numbers
