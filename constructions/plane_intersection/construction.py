"""Construction ``plane-intersection``: the common segment of two crossing triangles, and which
parts of their edges each hides of the other.

Monge, *Géométrie descriptive* (1799): the line common to two planes is found by two of its
points; for two triangles, those where an edge of one pierces the other:

1. the triangles ABC and DEF by their vertices;
2. the edges whose plan and elevation both meet the other triangle's may pierce it: each is cut
   with the other triangle's plane by a projecting plane through it, vertical or perpendicular
   to V, whichever cuts the other triangle's edges themselves (:func:`drafting.dg.visibility.pierce`), and kept if the point lies on the edge and inside the
   other triangle. The first two (in the order AB, BC, CA, DE, EF, FD) are M and N;
3. MN is the common segment; the coordinates of M and N read with the scale;
4. visibility in the plan: every edge against the other triangle, decided at a crossing of the
   two plans by the recall line into the elevation (the higher is seen); an edge through M or N
   changes sides of the other plane there. Hidden parts dashed;
5. the same in the elevation (the one in front is seen).

The edges are drawn only in steps 4 and 5, seen and hidden (a thin line drawn first would show
through the dashes). This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from constructions.piercing_point.construction import line_seen
from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.dg.visibility import NeedsPiercing, inside, pierce
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

EDGES = ("AB", "BC", "CA", "DE", "EF", "FD")

TEXTS = {
    1: "The triangles ABC and DEF are given by their vertices, in plan and elevation.",
    2: "An edge whose plan and elevation both meet those of the other triangle may pierce it: a "
    "projecting plane through it (vertical, or perpendicular to V) cuts the other triangle in a line "
    "(1–2, 3–4 …) that meets the edge. The points on the edges and inside the other triangle are M and N.",
    3: "MN is the segment common to the two triangles; M and N read with the scale.",
    4: "Visibility in the plan: at a crossing of two edges' plans the recall line shows in the elevation "
    "which is higher; an edge changes sides of the other plane at M or N. Hidden parts dashed.",
    5: "Visibility in the elevation: at a crossing of two edges' elevations the recall line shows in the "
    "plan which is in front. Hidden parts dashed.",
}


def _other(edge: str) -> str:
    return "DEF" if edge[0] in "ABC" else "ABC"


def _meets(p: Point, q: Point, poly: Sequence[Point]) -> bool:
    """Whether the segment pq and the polygon's area share a point, as seen on the sheet."""
    if inside(p, poly) or inside(q, poly):
        return True
    if g.distance(p, q) <= g.TOL * g._scale(p, q):
        return False
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        if g.distance(a, b) <= g.TOL * g._scale(a, b):
            continue
        pq, ab = g.Line(p, q), g.Line(a, b)
        if pq.side(a) * pq.side(b) < 0 and ab.side(p) * ab.side(q) < 0:
            return True
    return False


def _seen_view(frame: MongeFrame, tri: Sequence[Proj]) -> str:
    """The view in which a triangle shows with the larger area (a plane seen nearly edge-on
    in one view is judged in the other)."""

    def area(pts: Sequence[Point]) -> float:
        a, b, c = pts
        return abs(g.Line(a, b).side(c)) * g.distance(a, b) if a != b else 0.0

    return PLAN if area([P.plan for P in tri]) >= area([P.elev for P in tri]) else ELEVATION


