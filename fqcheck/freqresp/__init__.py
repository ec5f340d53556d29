"""Frequency-response stage: TimeHistory -> FrequencyResponse."""

from fqcheck.freqresp.response import FrequencyResponse

__all__ = ["FrequencyResponse"]
