"""Construction ``prism-pyramid-intersection``: the penetration line of a vertical prism and a
pyramid, by the piercing points of the edges of each solid with the faces of the other, with
visibility.

The prism's walls are vertical planes, edge-on in the plan: every point of the penetration line
shows in the plan on the prism's outline, and the textbook's steps (Monge §§ 30–34; Wellman ch. 16)
are these:

1. the pyramid VABC (base ABC on the ground) and the prism DEF·D₁E₁F₁ (standing on the ground,
   taller than the apex) by plan and elevation;
2. the pyramid's edges against the prism's walls: where the plan of a lateral edge VX crosses the
   plan of a wall, the recall line carries the point onto V″X″; a base edge crosses a wall on the
   ground (its elevation on the ground line);
3. the prism's vertical edges against the pyramid's faces: a vertical edge whose plan P′ falls
   inside a face's plan V′X′Y′ pierces it; the horizontal of the face through the point — in the
   plan through P′ parallel to X′Y′, meeting a lateral edge V′X′ in n′, recalled to n″ on V″X″ —
   gives in the elevation the point's height on the edge;
4. the points joined in order, two where they lie on one wall and one face; their coordinates
   read with the scale;
5. the united solids drawn: each edge only where it runs outside the other solid, every part seen
   or hidden (dashed) as the other view shows what lies in front of it: split where its
   projection crosses another edge's, each piece is tested against every face whose projection
   holds it by the recall line of one of its points (:func:`drafting.dg.seen.draw_by_faces`).

This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import partial
from itertools import pairwise
from typing import Any

from constructions.prism_pyramid.topology import (
    BASE_EDGES,
    FACES,
    LATERAL,
    VERTICALS,
    WALLS,
    Key,
    chains,
    faces_of,
    segments,
)
from drafting.core import geometry as g
from drafting.core.errors import Parallel
from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, MongeFrame, Proj
from drafting.dg.seen import draw_by_faces
from drafting.dg.solids import Convex, Part, sheet_xyz
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")

TEXTS = {
    1: "The pyramid VABC on the ground and the vertical prism DEF·D₁E₁F₁, taller than the apex, by plan "
    "and elevation.",
    2: "The pyramid's edges pierce the prism's walls where their plans cross the walls' plans (the walls "
    "are edge-on); the recall lines carry the points onto the edges' elevations.",
    3: "A vertical edge of the prism whose plan falls inside a face of the pyramid pierces it: the "
    "horizontal of the face through it (∥ the face's base edge in the plan) gives its height.",
    4: "The points joined in order, two where they lie on one wall and one face: the penetration line; "
    "its points read with the scale.",
    5: "The united solids: each edge drawn only outside the other solid, the parts behind dashed.",
}


def _cross(p: Point, q: Point, a: Point, b: Point) -> tuple[float, float] | None:
    """Where the segments pq and ab cross on the sheet, as fractions along each (a look)."""
    try:
        x = g.intersect_lines(Line(p, q), Line(a, b))
    except Parallel:
        return None
    return Line(p, q).param(x) / g.distance(p, q), Line(a, b).param(x) / g.distance(a, b)


def _inside(p: Point, tri: tuple[Point, Point, Point]) -> bool:
    s = [Line(tri[k], tri[(k + 1) % 3]).side(p) for k in range(3)]
    return all(v > 0 for v in s) or all(v < 0 for v in s)


def _sin(a: Line, b: Line) -> float:
    (ax, ay), (bx, by) = a.direction, b.direction
    return abs(ax * by - ay * bx)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the points read off."""
    d = Drafter(pencil)
    s = frame.scale
    k_ = float(values["k"])
    d.datum("k", k_)
    xy = {n: (float(values[n][0]), float(values[n][1])) for n in "ABCDEF"}
    V_ = tuple(float(x) for x in values["V"])
    ys = [p[1] for p in xy.values()] + [V_[1], 0.0]
    frame.draw(d, min(ys) - 10.0, max(ys) + 10.0)
    steps: list[Step] = []

    # -- 1: the given solids ---------------------------------------------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    P: dict[str, Proj] = {"V": frame.place(d, V_, "V")}  # type: ignore[arg-type]
    for n in "ABCDEF":
        P[n] = frame.place(
            d, (xy[n][0], xy[n][1], 0.0), n, source=provenance.point(f"{n}[0]", f"{n}[1]", "0")
        )
    for n in "DEF":  # the prism's top: its height on the recall lines
        recall = frame.recall(d, P[n].plan)
        up = -1.0 if recall.direction[1] > 0 else 1.0
        top = d.lay_off(recall, P[n].elev, GivenValue(k_ / s, "k"), sign=up)
        P[n + "1"] = Proj(P[n].plan, top)
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the pyramid's edges against the prism's walls -------------------------------------------
    pts: dict[Key, Proj] = {}
    for edge in (*LATERAL, *BASE_EDGES):
        a, b = P[edge[0]], P[edge[1]]
        for wall in WALLS:
            c = _cross(a.plan, b.plan, P[wall[0]].plan, P[wall[1]].plan)
            if c is None or not (0 < c[0] < 1 and 0 < c[1] < 1):
                continue
            k1 = d.intersect(d.line_through(a.plan, b.plan), d.line_through(P[wall[0]].plan, P[wall[1]].plan))
            on = frame.ground_elev if edge in BASE_EDGES else d.line_through(a.elev, b.elev)
            k2 = frame.to_elev(d, k1, on, cls=C.CONSTRUCTION)
            pts[(edge, wall)] = Proj(k1, k2)
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the prism's edges against the pyramid's faces -------------------------------------------
    for vert in VERTICALS:
        for face in FACES:
            x, y = face[1], face[2]
            if not _inside(P[vert].plan, (P["V"].plan, P[x].plan, P[y].plan)):
                continue
            base = d.line_through(P[x].plan, P[y].plan)
            level = d.parallel(base, P[vert].plan, C.CONSTRUCTION)
            # of the face's two lateral edges, the one the horizontal crosses at the better angle,
            # and whose elevation the recall line crosses well
            edges = [(P["V"], P[x]), (P["V"], P[y])]
            Vp, Xp = max(edges, key=partial(_score, level))
            n1 = d.intersect(level, d.line_through(Vp.plan, Xp.plan), cls=C.CONSTRUCTION)
            n2 = frame.to_elev(d, n1, d.line_through(Vp.elev, Xp.elev), cls=C.CONSTRUCTION)
            horizontal = d.parallel(frame.ground_elev, n2, C.CONSTRUCTION)
            k2 = d.intersect(horizontal, d.line_through(P[vert].elev, P[vert + "1"].elev), cls=C.CONSTRUCTION)
            pts[(vert, face)] = Proj(P[vert].plan, k2)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the penetration line, its points read ------------------------------------------------------
    order = [key for chain in chains(list(pts)) for key in chain]
    results: dict[str, Any] = {}
    for i, key in enumerate(order):
        name = f"I{i + 1}"
        label = str(i + 1)
        d.mark(pts[key].plan, f"{label}′", C.CONSTRUCTION)
        d.mark(pts[key].elev, f"{label}″", C.CONSTRUCTION)
        results[name] = list(frame.read_xyz(d, name, pts[key], origin))
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the united solids, with visibility -----------------------------------------------------------
    pyramid = Convex.of(frame, [(P["A"], P["B"], P["C"])] + [(P["V"], P[f[1]], P[f[2]]) for f in FACES])
    prism = Convex.of(
        frame,
        [(P["D"], P["E"], P["F"]), (P["D1"], P["E1"], P["F1"])]
        + [(P[w[0]], P[w[1]], P[w[1] + "1"]) for w in WALLS],
    )
    above, on_ground = _body_parts(frame, P, pts, pyramid, prism)
    segs = segments(chains(list(pts)))
    line_parts = [(Part(pts[a], pts[b]), C.RESULT, _common_faces(a, b)) for a, b in segs]
    # the faces that can hide: the pyramid's lateral faces, the prism's walls and its top (the
    # bases lie on the ground, under everything)
    faces: dict[str, tuple[Proj, ...]] = {f: (P["V"], P[f[1]], P[f[2]]) for f in FACES}
    faces |= {w: (P[w[0]], P[w[1]], P[w[1] + "1"], P[w[0] + "1"]) for w in WALLS}
    faces["top"] = (P["D1"], P["E1"], P["F1"])
    # the plan: the edges above the ground and the pyramid's base (its outline); the prism's base
    # lies under its top
    base_plan = [pc for pc in on_ground if pc[1] == "pyramid"]
    plan_parts = [(pc[0], C.GIVEN, _edge_faces(pc[2])) for pc in (*above, *base_plan)]
    draw_by_faces(d, frame, "plan", [*plan_parts, *line_parts], faces)
    # the elevation: the parts on the ground lie on the ground line, seen
    for part, _, _ in on_ground:
        d.segment(part.a.elev, part.b.elev, C.GIVEN)
    elev_parts = [(pc[0], C.GIVEN, _edge_faces(pc[2])) for pc in above]
    draw_by_faces(d, frame, ELEVATION, [*elev_parts, *line_parts], faces)
    steps.append(d.step(5, TEXTS[5]))
    return tuple(steps), results


