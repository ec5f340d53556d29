"""The example-data generator: reproducible bytes, and data that match their documented truth."""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import signal
from sweepgen.atmosphere import dryden_w
from sweepgen.campaigns import build_record
from sweepgen.constants import DEG, INTERNAL_HZ
from sweepgen.models import Airframe, airframe_ss, channel_tf, eq4_truth
from sweepgen.truth import rounded
from sweepgen.writer import time_decimals, write_csv

from fqcheck.data.models import TransferFunctionModel

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="module")
def orig_cruise():
    rec, built = build_record("717_column", "orig_cruise")
    return rec, built


def _truth(campaign: str, record: str) -> dict:
    with open(EXAMPLES / campaign / "truth.yaml", encoding="utf-8") as f:
        return yaml.safe_load(f)["records"][record]


def _tf(d: dict, extra_delay: float = 0.0) -> TransferFunctionModel:
    return TransferFunctionModel(tuple(d["num"]), tuple(d["den"]), d["delay_s"] + extra_delay)


def _h1(x: np.ndarray, y: np.ndarray, fs: float, nper: int):
    """Welch H1 estimate and coherence, omega in rad/s (an independent, plain estimate)."""
    x = x - x.mean()
    y = y - y.mean()
    f, pxy = signal.csd(x, y, fs=fs, nperseg=nper)
    _, pxx = signal.welch(x, fs=fs, nperseg=nper)
    _, pyy = signal.welch(y, fs=fs, nperseg=nper)
    return 2 * np.pi * f, pxy / pxx, np.abs(pxy) ** 2 / (pxx * pyy)


def test_regenerated_record_is_byte_identical(orig_cruise, tmp_path):
    rec, built = orig_cruise
    out = tmp_path / "orig_cruise.csv"
    write_csv(out, built.columns, time_decimals(rec.sample_hz))
    assert out.read_bytes() == (EXAMPLES / "717_column" / "orig_cruise.csv").read_bytes()


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def same_to_significant(fresh: str, committed: str, rel: float = 1e-8, abs_: float = 1e-12
                        ) -> list[str]:
    """Differences between two texts read as words and numbers: the words must be equal,
    the numbers within max(abs_, rel |committed|). Returns the differing pairs."""
    words_a, words_b = _NUMBER.split(fresh), _NUMBER.split(committed)
    nums_a, nums_b = _NUMBER.findall(fresh), _NUMBER.findall(committed)
    if words_a != words_b or len(nums_a) != len(nums_b):
        return ["the texts differ in more than their numbers"]
    return [f"{a} != {b}" for a, b in zip(nums_a, nums_b, strict=True)
            if abs(float(a) - float(b)) > max(abs_, rel * abs(float(b)))]


