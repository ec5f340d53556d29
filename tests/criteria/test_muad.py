"""MUAD envelopes against the derived table of criteria.md s3."""

from __future__ import annotations

import numpy as np
import pytest

from fqcheck.criteria import muad_envelopes

# w, upper gain dB, lower gain dB, upper phase deg, lower phase deg (criteria.md s3 [derived])
TABLE = [
    (0.1, 16.93, -6.62, 136.48, -56.61),
    (0.3, 9.34, -4.25, 80.12, -29.00),
    (1.0, 2.74, -1.65, 30.39, -14.07),
    (3.0, 1.31, -1.41, 16.66, -18.22),
    (10.0, 3.49, -3.57, 23.75, -44.17),
]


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
