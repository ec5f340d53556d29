"""q/col_force of the 717 certification records near the phugoid, against the exact response.

Truth: ``examples/717_certification/truth.yaml`` (the generating model's q/col_force).
Where the coherence is >= 0.9 between 0.1 and 10 rad/s the phase error must be below
10 deg, or below 3 stated standard errors (sigma_phi = arcsin(eps_r)) where the record's
own random error is larger than that: no excursion that the coherence and eps_r hide.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fqcheck import pipeline
from fqcheck.data import TransferFunctionModel
from fqcheck.freqresp import identify, log_grid, phase_error_deg

ROOT = Path(__file__).resolve().parents[2]
TRUTH = yaml.safe_load((ROOT / "examples" / "717_certification" / "truth.yaml").read_text())


@pytest.fixture(scope="module")
def histories() -> dict:
    spec = pipeline.load(ROOT / "specs" / "717_certification.yaml")
    return dict(pipeline.datasets.load(spec).histories)


@pytest.mark.parametrize("record", ["climb", "cruise", "approach", "landing"])
def test_no_phase_excursion_where_coherent(histories: dict, record: str) -> None:
    tf = TRUTH["records"][record]["transfer_functions"]["q/col_force"]
    exact = TransferFunctionModel(tuple(tf["num"]), tuple(tf["den"]), float(tf["delay_s"]))
    omega = log_grid(0.1, 10.0)
    fr = identify(histories[record], "Fcc", "q", omega=omega)
    err = np.degrees(np.angle(fr.H / exact.evaluate(omega)))
    coherent = fr.coherence >= 0.9
    assert coherent.sum() >= 0.6 * len(omega)
    limit = np.maximum(10.0, 3.0 * phase_error_deg(fr))
    assert np.all(np.abs(err[coherent]) < limit[coherent]), (
        omega[coherent & (np.abs(err) >= limit)], err[coherent & (np.abs(err) >= limit)])
    # the low end (phugoid region) is where the excursions were reported
    low = coherent & (omega < 0.25)
    assert np.all(np.abs(err[low]) < 20.0)
