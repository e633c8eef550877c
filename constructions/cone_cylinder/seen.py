"""What the cone and the cylinder of ``cone-cylinder-intersection`` hide, decided on the sheet by
drafting means: the other view tells what lies in front (Monge §§ 30–34), with the ruler and
the recall lines. Never imports :mod:`.analytic`.

:func:`covered`: whether a solid has a point in front of a point X in a view. In the plan the
viewer looks down: the generators of the solid whose plans pass through X′ (the cone's: from S′
through X′ to the base circle; the cylinder's: the parallel to its axis through X′, cutting the
base circle twice) are found in the plan, carried to the elevation by recall lines, and the
recall line of X′ meets them at the surface's heights over X′: one above X″ (within the solid)
covers X. In the elevation the viewer looks from the front, and the views exchange their parts
(the generators through X″, their plans, depths read against X′).

:func:`pieces`: a contour generator of one solid cut at its points on the other (where it
enters and leaves it: inside and outside alternate from its foot, which stands on the ground
outside the other's base) and where its projection crosses the other's outline; each piece
outside the other solid, seen or hidden as :func:`covered` finds at a point of it taken freely.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import pairwise

from drafting.core import geometry as g
from drafting.core.errors import Parallel
from drafting.core.geometry import Circle, Line, Point
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass

__all__ = ["Body", "covered", "pieces"]


@record
class Body:
    """A cone (``apex``) or an oblique cylinder (``top``, the centre of its top circle) standing
    on the circle ``base`` of the ground (its plan; ``O`` its centre by plan and elevation)."""

    O: Proj
    base: Circle
    apex: Proj | None = None
    top: Proj | None = None


def _recall(d: Drafter, frame: MongeFrame, p: Point) -> Line:
    """The recall line through ``p`` into the other view, the set square only laid along it
    (not drawn: a look across for the visibility, as :meth:`MongeFrame.recall` otherwise)."""
    frame.attach(d)
    other = PLAN if p.view != PLAN else ELEVATION
    q = p.in_view(other)
    ground = frame.ground_plan if other == PLAN else frame.ground_elev
    ux, uy = ground.direction
    return d.line_through(
        q, Point(q.x - 10 * uy, q.y + 10 * ux, other), C.RECALL, perpendicular_to=ground, draw=False
    )


def _to_elev(d: Drafter, frame: MongeFrame, p: Point, on: Line) -> Point:
    return d.intersect(_recall(d, frame, p), on)


def _to_plan(d: Drafter, frame: MongeFrame, p: Point, on: Line) -> Point:
    return d.intersect(_recall(d, frame, p), on)


def _height(frame: MongeFrame, p: Point) -> float:
    return frame.ground_elev.side(p)


def _depth(frame: MongeFrame, p: Point) -> float:
    return frame.ground_plan.side(p)


def covered(d: Drafter, frame: MongeFrame, view: str, X: Proj, body: Body) -> bool:
    """Whether ``body`` has a point in front of X in ``view`` (see the module docstring)."""
    tol = 1e-7 * max(1.0, body.base.radius)
    if view == PLAN:
        return any(_height(frame, h) > _height(frame, X.elev) + tol for h in _over_plan(d, frame, X, body))
    return any(_depth(frame, p) > _depth(frame, X.plan) + tol for p in _over_elev(d, frame, X, body))


def _roots(line: Line, circle: Circle) -> list[Point]:
    try:
        return list(g.intersect_line_circle(line, circle))
    except Exception:
        return []


def _over_plan(d: Drafter, frame: MongeFrame, X: Proj, body: Body) -> list[Point]:
    """The surface's points over X′, in the elevation (on the recall line of X′)."""
    out: list[Point] = []
    x1 = X.plan
    if body.apex is not None:
        S = body.apex
        if g.distance(S.plan, x1) <= 1e-9:
            return [S.elev]
        ray = d.line_through(S.plan, x1, draw=False)
        for root in _roots(ray, body.base):
            if ray.param(root) < ray.param(x1):  # the generator's plan S′f′ must run through X′
                continue
            f1 = d.intersect(ray, body.base, nearest_to=root)
            f2 = _to_elev(d, frame, f1, frame.ground_elev)
            out.append(_to_elev(d, frame, x1, d.line_through(S.elev, f2, draw=False)))
        return out
    assert body.top is not None
    G = body.top
    axis1 = Line(body.O.plan, G.plan)
    axis2 = Line(body.O.elev, G.elev)
    top = _height(frame, G.elev)
    along = d.parallel(axis1, x1, C.CONSTRUCTION, draw=False)
    for root in _roots(along, body.base):
        k1 = d.intersect(along, body.base, nearest_to=root)
        k2 = _to_elev(d, frame, k1, frame.ground_elev)
        h = _to_elev(d, frame, x1, d.parallel(axis2, k2, C.CONSTRUCTION, draw=False))
        if -1e-9 <= _height(frame, h) <= top + 1e-9:  # within the cylinder's height (a look)
            out.append(h)
    return out


def _over_base(frame: MongeFrame, gen: Line, body: Body) -> bool:
    """Whether the elevation line ``gen`` meets the ground line within the base's elevation (the
    base circle's recall lines): only then is it a generator's elevation. A look."""
    try:
        x = g.intersect_lines(gen, frame.ground_elev)
    except Parallel:
        return False
    t = frame.ground_elev.param(x)
    c = frame.ground_elev.param(body.O.elev)
    return abs(t - c) < body.base.radius * (1 - 1e-12)


