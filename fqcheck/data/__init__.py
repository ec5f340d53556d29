"""Data stage: readers -> TimeHistory; analytic models."""

from fqcheck.data.findings import Finding
from fqcheck.data.models import TransferFunctionModel
from fqcheck.data.timehistory import Channel, TimeHistory

__all__ = ["Channel", "Finding", "TimeHistory", "TransferFunctionModel"]
