"""Report figures: Bode of a fit, HOS/LOES mismatch inside MUAD, A-vs-B overlays.

Every figure function returns a ``matplotlib.figure.Figure`` built without
pyplot (no global figure manager, nothing to close, no display needed); ``to_svg``
turns it into a self-contained SVG fragment for inline use in HTML/PDF.
The SVG is reproducible to the byte: fixed ``svg.hashsalt``, no date, ids
prefixed with the figure id so several figures can share one HTML page.

Figures read in black and white: measured data solid with markers, LOES
dashed, envelopes dash-dot, low-coherence points as hollow crosses, the fit
range as a light grey band.
"""

from __future__ import annotations

import functools
import io
import re
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure
from matplotlib.path import Path
from matplotlib.ticker import LogLocator, MaxNLocator, NullLocator
from matplotlib.transforms import ScaledTranslation

from fqcheck.freqresp.response import FrequencyResponse
from fqcheck.loes.result import FitResult
from fqcheck.report import svg

#: MUAD envelopes are defined over 0.1-10 rad/s (MIL-STD-1797A).
MUAD_RANGE = (0.1, 10.0)

TEXT_WIDTH_IN = 6.7  # A4 with 20 mm margins
MEASURED: dict[str, Any] = {"color": "black", "linestyle": "-", "linewidth": 1.0}
LOES: dict[str, Any] = {"color": "#c0392b", "linestyle": "--", "linewidth": 1.6}
ENVELOPE: dict[str, Any] = {"color": "#1f4e9c", "linestyle": "-.", "linewidth": 1.2}
CANDIDATE: dict[str, Any] = {"color": "#1f4e9c", "linestyle": "--", "linewidth": 1.2}
LOW_COHERENCE: dict[str, Any] = {
    "marker": "x",
    "linestyle": "none",
    "color": "#888888",
    "markersize": 4,
    "markeredgewidth": 0.8,
}
#: A hollow "circle" of 8 straight sides: the same mark at 3 pt, a third of the path points
#: of matplotlib's Bezier circle (the PDF renderer pays per point).
RING = Path.unit_regular_polygon(8)

BAND: dict[str, Any] = {"color": "#e6e6e6", "zorder": 0}

#: omega (rad/s) -> envelope arrays; see ``envelope_arrays`` for accepted shapes.
Envelopes = Callable[[np.ndarray], Any]

_RC: Any = {  # typed Any: matplotlib's stubs want literal keys

    "font.family": "DejaVu Sans",
    "font.size": 8.0,
    "axes.titlesize": 8.5,
    "axes.labelsize": 8.0,
    "legend.fontsize": 7.0,
    "xtick.labelsize": 7.0,
    "ytick.labelsize": 7.0,
    "axes.grid": True,
    "grid.color": "#cccccc",
    "grid.linewidth": 0.4,
    "axes.linewidth": 0.6,
    "svg.fonttype": "none",  # text stays text: small, crisp
    "text.parse_math": False,  # ids and titles are plain text, "$" included
    "path.simplify": True,
}


def default_envelopes() -> Envelopes | None:
    """``fqcheck.criteria.muad.muad_envelopes`` when the criteria stage provides it."""
    try:
        from fqcheck.criteria import muad  # type: ignore[attr-defined,unused-ignore]
    except ImportError:
        return None
    fn = getattr(muad, "muad_envelopes", None)
    return fn if callable(fn) else None


def envelope_arrays(envelopes: Envelopes, omega: np.ndarray) -> dict[str, np.ndarray]:
    """Upper/lower gain (dB) and phase (deg) envelopes at ``omega``.

    Accepts a mapping with keys ``upper_gain_db, lower_gain_db, upper_phase_deg,
    lower_phase_deg``, an object with those attributes, or a 4-sequence in that order.
    """
    keys = ("upper_gain_db", "lower_gain_db", "upper_phase_deg", "lower_phase_deg")
    env = envelopes(omega)
    if isinstance(env, Mapping):
        vals = [env[k] for k in keys]
    elif all(hasattr(env, k) for k in keys):
        vals = [getattr(env, k) for k in keys]
    else:
        vals = list(env)
    return {k: np.asarray(v, dtype=float) for k, v in zip(keys, vals, strict=True)}


