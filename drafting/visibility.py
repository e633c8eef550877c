"""A line against a plane face: where it pierces the face's plane, and what the face hides of it.

Monge, *Géométrie descriptive* (1799), and every textbook after him:

- :func:`pierce`: line DE ∩ the plane of a triangle ABC by a projecting plane through DE. The
  vertical plane through DE shows edge-on in the plan as D′E′; it cuts the triangle's edges in
  points 1, 2 whose plans are where D′E′ crosses the edges' plans; their elevations, found on the
  edges' elevations by recall lines, give the line 1″2″ of the cut, which meets D″E″ in I″; the
  recall line of I″ gives I′ on D′E′. A vertical DE (D′ = E′) is cut by the plane through it
  perpendicular to V instead (the views exchange their parts).
- :func:`portions`: the visibility of a line against a face in a view, decided as textbooks do
  with the *other* view: where the line's projection crosses an edge's projection, the recall
  line of the crossing meets both in the base view, and the one nearer the viewer there is in
  front. The line changes sides of the face's plane only at the piercing point, so one such test
  on each side of it decides every part of the line that lies over the face.
- :func:`draw_portions` draws them: visible parts continuous, hidden parts dashed.

A point of a face is given in a view and in that view's base view (:class:`Seen`); for the plan
the base is the elevation, for the elevation the plan, for an auxiliary view the view it was
derived from. Depth towards the viewer of a view is the height above :attr:`View.fold_base` in
the base view (Z for the plan, X for the elevation).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise

from drafting import geometry as g
from drafting.errors import GeometryError, Parallel
from drafting.geometry import Line, Point, Segment
from drafting.instruments import Drafter
from drafting.monge import ELEVATION, PLAN, MongeFrame, Proj, View
from drafting.steps import LineClass

C = LineClass


class NeedsPiercing(GeometryError):
    """The visibility of a segment over a face cannot be decided without its piercing point."""


@dataclass(frozen=True, slots=True)
class Seen:
    """A point of space as drawn in a view (``seen``) and in that view's base view (``base``)."""

    seen: Point
    base: Point


def seen_in(view: View, P: Proj) -> Seen:
    """A point given by plan and elevation, as seen in the principal ``view``."""
    if view.name == PLAN:
        return Seen(P.plan, P.elev)
    if view.name == ELEVATION:
        return Seen(P.elev, P.plan)
    raise GeometryError(f"view {view.name} is not a principal view; give its points as Seen")


@dataclass(frozen=True, slots=True)
class Portion:
    """A part of a line's projection between two consecutive break points, and whether it is seen."""

    segment: Segment
    visible: bool


# ----------------------------------------------------------------------------------------------
# what the draughtsman sees on the sheet


def inside(p: Point, polygon: Sequence[Point]) -> bool:
    """Whether the sheet point ``p`` lies strictly inside the polygon (by the crossing number);
    a polygon of no area (a face seen edge-on) has no inside."""
    n = len(polygon)
    area2 = sum(
        polygon[i].x * polygon[(i + 1) % n].y - polygon[(i + 1) % n].x * polygon[i].y for i in range(n)
    )
    size = max(g.distance(polygon[0], v) for v in polygon[1:])
    if abs(area2) <= g.TOL * size * size:
        return False
    crossings = 0
    for i in range(n):
        a, b = polygon[i], polygon[(i + 1) % n]
        if (a.y > p.y) != (b.y > p.y):
            x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)
            if x > p.x:
                crossings += 1
    return crossings % 2 == 1


def _crossing(line: Line, a: Point, b: Point) -> tuple[float, float] | None:
    """Where ``line`` crosses the segment ab: (its parameter on the line, the fraction along ab),
    or None when they are parallel."""
    try:
        x = g.intersect_lines(line, Line(a, b))
    except Parallel:
        return None
    ab = Line(a, b)
    return line.param(x), ab.param(x) / g.distance(a, b)


# ----------------------------------------------------------------------------------------------
# piercing point


def pierce(
    d: Drafter,
    frame: MongeFrame,
    D: Proj,
    E: Proj,
    face: Sequence[Proj],
    *,
    label: str = "I",
    marks: tuple[str, str] = ("1", "2"),
    cls: LineClass = C.RESULT,
    via: str | None = None,
) -> Proj:
    """Line DE ∩ the plane of the triangle ``face``, by the projecting plane through DE (see the
    module docstring). ``via``: the view in which the projecting plane is edge-on (``"plan"``: the
    vertical plane; ``"elevation"``: the plane perpendicular to V); by default the plan, unless
    DE is perpendicular to V. A line that shows as a point in that view (a vertical line in the
    plan) is cut by the projecting plane through it and the triangle's vertex farthest from that
    point along the ground line. A profile line (both projections perpendicular to the ground
    line) cannot be carried between the views by recall lines. Of the triangle's edges the two
    cut nearest their ends (best: within them) are used, provided their cut points lie apart;
    they are labelled ``marks``. Nothing is drawn along DE itself (the caller draws it, seen and
    hidden). Raises :class:`Parallel` when DE is parallel to the face's plane.
    """
    with d.group(f"{label}: a line meets the plane of a triangle, by a projecting plane"):
        return _pierce(d, frame, D, E, face, label, marks, cls, via)