def _score(level: Line, edge: tuple[Proj, Proj]) -> float:
    """How well the horizontal ``level`` cuts a lateral edge's plan, and the recall line its elevation."""
    plan_line, elev_line = Line(edge[0].plan, edge[1].plan), Line(edge[0].elev, edge[1].elev)
    return _sin(level, plan_line) * abs(elev_line.direction[0])


def _body_parts(
    frame: MongeFrame, P: Mapping[str, Proj], pts: Mapping[Key, Proj], pyramid: Convex, prism: Convex
) -> tuple[list[tuple[Part, str, str]], list[tuple[Part, str, str]]]:
    """The edges of the united body: every edge of each solid cut at the penetration line's points
    on it, the pieces inside the other solid dropped (a look at the sheet). Returns the pieces
    above the ground and those on it, each with the solid and the edge it belongs to."""
    above: list[tuple[Part, str, str]] = []
    on_ground: list[tuple[Part, str, str]] = []
    edges = (
        *((e[0], e[1], e, "pyramid", False) for e in LATERAL),
        *((e[0], e[1], e, "pyramid", True) for e in BASE_EDGES),
        *((v, v + "1", v, "prism", False) for v in VERTICALS),
        *((w[0] + "1", w[1] + "1", w + "1", "prism", False) for w in WALLS),
        *((w[0], w[1], w, "prism", True) for w in WALLS),
    )
    for first, last, edge, solid, ground in edges:
        other = prism if solid == "pyramid" else pyramid
        start, end = P[first], P[last]
        cuts = sorted(
            (
                pt
                for key, pt in pts.items()
                # a pyramid's edge is cut where it pierces; a prism's base edge where a base edge crosses it
                if key[0] == edge or (ground and key[0] in BASE_EDGES and key[1] == edge)
            ),
            key=lambda pt: _along(start, end, pt),
        )
        ends = [start, *cuts, end]
        for u, w in pairwise(ends):
            if other.contains(_lifted(frame, _mid(u, w), other.size if ground else 0.0)):
                continue  # inside the other solid: no edge of the united body
            (on_ground if ground else above).append((Part(u, w), solid, edge))
    return above, on_ground


