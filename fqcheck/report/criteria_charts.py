"""Criteria charts: every flight condition of one criterion on one chart.

Each function takes a list of Verdicts of one criterion and returns a matplotlib Figure
(half the text width: two charts share a row of the page). The Level regions are drawn
from the boundaries each verdict carries (``Verdict.boundaries``), so the chart shows
exactly the numbers the verdict rests on; unverified boundaries say so in the legend.
Black-and-white readable: regions differ by hatching and edge line style, conditions by
marker and a number beside it (the legend, below the axes, names each point's subject);
points that would overlap are drawn where they are and their numbers pushed apart with a
leader line. Whiskers are each value's uncertainty: its range over the simultaneous
confidence band of the response (``details["value_ranges"]``) or, for LOES-based values,
+/- z sigma at the verdict's confidence (``details["value_stderrs"]``, marginal).
Patches carry ``gid`` = the boundary name, so the drawing can be checked against the data.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from statistics import NormalDist
from typing import cast

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure
from matplotlib.patches import Polygon, Rectangle
from matplotlib.ticker import NullFormatter

from fqcheck.criteria.verdict import BoundaryRef, Verdict

MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "*")
LEVEL_STYLE = {
    1: {"hatch": "////", "linestyle": "-", "face": "0.85"},
    2: {"hatch": "..", "linestyle": "--", "face": "0.93"},
    3: {"hatch": "", "linestyle": ":", "face": "1.0"},
}


WIDTH_IN, HEIGHT_IN = 3.3, 3.55
AXES = (0.17, 0.45, 0.79, 0.48)  # left, bottom, width, height: the legend goes below


def _figure(title: str) -> tuple[Figure, Axes]:
    fig = Figure(figsize=(WIDTH_IN, HEIGHT_IN))
    FigureCanvasSVG(fig)
    fig.patch.set_visible(False)
    ax = fig.add_axes(AXES)
    ax.set_title(title, fontsize=7.5, pad=3)
    ax.tick_params(labelsize=6.5)
    return fig, ax


def _tag(refs: Sequence[BoundaryRef]) -> str:
    tags = sorted({r.confidence for r in refs})
    if "unverified" in tags:
        return " (UNVERIFIED)"
    return f" [{', '.join(tags)}]" if tags else ""


def _label(v: Verdict) -> str:
    return str(v.details.get("label") or v.subject or v.id)


def _level_of_name(name: str) -> int | None:
    for part in name.split("."):
        if part.startswith("level_"):
            return int(part[6:])
    return None


def _refs(verdicts: Sequence[Verdict], contains: str) -> dict[str, BoundaryRef]:
    out: dict[str, BoundaryRef] = {}
    for v in verdicts:
        for r in v.boundaries:
            if contains in r.name:
                out.setdefault(r.name, r)
    return out


Whisker = tuple[float, float] | None  # (low, high) of a value, None: unknown


def _whisker(v: Verdict, name: str) -> Whisker:
    """The value's range over the response's confidence band, else +/- z sigma."""
    ranges = v.details.get("value_ranges")
    if isinstance(ranges, dict) and name in ranges:
        lo, hi = (float(x) for x in ranges[name])
        if math.isfinite(lo) and math.isfinite(hi) and hi > lo:
            return lo, hi
        return None
    se = _stderr(v, name)
    x = v.values.get(name)
    if x is None or not math.isfinite(se) or se <= 0:
        return None
    z = NormalDist().inv_cdf(0.5 + (v.confidence or 0.95) / 2.0)
    return float(x) - z * se, float(x) + z * se


def _points(ax: Axes, verdicts: Sequence[Verdict], xy: list[tuple[float, float, Whisker,
                                                                    Whisker]],
            labels: list[str]) -> None:
    """Markers with whiskers, a number beside each (pushed apart where they would overlap,
    with a leader line) and the legend entry "n: label"."""
    placed: list[tuple[float, float]] = []
    to_px = ax.transData
    for i, ((x, y, xw, yw), lab) in enumerate(zip(xy, labels, strict=True)):
        xerr = None if xw is None else [[max(x - xw[0], 0.0)], [max(xw[1] - x, 0.0)]]
        yerr = None if yw is None else [[max(y - yw[0], 0.0)], [max(yw[1] - y, 0.0)]]
        ax.errorbar([x], [y], xerr=xerr, yerr=yerr, marker=MARKERS[i % len(MARKERS)],
                    color="black", markerfacecolor="white", markersize=4.5, linestyle="none",
                    capsize=2, elinewidth=0.7, label=f"{i + 1}: {lab}", zorder=5)
        px, py = to_px.transform((x, y))
        dx, dy = 5.0, 4.0
        for _ in range(12):  # push the number away from numbers already placed
            if all(abs(px + dx - qx) > 9 or abs(py + dy - qy) > 8 for qx, qy in placed):
                break
            dy += 8.0
        placed.append((px + dx, py + dy))
        leader = {"arrowstyle": "-", "color": "#555555", "linewidth": 0.5} if dy > 4.0 else None
        ax.annotate(str(i + 1), (x, y), xytext=(dx, dy), textcoords="offset points",
                    fontsize=6.5, fontweight="bold", ha="left", va="bottom", zorder=6,
                    arrowprops=leader)


def _plain_log_ticks(ax: Axes, xticks: Sequence[float], yticks: Sequence[float]) -> None:
    ax.set_xticks(list(xticks), [f"{t:g}" for t in xticks])
    ax.set_yticks(list(yticks), [f"{t:g}" for t in yticks])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())


def _finish(ax: Axes, fig: Figure) -> Figure:
    """Grid, and the legend below the axes (never over the regions)."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=5.8, loc="upper left", bbox_to_anchor=(-0.2, -0.21), ncol=2,
                  frameon=False, handlelength=1.6, columnspacing=0.8, borderaxespad=0.0)
    ax.grid(True, which="both", color="0.85", linewidth=0.35)
    ax.xaxis.label.set_fontsize(7)
    ax.yaxis.label.set_fontsize(7)
    return fig