def _pierce(
    d: Drafter,
    frame: MongeFrame,
    D: Proj,
    E: Proj,
    face: Sequence[Proj],
    label: str,
    marks: tuple[str, str],
    cls: LineClass,
    via: str | None,
) -> Proj:
    if len(face) != 3:
        raise GeometryError(f"pierce() needs a triangle, got {len(face)} vertices")
    if via is None:  # the plan, unless the line is perpendicular to V (its elevation a point)
        via = ELEVATION if g.distance(D.elev, E.elev) <= g.TOL * g._scale(D.elev, E.elev) else PLAN
    other = ELEVATION if via == PLAN else PLAN
    w = [seen_in(frame.view(via), P) for P in (D, E, *face)]
    dw, ew, verts = w[0], w[1], w[2:]
    point_view = g.distance(dw.seen, ew.seen) <= g.TOL * g._scale(dw.seen, ew.seen)
    if point_view and g.distance(dw.base, ew.base) <= g.TOL * g._scale(dw.base, ew.base):
        raise GeometryError(
            f"the line shows as a point in the plan and the elevation: its two points coincide ({D.plan}, {D.elev})"
        )
    if point_view:
        # a projecting line: any projecting plane through it will do; the one through the vertex
        # farthest from it along the ground line (a plane near a profile plane could not be
        # carried by the recall lines)
        ground = frame.view(via).fold
        far = max(verts, key=lambda v: abs(ground.param(v.seen) - ground.param(dw.seen)))
        lw_drawn = d.ruler(dw.seen, far.seen, C.CONSTRUCTION)
    else:  # the ruler laid along the line's projection: the line itself is not drawn here
        lw_drawn = Line(dw.seen, ew.seen)
    lw = lw_drawn
    size = g._scale(D.plan, D.elev, E.plan, E.elev, *(v.seen for v in verts))
    # the cut points on the edges' other projections, looked up first to choose the pair; an edge
    # parallel to the projecting plane (its projection parallel to the line's) gives the cut's
    # direction instead
    cuts: list[tuple[int, Point, float]] = []  # (edge, cut point in the other view, how far off the edge)
    along: list[int] = []
    for i in range(3):
        a, b = verts[i], verts[(i + 1) % 3]
        if g.distance(a.seen, b.seen) <= g.TOL * size or g.distance(a.base, b.base) <= g.TOL * size:
            continue
        c = _crossing(lw, a.seen, b.seen)
        if c is None:
            along.append(i)
            continue
        try:
            xo = g.intersect_lines(_recall_line(frame, lw.at(c[0])), Line(a.base, b.base))
        except Parallel:  # the edge runs along the recall lines: it cannot carry the point
            continue
        cuts.append((i, xo, max(0.0, -c[1], c[1] - 1.0)))
    # the pair of cut points on the edges themselves (the least produced), if they lie apart
    span = max(g.distance(v.base, u.base) for v in verts for u in verts)
    pairs = [
        (p[2] + q[2], -g.distance(p[1], q[1]), p[0], q[0])
        for k, p in enumerate(cuts)
        for q in cuts[k + 1 :]
        if g.distance(p[1], q[1]) > 0.05 * span
    ]
    best = min(pairs, default=None)
    gap = 0.0 if best is None else -best[1]
    i, j = (-1, -1) if best is None else (best[2], best[3])

    def cut_point(k: int, mark: str) -> Point:
        a, b = verts[k], verts[(k + 1) % 3]
        xw = d.intersect(
            lw_drawn, d.line_through(a.seen, b.seen), label=f"{mark}{_prime(via)}", cls=C.CONSTRUCTION
        )
        return d.intersect(
            frame.recall(d, xw),
            d.line_through(a.base, b.base),
            label=f"{mark}{_prime(other)}",
            cls=C.CONSTRUCTION,
        )

    if gap > 0:
        cut = d.ruler(cut_point(i, marks[0]), cut_point(j, marks[1]), C.CONSTRUCTION)
    elif cuts and along:  # through the one cut point, parallel to the edge parallel to the plane
        a, b = verts[along[0]], verts[(along[0] + 1) % 3]
        cut = d.parallel(Line(a.base, b.base), cut_point(cuts[0][0], marks[0]), C.CONSTRUCTION)
    else:
        raise Parallel(
            f"the line is parallel to the plane of the triangle (its projecting plane in the {via} cuts "
            "the triangle in no line): they have no common point"
        )
    lo = Line(dw.base, ew.base)
    try:
        io = d.intersect(cut, lo, label=f"{label}{_prime(other)}", cls=cls)
    except Parallel:
        raise Parallel(
            f"the line ({dw.base}–{ew.base} in the {other}) is parallel to the plane of the triangle: the "
            f"cut {marks[0]}{marks[1]} of its projecting plane runs parallel to it; they have no common point"
        ) from None
    if point_view:  # the line's projection in the edge-on view is the point itself
        iw = d.mark(dw.seen, f"{label}{_prime(via)}", cls)
    else:
        iw = d.intersect(frame.recall(d, io), lw_drawn, label=f"{label}{_prime(via)}", cls=cls)
    d.note(f"{label}: line ∩ plane of the triangle by the projecting plane through the line ({via} edge-on)")
    return Proj(iw, io) if via == PLAN else Proj(io, iw)


