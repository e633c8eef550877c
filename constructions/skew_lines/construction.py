"""``skew-lines``: the shortest distance between two skew lines AB and CD and their common
perpendicular MN, by the point view of AB, in six steps.

The textbook construction (change of projection planes; Wellman, *Technical Descriptive
Geometry*, 1957, "shortest distance between two skew lines — line method"): in a view that
shows AB as a point, the common perpendicular is parallel to the view's plane, so it shows in
true length as the perpendicular from that point to the projection of CD.

1. the lines AB and CD in plan and elevation;
2. the first auxiliary view, fold H|1 parallel to A′B′: A₁B₁ in true length, C₁D₁;
3. the second auxiliary view, fold 1|2 perpendicular to A₁B₁: AB as the point A₂ = B₂, C₂D₂;
4. the common perpendicular in the point view: N₂, the foot of the perpendicular from A₂ to C₂D₂,
   and M₂ = A₂; its true length |M₂N₂| is the distance;
5. back to the first view: N₁ on C₁D₁, and M₁N₁ perpendicular to A₁B₁ (parallel to 1|2);
6. back to the plan and the elevation: M′, N′ on A′B′, C′D′ by the recall lines from view 1,
   M″, N″ by their heights in view 1; MN drawn; M and N read with the scale.

The base view is the one where A′B′ and C′D′ (or A″B″ and C″D″) cross at the smaller angle, since
N goes back onto C′D′ along a recall line perpendicular to A′B′; from the elevation the folds are
V|1 and 1|2. Only A, B, C, D are placed by number.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from drafting.core.geometry import Line
from drafting.core.vec3 import vec3
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.dg.views import (
    Chain,
    fold_parallel,
    fold_perpendicular,
    recall_by_height,
)
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: the auxiliary views' names: from the plan they move with the plan on the sheet (the layout's
#: ``plan_views``), from the elevation with the elevation
VIEWS = {PLAN: ("plan-1", "plan-2"), ELEVATION: ("elevation-1", "elevation-2")}

TEXTS = {
    1: "Given: the skew lines AB and CD, in plan and elevation.",
    2: "The first auxiliary view, its fold {f1} parallel to {ab}: A₁B₁ in true length; C₁D₁.",
    3: "The second auxiliary view, its fold 1|2 perpendicular to A₁B₁: AB as the point A₂ = B₂; C₂D₂.",
    4: "The common perpendicular in the point view: N₂ the foot of the perpendicular from A₂ to C₂D₂, "
    "M₂ = A₂; its true length |M₂N₂| is the shortest distance.",
    5: "Back to the first view: N₁ on C₁D₁ by its recall line; M₁N₁ perpendicular to A₁B₁ (parallel to 1|2).",
    6: "Back to plan and elevation: M′, N′ by the recall lines from view 1, M″, N″ by their heights "
    "there; MN drawn; M and N read with the scale.",
}


def _cos(a: Line, b: Line) -> float:
    (ax, ay), (bx, by) = a.direction, b.direction
    return abs(ax * bx + ay * by)


def base_view(A: Proj, B: Proj, Cp: Proj, D: Proj) -> str:
    """The principal view to start from (the draughtsman's look at the sheet): N is carried back
    onto CD's projection there along a recall line perpendicular to AB's, so the view where the
    two projections cross at the smaller angle; one where AB's projection is a point cannot serve,
    one where CD's is a point serves best (N's projection is that point)."""
    score = {}
    for view, (a, b, c, e) in (
        (PLAN, (A.plan, B.plan, Cp.plan, D.plan)),
        (ELEVATION, (A.elev, B.elev, Cp.elev, D.elev)),
    ):
        score[view] = -1.0 if a == b else 2.0 if c == e else _cos(Line(a, b), Line(c, e))
    return PLAN if score[PLAN] >= score[ELEVATION] else ELEVATION


def steps(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft the six steps on ``frame``; yields each :class:`Step` as it is closed."""
    d = Drafter(pencil)
    pts = {k: vec3(values[k]) for k in "ABCD"}
    ys = [p[1] for p in pts.values()]

    # -- step 1: the given lines ----------------------------------------------------------------------
    frame.draw(d, min(ys) - 15, max(ys) + 15)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    A, B, Cp, D = (frame.place(d, pts[k], k) for k in "ABCD")
    for U, W in ((A, B), (Cp, D)):
        for u, w in ((U.plan, W.plan), (U.elev, W.elev)):
            if u != w:
                d.segment(u, w, C.GIVEN)
    yield d.step(1, TEXTS[1])

    # -- step 2: the true-length view of AB -------------------------------------------------------------
    base = base_view(A, B, Cp, D)
    names = VIEWS[base]
    v0 = frame.view(base)
    pick = (lambda P: P.plan) if base == PLAN else (lambda P: P.elev)
    a0, b0, c0, d0 = (pick(P) for P in (A, B, Cp, D))
    # the new view goes to the side of A′B′ away from the other principal view
    away = v0.fold.at(v0.fold.param(a0))
    f1 = "H|1" if base == PLAN else "V|1"
    v1 = fold_parallel(d, v0, a0, b0, names[0], away_from=away, clear_of=(c0, d0), gap_mm=10.0, label=f1)
    chain = Chain((v0, v1))
    a1, b1, c1, d1 = (chain.project(d, P, n)[0] for P, n in ((A, "A"), (B, "B"), (Cp, "C"), (D, "D")))
    d.segment(a1, b1, C.GIVEN)
    cd1 = d.ruler(c1, d1, C.GIVEN)
    ab0 = "A′B′" if base == PLAN else "A″B″"
    yield d.step(2, TEXTS[2].format(f1=f1, ab=ab0))

    # -- step 3: the point view of AB ---------------------------------------------------------------------
    v2 = fold_perpendicular(d, v1, a1, b1, names[1], clear_of=(c1, d1), gap_mm=10.0, label="1|2")
    chain = chain.then(v2)
    a2 = chain.project(d, A, labels=(None, "A₂ = B₂"), known=(a1,))[1]
    chain.project(d, B, labels=(None, None), known=(b1,))
    c2 = chain.project(d, Cp, labels=(None, "C₂"), known=(c1,))[1]
    d2 = chain.project(d, D, labels=(None, "D₂"), known=(d1,))[1]
    cd2 = d.ruler(c2, d2, C.GIVEN)
    yield d.step(3, TEXTS[3])

    # -- step 4: the common perpendicular in the point view --------------------------------------------------
    n2 = d.mark(d.foot(a2, cd2), "N₂", C.RESULT)
    d.segment(a2, n2, C.RESULT)
    d.read_length("distance", a2, n2, frame.scale)
    yield d.step(4, TEXTS[4])

    # -- step 5: back to the first view --------------------------------------------------------------------------
    n1 = chain.back(d, 2, n2, cd1, label="N₁")
    ab1 = d.line_through(a1, b1)
    m1 = d.mark(d.foot(n1, ab1), "M₁", C.RESULT)
    d.segment(m1, n1, C.RESULT)
    yield d.step(5, TEXTS[5])

    # -- step 6: back to the plan and the elevation ---------------------------------------------------------------
    mark0, mark1 = ("′", "″") if base == PLAN else ("″", "′")
    ab0_line = d.line_through(a0, b0)
    m0 = chain.back(d, 1, m1, ab0_line, label=f"M{mark0}")
    if c0 == d0:  # CD projects to a point there: so does N
        n0 = d.mark(c0, f"N{mark0}", C.RESULT)
    else:
        n0 = chain.back(d, 1, n1, d.line_through(c0, d0), label=f"N{mark0}")
    m_other = recall_by_height(d, frame, chain, m0, m1, label=f"M{mark1}", cls=C.RESULT)
    n_other = recall_by_height(d, frame, chain, n0, n1, label=f"N{mark1}", cls=C.RESULT)
    M = Proj(m0, m_other) if base == PLAN else Proj(m_other, m0)
    N = Proj(n0, n_other) if base == PLAN else Proj(n_other, n0)
    d.segment(M.plan, N.plan, C.RESULT)
    d.segment(M.elev, N.elev, C.RESULT)
    frame.read_xyz(d, "M", M, origin)
    frame.read_xyz(d, "N", N, origin)
    yield d.step(6, TEXTS[6])


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the steps and the results read on the sheet."""
    done = tuple(steps(values, frame, pencil))
    r = {k: v.value for k, v in readings(done).items()}
    return done, {
        "distance": r["distance"],
        "M": [r["X_M"], r["Y_M"], r["Z_M"]],
        "N": [r["X_N"], r["Y_N"], r["Z_N"]],
    }