def _on_edge(P: Proj, Q: Proj, X: Proj) -> bool:
    """Whether X, a point of line PQ, lies between P and Q (judged in the view where PQ is longer)."""
    p, q, x = (
        (P.plan, Q.plan, X.plan)
        if g.distance(P.plan, Q.plan) >= g.distance(P.elev, Q.elev)
        else (P.elev, Q.elev, X.elev)
    )
    line = g.Line(p, q)
    return 0.0 < line.param(x) < line.param(q)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps, M and N read off and the edges
    they lie on."""
    d = Drafter(pencil)
    pts = {k: tuple(map(float, values[k])) for k in "ABCDEF"}
    ys = [p[1] for p in pts.values()] + [0.0]
    frame.draw(d, min(ys) - 10.0, max(ys) + 10.0)
    steps: list[Step] = []

    # -- 1: the given vertices -------------------------------------------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    V = {k: frame.place(d, pts[k], k) for k in "ABCDEF"}  # type: ignore[arg-type]
    tri = {"ABC": [V[k] for k in "ABC"], "DEF": [V[k] for k in "DEF"]}
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the edges that pierce the other triangle ---------------------------------------------------
    # which edges may pierce the other triangle: those whose plan and elevation both meet the
    # other triangle's; the draughtsman tries each on scrap paper first (an exact drafter whose
    # drawing is thrown away) and draws those that pierce it first, so that the plate shows two
    # constructions, not every trial
    def candidate(edge: str) -> bool:
        face = tri[_other(edge)]
        P, Q = V[edge[0]], V[edge[1]]
        return _meets(P.plan, Q.plan, [F.plan for F in face]) and _meets(
            P.elev, Q.elev, [F.elev for F in face]
        )

    def hits(X: Proj, edge: str) -> bool:
        face = tri[_other(edge)]
        view = _seen_view(frame, face)
        poly = [F.plan for F in face] if view == PLAN else [F.elev for F in face]
        return _on_edge(V[edge[0]], V[edge[1]], X) and inside(X.plan if view == PLAN else X.elev, poly)

    def scrap(edge: str) -> bool:
        try:
            X = pierce(Drafter(), frame, V[edge[0]], V[edge[1]], tri[_other(edge)], label=None)
        except GeometryError:
            return False
        return hits(X, edge)

    tries = [e for e in EDGES if candidate(e)]
    tries.sort(key=lambda e: not scrap(e))  # stable: the order of EDGES within each group
    found: list[tuple[str, Proj]] = []
    pierced: dict[str, Proj] = {}  # every piercing point constructed, by edge
    marks = iter(range(1, 99))
    for edge in tries:
        if len(found) == 2:
            break
        k1, k2 = next(marks), next(marks)
        X = pierce(
            d,
            frame,
            V[edge[0]],
            V[edge[1]],
            tri[_other(edge)],
            label=None,
            marks=(str(k1), str(k2)),
            cls=C.CONSTRUCTION,
        )
        pierced[edge] = X
        if hits(X, edge):
            found.append((edge, X))
    found.sort(key=lambda f: EDGES.index(f[0]))
    if len(found) != 2:
        raise GeometryError(
            f"{len(found)} edges were found piercing the other triangle; two crossing triangles have 2"
        )
    (e_m, M), (e_n, N) = found
    for name, X in (("M", M), ("N", N)):
        d.mark(X.plan, f"{name}′", C.RESULT)
        d.mark(X.elev, f"{name}″", C.RESULT)
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the common segment -----------------------------------------------------------------------
    d.segment(M.plan, N.plan, C.RESULT)
    d.segment(M.elev, N.elev, C.RESULT)
    m = frame.read_xyz(d, "M", M, origin)
    n = frame.read_xyz(d, "N", N, origin)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4, 5: visibility of every edge against the other triangle ------------------------------------
    through = {e_m: M, e_n: N}
    for number, seen_from in ((4, frame.plan), (5, frame.elevation)):
        for edge in EDGES:
            face = tri[_other(edge)]
            P, Q = V[edge[0]], V[edge[1]]
            at = through.get(edge) or pierced.get(edge)
            try:
                line_seen(d, seen_from, P, Q, face, at, produce=False)
            except NeedsPiercing:  # the edge lies over the other triangle: where does it meet its plane?
                if edge not in pierced:
                    k1, k2 = next(marks), next(marks)
                    pierced[edge] = pierce(
                        d, frame, P, Q, face, label=None, marks=(str(k1), str(k2)), cls=C.CONSTRUCTION
                    )
                line_seen(d, seen_from, P, Q, face, pierced[edge], produce=False)
        steps.append(d.step(number, TEXTS[number]))
    return tuple(steps), {"M": list(m), "N": list(n), "edges": [e_m, e_n]}
