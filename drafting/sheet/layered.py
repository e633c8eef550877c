"""Obstacles shared by the layouts a plate tries (:func:`drafting.sheet.detail_plan.with_details`):
a view's line work asked once, each layout's own strokes on top."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from drafting.sheet import Rect
from drafting.sheet.labels import Obstacles

__all__ = ["Layered"]


class Layered(Obstacles):
    """Obstacles made of a shared ``base`` (a view's line work, asked by every layout a plate
    tries) and strokes of its own (a detail's mark, a step number's fixed leader): the answers
    are those of one :class:`Obstacles` holding the base's strokes and then its own, the base's
    "is this box clear?" remembered across the layouts (:meth:`Obstacles.clear`)."""

    def __init__(
        self,
        base: Obstacles,
        polylines: Iterable[Sequence[tuple[float, float]]] = (),
        keep_out: Iterable[Rect] = (),
    ) -> None:
        super().__init__(polylines, keep_out, base.reach)
        self.base = base

    def own_clear(self, box: tuple[float, float, float, float]) -> bool:
        """Whether none of its own strokes (the base's aside) comes within reach of the box."""
        return super().count(box, 1) == 0

    def count(self, box: tuple[float, float, float, float], stop_at: int = 0) -> int:
        if stop_at == 1:
            return 1 if not self.base.clear(box) else super().count(box, 1)
        n = self.base.count(box, stop_at)
        if stop_at and n >= stop_at:
            return n
        return n + super().count(box, stop_at - n if stop_at else 0)

    def segments_near(
        self, box: tuple[float, float, float, float], reach: float
    ) -> list[tuple[float, float, float, float]]:
        return [*self.base.segments_near(box, reach), *super().segments_near(box, reach)]
