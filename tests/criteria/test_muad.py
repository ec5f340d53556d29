"""MUAD envelopes (the Dryden LoesBound.m polynomials, no delay terms) against a table.

Truth: the envelope table computed with the delay factors e^(+0.0059 s), e^(-0.0072 s) that
fqcheck used to ship (gain columns unchanged; phases 136.48 / 80.12 / 30.39 / 16.66 / 23.75 deg
upper and -56.61 / -29.00 / -14.07 / -18.22 / -44.17 deg lower at 0.1 / 0.3 / 1 / 3 / 10
rad/s), minus those factors' phase, 0.0059 w and -0.0072 w rad, as the audit of the shipped
numbers gives it at 1, 3 and 10 rad/s (30.05 / 15.65 / 20.37 and -13.66 / -16.98 / -40.04).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fqcheck.criteria import muad_envelopes

_WITH_DELAY = [  # w, upper gain dB, lower gain dB, upper phase deg, lower phase deg
    (0.1, 16.93, -6.62, 136.48, -56.61),
    (0.3, 9.34, -4.25, 80.12, -29.00),
    (1.0, 2.74, -1.65, 30.39, -14.07),
    (3.0, 1.31, -1.41, 16.66, -18.22),
    (10.0, 3.49, -3.57, 23.75, -44.17),
]
TABLE = [(w, ug, lg, up - math.degrees(0.0059 * w), lp + math.degrees(0.0072 * w))
         for w, ug, lg, up, lp in _WITH_DELAY]
AUDIT = {1.0: (30.05, -13.66), 3.0: (15.65, -16.98), 10.0: (20.37, -40.04)}


def test_the_table_agrees_with_the_audit() -> None:
    for w, _, _, up, lp in TABLE:
        if w in AUDIT:
            assert up == pytest.approx(AUDIT[w][0], abs=0.011)
            assert lp == pytest.approx(AUDIT[w][1], abs=0.011)


@pytest.mark.parametrize("row", TABLE, ids=[f"w={r[0]}" for r in TABLE])
def test_envelopes_match_table(row: tuple[float, ...]) -> None:
    w, ug, lg, up, lp = row
    got = [float(a[0]) for a in muad_envelopes(np.array([w]))]
    # the table is rounded to 0.01: allow half a unit of the last digit plus float noise
    assert got[0] == pytest.approx(ug, abs=0.0051)
    assert got[1] == pytest.approx(lg, abs=0.0051)
    assert got[2] == pytest.approx(up, abs=0.0051)
    assert got[3] == pytest.approx(lp, abs=0.0051)


def test_vectorised_and_ordered() -> None:
    w = np.array([r[0] for r in TABLE])
    ug, lg, up, lp = muad_envelopes(w)
    assert np.all(ug > 0) and np.all(lg < 0) and np.all(up > 0) and np.all(lp < 0)
    assert ug.shape == w.shape
