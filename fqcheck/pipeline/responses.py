"""Stage 2, identify: the frequency responses on their grids, and their data-quality findings."""

from __future__ import annotations

import numpy as np

from fqcheck import freqresp
from fqcheck.data import TimeHistory
from fqcheck.errors import FqcheckError
from fqcheck.pipeline.campaign import Campaign, convention
from fqcheck.report.parallel import fork_map
from fqcheck.spec import Spec


def _cost_points(spec: Spec, rid: str) -> np.ndarray:
    """The cost frequencies of every fit of response ``rid``: putting them on the
    response's grid makes the fit see the estimate itself, not an interpolation."""
    pts = [np.logspace(np.log10(f.range[0]), np.log10(f.range[1]),
                       convention(spec, fid).n_points)
           for fid, f in spec.fits.items() if rid in f.response_ids]
    return np.concatenate(pts) if pts else np.zeros(0)


def _grid(c: Campaign, rid: str, band: tuple[float, float] | None) -> np.ndarray:
    g = c.spec.omega_for(rid)
    lo, hi = g.min, g.max
    if band is not None:
        lo, hi = max(lo, band[0]), min(hi, band[1])
    if not lo < hi:
        raise c.spec.error(f"the frequency grid {g.min:g}-{g.max:g} rad/s lies outside what the "
                           f"data support ({band[0]:.3g}-{band[1]:.3g} rad/s)" if band else
                           "empty frequency grid", f"responses.{rid}.omega")
    n = int(np.ceil(g.points_per_decade * np.log10(hi / lo))) + 1
    grid = freqresp.log_grid(lo, hi, max(n, 2))
    extra = _cost_points(c.spec, rid)
    extra = extra[(extra >= lo) & (extra <= hi)]
    if extra.size == 0:
        return grid
    # a grid point within 0.1 % of a cost point gives way to it
    dist = np.min(np.abs(np.log(grid[:, None] / extra[None, :])), axis=1)
    return np.unique(np.concatenate([grid[dist > 1e-3], extra]))


def identify_responses(c: Campaign) -> None:
    """Every response, identified in forked processes (``report.parallel.fork_map``: the
    numbers are those of the serial loop); a response that failed is identified again
    here, so its error is raised exactly as the serial loop raises it."""
    rids = list(c.spec.responses)
    c.progress("identify", rids[0] if rids else "", 0, len(rids))

    def arrived(k: int) -> None:
        c.progress("identify", rids[k], k + 1, len(rids))

    outcomes = fork_map(lambda k: _identify(c, rids[k]), len(rids), arrived)
    for rid, out in zip(rids, outcomes, strict=True):
        c.responses[rid] = _identify(c, rid) if isinstance(out, BaseException) else out


def _identify(c: Campaign, rid: str) -> freqresp.FrequencyResponse:
    spec = c.spec
    r = spec.responses[rid]
    key = f"responses.{rid}"
    if r.dataset in c.models:
        return freqresp.model_response(
            c.models[r.dataset], _grid(c, rid, None), name=rid,
            input=r.input or "input", output=r.output or "output")
    h = c.histories[r.dataset]
    if r.input is None or r.output is None:
        raise spec.error("a response of time histories names its input and output channels",
                         f"{key}.{'input' if r.input is None else 'output'}")
    longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
    try:
        band = freqresp.default_band(h.sample_rate_hz, h.duration_s, longest)
        if r.conditioned_on is None:
            fr = freqresp.identify(h, r.input, r.output, omega=_grid(c, rid, band),
                                   windows_s=r.windows, overlap=r.overlap, name=rid)
        else:
            fr = _conditioned(c, rid, h, _grid(c, rid, band))
        return _filter_removed(c, rid, h, fr)
    except FqcheckError as err:
        if err.file is not None and err.line is not None:
            raise
        raise spec.error(err.message, f"{key}.{err.key}" if err.key else key, err.hint,
                         type(err)) from err


def _conditioned(c: Campaign, rid: str, h: TimeHistory,
                 omega: np.ndarray) -> freqresp.FrequencyResponse:
    """Output/input conditioned on the second input ``conditioned_on`` (partial coherence
    as its coherence), composite over ``windows`` (default: the composite's windows)."""
    r = c.spec.responses[rid]
    assert r.input is not None and r.output is not None and r.conditioned_on is not None
    cr = freqresp.conditioned(
        h[r.input], h[r.conditioned_on], h[r.output], h.sample_rate_hz, omega, r.windows,
        r.overlap, segments=h.segments, names=(r.input, r.conditioned_on, r.output))
    fr = cr.first
    return freqresp.FrequencyResponse(
        name=rid, input=r.input, output=r.output, omega=fr.omega, H=fr.H,
        coherence=fr.coherence, random_error=fr.random_error,
        input_units=h.units(r.input), output_units=h.units(r.output), source="measured",
        method={**fr.method, "dataset": h.name})


def _filter_removed(c: Campaign, rid: str, h: TimeHistory,
                    fr: freqresp.FrequencyResponse) -> freqresp.FrequencyResponse:
    """Divide the data system's filter (``filter_removed``) out of ``fr``."""
    f = c.spec.responses[rid].filter_removed
    if f is None:
        return fr
    nyq = h.sample_rate_hz / 2.0
    if not f.cutoff_hz < nyq:
        raise c.spec.error(f"cutoff_hz {f.cutoff_hz:g} Hz is not below the Nyquist frequency "
                           f"{nyq:g} Hz of dataset {h.name!r}",
                           f"responses.{rid}.filter_removed.cutoff_hz")
    filt = freqresp.lowpass(f.cutoff_hz, h.sample_rate_hz, f.order)
    return freqresp.filtered(fr, filt, f.applied_to)


def quality_findings(c: Campaign) -> None:
    ranges: dict[str, tuple[float, float]] = {}
    for fid, f in c.spec.fits.items():
        for rid in f.response_ids:
            lo, hi = f.range
            old = ranges.get(rid)
            ranges[rid] = (min(lo, old[0]), max(hi, old[1])) if old else (lo, hi)
        del fid
    for rid, r in c.spec.responses.items():
        h = c.histories.get(r.dataset)
        if h is None:
            continue
        c.findings.extend(freqresp.findings(
            h, c.responses[rid], fit_range=ranges.get(rid),
            coherence_threshold=c.spec.coherence_threshold_for(rid)))
