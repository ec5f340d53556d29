"""A fit of an analytic model dataset in its own form returns the model's parameters.

The model's num/den are built here from the parameters with numpy polynomial
products (independently of fqcheck.loes), written into a spec as a model dataset,
and run through the whole pipeline with a seeded random subset of the parameters
fixed at their true values. Truth: the generating parameters, to 1e-4 relative.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import pipeline


def quad(zeta: float, omega: float) -> np.ndarray:
    return np.array([1.0, 2.0 * zeta * omega, omega**2])


def real(a: float) -> np.ndarray:
    return np.array([1.0, a])


def poly(*factors: np.ndarray) -> np.ndarray:
    out = np.array([1.0])
    for f in factors:
        out = np.polymul(out, f)
    return out


S = np.array([1.0, 0.0])

# form -> (true parameters, num factors, den factors, fit range rad/s)
CASES = {
    "second_order": (dict(K=41.6, zeta=0.41, omega=20.4, tau=0.01),
                     lambda p: ([], [quad(p["zeta"], p["omega"])]), (0.3, 30)),
    "first_over_first": (dict(K=1.0, zero=3.0, pole=12.0, tau=0.012),
                         lambda p: ([real(p["zero"])], [real(p["pole"])]), (0.3, 10)),
    "pitch_rate_sp": (dict(K=0.8, inv_T_theta2=0.7, zeta_sp=0.6, omega_sp=1.6, tau=0.09),
                      lambda p: ([real(p["inv_T_theta2"])], [quad(p["zeta_sp"], p["omega_sp"])]),
                      (0.3, 10)),
    "normal_accel_sp": (dict(K=0.3, zeta_sp=0.55, omega_sp=1.8, tau=0.05),
                        lambda p: ([], [quad(p["zeta_sp"], p["omega_sp"])]), (0.3, 10)),
    "pitch_rate_4th": (dict(K=1.9, inv_T_theta1=0.03, inv_T_theta2=0.8, zeta_ph=0.06,
                            omega_ph=0.12, zeta_sp=0.5, omega_sp=1.7, tau=0.08),
                       lambda p: ([S, real(p["inv_T_theta1"]), real(p["inv_T_theta2"])],
                                  [quad(p["zeta_ph"], p["omega_ph"]),
                                   quad(p["zeta_sp"], p["omega_sp"])]), (0.05, 10)),
    "roll_rate": (dict(K=2.0, inv_T_R=1.6, tau=0.06),
                  lambda p: ([], [real(p["inv_T_R"])]), (0.3, 10)),
    "bank_angle": (dict(K=2.0, inv_T_R=1.6, tau=0.06),
                   lambda p: ([], [S, real(p["inv_T_R"])]), (0.3, 10)),
}


def _spec(tmp_path: Path, form: str, fixed: dict[str, float]) -> Path:
    truth, factors, fit_range = CASES[form]
    num_f, den_f = factors(truth)
    num = truth["K"] * poly(*num_f)
    den = poly(*den_f)
    doc = {
        "fqcheck": 1,
        "title": f"analytic {form}",
        "datasets": {"hos": {"model": {"num": num.tolist(), "den": den.tolist(),
                                       "delay": truth["tau"]}}},
        "responses": {"r": {"dataset": "hos"}},
        "fits": {"f": {"response": "r", "form": form, "range": list(fit_range),
                       "fixed": fixed}},
    }
    path = tmp_path / "specs" / "analytic.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.mark.parametrize("form", sorted(CASES))
@pytest.mark.parametrize("subset_seed", [0, 1])
def test_model_dataset_recovers_its_parameters(tmp_path: Path, form: str,
                                                subset_seed: int) -> None:
    truth = CASES[form][0]
    rng = np.random.default_rng(1000 * subset_seed + len(form))
    names = sorted(truth)
    n_fixed = 0 if subset_seed == 0 else int(rng.integers(1, len(names)))
    fixed = {str(n): truth[str(n)] for n in rng.choice(names, size=n_fixed, replace=False)}
    results = pipeline.run(pipeline.load(_spec(tmp_path, form, fixed)))
    fit = results.fits["f"]
    assert fit.converged, fit.message
    for name, value in truth.items():
        p = fit.params[name]
        assert p.fixed == (name in fixed)
        assert p.value == pytest.approx(value, rel=1e-4), (name, fixed)
