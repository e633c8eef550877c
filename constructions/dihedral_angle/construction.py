"""``dihedral-angle``: the angle between two faces ABC and ABD that share the edge AB, by the
point view of the edge, in four steps.

The textbook construction (change of projection planes; Wellman, *Technical Descriptive
Geometry*, 1957, "the angle between two planes — edge-line method"): in a view that shows the
common edge as a point, both faces show as lines (edge views), and the angle between those lines
is the true dihedral angle.

1. the faces ABC and ABD in plan and elevation;
2. the first auxiliary view, fold H|1 parallel to A′B′: A₁B₁ in true length, C₁, D₁;
3. the second auxiliary view, fold 1|2 perpendicular to A₁B₁: the edge as the point A₂ = B₂,
   the faces as the lines A₂C₂ and A₂D₂;
4. the angle C₂A₂D₂ read with the protractor.

The base view is the one where the edge's projection is longer (from the elevation the first
fold is V|1). Only A, B, C, D are placed by number; the angle is read on the sheet.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from drafting.core import geometry as g
from drafting.core.vec3 import vec3
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame
from drafting.dg.views import Chain, fold_parallel, fold_perpendicular
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: the auxiliary views' names: from the plan they move with the plan on the sheet
VIEWS = {PLAN: ("plan-1", "plan-2"), ELEVATION: ("elevation-1", "elevation-2")}

TEXTS = {
    1: "Given: the faces ABC and ABD with their common edge AB, in plan and elevation.",
    2: "The first auxiliary view, its fold {f1} parallel to {ab}: the edge A₁B₁ in true length; C₁, D₁.",
    3: "The second auxiliary view, its fold 1|2 perpendicular to A₁B₁: the edge as the point A₂ = B₂, "
    "the faces edge-on as the lines A₂C₂ and A₂D₂.",
    4: "The dihedral angle C₂A₂D₂ read with the protractor.",
}


def steps(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft the four steps on ``frame``; yields each :class:`Step` as it is closed."""
    d = Drafter(pencil)
    pts = {k: vec3(values[k]) for k in "ABCD"}
    ys = [p[1] for p in pts.values()]

    # -- step 1: the given faces -------------------------------------------------------------------------
    frame.draw(d, min(ys) - 15, max(ys) + 15)
    A, B, Cp, D = (frame.place(d, pts[k], k) for k in "ABCD")
    for U, W in ((A, B), (A, Cp), (B, Cp), (A, D), (B, D)):
        for u, w in ((U.plan, W.plan), (U.elev, W.elev)):
            if u != w:
                d.segment(u, w, C.GIVEN)
    yield d.step(1, TEXTS[1])

    # -- step 2: the true-length view of the edge ----------------------------------------------------------
    base = PLAN if g.distance(A.plan, B.plan) >= g.distance(A.elev, B.elev) else ELEVATION
    names = VIEWS[base]
    v0 = frame.view(base)
    a0, b0, c0, d0 = (P.plan if base == PLAN else P.elev for P in (A, B, Cp, D))
    away = v0.fold.at(v0.fold.param(a0))  # away from the other principal view
    f1 = "H|1" if base == PLAN else "V|1"
    v1 = fold_parallel(d, v0, a0, b0, names[0], away_from=away, clear_of=(c0, d0), gap_mm=10.0, label=f1)
    chain = Chain((v0, v1))
    a1, b1, c1, d1 = (chain.project(d, P, n)[0] for P, n in ((A, "A"), (B, "B"), (Cp, "C"), (D, "D")))
    for u, w in ((a1, b1), (a1, c1), (b1, c1), (a1, d1), (b1, d1)):
        d.segment(u, w, C.AUXILIARY)
    yield d.step(2, TEXTS[2].format(f1=f1, ab="A′B′" if base == PLAN else "A″B″"))

    # -- step 3: the point view of the edge: both faces edge-on --------------------------------------------
    v2 = fold_perpendicular(d, v1, a1, b1, names[1], clear_of=(c1, d1), gap_mm=10.0, label="1|2")
    chain = chain.then(v2)
    a2 = chain.project(d, A, labels=(None, "A₂ = B₂"), known=(a1,))[1]
    chain.project(d, B, labels=(None, None), known=(b1,))
    c2 = chain.project(d, Cp, labels=(None, "C₂"), known=(c1,))[1]
    d2 = chain.project(d, D, labels=(None, "D₂"), known=(d1,))[1]
    d.segment(a2, c2, C.RESULT)
    d.segment(a2, d2, C.RESULT)
    yield d.step(3, TEXTS[3])

    # -- step 4: the angle --------------------------------------------------------------------------------------
    arc = 0.4 * min(g.distance(a2, c2), g.distance(a2, d2))
    d.read_angle("angle", a2, c2, d2, arc_mm=arc)
    yield d.step(4, TEXTS[4])


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the steps and the angle read on the sheet."""
    done = tuple(steps(values, frame, pencil))
    r = {k: v.value for k, v in readings(done).items()}
    return done, {"angle_deg": abs(r["angle"])}
