"""The identification grid with extra frequencies merged in (the LOES cost points).

A fit's cost is evaluated at ``n_points`` log-spaced frequencies of its range
(``fqcheck.loes.cost_frequencies``).  Estimating the response *at* those frequencies makes
the fit see the estimate itself rather than an interpolation between estimate points; the
pipeline does so for every fit of a campaign, and a notebook does the same with
``identify(..., include=cost_frequencies(...))``.  Rule: the points inside the grid's span
are added, and a grid point within 0.1 % (in ln omega) of one of them gives way to it.
"""

from __future__ import annotations

import numpy as np

MERGE_LOG_DISTANCE = 1e-3


def merge_points(grid: np.ndarray, points: np.ndarray | None) -> np.ndarray:
    """``grid`` (rad/s, increasing) with ``points`` inside its span merged in."""
    grid = np.asarray(grid, dtype=float)
    if points is None:
        return grid
    extra = np.asarray(points, dtype=float).ravel()
    extra = extra[(extra >= grid[0]) & (extra <= grid[-1])]
    if extra.size == 0:
        return grid
    dist = np.min(np.abs(np.log(grid[:, None] / extra[None, :])), axis=1)
    return np.unique(np.concatenate([grid[dist > MERGE_LOG_DISTANCE], extra]))


__all__ = ["MERGE_LOG_DISTANCE", "merge_points"]
