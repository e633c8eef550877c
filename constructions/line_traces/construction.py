"""Construction ``line-traces``: the traces of a line on the two projection planes, and the
quadrants it passes through.

Monge, *Géométrie descriptive* (1799): a line meets the horizontal plane H in its horizontal
trace H, whose elevation H″ lies on the ground line, and the vertical plane V in its vertical
trace V, whose plan V′ lies on the ground line:

1. the line by two of its points A and B, in plan and elevation;
2. the ruler laid along A″B″ meets the ground line in H″, whose recall line meets A′B′ in H′;
   along A′B′ it meets the ground line in V′, whose recall line meets A″B″ in V″;
3. the traces cut the line into parts in different quadrants (I: in front of V and above H, II:
   behind V and above H, III: behind and below, IV: in front and below). A point of each part
   (chosen freely beyond the traces; between them a given point, or one chosen freely) shows
   where the part lies, as seen on the sheet: its plan in front of or behind the ground line,
   its elevation above or below it (a side, not a measure: nothing is read). The part in the
   first quadrant is drawn continuous, the others dashed, as textbooks do; the line is drawn
   only here, in its parts (a thin line drawn first would show through the dashes);
4. the traces' coordinates read with the scale.

This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import pairwise
from typing import Any

from constructions.line_traces.params import QUADRANTS
from drafting.core import geometry as g
from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

#: how far (model units) the line is drawn beyond its outermost point or trace
REACH = 15.0

TEXTS = {
    1: "The line is given by two of its points, A and B, in plan and elevation.",
    2: "Traces: the ruler along A″B″ meets the ground line in H″, whose recall line meets A′B′ in H′ "
    "(horizontal trace H); along A′B′ it meets the ground line in V′, whose recall line meets A″B″ in V″ "
    "(vertical trace V).",
    3: "The traces divide the line into parts in different quadrants; a point of each part shows, in "
    "the plan, whether it lies in front of V or behind it and, in the elevation, above H or below it. "
    "The part in the first quadrant is seen (continuous), the others are dashed.",
    4: "The coordinates of H and V read with the scale.",
}


def _extend_ground(d: Drafter, frame: MongeFrame, span: list[float], x: float) -> None:
    """Draw the ground line(s) on to sheet x (and 10 mm beyond) where not drawn yet; how far a
    ground line is drawn is free (its ends are any points of it)."""
    lo, hi = span
    if x - 10.0 < lo:
        a, b = x - 10.0, lo
        span[0] = a
    elif x + 10.0 > hi:
        a, b = hi, x + 10.0
        span[1] = b
    else:
        return
    for view in (ELEVATION, PLAN) if frame.y_plan != frame.y_elev else (ELEVATION,):
        ground = frame.ground(view)
        y = ground.p.y
        d.segment(d.free(Point(a, y, view), on=ground), d.free(Point(b, y, view), on=ground), C.REFERENCE)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps, the traces read off and the
    quadrants the line passes through (in order from A's side to B's)."""
    d = Drafter(pencil)
    s = frame.scale
    A_, B_ = tuple(map(float, values["A"])), tuple(map(float, values["B"]))
    y_lo, y_hi = min(A_[1], B_[1], 0.0) - 10.0, max(A_[1], B_[1], 0.0) + 10.0
    frame.draw(d, y_lo, y_hi)
    span = [frame.x0 + y_lo / s, frame.x0 + y_hi / s]
    steps: list[Step] = []

    # -- 1: the given points ------------------------------------------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    A = frame.place(d, A_, "A")  # type: ignore[arg-type]
    B = frame.place(d, B_, "B")  # type: ignore[arg-type]
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the traces ----------------------------------------------------------------------------
    # the ruler laid along A′B′ and A″B″: the line is drawn in step 3, in its parts
    l1, l2 = Line(A.plan, B.plan), Line(A.elev, B.elev)
    H2 = d.intersect(l2, frame.ground_elev, label="H″", cls=C.RESULT)
    H1 = frame.to_plan(d, H2, l1, label="H′", cls=C.RESULT)
    V1 = d.intersect(l1, frame.ground_plan, label="V′", cls=C.RESULT)
    V2 = frame.to_elev(d, V1, l2, label="V″", cls=C.RESULT)
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the parts of the line and their quadrants ---------------------------------------------
    sign = 1.0 if l1.param(B.plan) > l1.param(A.plan) else -1.0  # from A′'s side to B′'s
    named = sorted(
        ((A.plan, A), (B.plan, B), (H1, Proj(H1, H2)), (V1, Proj(V1, V2))),
        key=lambda c: sign * l1.param(c[0]),
    )
    first, last = named[0][1], named[-1][1]
    traces = sorted((Proj(H1, H2), Proj(V1, V2)), key=lambda P: sign * l1.param(P.plan))
    one = g.distance(H1, V1) <= g.TOL * g._scale(H1, V1)  # the line meets the ground line: H = V
    parts: dict[str, list[Point]] = {}
    probes: dict[str, list[Point]] = {}
    for view, line, pick in ((PLAN, l1, lambda P: P.plan), (ELEVATION, l2, lambda P: P.elev)):
        # which way along this view's line runs from the first point to the last
        t_sign = 1.0 if line.param(pick(last)) > line.param(pick(first)) else -1.0
        # a point of each outer part, chosen freely beyond the outermost point or trace
        E1 = d.lay_off(line, pick(first), -t_sign * REACH / s, free=True)
        E2 = d.lay_off(line, pick(last), t_sign * REACH / s, free=True)
        _extend_ground(d, frame, span, E1.x)
        _extend_ground(d, frame, span, E2.x)
        T = [pick(P) for P in traces]
        if one:
            parts[view], probes[view] = [E1, T[0], E2], [E1, E2]
            continue
        t0, t1 = sorted(line.param(p) for p in T)
        between = [pick(P) for P in (A, B) if t0 < line.param(pick(P)) < t1]
        if between:  # a given point of the part between the traces
            mid = between[0]
        else:  # a point of it chosen freely, about halfway
            toward = 1.0 if line.param(T[1]) > line.param(T[0]) else -1.0
            mid = d.lay_off(line, T[0], toward * 0.5 * g.distance(T[0], T[1]), free=True)
        parts[view], probes[view] = [E1, *T, E2], [E1, mid, E2]
    # which side of the ground line a part lies on is seen, not measured: nothing is read (the
    # points looked at are free, and a reading of them would depend on where they were taken)
    quadrants = []
    for p1, p2 in zip(probes[PLAN], probes[ELEVATION], strict=True):
        in_front = frame.ground_plan.side(p1) > 0  # the plan below the ground line: X > 0
        above = frame.ground_elev.side(p2) > 0  # the elevation above it: Z > 0
        quadrants.append(QUADRANTS[(1 if in_front else -1, 1 if above else -1)])
    for view in (PLAN, ELEVATION):
        for (p, q), quadrant in zip(pairwise(parts[view]), quadrants, strict=True):
            d.segment(p, q, C.GIVEN if quadrant == "I" else C.HIDDEN, quadrant if view == ELEVATION else None)
    d.note("quadrants, from A's side to B's: " + ", ".join(quadrants))
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the traces' coordinates -----------------------------------------------------------------
    H = frame.read_xyz(d, "H", Proj(H1, H2), origin)
    V = frame.read_xyz(d, "V", Proj(V1, V2), origin)
    steps.append(d.step(4, TEXTS[4]))
    return tuple(steps), {"H": list(H), "V": list(V), "quadrants": quadrants}
