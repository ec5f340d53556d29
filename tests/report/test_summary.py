"""Summary numbers, boundary rows, the one-page summary and the parallel figure render."""

from __future__ import annotations

import functools

import numpy as np
import pytest
from markupsafe import escape as html_escape
from synthetic import muad_envelopes

from fqcheck.criteria.verdict import BoundaryRef, Verdict
from fqcheck.errors import ReportError
from fqcheck.report import parallel, plots
from fqcheck.report.results import Results
from fqcheck.report.summary import (
    boundary_rows,
    boundary_value,
    envelope_use,
    grouped_boundaries,
    key_numbers,
    quantity,
    sig,
)


def _verdict(criterion: str, values: dict[str, float], **kw: object) -> Verdict:
    return Verdict(id=f"{criterion}:x", criterion=criterion, subject="x", subject_kind="fit",
                   values=values, passed=bool(kw.pop("passed", True)), **kw)  # type: ignore[arg-type]


def test_sig_digits_and_signs() -> None:
    assert sig(0.08023459031) == "0.0802"
    assert sig(20.36473425) == "20.4"
    assert sig(0.25, 3) == "0.25"  # trailing zeros dropped
    assert sig(-1.286238863, 3) == "−1.29"  # a true minus sign
    assert sig(float("nan")) == "–" and sig(None) == "–"
    assert sig(12345678.0) == "1.23×10⁷" and sig(1e-5) == "1×10⁻⁵"


def test_key_numbers_with_units() -> None:
    assert key_numbers(_verdict("equivalent_time_delay", {"tau": 0.08023})) == "τ_e = 0.0802 s"
    cap = _verdict("cap", {"cap": 0.2521, "zeta_sp": 0.5608, "omega_sp": 1.91, "n_alpha": 14.5})
    assert key_numbers(cap) == "CAP = 0.252 1/(g s²), ζ_sp = 0.561"
    assert quantity("omega_bw", 2.13) == "ω_BW = 2.13 rad/s"
    assert quantity("resonance_db", 3.0) == "resonance = 3 dB"
    assert quantity("some_new_omega", 1.5) == "some_new_omega = 1.5 rad/s"  # units guessed


def test_muad_envelope_use_against_the_envelope_values() -> None:
    w = np.array([0.5, 1.0, 4.0])
    env = muad_envelopes(w)
    # the point at 1 rad/s uses 60 % of the upper gain envelope, the others 10 % of theirs
    dg = np.array([0.1 * env["lower_gain_db"][0], 0.6 * env["upper_gain_db"][1],
                   0.1 * env["upper_gain_db"][2]])
    dp = np.array([0.2 * env["upper_phase_deg"][0], 0.0, 0.5 * env["lower_phase_deg"][2]])
    use = envelope_use(w, dg, dp, muad_envelopes)
    assert use["gain_use"] == pytest.approx(0.6) and use["gain_omega"] == 1.0
    assert use["phase_use"] == pytest.approx(0.5) and use["phase_omega"] == 4.0
    v = _verdict("muad", {"n_points": 3.0, "n_outside": 0.0},
                 details={"omega": w.tolist(), "dgain_db": dg.tolist(),
                          "dphase_deg": dp.tolist()})
    g = dg[1]
    assert key_numbers(v, muad_envelopes) == (
        f"max. gain +{g:.2f} dB at 1 rad/s, 60 % of envelope")
    assert "phase" in key_numbers(v, muad_envelopes, both=True)
    failed = _verdict("muad", {"n_points": 60.0, "n_outside": 4.0,
                               "worst_gain_excursion_db": 0.5,
                               "worst_gain_excursion_omega": 4.48,
                               "worst_phase_excursion_deg": -3.0,
                               "worst_phase_excursion_omega": 1.0}, passed=False)
    assert key_numbers(failed, muad_envelopes).startswith("4 of 60 points outside")


