"""Fixed values that name another fit's result: order, resolution, provenance, uncertainty.

Known system, built here with numpy polynomial products: an airframe whose q/delta is seed
Eq. 4 and whose nz/delta has the seed Eq. 5 numerator with a zero at s = 0 and a tail-lift
pair (-5, +6), one denominator, one delay; and an end-to-end q/F = (q/delta) times a
first-order column lag. The spec lists the end-to-end fit first: it fixes both pitch zeros
from the simultaneous q + nz fit, which must therefore run first.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import loes, pipeline
from fqcheck.errors import SpecError
from fqcheck.pipeline.fits import _propagated

G = 9.80665
V = 150.0
TRUE = dict(K_q=2.4, it1=0.02, it2=0.95, w_ph=0.09, z_ph=0.06, w_sp=1.9, z_sp=0.55,
            tau=0.03, K_nz=-0.015, nz_rhp=-5.0, nz_small=0.01, nz_lhp=6.0, lag=12.0)


def _quad(z: float, w: float) -> np.ndarray:
    return np.array([1.0, 2 * z * w, w * w])


def _models() -> dict[str, dict[str, object]]:
    t = TRUE
    den = np.polymul(_quad(t["z_ph"], t["w_ph"]), _quad(t["z_sp"], t["w_sp"]))
    q = t["K_q"] * np.polymul([1.0, 0.0], np.polymul([1.0, t["it1"]], [1.0, t["it2"]]))
    nz = t["K_nz"] * np.polymul(np.polymul([1.0, 0.0], [1.0, t["nz_small"]]),
                                np.polymul([1.0, t["nz_rhp"]], [1.0, t["nz_lhp"]]))
    qf = np.polymul(q, [t["lag"]])
    return {"q": {"num": q.tolist(), "den": den.tolist(), "delay": t["tau"]},
            "nz": {"num": nz.tolist(), "den": den.tolist(), "delay": t["tau"]},
            "qF": {"num": qf.tolist(), "den": np.polymul(den, [1.0, t["lag"]]).tolist(),
                   "delay": t["tau"]}}


def _write(tmp_path: Path, e2e_fixed: dict[str, object], sp_extra: dict[str, object] | None = None
           ) -> Path:
    m = _models()
    ph = {"omega_ph": TRUE["w_ph"], "zeta_ph": TRUE["z_ph"]}
    doc = {
        "fqcheck": 1, "title": "references between fits",
        "settings": {"category": "B"},
        "datasets": {k: {"model": v, "condition": {"V_tas_mps": V}} for k, v in m.items()},
        "responses": {"q": {"dataset": "q"}, "nz": {"dataset": "nz"}, "qF": {"dataset": "qF"}},
        "fits": {
            "e2e": {"response": "qF", "form": "pitch_rate_4th", "range": [0.3, 10],
                    "fixed": {**ph, **e2e_fixed}},
            "sp": {"responses": ["q", "nz"], "form": ["pitch_rate_4th", "normal_accel_4th"],
                   "range": [0.3, 10], "fixed": {**ph, "inv_T_nz2": 0.0},
                   "bounds": {"inv_T_nz1": [-50, -0.3]}, "share": ["tau"],
                   **(sp_extra or {})},
        },
        "checks": [{"criterion": "cap", "fit": "sp"}],
    }
    path = tmp_path / "specs" / "refs.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


REFS = {"inv_T_theta1": "fits.sp.inv_T_theta1", "inv_T_theta2": "fits.sp.q.inv_T_theta2"}


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory):
    return pipeline.run(pipeline.load(_write(tmp_path_factory.mktemp("refs"), REFS)))


def test_the_referenced_fit_runs_first_and_its_values_are_used(results) -> None:
    sp, e2e = results.fits["sp"], results.fits["e2e"]
    assert list(results.fits) == ["sp", "e2e"]  # dependency order, not document order
    assert sp.params["q.inv_T_theta2"].value == pytest.approx(TRUE["it2"], rel=1e-4)
    assert sp.params["omega_sp"].value == pytest.approx(TRUE["w_sp"], rel=1e-5)
    assert sp.params["nz.inv_T_nz1"].value == pytest.approx(TRUE["nz_rhp"], rel=1e-4)
    for name, ref in REFS.items():
        p = e2e.params[name]
        src = sp.params[f"q.{name}"]
        assert p.fixed and p.value == src.value and p.source == ref
        assert p.stderr == src.stderr  # the source's standard error travels with the value
    assert not e2e.params["K"].source and not e2e.params["omega_ph"].source


def test_share_gives_one_delay_to_both_responses(results) -> None:
    sp = results.fits["sp"]
    assert "tau" in sp.params and "q.tau" not in sp.params and "nz.tau" not in sp.params
    assert sp.params["tau"].value == pytest.approx(TRUE["tau"], abs=1e-5)


def test_a_criterion_reads_the_first_responses_parameters(results) -> None:
    """CAP on the q + nz fit: n/alpha = (V/g)(1/T_theta2) with q's identified 1/T_theta2."""
    (cap,) = results.checks
    it2 = results.fits["sp"].params["q.inv_T_theta2"].value
    assert cap.evaluated
    assert cap.values["n_alpha"] == pytest.approx(V / G * it2, rel=1e-12)
    assert cap.values["cap"] == pytest.approx(TRUE["w_sp"] ** 2 / (V / G * TRUE["it2"]),
                                              rel=1e-3)


