"""Axis-aligned boxes in sheet millimetres (y down): the rectangle every layer measures with.

The sheet's drawing area, a label's box, a clipping window and a bounding box are all a
:class:`Rect`; the kernel's clipping and the label placer test segments against it. A box as
the placer's tuple ``(x0, y0, x1, y1)`` meets a segment (:func:`seg_crosses_box`,
:func:`seg_meets_box`), comes within a distance of it (:func:`seg_box_distance_le`,
:func:`seg_near_box`), or lies at a distance from it (:func:`seg_box_distance`).
"""

from __future__ import annotations

import math

from drafting.core.record import record


@record
class Rect:
    """An axis-aligned rectangle in sheet mm (y down): top-left corner, width, height.

    Also a bounding box: :meth:`from_bounds`, the bounds ``x0 … x1``, ``y0 … y1`` and :meth:`union`.
    """

    x: float
    y: float
    w: float
    h: float

    @classmethod
    def from_bounds(cls, x0: float, y0: float, x1: float, y1: float) -> Rect:
        """The rectangle from ``x0`` to ``x1`` across and ``y0`` to ``y1`` down."""
        return cls(x0, y0, x1 - x0, y1 - y0)

    @property
    def right(self) -> float:
        return self.x + self.w

    @property
    def bottom(self) -> float:
        return self.y + self.h

    @property
    def x0(self) -> float:
        return self.x

    @property
    def y0(self) -> float:
        return self.y

    @property
    def x1(self) -> float:
        return self.right

    @property
    def y1(self) -> float:
        return self.bottom

    def union(self, other: Rect) -> Rect:
        """The smallest rectangle holding both."""
        return Rect.from_bounds(
            min(self.x, other.x),
            min(self.y, other.y),
            max(self.right, other.right),
            max(self.bottom, other.bottom),
        )

    def contains(self, other: Rect, tol: float = 1e-9) -> bool:
        return (
            other.x >= self.x - tol
            and other.y >= self.y - tol
            and other.right <= self.right + tol
            and other.bottom <= self.bottom + tol
        )

    def intersects(self, other: Rect) -> bool:
        """Whether the interiors overlap (touching edges do not count)."""
        return (
            self.x < other.right and other.x < self.right and self.y < other.bottom and other.y < self.bottom
        )

    def inset(self, d: float) -> Rect:
        return Rect(self.x + d, self.y + d, self.w - 2 * d, self.h - 2 * d)

    def astuple(self) -> tuple[float, float, float, float]:
        return (self.x, self.y, self.w, self.h)


def seg_crosses_box(ax: float, ay: float, bx: float, by: float, b: tuple[float, float, float, float]) -> bool:
    """Liang–Barsky: whether the segment meets the closed box."""
    return seg_meets_box(ax, ay, bx, by, b[0], b[1], b[2], b[3])


def seg_meets_box(
    ax: float, ay: float, bx: float, by: float, x0: float, y0: float, x1: float, y1: float
) -> bool:
    """Liang–Barsky, written out (it runs for every stroke near every label candidate): whether
    the segment a–b meets the closed box x0 ≤ x ≤ x1, y0 ≤ y ≤ y1. The segment's parameter
    interval [t0, t1] is cut by the slabs of x, then of y."""
    dx, dy = bx - ax, by - ay
    if dx == 0:
        if ax - x0 < 0 or x1 - ax < 0:
            return False
        t0, t1 = 0.0, 1.0
    else:
        t, u = (ax - x0) / -dx, (x1 - ax) / dx  # where the lines x = x0 and x = x1 are crossed
        if dx > 0:
            t0, t1 = (t if t > 0.0 else 0.0), (u if u < 1.0 else 1.0)
        else:
            t0, t1 = (u if u > 0.0 else 0.0), (t if t < 1.0 else 1.0)
        if t0 > t1:
            return False
    if dy == 0:
        return ay - y0 >= 0 and y1 - ay >= 0
    t, u = (ay - y0) / -dy, (y1 - ay) / dy
    if dy > 0:
        return (t if t > t0 else t0) <= (u if u < t1 else t1)
    return (u if u > t0 else t0) <= (t if t < t1 else t1)


