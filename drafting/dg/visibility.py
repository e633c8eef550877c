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
from itertools import pairwise

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Line, Point, Segment
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, View
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass


class NeedsPiercing(GeometryError):
    """The visibility of a segment over a face cannot be decided without its piercing point."""


@record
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


@record
class Portion:
    """A part of a line's projection between two consecutive break points, and whether it is seen."""

    segment: Segment
    visible: bool


# ----------------------------------------------------------------------------------------------
# what the draughtsman sees on the sheet


def has_area(polygon: Sequence[Point]) -> bool:
    """Whether the polygon has an area (a face seen edge-on has none): :func:`inside`'s test,
    for a caller asking of one polygon many times."""
    n = len(polygon)
    area2 = sum(
        polygon[i].x * polygon[(i + 1) % n].y - polygon[(i + 1) % n].x * polygon[i].y for i in range(n)
    )
    size = max(g.distance(polygon[0], v) for v in polygon[1:])
    return abs(area2) > g.TOL * size * size


def inside(p: Point, polygon: Sequence[Point], area: bool | None = None) -> bool:
    """Whether the sheet point ``p`` lies strictly inside the polygon (by the crossing number);
    a polygon of no area (a face seen edge-on) has no inside. ``area``: :func:`has_area` of the
    polygon when the caller knows it."""
    n = len(polygon)
    px, py = p.x, p.y
    crossings = 0
    for i in range(n):
        a, b = polygon[i], polygon[(i + 1) % n]
        if (a.y > py) != (b.y > py):
            x = a.x + (py - a.y) * (b.x - a.x) / (b.y - a.y)
            if x > px:
                crossings += 1
    if crossings % 2 == 0:
        return False
    # an odd count: inside, unless the polygon has no area (asked only now: the dear part)
    return has_area(polygon) if area is None else area


def inside_many(points: Sequence[Point], polygon: Sequence[Point], area: bool | None = None) -> list[bool]:
    """:func:`inside` of each point, at once (the same crossing numbers, computed for all the
    points and edges together: the nets' glue tabs and faces ask thousands)."""
    if not points:
        return []
    import numpy as np  # only here: a cold build that asks no net never imports numpy

    ax = np.array([v.x for v in polygon])
    ay = np.array([v.y for v in polygon])
    bx, by = np.concatenate((ax[1:], ax[:1])), np.concatenate((ay[1:], ay[:1]))
    px = np.array([p.x for p in points])[:, None]
    py = np.array([p.y for p in points])[:, None]
    spans = (ay > py) != (by > py)
    den = np.where(spans, by - ay, 1.0)
    x = ax + (py - ay) * (bx - ax) / den
    odd = (np.count_nonzero(spans & (x > px), axis=1) % 2).astype(bool)
    if not odd.any():
        return [False] * len(points)
    # an odd count somewhere: inside, unless the polygon has no area (asked only now)
    if not (has_area(polygon) if area is None else area):
        return [False] * len(points)
    return [bool(v) for v in odd]


def _crossing(line: Line, a: Point, b: Point) -> tuple[float, float] | None:
    """Where ``line`` crosses the segment ab: (its parameter on the line, the fraction along ab),
    or None when they are parallel or the edge is seen as a point."""
    if g.distance(a, b) <= g.TOL * g._scale(a, b):
        return None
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
    label: str | None = "I",
    marks: tuple[str, str] = ("1", "2"),
    cls: LineClass = C.RESULT,
    via: str | None = None,
) -> Proj:
    """Line DE ∩ the plane of the triangle ``face``, by the projecting plane through DE (see the
    module docstring). ``via``: the view in which the projecting plane is edge-on (``"plan"``: the
    vertical plane; ``"elevation"``: the plane perpendicular to V); by default the plan, unless
    DE is perpendicular to V or the plane perpendicular to V cuts the triangle's edges themselves
    where the vertical one cuts them produced. A line that shows as a point in that view (a vertical line in the
    plan) is cut by the projecting plane through it and the triangle's vertex farthest from that
    point along the ground line. A profile line (both projections perpendicular to the ground
    line) cannot be carried between the views by recall lines. Of the triangle's edges the two
    cut nearest their ends (best: within them) are used, provided their cut points lie apart;
    they are labelled ``marks``. Nothing is drawn along DE itself nor along the triangle's edges
    (the caller draws them, seen and hidden), only their parts produced beyond their ends. Raises :class:`Parallel` when DE is parallel to the face's plane.
    """
    with d.group(f"{label or 'a point'}: a line meets the plane of a triangle, by a projecting plane"):
        return _pierce(d, frame, D, E, face, label, marks, cls, via)


