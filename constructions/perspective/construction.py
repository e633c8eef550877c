"""Construction ``perspective``: the perspective of a box from its plan and elevation, by visual
rays through the station point S onto a frontal picture plane π (X = p), with the principal
point, the horizon and the vanishing points of the box's horizontal edges.

The textbook's plan method (the "common method"):

1. the box ABCD·A₁B₁C₁D₁ on the ground by its plan (A′B′ given, A′D′ and B′C′ of the width w at
   right angles with the set square, on the side away from S′) and its elevation (the height h
   laid off on the recall lines); the station point S; π, edge-on in the plan as its trace t,
   parallel to the ground line at the depth p;
2. the principal point: S's perpendicular to π, in the plan along the recall line of S′, meets t
   in h′; the horizon is the level of the eye (the horizontal through S″). The picture itself is
   drawn as a frontal view below the plan: its ground line g (π ∩ H) parallel to the ground line,
   each point of π on the recall line of its plan, at its height above g (taken with the divider
   from the elevation). H on it, the horizon h through H;
3. the vanishing points of the edge directions AB and AD: the parallels through S′ to A′B′ and
   A′D′ meet t; recalled to the horizon: V₁, V₂ (the vertical edges are parallel to π: no
   vanishing point);
4. each corner P's image: the visual ray's plan S′P′ meets t in p′, its recall line meets the
   ray's elevation S″P″ in p″; p′ and p″ give p in the picture; its coordinates read with the
   scale about H (x along the horizon, y above it);
5. the perspective drawn: the edges between the images, those behind the box dashed (a face is
   seen when S lies on its outer side, decided on the plan and the elevation), and the
   horizontal edges produced thin to their vanishing points.

Every result is read on the sheet with the scale. This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, View, project
from drafting.dg.perspective import image_of
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: the gap (sheet mm) between S′ and the top of the picture drawn below the plan
PICTURE_GAP_MM = 12.0
PICTURE = "perspective"

BASE = ("A", "B", "C", "D")
#: the edges: the base, the top, the verticals; each with the two faces it bounds
#: (faces: the walls AB, BC, CD, DA, then "top" and "bottom")
EDGES: tuple[tuple[str, str, tuple[str, str]], ...] = (
    *((BASE[k], BASE[(k + 1) % 4], (BASE[k] + BASE[(k + 1) % 4], "bottom")) for k in range(4)),
    *((BASE[k] + "1", BASE[(k + 1) % 4] + "1", (BASE[k] + BASE[(k + 1) % 4], "top")) for k in range(4)),
    *((BASE[k], BASE[k] + "1", (BASE[k - 1] + BASE[k], BASE[k] + BASE[(k + 1) % 4])) for k in range(4)),
)
#: the edges along AB (to V₁) and along AD (to V₂)
TO_V1 = (("A", "B"), ("D", "C"), ("A1", "B1"), ("D1", "C1"))
TO_V2 = (("A", "D"), ("B", "C"), ("A1", "D1"), ("B1", "C1"))


def sub1(name: str) -> str:
    """``A1`` → ``A₁``."""
    return name[0] + ("₁" if name.endswith("1") else "")


TEXTS = {
    1: "The box ABCD·A₁B₁C₁D₁ on the ground by plan and elevation (A′D′, B′C′ ⊥ A′B′ of the width w, "
    "the height h on the recall lines); the station point S; the picture plane π, frontal, edge-on "
    "in the plan as its trace t.",
    2: "The principal point: the recall line of S′ meets t in h′. The picture is drawn below the plan "
    "on its ground line g; H at the eye's height, the horizon h through it.",
    3: "The vanishing points: the parallels to A′B′ and A′D′ through S′ meet t; recalled to the horizon "
    "they give V₁ and V₂.",
    4: "Each corner P: the visual ray S′P′ meets t in p′; the recall line of p′ meets S″P″ in p″. p′ and "
    "p″ give its image p; its coordinates read about H.",
    5: "The perspective: the edges between the images, those the box hides dashed; the horizontal edges "
    "run to V₁ and V₂.",
}


def _toward(line: Line, start: Point, target: Point) -> float:
    """+1 if ``target`` lies on the side of ``start`` that ``line`` runs towards (q's side), else −1:
    the draughtsman's look at which way to lay off."""
    return 1.0 if line.param(target) >= line.param(start) else -1.0


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the images' coordinates read."""
    d = Drafter(pencil)
    s = frame.scale
    (xa, ya), (xb, yb) = (tuple(map(float, values[k])) for k in ("A", "B"))
    S_ = tuple(map(float, values["S"]))
    w, h, p = (float(values[k]) for k in ("w", "h", "p"))
    for name, value in (("w", w), ("h", h), ("p", p)):
        d.datum(name, value)
    frame.draw(d, min(0.0, ya, yb, S_[1]) - 15.0, max(ya, yb, S_[1]) + 15.0)
    steps: list[Step] = []

    # -- 1: the given box, the station point, the picture plane ----------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    A = frame.place(d, (xa, ya, 0.0), "A", source=provenance.point("A[0]", "A[1]", "0"))
    B = frame.place(d, (xb, yb, 0.0), "B", source=provenance.point("B[0]", "B[1]", "0"))
    S = frame.place(d, S_, "S")  # type: ignore[arg-type]
    ab = d.ruler(A.plan, B.plan, C.GIVEN)
    plan: dict[str, Point] = {"A": A.plan, "B": B.plan}
    for name, at in (("D", A.plan), ("C", B.plan)):
        perp = d.perpendicular(ab, at, C.CONSTRUCTION, draw=False)
        probe = perp.at(perp.param(at) + 1.0)
        away = -1.0 if ab.side(probe) * ab.side(S.plan) > 0 else 1.0  # on the side away from S′
        plan[name] = d.lay_off(perp, at, GivenValue(w / s, "w"), f"{name}′", C.GIVEN, sign=away)
    for i in range(4):
        d.segment(plan[BASE[i]], plan[BASE[(i + 1) % 4]], C.GIVEN)
    elev: dict[str, Point] = {"A": A.elev, "B": B.elev}
    for k in ("C", "D"):
        elev[k] = frame.to_elev(d, plan[k], frame.ground_elev)
    for k in BASE:
        recall = frame.recall(d, plan[k])
        up = -1.0 if recall.direction[1] > 0 else 1.0
        elev[k + "1"] = d.lay_off(recall, elev[k], GivenValue(h / s, "h"), sign=up)
    _box_elevation(d, plan, elev)
    # π: its trace t in the plan, parallel to the ground line at the depth p
    recall0 = frame.recall(d, origin)
    o1 = d.intersect(recall0, frame.ground_plan)
    down = 1.0 if recall0.direction[1] > 0 else -1.0
    t0 = d.lay_off(recall0, o1, GivenValue(p / s, "p"), sign=down)
    t = d.parallel(frame.ground_plan, t0, C.GIVEN, "t")
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the principal point, the horizon, the picture's view ----------------------------------
    h1 = frame.to_plan(d, S.elev, t, label="h′", cls=C.CONSTRUCTION)
    horizon_e = d.parallel(frame.ground_elev, S.elev, C.CONSTRUCTION, "h″")
    # g anywhere below S′: low enough that the picture (no higher than the eye or the box)
    # stays clear of the plan
    f0 = d.free(S.plan.moved(0.0, PICTURE_GAP_MM + max(S_[2], h) / s))
    g_plan = d.line_through(f0, f0.moved(10.0, 0.0), C.REFERENCE, "g", parallel_to=frame.ground_plan)
    g_pic = Line(g_plan.p.in_view(PICTURE), g_plan.q.in_view(PICTURE))
    # a frontal view: seen from the front like the elevation, heights up (to the left of g)
    pic = View(PICTURE, g_pic, PLAN, g_plan, s)
    H = project(d, pic, frame.plan, h1, S.elev, "H", C.RESULT)
    horizon = d.parallel(g_pic, H, C.CONSTRUCTION, "h")
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the vanishing points ---------------------------------------------------------------------
    V: dict[str, Point] = {}
    for name, edge in (("V1", ab), ("V2", d.line_through(plan["A"], plan["D"]))):
        par = d.parallel(edge, S.plan, C.CONSTRUCTION)
        v1 = d.intersect(par, t, cls=C.CONSTRUCTION)
        v2 = frame.to_elev(d, v1, horizon_e)
        V[name] = project(
            d, pic, frame.plan, v1, v2, sub1(name[0]) + ("₁" if name == "V1" else "₂"), C.RESULT
        )
        d.read_along(f"{name}.x", H, V[name], horizon, s)
        d.extend(horizon, V[name])
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the images of the corners ------------------------------------------------------------------
    img: dict[str, Point] = {}
    for k in BASE:
        for name in (k, k + "1"):
            q = image_of(d, frame, S, Proj(plan[k], elev[name]), t)
            img[name] = project(d, pic, frame.plan, q.plan, q.elev, sub1(name).lower(), C.RESULT)
            d.read_along(f"{name.lower()}.x", H, img[name], horizon, s)
            d.read_offset(f"{name.lower()}.y", img[name], horizon, s)
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the perspective with its visibility -------------------------------------------------------
    seen = _faces_seen(plan, elev, S)
    for a, b, faces in EDGES:
        hidden = not (seen[faces[0]] or seen[faces[1]])
        d.segment(img[a], img[b], C.HIDDEN if hidden else C.RESULT)
    for name, pairs in (("V1", TO_V1), ("V2", TO_V2)):
        for a, b in pairs:
            # from the end nearer the vanishing point on to it (the edge itself is drawn above)
            near = min((img[a], img[b]), key=lambda q: _dist(q, V[name]))
            d.segment(near, V[name], C.AUXILIARY)
    steps.append(d.step(5, TEXTS[5]))

    read = readings(d.steps)
    keys = [f"{n.lower()}.{c}" for n in (*BASE, *(k + "1" for k in BASE)) for c in "xy"] + ["V1.x", "V2.x"]
    return tuple(steps), {k: read[k].value for k in keys}


def _dist(a: Point, b: Point) -> float:
    return ((a.x - b.x) ** 2 + (a.y - b.y) ** 2) ** 0.5


def _box_elevation(d: Drafter, plan: Mapping[str, Point], elev: Mapping[str, Point]) -> None:
    """The box in the elevation, seen from the front (+X): the base and the top edge-on as lines,
    the vertical edges; the one at the corner nearest the ground line in the plan (farthest back),
    when both its neighbours lie in front of it, is hidden."""
    for k in range(4):
        a, b = BASE[k], BASE[(k + 1) % 4]
        d.segment(elev[a], elev[b], C.GIVEN)
        d.segment(elev[a + "1"], elev[b + "1"], C.GIVEN)
    for k in range(4):
        here, before, after = plan[BASE[k]], plan[BASE[k - 1]], plan[BASE[(k + 1) % 4]]
        behind = here.y < before.y and here.y < after.y  # X runs down the plan
        outline = (
            min(plan.values(), key=lambda q: q.x) is here or max(plan.values(), key=lambda q: q.x) is here
        )
        d.segment(elev[BASE[k]], elev[BASE[k] + "1"], C.HIDDEN if behind and not outline else C.GIVEN)


def _faces_seen(plan: Mapping[str, Point], elev: Mapping[str, Point], S: Proj) -> dict[str, bool]:
    """Which faces S sees: a wall when S′ lies on the side of its plan away from the box; the top
    when S″ lies above the top's elevation, the bottom when below the ground (a look at the sheet)."""
    seen: dict[str, bool] = {}
    for k in range(4):
        a, b, other = BASE[k], BASE[(k + 1) % 4], BASE[(k + 2) % 4]
        wall = Line(plan[a], plan[b])
        seen[a + b] = wall.side(S.plan) * wall.side(plan[other]) < 0
    seen["top"] = S.elev.y < elev["A1"].y
    seen["bottom"] = S.elev.y > elev["A"].y
    return seen


__all__ = ["EDGES", "draft"]
