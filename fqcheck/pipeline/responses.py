"""Stage 2, identify: the frequency responses on their grids, and their data-quality findings."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from fqcheck import freqresp, loes
from fqcheck.data import Finding, TimeHistory
from fqcheck.data import units as units_
from fqcheck.errors import FqcheckError
from fqcheck.freqresp import units as fr_units
from fqcheck.freqresp.grid import merge_points
from fqcheck.pipeline.cache import NO_CACHE, StageCache, array_digest
from fqcheck.pipeline.campaign import Data, convention, frozen, tell
from fqcheck.pipeline.workers import Workers
from fqcheck.spec import Spec
from fqcheck.spec.schema import ModelDataset


def _cost_points(spec: Spec, rid: str) -> np.ndarray:
    """The cost frequencies of every fit of response ``rid``: putting them on the
    response's grid makes the fit see the estimate itself, not an interpolation."""
    pts = [loes.cost_frequencies(f.range, convention(spec, fid))
           for fid, f in spec.fits.items() if rid in f.response_ids]
    return np.concatenate(pts) if pts else np.zeros(0)


def grid(spec: Spec, rid: str, band: tuple[float, float] | None) -> np.ndarray:
    """The frequency grid of response ``rid``: the log grid of its ``omega`` settings within
    what the record supports (``band``), with the cost points of every fit of it."""
    g = spec.omega_for(rid)
    lo, hi = g.min, g.max
    if band is not None:
        lo, hi = max(lo, band[0]), min(hi, band[1])
    if not lo < hi:
        raise spec.error(f"the frequency grid {g.min:g}-{g.max:g} rad/s lies outside what the "
                           f"data support ({band[0]:.3g}-{band[1]:.3g} rad/s)" if band else
                           "empty frequency grid", f"responses.{rid}.omega")
    n = int(np.ceil(g.points_per_decade * np.log10(hi / lo))) + 1
    base = freqresp.log_grid(lo, hi, max(n, 2))
    # a grid point within 0.1 % of a cost point gives way to it
    return merge_points(base, _cost_points(spec, rid))


def identify(spec: Spec, data: Data, cache: StageCache = NO_CACHE
             ) -> Mapping[str, freqresp.FrequencyResponse]:
    """Every response of the spec (:func:`identify_one`), in worker processes
    (``workers``); taken in spec order, so an error is the one a serial run raises."""
    out = {}

    def one(rid: str) -> freqresp.FrequencyResponse:
        return identify_one(spec, data, rid, cache)

    with Workers(one, len(spec.responses), cache) as pool:
        items = {rid: pool.submit(rid) for rid in spec.responses}
        for i, rid in enumerate(spec.responses):
            tell("identify", rid, i, len(spec.responses))
            out[rid] = items[rid].result()
    return frozen(out)


def _history_digest(h: TimeHistory, channels: list[str]) -> str:
    """What an estimate reads of a record: its time base, segments and channels."""
    return array_digest(np.array([h.sample_rate_hz, float(len(h.time_s))]),
                        np.array(h.segments, dtype=np.int64).reshape(-1),
                        *(h[c] for c in channels))


def identify_one(spec: Spec, data: Data, rid: str, cache: StageCache = NO_CACHE
                 ) -> freqresp.FrequencyResponse:
    """Response ``rid``: a model's exact response, or the composite (or conditioned)
    estimate from its dataset's time histories, on :func:`grid`; a measured response is
    cached by the record's channels, the response's keys and the grid."""
    r = spec.responses[rid]
    key = f"responses.{rid}"
    if r.dataset in data.models:
        return _model_in_canonical_units(spec, rid, freqresp.model_response(
            data.models[r.dataset], grid(spec, rid, None), name=rid,
            input=r.input or "input", output=r.output or "output"))
    h = data.histories[r.dataset]
    if r.input is None or r.output is None:
        raise spec.error("a response of time histories names its input and output channels",
                         f"{key}.{'input' if r.input is None else 'output'}")
    longest = max(b - a for a, b in h.segments) / h.sample_rate_hz
    check_windows(spec, f"{key}.windows", r.windows, h, longest)
    try:
        band = freqresp.default_band(h.sample_rate_hz, h.duration_s, longest)
        omega = grid(spec, rid, band)
        used = [r.input, r.output] + ([r.conditioned_on] if r.conditioned_on else [])
        missing = [c for c in used if c not in h.channels]
        if missing:  # the estimate would say so; the key must not fail first
            return _estimate(spec, rid, h, omega)
        parts = {"id": rid, "response": r.model_dump(mode="json"), "omega": omega,
                 "dataset": h.name, "history": _history_digest(h, used),
                 "units": [h.units(c) for c in used]}
        return cache.get_or_compute("response", parts, lambda: _estimate(spec, rid, h, omega))
    except FqcheckError as err:
        if err.file is not None and err.line is not None:
            raise
        sub = _SPEC_KEYS.get(err.key or "", err.key)
        raise spec.error(err.message, f"{key}.{sub}" if sub else key, err.hint,
                         type(err)) from err


