"""Units across comparisons, checked when the spec is validated.

Every response channel of a comparison's candidate (and spread sides) is compared with
the baseline's channel of the same index: where both have stated units of different
dimensions (deg/s against g; ``fqcheck.data.units``), the spec is refused at the
comparison's key, before any data are read.  The run does the same check on the
identified responses (``fqcheck.compare.units``); this one makes ``fqcheck validate`` say it.
"""

from __future__ import annotations

from collections.abc import Callable

from fqcheck.data import units as units_
from fqcheck.errors import SpecError
from fqcheck.spec.schema import FileDataset, ModelDataset, SimulateDataset, SpecDocument

Where = Callable[[str, str, str | None], SpecError]


def _channel_units(doc: SpecDocument, dataset: str, channel: str | None, side: str) -> str:
    ds = doc.datasets.get(dataset)
    if isinstance(ds, FileDataset) and channel in ds.channels:
        return ds.channels[channel].units
    if isinstance(ds, ModelDataset):
        return ds.units.input if side == "input" else ds.units.output
    if isinstance(ds, SimulateDataset):
        sim = ds.simulate
        if channel == sim.output:
            return sim.output_units
        return _channel_units(doc, sim.input.dataset, sim.input.channel, side)
    return ""


def _responses(doc: SpecDocument, ref: str) -> tuple[str, ...]:
    if ref in doc.fits:
        return doc.fits[ref].response_ids
    return (ref,) if ref in doc.responses else ()


def check(doc: SpecDocument, where: Where) -> None:
    for i, cmp in enumerate(doc.comparisons):
        base = _responses(doc, cmp.baseline)
        others = [("candidate", cmp.candidate)] + [
            (f"spread[{j}]", s) for j, s in enumerate(cmp.spread or ())]
        for key, ref in others:
            for rb, ro in zip(base, _responses(doc, ref), strict=False):
                b, o = doc.responses[rb], doc.responses[ro]
                for side in ("input", "output"):
                    ub = _channel_units(doc, b.dataset, getattr(b, side), side)
                    uo = _channel_units(doc, o.dataset, getattr(o, side), side)
                    if not (ub and uo):
                        continue
                    pb, po = units_.parse(ub), units_.parse(uo)
                    if pb.dimension != po.dimension:
                        raise where(
                            f"comparisons[{i}].{key}",
                            f"the {side} of {ro!r} is in {uo} ({units_.describe_dimension(po)}), "
                            f"that of {rb!r} in {ub} ({units_.describe_dimension(pb)}): "
                            "different quantities cannot be compared",
                            "compare responses of the same input and output quantities")


__all__ = ["check"]
