"""Time histories of the records: one row per record, one column per channel.

Each panel shows the channel as identification used it (the segments concatenated on one
time base; :mod:`fqcheck.report.records`): segments alternately tinted and their
boundaries dotted, runs where the channel sits flat at an extreme value (clipping)
marked in red with a bar above the panel, inputs first. Lean like the other figures:
tick labels as plain text, grid as one path.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator, NullLocator
from matplotlib.transforms import ScaledTranslation

from fqcheck.report.plots import TEXT_WIDTH_IN, _grid_line, _in, _new_figure, _styled, _tick_text
from fqcheck.report.records import RecordTrace

CLIP: dict[str, Any] = {"color": "#c0392b", "linewidth": 1.6, "solid_capstyle": "butt"}
ROW_IN = 1.05


def _decorate_linear(ax: Axes, fig: Figure, x_labels: bool) -> None:
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    xs = _in(np.asarray(MaxNLocator(nbins=4, steps=[1, 2, 5, 10]).tick_values(x0, x1)), x0, x1)
    ys = _in(np.asarray(MaxNLocator(nbins=3, steps=[1, 2, 2.5, 5, 10]).tick_values(y0, y1)),
             y0, y1)
    _grid_line(ax, xs, True, color="#cccccc", linewidth=0.35)
    _grid_line(ax, ys, False, color="#cccccc", linewidth=0.35)
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(NullLocator())
        axis.set_minor_locator(NullLocator())
    size = 6.0
    pad = ScaledTranslation(-2.0 / 72, 0, fig.dpi_scale_trans)
    for y in ys:
        if y > y1 - 0.1 * (y1 - y0):  # its label would run into the channel's title
            continue
        ax.text(0.0, y, _tick_text(float(f"{y:.6g}")), transform=ax.get_yaxis_transform() + pad,
                ha="right", va="center", fontsize=size)
    if x_labels:
        pad = ScaledTranslation(0, -2.0 / 72, fig.dpi_scale_trans)
        for x in xs:
            ax.text(x, 0.0, _tick_text(float(f"{x:.6g}")),
                    transform=ax.get_xaxis_transform() + pad, ha="center", va="top",
                    fontsize=size)


def _panel(ax: Axes, rec: RecordTrace, k: int) -> None:
    ch = rec.channels[k]
    for j, (a, b) in enumerate(rec.segments_s):
        if j % 2 == 1:
            ax.axvspan(a, b, color="#efefef", zorder=0, linewidth=0)
        if j > 0:
            ax.axvline(a, color="#777777", linestyle=":", linewidth=0.7)
    ax.plot(ch.time_s, ch.values, color="black", linewidth=0.5)
    t, x = np.asarray(ch.time_s), np.asarray(ch.values)
    for a, b in ch.clipped:
        sel = (t >= a) & (t <= b)
        if np.any(sel):
            ax.plot(t[sel], x[sel], **CLIP)
        ax.plot([a, b], [1.0, 1.0], transform=ax.get_xaxis_transform(), clip_on=False,
                **{**CLIP, "linewidth": 3.0})


@_styled
def time_history_figure(records: Sequence[RecordTrace]) -> Figure:
    """Rows: records; columns: their channels (inputs first), each panel titled with the
    channel, its role and units; segments tinted, clipping in red."""
    ncols = max(len(r.channels) for r in records)
    fig = _new_figure(ROW_IN * len(records) + 0.45, TEXT_WIDTH_IN)
    fig.patch.set_visible(False)
    h = fig.get_figheight()
    left, right, gap_x = 0.09, 0.99, 0.045
    width = (right - left - gap_x * (ncols - 1)) / ncols
    for i, rec in enumerate(records):
        top = 1.0 - (0.12 + i * ROW_IN + 0.14) / h
        bottom = 1.0 - (0.12 + (i + 1) * ROW_IN - 0.17) / h
        for k in range(len(rec.channels)):
            ax = fig.add_axes((left + k * (width + gap_x), bottom, width, top - bottom))
            ax.grid(False)
            for spine in ax.spines.values():
                spine.set_visible(False)
            ax.patch.set_edgecolor("black")
            ax.patch.set_linewidth(0.5)
            _panel(ax, rec, k)
            ch = rec.channels[k]
            units = f", {ch.units}" if ch.units else ""
            role = "in" if ch.role == "input" else "out"
            ax.set_title(f"{ch.name} ({role}){units}", fontsize=6.5, pad=1.5, loc="left")
            _decorate_linear(ax, fig, x_labels=True)
            if k == 0:
                fig.text(0.012, (top + bottom) / 2, rec.dataset, rotation=90, ha="center",
                         va="center", fontsize=6.5, fontweight="bold")
    fig.text(0.5, 0.06 / h, "time, s (segments concatenated)", ha="center",
             fontsize=matplotlib.rcParams["axes.labelsize"])
    return fig