def _edge_faces(edge: str) -> frozenset[str]:
    """The faces an edge lies in (of those that can hide): a lateral edge VX in the two lateral
    faces through X, a base edge XY in VXY, a vertical edge X in the two walls through X, a top
    edge XY1 in the wall XY and the top, a bottom edge XY in the wall XY."""
    if edge in LATERAL:
        return frozenset(f for f in FACES if edge[1] in f)
    if edge in BASE_EDGES:
        return frozenset(f for f in FACES if edge[0] in f and edge[1] in f)
    if edge in VERTICALS:
        return frozenset(w for w in WALLS if edge in w)
    if edge.endswith("1"):
        return frozenset((edge[:2], "top"))
    return frozenset((edge,))


def _common_faces(a: Key, b: Key) -> frozenset[str]:
    """The lateral face and the wall a part of the penetration line lies in: those of both ends."""
    fa, wa = faces_of(a)
    fb, wb = faces_of(b)
    return (fa & fb) | (wa & wb)


def _along(a: Proj, b: Proj, p: Proj) -> float:
    """p's place along ab (in whichever view shows ab longer): for sorting points on an edge."""
    pa, pb, pp = (
        (a.plan, b.plan, p.plan)
        if g.distance(a.plan, b.plan) > g.distance(a.elev, b.elev)
        else (a.elev, b.elev, p.elev)
    )
    return Line(pa, pb).param(pp)


def _mid(a: Proj, b: Proj) -> Proj:
    m = lambda p, q: Point((p.x + q.x) / 2, (p.y + q.y) / 2, p.view)  # noqa: E731
    return Proj(m(a.plan, b.plan), m(a.elev, b.elev))


def _lifted(frame: MongeFrame, p: Proj, size: float) -> tuple[float, float, float]:
    """A point's sheet position, raised a little off the ground for a part that lies on it (so
    that its being under the other solid's base counts as inside)."""
    x, y, z = sheet_xyz(frame, p)
    return (x, y, z + 1e-4 * size)


__all__ = ["draft"]
