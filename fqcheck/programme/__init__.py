"""A flight-test programme: many campaign specs run at once (local process pool or a Dask
cluster), with the stage cache, and an index of their verdicts.

    run_programme([(spec, out_dir), ...], jobs=2, cache_dir=...) -> [CampaignOutcome]
    write_index(outcomes, directory) -> (index.json, index.html)
"""

from fqcheck.programme.index import index_document, write_index
from fqcheck.programme.runner import (
    CampaignOutcome,
    programme_exit_code,
    run_campaign,
    run_programme,
)

__all__ = ["CampaignOutcome", "index_document", "programme_exit_code", "run_campaign",
           "run_programme", "write_index"]
