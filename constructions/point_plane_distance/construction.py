"""``point-plane-distance``: the perpendicular from a point P to the plane ABC, its foot F and
the true distance |PF|, in five steps.

The textbook construction (Monge, *Géométrie descriptive*, 1799, § 27; any course since): a line
is perpendicular to a plane when its plan is perpendicular to the plan of the plane's horizontals
and its elevation to the elevation of its frontals. So:

1. the plane by the triangle ABC and the point P, in plan and elevation;
2. a horizontal h of the plane (h″ parallel to the ground line);
3. a frontal f of the plane (f′ parallel to the ground line);
4. the perpendicular n from P, n′ ⊥ h′ through P′ and n″ ⊥ f″ through P″, and its foot F, where
   n pierces the plane, by a projecting plane through n (points 1, 2);
5. PF drawn (hidden where the plane covers it) and its true length by the right triangle on P′F′.

Labels: A′, A″ …, h′, h″, f′, f″, n′, n″, 1′, 1″, 2′, 2″, F′, F″, [PF] (the true length).
Only A, B, C, P are placed by number; the results are read with the scale.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from constructions.point_line_distance.construction import distance_and_foot
from drafting.core.vec3 import vec3
from drafting.dg.monge import PLAN, MongeFrame, place_given
from drafting.dg.surfaces import true_length
from drafting.dg.views import (
    SpaceLine,
    draw_beyond,
    frontal,
    horizontal,
    join,
    pierce,
    segment_past,
    set_square,
)
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

TEXTS = {
    1: "Given: the plane by the triangle ABC and the point P, in plan and elevation.",
    2: "A horizontal h of the plane: h″ parallel to the ground line through the vertex of middle height, h′ by recall.",
    3: "A frontal f of the plane: f′ parallel to the ground line through the vertex of middle depth, f″ by recall.",
    4: "The perpendicular n from P to the plane, n′ ⊥ h′ through P′ and n″ ⊥ f″ through P″; its foot F "
    "where n pierces the plane, by the projecting plane through n: the points 1, 2 and the cut 1–2.",
    5: "PF drawn, hidden where the plane covers it; its true length [PF] by the right triangle on P′F′; "
    "the distance and F read with the scale.",
}


def steps(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft the five steps on ``frame``; yields each :class:`Step` as it is closed."""
    d = Drafter(pencil)

    # -- step 1: the given plane and point --------------------------------------------------------
    origin, given = place_given(d, frame, {k: vec3(values[k]) for k in "ABCP"})
    A, B, C_, P = given.values()
    for U, W in ((A, B), (B, C_), (C_, A)):
        d.segment(U.plan, W.plan, C.GIVEN)
        d.segment(U.elev, W.elev, C.GIVEN)
    sides = [join(d, U, W) for U, W in ((A, B), (B, C_), (C_, A))]
    yield d.step(1, TEXTS[1])

    # -- step 2: a horizontal h ---------------------------------------------------------------------
    h = horizontal(d, frame, A, B, C_, label="h")
    yield d.step(2, TEXTS[2])

    # -- step 3: a frontal f -------------------------------------------------------------------------
    f = frontal(d, frame, A, B, C_, label="f")
    yield d.step(3, TEXTS[3])

    # -- step 4: the perpendicular n and its foot F -------------------------------------------------------
    # n is drawn once its foot is known: beyond F as the trace of the projecting plane (here),
    # from P to F with its visibility (step 5)
    n1 = set_square(d, h.line.plan, P.plan, "n′")
    n2 = set_square(d, f.line.elev, P.elev, "n″")
    cut = pierce(d, frame, SpaceLine(n1, n2), [*sides, h.line, f.line], label="F")
    F = cut.point
    if cut.view == PLAN:
        draw_beyond(d, P.plan, F.plan, cut.marks)
    else:
        draw_beyond(d, P.elev, F.elev, cut.marks)
    yield d.step(4, TEXTS[4])

    # -- step 5: PF, its visibility and its true length ---------------------------------------------------
    # PF is perpendicular to the plane, so P lies on the plane's upper side exactly when P″ is
    # above F″, and on its front side when P′ is farther from the ground line than F′
    below = frame.ground_elev.side(P.elev) < frame.ground_elev.side(F.elev)
    behind = frame.ground_plan.side(P.plan) < frame.ground_plan.side(F.plan)
    segment_past(d, P.plan, F.plan, (A.plan, B.plan, C_.plan), below, C.RESULT, "n′")
    segment_past(d, P.elev, F.elev, (A.elev, B.elev, C_.elev), behind, C.RESULT, "n″")
    true_length(d, frame, P, F, "distance", label="[PF]")
    frame.read_xyz(d, "F", F, origin)
    yield d.step(5, TEXTS[5])


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the steps and the results read on the sheet."""
    done = tuple(steps(values, frame, pencil))
    return done, distance_and_foot(done)
