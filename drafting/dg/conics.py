"""The curves of a section and the divisions that find their points, drafted as the textbooks do.

Drawing aids: the midpoint of a segment by two compass arcs (:func:`midpoint`), a segment divided
into equal parts by Thales' construction (:func:`divide`), a circle divided with the protractor
(:func:`divide_circle`), an ellipse by two conjugate semi-diameters (:func:`ellipse_by_conjugates`),
its arcs between two points (:func:`ellipse_arcs`), and a French curve through points found one
by one (:func:`french_curve`, :func:`curve_spans`).

The plane sections of surfaces of revolution whose points they join — the plane by its traces,
the view that shows it edge-on, levels, the kind of a cone's section, the true shape by rabatment
and :class:`Section` — are in :mod:`drafting.dg.sections`; every public name of it is importable from
here too.

Everything is made of the instruments of :class:`~drafting.tools.instruments.Drafter`; results are only
ever read with the scale or the protractor. Sources: G. Monge, *Géométrie descriptive* (1799),
part III; B. L. Wellman, *Technical Descriptive Geometry* (1948), on plane sections.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Circle, Ellipse, Line, Point, Polyline
from drafting.dg.sections import (
    EdgeView,
    GivenPlane,
    PlaneThroughApex,
    Revolution,
    Section,
    at_height,
    beside,
    conic_kind,
    edge_view,
    elevation_of,
    from_edge,
    height,
    is_frontal_projecting,
    level,
    level_points,
    parallel_circle,
    place_plane,
    rabat_by_edge,
    rabat_point,
    recall_to_plan,
    to_edge,
)
from drafting.tools.instruments import Drafter, GivenValue
from drafting.tools.steps import LineClass

__all__ = [
    "CURVE_SAMPLES",
    "EdgeView",
    "GivenPlane",
    "PlaneThroughApex",
    "Revolution",
    "Section",
    "at_height",
    "beside",
    "conic_kind",
    "curve_spans",
    "divide",
    "divide_circle",
    "edge_view",
    "elevation_of",
    "ellipse_arcs",
    "ellipse_by_conjugates",
    "french_curve",
    "from_edge",
    "height",
    "is_frontal_projecting",
    "level",
    "level_points",
    "midpoint",
    "parallel_circle",
    "place_plane",
    "rabat_by_edge",
    "rabat_point",
    "recall_to_plan",
    "to_edge",
]

C = LineClass

#: French-curve samples per span between two points found.
CURVE_SAMPLES = 12


def midpoint(d: Drafter, a: Point, b: Point, label: str | None = None, cls: LineClass | None = None) -> Point:
    """The midpoint of ab: two arcs of one opening (any over half of |ab|: here to a point taken
    freely at 0.6 |ab| along it) about a and b cross on the perpendicular bisector, which meets ab
    in the midpoint."""
    ab = d.line_through(a, b)
    f = d.free(ab.at(0.6 * g.distance(a, b)), on=ab)
    ca = d.compass(a, (a, f), draw=False)
    cb = d.compass(b, (a, f), draw=False)
    p = d.intersect(ca, cb, side_of=(ab, beside(ab, 1.0)))
    q = d.intersect(ca, cb, side_of=(ab, beside(ab, -1.0)))
    for x in (p, q):
        d.arc_mark(ca, x)
        d.arc_mark(cb, x)
    bisector = d.ruler(p, q)
    return d.intersect(bisector, ab, label=label, cls=cls)


def divide(
    d: Drafter, a: Point, b: Point, n: int, angle_deg: float = 20.0, side: Point | None = None
) -> list[Point]:
    """The n − 1 points dividing ab into n equal parts (Thales): a ray from a (at ``angle_deg``
    to ab, on the side of ab where ``side`` lies, if given), n equal steps of the divider on it,
    the last step joined to b, and parallels to that join through the others."""
    if n < 2:
        return []
    ab = d.line_through(a, b)
    length = g.distance(a, b)
    if side is not None and Line(a, b).side(side) < 0:
        angle_deg = -angle_deg  # counter-clockwise turns to the left of a→b
    # the ray in any direction: through a point taken freely, ``angle_deg`` off ab
    t = math.radians(g.heading(a, b) + angle_deg)
    ray = d.ruler(a, d.free(Point(a.x + length * math.cos(t), a.y - length * math.sin(t), a.view)))
    # any opening of the divider will do (this one keeps the figure compact), stepped n times
    first = d.lay_off(ray, a, length / n, cls=C.CONSTRUCTION, free=True)
    marks = [first]
    for _ in range(1, n):
        marks.append(d.lay_off(ray, marks[-1], (a, first), cls=C.CONSTRUCTION))
    join = d.ruler(marks[-1], b)
    out = []
    for m in marks[:-1]:
        par = d.parallel(join, m)
        out.append(d.intersect(par, ab))
    return out


def divide_circle(d: Drafter, circle: Circle, start: Point, n: int) -> list[Point]:
    """``n`` points dividing a circle into equal arcs, from ``start`` (on the circle)
    counter-clockwise as seen: radii laid off with the protractor, cut with the circle."""
    center = circle.center
    out = [start]
    for k in range(1, n):
        angle = GivenValue(360.0 * k / n, f"360*{k}/{n}")  # the method's angles: n equal parts
        ray = d.lay_off_angle(center, start, angle, reach=circle.radius)
        out.append(d.intersect(ray, circle, nearest_to=ray.q))
    return out


def ellipse_by_conjugates(
    d: Drafter,
    o: Point,
    p: Point,
    q: Point,
    cls: LineClass = C.RESULT,
    label: str | None = None,
    draw: bool = True,
) -> Ellipse:
    """The ellipse with centre ``o`` and conjugate semi-diameters op and oq (an ellipse template set
    by two conjugate diameters: the projection of a circle or an ellipse whose conjugate diameters
    project to op and oq), drawn unless ``draw`` is false (e.g. to be drawn in arcs)."""
    g.same_view(o, p, q)
    if draw:
        return d.ellipse(o, p, q, cls, label)
    return Ellipse(o, (p.x - o.x, p.y - o.y), (q.x - o.x, q.y - o.y))


def _param(e: Ellipse, p: Point) -> float:
    """The parameter t of a point of the ellipse (p = centre + cos t·u + sin t·v)."""
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    px, py = p.x - e.center.x, p.y - e.center.y
    return math.atan2((ux * py - uy * px) / det, (px * vy - py * vx) / det)


def _arc(e: Ellipse, t0: float, t1: float) -> tuple[Point, ...]:
    n = max(8, int(abs(t1 - t0) / (2 * math.pi) * 96))
    return tuple(e.at(t0 + (t1 - t0) * k / n) for k in range(n + 1))


def ellipse_arcs(
    d: Drafter,
    e: Ellipse,
    p: Point,
    q: Point,
    keep: Point,
    cls_keep: LineClass = C.RESULT,
    cls_other: LineClass = C.HIDDEN,
    label: str | None = None,
) -> None:
    """Draw an ellipse in two arcs split at its points p and q: the arc on the side of line pq
    where ``keep`` lies in ``cls_keep`` (e.g. the visible part), the other in ``cls_other``."""
    tp, tq = _param(e, p), _param(e, q)
    if tq < tp:
        tq += 2 * math.pi
    first = _arc(e, tp, tq)
    second = _arc(e, tq, tp + 2 * math.pi)
    chord = Line(p, q)
    first_keeps = chord.side(first[len(first) // 2]) * chord.side(keep) > 0
    keep_arc, other = (first, second) if first_keeps else (second, first)
    d.draw(Polyline(keep_arc), cls_keep, label)
    d.draw(Polyline(other), cls_other)


def _catmull_rom(p0: Point, p1: Point, p2: Point, p3: Point, n: int) -> list[Point]:
    """Samples of the centripetal Catmull–Rom span from p1 to p2 (p1 excluded, p2 included)."""

    def knot(t: float, a: Point, b: Point) -> float:
        return t + max(math.hypot(b.x - a.x, b.y - a.y), 1e-12) ** 0.5

    t0 = 0.0
    t1 = knot(t0, p0, p1)
    t2 = knot(t1, p1, p2)
    t3 = knot(t2, p2, p3)

    def lerp(
        a: tuple[float, float], b: tuple[float, float], ta: float, tb: float, t: float
    ) -> tuple[float, float]:
        w = (t - ta) / (tb - ta)
        return (a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]))

    pts = [(p.x, p.y) for p in (p0, p1, p2, p3)]
    out = []
    for k in range(1, n + 1):
        t = t1 + (t2 - t1) * k / n
        a1 = lerp(pts[0], pts[1], t0, t1, t)
        a2 = lerp(pts[1], pts[2], t1, t2, t)
        a3 = lerp(pts[2], pts[3], t2, t3, t)
        b1 = lerp(a1, a2, t0, t2, t)
        b2 = lerp(a2, a3, t1, t3, t)
        c = lerp(b1, b2, t1, t2, t)
        out.append(Point(c[0], c[1], p1.view))
    out[-1] = p2
    return out


def curve_spans(
    points: Sequence[Point], closed: bool = False, n: int = CURVE_SAMPLES
) -> list[tuple[Point, ...]]:
    """A French curve through ``points`` in order: one sampled span per pair of neighbours
    (``len(points) − 1`` spans, one more when ``closed``), each from one point to the next."""
    pts = list(points)
    if len(pts) < 2:
        raise GeometryError("a curve needs at least two points")
    g.same_view(*pts)
    m = len(pts)
    spans: list[tuple[Point, ...]] = []
    count = m if closed else m - 1
    for i in range(count):
        p1, p2 = pts[i], pts[(i + 1) % m]
        if closed:
            p0, p3 = pts[(i - 1) % m], pts[(i + 2) % m]
        else:
            p0 = pts[i - 1] if i > 0 else Point(2 * p1.x - p2.x, 2 * p1.y - p2.y, p1.view)
            p3 = pts[i + 2] if i + 2 < m else Point(2 * p2.x - p1.x, 2 * p2.y - p1.y, p2.view)
        if g.distance(p1, p2) == 0:
            spans.append((p1, p2))
            continue
        spans.append((p1, *_catmull_rom(p0, p1, p2, p3, n)))
    return spans


def french_curve(
    d: Drafter,
    points: Sequence[Point],
    cls: LineClass = C.RESULT,
    label: str | None = None,
    closed: bool = False,
    classes: Sequence[LineClass] | None = None,
) -> None:
    """Draw a smooth curve through points found one by one (a French curve laid along them).

    ``classes`` gives each span's line class (e.g. visible or hidden), ``len(points) − 1`` of them
    (one more when ``closed``); runs of one class are drawn as one polyline, the first labelled.
    """
    spans = curve_spans(points, closed)
    kinds = list(classes) if classes is not None else [cls] * len(spans)
    if len(kinds) != len(spans):
        raise GeometryError(f"{len(spans)} spans of the curve, {len(kinds)} line classes given")
    run: list[Point] = []
    run_cls = kinds[0]
    labelled = False
    for span, k in zip(spans, kinds, strict=True):
        if run and k != run_cls:
            d.draw(Polyline(tuple(run)), run_cls, None if labelled else label)
            labelled = True
            run = []
        if not run:
            run = list(span)
        else:
            run.extend(span[1:])
        run_cls = k
    if run:
        d.draw(Polyline(tuple(run)), run_cls, None if labelled else label)
