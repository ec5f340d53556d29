"""Point-in-polygon and the margin to a polygon's edge (criteria regions in a plane)."""

from __future__ import annotations

from collections.abc import Sequence


def point_in_polygon(x: float, y: float, poly: Sequence[tuple[float, float]]) -> bool:
    """Inside or on the boundary (even-odd rule; edges count as inside)."""
    if on_polygon_edge(x, y, poly):
        return True
    inside = False
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if xc > x:
                inside = not inside
    return inside


def on_polygon_edge(x: float, y: float, poly: Sequence[tuple[float, float]]) -> bool:
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        dx, dy = x2 - x1, y2 - y1
        scale = max(abs(dx), abs(dy), 1e-300)
        cross = (x - x1) * dy - (y - y1) * dx
        if abs(cross) <= 1e-9 * scale * max(abs(x) + abs(y), scale, 1.0):
            t = ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy)
            if -1e-9 <= t <= 1 + 1e-9:
                return True
    return False


def _axis_crossings(c: float, poly: Sequence[tuple[float, float]], axis: int) -> list[float]:
    """Where the line (x = c if axis 0 else y = c) crosses the polygon, along the other axis."""
    out = []
    n = len(poly)
    a, b = axis, 1 - axis
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        if (p[a] - c) * (q[a] - c) <= 0 and p[a] != q[a]:
            t = (c - p[a]) / (q[a] - p[a])
            out.append(p[b] + t * (q[b] - p[b]))
        elif p[a] == q[a] == c:
            out.extend([p[b], q[b]])
    return out


def polygon_margin(
    x: float, y: float, poly: Sequence[tuple[float, float]], names: tuple[str, str],
    units: tuple[str, str],
) -> tuple[float | None, str, dict[str, float]]:
    """The smallest move along one axis that crosses the polygon boundary, signed (+ inside),
    in that axis's units; the axis is chosen by the smaller relative move. For a point
    outside whose axis line misses the polygon, the move to the polygon's extent along
    that axis is used (a lower bound of the move needed)."""
    inside = point_in_polygon(x, y, poly)
    sign = 1.0 if inside else -1.0
    per: dict[str, float] = {}
    best: tuple[float, float, int] | None = None
    for axis, (v, other) in enumerate(((x, y), (y, x))):
        # moving along `axis` means holding the other coordinate: crossings of that line
        crossings = _axis_crossings(other, poly, 1 - axis)
        if not crossings:
            if inside:
                continue
            crossings = [min(p[axis] for p in poly), max(p[axis] for p in poly)]
        d = min(abs(cx - v) for cx in crossings)
        per[names[axis]] = sign * d
        rel = d / max(abs(v), 1e-12)
        if best is None or rel < best[0]:
            best = (rel, sign * d, axis)
    if best is None:
        return None, "", per
    return best[1], f"{units[best[2]]} ({names[best[2]]})", per
