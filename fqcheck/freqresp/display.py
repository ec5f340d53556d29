"""Rich displays in Jupyter: a FrequencyResponse as an HTML summary (``_repr_html_``).

Plain HTML (a caption and two small tables), escaped; no plotting library, so the
numeric layer stays free of matplotlib.
"""

from __future__ import annotations

from html import escape

import numpy as np

from fqcheck.freqresp.response import FrequencyResponse

N_ROWS = 9


def _num(x: float, digits: int = 4) -> str:
    return "&ndash;" if not np.isfinite(x) else f"{x:.{digits}g}"


def table(head: list[str], rows: list[list[str]]) -> str:
    """An HTML table; cells are already escaped."""
    th = "".join(f"<th>{h}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def response_html(fr: FrequencyResponse, coherence_threshold: float = 0.6) -> str:
    """Name, channels, units, band and source; gain, phase, coherence and random error at
    about ``N_ROWS`` frequencies spread over the grid."""
    from fqcheck.freqresp.units import gain_units

    g = gain_units(fr)
    n = len(fr.omega)
    ok = int(np.count_nonzero(fr.coherent(coherence_threshold)))
    band = f"{fr.omega[0]:.3g}&ndash;{fr.omega[-1]:.3g} rad/s" if n else "empty"
    caption = (f"<b>FrequencyResponse {escape(fr.name)}</b>: {escape(fr.output)} / "
               f"{escape(fr.input)} ({escape(fr.source)}), gain in dB re 1 "
               f"{escape(g) if g else '(units not stated)'}; {n} points over {band}, {ok} "
               f"with coherence &ge; {coherence_threshold:g}")
    idx: list[int] = (np.unique(np.linspace(0, n - 1, min(N_ROWS, n)).astype(int)).tolist()
                      if n else [])
    gain, phase = fr.gain_db, fr.phase_deg
    rows = [[_num(fr.omega[i]), _num(gain[i], 4), _num(phase[i], 4), _num(fr.coherence[i], 3),
             _num(fr.random_error[i], 2)] for i in idx]
    return (f"<div>{caption}" + table(["&omega;, rad/s", "gain, dB", "phase, deg",
                                       "&gamma;&sup2;", "&epsilon;<sub>r</sub>"], rows)
            + "</div>")


__all__ = ["response_html", "table"]
