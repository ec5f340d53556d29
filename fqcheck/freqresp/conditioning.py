"""Conditioned spectra (Bendat & Piersol, *Random Data*, 4th ed., Ch. 7).

With G_ij = E[conj(X_i) X_j], the part of input b and of output y linearly related to
input a is removed::

    G_bb.a = G_bb - |G_ab|^2 / G_aa
    G_by.a = G_by - G_ba G_ay / G_aa           (G_ba = conj(G_ab))
    G_yy.a = G_yy - |G_ay|^2 / G_aa

Used by the two-input responses (``miso``) and by the taper-slope correction
(:func:`slope_corrected`, every window of the composite), where a is the input tapered
by dw/dt.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from fqcheck.freqresp.spectra import Spectra


def _ratio(num: np.ndarray, den: np.ndarray) -> np.ndarray:
    """num / den, 0 where den is 0 (nothing to remove when the conditioning input is 0)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.asarray(np.where(den > 0, num / np.where(den > 0, den, 1.0), 0.0))


def conditioned_spectra(G: np.ndarray, a: int, b: int, y: int) -> np.ndarray:
    """2x2 spectra of input ``b`` and output ``y`` conditioned on input ``a`` (module formulas).

    ``G`` is an (m, m, n_omega) spectral matrix; returns [[G_bb.a, G_by.a], [G_yb.a, G_yy.a]].
    """
    gaa = G[a, a].real
    gbb = G[b, b].real - _ratio(np.abs(G[a, b]) ** 2, gaa).real
    gby = G[b, y] - _ratio(G[b, a] * G[a, y], gaa)
    gyy = G[y, y].real - _ratio(np.abs(G[a, y]) ** 2, gaa).real
    return np.array([[gbb + 0j, gby], [np.conj(gby), gyy + 0j]])


SLOPE_MIN_AVERAGES = 3.0


def slope_corrected(per_window: Sequence[Spectra]) -> list[Spectra]:
    """Per window, the 2x2 spectra of input and output conditioned on the slope-tapered
    input (channel -2 of ``spectra(..., slope_of=0)``), with n_d - 1 averages, and the taper
    kernel's second moment as these data see it.

    The tapered output of a system with memory is, exactly,
    w (g * u) = g * (w u) + (s g) * (w' u) + 1/2 (s^2 g) * (w'' u) + ..., so
    Y_w = G X_w + j G' X_w' - 1/2 G'' X_w'' + ...: conditioning on X_w' removes the
    first-order (slope) term, and what is left is -1/2 G'' rho2 with rho2 the regression
    coefficient of X_w'' on X_w after X_w' (both conditioned on X_w'):
    rho2 = (G_x,x'' - G_x,x' G_x',x'' / G_x'x') / (G_xx - |G_x,x'|^2 / G_x'x').
    For a stationary input rho2 = int w w'' / int w^2 = -4 pi^2 / (3 T^2) (Hann), the
    familiar resolution bias H'' sigma^2 / 2; a sweep holds each frequency at one time, and
    where that time sits in the windows (near a segment's end, where w'' > 0) the moment
    is smaller. ``taper_second_moment`` = -Re rho2.

    Where a window has fewer than ``SLOPE_MIN_AVERAGES`` effective averages the regression
    would have no residual left (two unknowns), and that window keeps its plain H1 spectra.
    """
    out = []
    for sp in per_window:
        G = sp.G
        x, y, xd, xdd = 0, 1, G.shape[0] - 2, G.shape[0] - 1
        cond = conditioned_spectra(G[:xdd, :xdd], xd, x, y)
        gdd = G[xd, xd].real
        with np.errstate(divide="ignore", invalid="ignore"):
            num = G[x, xdd] - G[x, xd] * G[xd, xdd] / gdd
            den = G[x, x].real - np.abs(G[x, xd]) ** 2 / gdd
            m2 = np.nan_to_num(-(num / den).real, nan=0.0, posinf=0.0, neginf=0.0)
        enough = sp.n_d >= SLOPE_MIN_AVERAGES
        out.append(replace(sp, G=np.where(enough[None, None, :], cond, G[:2, :2]),
                           n_d=np.where(enough, sp.n_d - 1.0, sp.n_d),
                           taper_second_moment=m2))
    return out
