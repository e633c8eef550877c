"""Axis-aligned boxes in sheet millimetres (y down): the rectangle every layer measures with.

The sheet's drawing area, a label's box, a clipping window and a bounding box are all a
:class:`Rect`; the kernel's clipping and the label placer test segments against it.
"""

from __future__ import annotations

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
