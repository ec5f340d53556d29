"""HOS/LOES mismatch on a response's own grid, for the MUAD envelopes.

mismatch(fit, fr, i) returns (omega, dgain_db, dphase_deg) at the points of ``fr``
with coherence >= the fit's threshold inside the fit range:
dgain_db = 20 log10|H_HOS| - 20 log10|H_LOES|, dphase_deg = phi_HOS - phi_LOES with the
HOS phase unwrapped over those points and moved by the multiple of 360 deg that
minimises the mean difference (a branch offset is not a mismatch).
"""

from __future__ import annotations

import numpy as np

from fqcheck.errors import FitError
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.cost import branch_offset, coherent_points
from fqcheck.loes.result import FitResult


def mismatch(fit: FitResult, fr: FrequencyResponse, i: int = 0,
             coherence_threshold: float | None = None
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(omega rad/s, dgain dB, dphase deg) of ``fr`` against the fit's i-th LOES."""
    if not 0 <= i < len(fit.responses):
        raise FitError(f"response index {i} out of range: fit {fit.name!r} has "
                       f"{len(fit.responses)} response(s) {list(fit.responses)}", key="i")
    thr = fit.coherence_threshold if coherence_threshold is None else coherence_threshold
    _, w, g, ph = coherent_points(fr, thr)
    lo, hi = fit.range
    inside = (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))
    w, g, ph = w[inside], g[inside], ph[inside]
    if w.size == 0:
        return w, w.copy(), w.copy()
    H = fit.evaluate(w, i)
    lg = 20.0 * np.log10(np.abs(H))
    # continuous LOES phase: unwrap over a dense grid from the range start so that the
    # branch does not depend on gaps in the measured grid
    dense = np.unique(np.concatenate([np.logspace(np.log10(lo), np.log10(hi), 2000), w]))
    lp_dense = np.degrees(np.unwrap(np.angle(fit.evaluate(dense, i))))
    lp = np.interp(np.log(w), np.log(dense), lp_dense)
    dphase = ph + branch_offset(ph, lp) - lp
    return w, g - lg, np.asarray(dphase)
