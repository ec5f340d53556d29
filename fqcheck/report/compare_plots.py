"""The comparison figure: the two sides overlaid beside their ratio with its band.

Built from the helpers of :mod:`fqcheck.report.plots` (same styles, lean ticks and grid).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from fqcheck.compare.comparison import Comparison
from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import FitResult
from fqcheck.report.plots import (
    BAND,
    CANDIDATE,
    ENVELOPE,
    LOW_COHERENCE,
    MEASURED,
    RING,
    Envelopes,
    _align_branch,
    _block_axes,
    _dense_grid,
    _finish_block,
    _loes_on,
    _muad_env,
    _new_figure,
    _styled,
    _units_label,
    label_above,
    legend_row,
)


def _draw_side(ax_g: Axes, ax_p: Axes, ax_c: Axes, label: str, fr: FrequencyResponse,
               fit: FitResult | None, style: Mapping[str, Any], marker: Any, thr: float,
               phase_ref: tuple[np.ndarray, np.ndarray] | None) -> np.ndarray:
    every = max(1, len(fr.omega) // 15)
    kw = {**style, "marker": marker, "markersize": 2.6, "markevery": every,
          "markerfacecolor": "white"}
    p = fr.phase_deg
    if phase_ref is not None:
        p = _align_branch(p, np.interp(fr.omega, *phase_ref))
    ax_g.plot(fr.omega, fr.gain_db, **kw, label=label)
    ax_p.plot(fr.omega, p, **kw)
    ax_c.plot(fr.omega, fr.coherence, **kw)
    low = ~fr.coherent(thr)
    if np.any(low):
        mark = {**LOW_COHERENCE, "color": style["color"]}
        ax_g.plot(fr.omega[low], fr.gain_db[low], **mark)
        ax_p.plot(fr.omega[low], p[low], **mark)
    if fit is not None:
        dense = _dense_grid(fr.omega[0], fr.omega[-1], 80)
        lg, lp = _loes_on(fit, 0, dense)
        lp = _align_branch(lp, np.interp(dense, fr.omega, p))
        thin = {"color": style["color"], "linestyle": ":", "linewidth": 0.9}
        ax_g.plot(dense, lg, **thin, label=f"{label} LOES")
        ax_p.plot(dense, lp, **thin)
    return p


def _ratio_limits(y: np.ndarray, lo: np.ndarray, hi: np.ndarray, floor: float) -> tuple[float,
                                                                                       float]:
    """y limits that show the estimate and its band (a band end at ±∞ is left out)."""
    vals = np.concatenate([y, lo[np.isfinite(lo)], hi[np.isfinite(hi)]])
    vals = vals[np.isfinite(vals)]
    if vals.size == 0:
        return -floor, floor
    a, b = float(vals.min()), float(vals.max())
    span = max(b - a, floor)
    return min(a, -0.2 * floor) - 0.12 * span, max(b, 0.2 * floor) + 0.12 * span


@_styled
def comparison_figure(
    comparison: Comparison,
    baseline: FrequencyResponse | None,
    candidate: FrequencyResponse | None,
    baseline_fit: FitResult | None = None,
    candidate_fit: FitResult | None = None,
    envelopes: Envelopes | None = None,
    band: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None,
    coherence_min: float = 0.6,
) -> Figure:
    """Left: baseline (solid, ○) and candidate (dashed, □) gain, phase and coherence, the
    compared band shaded, low-coherence points ×, each side's LOES dotted. Right: the
    candidate/baseline ratio on the common coherent grid with the claim's simultaneous
    confidence band (``band``: omega, gain low/high dB, phase half-width deg) and the
    MUAD envelopes, scaled to the data."""
    # legends (two rows) in the top 0.27 in, the panels' labels in the 0.15 in below them
    fig = _new_figure(2.62)
    fig.patch.set_visible(False)
    h = fig.get_figheight()
    top, bottom = 1.0 - 0.42 / h, 0.36 / h
    left = _block_axes(fig, 0.075, 0.485, top, bottom, (3.0, 3.0, 1.3))
    right = _block_axes(fig, 0.585, 0.99, top, bottom, (1.0, 1.0))
    ax_g, ax_p, ax_c = left
    compared = comparison.details.get("band")
    if isinstance(compared, list | tuple) and len(compared) == 2:
        for ax in (*left, *right):
            ax.axvspan(float(compared[0]), float(compared[1]), **BAND)
    ref: tuple[np.ndarray, np.ndarray] | None = None
    units = ""
    for label, fr, fit, style, marker in (
        (f"{comparison.baseline} (baseline)", baseline, baseline_fit, MEASURED, RING),
        (f"{comparison.candidate} (candidate)", candidate, candidate_fit, CANDIDATE, "s"),
    ):
        if fr is None:
            continue
        p = _draw_side(ax_g, ax_p, ax_c, label, fr, fit, style, marker, coherence_min, ref)
        ref = ref or (fr.omega, p)
        units = units or _units_label(fr)
    ax_c.axhline(coherence_min, color="#555555", linestyle=":", linewidth=0.9)
    ax_g.set_ylabel("|H|, dB")
    if units:
        label_above(ax_g, f"gain, dB{units}")
    ax_p.set_ylabel("∠H, deg")
    ax_c.set_ylabel("γ²")
    ax_c.set_ylim(0.0, 1.05)
    ax_c.set_xlabel("frequency ω, rad/s")

    r_g, r_p = right
    w = comparison.omega
    env, w_env = _muad_env(envelopes)
    limits = []
    for ax, y, k in ((r_g, comparison.ratio_gain_db, "gain"),
                     (r_p, comparison.ratio_phase_deg, "phase")):
        ax.axhline(0.0, color="#555555", linewidth=0.6)
        lo_b = hi_b = np.full(w.shape, np.nan)
        if band is not None and band[0].size:
            bw = band[0]
            if k == "gain":
                lo_b, hi_b = band[1], band[2]
                ax.fill_between(bw, np.where(np.isfinite(lo_b), lo_b, np.nan),
                                np.where(np.isfinite(hi_b), hi_b, np.nan), color="#b9c9e6",
                                linewidth=0, label=f"{100 * comparison.confidence:g} % band")
            else:
                yb = np.interp(bw, w, y) if w.size else bw * np.nan
                lo_b, hi_b = yb - band[3], yb + band[3]
                ax.fill_between(bw, np.where(np.isfinite(lo_b), lo_b, np.nan),
                                np.where(np.isfinite(hi_b), hi_b, np.nan), color="#b9c9e6",
                                linewidth=0)
        ax.plot(w, y, **MEASURED, marker=RING, markersize=2.6, markerfacecolor="white",
                markevery=max(1, len(w) // 25), label="ratio")
        limits.append(_ratio_limits(np.asarray(y, float), np.asarray(lo_b, float),
                                    np.asarray(hi_b, float), 2.0 if k == "gain" else 10.0))
    if env is not None and w.size:
        sel = (w_env >= w[0] / 1.3) & (w_env <= w[-1] * 1.3)
        r_g.plot(w_env[sel], env["upper_gain_db"][sel], **ENVELOPE, label="MUAD envelope")
        r_g.plot(w_env[sel], env["lower_gain_db"][sel], **ENVELOPE)
        r_p.plot(w_env[sel], env["upper_phase_deg"][sel], **ENVELOPE)
        r_p.plot(w_env[sel], env["lower_phase_deg"][sel], **ENVELOPE)
        for j, (name_u, name_l) in enumerate((("upper_gain_db", "lower_gain_db"),
                                              ("upper_phase_deg", "lower_phase_deg"))):
            e_lo = float(np.min(env[name_l][sel]))
            e_hi = float(np.max(env[name_u][sel]))
            a, b = limits[j]
            # the envelopes within reach of the data, not their far ends
            limits[j] = (min(a, max(e_lo, 2 * a - b)), max(b, min(e_hi, 2 * b - a)))
    if w.size:
        for ax in right:
            ax.set_xlim(w[0] / 1.15, w[-1] * 1.15)
        for ax in left:
            ax.set_xlim(w[0] / 1.6, w[-1] * 1.6)
    r_g.set_ylim(*limits[0])
    r_p.set_ylim(*limits[1])
    label_above(r_g, f"{comparison.candidate} / {comparison.baseline}")
    r_g.set_ylabel("ratio, dB")
    r_p.set_ylabel("Δφ, deg")
    r_p.set_xlabel("frequency ω, rad/s")
    _finish_block(fig, left)
    _finish_block(fig, right)
    legend_row(fig, ax_g, 2, 5.8)
    legend_row(fig, r_g, 3, 5.8)
    return fig
