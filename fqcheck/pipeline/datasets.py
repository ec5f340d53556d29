"""Stage 1, read: the datasets (files, models, simulations) and the phugoid fits."""

from __future__ import annotations

import numpy as np

from fqcheck import freqresp, loes
from fqcheck.data import Channel, TimeHistory
from fqcheck.errors import FqcheckError
from fqcheck.pipeline.campaign import Campaign, sha256
from fqcheck.report.results import InputFile
from fqcheck.spec.schema import (
    FileDataset,
    ModelDataset,
    SimulateDataset,
)


def load_datasets(c: Campaign) -> tuple[InputFile, ...]:
    spec = c.spec
    inputs: list[InputFile] = []
    n = len(spec.datasets)
    for i, (ds_id, ds) in enumerate(spec.datasets.items()):
        c.progress("read", ds_id, i, n)
        if isinstance(ds, FileDataset):
            c.histories[ds_id] = _with_own_time_channels(c, ds_id, spec.read_dataset(ds_id))
            inputs.append(InputFile(ds.file, sha256(spec.data_path(ds_id))))
        elif isinstance(ds, ModelDataset):
            c.models[ds_id] = ds.model.transfer_function()
    for ds_id, ds in spec.datasets.items():
        if isinstance(ds, SimulateDataset):
            c.histories[ds_id] = _simulate(c, ds_id, ds)
    return tuple(inputs)


def _with_own_time_channels(c: Campaign, ds_id: str, h: TimeHistory) -> TimeHistory:
    """Add the channels recorded with their own ``time`` column, resampled onto ``h``'s
    time base (``freqresp.resample_to``), each shifted earlier by its ``delay``."""
    ds = c.spec.datasets[ds_id]
    assert isinstance(ds, FileDataset)
    own = [n for n, ch in ds.channels.items() if ch.time is not None]
    if not own:
        return h
    channels = dict(h.channels)
    for n in own:
        ch = ds.channels[n]
        t, x, new_t = c.spec.read_own_time_channel(ds_id, n, h)
        try:
            values = freqresp.resample_to(t, x, new_t + ch.delay)
        except FqcheckError as err:
            raise c.spec.error(f"channel {n!r} (own time column {ch.time!r}): {err.message}",
                               f"datasets.{ds_id}.channels.{n}.time", err.hint,
                               type(err)) from err
        channels[n] = Channel(n, values, units=ch.units, delay_s=ch.delay)
    return TimeHistory(name=h.name, time_s=h.time_s, sample_rate_hz=h.sample_rate_hz,
                       channels=channels, segments=h.segments, source=h.source,
                       condition=h.condition)


def _simulate(c: Campaign, ds_id: str, ds: SimulateDataset) -> TimeHistory:
    """The model driven by a recorded input, segment by segment from rest (deviation
    from the input's first sample of each segment), plus optional seeded noise."""
    sim = ds.simulate
    source = c.histories.get(sim.input.dataset)
    if source is None:
        raise c.spec.error(f"dataset {sim.input.dataset!r} has no time histories to drive "
                           "the model", f"datasets.{ds_id}.simulate.input.dataset")
    model = sim.model.transfer_function()
    u = source[sim.input.channel]
    y = np.empty_like(u)
    for a, b in source.segments:
        seg_u = u[a:b] - u[a]
        y[a:b] = model.simulate(source.time_s[a:b], seg_u)
    if sim.noise_std:
        y = y + np.random.default_rng(sim.seed).normal(0.0, sim.noise_std, y.shape)
    channels = {
        sim.input.channel: source.channels[sim.input.channel],
        sim.output: Channel(sim.output, y, units=""),
    }
    return TimeHistory(name=ds_id, time_s=source.time_s, sample_rate_hz=source.sample_rate_hz,
                       channels=channels, segments=source.segments,
                       source=f"simulation driven by {sim.input.dataset}.{sim.input.channel}",
                       condition=dict(ds.condition or source.condition))


def identify_phugoids(c: Campaign) -> None:
    for pid, p in c.spec.phugoid.items():
        key = f"phugoid.{pid}"
        h = c.histories.get(p.dataset)
        if h is None:
            raise c.spec.error(f"dataset {p.dataset!r} has no time histories", f"{key}.dataset")
        try:
            c.phugoids[pid] = loes.fit_phugoid(h.time_s, h[p.channel], p.release, p.end)
        except FqcheckError as err:
            raise c.spec.error(err.message, f"{key}.{err.key or 'release'}", err.hint,
                               type(err)) from err