def _pierce(
    d: Drafter,
    frame: MongeFrame,
    D: Proj,
    E: Proj,
    face: Sequence[Proj],
    label: str | None,
    marks: tuple[str, str],
    cls: LineClass,
    via: str | None,
) -> Proj:
    if len(face) != 3:
        raise GeometryError(f"pierce() needs a triangle, got {len(face)} vertices")
    if via is None:
        via = _choose_view(frame, D, E, face)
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
    cuts, along = _lookup_cuts(frame, lw, verts)
    best = _best_pair(cuts, verts)
    gap = 0.0 if best is None else -best[1]
    i, j = (-1, -1) if best is None else (best[2], best[3])

    def cut_point(k: int, mark: str) -> Point:
        # the edges are the caller's to draw (seen and hidden): the ruler is only laid along them,
        # and an edge is drawn produced, thin, where a cut point lies beyond its ends
        a, b = verts[k], verts[(k + 1) % 3]
        xw = d.intersect(lw_drawn, Line(a.seen, b.seen), label=f"{mark}{_prime(via)}", cls=C.CONSTRUCTION)
        _produce(d, a.seen, b.seen, xw)
        xo = d.intersect(
            frame.recall(d, xw), Line(a.base, b.base), label=f"{mark}{_prime(other)}", cls=C.CONSTRUCTION
        )
        _produce(d, a.base, b.base, xo)
        return xo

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
        io = d.intersect(cut, lo, label=_named(label, other), cls=cls)
    except Parallel:
        raise Parallel(
            f"the line ({dw.base}–{ew.base} in the {other}) is parallel to the plane of the triangle: the "
            f"cut {marks[0]}{marks[1]} of its projecting plane runs parallel to it; they have no common point"
        ) from None
    if point_view:  # the line's projection in the edge-on view is the point itself
        iw = d.mark(dw.seen, _named(label, via), cls)
    else:
        iw = d.intersect(frame.recall(d, io), lw_drawn, label=_named(label, via), cls=cls)
    d.note(
        f"{label or 'a point'}: line ∩ plane of the triangle by the projecting plane through the line ({via} edge-on)"
    )
    return Proj(iw, io) if via == PLAN else Proj(io, iw)


def _lookup_cuts(
    frame: MongeFrame, lw: Line, verts: Sequence[Seen]
) -> tuple[list[tuple[int, Point, float]], list[int]]:
    """The cut points of the projecting plane along ``lw`` with the triangle's edges, looked up
    (nothing drawn) to choose the pair: for each edge that carries one, (edge, the cut point in
    the other view, how far off the edge in edge lengths); and the edges parallel to the plane
    (their projection parallel to ``lw``), which give the cut's direction instead."""
    size = g._scale(lw.p, lw.q, *(v.seen for v in verts))
    cuts: list[tuple[int, Point, float]] = []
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
    return cuts, along


def _best_pair(
    cuts: Sequence[tuple[int, Point, float]], verts: Sequence[Seen]
) -> tuple[float, float, int, int] | None:
    """The pair of cut points on the edges themselves (the least produced), among those that lie
    apart: (how far produced, −their distance, edge, edge), or None."""
    span = max(g.distance(v.base, u.base) for v in verts for u in verts)
    pairs = [
        (p[2] + q[2], -g.distance(p[1], q[1]), p[0], q[0])
        for k, p in enumerate(cuts)
        for q in cuts[k + 1 :]
        if g.distance(p[1], q[1]) > 0.05 * span
    ]
    return min(pairs, default=None)