def test_command_line_regenerates_a_campaign(tmp_path):
    """``python examples/generate.py 717_quick_look --out DIR``: the records byte for byte,
    the truth and its README to 8 significant figures (docs/examples.md: the truth's
    equivalent systems are optimiser results, whose last digits move with the
    numpy/scipy release; with constraints.txt they too are byte for byte)."""
    r = subprocess.run([sys.executable, str(EXAMPLES / "generate.py"), "717_quick_look",
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    made = sorted(p.name for p in (tmp_path / "717_quick_look").iterdir())
    assert made == ["README.md", "cruise_short.csv", "truth.yaml"]
    for name in made:
        fresh = (tmp_path / "717_quick_look" / name).read_bytes()
        committed = (EXAMPLES / "717_quick_look" / name).read_bytes()
        if name.endswith(".csv"):
            assert fresh == committed, name
        else:
            assert same_to_significant(fresh.decode(), committed.decode()) == [], name


def test_the_text_comparison_can_fail():
    assert same_to_significant("K: 0.123456789", "K: 0.123456788") == []
    assert same_to_significant("K: 0.1234567", "K: 0.1234568") == ["0.1234567 != 0.1234568"]
    assert same_to_significant("K: 1", "k: 1") != []


def test_committed_truth_matches_regenerated_truth(orig_cruise):
    _, built = orig_cruise
    committed = _truth("717_column", "orig_cruise")
    fresh = rounded(built.truth, 10)
    for key in ("airframe", "feel", "events", "sensors"):
        assert committed[key] == fresh[key], key
    # an optimiser result: to 8 significant figures across the allowed releases
    key = "end_to_end_q_col_force_equivalent"
    assert committed[key].keys() == fresh[key].keys()
    for name, value in committed[key].items():
        if isinstance(value, str):
            assert fresh[key][name] == value, name
        else:
            assert fresh[key][name] == pytest.approx(value, rel=1e-8, abs=1e-12), name


def test_noise_free_column_follows_the_feel_model(orig_cruise):
    rec, built = orig_cruise
    t = np.arange(len(built.clean["col_force"])) / INTERNAL_HZ
    # independent route: exact FOH discretisation of Eq. 6 via cont2discrete + dlsim
    f = rec.feel
    h = 1.0 / INTERNAL_HZ
    sysd = signal.cont2discrete(([f.eq6_K], [1.0, 2 * f.zeta * f.omega, f.omega**2]), h,
                                method="foh")
    n_delay = round(f.delay_s / h)
    force = built.clean["col_force"]
    u = np.concatenate([np.full(n_delay, force[0]), force[:-n_delay]])  # held before t = 0
    _, y = signal.dlsim(sysd, u)
    # the two discretisations start from different initial-state conventions: skip 1 s
    err = np.max(np.abs(np.ravel(y) - built.clean["col_pos"])[INTERNAL_HZ:])
    assert err < 1e-6 * np.max(np.abs(built.clean["col_pos"]))
    assert t[-1] > 200


def test_measured_column_response_matches_truth_0p3_to_30(orig_cruise):
    _, built = orig_cruise
    truth = _truth("717_column", "orig_cruise")
    c = built.columns
    w, H, coh = _h1(c["col_force"], c["col_pos"], 50.0, 512)
    Ht = _tf(truth["transfer_functions"]["col_pos/col_force"]).evaluate(w)
    band = (w > 1.0) & (w < 30.0)
    gain_err = 20 * np.log10(np.abs(H[band] / Ht[band]))
    phase_err = np.degrees(np.angle(H[band] / Ht[band]))
    assert np.max(np.abs(gain_err)) < 0.5
    assert np.max(np.abs(phase_err)) < 3.0
    assert np.min(coh[band]) > 0.95
    # the original column is the seed's SIMONA column, and Eq. 6's K is K_s omega^2
    feel = truth["feel"]
    assert (feel["omega"], feel["zeta"]) == (20.4, 0.41)
    assert pytest.approx(feel["static_gain_in_per_lb"] * 20.4**2, rel=1e-9) == feel["eq6_K"]


def test_measured_pitch_rate_matches_truth_after_sensor_delay(orig_cruise):
    _, built = orig_cruise
    truth = _truth("717_column", "orig_cruise")
    c = built.columns
    w, H, coh = _h1(c["col_pos"], c["q"], 50.0, 2048)
    d_q = truth["sensors"]["q"]["delay_s"]
    assert d_q == pytest.approx(0.020)
    Ht = _tf(truth["transfer_functions"]["q/col_pos"], d_q).evaluate(w)
    band = (w > 0.8) & (w < 8.0) & (coh > 0.9)
    assert band.sum() > 20
    ratio = H[band] / Ht[band]
    assert np.median(np.abs(20 * np.log10(np.abs(ratio)))) < 0.5
    assert np.median(np.abs(np.degrees(np.angle(ratio)))) < 3.0


def test_force_has_content_across_the_documented_band(orig_cruise):
    _, built = orig_cruise
    f, p = signal.welch(built.columns["col_force"], fs=50.0, nperseg=1024)
    w = 2 * np.pi * f

    def band_db(a: float, b: float) -> float:
        m = (w >= a) & (w < b)
        return 10 * math.log10(float(np.mean(p[m])))

    mid = band_db(1.0, 3.0)
    assert band_db(20.0, 30.0) > mid - 25.0
    assert band_db(30.0, 40.0) > mid - 25.0
    assert band_db(45.0, 70.0) < band_db(30.0, 40.0) - 6.0  # the pilot stops near 38 rad/s
    sweeps = [e for e in built.events if e["event"].startswith("sweep")]
    assert len(sweeps) == 2
    for e in sweeps:
        assert e["omega_min"] < 0.4 and e["omega_max"] == pytest.approx(38.0)
        assert 100.0 < e["end_s"] - e["start_s"] < 130.0


def test_small_inputs_at_low_frequency(orig_cruise):
    _, built = orig_cruise
    e = next(e for e in built.events if e["event"] == "sweep_1")
    t = built.columns["time"]
    f = built.columns["col_force"]
    low = (t > e["start_s"]) & (t < e["start_s"] + 30.0)
    mid = (t > e["start_s"] + 60.0) & (t < e["start_s"] + 90.0)
    assert np.max(np.abs(f[low])) < 0.6 * np.max(np.abs(f[mid]))


def test_airframe_modes_are_the_design_and_eq4_structure_holds():
    a = Airframe(V_tas_mps=120.0, omega_sp=1.7, zeta_sp=0.5, inv_T_theta2=0.8,
                 omega_ph=0.11, zeta_ph=0.07, X_alpha=6.0, nz_per_unit=0.15,
                 delay_s=0.05, lever_m=3.0)
    ss = airframe_ss(a)
    poles = np.linalg.eigvals(ss.A)
    wanted = np.concatenate([
        np.roots([1, 2 * 0.07 * 0.11, 0.11**2]), np.roots([1, 2 * 0.5 * 1.7, 1.7**2])])
    assert np.allclose(np.sort_complex(poles), np.sort_complex(wanted), atol=1e-10)
    num, _ = channel_tf(ss, 0)
    zeros = np.roots(num)
    assert np.min(np.abs(zeros)) < 1e-9  # q/delta has a zero at s = 0 (Eq. 4)
    t = eq4_truth(a)
    assert t["inv_T_theta2"] == pytest.approx(0.8, rel=1e-10)
    assert t["n_alpha_g_per_rad"] == pytest.approx(120.0 / 9.80665 * 0.8, rel=1e-10)
    assert t["CAP"] == pytest.approx(1.7**2 / (120.0 / 9.80665 * 0.8), rel=1e-10)
    # nz = (V/g)(q - alpha_dot) for the body alpha: check on the transfer functions (no gust)
    w = np.array([0.3, 1.0, 3.0])
    s = 1j * w
    hq = np.polyval(num, s) / np.polyval(channel_tf(ss, 0)[1], s) / DEG
    na, da = channel_tf(ss, 2)
    ha = np.polyval(na, s) / np.polyval(da, s) / DEG
    nn, dn = channel_tf(ss, 3)
    hn = np.polyval(nn, s) / np.polyval(dn, s)
    assert np.allclose(hn, 120.0 / 9.80665 * (hq - s * ha), rtol=1e-8)


def test_dryden_filter_has_the_stated_sigma():
    dr = dryden_w(1.5, 533.4, 100.0)
    rng = np.random.default_rng(0)
    n = 400_000
    t = np.arange(n) / INTERNAL_HZ
    e = rng.standard_normal(n) * math.sqrt(INTERNAL_HZ)
    _, y, _ = signal.lsim(dr, e, t)
    assert np.std(y[20_000:]) == pytest.approx(1.5, rel=0.1)


def test_truth_file_tf_product_is_end_to_end():
    truth = _truth("717_column", "new_approach")
    tfs = truth["transfer_functions"]
    w = np.logspace(-1, 1, 7)
    prod = _tf(tfs["q/col_pos"]).evaluate(w) * _tf(tfs["col_pos/col_force"]).evaluate(w)
    assert np.allclose(_tf(tfs["q/col_force"]).evaluate(w), prod, rtol=1e-7)
    e = truth["end_to_end_q_col_force_equivalent"]
    assert e["cost"] < 5.0
    # the equivalent delay adds the column's lag (about 2 zeta/omega) to the airframe's
    air = truth["airframe"]
    feel = truth["feel"]
    lag = 2 * feel["zeta"] / feel["omega"]
    assert e["tau_s"] == pytest.approx(air["tau_s"] + feel["delay_s"] + lag, abs=0.02)


def test_certification_truth_is_consistent_and_levels_differ():
    with open(EXAMPLES / "717_certification" / "truth.yaml", encoding="utf-8") as f:
        recs = yaml.safe_load(f)["records"]
    assert set(recs) == {"climb", "cruise", "approach", "landing"}
    levels = {}
    for name, r in recs.items():
        a = r["airframe"]
        V = r["condition"]["V_tas_mps"]
        n_alpha = V / 9.80665 * a["inv_T_theta2"]
        assert a["n_alpha_g_per_rad"] == pytest.approx(n_alpha, rel=1e-8)
        assert a["CAP"] == pytest.approx(a["omega_sp"] ** 2 / n_alpha, rel=1e-8)
        assert "V_tas" in r["columns"]
        levels[name] = r["expected_levels"]
    assert levels["cruise"]["zeta_sp"] == 2 and recs["cruise"]["airframe"]["zeta_sp"] < 0.30
    assert levels["landing"]["equivalent_delay"] == 2
    assert recs["landing"]["end_to_end_q_col_force_equivalent"]["tau_s"] > 0.10
    assert levels["climb"] == {"category": "B", "CAP": 1, "zeta_sp": 1, "equivalent_delay": 1}


def _records(campaign: str) -> dict:
    with open(EXAMPLES / campaign / "truth.yaml", encoding="utf-8") as f:
        return yaml.safe_load(f)["records"]


def test_tifs_truth_reproduces_the_seed_table_1():
    r = _records("tifs_glt")["glt_sweeps"]
    m, t = r["q_model_equivalent"], r["q_tifs_equivalent"]
    assert (m["omega_sp"], m["zeta_sp"], m["tau_s"]) == pytest.approx((1.220, 0.71, 0.150),
                                                                       abs=1e-6)
    assert t["omega_sp"] == pytest.approx(1.36, abs=0.015)
    assert t["zeta_sp"] == pytest.approx(0.81, abs=0.015)
    assert t["tau_s"] == pytest.approx(0.200, abs=0.003)
    lo, hi = r["model_following"]["above_muad_upper_gain_rad_s"]
    assert 2.5 < lo < 3.6 and 5.9 < hi < 8.0
    # the following error is small below 2.5 rad/s: evaluate the exact M(s)
    mf = _tf(r["transfer_functions"]["q_tifs/q_model (model computer)"])
    w = np.linspace(0.1, 2.5, 25)
    assert np.max(np.abs(20 * np.log10(np.abs(mf.evaluate(w))))) < 1.0
    assert np.max(np.abs(np.degrees(np.angle(mf.evaluate(w))))) < 3.0


def test_tifs_model_channel_is_recorded_late_by_the_documented_async():
    d = np.genfromtxt(EXAMPLES / "tifs_glt" / "glt_sweeps.csv", delimiter=",", names=True)
    r = _records("tifs_glt")["glt_sweeps"]
    # the record starts and ends at trim: the whole-record DFT ratio needs no window
    x = np.fft.rfft(d["col_pos"] - d["col_pos"][0])
    y = np.fft.rfft(d["q_model"] - d["q_model"][0])
    w = 2 * np.pi * np.fft.rfftfreq(len(d["time"]), 1 / 50.0)
    im = _tf(r["transfer_functions"]["q_model/col_pos (model computer)"])
    band = (w > 1.0) & (w < 8.0) & (np.abs(x) > 0.2 * np.median(np.abs(x[(w > 1) & (w < 8)])))
    extra_phase = np.unwrap(np.angle(y[band] / x[band] / im.evaluate(w[band])))
    slope = np.polyfit(w[band], extra_phase, 1)[0]
    assert -slope == pytest.approx(0.025, abs=0.001)


def test_simona_motion_delay_truth_and_data():
    r = _records("simona")["motion_pitch"]
    assert r["equivalent_delay"]["tau_s"] == pytest.approx(0.012, abs=3e-4)
    pm = _tf(r["transfer_functions"]["q_platform/q_command"])
    w = np.logspace(-1, 1, 30)
    assert np.max(np.abs(20 * np.log10(np.abs(pm.evaluate(w))))) < 0.05  # negligible dynamics
    d = np.genfromtxt(EXAMPLES / "simona" / "motion_pitch.csv", delimiter=",", names=True)
    w, H, _ = _h1(d["q_command"], d["q_platform"], 50.0, 8192)
    band = (w > 0.3) & (w < 10.0)
    slope = np.polyfit(w[band], np.unwrap(np.angle(H[band])), 1)[0]
    assert -slope == pytest.approx(r["equivalent_delay"]["tau_s"], abs=5e-4)
    col = _records("simona")["column_sweeps"]["feel"]
    assert (col["omega"], col["zeta"]) == (20.4, 0.41)


def test_md11_pull_and_release_shows_the_true_phugoid():
    from scipy import optimize

    r = _records("md11_bare_airframe")["sweeps_and_phugoid"]
    assert r["sample_hz"] == 10 and r["airframe"]["tau_s"] == 0.0
    assert "col_pos" not in r["columns"] and "elevator" in r["columns"]
    ev = next(e for e in r["events"] if e["event"] == "pull_release")
    d = np.genfromtxt(EXAMPLES / "md11_bare_airframe" / "sweeps_and_phugoid.csv", delimiter=",",
                      names=True)
    m = (d["time"] > ev["release_s"] + 10.0) & (d["time"] < ev["end_s"])
    t = d["time"][m] - d["time"][m][0]
    v = d["V_tas"][m]

    def resid(x):
        a, wn, z, ph, c = x
        return a * np.exp(-z * wn * t) * np.cos(wn * math.sqrt(1 - z * z) * t + ph) + c - v

    x0 = [np.ptp(v) / 2, 0.08, 0.05, 0.0, v.mean()]
    lo, hi = [0.0, 0.02, 0.0, -4.0, -np.inf], [np.inf, 0.5, 0.5, 4.0, np.inf]
    best = min((optimize.least_squares(resid, [x0[0], x0[1], x0[2], p, x0[4]], bounds=(lo, hi))
                for p in np.linspace(-3, 3, 7)), key=lambda s: s.cost)
    assert best.x[1] == pytest.approx(r["airframe"]["omega_ph"], rel=0.05)
    assert best.x[2] == pytest.approx(r["airframe"]["zeta_ph"], abs=0.03)


def test_md11_and_md10_are_almost_identical_but_not_equal():
    recs = _records("md11_md10_str")
    a, b = recs["md11_lase"]["airframe"], recs["md10"]["airframe"]
    assert a["omega_sp"] != b["omega_sp"]
    assert abs(a["omega_sp"] / b["omega_sp"] - 1) < 0.03
    assert abs(a["zeta_sp"] - b["zeta_sp"]) < 0.03
    assert abs(a["tau_s"] - b["tau_s"]) <= 0.005 + 1e-12
    assert recs["md11_lase"]["derivatives"]["M_q_bare"] > recs["md11_lase"]["derivatives"]["M_q"]