def _num(x: object) -> float:
    return float(cast(float, x))


def _rng(ref: BoundaryRef) -> tuple[float | None, float | None]:
    return cast(tuple[float | None, float | None], ref.value)


def _evaluated(verdicts: Sequence[Verdict], criterion: str) -> list[Verdict]:
    return [v for v in verdicts if v.criterion == criterion and v.evaluated]


def _stderr(v: Verdict, name: str) -> float:
    se = v.details.get("value_stderrs") or v.details.get("stderrs") or {}
    return float(se.get(name, math.nan)) if isinstance(se, dict) else math.nan


# --- CAP --------------------------------------------------------------------------------


def cap_chart(verdicts: Sequence[Verdict]) -> Figure:
    """CAP vs zeta_sp, log-log, nested Level boxes of the category (MIL-STD-1797A)."""
    vs = _evaluated(verdicts, "cap")
    cats = sorted({str(v.details.get("category", "")) for v in vs})
    fig, ax = _figure(f"CAP against ζ_sp, Category {', '.join(cats) or '–'}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    xlim, ylim = (0.1, 3.0), (0.01, 20.0)
    refs = _refs(vs, "cap.")
    for cat in cats:
        for n in (2, 1):
            cr = refs.get(f"cap.{cat}.level_{n}.cap")
            zr = refs.get(f"cap.{cat}.level_{n}.zeta_sp")
            if cr is None or zr is None:
                continue
            (c0n, c1n), (z0n, z1n) = _rng(cr), _rng(zr)
            c0 = ylim[0] if c0n is None else c0n
            c1 = ylim[1] if c1n is None else c1n
            z0 = xlim[0] if z0n is None else z0n
            z1 = xlim[1] if z1n is None else z1n
            st = LEVEL_STYLE[n]
            ax.add_patch(Rectangle(
                (z0, c0), z1 - z0, c1 - c0, facecolor=st["face"], edgecolor="black",
                hatch=st["hatch"], linestyle=st["linestyle"], linewidth=1.0,
                gid=f"cap.{cat}.level_{n}", zorder=1 + (2 - n),
                label=f"Level {n} Cat {cat}{_tag([cr, zr])}"))
        z3 = refs.get(f"cap.{cat}.level_3.zeta_sp")
        z3lo = None if z3 is None else _rng(z3)[0]
        if z3 is not None and z3lo is not None:
            ax.axvline(z3lo, color="black", linestyle=":", gid=f"cap.{cat}.level_3",
                       label=f"Level 3 ζ_sp min Cat {cat}{_tag([z3])}")
    xy = [(v.values["zeta_sp"], v.values["cap"], _whisker(v, "zeta_sp"), _whisker(v, "cap"))
          for v in vs]
    _plain_log_ticks(ax, (0.1, 0.15, 0.25, 0.35, 0.5, 1.0, 1.3, 2.0, 3.0),
                     (0.01, 0.038, 0.085, 0.16, 0.28, 1.0, 3.6, 10.0))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    _points(ax, vs, xy, [_label(v) for v in vs])
    ax.set_xlabel("short-period damping ratio ζ_sp")
    ax.set_ylabel("CAP = ω_sp²/(n/α), 1/(g s²)")
    return _finish(ax, fig)


def omega_sp_n_alpha_chart(verdicts: Sequence[Verdict]) -> Figure:
    """omega_sp vs n/alpha, log-log, with the constant-CAP lines omega = sqrt(CAP n/alpha)."""
    vs = _evaluated(verdicts, "cap")
    cats = sorted({str(v.details.get("category", "")) for v in vs})
    fig, ax = _figure(f"ω_sp against n/α, Category {', '.join(cats) or '–'}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    na = np.logspace(0, 2.5, 50)
    refs = _refs(vs, "cap.")
    for cat in cats:
        for n in (1, 2):
            cr = refs.get(f"cap.{cat}.level_{n}.cap")
            if cr is None:
                continue
            for j, cap in enumerate(_rng(cr)):
                if cap is None:
                    continue
                ax.plot(na, np.sqrt(cap * na), color="black",
                        linestyle=LEVEL_STYLE[n]["linestyle"], linewidth=1.0,
                        gid=f"cap.{cat}.level_{n}.cap.{j}",
                        label=f"Level {n} CAP {cap:g} Cat {cat}{_tag([cr])}")
    xy = [(v.values["n_alpha"], v.values["omega_sp"], _whisker(v, "n_alpha"),
           _whisker(v, "omega_sp")) for v in vs]
    _plain_log_ticks(ax, (1, 2, 5, 10, 20, 50, 100, 300), (0.5, 1, 2, 5, 10, 20))
    xs = [x for x, *_ in xy] + [1.0, 300.0]
    ys = [y for _, y, *_ in xy] + [0.4, 25.0]
    ax.set_xlim(min(xs) / 1.2, max(xs) * 1.2)
    ax.set_ylim(min(ys) / 1.2, max(ys) * 1.2)
    _points(ax, vs, xy, [_label(v) for v in vs])
    ax.set_xlabel("n/α, g/rad")
    ax.set_ylabel("ω_sp, rad/s")
    return _finish(ax, fig)


# --- polygon charts ---------------------------------------------------------------------


def _polygon_chart(
    verdicts: Sequence[Verdict], criterion: str, title: str, xlabel: str, ylabel: str,
    xlim: tuple[float, float], ylim: tuple[float, float], key_part: str,
    region_label: str = "Level {n}", names: tuple[str, str] = ("", ""),
) -> Figure:
    vs = _evaluated(verdicts, criterion)
    fig, ax = _figure(title)
    refs = _refs(vs, key_part)
    for name in sorted(refs, key=lambda k: -(_level_of_name(k) or 1)):
        r = refs[name]
        n = _level_of_name(name) or 1
        st = LEVEL_STYLE.get(n, LEVEL_STYLE[3])
        ax.add_patch(Polygon(
            np.asarray(r.value, float), closed=True, facecolor=st["face"], edgecolor="black",
            hatch=st["hatch"], linestyle=st["linestyle"], linewidth=1.0, gid=name,
            zorder=1 + (3 - n), label=region_label.format(n=n) + _tag([r])))
    xy = [(_num(v.details["x"]), _num(v.details["y"]), _whisker(v, names[0]),
           _whisker(v, names[1])) for v in vs]
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    _points(ax, vs, xy, [_label(v) for v in vs])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    return _finish(ax, fig)


def bandwidth_chart(verdicts: Sequence[Verdict]) -> Figure:
    """Phase delay tau_p vs bandwidth w_BW with the Level regions (as given)."""
    vs = _evaluated(verdicts, "bandwidth")
    xmax = max([12.0] + [1.2 * _num(v.details["x"]) for v in vs])
    ymax = max([0.3] + [1.2 * _num(v.details["y"]) for v in vs])
    return _polygon_chart(verdicts, "bandwidth", "Bandwidth: τ_p against ω_BW",
                          "bandwidth ω_BW, rad/s", "phase delay τ_p, s",
                          (0.0, xmax), (0.0, ymax), "bandwidth.", names=("omega_bw", "tau_p"))


def dropback_chart(verdicts: Sequence[Verdict]) -> Figure:
    """Gibson q_m/q_ss vs DB/q_ss with the satisfactory region."""
    vs = _evaluated(verdicts, "dropback")
    xs = [_num(v.details["x"]) for v in vs] + [-0.2, 0.5]
    ys = [_num(v.details["y"]) for v in vs] + [3.5]
    return _polygon_chart(verdicts, "dropback", "Gibson dropback", "DB/q_ss, s",
                          "q_m/q_ss", (min(xs) - 0.05, max(xs) + 0.05),
                          (0.8, max(ys) + 0.2), "dropback.", region_label="satisfactory",
                          names=("db_over_qss", "qm_over_qss"))


def neal_smith_chart(verdicts: Sequence[Verdict]) -> Figure:
    """Closed-loop resonance vs pilot compensation with the Level regions."""
    vs = _evaluated(verdicts, "neal_smith")
    ys = [_num(v.details["y"]) for v in vs] + [12.0]
    return _polygon_chart(verdicts, "neal_smith", "Neal-Smith",
                          "pilot compensation, deg", "closed-loop resonance |θ/θ_c|max, dB",
                          (-60.0, 90.0), (-2.0, max(ys) + 2.0), "neal_smith.level_",
                          names=("compensation_deg", "resonance_db"))


def phase_rate_chart(verdicts: Sequence[Verdict]) -> Figure:
    """Gibson phase rate vs crossover frequency f_180 with the PIO line."""
    vs = _evaluated(verdicts, "phase_rate")
    fig, ax = _figure("Gibson phase rate at the −180° crossover")
    refs = _refs(vs, "phase_rate.")
    xmax = max([2.0] + [1.3 * _num(v.details["x"]) for v in vs])
    ymax = max([150.0] + [1.2 * _num(v.details["y"]) for v in vs])
    for name, r in refs.items():
        hi = _rng(r)[1]
        if hi is not None:
            ax.add_patch(Rectangle((0.0, 0.0), xmax, hi, facecolor="0.88", hatch="////",
                                   edgecolor="black", linewidth=1.0, gid=name,
                                   label=f"below {hi:g} deg/Hz PIO line{_tag([r])}"))
    xy = [(_num(v.details["x"]), _num(v.details["y"]), _whisker(v, "f_180_hz"),
           _whisker(v, "phase_rate_deg_per_hz")) for v in vs]
    ax.set_xlim(0.0, xmax)
    ax.set_ylim(0.0, ymax)
    _points(ax, vs, xy, [_label(v) for v in vs])
    ax.set_xlabel("crossover frequency f_180, Hz")
    ax.set_ylabel("phase rate, deg/Hz")
    return _finish(ax, fig)