def _choose_view(frame: MongeFrame, D: Proj, E: Proj, face: Sequence[Proj]) -> str:
    """The view in which to take the projecting plane edge-on: the one where the line shows as a
    point (a projecting line: any plane through it will do), else the one whose cut points lie
    on the edges themselves rather than on edges produced far (the plan on a tie)."""
    if g.distance(D.elev, E.elev) <= g.TOL * g._scale(D.elev, E.elev):
        return ELEVATION
    if g.distance(D.plan, E.plan) <= g.TOL * g._scale(D.plan, E.plan):
        return PLAN
    score = {}
    for name in (PLAN, ELEVATION):
        view = frame.view(name)
        dw, ew = seen_in(view, D), seen_in(view, E)
        cuts, along = _lookup_cuts(frame, Line(dw.seen, ew.seen), [seen_in(view, P) for P in face])
        best = _best_pair(cuts, [seen_in(view, P) for P in face])
        score[name] = best[0] if best is not None else (1e9 if not (cuts and along) else 0.0)
    return PLAN if score[PLAN] <= score[ELEVATION] else ELEVATION


def _produce(d: Drafter, a: Point, b: Point, x: Point) -> None:
    """Draw segment ab produced thin from its nearer end to x, if x lies beyond it."""
    ab = Line(a, b)
    t = ab.param(x)
    if t < 0:
        d.segment(x, a, C.CONSTRUCTION)
    elif t > ab.param(b):
        d.segment(b, x, C.CONSTRUCTION)


def _recall_line(frame: MongeFrame, p: Point) -> Line:
    """The recall line through a sheet point, in the other principal view (not drawn: for
    looking along it only)."""
    other = ELEVATION if p.view == PLAN else PLAN
    ux, uy = frame.ground_elev.direction
    q = p.in_view(other)
    return Line(q, Point(q.x - 10 * uy, q.y + 10 * ux, other))


def _prime(view: str) -> str:
    return "′" if view == PLAN else "″"