# the library's argument names -> the response's spec keys
_SPEC_KEYS = {"windows_s": "windows", "window_s": "windows", "omega": "omega"}


def check_windows(spec: Spec, key: str, windows: Sequence[float] | None, h: TimeHistory,
                  longest_s: float) -> None:
    """Every window a spec gives holds at least 4 samples and fits in the longest segment
    (one that does not is an error, never silently dropped)."""
    for i, w in enumerate(windows or ()):
        n = round(w * h.sample_rate_hz)
        if n < 4:
            raise spec.error(f"window {w:g} s holds {n} sample(s) at {h.sample_rate_hz:g} "
                             "Hz; a window needs at least 4", f"{key}[{i}]")
        if n > round(longest_s * h.sample_rate_hz):
            what = "record" if len(h.segments) == 1 else "longest segment"
            raise spec.error(f"window {w:g} s is longer than the {what} of dataset "
                             f"{h.name!r} ({longest_s:.4g} s)", f"{key}[{i}]",
                             "a window must fit in one segment; give shorter windows")


def _estimate(spec: Spec, rid: str, h: TimeHistory,
              omega: np.ndarray) -> freqresp.FrequencyResponse:
    r = spec.responses[rid]
    assert r.input is not None and r.output is not None
    if r.conditioned_on is None:
        fr = freqresp.identify(h, r.input, r.output, omega=omega, windows_s=r.windows,
                               overlap=r.overlap, name=rid)
    else:
        fr = _conditioned(spec, rid, h, omega)
    return _filter_removed(spec, rid, h, fr)


def _model_in_canonical_units(spec: Spec, rid: str,
                              fr: freqresp.FrequencyResponse) -> freqresp.FrequencyResponse:
    """A model's response in the canonical units of the units its dataset states (a model
    whose units are not stated keeps them so)."""
    ds = spec.datasets[spec.responses[rid].dataset]
    assert isinstance(ds, ModelDataset)
    stated = fr_units.with_units(fr, ds.units.input, ds.units.output)
    target = [units_.canonical(u, spec.settings.units) for u in (ds.units.input,
                                                                 ds.units.output)]
    return fr_units.convert(stated, *target)


def _conditioned(spec: Spec, rid: str, h: TimeHistory,
                 omega: np.ndarray) -> freqresp.FrequencyResponse:
    """Output/input conditioned on the second input ``conditioned_on`` (partial coherence
    as its coherence), composite over ``windows`` (default: the composite's windows)."""
    r = spec.responses[rid]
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


def _filter_removed(spec: Spec, rid: str, h: TimeHistory,
                    fr: freqresp.FrequencyResponse) -> freqresp.FrequencyResponse:
    """Divide the data system's filter (``filter_removed``) out of ``fr``."""
    f = spec.responses[rid].filter_removed
    if f is None:
        return fr
    nyq = h.sample_rate_hz / 2.0
    if not f.cutoff_hz < nyq:
        raise spec.error(f"cutoff_hz {f.cutoff_hz:g} Hz is not below the Nyquist frequency "
                           f"{nyq:g} Hz of dataset {h.name!r}",
                           f"responses.{rid}.filter_removed.cutoff_hz")
    filt = freqresp.lowpass(f.cutoff_hz, h.sample_rate_hz, f.order)
    return freqresp.filtered(fr, filt, f.applied_to)


def quality_findings(spec: Spec, data: Data,
                     responses: Mapping[str, freqresp.FrequencyResponse]) -> tuple[Finding, ...]:
    """The data-quality findings of every measured response (``freqresp.findings``)."""
    ranges: dict[str, tuple[float, float]] = {}
    for f in spec.fits.values():
        for rid in f.response_ids:
            lo, hi = f.range
            old = ranges.get(rid)
            ranges[rid] = (min(lo, old[0]), max(hi, old[1])) if old else (lo, hi)
    out: list[Finding] = []
    for rid, r in spec.responses.items():
        h = data.histories.get(r.dataset)
        if h is None:
            continue
        out.extend(freqresp.findings(h, responses[rid], fit_range=ranges.get(rid),
                                     coherence_threshold=spec.coherence_threshold_for(rid)))
    return tuple(out)