def seg_box_distance_le(
    ax: float, ay: float, bx: float, by: float, b: tuple[float, float, float, float], r: float
) -> bool:
    """Whether the segment a–b comes within ``r`` of the box ``b`` = (x0, y0, x1, y1) (exact)."""
    if min(ax, bx) > b[2] + r or max(ax, bx) < b[0] - r or min(ay, by) > b[3] + r or max(ay, by) < b[1] - r:
        return False
    return seg_near_box(ax, ay, bx, by, b[0], b[1], b[2], b[3], r)


def seg_box_distance(
    ax: float, ay: float, bx: float, by: float, b: tuple[float, float, float, float]
) -> float:
    """The distance between the segment a–b and the box ``b`` = (x0, y0, x1, y1): 0 when they
    meet, else the least of the ends' distances to the box and the corners' to the segment."""
    if seg_meets_box(ax, ay, bx, by, b[0], b[1], b[2], b[3]):
        return 0.0
    d = math.inf
    for px, py in ((ax, ay), (bx, by)):
        d = min(d, math.hypot(max(b[0] - px, 0.0, px - b[2]), max(b[1] - py, 0.0, py - b[3])))
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    for cx, cy in ((b[0], b[1]), (b[2], b[1]), (b[0], b[3]), (b[2], b[3])):
        t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((cx - ax) * dx + (cy - ay) * dy) / L2))
        d = min(d, math.hypot(ax + t * dx - cx, ay + t * dy - cy))
    return d


#: mm beyond the reach by which a line must miss a box for :func:`seg_near_box` to say no at once
#: (far above rounding: the exact tests decide everything nearer)
SURE = 1e-7


def seg_near_box(
    ax: float, ay: float, bx: float, by: float, x0: float, y0: float, x1: float, y1: float, r: float
) -> bool:
    """:func:`seg_box_distance_le` past its bounding-box test, written out: it runs for every
    stroke near every label candidate. The segment meets the box (:func:`seg_meets_box`), or an end
    lies within ``r`` of it, or a corner of the box lies within ``r`` of the segment."""
    if seg_meets_box(ax, ay, bx, by, x0, y0, x1, y1):
        return True
    dx, dy = bx - ax, by - ay
    n = math.hypot(dx, dy)
    if n > 0:  # the whole line farther than r from the box, all four corners on one side: no
        nx, ny = -dy / n, dx / n
        d = (x0 - ax) * nx + (y0 - ay) * ny  # the corners' distances: d, + ex and/or + ey
        ex, ey = (x1 - x0) * nx, (y1 - y0) * ny
        lo = d + (ex if ex < 0 else 0.0) + (ey if ey < 0 else 0.0)
        hi = d + (ex if ex > 0 else 0.0) + (ey if ey > 0 else 0.0)
        if lo > r + SURE or hi < -r - SURE:
            return False
    r2 = r * r
    for px, py in ((ax, ay), (bx, by)):  # an end within r of the box
        ex = x0 - px if x0 - px > 0.0 else 0.0
        if px - x1 > ex:
            ex = px - x1
        ey = y0 - py if y0 - py > 0.0 else 0.0
        if py - y1 > ey:
            ey = py - y1
        if ex * ex + ey * ey <= r2:
            return True
    # a corner of the box within r of the segment (the point–segment distance for the four,
    # the segment's direction and length worked out once)
    L2 = dx * dx + dy * dy
    for cx, cy in ((x0, y0), (x1, y0), (x0, y1), (x1, y1)):
        t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((cx - ax) * dx + (cy - ay) * dy) / L2))
        ex, ey = ax + t * dx - cx, ay + t * dy - cy
        if ex * ex + ey * ey <= r2:
            return True
    return False