def _recall_line(frame: MongeFrame, p: Point) -> Line:
    """The recall line through a sheet point, in the other principal view (not drawn: for
    looking along it only)."""
    other = ELEVATION if p.view == PLAN else PLAN
    ux, uy = frame.ground_elev.direction
    q = p.in_view(other)
    return Line(q, Point(q.x - 10 * uy, q.y + 10 * ux, other))


def _prime(view: str) -> str:
    return "′" if view == PLAN else "″"


# ----------------------------------------------------------------------------------------------
# visibility


def _carry(d: Drafter, view: View, at: Point, base: tuple[Point, Point]) -> Point:
    """Where the recall line of ``at`` meets the base projection of a line (two points of it;
    a line seen as a point there is met at that point). The line itself is not drawn."""
    p, q = base
    if g.distance(p, q) <= g.TOL * g._scale(p, q):
        return p
    # the recall line of ``at``, perpendicular to the view's fold, drawn on into the base view
    ux, uy = view.fold.direction
    start = at.in_view(p.view)
    recall = d.line_through(
        start, Point(start.x - uy, start.y + ux, p.view), C.RECALL, perpendicular_to=view.fold
    )
    return d.intersect(recall, Line(p, q))


def in_front(d: Drafter, view: View, at: Point, line: tuple[Point, Point], edge: tuple[Point, Point]) -> bool:
    """At the apparent crossing ``at`` of a line and an edge in ``view``, whether the line is
    nearer the viewer: the recall line of the crossing meets the line's and the edge's base
    projections (``line``, ``edge``: two points of each in the base view), and the one higher
    above the base view's fold is in front. Nothing is drawn along the line or the edge, only
    the recall line. Raises :class:`GeometryError` when the two are at one
    depth there (they meet in space) or a base projection runs along the recall line."""
    on_line = _carry(d, view, at, line)
    on_edge = _carry(d, view, at, edge)
    depth_line = view.fold_base.side(on_line)
    depth_edge = view.fold_base.side(on_edge)
    if abs(depth_line - depth_edge) <= g.TOL * g._scale(on_line, on_edge):
        raise GeometryError(
            f"the line and the edge meet in space at the crossing {at} of view {view.name}: "
            "neither is in front there"
        )
    return depth_line > depth_edge


def portions(
    d: Drafter,
    view: View,
    P: Seen,
    Q: Seen,
    face: Sequence[Seen],
    pierce_at: Point | None = None,
) -> tuple[Portion, ...]:
    """The segment PQ's projection in ``view`` cut into the parts the plane face (a convex or
    simple polygon, vertices in order) hides or leaves seen.

    Break points: the crossings of PQ's projection with the face's edges' projections, and
    ``pierce_at``: the projection of the point where line PQ (produced if need be) pierces the
    face's plane, or ``None`` when the segment PQ does not meet the plane. A part outside the
    face's projection is seen; a part over it is seen where PQ is in front of the plane there:
    decided once on each side of the piercing point by :func:`in_front` at a crossing of PQ's
    projection with an edge's (produced if need be: the crossing that needs the least of it,
    and that can be carried). Without ``pierce_at`` the crossing must lie on PQ; when PQ lies over
    the face without crossing an edge, :class:`NeedsPiercing` is raised.
    """
    with d.group(f"visibility of a line against a face in view {view.name}"):
        return _portions(d, view, P, Q, face, pierce_at)


