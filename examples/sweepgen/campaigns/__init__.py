"""The example campaigns, one module each (intro text, records, README tables)."""

from __future__ import annotations

from ..records import Built, Campaign
from . import boeing717, certification, md11, simona, tifs_glt


def campaigns() -> dict[str, Campaign]:
    """Every campaign by name, in the order they are written."""
    return {c.name: c for c in (boeing717.COLUMN, certification.CERTIFICATION,
                                boeing717.QUICK_LOOK, simona.SIMONA, tifs_glt.TIFS_GLT,
                                md11.MD11_MD10, md11.MD11_BARE)}


def build_record(campaign: str, record: str) -> tuple[object, Built]:
    """Simulate one record of a campaign (for tests): (its definition, the result)."""
    c = campaigns()[campaign]
    for r in c.records():
        if r.name == record:  # type: ignore[attr-defined]
            return r, c.build(r)
    raise KeyError(f"record {record!r} not in campaign {campaign!r}")
