"""Drafting operations of developments: carrying an arc's length onto a line or another circle,
and the glue tab beside a seam.

**The rectified arc** (:func:`lay_off_arc`). A development of a curved surface needs the length
of an arc of its base laid off along a straight stretch-out line (cylinder) or along the arc of
the developed sector (cone). Ruler and compass cannot rectify an arc; the draughtsman's declared
method here is the paper strip (or the opisometer): its edge bent along the arc and the two ends
marked, then laid along the target line or arc from the start, the other mark pricked through.
The length carried is the arc's, not its chord's, so that the cylinder's development is 2πr wide
and the cone's sector closes at 360° · r / L, as the cut-out model needs; the pencil spreads the
carried length like a divider opening. The log records it as the primitive ``lay_off_arc``:
inputs (target line or circle, start point, the source arc's centre, its start, its end); the
result lies on the target at the source arc's length from the start (along the line, or along
the target circle's arc), which :mod:`constructions.protocol_json`'s checker re-verifies.

**The glue tab** (:func:`glue_tab`): a trapezoid on the far side of a seam, its width and
chamfers chosen freely (free points: nothing is read on it), drawn as :attr:`LineClass.GLUE_TAB`;
:func:`tab_outline` is where it goes (a look, for keeping tabs off the rest of the net).
"""

from __future__ import annotations

import math

from drafting.core import geometry as g
from drafting.core.geometry import Circle, Line, Point
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass

__all__ = ["arc_length", "glue_tab", "lay_off_arc", "tab_outline"]


def arc_length(centre: Point, a: Point, b: Point) -> float:
    """The length (mm) of the arc about ``centre`` from ``a`` counter-clockwise (as seen) to
    ``b``, on the circle through ``a``.

    Example: a quarter of the circle of radius 10 is 5π long.

    >>> o, a, b = Point(0, 0, "v"), Point(10, 0, "v"), Point(0, -10, "v")
    >>> round(arc_length(o, a, b), 9) == round(5 * math.pi, 9)
    True
    """
    turn = (g.heading(centre, b) - g.heading(centre, a)) % 360.0
    return g.distance(centre, a) * math.radians(turn)


def lay_off_arc(
    d: Drafter,
    on: Line | Circle,
    start: Point,
    centre: Point,
    a: Point,
    b: Point,
    *,
    sign: float = 1.0,
    label: str | None = None,
    cls: LineClass | None = None,
) -> Point:
    """The point of ``on`` at the length of the arc about ``centre`` from ``a`` counter-clockwise
    to ``b`` from ``start`` (on ``on``): along the line (towards its q for ``sign`` > 0), or along
    the circle (counter-clockwise as seen for ``sign`` > 0). The paper strip of the module
    docstring; ``start`` must lie on ``on``.

    Example: a quarter of a circle of radius 10 laid along a line is 5π long.

    >>> d = Drafter()
    >>> o = d.place(0, 0, "v"); a = d.place(10, 0, "v"); b = d.place(0, -10, "v")
    >>> line = d.ruler(o, a)
    >>> round(lay_off_arc(d, line, o, o, a, b).x, 9) == round(5 * math.pi, 9)
    True
    """
    g.same_view(centre, a, b)  # the strip may carry the length into another view
    length = d._jitter_length(arc_length(centre, a, b))  # the strip's marks: a divider's spread
    if isinstance(on, Line):
        p = d._jitter(on.at(on.param(start) + sign * length))
    else:
        turn = math.degrees(length / on.radius) * (1.0 if sign > 0 else -1.0)
        h = math.radians(g.heading(on.center, start) + turn)
        p = d._jitter(
            Point(on.center.x + on.radius * math.cos(h), on.center.y - on.radius * math.sin(h), start.view)
        )
    if d.logging:
        if isinstance(on, Line):
            d.extend(on, p)
        if label or cls:
            d.draw(p, cls or C.CONSTRUCTION, label)
        d._log("lay_off_arc", p, (on, start, centre, a, b), label, cls or C.CONSTRUCTION)
    return p


def tab_outline(
    a: Point, b: Point, away: Point, width_mm: float = 8.0, chamfer_a: float = 45.0, chamfer_b: float = 45.0
) -> tuple[Point, Point, Point, Point]:
    """Where the glue tab on the seam ab goes, on the side away from ``away`` (a look: the tab's
    corners are free): a, its corner over a, its corner over b, b. Its width is ``width_mm``,
    less on a short seam: at most 0.3 of the seam, and small enough that the chamfers (at
    ``chamfer_a``, ``chamfer_b`` degrees to the seam) leave a fifth of the seam for its outer edge.

    Example: a 40 mm seam gets a tab 8 mm wide, its outer edge 24 mm long.

    >>> a, b, c = Point(0, 0, "v"), Point(40, 0, "v"), Point(20, -5, "v")
    >>> _, p, q, _ = tab_outline(a, b, c)
    >>> round(p.y, 9), round(q.x - p.x, 9)
    (8.0, 24.0)
    """
    g.same_view(a, b, away)
    seam = Line(a, b)
    ux, uy = seam.direction
    nx, ny = -uy, ux  # a sheet vector across the seam; turned to the side away from ``away``
    if seam.side(Point(a.x + nx, a.y + ny, a.view)) * seam.side(away) > 0:
        nx, ny = uy, -ux
    length = g.distance(a, b)
    cot_a, cot_b = (1.0 / math.tan(math.radians(c)) for c in (chamfer_a, chamfer_b))
    w = min(width_mm, 0.3 * length, 0.8 * length / (cot_a + cot_b))
    a2 = Point(a.x + w * nx + w * cot_a * ux, a.y + w * ny + w * cot_a * uy, a.view)
    b2 = Point(b.x + w * nx - w * cot_b * ux, b.y + w * ny - w * cot_b * uy, b.view)
    return a, a2, b2, b


def glue_tab(
    d: Drafter,
    a: Point,
    b: Point,
    away: Point,
    width_mm: float = 8.0,
    chamfer_a: float = 45.0,
    chamfer_b: float = 45.0,
) -> None:
    """Draw a glue tab on the seam ab, on the side away from ``away``: a trapezoid ``width_mm``
    wide (less on a short seam: :func:`tab_outline`) with chamfers at ``chamfer_a`` and
    ``chamfer_b`` degrees to the seam (45° by default; less where the tab's end meets another
    part of the net at a sharp angle); its corners are free points on the perpendiculars and the
    parallel."""
    _, a_out, b_out, _ = tab_outline(a, b, away, width_mm, chamfer_a, chamfer_b)
    seam = Line(a, b)
    with d.group("glue tab"):
        pa = d.perpendicular(seam, a, C.GLUE_TAB, draw=False)
        foot = seam.at(seam.param(a_out))  # the tab's edge: a parallel at its width, taken freely
        f = d.free(Point(a_out.x - foot.x + a.x, a_out.y - foot.y + a.y, a.view), on=pa)
        edge = d.parallel(seam, f, C.GLUE_TAB, draw=False)
        # the chamfers' corners on the tab's edge (the edge may have been moved with f)
        a2 = d.free(edge.at(edge.param(a_out)), on=edge)
        b2 = d.free(edge.at(edge.param(b_out)), on=edge)
        d.segment(a, a2, C.GLUE_TAB)
        d.segment(a2, b2, C.GLUE_TAB)
        d.segment(b2, b, C.GLUE_TAB)
