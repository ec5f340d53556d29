"""The standards' numbers behind the truth Levels of the example campaigns, written down here.

These are the generator's own transcription, not fqcheck's boundary files: they document
which Level each campaign's TRUE parameters have, so that a test can tell whether fqcheck
(its identification and its boundaries together) finds the same Level.

Sources (the primary documents could not be read in full; each number is the one two or
more public transcriptions agree on, as listed in the project's criteria audit):

- Short-period damping ratio limits: MIL-F-8785C (5 Nov 1980), para. 3.2.2.1.2, Table IV
  "Short-period damping ratio limits"; the same values in MIL-STD-1797A App. A 4.2.1.2.
- Control anticipation parameter omega_sp^2/(n/alpha): MIL-F-8785C para. 3.2.2.1.1,
  Figs. 1 (Category A), 2 (Category B) and 3 (Category C), read as CAP limits; the Category C
  Level 2 lower limit is 0.05 in the MIL-STD-1797A transcriptions (NASA Dryden CapCrit.m,
  TU Delft AE4301) and 0.036 in a reading of MIL-F-8785C Fig. 3: none of the example
  conditions comes near either.
- Equivalent time delay: MIL-STD-1797A App. A 4.2.1.2 (and MIL-F-8785C 3.5.3, "allowable
  delay"): 0.10 s Level 1, 0.20 s Level 2, 0.25 s Level 3.
- Maximum unnoticeable added dynamics, upper gain envelope: Wood and Hodgkinson's fit as
  given in MIL-STD-1797A App. A (the HOS/LOES mismatch figure), (3.16 s^2 + 31.61 s +
  22.79) / (s^2 + 27.14 s + 1.84).
"""

from __future__ import annotations

import numpy as np

# MIL-F-8785C Table IV: (min, max) zeta_sp per Level; Categories A and C share a column.
DAMPING_TABLE_IV = {
    1: {"A,C": (0.35, 1.30), "B": (0.30, 2.00)},
    2: {"A,C": (0.25, 2.00), "B": (0.20, 2.00)},
    3: {"A,C": (0.15, None), "B": (0.15, None)},
}

# MIL-F-8785C Figs. 1-3: (min, max) CAP in 1/(g s^2) per Level and Category.
CAP_FIGURES = {
    "A": {1: (0.28, 3.6), 2: (0.16, 10.0)},
    "B": {1: (0.085, 3.6), 2: (0.038, 10.0)},
    "C": {1: (0.16, 3.6), 2: (0.05, 10.0)},
}

# MIL-STD-1797A 4.2.1.2: largest equivalent time delay (s) per Level.
EQUIVALENT_DELAY_MAX_S = {1: 0.10, 2: 0.20, 3: 0.25}


def _inside(v: float, lo: float | None, hi: float | None) -> bool:
    return (lo is None or v >= lo) and (hi is None or v <= hi)


def damping_level(zeta_sp: float, category: str) -> int:
    """Level of zeta_sp (4: worse than Level 3)."""
    col = "B" if category == "B" else "A,C"
    return next((lv for lv in (1, 2, 3) if _inside(zeta_sp, *DAMPING_TABLE_IV[lv][col])), 4)


def cap_level(cap: float, category: str) -> int:
    """Level of CAP alone (3: outside the Level 2 limits; the figures draw no Level 3 CAP
    region). The CAP requirement's Level is the worse of this and the damping Level."""
    return next((lv for lv in (1, 2) if _inside(cap, *CAP_FIGURES[category][lv])), 3)


def delay_level(tau_s: float) -> int:
    return next((lv for lv, mx in EQUIVALENT_DELAY_MAX_S.items() if tau_s <= mx), 4)


def muad_upper_gain_db(w: np.ndarray) -> np.ndarray:
    """MUAD upper gain envelope, dB (source above)."""
    s = 1j * np.asarray(w, dtype=float)
    return np.asarray(20 * np.log10(np.abs((3.16 * s**2 + 31.61 * s + 22.79)
                                           / (s**2 + 27.14 * s + 1.84))))
