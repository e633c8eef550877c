"""``shadow``: the shadows on H and V of a segment AB and of a square prism standing on H, under
the conventional light (rays at 45° to the ground line in both views), in six steps.

The textbook construction (Monge, *Géométrie descriptive*, 1799, § 130 ff.; the 45° light of every
course of shadows): the shadow of a point is the trace of its light ray met first; a segment's
shadow joins its ends' shadows, broken at the ground line when they fall on different planes; a
solid's shadow is bounded by the shadows of the edges between its lit and its unlit faces.

1. the segment AB and the prism (its base 1234 on H drawn from the corner 1, the side a and the
   angle θ with the protractor, ruler and set square; its top 5678 at the height h) in plan and
   elevation, the hidden back edge dashed;
2. the shadows Aₛ and Bₛ by the light rays through A and B;
3. the shadow of AB: AₛBₛ, broken at the ground line in K where it passes from H to V;
4. the shadows 5ₛ … 8ₛ of the top corners;
5. the prism's shadow line: the plan rays touching the base give the vertical edges between lit and
   unlit faces, the top edges of the unlit faces join them; their shadows bound the shadow;
6. the shadow points read with the scale.

Labels: A′, A″ …, 1′ … 4′ (the top's plan 5′ … 8′ falls on them), 1″, 5″ … 8″, Aₛ′ (a shadow on H, in the
plan), Aₛ″ (on V, in the elevation), (Bₛ)′ (a virtual shadow), K. Only A, B and the corner 1 are
placed by number, and a, h, θ are laid off as lengths and an angle.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from itertools import pairwise
from typing import Any

from drafting.core.geometry import Point
from drafting.core.vec3 import vec3
from drafting.dg.light import Shadow, lying_on, ray, shadow, shadow_segment
from drafting.dg.monge import ELEVATION, MongeFrame, Proj
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

POINTS = ("A", "B", "5", "6", "7", "8")

TEXTS = {
    1: "Given: the segment AB; the square prism on H, its base 1234 from the corner 1, the side a and the "
    "angle θ, its top 5678 at the height h; the back vertical edge hidden in the elevation.",
    2: "The shadows of A and B: the light rays at 45° through A′ and A″ (B′, B″); the trace met first.",
    3: "The shadow of AB: AₛBₛ, broken at the ground line in K by the virtual shadow on H.",
    4: "The shadows 5ₛ, 6ₛ, 7ₛ, 8ₛ of the top corners.",
    5: "The prism's shadow line: the two plan rays touching the base mark the vertical edges between lit "
    "and unlit faces; with the top edges of the unlit faces their shadows bound the shadow.",
    6: "The shadow points read with the scale.",
}


def base_square(d: Drafter, frame: MongeFrame, one: Proj, a_mm: GivenValue, theta: GivenValue) -> list[Point]:
    """The plan of the square 1234 from 1′: the edge 1′2′ at θ below the ground line's direction
    (protractor), a laid off on it; 4′ on the set square's perpendicular at 1′, on the viewer's
    side (right of 1′→2′); 3′ where the parallel to 1′2′ through 4′ meets the perpendicular at 2′."""
    p1 = one.plan
    along = d.line_through(p1, p1.moved(10, 0), parallel_to=frame.ground_plan, draw=False)
    edge = d.lay_off_angle(p1, along.q, theta, C.CONSTRUCTION)
    p2 = d.lay_off(edge, p1, a_mm)
    at1 = d.perpendicular(edge, p1)
    ahead = at1.at(at1.param(p1) + 1.0)
    sign = 1.0 if edge.side(ahead) < 0 else -1.0  # right of 1′→2′ on the sheet: towards the viewer
    p4 = d.lay_off(at1, p1, a_mm, sign=sign)
    p3 = d.intersect(d.parallel(edge, p4), d.perpendicular(edge, p2))
    return [p1, p2, p3, p4]


def steps(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft the six steps on ``frame``; yields each :class:`Step` as it is closed."""
    d = Drafter(pencil)
    s = frame.scale
    A_, B_ = vec3(values["A"]), vec3(values["B"])
    K = (float(values["K"][0]), float(values["K"][1]), 0.0)
    a, h, theta = float(values["a"]), float(values["h"]), float(values["theta"])
    for name, value in (("a", a), ("h", h), ("theta", theta)):
        d.datum(name, value)

    # -- step 1: the segment and the prism --------------------------------------------------------------
    # the ground line reaches past the farthest shadow (each falls min(X, Z) to the right)
    reach = [p[1] + min(p[0], p[2]) for p in (A_, B_)] + [K[1] + 1.5 * a + h]
    frame.draw(d, min(A_[1], B_[1], K[1] - a) - 5, max(reach) + 5)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    A, B = frame.place(d, A_, "A"), frame.place(d, B_, "B")
    d.segment(A.plan, B.plan, C.GIVEN)
    d.segment(A.elev, B.elev, C.GIVEN)
    one = frame.place(d, K, "1", source=provenance.point("K[0]", "K[1]", "0"))
    plan = base_square(d, frame, one, GivenValue(a / s, "a"), -GivenValue(theta, "theta"))
    base = [one] + [Proj(p, frame.to_elev(d, p, frame.ground_elev)) for p in plan[1:]]
    # the top at the height h: laid off on the recall line of 1, then the parallel to the ground line
    up = frame.recall(d, one.plan)
    height = d.lay_off(up, one.elev, GivenValue(h / s, "h"), sign=-1.0 if up.direction[1] > 0 else 1.0)
    top_line = d.parallel(frame.ground_elev, height)
    top = [Proj(P.plan, frame.to_elev(d, P.plan, top_line)) for P in base]
    for k in range(4):
        if k:  # 1′ is labelled where it was placed; the top's plan 5′ … 8′ falls on 1′ … 4′
            d.mark(base[k].plan, f"{k + 1}′", C.GIVEN)
        d.mark(top[k].elev, f"{k + 5}″", C.GIVEN)
        d.segment(plan[k], plan[(k + 1) % 4], C.GIVEN)
    xs = [P.elev.x for P in top]
    left, right = xs.index(min(xs)), xs.index(max(xs))
    d.segment(top[left].elev, top[right].elev, C.GIVEN)
    d.segment(base[left].elev, base[right].elev, C.GIVEN)
    # the vertical edge nearest V (its plan nearest the ground line) is hidden unless it is an outline
    depth = [frame.ground_plan.side(p) for p in plan]
    back = depth.index(min(depth))
    for k in range(4):
        hidden = k == back and k not in (left, right)
        d.segment(base[k].elev, top[k].elev, C.HIDDEN if hidden else C.GIVEN)
    yield d.step(1, TEXTS[1])

    # -- step 2: the shadows of A and B ---------------------------------------------------------------------
    sA, sB = shadow(d, frame, A, "A"), shadow(d, frame, B, "B")
    yield d.step(2, TEXTS[2])

    # -- step 3: the shadow of AB ------------------------------------------------------------------------------
    shadow_segment(d, frame, sA, sB, brk="K")
    yield d.step(3, TEXTS[3])

    # -- step 4: the shadows of the top corners --------------------------------------------------------------------
    rays = [ray(d, frame, P) for P in top]
    casts = [shadow(d, frame, P, str(k + 5), light=r) for k, (P, r) in enumerate(zip(top, rays, strict=True))]
    yield d.step(4, TEXTS[4])

    # -- step 5: the shadow line of the prism ------------------------------------------------------------------------
    # all plan rays are parallel: the corners' offsets across one of them order them across the light
    across = [rays[0].plan.side(p) for p in plan]
    i, j = across.index(max(across)), across.index(min(across))
    rest = [k for k in range(4) if k not in (i, j)]
    along = {k: rays[0].plan.param(plan[k]) for k in rest}
    far = max(rest, key=lambda k: along[k])  # the corner farther down the light: its faces are unlit
    outline: list[Shadow] = [
        lying_on(base[i], "H", str(i + 1)),
        casts[i],
        casts[far],
        casts[j],
        lying_on(base[j], "H", str(j + 1)),
    ]
    for u, w in pairwise(outline):
        shadow_segment(d, frame, u, w, brk=None)
    yield d.step(5, TEXTS[5])

    # -- step 6: the readings ----------------------------------------------------------------------------------------------
    for name, sh in zip(POINTS, (sA, sB, *casts), strict=True):
        frame.read_xyz(d, f"{name}_s", sh.point, origin)
    yield d.step(6, TEXTS[6])


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the steps and the shadow points read on the sheet."""
    done = tuple(steps(values, frame, pencil))
    r = {k: v.value for k, v in readings(done).items()}
    return done, {f"{n}_s": [r[f"X_{n}_s"], r[f"Y_{n}_s"], r[f"Z_{n}_s"]] for n in POINTS}
