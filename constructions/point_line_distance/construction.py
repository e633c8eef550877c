"""``point-line-distance``: the distance from a point P to a line AB, in four steps.

The textbook construction (Monge, *Géométrie descriptive*, 1799, §§ 27–28): the foot F of the
perpendicular from P to AB is where AB pierces the plane ρ through P perpendicular to AB. ρ is
drawn by two of its lines through P, a horizontal h (h′ ⊥ A′B′) and a frontal f (f″ ⊥ A″B″):

1. the line AB and the point P in plan and elevation;
2. the plane ρ through P perpendicular to AB by its horizontal h and its frontal f through P, and
   a second horizontal k through the point Q of f whose elevation lies on A″B″;
3. F = AB ∩ ρ by the projecting plane through AB: the points 1, 2 where it cuts two lines of ρ
   (h and k: their plans cross A′B′ square), and the cut 1–2;
4. PF, its true length by the right triangle on P′F′; the distance and F read with the scale.

Labels: A′, A″, B′, B″, P′, P″, h′, h″, f′, f″, Q′, Q″, k′, k″, 1′, 1″, 2′, 2″, F′, F″, [PF] (the true length).
Only A, B, P are placed by number; the results are read with the scale.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from drafting.core.vec3 import vec3
from drafting.dg.monge import MongeFrame, place_given
from drafting.dg.surfaces import true_length
from drafting.dg.views import SpaceLine, join, pierce
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

TEXTS = {
    1: "Given: the line AB and the point P, in plan and elevation.",
    2: "The plane ρ through P perpendicular to AB, by its horizontal h through P (h′ ⊥ A′B′, h″ parallel "
    "to the ground line) and its frontal f through P (f″ ⊥ A″B″, f′ parallel to the ground line); a second "
    "horizontal k of ρ through the point Q of f.",
    3: "The foot F = AB ∩ ρ by the projecting plane through AB: the points 1, 2 on two lines of ρ, the cut 1–2.",
    4: "PF, the perpendicular from P to AB; its true length [PF] by the right triangle on P′F′; "
    "the distance and F read with the scale.",
}


def steps(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft the four steps on ``frame``; yields each :class:`Step` as it is closed."""
    d = Drafter(pencil)

    # -- step 1: the given line and point ----------------------------------------------------------
    origin, given = place_given(d, frame, {k: vec3(values[k]) for k in "ABP"})
    A, B, P = given.values()
    d.segment(A.plan, B.plan, C.GIVEN)
    d.segment(A.elev, B.elev, C.GIVEN)
    ab = join(d, A, B)
    yield d.step(1, TEXTS[1])

    # -- step 2: the plane ρ through P perpendicular to AB ----------------------------------------------
    h1 = d.perpendicular(ab.plan, P.plan, C.CONSTRUCTION, "h′")
    h2 = d.parallel(frame.ground_elev, P.elev, C.CONSTRUCTION, "h″")
    f2 = d.perpendicular(ab.elev, P.elev, C.CONSTRUCTION, "f″")
    f1 = d.parallel(frame.ground_plan, P.plan, C.CONSTRUCTION, "f′")
    # a second horizontal k of ρ, through the point Q of f whose elevation lies on A″B″: with h it
    # gives two lines that the projecting plane through AB cuts square in the plan
    Q2 = d.intersect(f2, ab.elev, label="Q″", cls=C.CONSTRUCTION)
    Q1 = frame.to_plan(d, Q2, f1, label="Q′", cls=C.CONSTRUCTION)
    k2 = d.parallel(frame.ground_elev, Q2, C.CONSTRUCTION, "k″")
    k1 = d.parallel(h1, Q1, C.CONSTRUCTION, "k′")
    yield d.step(2, TEXTS[2])

    # -- step 3: F = AB ∩ ρ --------------------------------------------------------------------------------
    rho = [SpaceLine(h1, h2), SpaceLine(k1, k2), SpaceLine(f1, f2)]
    F = pierce(d, frame, ab, rho, label="F").point
    yield d.step(3, TEXTS[3])

    # -- step 4: PF and its true length ----------------------------------------------------------------------
    d.segment(P.plan, F.plan, C.RESULT)
    d.segment(P.elev, F.elev, C.RESULT)
    true_length(d, frame, P, F, "distance", label="[PF]")
    frame.read_xyz(d, "F", F, origin)
    yield d.step(4, TEXTS[4])


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the steps and the results read on the sheet."""
    done = tuple(steps(values, frame, pencil))
    return done, distance_and_foot(done)


def distance_and_foot(done: tuple[Step, ...]) -> dict[str, Any]:
    """The results read on the sheet: the true distance |PF| and the foot F (point–plane too)."""
    r = {k: v.value for k, v in readings(done).items()}
    return {"distance": r["distance"], "F": [r["X_F"], r["Y_F"], r["Z_F"]]}
