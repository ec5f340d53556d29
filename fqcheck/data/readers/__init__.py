"""Data readers: CSV, MATLAB .mat (v5 and v7.3), HDF5, Parquet -> arrays -> TimeHistory.

    read_table(path, format=None, variables=[...]) -> {name: 1-D float array}
    load_time_history(path, name=..., time=..., channels={...}, ...) -> TimeHistory

``docs/data.md`` documents the formats, the addressing syntax and the checks.
"""

from fqcheck.data.readers.table import (
    FORMATS,
    detect_format,
    open_table,
    read_table,
    reader_libraries,
)
from fqcheck.data.readers.timebase import (
    RATE_TOLERANCE,
    STEP_TOLERANCE,
    ChannelSpec,
    load_time_history,
)

__all__ = ["FORMATS", "RATE_TOLERANCE", "STEP_TOLERANCE", "ChannelSpec", "detect_format",
           "load_time_history", "open_table", "read_table", "reader_libraries"]
