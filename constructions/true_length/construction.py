"""Construction ``true-length``: the true length of a segment AB and its angles with H and V.

Monge, *Géométrie descriptive* (1799): a segment is seen in true length in a view parallel to
it. Two ways to get such a view, both drawn:

1. the given projections A′B′ and A″B″;
2. revolution about the vertical axis through A until AB is frontal: B′ turns about A′ onto the
   parallel to the ground line through A′, giving (B)′; B″ slides along its horizontal to (B)″;
3. A″(B)″ is the true length, and its angle with the horizontal is α, AB's angle with H;
4. an auxiliary view from the elevation with the fold V/1 parallel to A″B″: A₁ and B₁ at their
   depths (X, taken from the plan with the divider) beyond the fold;
5. A₁B₁ is the true length again, and its angle with the fold is β, AB's angle with V.

Every result is read on the sheet: the lengths with the scale, the angles with the protractor.
This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core import geometry as g
from drafting.dg.monge import MongeFrame, aux_view, project
from drafting.dg.revolution import make_frontal, read_inclination
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

#: the distance (model units) of the auxiliary fold from A″B″
FOLD_GAP = 15.0

TEXTS = {
    1: "The segment AB is given by its plan A′B′ and its elevation A″B″.",
    2: "Revolution about the vertical axis through A: B′ turns about A′ onto the parallel to the ground "
    "line through A′, (B)′; B″ moves along its horizontal to (B)″. A(B) is frontal.",
    3: "A″(B)″ is the true length of AB; its angle with the horizontal is α, the angle of AB with H.",
    4: "Auxiliary view: the fold V/1 parallel to A″B″; A₁ and B₁ on the recall lines, at the depths "
    "of A and B (from the plan) beyond the fold.",
    5: "A₁B₁ is the true length again; its angle with the fold V/1 is β, the angle of AB with V.",
}


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, float]]:
    """The construction protocol's ``draft``: the five steps and the readings."""
    d = Drafter(pencil)
    s = frame.scale
    A_, B_ = tuple(map(float, values["A"])), tuple(map(float, values["B"]))
    # the ground line spans the given points and the revolved (B), at |A′B′| from A along it
    plan_len = math.hypot(B_[0] - A_[0], B_[1] - A_[1])
    ys = (A_[1], B_[1], A_[1] + math.copysign(plan_len, B_[1] - A_[1]))
    frame.draw(d, min(ys) - 15.0, max(ys) + 15.0)
    steps: list[Step] = []

    # -- 1: the given projections -------------------------------------------------------------
    A = frame.place(d, A_, "A")  # type: ignore[arg-type]
    B = frame.place(d, B_, "B")  # type: ignore[arg-type]
    if A.plan != B.plan:  # a vertical segment shows as a point in the plan
        d.ruler(A.plan, B.plan, C.GIVEN)
    ab2 = d.ruler(A.elev, B.elev, C.GIVEN)
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: revolution about the vertical through A --------------------------------------------
    rB = make_frontal(d, frame, A, B, "(B)")
    d.perpendicular(frame.ground_elev, A.elev, C.AXIS, reach=rB.elev)  # the axis, in the elevation
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the true length and α ------------------------------------------------------------------
    d.segment(A.elev, rB.elev, C.RESULT, "[AB]")
    length_rev = d.read_length("length_revolution", A.elev, rB.elev, s)
    alpha = read_inclination(d, "alpha_deg", A.elev, rB.elev, frame.ground_elev)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the auxiliary view parallel to AB ------------------------------------------------------
    # the fold on the side of A″B″ away from the ground line, where there is room (the plan lies
    # beyond the ground line): the side opposite the ground-line point under A″
    side = -1.0 if ab2.side(g.foot(A.elev, frame.ground_elev)) > 0 else 1.0
    # the fold: any parallel to A″B″ will do (here FOLD_GAP from it): the perpendicular at A″, a
    # point of it chosen freely, the parallel through that point
    normal = d.perpendicular(ab2, A.elev)
    ahead = 1.0 if ab2.side(normal.at(normal.param(A.elev) + 1.0)) > 0 else -1.0  # normal's way: left?
    F = d.lay_off(normal, A.elev, side * ahead * FOLD_GAP / s, free=True)
    fold = d.parallel(ab2, F, C.REFERENCE)
    new = aux_view("aux", frame.elevation, fold.p, fold.q, away_from=A.elev)
    A1 = project(d, new, frame.elevation, A.elev, A.plan, "A₁", C.CONSTRUCTION)
    B1 = project(d, new, frame.elevation, B.elev, B.plan, "B₁", C.CONSTRUCTION)
    # the fold drawn along the whole auxiliary view, from the recall line of A to that of B
    ta, tb = sorted((fold.param(A.elev), fold.param(B.elev)))
    # how far it is drawn is free: its ends are any points of it
    d.segment(d.free(fold.at(ta - 8.0), on=fold), d.free(fold.at(tb + 8.0), on=fold), C.REFERENCE, "V/1")
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the true length and β ----------------------------------------------------------------------
    d.segment(A1, B1, C.RESULT, "[A₁B₁]")
    length_aux = d.read_length("length_aux", A1, B1, s)
    beta = read_inclination(d, "beta_deg", A1, B1, new.fold)
    steps.append(d.step(5, TEXTS[5]))
    return tuple(steps), {
        "length_revolution": length_rev,
        "length_aux": length_aux,
        "alpha_deg": alpha,
        "beta_deg": beta,
    }