def _styled(fn: Callable[..., Figure]) -> Callable[..., Figure]:
    """Run a figure function under the report's rcParams (read when artists are made)."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Figure:
        with matplotlib.rc_context(_RC):
            return fn(*args, **kwargs)

    return wrapper


def _new_figure(height_in: float, width_in: float = TEXT_WIDTH_IN) -> Figure:
    fig = Figure(figsize=(width_in, height_in))
    FigureCanvasSVG(fig)
    return fig


def _style_axes(ax: Axes) -> None:
    """Log frequency axis; the frame is the axes patch's edge (one path, not four spines).
    Grid and tick labels are drawn by ``_decorate`` once the limits are known."""
    ax.set_xscale("log")
    ax.grid(False)
    for spine in ax.spines.values():
        spine.set_visible(False)
    ax.patch.set_edgecolor("black")
    ax.patch.set_linewidth(0.6)


def _subplots(fig: Figure, nrows: int, ncols: int, ratios: Sequence[float]) -> np.ndarray:
    axes = fig.subplots(
        nrows, ncols, sharex="col", squeeze=False, gridspec_kw={"height_ratios": ratios}
    )
    for ax in axes.flat:
        _style_axes(ax)
    return np.asarray(axes)


def _tick_text(v: float) -> str:
    text = f"{v:g}"
    return text.replace("-", "\u2212")


def _in(values: np.ndarray, lo: float, hi: float) -> np.ndarray:
    span = abs(hi - lo) * 1e-9
    a, b = min(lo, hi), max(lo, hi)
    return values[(values >= a - span) & (values <= b + span)]


def _grid_line(ax: Axes, at: np.ndarray, vertical: bool, **style: Any) -> None:
    """Every grid line of one kind as one path (NaN-separated), behind the data."""
    if at.size == 0:
        return
    ends = np.column_stack([np.zeros_like(at), np.ones_like(at), np.full_like(at, np.nan)])
    pos = np.repeat(at, 3)
    along = ends.ravel()
    xy = (pos, along) if vertical else (along, pos)
    transform = ax.get_xaxis_transform() if vertical else ax.get_yaxis_transform()
    ax.plot(*xy, transform=transform, scalex=False, scaley=False, zorder=0.5,
            linestyle="-", marker="", **style)


def _decorate(ax: Axes, fig: Figure, x_labels: bool) -> None:
    """Grid and tick labels by hand: matplotlib's Tick objects (a dozen artists each)
    cost most of a figure's drawing time and most of its SVG nodes."""
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    major_x = _in(np.asarray(LogLocator(base=10.0).tick_values(x0, x1)), x0, x1)
    minor_x = _in(np.asarray(LogLocator(base=10.0, subs=(2.0, 5.0)).tick_values(x0, x1)),
                  x0, x1)
    minor_x = np.setdiff1d(minor_x, major_x)
    size = matplotlib.rcParams["ytick.labelsize"]
    height_pt = ax.get_position().height * fig.get_figheight() * 72
    # a label every 2.5 font sizes at most (matplotlib's "auto" allows two: crowded)
    # (a strip such as the coherence axes gets two: 0, 0.5 and 1 would overprint)
    nbins = int(np.clip(height_pt // (3.0 * size), 3, 7)) if height_pt >= 4.5 * size else 2
    major_y = _in(np.asarray(MaxNLocator(nbins=nbins, steps=[1, 2, 5, 10])
                             .tick_values(y0, y1)), y0, y1)
    _grid_line(ax, minor_x, True, color="#e3e3e3", linewidth=0.3)
    _grid_line(ax, major_x, True, color="#bbbbbb", linewidth=0.45)
    _grid_line(ax, major_y, False, color="#bbbbbb", linewidth=0.45)
    ax.xaxis.set_major_locator(NullLocator())
    ax.xaxis.set_minor_locator(NullLocator())
    ax.yaxis.set_major_locator(NullLocator())
    ax.yaxis.set_minor_locator(NullLocator())
    pad = ScaledTranslation(-2.5 / 72, 0, fig.dpi_scale_trans)
    for y in major_y:
        ax.text(0.0, y, _tick_text(y), transform=ax.get_yaxis_transform() + pad,
                ha="right", va="center", fontsize=size)
    if x_labels:
        pad = ScaledTranslation(0, -2.5 / 72, fig.dpi_scale_trans)
        for x in major_x:
            ax.text(x, 0.0, _tick_text(x), transform=ax.get_xaxis_transform() + pad,
                    ha="center", va="top", fontsize=size)


def _layout(fig: Figure, axes: np.ndarray) -> None:
    """Fixed margins (tight_layout would draw the figure twice: too slow for a report)."""
    h = fig.get_figheight()
    ncols = axes.shape[1]
    fig.patch.set_visible(False)  # the page is white: one node less per figure
    fig.subplots_adjust(
        left=0.085 if ncols == 1 else 0.075, right=0.985, top=1.0 - 0.36 / h,
        bottom=0.42 / h, hspace=0.12, wspace=0.22,  # the top: legend row, labels above axes
    )
    # fixed label and title positions: aligned, and no per-draw layout search
    x_label = -0.075 if ncols == 1 else -0.16
    for r, row in enumerate(axes):
        for ax in row:
            _decorate(ax, fig, x_labels=r == axes.shape[0] - 1)
            ax.yaxis.set_label_coords(x_label, 0.5)
            height_in = ax.get_position().height * h
            ax.xaxis.set_label_coords(0.5, -(13.0 / 72) / height_in)
            title = ax.title
            if title.get_text():
                ax.set_title(title.get_text(), y=1.0, pad=3.0)


def _align_branch(phase_deg: np.ndarray, reference_deg: np.ndarray) -> np.ndarray:
    """``phase_deg`` shifted by the multiple of 360 deg that best matches ``reference_deg``."""
    d = np.asarray(reference_deg) - np.asarray(phase_deg)
    d = d[np.isfinite(d)]
    if d.size == 0:
        return np.asarray(phase_deg)
    return np.asarray(phase_deg) + 360.0 * np.round(np.median(d) / 360.0)


def _dense_grid(lo: float, hi: float, n: int = 90) -> np.ndarray:
    """Log-spaced frequencies for a smooth model curve: 150 points over a plot's few
    decades are finer than the pen (and every point is paid for in the PDF renderer)."""
    return np.asarray(np.logspace(np.log10(lo), np.log10(hi), n))


def _loes_on(fit: FitResult, i: int, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """LOES gain dB and unwrapped phase deg of response ``i`` on ``omega``."""
    h = np.asarray(fit.evaluate(omega, i), dtype=complex)
    with np.errstate(divide="ignore"):
        gain = 20.0 * np.log10(np.abs(h))
    phase = np.degrees(np.unwrap(np.angle(h)))
    return np.asarray(gain), np.asarray(phase)


def ratio_units(output_units: str, input_units: str) -> str:
    """"(deg/s)/lbf": the units of a response gain ('' when either is not stated;
    ``data.units.ratio``)."""
    from fqcheck.data.units import ratio

    return ratio(output_units, input_units)


def _units_label(fr: FrequencyResponse) -> str:
    """' re 1 (deg/s)/lbf' for the gain axis ('' when the units are not stated)."""
    from fqcheck.freqresp.units import gain_units

    g = gain_units(fr)
    return f" re 1 {g}" if g and g != "1" else ""


def _draw_bode(ax_g: Axes, ax_p: Axes, ax_c: Axes, fit: FitResult, i: int,
               fr: FrequencyResponse | None, rid: str, thr: float) -> None:
    """Gain, phase and coherence of response ``i`` of ``fit`` with its LOES, the fit range
    shaded and low-coherence points marked ×."""
    lo, hi = fit.range
    for ax in (ax_g, ax_p, ax_c):
        ax.axvspan(lo, hi, **BAND, label="fit range" if ax is ax_g else None)
    if fr is None:
        ax_g.set_title(f"{rid}: frequency response not available")
        return
    w, g, p, c = fr.omega, fr.gain_db, fr.phase_deg, fr.coherence
    low = ~fr.coherent(thr)
    ax_g.plot(w, g, **MEASURED, label="measured (HOS)")
    ax_p.plot(w, p, **MEASURED)
    if np.any(low):
        ax_g.plot(w[low], g[low], **LOW_COHERENCE, label=f"γ² < {thr:g}")
        ax_p.plot(w[low], p[low], **LOW_COHERENCE)
        ax_c.plot(w[low], c[low], **LOW_COHERENCE)
    ax_c.plot(w, c, **MEASURED)
    ax_c.axhline(thr, color="#555555", linestyle=":", linewidth=0.9)
    dense = _dense_grid(max(min(w[0], lo), 1e-3), max(w[-1], hi))
    lg, lp = _loes_on(fit, i, dense)
    in_range = (w >= lo) & (w <= hi)
    ref = np.interp(dense, w, p)
    sel = (dense >= lo) & (dense <= hi)
    lp = _align_branch(lp, np.where(sel, ref, np.nan)) if np.any(in_range) else lp
    ax_g.plot(dense, lg, **LOES, label="LOES")
    ax_p.plot(dense, lp, **LOES)
    units = _units_label(fr)
    label_above(ax_g, f"{fr.output}/{fr.input} ({rid})" + (f", dB{units}" if units else ""))
    # short labels: a full "phase, deg" is taller than a 1.85 in block's phase axes
    ax_g.set_ylabel("|H|, dB")
    ax_p.set_ylabel("∠H, deg")
    ax_c.set_ylabel("γ²")
    ax_c.set_ylim(0.0, 1.05)
    ax_c.set_xlabel("frequency ω, rad/s")


def _draw_mismatch(ax_g: Axes, ax_p: Axes, fit: FitResult, i: int,
                   fr: FrequencyResponse | None, thr: float,
                   env: Mapping[str, np.ndarray] | None, w_env: np.ndarray) -> None:
    """HOS/LOES mismatch at the cost points (○) and on the coherent grid (line), with
    the MUAD envelopes."""
    rf = fit.per_response[i]
    lo, hi = fit.range
    for ax in (ax_g, ax_p):
        ax.axvspan(lo, hi, **BAND)
        ax.axhline(0.0, color="#555555", linewidth=0.6)
    if fr is not None:
        keep = fr.coherent(thr) & (fr.omega >= min(lo, MUAD_RANGE[0]))
        if np.any(keep):
            w = fr.omega[keep]
            lg, lp = _loes_on(fit, i, w)
            dg = fr.gain_db[keep] - lg
            dp = fr.phase_deg[keep] - lp
            ref = np.interp(rf.omega, w, dp)
            dp = dp + 360.0 * np.round(np.median(rf.mismatch_phase_deg - ref) / 360.0)
            ax_g.plot(w, dg, color="black", linewidth=0.7, label="coherent grid")
            ax_p.plot(w, dp, color="black", linewidth=0.7)
    ax_g.plot(rf.omega, rf.mismatch_gain_db, marker=RING, linestyle="none", color="black",
              markersize=3.4, markerfacecolor="white", label="cost points")
    ax_p.plot(rf.omega, rf.mismatch_phase_deg, marker=RING, linestyle="none", color="black",
              markersize=3.4, markerfacecolor="white")
    if env is not None:
        ax_g.plot(w_env, env["upper_gain_db"], **ENVELOPE, label="MUAD envelope")
        ax_g.plot(w_env, env["lower_gain_db"], **ENVELOPE)
        ax_p.plot(w_env, env["upper_phase_deg"], **ENVELOPE)
        ax_p.plot(w_env, env["lower_phase_deg"], **ENVELOPE)
    label_above(ax_g, "HOS − LOES mismatch")
    ax_g.set_ylabel("ΔG, dB")
    ax_p.set_ylabel("Δφ, deg")
    ax_p.set_xlabel("frequency ω, rad/s")


def _muad_env(envelopes: Envelopes | None) -> tuple[Mapping[str, np.ndarray] | None, np.ndarray]:
    env_fn = envelopes if envelopes is not None else default_envelopes()
    w_env = _dense_grid(*MUAD_RANGE, 41)  # 20 per decade, decades on the grid
    return (envelope_arrays(env_fn, w_env) if env_fn is not None else None), w_env


@_styled
def bode_figure(
    fit: FitResult,
    responses: Mapping[str, FrequencyResponse],
    coherence_min: float | None = None,
) -> Figure:
    """Measured gain, phase and coherence of every response of ``fit`` with the LOES
    overlaid (dashed) over the measured band, the fit range shaded and points below
    the coherence threshold marked."""
    n = max(1, len(fit.responses))
    fig = _new_figure(4.6, TEXT_WIDTH_IN)
    axes = _subplots(fig, 3, n, (3.0, 3.0, 1.4))
    thr = fit.coherence_threshold if coherence_min is None else coherence_min
    for i, rid in enumerate(fit.responses):
        ax_g, ax_p, ax_c = axes[:, i]
        _draw_bode(ax_g, ax_p, ax_c, fit, i, responses.get(rid), rid, thr)
    _layout(fig, axes)
    legend_row(fig, axes[0, 0], 4)
    return fig


@_styled
def mismatch_figure(
    fit: FitResult,
    responses: Mapping[str, FrequencyResponse],
    envelopes: Envelopes | None = None,
    coherence_min: float | None = None,
) -> Figure:
    """HOS/LOES gain (dB) and phase (deg) mismatch at the cost points (markers) and on
    the coherent measured grid (thin line) inside the MUAD envelopes (0.1-10 rad/s)."""
    n = max(1, len(fit.per_response))
    fig = _new_figure(3.9, TEXT_WIDTH_IN)
    axes = _subplots(fig, 2, n, (1.0, 1.0))
    env, w_env = _muad_env(envelopes)
    thr = fit.coherence_threshold if coherence_min is None else coherence_min
    for i, rf in enumerate(fit.per_response):
        ax_g, ax_p = axes[:, i]
        _draw_mismatch(ax_g, ax_p, fit, i, responses.get(rf.response), thr, env, w_env)
    _layout(fig, axes)
    legend_row(fig, axes[0, 0], 3)
    return fig


def _block_axes(fig: Figure, left: float, right: float, top: float, bottom: float,
                ratios: Sequence[float], gap: float = 0.012) -> list[Axes]:
    """Axes stacked in figure fractions, heights in ``ratios``, sharing x, log scale."""
    total = top - bottom - gap * (len(ratios) - 1)
    heights = [total * r / sum(ratios) for r in ratios]
    axes: list[Axes] = []
    y = top
    for h in heights:
        y -= h
        ax = fig.add_axes((left, y, right - left, h), sharex=axes[0] if axes else None)
        _style_axes(ax)
        axes.append(ax)
        y -= gap
    return axes


def _finish_block(fig: Figure, axes: Sequence[Axes], x_label_pt: float = 12.0) -> None:
    h = fig.get_figheight()
    for k, ax in enumerate(axes):
        _decorate(ax, fig, x_labels=k == len(axes) - 1)
        width_in = ax.get_position().width * fig.get_figwidth()
        ax.yaxis.set_label_coords(-(26.0 / 72) / width_in, 0.5)
        height_in = ax.get_position().height * h
        ax.xaxis.set_label_coords(0.5, -(x_label_pt / 72) / height_in)
        if ax.title.get_text():
            ax.set_title(ax.title.get_text(), y=1.0, pad=2.0, fontsize=7.5)


@_styled
def fit_figure(
    fit: FitResult,
    responses: Mapping[str, FrequencyResponse],
    envelopes: Envelopes | None = None,
) -> Figure:
    """One figure per fit: for each response, its Bode plot with the LOES (left: gain,
    phase, coherence) beside the HOS/LOES mismatch with the MUAD envelopes (right)."""
    n = max(1, len(fit.responses))
    block_in = 1.85
    fig = _new_figure(LEGEND_ROW_IN + block_in * n + 0.05)
    fig.patch.set_visible(False)
    env, w_env = _muad_env(envelopes)
    thr = fit.coherence_threshold
    h = fig.get_figheight()
    firsts: list[Axes] = []
    for i, rid in enumerate(fit.responses):
        # each block: its label row (0.22 in) above the axes; the legends above them all
        top = 1.0 - (LEGEND_ROW_IN + i * block_in + 0.22) / h
        bottom = 1.0 - (LEGEND_ROW_IN + (i + 1) * block_in - 0.36) / h
        left_axes = _block_axes(fig, 0.075, 0.485, top, bottom, (3.0, 3.0, 1.1))
        right_axes = _block_axes(fig, 0.585, 0.99, top, bottom, (1.0, 1.0))
        fr = responses.get(rid)
        _draw_bode(left_axes[0], left_axes[1], left_axes[2], fit, i, fr, rid, thr)
        if i < len(fit.per_response):
            _draw_mismatch(right_axes[0], right_axes[1], fit, i, fr, thr, env, w_env)
        _finish_block(fig, left_axes)
        _finish_block(fig, right_axes)
        if i == 0:
            firsts = [left_axes[0], right_axes[0]]
    for ax, ncol in zip(firsts, (4, 3), strict=False):
        legend_row(fig, ax, ncol)
    return fig


#: The row at a figure's top that holds its legends (labels sit above each axes block, so
#: that neither covers data).
LEGEND_ROW_IN = 0.17


def label_above(ax: Axes, text: str) -> None:
    """``text`` right-aligned just above ``ax`` (never over the data)."""
    pad = ScaledTranslation(0, 2.0 / 72, ax.figure.dpi_scale_trans)
    ax.text(1.0, 1.0, text, transform=ax.transAxes + pad, ha="right", va="bottom",
            fontsize=6.3, color="#222222")


def legend_row(fig: Figure, ax: Axes, ncol: int, fontsize: float = 6.0) -> None:
    """The legend of ``ax``'s artists in the figure's top row, from ``ax``'s left edge."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="upper left", ncol=ncol, frameon=False,
                   bbox_to_anchor=(ax.get_position().x0 - 0.01, 1.0), fontsize=fontsize,
                   handlelength=1.8, columnspacing=0.9, borderaxespad=0.1, handletextpad=0.4)


def to_svg(fig: Figure, fig_id: str) -> str:
    """``fig`` as a stand-alone SVG document, reproducible to the byte: no date, fixed
    hash salt, ids prefixed with ``fig_id`` (an XML name); see ``svg.cleaned``."""
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_-]*", fig_id):
        raise ValueError(f"fig_id {fig_id!r} is not a valid XML id")
    buf = io.StringIO()
    rc: Any = {**_RC, "svg.hashsalt": fig_id, "svg.id": fig_id}
    with matplotlib.rc_context(rc):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    return svg.cleaned(buf.getvalue(), fig_id)


to_data_uri = svg.to_data_uri
