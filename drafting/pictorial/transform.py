"""Moving finished drawings: sheet elements scaled and translated (a similarity, no rotation),
placed labels moved, and the extent of a drawing's line work."""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment, Shape
from drafting.core.record import replace
from drafting.tools.steps import Step

if TYPE_CHECKING:
    from drafting.sheet.labels import PlacedLabel


def transform_shape(shape: Shape, k: float, dx: float, dy: float) -> Shape:
    """``shape`` scaled by k about the sheet origin, then moved by (dx, dy) mm."""

    def P(p: Point) -> Point:
        return Point(k * p.x + dx, k * p.y + dy, p.view)

    if isinstance(shape, Point):
        return P(shape)
    if isinstance(shape, Segment):
        return Segment(P(shape.p), P(shape.q))
    if isinstance(shape, Line):
        return Line(P(shape.p), P(shape.q))
    if isinstance(shape, Ray):
        return Ray(P(shape.origin), P(shape.through))
    if isinstance(shape, Polyline):
        return Polyline(tuple(P(p) for p in shape.points), shape.closed)
    if isinstance(shape, Ellipse):
        return Ellipse(P(shape.center), (k * shape.u[0], k * shape.u[1]), (k * shape.v[0], k * shape.v[1]))
    if isinstance(shape, Circle):
        return Circle(P(shape.center), k * shape.radius)
    if isinstance(shape, Arc):
        return Arc(P(shape.center), k * shape.radius, shape.start_deg, shape.sweep_deg)
    raise TypeError(f"cannot transform a {type(shape).__name__}")


def transform_steps(steps: Iterable[Step], k: float, dx: float = 0.0, dy: float = 0.0) -> tuple[Step, ...]:
    """Every element of ``steps`` scaled by k about the sheet origin and moved by (dx, dy)."""
    return tuple(
        replace(s, elements=tuple(replace(e, shape=transform_shape(e.shape, k, dx, dy)) for e in s.elements))
        for s in steps
    )


def translate_label(lab: PlacedLabel, dx: float, dy: float) -> PlacedLabel:
    """A placed label moved by (dx, dy) mm (coordinates kept to 0.001 mm)."""
    x, y, w, h = lab.bbox
    leader = None
    if lab.leader is not None:
        (x1, y1), (x2, y2) = lab.leader
        leader = ((round(x1 + dx, 3), round(y1 + dy, 3)), (round(x2 + dx, 3), round(y2 + dy, 3)))
    return replace(
        lab,
        x=round(lab.x + dx, 3),
        y=round(lab.y + dy, 3),
        bbox=(round(x + dx, 3), round(y + dy, 3), w, h),
        leader=leader,
    )


def extent(steps: Iterable[Step]) -> tuple[float, float, float, float]:
    """The bounding box (x0, y0, x1, y1) of the line work of ``steps`` (sheet mm)."""
    from drafting.sheet import Rect
    from drafting.sheet.labels import shape_coords

    big = Rect(-1e6, -1e6, 2e6, 2e6)
    xs: list[float] = []
    ys: list[float] = []
    for s in steps:
        for e in s.elements:
            for pl in shape_coords(e.shape, big):
                xs += [p[0] for p in pl]
                ys += [p[1] for p in pl]
    if not xs:
        return (0.0, 0.0, 0.0, 0.0)
    return (min(xs), min(ys), max(xs), max(ys))