def test_boundary_values_and_merged_rows() -> None:
    def ref(name: str, value: object, units: str = "", conf: str = "1src",
            source: str = "src") -> BoundaryRef:
        return BoundaryRef("mil-std-1797a", name, value, source, conf, units)

    assert boundary_value(ref("d.level_1.tau", [None, 0.1], "s")) == "≤ 0.1 s"
    assert boundary_value(ref("cap.B.level_3.zeta_sp", [0.15, None], "-")) == "≥ 0.15"
    assert boundary_value(ref("cap.B.level_1.cap", [0.085, 3.6], "1/(g s^2)")) == \
        "0.085 – 3.6 1/(g s^2)"
    assert boundary_value(ref("muad.a.num", [1.0, 2.5])) == "[1, 2.5]"  # not a range
    poly = ref("bw.C.level_1.region", [[2.5, -1], [2.5, 0.15], [100, 0.15]], "rad/s, s")
    assert boundary_value(poly) == "polygon of 3 vertices (rad/s, s)"
    v = _verdict("muad", {}, boundaries=(
        ref("muad.upper_gain.num", [3.16, 31.61, 22.79]),
        ref("muad.upper_gain.den", [1, 27.14, 1.84]),
        ref("muad.upper_phase.exponent_s", 0.0059, "s", "unverified", "other"),
    ))
    rows = boundary_rows(v)
    assert [r["name"] for r in rows] == ["upper_gain", "upper_phase.exponent_s"]
    assert rows[0]["value"] == "num [3.16, 31.61, 22.79]; den [1, 27.14, 1.84]"
    assert rows[1]["unverified"] == "yes" and rows[0]["unverified"] == ""
    groups = grouped_boundaries([*v.boundaries, *v.boundaries,
                                 BoundaryRef("spec", "x.tau", [None, 0.2], "spec", "seed")])
    assert [(g["set"], len(g["rows"])) for g in groups] == [("mil-std-1797a", 3), ("spec", 1)]


def test_summary_is_one_row_per_check_and_comparison(results: Results, html: str) -> None:
    summary = html.split('id="tab2"')[1].split("</table>")[0]
    assert summary.count("<tr><td class=\"num\">") == len(results.checks)
    assert "worst_gain_excursion_db" not in summary and " = −1.2" not in summary
    assert "τ_e = " in summary and "% of envelope" in summary
    # the MUAD row: the largest share of its envelope any cost point uses, computed here
    # from the fit's mismatch and the envelopes of reference/criteria.md section 3
    v = results.checks[0]
    rf = results.fits[v.subject].per_response[0]
    env = muad_envelopes(rf.omega)
    shares = {}
    for kind, d, up, lo in (("gain", rf.mismatch_gain_db, "upper_gain_db", "lower_gain_db"),
                            ("phase", rf.mismatch_phase_deg, "upper_phase_deg",
                             "lower_phase_deg")):
        ratio = d / np.where(d >= 0, env[up], env[lo])
        shares[kind] = (ratio.max(), rf.omega[ratio.argmax()])
    kind = max(shares, key=lambda k: shares[k][0])
    share, w = shares[kind]
    assert f"max. {kind} " in summary
    assert f"at {sig(w, 3)} rad/s, {100 * share:.0f} % of envelope" in summary
    cmp = html.split('id="tab3"')[1].split("</table>")[0]
    assert cmp.count("<tr><td class=\"num\">") == len(results.comparisons)
    for c in results.comparisons:  # the finding its verdict rests on (the deciding part)
        first = c.components[0].sentence.split(":")[0].replace("0.3-10", "0.3–10")
        assert html_escape(first) in cmp


def test_parallel_figures_byte_identical_to_serial(results: Results) -> None:
    fits = list(results.fits.values())
    jobs: list[parallel.Job] = [
        (f"fig{i}", functools.partial(plots.bode_figure, f, results.responses))
        for i, f in enumerate(fits[:3], 1)
    ]
    jobs.append(("figbad", functools.partial(divmod, 1, 0)))
    serial = parallel.render_svgs(jobs, processes=1)
    forked = parallel.render_svgs(jobs, processes=2)
    assert serial[:3] == forked[:3] and all(isinstance(s, str) for s in serial[:3])
    assert isinstance(serial[3], ZeroDivisionError)
    assert isinstance(forked[3], ZeroDivisionError)


def test_jobs_setting(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("FQCHECK_JOBS", "3")
    assert parallel.processes_wanted(10) == 3 and parallel.processes_wanted(2) == 2
    monkeypatch.setenv("FQCHECK_JOBS", "many")
    with pytest.raises(ReportError, match="FQCHECK_JOBS"):
        parallel.processes_wanted(4)


def test_serial_html_equals_parallel_html(results: Results, html: str,
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    from fqcheck.report.html import render_html

    monkeypatch.setenv("FQCHECK_JOBS", "1")
    assert render_html(results) == html  # the fixture rendered with the pool
