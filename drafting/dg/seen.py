"""What the faces of solids bounded by planes hide of their edges, decided on the sheet by
drafting means (:mod:`drafting.dg.visibility`), not by a computation in space.

:func:`draw_by_faces` draws each straight part of the drawing in one view, split where its
projection crosses another part's or a face's edge (the ruler: only there can its visibility
change), each piece seen or hidden: hidden where a face whose projection holds the piece lies
in front of it, as the draughtsman decides it with the other view (:func:`visibility.portions`:
the recall line of a point of the piece meets the piece's and the face's base projections, the
one farther from the base view's fold towards the viewer is in front). A face the part lies in
is not tested against it, nor a face seen edge-on (no inside).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from itertools import pairwise

from drafting.core import geometry as g
from drafting.core.errors import Parallel
from drafting.core.geometry import Line, Point
from drafting.dg.monge import PLAN, MongeFrame, Proj
from drafting.dg.solids import Part
from drafting.dg.visibility import Seen, inside, portions, seen_in
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

__all__ = ["draw_by_faces"]

C = LineClass


def _in(P: Proj, view: str) -> Point:
    return P.plan if view == PLAN else P.elev


def _at(P: Proj, Q: Proj, f: float) -> Proj:
    """The point at the fraction f from P to Q (a parallel projection keeps ratios): a look."""
    lerp = lambda p, q: Point(p.x + f * (q.x - p.x), p.y + f * (q.y - p.y), p.view)  # noqa: E731
    return Proj(lerp(P.plan, Q.plan), lerp(P.elev, Q.elev))


def _crossing(line: Line, length: float, a: Point, b: Point) -> float | None:
    """Where the segment ab crosses the part's line strictly between its ends (its parameter),
    ab included to its ends; None when parallel or elsewhere (a look)."""
    if g.distance(a, b) <= 1e-9 * max(1.0, abs(a.x), abs(a.y)):
        return None
    try:
        x = g.intersect_lines(line, Line(a, b))
    except Parallel:
        return None
    t, u = line.param(x), Line(a, b).param(x)
    eps = 1e-9 * max(1.0, length)
    if eps < t < length - eps and -eps <= u <= g.distance(a, b) + eps:
        return t
    return None


def draw_by_faces(
    d: Drafter,
    frame: MongeFrame,
    view: str,
    parts: Sequence[tuple[Part, LineClass, frozenset[str]]],
    faces: Mapping[str, Sequence[Proj]],
) -> list[tuple[Part, bool]]:
    """Draw each part (its projections, its class, the names of the faces it lies in) in
    ``view``, piece by piece, seen in its class or hidden (dashed) where one of ``faces`` (each
    a plane polygon by its vertices) lies in front of it. Returns the pieces and whether each
    was hidden."""
    vw = frame.view(view)
    polys = {name: [_in(P, view) for P in face] for name, face in faces.items()}
    edges = [(poly[i], poly[(i + 1) % len(poly)]) for poly in polys.values() for i in range(len(poly))]
    drawn: list[tuple[Part, bool]] = []
    for part, cls, own in parts:
        p, q = _in(part.a, view), _in(part.b, view)
        size = max(1.0, abs(p.x), abs(p.y), abs(q.x), abs(q.y))
        if g.distance(p, q) <= g.TOL * size:  # seen as a point: nothing to draw
            continue
        line = Line(p, q)
        length = line.param(q)
        cuts: dict[float, Point] = {0.0: p, length: q}
        others = [(_in(o.a, view), _in(o.b, view)) for o, _, _ in parts if o is not part]
        for a, b in (*others, *edges):
            t = _crossing(line, length, a, b)
            if t is None or min(t, length - t) <= 1e-7 * max(1.0, length):
                continue
            if all(abs(t - s) > 1e-9 * max(1.0, length) for s in cuts):
                cuts[t] = d.intersect(line, Line(a, b))
        for t0, t1 in pairwise(sorted(cuts)):
            a, b = cuts[t0], cuts[t1]
            mid = Point((a.x + b.x) / 2, (a.y + b.y) / 2, a.view)
            hidden = False
            for name, poly in polys.items():
                if name in own or not _over(mid, poly):
                    continue
                # the piece against the face, seen from the other view (the part's ends give
                # its line there)
                P = Seen(a, _in(part.a, vw.base))
                Q = Seen(b, _in(part.b, vw.base))
                face = [seen_in(vw, v) for v in faces[name]]
                pieces = portions(d, vw, P, Q, face, None)
                over = [pc for pc in pieces if _over(_mid(pc.segment.p, pc.segment.q), poly)]
                if any(not pc.visible for pc in over):
                    hidden = True
                    break
            d.segment(a, b, C.HIDDEN if hidden else cls)
            drawn.append((Part(_at(part.a, part.b, t0 / length), _at(part.a, part.b, t1 / length)), hidden))
    return drawn


def _over(p: Point, poly: Sequence[Point]) -> bool:
    """Whether p lies inside the polygon's projection and off its edges (a point on an edge, as a
    line drawn along a face's outline is, is not covered by the face)."""
    if not inside(p, poly):
        return False
    size = max(1.0, *(abs(c) for v in poly for c in (v.x, v.y)))
    for a, b in pairwise([*poly, poly[0]]):
        ab = Line(a, b) if g.distance(a, b) > 0 else None
        if ab is None:
            continue
        t = ab.param(p)
        if -1e-9 <= t <= g.distance(a, b) + 1e-9 and abs(ab.side(p)) <= 1e-7 * size:
            return False
    return True


def _mid(a: Point, b: Point) -> Point:
    return Point((a.x + b.x) / 2, (a.y + b.y) / 2, a.view)
