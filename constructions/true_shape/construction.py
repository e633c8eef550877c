"""Construction ``true-shape``: the true shape of a triangle ABC by rabatment of its plane about
one of its horizontals, and its sides, angles and area read on it.

Monge, *Géométrie descriptive* (1799): a plane revolved about one of its horizontal lines into
the horizontal plane through that line shows in true shape in the plan.

1. the triangle by its plan and elevation;
2. the horizontal h of the plane through the vertex M of middle height: in the elevation the
   parallel to the ground line through M″ meets the opposite side in 1″; its recall line gives
   1′ on the side's plan; h′ = M′1′ is the hinge;
3. each other vertex P is revolved about h′: on the perpendicular from P′ to h′, at the
   hypotenuse of the right triangle whose legs are P′'s distance from h′ and P's height above h
   (taken from the elevation with the divider) — :func:`drafting.dg.monge.rabat`; M stays put;
4. the sides of (A)(B)(C) read with the scale;
5. its angles read with the protractor; the height from (C) onto (A)(B) read with the scale,
   and the area as ½·c·h_c — the product of two readings (no reading of an area exists).

A plane seen much smaller in the plan than in the elevation (one near a vertical plane) is
revolved about a frontal line into the frontal plane instead: the same steps with the views
exchanged (f″ the hinge, depths taken from the plan). A plane parallel to H or V shows in true
shape already. This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from drafting.core import geometry as g
from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, rabat
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

TEXTS = {
    1: "The triangle ABC is given by its plan and its elevation.",
    2: "The horizontal h of the plane through the vertex of middle height: the parallel to the ground "
    "line through its elevation meets the opposite side in 1″; the recall line gives 1′; h′ is the hinge.",
    3: "The plane revolved about h′ into the horizontal plane: each vertex on the perpendicular to h′ at "
    "its true distance from h (the right triangle with its height above h, from the elevation).",
    4: "The sides of the true shape (A)(B)(C) read with the scale.",
    5: "Its angles read with the protractor; the height from (C) onto (A)(B) read with the scale, and the "
    "area as half the product of c and that height.",
}

#: steps 2 and 3 about a frontal line (a plane near a vertical one), into the frontal plane
FRONTAL = {
    2: "The frontal f of the plane through the vertex of middle depth: the parallel to the ground line "
    "through its plan meets the opposite side in 1′; the recall line gives 1″; f″ is the hinge.",
    3: "The plane revolved about f″ into the frontal plane: each vertex on the perpendicular to f″ at "
    "its true distance from f (the right triangle with its depth in front of f, from the plan).",
}
#: steps 2 and 3 for a plane parallel to H or V
LEVEL = {
    2: "The plane of ABC is parallel to a projection plane: no hinge is needed.",
    3: "The projection on that plane is the true shape (A)(B)(C).",
}

#: the labels of the level line and the hinge: about a horizontal, about a frontal
NAMES = {PLAN: ("h″", "h′"), ELEVATION: ("f′", "f″")}


def _area(pts: Sequence[Point]) -> float:
    """Twice the area of a triangle as seen on the sheet (0 for a triangle seen edge-on)."""
    a, b, c = pts
    return abs(Line(a, b).side(c)) * g.distance(a, b) if g.distance(a, b) > 0 else 0.0


def _interior_angle(d: Drafter, name: str, v: Point, p: Point, q: Point) -> float:
    """The angle at v between vp and vq (0°–180°), the protractor laid from the ray that makes
    the reading positive."""
    sweep = (g.heading(v, q) - g.heading(v, p) + 180.0) % 360.0 - 180.0
    return d.read_angle(name, v, p, q) if sweep >= 0 else d.read_angle(name, v, q, p)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, float]]:
    """The construction protocol's ``draft``: the five steps and the readings."""
    d = Drafter(pencil)
    s = frame.scale
    pts = {k: tuple(map(float, values[k])) for k in "ABC"}
    ys = [p[1] for p in pts.values()]
    frame.draw(d, min(ys) - 15.0, max(ys) + 15.0)
    steps: list[Step] = []

    # -- 1: the given triangle ----------------------------------------------------------------------
    V = {k: frame.place(d, pts[k], k) for k in "ABC"}  # type: ignore[arg-type]
    for P, Q in ((V["A"], V["B"]), (V["B"], V["C"]), (V["C"], V["A"])):
        for p, q in ((P.plan, Q.plan), (P.elev, Q.elev)):
            if p != q:
                d.segment(p, q, C.GIVEN)
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the hinge: the level line through the vertex of middle height --------------------------
    # about a horizontal (the plan is the working view), unless the plan shows the triangle much
    # smaller than the elevation (a plane near a vertical one): then about a frontal
    plan_area, elev_area = _area([P.plan for P in V.values()]), _area([P.elev for P in V.values()])
    work = PLAN if plan_area >= 0.25 * elev_area else ELEVATION
    other = ELEVATION if work == PLAN else PLAN

    def w(P: Proj) -> Point:
        return P.plan if work == PLAN else P.elev

    def o(P: Proj) -> Point:
        return P.elev if work == PLAN else P.plan

    ground = frame.ground(other)
    heights = {k: ground.side(o(P)) for k, P in V.items()}  # as seen: which is higher, deeper
    order = sorted("ABC", key=lambda k: heights[k])
    lo, mid, hi = order
    size = g._scale(*(o(P) for P in V.values()))
    level_plane = abs(heights[hi] - heights[lo]) <= g.TOL * size
    rab: dict[str, Point] = {}
    texts = LEVEL if level_plane else (TEXTS if work == PLAN else FRONTAL)
    if level_plane:  # parallel to the working projection plane: the true shape is drawn already
        steps.append(d.step(2, texts[2]))
        for k in "ABC":
            rab[k] = d.mark(w(V[k]), f"({k})", C.RESULT)
        steps.append(d.step(3, texts[3]))
    else:
        M = V[mid]
        level = d.parallel(ground, o(M), C.CONSTRUCTION, NAMES[work][0])
        one_o = d.intersect(level, Line(o(V[lo]), o(V[hi])), label=f"1{_prime(other)}", cls=C.CONSTRUCTION)
        d.extend(level, one_o)
        one_w = d.intersect(
            frame.recall(d, one_o), Line(w(V[lo]), w(V[hi])), label=f"1{_prime(work)}", cls=C.CONSTRUCTION
        )
        hinge = d.ruler(w(M), one_w, C.AXIS, NAMES[work][1])
        steps.append(d.step(2, texts[2]))

        # -- 3: the rabatment ------------------------------------------------------------------------
        rab[mid] = d.mark(w(M), f"({mid})", C.RESULT)
        for k in (lo, hi):
            P = V[k]
            if abs(heights[k] - heights[mid]) <= g.TOL * size:  # on the hinge itself: it stays put
                rab[k] = d.mark(w(P), f"({k})", C.RESULT)
                continue
            # its height above the level line, taken with the divider
            rab[k] = rabat(d, hinge, w(P), d.offset(o(P), level), f"({k})", C.RESULT)
        steps.append(d.step(3, texts[3]))

    # -- 4: the sides ------------------------------------------------------------------------------
    A, B, C_ = rab["A"], rab["B"], rab["C"]
    for p, q in ((A, B), (B, C_), (C_, A)):
        d.segment(p, q, C.RESULT)
    a = d.read_length("a", B, C_, s)
    b = d.read_length("b", C_, A, s)
    c = d.read_length("c", A, B, s)
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the angles and the area --------------------------------------------------------------------
    angle_a = _interior_angle(d, "A_deg", A, B, C_)
    angle_b = _interior_angle(d, "B_deg", B, C_, A)
    angle_c = _interior_angle(d, "C_deg", C_, A, B)
    F = d.foot(C_, Line(A, B), label="F")
    h_c = d.read_length("h_c", C_, F, s)
    steps.append(d.step(5, TEXTS[5]))
    # the area is the product of two readings, ½·c·h_c: computed from what was read, not measured
    return tuple(steps), {
        "a": a,
        "b": b,
        "c": c,
        "A_deg": angle_a,
        "B_deg": angle_b,
        "C_deg": angle_c,
        "h_c": h_c,
        "area": 0.5 * c * h_c,
    }


def _prime(view: str) -> str:
    return "′" if view == PLAN else "″"