def _named(label: str | None, view: str) -> str | None:
    return f"{label}{_prime(view)}" if label else None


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
    projection with an edge's; where there is none on that side (or none can be carried), at an
    end of PQ over the face, or a point of the part chosen freely, against the line of the face
    through it and a vertex; failing that, at a crossing with an edge produced (the one that
    needs the least of it). Without ``pierce_at`` the crossing must lie on PQ; when PQ lies over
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
    breaks: dict[float, Point] = {0.0: p, length: q}  # the break points, by their place on PQ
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
        if produced == 0.0 and 0.0 < t < length:  # where the dashes may begin: seen on the sheet
            breaks[t] = d.intersect(line, Line(poly[i], poly[(i + 1) % n]))
    t_pierce: float | None = None
    if pierce_at is not None:
        t_pierce = line.param(pierce_at)
        if 0.0 < t_pierce < length:
            breaks[t_pierce] = pierce_at
    decided: dict[int, bool] = {}  # side of the piercing point (−1, +1; 0 without one) → in front
    tol = g.TOL * max(1.0, abs(length))

    def front(side: int, ends: tuple[Point, Point]) -> bool:
        if side in decided:
            return decided[side]
        if t_pierce is None:  # no piercing point on PQ: a crossing on PQ itself tells; one on the
            # face's edges too, if there is one (PQ may pierce the plane outside the face, beyond it)
            here = [c for c in crossings if c[1] == 0.0] or [
                c for c in crossings if -tol <= c[0] <= length + tol
            ]
        else:  # the line produced is on one side of the plane all the way to the piercing point
            here = [c for c in crossings if (c[0] - t_pierce) * side > tol]
        # the crossing that needs the lines produced least, not right at the piercing point
        # (where the depths hardly differ)
        if t_pierce is not None:
            clear = [c for c in here if abs(c[0] - t_pierce) > 0.02 * length]
            here = clear or here
        here.sort(key=lambda c: (c[1], -abs(c[0] - (t_pierce if t_pierce is not None else 0.5 * length))))
        drawn, produced = [c for c in here if c[1] == 0.0], [c for c in here if c[1] > 0.0]
        for _t, _produced, i in drawn:
            a, b = face[i], face[(i + 1) % n]
            at = d.intersect(line, Line(a.seen, b.seen), cls=C.CONSTRUCTION)
            try:
                decided[side] = in_front(d, view, at, (P.base, Q.base), (a.base, b.base))
            except GeometryError:
                continue
            return decided[side]
        # no crossing on the drawn lines that can be carried: an end of PQ over the face, or else a
        # point of the part chosen freely (about its middle), against the line of the face through
        # it and a vertex
        tests = [end for end in (p, q) if any(g.isclose(end, e) for e in ends) and inside(end, poly)]
        if not tests and g.distance(*ends) > tol:
            tests.append(d.lay_off(Line(*ends), ends[0], 0.5 * g.distance(*ends), free=True))
        for k in tests:
            try:
                decided[side] = _above_face(d, view, k, (P.base, Q.base), face)
            except GeometryError:
                continue
            return decided[side]
        for _t, _produced, i in produced:
            a, b = face[i], face[(i + 1) % n]
            at = d.intersect(line, Line(a.seen, b.seen), cls=C.CONSTRUCTION)
            _produce(d, a.seen, b.seen, at)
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
    for t0, t1 in pairwise(sorted(breaks)):
        if t1 - t0 <= tol:
            continue
        mid = line.at(0.5 * (t0 + t1))
        seg = Segment(breaks[t0], breaks[t1])
        if not inside(mid, poly):
            out.append(Portion(seg, True))
            continue
        side = 0 if t_pierce is None else (1 if 0.5 * (t0 + t1) > t_pierce else -1)
        out.append(Portion(seg, front(side, (breaks[t0], breaks[t1]))))
    return tuple(out)


def _above_face(d: Drafter, view: View, k: Point, line: tuple[Point, Point], face: Sequence[Seen]) -> bool:
    """Whether the line is nearer the viewer than the face at the point ``k`` of its projection,
    which lies over the face: the line of the face through k and a vertex (the farthest from k
    whose opposite edge can carry a point by a recall line) meets the opposite edge in W;
    recalled into the base view, W and the vertex give that line there, and the recall line of
    k meets it and the line's base projection — the one higher above the base view's fold is in
    front."""
    n = len(face)
    for i in sorted(range(n), key=lambda j: -g.distance(face[j].seen, k)):
        v, a, b = face[i], face[(i + 1) % n], face[(i + 2) % n]
        if g.distance(a.base, b.base) <= g.TOL * g._scale(a.base, b.base):
            continue
        ux, uy = view.fold.direction
        ab = Line(a.base, b.base)
        if abs(ab.direction[0] * ux + ab.direction[1] * uy) <= 1e-9:  # the edge runs along the recall lines
            continue
        w = d.intersect(Line(v.seen, k), Line(a.seen, b.seen), cls=C.CONSTRUCTION)
        d.segment(v.seen, w, C.CONSTRUCTION)
        w_base = _carry(d, view, w, (a.base, b.base))
        d.segment(v.base, w_base, C.CONSTRUCTION)
        on_line = _carry(d, view, k, line)
        on_face = _carry(d, view, k, (v.base, w_base))
        depth_line, depth_face = view.fold_base.side(on_line), view.fold_base.side(on_face)
        if abs(depth_line - depth_face) <= g.TOL * g._scale(on_line, on_face):
            raise GeometryError(
                f"the line meets the face's plane at {k} in view {view.name}: neither is in front"
            )
        return depth_line > depth_face
    raise GeometryError(f"no edge of the face in view {view.name} can carry a point by a recall line")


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