@pytest.mark.parametrize("fixed, key, message, hint", [
    ({"K": "fits.sp.K"}, "fits.e2e.fixed.K", "has a parameter 'K' for each of its responses",
     "fits.sp.q.K"),
    ({"K": "fits.sp.qq.K"}, "fits.e2e.fixed.K", "fits no response 'qq'", "did you mean 'q'?"),
    ({"inv_T_theta2": "fits.sp.nz.inv_T_theta2"}, "fits.e2e.fixed.inv_T_theta2",
     "the form of response 'nz' in fit 'sp' has no parameter 'inv_T_theta2'", None),
])
def test_a_bad_reference_to_a_simultaneous_fit_is_located(tmp_path: Path, fixed, key, message,
                                                            hint) -> None:
    with pytest.raises(SpecError) as exc:
        pipeline.load(_write(tmp_path, fixed))
    assert exc.value.key == key and message in exc.value.message
    if hint:
        assert hint in (exc.value.hint or "")


def test_a_shared_name_is_not_ambiguous(tmp_path: Path) -> None:
    spec = pipeline.load(_write(tmp_path, {"tau": "fits.sp.tau", **REFS}))
    assert spec.fit_order == ("sp", "e2e")


@pytest.mark.parametrize("extra, key, message", [
    ({"share": ["inv_T_theta2"]}, "fits.sp.share[0]", "not in the form of every response"),
])
def test_a_bad_share_is_located(tmp_path: Path, extra, key, message) -> None:
    with pytest.raises(SpecError) as exc:
        pipeline.load(_write(tmp_path, REFS, extra))
    assert exc.value.key == key and message in exc.value.message


def test_share_needs_a_simultaneous_fit(tmp_path: Path) -> None:
    path = _write(tmp_path, REFS)
    doc = yaml.safe_load(path.read_text())
    doc["fits"]["e2e"]["share"] = ["tau"]
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(SpecError) as exc:
        pipeline.load(path)
    assert exc.value.key.startswith("fits.e2e") and "simultaneous" in exc.value.message


def test_the_uncertainty_of_a_referenced_value_is_propagated(results) -> None:
    """stderr^2 = conditional stderr^2 + (p(f + sigma_f) - p(f))^2, the change computed here by
    an independent full refit with the fixed value moved by its stated sigma."""
    base = results.fits["e2e"]
    qf = results.responses["qF"]
    fixed = {n: p.value for n, p in base.params.items() if p.fixed}
    sigma = 0.05
    cond = loes.fit([qf], "pitch_rate_4th", (0.3, 10), fixed=fixed)
    moved = loes.fit([qf], "pitch_rate_4th", (0.3, 10),
                     fixed={**fixed, "inv_T_theta2": fixed["inv_T_theta2"] + sigma})

    def refit(fx, initial, quick=False):
        return loes.fit([qf], "pitch_rate_4th", (0.3, 10), fixed=dict(fx),
                        initial=dict(initial), **({"n_samples": 0, "n_polish": 1} if quick
                                                  else {}))

    got = _propagated(cond, fixed, {"inv_T_theta2": ("fits.sp.inv_T_theta2", sigma)}, refit)
    for n in ("omega_sp", "zeta_sp", "K", "tau"):
        d = moved.params[n].value - cond.params[n].value
        assert got.params[n].stderr == pytest.approx(math.hypot(cond.params[n].stderr, d),
                                                     rel=1e-3, abs=1e-9)
    assert got.params["omega_sp"].stderr > 2 * cond.params["omega_sp"].stderr
    assert any("fits.sp.inv_T_theta2" in w for w in got.warnings)