def _portions(
    d: Drafter, view: View, P: Seen, Q: Seen, face: Sequence[Seen], pierce_at: Point | None
) -> tuple[Portion, ...]:
    p, q = P.seen, Q.seen
    if g.distance(p, q) <= g.TOL * g._scale(p, q):
        raise GeometryError(
            f"the segment shows as a point {p} in view {view.name}: it has no parts to see or hide"
        )
    line = Line(p, q)
    length = line.param(q)
    poly = [v.seen for v in face]
    n = len(face)
    breaks = [0.0, length]
    # every crossing with an edge's line: (t, how far the segment and the edge must be produced
    # to reach it (mm), the edge)
    crossings: list[tuple[float, float, int]] = []
    for i in range(n):
        c = _crossing(line, poly[i], poly[(i + 1) % n])
        if c is None:
            continue
        t, s = c
        edge = g.distance(poly[i], poly[(i + 1) % n])
        produced = max(0.0, -t, t - length) + edge * max(0.0, -s, s - 1.0)
        crossings.append((t, produced, i))
        if produced == 0.0 and 0.0 < t < length:
            breaks.append(t)
    t_pierce: float | None = None
    if pierce_at is not None:
        t_pierce = line.param(pierce_at)
        if 0.0 < t_pierce < length:
            breaks.append(t_pierce)
    breaks.sort()
    decided: dict[int, bool] = {}  # side of the piercing point (−1, +1; 0 without one) → in front
    tol = g.TOL * max(1.0, abs(length))

    def front(side: int) -> bool:
        if side in decided:
            return decided[side]
        if t_pierce is None:  # no piercing point on PQ: any crossing on PQ itself tells
            here = [c for c in crossings if -tol <= c[0] <= length + tol]
        else:  # the line produced is on one side of the plane all the way to the piercing point
            here = [c for c in crossings if (c[0] - t_pierce) * side > tol]
        # the crossing that needs the lines produced least, not right at the piercing point
        # (where the depths hardly differ)
        if t_pierce is not None:
            clear = [c for c in here if abs(c[0] - t_pierce) > 0.02 * length]
            here = clear or here
        here.sort(key=lambda c: (c[1], -abs(c[0] - (t_pierce if t_pierce is not None else 0.5 * length))))
        for _t, _produced, i in here:
            a, b = face[i], face[(i + 1) % n]
            at = d.intersect(line, Line(a.seen, b.seen), cls=C.CONSTRUCTION)
            try:
                decided[side] = in_front(d, view, at, (P.base, Q.base), (a.base, b.base))
            except GeometryError:
                continue
            return decided[side]
        if t_pierce is None:
            raise NeedsPiercing(
                f"the segment lies over the face in view {view.name} without crossing an edge there: "
                "give the point where its line pierces the face's plane"
            )
        raise GeometryError(
            f"no crossing of the line with an edge of the face in view {view.name} can be carried to the "
            "base view: the visibility cannot be decided there"
        )

    out: list[Portion] = []
    for t0, t1 in pairwise(breaks):
        if t1 - t0 <= tol:
            continue
        mid = line.at(0.5 * (t0 + t1))
        seg = Segment(line.at(t0), line.at(t1))
        if not inside(mid, poly):
            out.append(Portion(seg, True))
            continue
        side = 0 if t_pierce is None else (1 if 0.5 * (t0 + t1) > t_pierce else -1)
        out.append(Portion(seg, front(side)))
    return tuple(out)


def merged(parts: Sequence[Portion]) -> tuple[Portion, ...]:
    """Consecutive parts of one visibility joined into one."""
    out: list[Portion] = []
    for part in parts:
        if out and out[-1].visible == part.visible:
            out[-1] = Portion(Segment(out[-1].segment.p, part.segment.q), part.visible)
        else:
            out.append(part)
    return tuple(out)


def draw_portions(
    d: Drafter,
    parts: Sequence[Portion],
    seen_cls: LineClass = C.GIVEN,
    hidden_cls: LineClass = C.HIDDEN,
    label: str | None = None,
) -> tuple[Portion, ...]:
    """Draw the parts: seen ones in ``seen_cls`` (continuous), hidden ones dashed; ``label`` on
    the first seen part (else the first part). Returns the merged parts drawn."""
    parts = merged(parts)
    first = next((k for k, p in enumerate(parts) if p.visible), 0)
    for k, part in enumerate(parts):
        d.segment(
            part.segment.p,
            part.segment.q,
            seen_cls if part.visible else hidden_cls,
            label if k == first else None,
        )
    return parts
