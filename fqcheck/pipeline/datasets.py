"""Stage 1, read: the datasets (files, models, simulations) -> Data; the phugoid fits."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from fqcheck import freqresp, loes
from fqcheck.data import Channel, TimeHistory
from fqcheck.data import units as units_
from fqcheck.errors import FqcheckError
from fqcheck.loes.phugoid import PhugoidResult
from fqcheck.pipeline.campaign import Data, frozen, sha256, tell
from fqcheck.report.results import InputFile
from fqcheck.spec import Spec
from fqcheck.spec.schema import (
    FileDataset,
    ModelDataset,
    SimulateDataset,
)


def load(spec: Spec) -> Data:
    """Every dataset's time histories or model, and the hashes of the files read."""
    histories: dict[str, TimeHistory] = {}
    models = {}
    inputs: list[InputFile] = []
    n = len(spec.datasets)
    for i, (ds_id, ds) in enumerate(spec.datasets.items()):
        tell("read", ds_id, i, n)
        if isinstance(ds, FileDataset):
            histories[ds_id] = _with_own_time_channels(spec, ds_id, spec.read_dataset(ds_id))
            inputs.append(InputFile(ds.file, sha256(spec.data_path(ds_id))))
        elif isinstance(ds, ModelDataset):
            models[ds_id] = ds.model.transfer_function()
    for ds_id, ds in spec.datasets.items():
        if isinstance(ds, SimulateDataset):
            histories[ds_id] = _simulate(spec, histories, ds_id, ds)
    return Data(histories, models, tuple(inputs))


def _with_own_time_channels(spec: Spec, ds_id: str, h: TimeHistory) -> TimeHistory:
    """Add the channels recorded with their own ``time`` column, resampled onto ``h``'s
    time base (``freqresp.resample_to``), each shifted earlier by its ``delay``."""
    ds = spec.datasets[ds_id]
    assert isinstance(ds, FileDataset)
    own = [n for n, ch in ds.channels.items() if ch.time is not None]
    if not own:
        return h
    channels = dict(h.channels)
    for n in own:
        ch = ds.channels[n]
        t, x, new_t = spec.read_own_time_channel(ds_id, n, h)
        try:
            values = freqresp.resample_to(t, x, new_t + ch.delay)
        except FqcheckError as err:
            raise spec.error(f"channel {n!r} (own time column {ch.time!r}): {err.message}",
                               f"datasets.{ds_id}.channels.{n}.time", err.hint,
                               type(err)) from err
        channels[n] = Channel(n, values, units=spec.units_of(ds_id, n)[0], delay_s=ch.delay,
                              recorded_units=ch.units)
    return TimeHistory(name=h.name, time_s=h.time_s, sample_rate_hz=h.sample_rate_hz,
                       channels=channels, segments=h.segments, source=h.source,
                       condition=h.condition)


def _simulate(spec: Spec, histories: dict[str, TimeHistory], ds_id: str,
              ds: SimulateDataset) -> TimeHistory:
    """The model driven by a recorded input, segment by segment from rest (deviation
    from the input's first sample of each segment), plus optional seeded noise."""
    sim = ds.simulate
    source = histories.get(sim.input.dataset)
    if source is None:
        raise spec.error(f"dataset {sim.input.dataset!r} has no time histories to drive "
                           "the model", f"datasets.{ds_id}.simulate.input.dataset")
    model = sim.model.transfer_function()
    u = source[sim.input.channel]
    y = np.empty_like(u)
    for a, b in source.segments:
        seg_u = u[a:b] - u[a]
        y[a:b] = model.simulate(source.time_s[a:b], seg_u)
    if sim.noise_std:
        y = y + np.random.default_rng(sim.seed).normal(0.0, sim.noise_std, y.shape)
    out_units, to_canonical = units_.to_canonical(sim.output_units, spec.settings.units)
    if to_canonical != 1.0:
        y = y * to_canonical
    channels = {
        sim.input.channel: source.channels[sim.input.channel],
        sim.output: Channel(sim.output, y, units=out_units, recorded_units=sim.output_units),
    }
    return TimeHistory(name=ds_id, time_s=source.time_s, sample_rate_hz=source.sample_rate_hz,
                       channels=channels, segments=source.segments,
                       source=f"simulation driven by {sim.input.dataset}.{sim.input.channel}",
                       condition=dict(ds.condition or source.condition))


def identify_phugoids(spec: Spec, data: Data) -> Mapping[str, PhugoidResult]:
    """The phugoid of every pull-and-release (time domain, ``loes.fit_phugoid``)."""
    out = {}
    for pid, p in spec.phugoid.items():
        key = f"phugoid.{pid}"
        h = data.histories.get(p.dataset)
        if h is None:
            raise spec.error(f"dataset {p.dataset!r} has no time histories", f"{key}.dataset")
        t0, t1 = float(h.time_s[0]), float(h.time_s[-1])
        record = f"the record of dataset {p.dataset!r} runs from {t0:.6g} to {t1:.6g} s"
        if not t0 <= p.release < t1:
            raise spec.error(f"release {p.release:g} s is outside the record ({record})",
                             f"{key}.release")
        if p.end is not None and p.end > t1:
            raise spec.error(f"end {p.end:g} s is beyond the record ({record})", f"{key}.end")
        try:
            out[pid] = loes.fit_phugoid(h.time_s, h[p.channel], p.release, p.end)
        except FqcheckError as err:
            sub = {"t_release": "release", "t_end": "end"}.get(err.key or "", err.key)
            raise spec.error(err.message, f"{key}.{sub or 'release'}", err.hint,
                             type(err)) from err
    return frozen(out)
