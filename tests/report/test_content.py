"""What the report says, read back from the PDF text: page 1 states the verdict and its
reasons, keys have display names and units, boundaries are printed once, provenance is
dated and hashed on one line, every fit, check and comparison keeps its numbers."""

from __future__ import annotations

import io
import re
import subprocess
import sys
from pathlib import Path

import pypdf
import pytest
from synthetic import CLIP_LB, STARTED, make_results

from fqcheck.report import compare_plots, criteria_charts, names, timeplots, words
from fqcheck.report.executive import merge_findings
from fqcheck.report.pdf import render_pdf
from fqcheck.report.provenance import commit_text, document_datetime, git_state
from fqcheck.report.records import decimate_minmax
from fqcheck.report.results import Results


def _pages(pdf: bytes) -> list[str]:
    reader = pypdf.PdfReader(io.BytesIO(pdf))
    return [" ".join((p.extract_text() or "").split()) for p in reader.pages]


@pytest.fixture(scope="module")
def pages(pdf_bytes: bytes) -> list[str]:
    return _pages(pdf_bytes)


def test_page_one_states_the_verdict_and_each_reason(results: Results, pages: list[str]) -> None:
    first = pages[0]
    assert "✗ FAIL The data show the claim false at 95 % confidence" in first
    n = len(results.claim_outcomes)
    assert f"of the {n} items in the claim" in first
    # every required item that did not pass is named on page 1 with its reason
    for v in results.checks:
        if v.in_claim and v.result != "pass":
            assert v.id in first, v.id
    assert "Level 2 on the estimate (95 %: Level 2)" in first  # the fail, briefly
    assert "Levels 1–2" in first  # the inconclusive CAP, ζ_sp and ω_sp not raw keys
    assert "transparency_cruise" in first and "12.9× the record length" in first
    assert "Re-fly".upper() in first and "≈ 52 min" in first  # 12.9 x 240 s of sweeps
    assert "Prepared by" in first and "Approved by" in first
    assert "Report generated 2024-06-01 12:00 UTC" in first
    assert "commit 0123456789ab" in first


def test_no_raw_keys_or_ascii_typography(pages: list[str]) -> None:
    # before the appendices: Appendix A names each boundary by its key in the boundary set
    # (what settings.boundaries takes), Appendix D is the spec verbatim
    text = " ".join(pages).split("Appendix A Boundaries")[0]
    for raw in ("altitude_ft", "V_tas_mps", "zeta_sp", "omega_sp", "+-", "+/-", "`",
                "<CAT>", "gain_limited"):
        assert raw not in text, raw
    assert "Altitude, ft" in text and "TAS, m/s" in text
    assert "ζ_sp" in text and "ω_sp" in text


def test_values_with_standard_errors_and_units(results: Results, pages: list[str]) -> None:
    text = " ".join(pages)
    assert "τ_e = 0.200 ± 0.012 s" in text  # value rounded to its error's second digit
    assert "CAP = 0.1104 ± 0.0040 1/(g s²)" in text
    fit = results.fits["col_orig_cruise"]
    k = fit.params["K"]
    val, err = names.value_pm(k.value, k.stderr)
    assert f"K {val} {err} in/lb" in text
    assert not re.search(r"\de[-−+]?0", text)  # never e-notation (a true minus too)


def test_boundaries_printed_once_and_referenced(results: Results, pages: list[str]) -> None:
    text = " ".join(pages)
    for b in results.boundaries:
        assert text.count(b.name) == 1, b.name  # Appendix A only
    assert re.search(r"boundaries A\d+(–A\d+)?", text)
    assert "Appendix A Boundaries" in text


def test_every_fit_check_and_comparison_keeps_its_numbers(results: Results,
                                                          pages: list[str]) -> None:
    text = " ".join(pages)
    for fit in results.fits.values():
        assert f"Fit {fit.name}:" in text
        assert names.fixed(fit.cost, ("sig", 3)) in text
        for name, p in fit.params.items():
            if not p.fixed:
                assert names.value_pm(p.value, p.stderr)[0] in text, (fit.name, name)
    for i, v in enumerate(results.checks, 1):
        assert f"check {i}, {v.id}" in text
    for c in results.comparisons:
        assert f"Comparison {c.id}." in text
        for d in c.param_differences:
            assert names.value_pm(d.difference, d.resolvable)[0] in text