def _over_elev(d: Drafter, frame: MongeFrame, X: Proj, body: Body) -> list[Point]:
    """The surface's points in front of or behind X″, in the plan (on the recall line of X″)."""
    out: list[Point] = []
    x2 = X.elev
    z = _height(frame, x2)
    if body.apex is not None:
        S = body.apex
        if not 0.0 <= z < _height(frame, S.elev):
            return out
        gen = d.line_through(S.elev, x2, draw=False)
        if not _over_base(frame, gen, body):  # a look: the generator's foot misses the base
            return out
        f2 = d.intersect(gen, frame.ground_elev)
        recall = _recall(d, frame, f2)
        for root in _roots(recall, body.base):
            f1 = d.intersect(recall, body.base, nearest_to=root)
            out.append(_to_plan(d, frame, x2, d.line_through(S.plan, f1, draw=False)))
        return out
    assert body.top is not None
    G = body.top
    if not 0.0 <= z <= _height(frame, G.elev):
        return out
    axis1 = Line(body.O.plan, G.plan)
    axis2 = Line(body.O.elev, G.elev)
    gen = d.parallel(axis2, x2, C.CONSTRUCTION, draw=False)
    if not _over_base(frame, gen, body):
        return out
    k2 = d.intersect(gen, frame.ground_elev)
    recall = _recall(d, frame, k2)
    for root in _roots(recall, body.base):
        k1 = d.intersect(recall, body.base, nearest_to=root)
        out.append(_to_plan(d, frame, x2, d.parallel(axis1, k1, C.CONSTRUCTION, draw=False)))
    return out


def pieces(
    d: Drafter,
    frame: MongeFrame,
    view: str,
    foot: Proj,
    end: Proj,
    cuts: Sequence[Proj],
    outline: Sequence[tuple[Point, Point] | Circle],
    other: Body,
    own: Body,
    cls: LineClass = C.GIVEN,
) -> None:
    """Draw the generator from ``foot`` (on the ground) to ``end`` in ``view``: cut at ``cuts``
    (its points on ``other``: the parts between the first and the second, the third and the
    fourth … lie inside it and are left out) and where it crosses the ``outline`` of ``other``
    in this view (segments and circles); each piece seen (``cls``) or hidden (dashed) as
    :func:`covered` finds at a point of it chosen freely (against ``other`` and ``own``)."""
    pick = (lambda P: P.plan) if view == PLAN else (lambda P: P.elev)
    a, b = pick(foot), pick(end)
    if g.distance(a, b) <= 1e-9 * max(1.0, abs(a.x), abs(a.y)):
        return
    line = d.line_through(a, b, draw=False)  # the ruler along it: drawn piece by piece below
    length = line.param(b)
    # the generator in the other view: the set square laid along it (drawn there in its own right)
    if view == PLAN:
        base_view_line = d.line_through(foot.elev, end.elev, draw=False)
    else:
        base_view_line = d.line_through(foot.plan, end.plan, draw=False)
    inside_runs: list[tuple[float, float]] = []
    ts = sorted(line.param(pick(P)) for P in cuts)
    for i in range(0, len(ts) - 1, 2):
        inside_runs.append((ts[i], ts[i + 1]))
    if len(ts) % 2:  # it ends inside the other solid
        inside_runs.append((ts[-1], length))
    breaks: dict[float, Point] = {0.0: a, length: b}
    for P in cuts:
        breaks[line.param(pick(P))] = pick(P)
    eps = 1e-7 * max(1.0, length)
    for item in outline:
        if isinstance(item, Circle):
            for root in _roots(line, item):
                t = line.param(root)
                if eps < t < length - eps:
                    breaks.setdefault(t, d.intersect(line, item, nearest_to=root))
            continue
        p, q = item
        if g.distance(p, q) <= 1e-9:
            continue
        try:
            x = g.intersect_lines(line, Line(p, q))
        except Parallel:
            continue
        t, u = line.param(x), Line(p, q).param(x)
        if eps < t < length - eps and -eps <= u <= g.distance(p, q) + eps and t not in breaks:
            breaks[t] = d.intersect(line, d.line_through(p, q, draw=False))
    ordered = sorted(breaks)
    for t0, t1 in pairwise(ordered):
        if t1 - t0 <= 1e-6 * max(1.0, length):  # two breaks at one place (a cut on the outline)
            continue
        tm = 0.5 * (t0 + t1)
        if any(lo - eps <= tm <= hi + eps for lo, hi in inside_runs):
            continue  # inside the other solid: no line of the united body
        p0, p1 = breaks[t0], breaks[t1]
        m = d.lay_off(
            d.line_through(p0, p1, draw=False), p0, 0.5 * g.distance(p0, p1), free=True
        )  # any point
        if view == PLAN:
            X = Proj(m, _to_elev(d, frame, m, base_view_line))
        else:
            X = Proj(_to_plan(d, frame, m, base_view_line), m)
        hidden = covered(d, frame, view, X, other) or covered(d, frame, view, X, own)
        d.segment(p0, p1, C.HIDDEN if hidden else cls)
