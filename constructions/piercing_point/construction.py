"""Construction ``piercing-point``: where a line DE pierces the plane of a triangle ABC, and
which parts of DE the triangle hides.

Monge, *Géométrie descriptive* (1799), and every textbook since:

1. the triangle ABC by its projections, the line DE by two of its points;
2. the vertical projecting plane through DE, edge-on in the plan along D′E′, cuts the triangle's
   edges in 1 and 2: 1′, 2′ where D′E′ crosses the edges' plans, 1″, 2″ on the edges'
   elevations by the recall lines; 1″2″ meets D″E″ in I″, and the recall line of I″ meets D′E′
   in I′ (:func:`drafting.dg.visibility.pierce`);
3. I's coordinates read with the scale;
4. visibility in the plan: where D′E′ crosses an edge's plan, the recall line shows in the
   elevation which of the two is higher; the higher is seen from above. DE changes sides of the
   plane at I, so one test on each side of I decides; the hidden parts are dashed;
5. visibility in the elevation: the same with the crossings of D″E″ and the plan (the one
   farther in front is seen).

The line DE is drawn only in steps 4 and 5, in its seen and hidden parts (a thin line drawn
first would show through the dashes). This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from drafting.core import geometry as g
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, View
from drafting.dg.visibility import draw_portions, pierce, portions, seen_in
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

TEXTS = {
    1: "The triangle ABC is given by its projections, the line DE by two of its points D and E.",
    2: "The vertical plane through DE, edge-on along D′E′, cuts the edges of ABC in 1 and 2 (1′, 2′ on "
    "D′E′; 1″, 2″ on the edges' elevations by recall lines). 1″2″ meets D″E″ in I″; the recall line "
    "of I″ gives I′ on D′E′.",
    3: "The coordinates of the piercing point I read with the scale.",
    4: "Visibility in the plan: where D′E′ crosses an edge, the recall line shows in the elevation which "
    "is higher; DE changes sides of the plane at I. The parts under the triangle are dashed.",
    5: "Visibility in the elevation: where D″E″ crosses an edge, the recall line shows in the plan which "
    "is in front. The parts behind the triangle are dashed.",
}


def triangle(d: Drafter, pts: Sequence[Proj], cls: LineClass = C.GIVEN) -> None:
    """Draw a triangle's edges in both views, exactly between the vertices."""
    for k in range(3):
        P, Q = pts[k], pts[(k + 1) % 3]
        for p, q in ((P.plan, Q.plan), (P.elev, Q.elev)):
            if p != q:
                d.segment(p, q, cls)


def line_seen(
    d: Drafter,
    view: View,
    D: Proj,
    E: Proj,
    face: Sequence[Proj],
    I: Proj | None,
    label: str | None = None,
    *,
    produce: bool = True,
) -> None:
    """Draw segment DE in ``view`` in its parts seen and hidden by the face; where the piercing
    point I lies beyond D or E, the line is produced to it thin (with ``produce``). A segment
    seen as a point (DE perpendicular to the view) is marked."""
    Ds, Es = seen_in(view, D), seen_in(view, E)
    if g.distance(Ds.seen, Es.seen) <= g.TOL * g._scale(Ds.seen, Es.seen):
        d.mark(Ds.seen, label, C.GIVEN)
        return
    at = None if I is None else seen_in(view, I).seen
    parts = portions(d, view, Ds, Es, [seen_in(view, P) for P in face], at)
    draw_portions(d, parts, C.GIVEN, C.HIDDEN, label)
    if at is not None and produce:
        line = g.Line(Ds.seen, Es.seen)
        t = line.param(at)
        if t < 0:
            d.segment(at, Ds.seen, C.CONSTRUCTION)
        elif t > line.param(Es.seen):
            d.segment(Es.seen, at, C.CONSTRUCTION)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the piercing point read off."""
    d = Drafter(pencil)
    pts = {k: tuple(map(float, values[k])) for k in "ABCDE"}
    ys = [p[1] for p in pts.values()] + [0.0]
    frame.draw(d, min(ys) - 10.0, max(ys) + 10.0)
    steps: list[Step] = []

    # -- 1: the given data -------------------------------------------------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE)  # the mark of Y = 0
    A, B, C_, D, E = (frame.place(d, pts[k], k) for k in "ABCDE")  # type: ignore[arg-type]
    face = (A, B, C_)
    triangle(d, face)
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the piercing point by the vertical projecting plane ---------------------------------------
    # the vertical projecting plane, as the textbook does (the plane perpendicular to V for a
    # line perpendicular to V, whose plan is then a profile line)
    via = ELEVATION if D.elev == E.elev else PLAN
    I = pierce(d, frame, D, E, face, label="I", via=via)
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: its coordinates ---------------------------------------------------------------------------
    X, Y, Z = frame.read_xyz(d, "I", I, origin)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4, 5: visibility -------------------------------------------------------------------------------
    line_seen(d, frame.plan, D, E, face, I)
    steps.append(d.step(4, TEXTS[4]))
    line_seen(d, frame.elevation, D, E, face, I)
    steps.append(d.step(5, TEXTS[5]))
    return tuple(steps), {"I": [X, Y, Z]}


__all__ = ["draft", "line_seen", "triangle"]