def test_report_date_is_the_run_unless_source_date_epoch(results: Results,
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    assert document_datetime(results.provenance).strftime("%Y-%m-%dT%H:%M:%SZ") == STARTED
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    assert document_datetime(results.provenance).year == 2023
    from fqcheck.report.html import render_html

    html = render_html(results)
    assert 'content="2023-11-14T22:13:20Z"' in html and "fixed by SOURCE_DATE_EPOCH" in html
    reader = pypdf.PdfReader(io.BytesIO(render_pdf(html)))
    assert reader.metadata is not None
    assert str(reader.metadata.get("/CreationDate", "")).startswith("D:20231114221320")


def test_hashes_do_not_wrap(results: Results, pdf_bytes: bytes) -> None:
    reader = pypdf.PdfReader(io.BytesIO(pdf_bytes))
    lines = [ln for p in reader.pages for ln in (p.extract_text() or "").splitlines()]
    for f in results.inputs:
        assert any(f.sha256 in ln for ln in lines), f.path


def test_time_history_marks_the_clipped_input(results: Results, html: str) -> None:
    rec = next(iter(results.records.values()))
    fcc = next(c for c in rec.channels if c.name == "Fcc")
    assert fcc.clipped and fcc.role == "input"
    assert max(abs(float(x)) for x in fcc.values) == pytest.approx(CLIP_LB)
    assert "Clipped (flat at an extreme value)" in html and "Fcc of cruise" in html
    fig = timeplots.time_history_figure([rec])
    red = [ln for ax in fig.axes for ln in ax.lines if ln.get_color() == timeplots.CLIP["color"]]
    assert red  # the clipped runs drawn in red
    assert len(fig.axes) == len(rec.channels)


def test_decimation_keeps_extremes() -> None:
    import numpy as np

    t = np.linspace(0, 10, 10001)
    x = np.sin(7 * t)
    x[5000] = 3.0  # a spike
    td, xd = decimate_minmax(t, x, 200)
    assert len(xd) <= 200 and xd.max() == 3.0 and xd.min() == pytest.approx(x.min())
    assert np.all(np.diff(td) > 0)


def test_ratio_plot_has_the_claims_band_and_fits_the_data(results: Results) -> None:
    import numpy as np

    c = results.comparisons[0]
    b, a = (results.fits[x] for x in (c.baseline, c.candidate))
    band = (c.claim_omega, c.claim_band.gain_low_db, c.claim_band.gain_high_db,
            c.claim_band.phase_half_deg)
    fig = compare_plots.comparison_figure(c, results.responses[b.responses[0]],
                                          results.responses[a.responses[0]], b, a, None, band)
    r_gain = fig.axes[3]
    assert len(r_gain.collections) == 1  # the band, filled
    lo, hi = r_gain.get_ylim()
    assert lo <= float(np.min(band[1])) and hi >= float(np.max(band[2]))
    assert hi - lo < 20.0  # scaled to the data, not to the envelopes at 0.1 rad/s
    x0, _ = r_gain.get_xlim()
    assert x0 > 0.9 * float(c.omega[0]) / 1.15
    assert "re 1 in/lb" in " ".join(t.get_text() for ax in fig.axes for t in ax.texts)


def test_criteria_chart_names_each_point_and_keeps_the_legend_off_the_axes(
        results: Results) -> None:
    vs = [v for v in results.checks if v.criterion == "cap"]
    fig = criteria_charts.cap_chart(vs)
    ax = fig.axes[0]
    legend = ax.get_legend()
    texts = [t.get_text() for t in legend.get_texts()]
    assert any(t.startswith("1: ") for t in texts)
    fig.canvas.draw()
    box = legend.get_window_extent()
    assert box.y1 <= ax.get_window_extent().y0  # below the axes, not over the boxes
    assert len(ax.containers) == len(vs)  # one marker with whiskers per point


def test_names_and_rounding() -> None:
    assert names.condition_label("altitude_ft") == "Altitude, ft"
    assert names.condition_label("cg_percent_mac") == "CG, % MAC"
    assert names.condition_label("pitch_angle_deg") == "Pitch angle, deg"
    assert names.symbol("inv_T_theta2") == "1/T_θ2"
    assert names.value_pm(0.079654, 0.0012345) == ("0.0797", "0.0012")
    assert names.value_pm(20.401, 0.036) == ("20.401", "0.036")
    assert names.value_pm(1234.5, 56.0) == ("1234", "56")
    # a fit to an exact model: not 17 decimals
    assert names.value_pm(0.6999999999999996, 1.5e-16) == ("0.700000", "1.5×10⁻¹⁶")
    assert names.value_pm(0.0, 3e-12) == ("0", "3.0×10⁻¹²")
    assert names.fixed(7.69e-05, ("sig", 3)) == "7.69×10⁻⁵"
    assert names.fixed(2.0, ("sig", 3)) == "2.00"  # one rule per quantity: 2.00 beside 1.45
    assert names.fixed(-0.5, ("dec", 1)) == "−0.5"
    assert names.k_units("(deg/s)/lb", 1) == "(deg/s)/lb·(rad/s)"
    assert names.statement("gain_limited", 0.0) == "gain-limited: no"


def test_words_mend_without_changing_numbers() -> None:
    s = ("zeta_sp 0.5761 vs 0.574 (-0.4 %; -0.002126 +/- 0.037); supply polygons "
         "bandwidth.<CAT>.level_<n>.region.")
    out = words.mend(s, "B")
    assert "ζ_sp 0.5761 vs 0.574 (−0.4 %; −0.002126 ± 0.037)" in out
    assert "bandwidth.B.level_1/2/3.region" in out and "<" not in out
    assert words.mend("over 0.3-10 rad/s") == "over 0.3–10 rad/s"
    assert words.mend("refitted at +1 sigma; the sigma_f") == "refitted at +1 σ; the sigma_f"
    assert words.record_factor("a: about 12.9x the record length (or 13x the sweeps); b: "
                               "about 21.4x the record length (or 22x the sweeps)") == (21.4, 22)


def test_near_identical_findings_merge_into_ranges() -> None:
    rows = [("info", "record_length", f"q_{k}",
             f"the {n} s record (2 segments) identifies down to {w} rad/s")
            for k, (n, w) in enumerate(((243, 0.129), (238, 0.132), (246, 0.127)))]
    (merged,) = merge_findings(rows)
    assert merged["subjects"] == "q_0, q_1, q_2"
    assert merged["message"] == ("the 238 to 246 s record (2 segments) identifies down to "
                                 "0.127 to 0.132 rad/s")


def test_git_state_of_a_repository(tmp_path: Path) -> None:
    run = {"cwd": tmp_path, "check": True, "capture_output": True}
    subprocess.run(["git", "init", "-q"], **run)  # type: ignore[call-overload]
    spec = tmp_path / "a.yaml"
    spec.write_text("x: 1\n")
    subprocess.run(["git", "add", "a.yaml"], **run)  # type: ignore[call-overload]
    subprocess.run(["git", "-c", "user.email=t@t", "-c", "user.name=t", "commit", "-qm", "a"],
                   **run)  # type: ignore[call-overload]
    state = git_state(spec)
    assert len(state["commit"]) == 40 and state["dirty"] == "no"
    spec.write_text("x: 2\n")
    state = git_state(spec)
    assert state["dirty"] == "yes" and state["file_modified"] == "yes"
    assert commit_text({f"spec_{k}": v for k, v in state.items()}, "spec").endswith(
        "(work tree modified; this file modified or untracked)")
    assert git_state(tmp_path.parent / "nowhere" / "x.yaml") == {}


def test_json_only_loads_no_renderer(tmp_path: Path) -> None:
    """``write_report(..., formats=("json",))`` in a fresh interpreter: results.json only,
    and neither matplotlib nor weasyprint imported."""
    code = (
        "import sys; sys.path.insert(0, 'tests/report'); from synthetic import make_results; "
        "from fqcheck.report.writer import write_report; "
        f"write_report(make_results(1), {str(tmp_path)!r}, formats=('json',)); "
        "print(sorted(m for m in ('matplotlib', 'weasyprint') if m in sys.modules))")
    root = Path(__file__).resolve().parents[2]
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True,
                         text=True, check=True)
    assert out.stdout.strip() == "[]"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.json"]


def test_page_counts_stay_lean() -> None:
    """Four conditions (12 fits, 12 MUAD checks, 4 comparisons) fit in a short report."""
    from fqcheck.report.html import render_html

    pdf = render_pdf(render_html(make_results(n_conditions=4)))
    assert len(_pages(pdf)) <= 16
