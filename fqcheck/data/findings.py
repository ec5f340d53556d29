"""Finding: a data-quality observation an engineer can act on."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Finding:
    """One sentence about the data behind a result, e.g.
    "the 95 s record identifies down to 0.33 rad/s; the fit range starts at 0.1 rad/s".

    ``severity`` is "info" or "warning"; ``code`` is a stable identifier
    (record_length, coherence, clipping, trim_drift, sample_rate, input_content ...).
    """

    subject: str  # dataset, response or fit id
    code: str
    severity: str
    message: str
